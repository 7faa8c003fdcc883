#include "sim/referee.hpp"

#include <gtest/gtest.h>

#include "sim/episode.hpp"
#include "ssl_gc_game_event.pb.h"
#include "ssl_gc_referee_message.pb.h"

namespace sslkit::sim {

namespace {

EpisodeConfig cfg_b(TeamColor kicking = TeamColor::kBlue) {
  EpisodeConfig c;
  c.world.rules = RuleSet::division_b();
  c.world.start_time = 1.7e9;
  c.referee.rules = c.world.rules;
  c.referee.kicking_team = kicking;
  c.referee.stop_duration = 0.5;
  return c;
}

bool has_event(const Referee& r, GameEvent::Type t) {
  for (const auto& e : r.game_events())
    if (e.type() == t) return true;
  return false;
}

}  // namespace

TEST(SimReferee, StopThenFreeKickWithRealMessages) {
  auto c = cfg_b();
  Episode ep(c, make_idle(), make_idle());
  ep.world().teleport_ball({0.5, 0.5, 0});
  ep.step();
  Referee msg;
  ASSERT_TRUE(ep.referee().poll(ep.world().time(), &msg));
  EXPECT_TRUE(msg.IsInitialized());
  EXPECT_EQ(msg.command(), Referee::STOP);
  EXPECT_EQ(msg.next_command(), Referee::DIRECT_FREE_BLUE);
  EXPECT_EQ(msg.command_counter(), 1u);
  EXPECT_EQ(msg.stage(), Referee::NORMAL_FIRST_HALF);
  EXPECT_NEAR(static_cast<double>(msg.packet_timestamp()) * 1e-6, 1.7e9, 0.01);
  EXPECT_FALSE(ep.referee().poll(ep.world().time() + 0.01, &msg));  // not due yet
  std::uint64_t stop_ts = msg.command_timestamp();
  while (ep.referee().phase() == RefPhase::kStop) ep.step();
  ASSERT_TRUE(ep.referee().poll(ep.world().time(), &msg));  // new command: at once
  EXPECT_EQ(msg.command(), Referee::DIRECT_FREE_BLUE);
  EXPECT_EQ(msg.command_counter(), 2u);
  EXPECT_GT(msg.command_timestamp(), stop_ts);
  EXPECT_NEAR(static_cast<double>(msg.current_action_time_remaining()) * 1e-6, 10.0, 0.01);  // div B
  EXPECT_EQ(msg.yellow().max_allowed_bots(), 6u);
  std::string bytes;
  ASSERT_TRUE(msg.SerializeToString(&bytes));
  Referee back;
  ASSERT_TRUE(back.ParseFromString(bytes));
  EXPECT_EQ(back.command_counter(), 2u);
}

TEST(SimReferee, BallInPlayAfterFiveCentimetresOrTheTimeLimit) {
  auto c = cfg_b();
  c.referee.episode_timeout = 12.0;
  Episode ep(c, make_idle(), make_idle());
  ep.world().teleport_ball({0, 0, 0});
  while (ep.referee().phase() != RefPhase::kFreeKick) ep.step();
  double t_fk = ep.world().time();
  for (int i = 0; i < 100; ++i) ep.step();
  EXPECT_EQ(ep.referee().phase(), RefPhase::kFreeKick);
  ep.world().teleport_ball({0.06, 0, 0});
  ep.step();
  EXPECT_TRUE(ep.referee().ball_in_play());
  // Untouched: in play after the rule set's 10 s (div B), then the episode times out.
  Episode ep2(c, make_idle(), make_idle());
  while (!ep2.referee().ball_in_play()) ep2.step();
  EXPECT_NEAR(ep2.referee().in_play_time() - ep2.referee().free_kick_time(), 10.0, 0.002);
  auto r = ep2.run();
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  (void)t_fk;
}

TEST(SimReferee, GoalFromAKickCountsAndIsReported) {
  auto c = cfg_b();
  Episode ep(c, make_attacker(), make_idle());
  // Blue attacks the right goal (blue on the negative half).
  ep.world().teleport_ball({2.5, 0.2, 0});
  ep.world().add_robot(TeamColor::kBlue, 0, {2.0, 0.0}, 0);
  auto r = ep.run();
  EXPECT_EQ(r.outcome, Outcome::kGoal);
  EXPECT_EQ(r.score_blue, 1u);
  Referee msg;
  ep.referee().fill(ep.world().time(), &msg);
  EXPECT_EQ(msg.command(), Referee::STOP);
  EXPECT_EQ(msg.blue().score(), 1u);
  ASSERT_TRUE(has_event(msg, GameEvent::GOAL));
  for (const auto& e : msg.game_events())
    if (e.type() == GameEvent::GOAL) {
      EXPECT_EQ(e.goal().by_team(), BLUE);
      EXPECT_EQ(e.goal().kicking_bot(), 0u);
      EXPECT_GT(e.goal().location().x(), 4.5f);  // metres
    }
}

TEST(SimReferee, ChippedGoalIsInvalidAndBallOutIsReported) {
  auto c = cfg_b();
  c.world.rules.max_ball_speed = 8.0;
  Episode ep(c, make_idle(), make_idle());
  World& w = ep.world();
  int k = w.add_robot(TeamColor::kBlue, 0, {3.0, 0.0}, 0);
  w.teleport_ball({3.0 + 0.075 + 0.0215 + 0.002, 0, 0});
  while (ep.referee().phase() != RefPhase::kFreeKick) ep.step();
  SimCommand chip;
  chip.kick_speed = 3.0;
  chip.kick_angle = kPi / 4;
  w.set_command(k, chip);
  ep.step();
  w.set_command(k, SimCommand::stop());
  auto r = ep.run();
  EXPECT_EQ(r.outcome, Outcome::kInvalidGoal);
  Referee msg;
  ep.referee().fill(w.time(), &msg);
  EXPECT_TRUE(has_event(msg, GameEvent::INVALID_GOAL));
  EXPECT_EQ(msg.blue().score(), 0u);

  Episode out(cfg_b(), make_idle(), make_idle());
  int q = out.world().add_robot(TeamColor::kBlue, 1, {0.0, 2.0}, kPi / 2);
  out.world().teleport_ball({0.0, 2.0 + 0.075 + 0.0215 + 0.002, 0});
  while (out.referee().phase() != RefPhase::kFreeKick) out.step();
  SimCommand kick;
  kick.kick_speed = 3.0;
  out.world().set_command(q, kick);
  auto ro = out.run();
  EXPECT_EQ(ro.outcome, Outcome::kBallOut);
  out.referee().fill(out.world().time(), &msg);
  ASSERT_TRUE(has_event(msg, GameEvent::BALL_LEFT_FIELD_TOUCH_LINE));
  EXPECT_EQ(msg.game_events(0).ball_left_field_touch_line().by_team(), BLUE);
}

TEST(SimReferee, PlacementThenFreeKick) {
  auto c = cfg_b(TeamColor::kYellow);
  c.referee.placement = true;
  c.referee.placement_target = Vec2(-1.0, -0.5);
  Episode ep(c, make_idle(), make_attacker());
  ep.world().teleport_ball({-0.2, 0.2, 0});
  ep.world().add_robot(TeamColor::kYellow, 0, {0.3, 0.6}, 0);
  bool saw_placement = false, saw_success = false;
  while (ep.step() && ep.referee().phase() != RefPhase::kFreeKick) {
    Referee msg;
    if (!ep.referee().poll(ep.world().time(), &msg)) continue;
    if (msg.command() == Referee::BALL_PLACEMENT_YELLOW) {
      saw_placement = true;
      EXPECT_FLOAT_EQ(msg.designated_position().x(), -1000.0f);
      EXPECT_EQ(msg.next_command(), Referee::DIRECT_FREE_YELLOW);
    }
    saw_success |= has_event(msg, GameEvent::PLACEMENT_SUCCEEDED);
  }
  EXPECT_TRUE(saw_placement);
  EXPECT_TRUE(saw_success);
  ASSERT_EQ(ep.referee().phase(), RefPhase::kFreeKick);
  EXPECT_LT((ep.world().ball().pos.head<2>() - Vec2(-1.0, -0.5)).norm(), 0.15);
}

TEST(SimEpisode, FullFreeKickIsDeterministic) {
  auto run = [](std::uint64_t seed) {
    auto c = cfg_b();
    Episode ep(c, make_attacker(), make_defender());
    Rng rng(seed);
    setup_free_kick(ep.world(), ep.referee(), {TeamColor::kBlue, {1.0, -1.0}, 6, 6, 0.3}, rng);
    return std::make_pair(ep.run(), ep.world().ball().pos);
  };
  auto [a, pa] = run(3);
  auto [b, pb] = run(3);
  EXPECT_NE(a.outcome, Outcome::kNone);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(pa, pb);
  EXPECT_GT(a.time_to_kick, 0);
}

}  // namespace sslkit::sim
