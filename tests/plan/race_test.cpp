// Who races for the ball (RaceParams::chase): the best `chasers` chase, the goalie covers shots,
// the others hold their slots and cut only near where they stand.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "fk_fixture.hpp"
#include "plan/freekick_planner.hpp"

using namespace sslkit;
using namespace sslkit::plan;

namespace {

// A flat pass from the origin to our robot at (3, 0), with the given opponents.
FkState pass_with(std::initializer_list<Vec2> opponents) {
  FkState s;
  s.n_ours = 2;
  s.ours[0] = fk_test::bot(0, 0, 0);
  s.ours[1] = fk_test::bot(3, 0, 1);
  for (const Vec2& o : opponents) {
    s.theirs[static_cast<std::size_t>(s.n_theirs)] = fk_test::bot(o.x(), o.y(), static_cast<std::uint32_t>(s.n_theirs));
    ++s.n_theirs;
  }
  return s;
}

RaceParams rule(int chasers, double hold_radius = 0.3) {
  RaceParams p;
  p.chase.chasers = chasers;
  p.chase.hold_radius = hold_radius;
  return p;
}

const Kick kPass{{0, 0}, {3, 0}, 5.0, false};

TEST(PlanRace, OnlyTheBestChasersRaceThePass) {
  Field f = Field::division_b();
  // Three opponents 0.45 m off the lane (beyond a 0.3 m hold radius): the two further along
  // have the better slack and chase; the first can only hold and never reaches the lane.
  FkState three = pass_with({{1.0, 0.45}, {1.8, -0.45}, {2.4, 0.45}});
  FkState two = pass_with({{1.8, -0.45}, {2.4, 0.45}});
  RaceResult r3 = pass_race(three, kPass, 1, rule(2), f);
  RaceResult r2 = pass_race(two, kPass, 1, rule(2), f);
  RaceResult all = pass_race(three, kPass, 1, rule(-1), f);
  EXPECT_NEAR(r3.p_success, r2.p_success, 1e-12);
  EXPECT_NEAR(r3.p_intercepted, r2.p_intercepted, 1e-12);
  EXPECT_DOUBLE_EQ(r3.p_intercept[0], 0.0);
  EXPECT_GT(all.p_intercept[0], 0.01);  // everyone chasing: the first one counts too
  EXPECT_GT(all.p_intercepted, r3.p_intercepted + 0.01);
  EXPECT_GT(r3.p_intercepted, 0.05);  // the two chasers still matter
  // One chaser: only the best of the three.
  RaceResult r1 = pass_race(three, kPass, 1, rule(1), f);
  EXPECT_LT(r1.p_intercepted, r3.p_intercepted);
  EXPECT_GT(r1.p_intercept[2], 0.0);
  EXPECT_DOUBLE_EQ(r1.p_intercept[1], 0.0);
}

TEST(PlanRace, AHolderCutsOnlyWithinItsRadius) {
  Field f = Field::division_b();
  const Kick slow{{0, 0}, {3, 0}, 3.0, false};
  // "hold": nobody chases. 0.25 m off the lane (not on it: the hull is 0.11 m) it still cuts.
  FkState near = pass_with({{1.5, 0.25}});
  EXPECT_GT(pass_race(near, slow, 1, rule(0), f).p_intercepted, 0.5);
  // 0.6 m off the lane: a chaser still gets there, a holder does not move that far.
  FkState far = pass_with({{1.5, 0.6}});
  EXPECT_DOUBLE_EQ(pass_race(far, slow, 1, rule(0), f).p_intercepted, 0.0);
  EXPECT_GT(pass_race(far, slow, 1, rule(-1), f).p_intercepted, 0.5);
  // A wider radius reaches it again.
  EXPECT_GT(pass_race(far, slow, 1, rule(0, 0.6), f).p_intercepted, 0.2);
  // A hull on the path blocks whatever the rule.
  FkState on = pass_with({{1.5, 0.05}});
  EXPECT_GT(pass_race(on, slow, 1, rule(0), f).p_intercepted, 0.8);
  // A chaser reaches at least what it would holding.
  for (double off : {0.15, 0.2, 0.25, 0.3}) {
    FkState s = pass_with({{1.5, off}});
    EXPECT_GE(pass_race(s, kPass, 1, rule(1), f).p_intercepted, pass_race(s, kPass, 1, rule(0), f).p_intercepted) << off;
  }
}

TEST(PlanRace, AShotPastAFarSlotHolderIsWorthMoreThanWhenEveryoneChases) {
  Field f = Field::division_b();
  const double gx = f.half_length();
  FkState s;
  s.ball = Vec2(gx - 3.0, 0.3);
  s.n_theirs = 4;
  s.theirs[0] = fk_test::bot(gx - 0.2, -0.3, 0);  // the goalie, off the shot's side
  s.goalie_theirs = 0;
  s.theirs[1] = fk_test::bot(gx - 0.8, 0.69, 1);  // two chasers 0.35 m off the path, late on it
  s.theirs[2] = fk_test::bot(gx - 0.5, -0.01, 2);
  s.theirs[3] = fk_test::bot(gx - 2.2, -0.15, 3);  // a slot holder 0.45 m off it, passed early
  Kick k{s.ball, {gx, 0.35}, 6.5, false};
  RaceResult all = shot_race(s, k, rule(-1), f), two = shot_race(s, k, rule(2), f);
  EXPECT_GT(all.p_intercept[3], 0.01);
  EXPECT_DOUBLE_EQ(two.p_intercept[3], 0.0);
  EXPECT_GT(two.p_success, all.p_success + 0.005);
  EXPECT_GT(two.p_intercept[1], 0.05);  // the chasers still count
  EXPECT_GT(two.p_intercept[2], 0.05);
  // The goalie is no "chaser" but always covers a shot: moving it onto the path costs the goal.
  s.theirs[0].pos = Vec2(gx - 0.15, 0.35);
  EXPECT_LT(shot_race(s, k, rule(0), f).p_success, 0.3 * two.p_success);
}

TEST(PlanRace, TheGoalieHoldsItsGoalOnPasses) {
  Field f = Field::division_b();
  // A pass across the goal mouth 0.7 m out: the goalie (0.2 m deep) does not come out for it
  // unless everyone chases (the race before the chase rule).
  const double gx = f.half_length();
  FkState s;
  s.ball = Vec2(gx - 1.0, 1.5);
  s.n_ours = 2;
  s.ours[0] = fk_test::bot(s.ball.x() - 0.1, s.ball.y(), 0);
  s.ours[1] = fk_test::bot(gx - 0.9, -1.5, 1);
  s.n_theirs = 1;
  s.theirs[0] = fk_test::bot(gx - 0.2, 0.0, 0);
  s.goalie_theirs = 0;
  Kick k{s.ball, s.ours[1].pos, 4.0, false};
  EXPECT_LT(pass_race(s, k, 1, rule(2), f).p_intercepted, 0.01);
  EXPECT_GT(pass_race(s, k, 1, rule(-1), f).p_intercepted, 0.1);
}

TEST(PlanOpponent, RaceRuleFromJsonNamesTheChaseOrTheCount) {
  using nlohmann::json;
  EXPECT_FALSE(OpponentConfig::from_json(json::object(), "t").race.has_value());
  auto rule_of = [](const json& r) { return *OpponentConfig::from_json(json{{"race", r}}, "t").race; };
  EXPECT_EQ(rule_of(json{{"chase", "ball"}}).chasers, 2);
  EXPECT_EQ(rule_of(json{{"chase", "receiver"}}).chasers, 1);
  EXPECT_EQ(rule_of(json{{"chase", "hold"}}).chasers, 0);
  ChaseRule c = rule_of(json{{"chasers", 3}, {"hold_radius", 0.5}});
  EXPECT_EQ(c.chasers, 3);
  EXPECT_DOUBLE_EQ(c.hold_radius, 0.5);
  EXPECT_DOUBLE_EQ(rule_of(json{{"chase", "hold"}}).hold_radius, ChaseRule{}.hold_radius);
  auto error = [](const json& r) {
    try {
      OpponentConfig::from_json(json{{"race", r}}, "opp.json");
    } catch (const DataError& e) {
      return std::string(e.what()) + " (" + e.where() + ")";
    }
    return std::string("no error");
  };
  EXPECT_NE(error(json{{"chase", "everyone"}}).find("race.chase"), std::string::npos);
  EXPECT_NE(error(json{{"chase", "ball"}, {"chasers", 2}}).find("not both"), std::string::npos);
  EXPECT_NE(error(json{{"chasers", 1.5}}).find("race.chasers"), std::string::npos);
  EXPECT_NE(error(json{{"hold_radius", -1}}).find("race.hold_radius"), std::string::npos);
  EXPECT_NE(error(json{{"radius", 1}}).find("unknown field 'radius'"), std::string::npos);
  EXPECT_NE(error(json::array()).find("opp.json: race"), std::string::npos);
}

TEST(PlanOpponent, TheOpponentsRaceRuleReachesTheDomain) {
  // The same shot valued with the planner's rule and with an opponent file saying "hold".
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(fk_test::routines_path(), rules);
  FkState s = fk_test::corner_state(rules.field);
  auto best_shot = [&](const OpponentConfig& opp, RaceParams rp) {
    FreeKickDomain dom(book, opp, rules, SearchOptions{}, rp);
    dom.prepare(s, 0);
    return fk_test::best_first_action(dom, s, [](const Action& a) { return FreeKickDomain::owner_of(a.param) == kShoot; });
  };
  const OpponentConfig plain;
  const OpponentConfig hold = OpponentConfig::from_json(nlohmann::json{{"race", {{"chase", "hold"}}}}, "t");
  const double r = ChaseRule{}.hold_radius;
  double with_file = best_shot(hold, rule(-1)), direct = best_shot(plain, rule(0, r)), all = best_shot(plain, rule(-1));
  EXPECT_DOUBLE_EQ(with_file, direct);  // the file overrides the planner's rule
  EXPECT_GT(direct, all);
}

}  // namespace
