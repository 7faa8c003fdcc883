#include <gtest/gtest.h>

#include "core/kicker.hpp"

namespace {

using fw::Kicker;
using fw::KickerInput;
using fw::KickerState;

// Drives the kicker for `ms` ticks with a capacitor that charges while the
// charger is on, and returns the pulses it issued.
struct Bench {
  Kicker k;
  KickerInput in;
  std::uint32_t now = 0;
  float charge_rate = 1.0f;  // V per ms while charging
  int pulses = 0;
  fw::KickerOutput last;
  void run(int ms) {
    for (int i = 0; i < ms; ++i) {
      last = k.step(in, now++);
      if (last.charger_on) in.cap_v += charge_rate;
      if (last.discharge_on) in.cap_v *= 0.95f;
      if (last.pulse_us) {
        EXPECT_FALSE(last.charger_on) << "charger must be off while firing";
        ++pulses;
        in.cap_v *= 0.4f;
      }
    }
  }
};

TEST(FirmwareKicker, ChargesToTargetThenReady) {
  Bench b;
  b.run(10);
  EXPECT_EQ(b.k.state(), KickerState::Disabled);
  EXPECT_FALSE(b.last.charger_on);
  b.in.charge = true;
  b.run(100);
  EXPECT_EQ(b.k.state(), KickerState::Charging);
  EXPECT_TRUE(b.last.charger_on);
  b.run(100);
  EXPECT_EQ(b.k.state(), KickerState::Ready);
  EXPECT_TRUE(b.k.ready());
  EXPECT_GE(b.in.cap_v, 180.0f);
  EXPECT_LT(b.in.cap_v, 185.0f);
}

TEST(FirmwareKicker, ReadyRechargesBelowHysteresis) {
  Bench b;
  b.in.charge = true;
  b.run(300);
  ASSERT_EQ(b.k.state(), KickerState::Ready);
  b.in.cap_v = 175.0f;  // leakage within the band: no recharge
  b.run(1);
  EXPECT_FALSE(b.last.charger_on);
  b.in.cap_v = 165.0f;
  b.charge_rate = 0.0f;
  b.run(1);
  EXPECT_TRUE(b.last.charger_on);
  EXPECT_EQ(b.k.state(), KickerState::Ready);
}

TEST(FirmwareKicker, ChargeTimeoutIsErrorAndDischarges) {
  Bench b;
  b.charge_rate = 0.02f;  // broken booster: 100 V after 5 s
  b.in.charge = true;
  b.run(5001);
  EXPECT_EQ(b.k.state(), KickerState::Error);
  EXPECT_EQ(b.k.error_code(), Kicker::kErrChargeTimeout);
  EXPECT_FALSE(b.last.charger_on);
  EXPECT_TRUE(b.last.discharge_on);
  b.run(200);
  EXPECT_LT(b.in.cap_v, 20.0f);
  EXPECT_FALSE(b.last.discharge_on);
  EXPECT_EQ(b.k.state(), KickerState::Error);  // stays until cleared
  EXPECT_TRUE(b.k.clear_error(b.in.cap_v));
  EXPECT_EQ(b.k.state(), KickerState::Disabled);
}

TEST(FirmwareKicker, FireNowNeedsBallUnlessForced) {
  Bench b;
  b.in.charge = true;
  b.run(300);
  b.in.trigger = fw::KickTrigger::Now;
  b.in.speed = 3.0f;
  b.run(50);
  EXPECT_EQ(b.pulses, 0);
  EXPECT_GT(b.k.refused_no_ball(), 0u);
  b.in.force = true;
  b.run(1);
  EXPECT_EQ(b.pulses, 1);
  EXPECT_EQ(b.last.pulse_us, 1800);  // table point for 3 m/s flat
  EXPECT_EQ(b.last.pulse_mode, fw::KickMode::Flat);
}

TEST(FirmwareKicker, OnBallArmsThenFiresChipWhenBallArrives) {
  Bench b;
  b.in.charge = true;
  b.run(300);
  b.in.trigger = fw::KickTrigger::OnBall;
  b.in.mode = fw::KickMode::Chip;
  b.in.speed = 2.25f;  // halfway between 1.5 (2000 us) and 3.0 (3800 us)
  b.run(20);
  EXPECT_EQ(b.k.state(), KickerState::Armed);
  EXPECT_EQ(b.pulses, 0);
  b.in.ball = true;
  b.run(1);
  ASSERT_EQ(b.pulses, 1);
  EXPECT_EQ(b.last.pulse_us, 2900);
  EXPECT_EQ(b.last.pulse_mode, fw::KickMode::Chip);
  EXPECT_EQ(b.k.state(), KickerState::Firing);
  b.run(1);
  EXPECT_EQ(b.k.state(), KickerState::Cooldown);
  b.in.trigger = fw::KickTrigger::Off;
  b.run(99);
  EXPECT_EQ(b.k.state(), KickerState::Cooldown);
  EXPECT_FALSE(b.last.charger_on);
  b.run(2);
  EXPECT_EQ(b.k.state(), KickerState::Charging);
  EXPECT_EQ(b.k.kicks(), 1u);
}

TEST(FirmwareKicker, DisarmReturnsToReady) {
  Bench b;
  b.in.charge = true;
  b.run(300);
  b.in.trigger = fw::KickTrigger::OnBall;
  b.run(2);
  ASSERT_EQ(b.k.state(), KickerState::Armed);
  b.in.trigger = fw::KickTrigger::Off;  // e.g. the command watchdog cleared it
  b.run(1);
  EXPECT_EQ(b.k.state(), KickerState::Ready);
  b.in.ball = true;
  b.run(10);
  EXPECT_EQ(b.pulses, 0);
}

TEST(FirmwareKicker, ShutdownDischargesSafely) {
  Bench b;
  b.in.charge = true;
  b.run(300);
  b.in.shutdown = true;
  b.run(1);
  EXPECT_EQ(b.k.state(), KickerState::Discharging);
  EXPECT_FALSE(b.last.charger_on);
  EXPECT_TRUE(b.last.discharge_on);
  b.in.trigger = fw::KickTrigger::Now;
  b.in.force = true;
  b.run(200);
  EXPECT_EQ(b.pulses, 0) << "no kick while shutting down";
  EXPECT_LT(b.in.cap_v, 20.0f);
  EXPECT_EQ(b.k.state(), KickerState::Discharging);  // held while shutdown persists
}

TEST(FirmwareKicker, OvervoltageIsAFault) {
  Bench b;
  b.in.cap_v = 230.0f;
  b.run(1);
  EXPECT_EQ(b.k.state(), KickerState::Error);
  EXPECT_EQ(b.k.error_code(), Kicker::kErrOvervoltage);
  EXPECT_TRUE(b.last.discharge_on);
}

TEST(FirmwareKicker, TableInterpolatesAndClamps) {
  fw::KickTable t;
  EXPECT_EQ(t.pulse_for(0.0f), 600);
  EXPECT_EQ(t.pulse_for(1.0f), 600);
  EXPECT_EQ(t.pulse_for(2.0f), 1200);
  EXPECT_EQ(t.pulse_for(6.5f), 4500);
  EXPECT_EQ(t.pulse_for(12.0f), 4500);
}

}  // namespace
