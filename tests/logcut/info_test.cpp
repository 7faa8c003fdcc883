#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "logcut/info.hpp"
#include "match.hpp"

namespace sslkit::logcut {
namespace {
using namespace test;

TEST(LogcutInfo, MatchStatistics) {
  InfoCollector ic;
  for (const auto& i : match()) ic.add(i);
  ic.add(make_item(0, 6, "index"));
  LogInfo in = ic.result();
  EXPECT_EQ(in.start_ns, kT0);
  EXPECT_EQ(in.index_records, 1u);
  EXPECT_EQ(in.counts[4], 6000u + 10u);  // 4 cameras x 1500 frames + 10 geometry packets
  EXPECT_EQ(in.counts[3], 300u);
  ASSERT_EQ(in.cameras.size(), 4u);
  for (const auto& c : in.cameras) {
    EXPECT_EQ(c.frames, 1500u);
    EXPECT_NEAR(c.rate_hz(), 50.0, 1e-6);
  }
  ASSERT_EQ(in.teams.size(), 2u);
  EXPECT_EQ(in.teams[1].yellow, "Blues");
  EXPECT_EQ(in.teams[1].t_ns, at(20.001));
  ASSERT_EQ(in.stages.size(), 4u);
  EXPECT_EQ(in.stages[3].stage, Referee::NORMAL_SECOND_HALF);
  ASSERT_EQ(in.restarts.size(), 5u);
  const auto& r = in.restarts[3];  // DIRECT_FREE_BLUE at 22 s, taken by "Yellows"
  EXPECT_EQ(r.command, Referee::DIRECT_FREE_BLUE);
  EXPECT_EQ(r.team, "Yellows");
  EXPECT_EQ(r.colour, Colour::kBlue);
  ASSERT_TRUE(r.has_ball);
  // Latest ball: camera 1 at 22.005 s - 20 ms (the 22.005 frame comes after the referee message).
  EXPECT_NEAR(r.ball_x, ball_x_mm(at(21.985)) * 1e-3, 1e-4);
  EXPECT_NEAR(r.ball_y, -0.5, 1e-6);
  ASSERT_EQ(in.goals.size(), 1u);
  EXPECT_EQ(in.goals[0].team, "Yellows");
  EXPECT_EQ(in.goals[0].yellow_score, 1u);
  EXPECT_EQ(in.goals[0].t_ns, at(15.001));

  std::string text = format_info_text(in);
  EXPECT_NE(text.find("DIRECT_FREE_BLUE (direct free kick, blue Yellows)"), std::string::npos) << text;
  EXPECT_NE(text.find("50.00 Hz"), std::string::npos) << text;
  auto j = info_to_json(in);
  EXPECT_EQ(j["restarts"].size(), 5u);
  EXPECT_EQ(j["counts"]["referee"], 300);
  EXPECT_EQ(j["goals"][0]["team"], "Yellows");
  EXPECT_NEAR(j["duration_s"].get<double>(), 29.995, 1e-9);
}

TEST(LogcutInfo, EmptyAndRefereeOnly) {
  InfoCollector ic;
  EXPECT_EQ(ic.result().messages, 0u);
  EXPECT_NE(format_info_text(ic.result()).find("messages:  0"), std::string::npos);
  Ref r;
  r.command = Referee::PREPARE_PENALTY_YELLOW;
  ic.add(referee(kT0, r));
  auto in = ic.result();
  ASSERT_EQ(in.restarts.size(), 1u);
  EXPECT_FALSE(in.restarts[0].has_ball);
}

}  // namespace
}  // namespace sslkit::logcut
