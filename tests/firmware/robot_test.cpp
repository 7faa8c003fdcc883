// The whole core on a fake board: radio frames in (encoded with the shared
// codec), feedback out, the 100 ms command watchdog, closed wheel loops.
#include <gtest/gtest.h>

#include <cmath>

#include "core/robot.hpp"
#include "fake_hal.hpp"
#include "radio/codec.hpp"

namespace {

namespace radio = sslkit::radio;

std::vector<std::uint8_t> frame_for(std::uint8_t id, float vx, float vy, float w, std::uint8_t seq,
                                    std::uint8_t flags = radio::kFlagFeedback, bool yellow = false,
                                    radio::Trigger trig = radio::Trigger::Off, bool charge = false) {
  radio::CommandFrame f;
  f.seq = seq;
  f.yellow = yellow;
  f.count = 2;
  f.robots[0].id = static_cast<std::uint8_t>(id == 9 ? 8 : 9);  // another robot first
  f.robots[0].vx = 100;
  f.robots[1].id = id;
  f.robots[1].vx = radio::velocity_to_air(vx);
  f.robots[1].vy = radio::velocity_to_air(vy);
  f.robots[1].omega = radio::angular_to_air(w);
  f.robots[1].flags = flags;
  f.robots[1].trigger = trig;
  f.robots[1].charge = charge;
  f.robots[1].kick_speed = radio::kick_speed_to_air(3.0f);
  std::vector<std::uint8_t> out(radio::kCommandFrameSize);
  EXPECT_EQ(radio::encode_command(f, out.data()), radio::kCommandFrameSize);
  return out;
}

struct Rig {
  fwtest::FakeHal hal;
  fw::Robot robot;
  explicit Rig(fw::RobotParams p = {}) : robot(hal, p) { robot.init(); }
  void run_ms(int ms) {
    for (int i = 0; i < ms; ++i) {
      ++hal.now;
      hal.plant.step(hal.motor_duty, hal.motors_enabled, 0.001f);
      robot.poll();
    }
  }
};

TEST(FirmwareRobot, BootReadsModeSwitchAndPrintsReady) {
  Rig r;
  EXPECT_EQ(r.robot.mode().robot_id, 3);
  EXPECT_EQ(r.hal.rf_channel, fw::kChannelBase);
  EXPECT_NE(r.hal.console_out.find("fw ready id=3 ch=0"), std::string::npos);
  EXPECT_FALSE(r.hal.motors_enabled);
}

TEST(FirmwareRobot, CommandDrivesWheelsAndFeedbackComesBack) {
  Rig r;
  r.run_ms(5);
  r.hal.radio_in.push_back(frame_for(3, 1.0f, 0.0f, 0.0f, 42));
  r.run_ms(1);
  ASSERT_EQ(r.hal.radio_out.size(), 1u);
  radio::Feedback fb;
  ASSERT_EQ(radio::decode_feedback(r.hal.radio_out[0].data(), r.hal.radio_out[0].size(), fb),
            radio::Status::Ok);
  EXPECT_EQ(fb.id, 3);
  EXPECT_EQ(fb.last_seq, 42);
  EXPECT_EQ(fb.rx_count, 1);
  EXPECT_NEAR(radio::battery_from_air(fb.battery), 15.5f, 0.06f);
  EXPECT_EQ(fb.errors & radio::kErrWatchdog, 0);
  // Keep commanding at 100 Hz for 1 s: wheels follow, odometry sees 1 m/s.
  for (int k = 0; k < 100; ++k) {
    r.hal.radio_in.push_back(frame_for(3, 1.0f, 0.0f, 0.0f, static_cast<std::uint8_t>(43 + k)));
    r.run_ms(10);
  }
  EXPECT_TRUE(r.hal.motors_enabled);
  const fw::WheelArray sp = fw::Kinematics().to_wheels({1.0f, 0, 0});
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.hal.plant.speed()[i], sp[i], 0.05f * std::fabs(sp[i]));
  const fw::BodyVel odo = r.robot.odometry();
  EXPECT_NEAR(odo.vx, 1.0f, 0.05f);
  EXPECT_NEAR(odo.vy, 0.0f, 0.05f);
  EXPECT_NEAR(odo.w, 0.0f, 0.1f);
  // The last feedback reports the measured wheel speeds.
  ASSERT_TRUE(radio::decode_feedback(r.hal.radio_out.back().data(), 18, fb) == radio::Status::Ok);
  EXPECT_NEAR(radio::wheel_speed_from_air(fb.wheel[0]), sp[0], 0.1f * std::fabs(sp[0]));
}

