#include <gtest/gtest.h>

#include <string>

#include "core/battery.hpp"
#include "core/debounce.hpp"
#include "core/mode_switch.hpp"
#include "core/status.hpp"
#include "core/text.hpp"

namespace {

TEST(FirmwareModeSwitch, DecodesIdChannelTeam) {
  const fw::ModeConfig m = fw::decode_mode_switch(0b1011'0111);
  EXPECT_EQ(m.robot_id, 7);
  EXPECT_EQ(m.channel_index, 3);
  EXPECT_EQ(m.rf_channel, fw::kChannelBase + 3 * fw::kChannelStep);
  EXPECT_TRUE(m.yellow);
  const fw::ModeConfig z = fw::decode_mode_switch(0x0F);
  EXPECT_EQ(z.robot_id, 15);
  EXPECT_EQ(z.channel_index, 0);
  EXPECT_FALSE(z.yellow);
  EXPECT_LE(fw::decode_mode_switch(0x70).rf_channel, 125);  // nRF24 limit
}

TEST(FirmwareDebounce, IgnoresBounces) {
  fw::Debounce d(3, 10);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(d.update(i % 2 == 0));  // chatter
  EXPECT_FALSE(d.update(true));
  EXPECT_FALSE(d.update(true));
  EXPECT_TRUE(d.update(true));  // 3rd consecutive sample
  for (int i = 0; i < 9; ++i) EXPECT_TRUE(d.update(false));
  EXPECT_FALSE(d.update(false));  // 10th
}

TEST(FirmwareBattery, CutoffOnlyAfterHold) {
  fw::BatteryMonitor b;
  std::uint32_t t = 0;
  for (int i = 0; i < 100; ++i, t += 10) b.update(15.5f, t, 0.01f);
  EXPECT_FALSE(b.warning());
  // A 200 ms sag under load (motor start) must not cut off.
  for (int i = 0; i < 20; ++i, t += 10) b.update(12.0f, t, 0.01f);
  for (int i = 0; i < 100; ++i, t += 10) b.update(15.5f, t, 0.01f);
  EXPECT_FALSE(b.cutoff());
  for (int i = 0; i < 100; ++i, t += 10) b.update(13.6f, t, 0.01f);
  EXPECT_TRUE(b.warning());
  EXPECT_FALSE(b.cutoff());
  int latched_at = -1;
  for (int i = 0; i < 200; ++i, t += 10) {
    b.update(12.8f, t, 0.01f);
    if (b.cutoff() && latched_at < 0) latched_at = i;
  }
  ASSERT_GE(latched_at, 0);
  EXPECT_GE(latched_at, 50);  // hold 500 ms after the filtered value crossed
  for (int i = 0; i < 100; ++i, t += 10) b.update(16.0f, t, 0.01f);
  EXPECT_TRUE(b.cutoff()) << "latched";
}

TEST(FirmwareBattery, NoPackIsNotCutoff) {
  fw::BatteryMonitor b;
  for (std::uint32_t t = 0; t < 3000; t += 10) b.update(0.05f, t, 0.01f);
  EXPECT_TRUE(b.absent());
  EXPECT_FALSE(b.cutoff());
  EXPECT_FALSE(b.warning());
}

TEST(FirmwareStatus, BeepsOnChangesOnly) {
  fw::Status s;
  fw::StatusInput in;
  std::uint32_t t = 0;
  s.update(in, t);
  EXPECT_EQ(s.last_event(), fw::Beep::Boot);
  std::uint8_t leds = 0;
  in.link = true;
  leds = s.update(in, t += 10);
  EXPECT_EQ(s.last_event(), fw::Beep::LinkUp);
  EXPECT_TRUE(leds & fw::kLedLinkBit);
  EXPECT_STREQ(s.screen(), "R0 C0 OK");
  in.kicker = fw::KickerState::Charging;
  s.update(in, t += 10);
  in.kicker = fw::KickerState::Ready;
  leds = s.update(in, t += 10);
  EXPECT_EQ(s.last_event(), fw::Beep::KickerReady);
  EXPECT_TRUE(leds & fw::kLedKickerBit);
  // Steady state: no new events, the queue drains, the speaker goes silent.
  for (int i = 0; i < 200; ++i) {
    s.update(in, t += 10);
    s.beeper().tone(t);  // the robot polls the speaker every update
  }
  EXPECT_EQ(s.beeper().tone(t), 0);
  EXPECT_EQ(s.last_event(), fw::Beep::KickerReady);
  in.battery_cutoff = true;
  s.update(in, t += 10);
  EXPECT_EQ(s.last_event(), fw::Beep::Cutoff);
  EXPECT_STREQ(s.screen(), "BAT OFF");
  EXPECT_EQ(s.beeper().tone(t + 1), 300);
  in.link = false;
  leds = s.update(in, t += 10);
  EXPECT_EQ(s.last_event(), fw::Beep::LinkLost);
  EXPECT_TRUE(leds & fw::kLedErrorBit);
}

TEST(FirmwareStatus, BeeperPlaysNotesInOrder) {
  fw::Beeper b;
  b.play(fw::Beep::LinkUp, 0);
  b.play(fw::Beep::KickerReady, 0);
  EXPECT_EQ(b.tone(0), 1000);
  EXPECT_EQ(b.tone(70), 0);
  EXPECT_EQ(b.tone(100), 1500);
  EXPECT_EQ(b.tone(150), 2000);  // next queued beep starts when the first ends
  EXPECT_EQ(b.tone(191), 0);
}

TEST(FirmwareText, FormatsWithoutPrintf) {
  fw::TextBuf<64> t;
  t.str("a=").i32(-42).str(" b=").u32(4000000000u).str(" c=").fixed(-1.2346f, 3).str(" d=")
      .fixed(0.0004f, 3).str(" e=").hex8(0xA5).str(" f=").fixed(9.9996f, 3);
  EXPECT_EQ(std::string(t.c_str()), "a=-42 b=4000000000 c=-1.235 d=0.000 e=a5 f=10.000");
  fw::TextBuf<5> small;
  small.str("123456789");
  EXPECT_STREQ(small.c_str(), "1234");
  std::int32_t v = 0;
  EXPECT_TRUE(fw::parse_int("-123", &v));
  EXPECT_EQ(v, -123);
  EXPECT_FALSE(fw::parse_int("12a", &v));
  EXPECT_FALSE(fw::parse_int("", &v));
  EXPECT_FALSE(fw::parse_int("99999999999", &v));
}

}  // namespace
