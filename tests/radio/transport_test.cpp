// Transports without sockets: text records, the serial link over a pty pair, simulator packets.
#include "radio/transport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include "grSim_Packet.pb.h"
#include "core/error.hpp"
#include "io/bytes.hpp"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "sslkit.pb.h"

namespace sslkit::radio {
namespace {

constexpr std::int64_t kMs = 1'000'000;

Cycle sample_cycle(std::size_t robots = 2) {
  Cycle c;
  c.seq = 300;  // air seq 44
  c.t_ns = 5 * kMs;
  c.yellow = false;
  c.count = robots;
  for (std::size_t i = 0; i < robots; ++i) {
    OutCommand& o = c.robots[i];
    o.sp.id = static_cast<std::uint8_t>(i == 0 ? 4 : i + 5);
    o.sp.vel_forward = 1.0f;
    o.sp.vel_left = -0.25f;
    o.sp.vel_angular = 0.5f;
    o.sp.kick = i == 0 ? Kick::Chip : Kick::None;
    o.sp.kick_speed = 3.5f;
    o.sp.dribbler = 0.5f;
    o.flags = kFlagFeedback;
  }
  return c;
}

TEST(RadioText, RecordShowsQuantizedValues) {
  Cycle c = sample_cycle();
  c.robots[0].sp.vel_forward = 1.23449f;  // rounds to 1.234 on the air
  EXPECT_EQ(format_record(c, c.robots[0], 0),
            "cycle=300 t=0.005000 team=blue id=4 vf=1.234 vl=-0.250 va=0.500 kick=chip:3.50@barrier "
            "dribbler=0.52 charge=1 flags=feedback\n");
  c.robots[1].flags = kFlagStop | kFlagTimeout;
  c.yellow = true;
  EXPECT_EQ(format_record(c, c.robots[1], 5 * kMs),
            "cycle=300 t=0.000000 team=yellow id=6 vf=1.000 vl=-0.250 va=0.500 kick=none "
            "dribbler=0.52 charge=1 flags=timeout,stop\n");
}

TEST(RadioText, TransportWritesOneLinePerRobotPerCycle) {
  auto sink = std::make_unique<sslkit::StringSink>();
  auto* raw = sink.get();
  TextTransport t(std::move(sink));
  Cycle c = sample_cycle(3);
  t.send(c);
  c.seq++;
  c.t_ns += 10 * kMs;
  t.send(c);
  t.finish();
  EXPECT_TRUE(raw->committed());
  const std::string& s = raw->data();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 6);
  EXPECT_NE(s.find("cycle=301 t=0.010000 team=blue id=7 "), std::string::npos);
}

// A raw pty pair: the master is the base station's side.
struct Pty {
  int master = -1, slave = -1;
  Pty() {
    termios tio{};
    cfmakeraw(&tio);
    if (openpty(&master, &slave, nullptr, &tio, nullptr) != 0) ADD_FAILURE() << "openpty";
  }
  ~Pty() {
    if (master >= 0) ::close(master);
  }
  std::vector<std::uint8_t> read_master(std::size_t want, int timeout_ms = 2000) {
    std::vector<std::uint8_t> out;
    while (out.size() < want) {
      pollfd p{master, POLLIN, 0};
      if (::poll(&p, 1, timeout_ms) <= 0) break;
      std::uint8_t buf[256];
      const ssize_t r = ::read(master, buf, sizeof buf);
      if (r <= 0) break;
      out.insert(out.end(), buf, buf + r);
    }
    return out;
  }
};

TEST(RadioSerial, CycleGoesOutAsCobsFramesOverAPty) {
  Pty pty;
  SerialTransport t(pty.slave, "pty");
  Cycle c = sample_cycle(2);
  for (std::size_t i = 2; i < 11; ++i) {
    c.robots[i] = c.robots[1];
    c.robots[i].sp.id = static_cast<std::uint8_t>(i + 5 > 15 ? i - 2 : i + 5);
  }
  c.count = 11;
  std::uint8_t expect[8 * kSerialFrameMax];
  const std::size_t n = SerialTransport::frame_cycle(c, expect, sizeof expect);
  EXPECT_EQ(n, 4 * kSerialFrameMax);  // 4 packets, 35 bytes each
  t.send(c);
  const auto got = pty.read_master(n);
  ASSERT_EQ(got.size(), n);
  EXPECT_EQ(std::memcmp(got.data(), expect, n), 0);
  CobsReceiver rx;
  int packets = 0;
  std::size_t records = 0;
  for (auto b : got) {
    if (rx.push(b) != CobsReceiver::Event::Frame) continue;
    CommandFrame f;
    ASSERT_EQ(decode_command(rx.data(), rx.size(), f), Status::Ok);
    EXPECT_EQ(f.seq, 300 & 0xFF);
    EXPECT_EQ(f.index, packets);
    records += f.count;
    ++packets;
  }
  EXPECT_EQ(packets, 4);
  EXPECT_EQ(records, 11u);
}

TEST(RadioSerial, FeedbackFromThePtyIsDecodedAndGarbageSkipped) {
  Pty pty;
  SerialTransport t(pty.slave, "pty");
  Feedback fb;
  fb.id = 9;
  fb.yellow = true;
  fb.ball_in_barrier = true;
  fb.kicker_ready = true;
  fb.last_seq = 44;
  fb.battery = 155;
  fb.capacitor = 180;
  fb.errors = kErrBattery;
  fb.wheel[0] = 100;
  fb.wheel[1] = -200;
  fb.wheel[2] = 300;
  fb.wheel[3] = -400;
  std::uint8_t raw[kFeedbackFrameSize];
  ASSERT_EQ(encode_feedback(fb, raw), kFeedbackFrameSize);
  std::vector<std::uint8_t> line = {0x55, 0xAA, 0x13};  // line noise
  std::uint8_t framed[kSerialFrameMax];
  const std::size_t k = serial_frame(raw, sizeof raw, framed, sizeof framed);
  line.insert(line.end(), framed, framed + k);
  std::uint8_t bad[kFeedbackFrameSize];
  std::memcpy(bad, raw, sizeof bad);
  bad[4] ^= 0x08;  // a bit error: must be dropped
  const std::size_t kb = serial_frame(bad, sizeof bad, framed, sizeof framed);
  line.insert(line.end(), framed, framed + kb);
  fb.id = 10;
  ASSERT_EQ(encode_feedback(fb, raw), kFeedbackFrameSize);
  const std::size_t k2 = serial_frame(raw, sizeof raw, framed, sizeof framed);
  line.insert(line.end(), framed, framed + k2);
  ASSERT_EQ(::write(pty.master, line.data(), line.size()), static_cast<ssize_t>(line.size()));

  std::vector<sslkit::RobotFeedback> out;
  for (int i = 0; i < 100 && out.size() < 2; ++i) {
    pollfd p{t.poll_fd(), POLLIN, 0};
    ::poll(&p, 1, 20);
    t.receive(out);
  }
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].id(), 9u);
  EXPECT_EQ(out[1].id(), 10u);
  EXPECT_EQ(out[0].team(), ::YELLOW);
  EXPECT_NEAR(out[0].battery(), 15.5f, 1e-4);
  EXPECT_NEAR(out[0].capacitor(), 180.0f, 1e-4);
  EXPECT_TRUE(out[0].ball_in_barrier());
  EXPECT_TRUE(out[0].kicker_ready());
  EXPECT_EQ(out[0].error_flags(), kErrBattery);
  EXPECT_EQ(out[0].last_seq(), 44u);
  ASSERT_EQ(out[0].wheel_speeds_size(), 4);
  EXPECT_NEAR(out[0].wheel_speeds(3), -4.0f, 1e-4);
  EXPECT_EQ(t.rx_errors(), 2u);  // the noise prefix is not valid COBS; the bit error fails the CRC
}