TEST(FirmwareRobot, WatchdogStopsMotorsWithin100ms) {
  Rig r;
  r.run_ms(3);
  r.hal.radio_in.push_back(frame_for(3, 0.5f, 0.2f, 1.0f, 1));
  r.run_ms(1);
  const std::uint32_t t_frame = r.hal.now;  // the frame was handled at this tick
  EXPECT_EQ(r.robot.watchdog().last_ms(), t_frame);
  EXPECT_TRUE(r.hal.motors_enabled);
  std::uint32_t stopped_at = 0;
  for (int i = 0; i < 200 && !stopped_at; ++i) {
    r.run_ms(1);
    if (!r.hal.motors_enabled) stopped_at = r.hal.now;
  }
  ASSERT_NE(stopped_at, 0u);
  EXPECT_LE(stopped_at - t_frame, 100u);
  EXPECT_GE(stopped_at - t_frame, 99u);  // not earlier than the timeout either
  for (float d : r.hal.motor_duty) EXPECT_EQ(d, 0.0f);
  EXPECT_EQ(r.robot.watchdog_stops(), 1u);
  EXPECT_NE(r.hal.console_out.find("watchdog: stop"), std::string::npos);
  r.run_ms(500);
  EXPECT_FALSE(r.hal.motors_enabled);
}

TEST(FirmwareRobot, WatchdogDisarmsKicker) {
  Rig r;
  r.hal.simulate_charger = true;
  r.hal.charge_rate_v_per_ms = 2.0f;
  for (int k = 0; k < 30; ++k) {
    r.hal.radio_in.push_back(frame_for(3, 0, 0, 0, static_cast<std::uint8_t>(k), radio::kFlagFeedback,
                                       false, radio::Trigger::OnBarrier, true));
    r.run_ms(10);
  }
  ASSERT_EQ(r.robot.kicker().state(), fw::KickerState::Armed);
  r.run_ms(101);  // link lost
  EXPECT_EQ(r.robot.kicker().state(), fw::KickerState::Ready);
  r.hal.ir = true;
  r.run_ms(50);
  EXPECT_TRUE(r.hal.pulses.empty()) << "a stale command must never kick";
}

TEST(FirmwareRobot, KicksOnceWhenBallArrives) {
  Rig r;
  r.hal.simulate_charger = true;
  r.hal.charge_rate_v_per_ms = 2.0f;
  for (int k = 0; k < 60; ++k) {
    if (k == 30) r.hal.ir = true;
    r.hal.radio_in.push_back(frame_for(3, 0, 0, 0, static_cast<std::uint8_t>(k), radio::kFlagFeedback,
                                       false, radio::Trigger::OnBarrier, true));
    r.run_ms(10);
  }
  ASSERT_EQ(r.hal.pulses.size(), 1u);  // recharged, but the request was used up
  EXPECT_EQ(r.hal.pulses[0].first, fw::KickMode::Flat);
  EXPECT_EQ(r.hal.pulses[0].second, 1800);
}

TEST(FirmwareRobot, StopFlagStopsAtOnce) {
  Rig r;
  r.hal.radio_in.push_back(frame_for(3, 1.0f, 0, 0, 1));
  r.run_ms(5);
  ASSERT_TRUE(r.hal.motors_enabled);
  r.hal.radio_in.push_back(frame_for(3, 1.0f, 0, 0, 2, radio::kFlagStop | radio::kFlagFeedback));
  r.run_ms(2);
  EXPECT_FALSE(r.hal.motors_enabled);
  EXPECT_NE(r.hal.console_out.find("stop flag"), std::string::npos);
}

