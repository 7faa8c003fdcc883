#include <gtest/gtest.h>

#include "core/robot.hpp"
#include "fake_hal.hpp"

namespace {

struct Rig {
  fwtest::FakeHal hal;
  fw::Robot robot{hal};
  Rig() { robot.init(); hal.console_out.clear(); }
  std::string say(const std::string& line) {
    hal.console_out.clear();
    hal.type(line);
    do {  // the robot reads at most 32 console bytes per pass
      ++hal.now;
      robot.poll();
    } while (!hal.console_in.empty());
    return hal.console_out;
  }
};

TEST(FirmwareConsole, StatusAndHelp) {
  Rig r;
  EXPECT_NE(r.say("help").find("cal flat|chip"), std::string::npos);
  const std::string s = r.say("status");
  EXPECT_NE(s.find("status t=2 id=3 ch=0 link=lost"), std::string::npos) << s;
  EXPECT_NE(s.find("kicker=off"), std::string::npos);
  EXPECT_NE(s.find("motors=off"), std::string::npos);
  EXPECT_NE(r.say("frobnicate").find("error: unknown command 'frobnicate'"), std::string::npos);
}

TEST(FirmwareConsole, CalibrationTable) {
  Rig r;
  EXPECT_EQ(r.say("cal flat 1 2500 2000"), "cal set\r\n");
  EXPECT_EQ(r.robot.kicker().params().flat.pulse_for(2.5f), 2000);
  EXPECT_NE(r.say("cal show").find("flat 1000mm/s=600us 2500mm/s=2000us"), std::string::npos);
  EXPECT_NE(r.say("cal flat 1 9000 2000").find("error"), std::string::npos);  // breaks order
  EXPECT_NE(r.say("cal chip 7 1000 100").find("error"), std::string::npos);
  EXPECT_NE(r.say("cal flat 0 1000 60000").find("error"), std::string::npos);
  EXPECT_NE(r.say("cal flat x y z").find("error"), std::string::npos);
}

TEST(FirmwareConsole, TestFireNeedsChargedKicker) {
  Rig r;
  r.hal.simulate_charger = true;
  r.hal.charge_rate_v_per_ms = 5.0f;
  EXPECT_NE(r.say("fire flat 3000").find("error: kicker not ready"), std::string::npos);
  r.say("charge on");
  for (int i = 0; i < 100; ++i) r.say("");
  ASSERT_TRUE(r.robot.kicker().ready());
  EXPECT_EQ(r.say("fire chip 3000").rfind("fire requested\r\nkick t=", 0), 0u);
  r.say("");
  ASSERT_EQ(r.hal.pulses.size(), 1u);
  EXPECT_EQ(r.hal.pulses[0].first, fw::KickMode::Chip);
  EXPECT_EQ(r.hal.pulses[0].second, 3800);
}

TEST(FirmwareConsole, PidLogQuitBench) {
  Rig r;
  EXPECT_EQ(r.say("pid 50 800 0"), "pid set\r\n");
  EXPECT_NE(r.say("pid -1 2 3").find("error"), std::string::npos);
  EXPECT_EQ(r.say("log on"), "log on\r\n");
  const std::string b = r.say("bench 10");
  EXPECT_NE(b.find("bench n=10 total=147 cycles mean=14 worst=7"), std::string::npos) << b;
  EXPECT_EQ(r.say("quit 3"), "bye\r\n");
  EXPECT_EQ(r.hal.exit_code, 3);
}

TEST(FirmwareConsole, OverlongLineIsTruncatedNotOverflowed) {
  Rig r;
  const std::string out = r.say(std::string(500, 'x'));
  EXPECT_NE(out.find("error: unknown command"), std::string::npos);
}

}  // namespace