TEST(RadioSerial, HangUpIsAnError) {
  int master = -1, slave = -1;
  termios tio{};
  cfmakeraw(&tio);
  ASSERT_EQ(openpty(&master, &slave, nullptr, &tio, nullptr), 0);
  SerialTransport t(slave, "pty");
  ::close(master);
  std::vector<sslkit::RobotFeedback> out;
  EXPECT_THROW(t.receive(out), sslkit::Error);
}

TEST(RadioSim, GrsimPacketCarriesRobotFrameVelocitiesAndSplitKick) {
  Cycle c = sample_cycle(2);
  c.yellow = true;
  c.robots[1].sp.kick = Kick::Flat;
  c.robots[1].sp.kick_speed = 5.0f;
  c.robots[1].sp.dribbler = 0.0f;
  ::grSim_Packet p;
  TransportOptions opts;
  opts.chip_angle_deg = 30.0f;
  make_grsim_packet(c, opts, 12.5, p);
  // Survives the wire with every required field set.
  std::string bytes;
  ASSERT_TRUE(p.SerializeToString(&bytes));
  ::grSim_Packet q;
  ASSERT_TRUE(q.ParseFromString(bytes));
  ASSERT_TRUE(q.has_commands());
  EXPECT_TRUE(q.commands().isteamyellow());
  EXPECT_DOUBLE_EQ(q.commands().timestamp(), 12.5);
  ASSERT_EQ(q.commands().robot_commands_size(), 2);
  const auto& r0 = q.commands().robot_commands(0);
  EXPECT_EQ(r0.id(), 4u);
  EXPECT_FLOAT_EQ(r0.veltangent(), 1.0f);
  EXPECT_FLOAT_EQ(r0.velnormal(), -0.25f);
  EXPECT_FLOAT_EQ(r0.velangular(), 0.5f);
  EXPECT_NEAR(r0.kickspeedx(), 3.5f * std::cos(30.0f * 3.14159265f / 180), 1e-5);
  EXPECT_NEAR(r0.kickspeedz(), 3.5f * 0.5f, 1e-5);
  EXPECT_TRUE(r0.spinner());
  EXPECT_FALSE(r0.wheelsspeed());
  const auto& r1 = q.commands().robot_commands(1);
  EXPECT_FLOAT_EQ(r1.kickspeedx(), 5.0f);
  EXPECT_FLOAT_EQ(r1.kickspeedz(), 0.0f);
  EXPECT_FALSE(r1.spinner());
}