TEST(FirmwareRobot, IgnoresOtherRobotsAndOtherTeam) {
  Rig r;
  r.hal.radio_in.push_back(frame_for(4, 1.0f, 0, 0, 1));
  r.hal.radio_in.push_back(frame_for(3, 1.0f, 0, 0, 2, radio::kFlagFeedback, /*yellow=*/true));
  r.run_ms(5);
  EXPECT_FALSE(r.hal.motors_enabled);
  EXPECT_TRUE(r.hal.radio_out.empty());
  EXPECT_EQ(r.robot.link().packets, 2u);
  EXPECT_EQ(r.robot.link().for_us, 0u);
}

TEST(FirmwareRobot, RejectsEverySingleBitError) {
  Rig r;
  const std::vector<std::uint8_t> good = frame_for(3, 1.0f, 0, 0, 7);
  int n = 0;
  for (std::size_t byte = 0; byte < good.size(); ++byte)
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<std::uint8_t> bad = good;
      bad[byte] ^= static_cast<std::uint8_t>(1u << bit);
      r.hal.radio_in.push_back(bad);
      r.run_ms(1);
      ++n;
    }
  r.hal.radio_in.push_back(std::vector<std::uint8_t>(good.begin(), good.end() - 1));  // short
  r.run_ms(1);
  EXPECT_EQ(r.robot.link().bad, static_cast<std::uint32_t>(n + 1));
  EXPECT_EQ(r.robot.link().for_us, 0u);
  EXPECT_FALSE(r.robot.watchdog().ever_fed()) << "corrupt frames must not feed the watchdog";
  EXPECT_FALSE(r.hal.motors_enabled);
  r.hal.radio_in.push_back(good);
  r.run_ms(1);
  EXPECT_TRUE(r.hal.motors_enabled);
}

TEST(FirmwareRobot, BatteryCutoffStopsAndDischarges) {
  Rig r;
  r.hal.simulate_charger = true;
  r.hal.charge_rate_v_per_ms = 2.0f;
  for (int k = 0; k < 50; ++k) {
    r.hal.radio_in.push_back(frame_for(3, 0.5f, 0, 0, static_cast<std::uint8_t>(k), radio::kFlagFeedback,
                                       false, radio::Trigger::Off, true));
    r.run_ms(10);
  }
  ASSERT_TRUE(r.robot.kicker().ready());
  ASSERT_TRUE(r.hal.motors_enabled);
  r.hal.battery = 12.0f;
  for (int k = 0; k < 150; ++k) {
    r.hal.radio_in.push_back(frame_for(3, 0.5f, 0, 0, static_cast<std::uint8_t>(k), radio::kFlagFeedback,
                                       false, radio::Trigger::Off, true));
    r.run_ms(10);
  }
  EXPECT_TRUE(r.robot.battery().cutoff());
  EXPECT_FALSE(r.hal.motors_enabled);
  EXPECT_FALSE(r.hal.charger);
  EXPECT_LT(r.hal.cap, 20.0f);
  EXPECT_EQ(r.robot.kicker().state(), fw::KickerState::Discharging);
  radio::Feedback fb;
  ASSERT_EQ(radio::decode_feedback(r.hal.radio_out.back().data(), 18, fb), radio::Status::Ok);
  EXPECT_TRUE(fb.errors & radio::kErrBattery);
  EXPECT_EQ(r.hal.screen, "BAT OFF");
}

TEST(FirmwareRobot, SchedulerRatesAndHardwareWatchdog) {
  Rig r;
  r.run_ms(1000);
  EXPECT_EQ(r.robot.scheduler().runs(0), 1000u);
  EXPECT_EQ(r.robot.scheduler().runs(1), 100u);
  EXPECT_EQ(r.robot.scheduler().runs(2), 10u);
  EXPECT_EQ(r.robot.scheduler().overruns(0), 0u);
  EXPECT_EQ(r.hal.watchdog_kicks, 1000u);
  EXPECT_EQ(r.hal.screen, "R3 C0 --");
}

}  // namespace