TEST(RadioSim, RobotControlUsesLocalVelocityDegreesAndRpm) {
  Cycle c = sample_cycle(2);
  ::RobotControl rc;
  TransportOptions opts;
  opts.chip_angle_deg = 45.0f;
  opts.dribbler_full_rpm = 2000.0f;
  make_robot_control(c, opts, rc);
  std::string bytes;
  ASSERT_TRUE(rc.SerializeToString(&bytes));
  ::RobotControl q;
  ASSERT_TRUE(q.ParseFromString(bytes));
  ASSERT_EQ(q.robot_commands_size(), 2);
  const auto& r0 = q.robot_commands(0);
  EXPECT_EQ(r0.id(), 4u);
  ASSERT_TRUE(r0.move_command().has_local_velocity());
  EXPECT_FLOAT_EQ(r0.move_command().local_velocity().forward(), 1.0f);
  EXPECT_FLOAT_EQ(r0.move_command().local_velocity().left(), -0.25f);
  EXPECT_FLOAT_EQ(r0.move_command().local_velocity().angular(), 0.5f);
  EXPECT_FLOAT_EQ(r0.kick_speed(), 3.5f);
  EXPECT_FLOAT_EQ(r0.kick_angle(), 45.0f);
  EXPECT_FLOAT_EQ(r0.dribbler_speed(), 1000.0f);
  const auto& r1 = q.robot_commands(1);
  EXPECT_FLOAT_EQ(r1.kick_speed(), 0.0f);  // no kick
  EXPECT_FLOAT_EQ(r1.kick_angle(), 0.0f);
}

TEST(RadioSim, SimulatorErrorsAreCollected) {
  ::RobotControlResponse resp;
  auto* f = resp.add_feedback();
  f->set_id(8);
  auto* e = resp.add_errors();
  e->set_code("UNSUPPORTED");
  e->set_message("no wheels");
  resp.add_errors()->set_code("BARE");
  const std::string bytes = resp.SerializeAsString();
  std::vector<std::string> errors;
  ASSERT_TRUE(simulator_errors(bytes.data(), bytes.size(), errors));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "UNSUPPORTED: no wheels");
  EXPECT_EQ(errors[1], "BARE");
  const char junk[] = "\xff\xff\xff\xff garbage";
  EXPECT_FALSE(simulator_errors(junk, sizeof junk, errors));
}

}  // namespace
}  // namespace sslkit::radio
