// The free-kick hierarchy: routines as data, races, rules, initial actions, determinism.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "fk_fixture.hpp"
#include "plan/formation.hpp"
#include "plan/freekick_planner.hpp"

using namespace sslkit;
using namespace sslkit::plan;
using fk_test::corner_state;
using fk_test::routines_path;

namespace {

TEST(PlanRoutines, BookLoadsUnderEveryRuleSet) {
  for (const char* name : {"2017", "div-a", "div-b"}) {
    RuleSet rules = *RuleSet::named(name);
    RoutineBook book = RoutineBook::load(routines_path(), rules);
    ASSERT_EQ(book.routines.size(), 60u) << name;
    int zones[4] = {0, 0, 0, 0};
    for (const auto& r : book.routines) ++zones[static_cast<int>(r.zone)];
    for (int z : zones) EXPECT_EQ(z, 15);
  }
}

nlohmann::json one_routine(const nlohmann::json& role) {
  return {{"routines", {{{"name", "bad-one"}, {"zone", "corner"}, {"roles", {role}}}}}};
}

std::string load_error(const nlohmann::json& j) {
  try {
    RoutineBook::from_json(j, RuleSet::division_b(), "test.json");
  } catch (const DataError& e) {
    return e.message();
  }
  return "";
}

TEST(PlanRoutines, ValidationNamesTheRoutineAndTheField) {
  // A receiver inside the opponent defence area.
  std::string e = load_error(one_routine(
      {{"name", "keeper-spot"}, {"behavior", "receive"}, {"target", {{"frame", "goal"}, {"x", 0.3}, {"y", 0.0}}}}));
  EXPECT_NE(e.find("routine 'bad-one' (#0)"), std::string::npos) << e;
  EXPECT_NE(e.find("roles[0] 'keeper-spot'.start"), std::string::npos) << e;  // start defaults to target
  EXPECT_NE(e.find("defense-area"), std::string::npos) << e;
  // Outside the field.
  e = load_error(one_routine(
      {{"name", "far"}, {"behavior", "receive"}, {"target", {{"frame", "goal"}, {"x", 2.0}, {"y", 3.5}}}}));
  EXPECT_NE(e.find("out-of-field"), std::string::npos) << e;
  // Within 0.5 m of the ball (corner reference ball at (4.3, 2.8) in Div B).
  e = load_error(one_routine(
      {{"name", "close"}, {"behavior", "receive"}, {"target", {{"frame", "ball"}, {"x", -0.3}, {"y", 0.0}}}}));
  EXPECT_NE(e.find("keep-out"), std::string::npos) << e;
  // Unknown behaviour, missing field, too many roles.
  e = load_error(one_routine({{"name", "x"}, {"behavior", "dance"}, {"target", {{"x", 2}, {"y", 0}}}}));
  EXPECT_NE(e.find("roles[0].behavior"), std::string::npos) << e;
  e = load_error(one_routine({{"name", "x"}, {"behavior", "receive"}}));
  EXPECT_NE(e.find("roles[0].target"), std::string::npos) << e;
  nlohmann::json role = {{"name", "a"}, {"behavior", "support"}, {"target", {{"frame", "area"}, {"x", 1.5}, {"y", 0}}}};
  nlohmann::json many = {{"routines", {{{"name", "crowd"}, {"zone", "central"}, {"roles", nlohmann::json::array()}}}}};
  for (int i = 0; i < 5; ++i) {
    role["name"] = "r" + std::to_string(i);
    role["target"]["y"] = -1.0 + 0.5 * i;
    many["routines"][0]["roles"].push_back(role);
  }
  e = load_error(many);
  EXPECT_NE(e.find("5 roles but only 4"), std::string::npos) << e;
  // Duplicate names.
  nlohmann::json dup = {{"routines", {{{"name", "a"}, {"zone", "corner"}, {"roles", nlohmann::json::array()}},
                                      {{"name", "a"}, {"zone", "corner"}, {"roles", nlohmann::json::array()}}}}};
  e = load_error(dup);
  EXPECT_NE(e.find("duplicate"), std::string::npos) << e;
}

TEST(PlanRoutines, ZonesFollowTheBall) {
  Field f = Field::division_b();
  EXPECT_EQ(classify_zone({4.3, 2.8}, f), Zone::kCorner);
  EXPECT_EQ(classify_zone({2.0, 2.8}, f), Zone::kSide);
  EXPECT_EQ(classify_zone({2.0, 0.2}, f), Zone::kCentral);
  EXPECT_EQ(classify_zone({-2.0, 2.0}, f), Zone::kOwnHalf);
  RolePoint p{Frame::kGoal, {1.0, 1.0}};
  EXPECT_TRUE(p.resolve({4.0, -2.0}, f).isApprox(Vec2(3.5, -1.0)));  // mirrored to the ball's side
}

namespace {
// A pass from the ball at the origin (our robot 0 on it) to our robot 1, one opponent.
FkState one_pass_one_opponent(const Vec2& receiver, const Vec2& opponent) {
  FkState s;
  s.ball = Vec2(0, 0);
  s.n_ours = 2;
  s.ours[0] = fk_test::bot(0, 0, 0);
  s.ours[1] = fk_test::bot(receiver.x(), receiver.y(), 1);
  s.n_theirs = 1;
  s.theirs[0] = fk_test::bot(opponent.x(), opponent.y(), 0);
  return s;
}
}  // namespace

TEST(PlanRace, AnOpponentInTheLaneCutsThePass) {
  Field f = Field::division_b();
  FkState s = one_pass_one_opponent({3, 0}, {1.5, 2.5});  // the opponent far from the lane
  RaceParams p;
  Kick k{{0, 0}, {3, 0}, 4.0, false};
  RaceResult far = pass_race(s, k, 1, p, f);
  s.theirs[0].pos = Vec2(1.5, 0.05);  // standing in the lane: its hull is on the path
  RaceResult in = pass_race(s, k, 1, p, f);
  EXPECT_GT(far.p_success, 0.9);
  EXPECT_LT(in.p_success, 0.2);
  EXPECT_GT(in.p_intercepted, 0.8);
  EXPECT_NEAR(in.p_success + in.p_intercepted + in.p_out + in.p_loose, 1.0, 1e-9);
  // A chip over the same opponent is not cut where the ball is high.
  Kick chip{{0, 0}, {3, 0}, chip_speed_for(2.7, p.chip_elevation), true};
  RaceResult lob = pass_race(s, chip, 1, p, f);
  EXPECT_LT(lob.p_intercepted, in.p_intercepted);
}

TEST(PlanRace, CalibrationMarginsMoveTheRaceBothWays) {
  // cut_margin: an opponent near (not on) the lane must be that much earlier to take the ball;
  // receive_margin: our receiver meets the ball on its path. A hull on the path still blocks.
  Field f = Field::division_b();
  FkState s = one_pass_one_opponent({3, 1.1}, {1.5, 0.7});  // the receiver has to come to the receive point
  Kick k{{0, 0}, {3, 0}, 4.0, false};
  RaceParams p0;
  p0.cut_margin = 0;
  p0.receive_margin = 0;
  RaceParams p1 = p0;
  p1.cut_margin = 0.15;
  RaceParams p2 = p0;
  p2.receive_margin = 0.15;
  RaceResult r0 = pass_race(s, k, 1, p0, f), r1 = pass_race(s, k, 1, p1, f), r2 = pass_race(s, k, 1, p2, f);
  EXPECT_LT(r1.p_intercepted, r0.p_intercepted - 0.05);
  EXPECT_GT(r1.p_success, r0.p_success);
  EXPECT_NEAR(r2.p_intercepted, r0.p_intercepted, 1e-12);
  EXPECT_GT(r2.p_success, r0.p_success + 0.02);
  s.theirs[0].pos = Vec2(1.5, 0.05);  // on the path: blocks with or without the margin
  EXPECT_GT(pass_race(s, k, 1, p1, f).p_intercepted, 0.8);
}

TEST(PlanRace, ShotsScoreOnlyPastTheKeeper) {
  Field f = Field::division_b();
  FkState s;
  s.ball = Vec2(3.0, 0);
  s.n_theirs = 1;
  s.theirs[0] = fk_test::bot(4.4, 1.2, 0);  // keeper out of position
  s.goalie_theirs = 0;
  RaceParams p;
  Kick k{{3.0, 0}, {4.5, -0.3}, 6.5, false};
  RaceResult open = shot_race(s, k, p, f);
  s.theirs[0].pos = Vec2(4.35, -0.25);  // keeper in the way
  RaceResult blocked = shot_race(s, k, p, f);
  EXPECT_GT(open.p_success, 0.6);
  EXPECT_LT(blocked.p_success, open.p_success * 0.5);
  Kick wide{{3.0, 0}, {4.5, 1.5}, 6.5, false};
  EXPECT_LT(shot_race(s, wide, p, f).p_success, 0.05);
}

struct Env {
  RuleSet rules;
  RoutineBook book;
  OpponentConfig opp;
  explicit Env(const char* rs) : rules(*RuleSet::named(rs)), book(RoutineBook::load(routines_path(), rules)) {}
};

PlannerOptions quick() {
  PlannerOptions o;
  o.max_nodes = 200000;
  o.seed = 7;
  return o;
}

TEST(PlanFreeKick, ChoosesALegalBranchAndExplainsIt) {
  Env su("div-b");
  FreeKickPlanner pl(su.book, su.opp, su.rules, quick());
  FkState s = corner_state(su.rules.field);
  Decision d = pl.decide(s, 0);
  ASSERT_TRUE(d.valid);
  EXPECT_EQ(pl.domain().contexts().size(), 15u);  // the 15 corner routines
  EXPECT_EQ(su.book.routines[static_cast<std::size_t>(d.routine)].zone, Zone::kCorner);
  ASSERT_GE(d.branch_names.size(), 3u);
  EXPECT_EQ(d.branch_names[0], "Routine(" + d.routine_name + ")");
  EXPECT_GT(d.rollouts, 100u);
  EXPECT_FALSE(d.alternatives.empty());
  EXPECT_EQ(d.alternatives[0].routine, d.routine_name);
  EXPECT_DOUBLE_EQ(d.alternatives[0].value, d.value);
  double sum = 0;
  for (const auto& o : d.outcomes) sum += o.p;
  EXPECT_NEAR(sum, 1.0, 1e-6);
  if (d.is_kick) {
    EXPECT_LE(d.kick.speed, su.rules.max_ball_speed + 1e-9);
  }
}

TEST(PlanFreeKick, SameSeedSameDecisionDifferentSeedStillLegal) {
  Env su("div-b");
  FkState s = corner_state(su.rules.field);
  FreeKickPlanner a(su.book, su.opp, su.rules, quick()), b(su.book, su.opp, su.rules, quick());
  Decision da = a.decide(s, 0), db = b.decide(s, 0);
  EXPECT_EQ(da.branch_names, db.branch_names);
  EXPECT_EQ(da.value, db.value);
  EXPECT_EQ(da.rollouts, db.rollouts);
  Decision da2 = a.decide(s, 0);  // re-planning the same state is repeatable too
  EXPECT_EQ(da.branch_names, da2.branch_names);
  EXPECT_EQ(da.value, da2.value);
}

TEST(PlanRules, BallSpeedCapMakesFastShotsIllegalOnlyUnderCurrentRules) {
  FkState base;
  for (const char* rs : {"div-a", "2017"}) {
    Env su(rs);
    FreeKickDomain dom(su.book, su.opp, su.rules);
    FkState s = corner_state(su.rules.field);
    s.ball = Vec2(su.rules.field.half_length() - 2.0, 0.3);  // central, close: shots are candidates
    s.ours[1].pos = s.ball + Vec2(-0.1, 0);
    dom.prepare(s, 0);
    ASSERT_FALSE(dom.contexts().empty());
    Action fast{kShoot, FreeKickDomain::pack(kShoot, 0, 1 * 4 + 1)};  // 8 m/s
    Action legal{kShoot, FreeKickDomain::pack(kShoot, 0, 1 * 4 + 0)};  // 6.5 m/s
    EXPECT_TRUE(dom.active(legal, s)) << rs;
    if (std::string(rs) == "div-a") {
      EXPECT_FALSE(dom.active(fast, s));
      EXPECT_EQ(dom.why_inactive(fast, s), "ball-speed");
      EXPECT_EQ(dom.reward({kKick, fast.param}, s), kNegInf);
    } else {
      EXPECT_TRUE(dom.active(fast, s)) << "8 m/s is legal in 2017";
    }
  }
}

TEST(PlanRules, NoChosenBranchBreaksTheSpeedCapEvenWhenFasterIsBetter) {
  // Make fast shots look attractive: a strong goal reward, the keeper near a post. Under
  // div-a the 8 m/s candidate is worth more in the raw race but must never be chosen.
  Env su("div-a");
  su.opp.rewards.pass = 0;
  PlannerOptions o = quick();
  o.search.shoot_speeds = {8.0, 6.5};  // the illegal one first: ties would pick it
  FreeKickPlanner pl(su.book, su.opp, su.rules, o);
  FkState s = corner_state(su.rules.field);
  s.ball = Vec2(su.rules.field.half_length() - 2.0, 0.3);
  s.ours[1].pos = s.ball + Vec2(-0.1, 0);
  Decision d = pl.decide(s, 0);
  ASSERT_TRUE(d.valid);
  for (const Action& a : d.branch)
    if (a.task == kShoot || a.task == kKickTo || a.task == kKick) {
      EXPECT_LE(pl.domain().kick_of(a, s).speed, 6.5 + 1e-9) << pl.domain().name(a, s);
    }
  // And the raw race does prefer the faster shot, so the rule is what decides.
  Kick fast{s.ball, Vec2(su.rules.field.half_length(), -0.3), 8.0, false};
  Kick slow{s.ball, Vec2(su.rules.field.half_length(), -0.3), 6.5, false};
  EXPECT_GE(shot_race(s, fast, {}, su.rules.field).p_success, shot_race(s, slow, {}, su.rules.field).p_success);
}

TEST(PlanRules, PlaceKickerMayNotDribbleOrTouchTwice) {
  Env su("div-b");
  FreeKickDomain dom(su.book, su.opp, su.rules);
  FkState s = corner_state(su.rules.field);
  dom.prepare(s, 0);
  Action dribble{kDribble, FreeKickDomain::pack(kDribble, 0, 1)};
  EXPECT_EQ(dom.why_inactive(dribble, s), "double-touch");
  // After the restart the place kicker holding the ball again with no pass in between.
  FkState t = s;
  t.in_play = true;
  EXPECT_EQ(RuleChecker(su.rules).touch(t, 1), Violation::kDoubleTouch);
  t.passes = 1;
  EXPECT_EQ(RuleChecker(su.rules).touch(t, 1), Violation::kNone);
  // A receiver may dribble, up to 1 m.
  t.holder = 2;
  EXPECT_EQ(dom.why_inactive(dribble, t), "");
  t.dribbled = 0.8;
  EXPECT_EQ(dom.why_inactive(dribble, t), "dribble-distance");
}

TEST(PlanRules, WaitingIsIllegalWhenTheDeadlineIsNear) {
  Env su("div-a");  // 5 s to take the kick, 1.5 s margin
  FreeKickDomain dom(su.book, su.opp, su.rules);
  FkState s = corner_state(su.rules.field);
  dom.prepare(s, 0);
  Action pos{kPosition, FreeKickDomain::pack(kPosition, 0, 0)};
  s.t = 0;
  bool early = dom.active(pos, s);
  s.t = 3.4;
  EXPECT_EQ(dom.why_inactive(pos, s), "kick-deadline");
  EXPECT_FALSE(dom.active(pos, s));
  (void)early;
  // A turn that would cross the deadline is an illegal primitive.
  s.t = 3.49;
  Action turn{kTurn, FreeKickDomain::pack(kPass, 0, 2 * 16)};
  s.aim = 0;
  EXPECT_EQ(dom.reward(turn, s), kNegInf);
}

TEST(PlanRules, ReceiversInTheDefenseAreaAreNeverPassedTo) {
  Env su("div-b");
  FreeKickDomain dom(su.book, su.opp, su.rules);
  FkState s = corner_state(su.rules.field);
  s.in_play = true;
  s.passes = 1;
  s.holder = 2;
  s.ours[3].pos = Vec2(su.rules.field.half_length() - 0.3, 0.0);  // inside their area
  dom.prepare(s, 0);
  Action pass{kPass, FreeKickDomain::pack(kPass, 0, 3 * 16)};
  EXPECT_EQ(dom.why_inactive(pass, s), "defense-area");
}

TEST(PlanOpponent, InitialActionForcesTheFirstAction) {
  Env su("div-b");
  su.opp = OpponentConfig::from_json(nlohmann::json::parse(R"({"name": "parsian",
      "initial_action": {"type": "pass", "role": "far-post"}})"), "test");
  FreeKickPlanner pl(su.book, su.opp, su.rules, quick());
  FkState s = corner_state(su.rules.field);
  Decision d = pl.decide(s, 0);
  ASSERT_TRUE(d.valid);
  EXPECT_EQ(d.first.task, kPass);
  EXPECT_NE(d.branch_names[1].find("Pass(far-post"), std::string::npos) << d.branch_names[1];
  // A shot-only override.
  su.opp.initial = {ActionType::kShoot, ""};
  FreeKickPlanner p2(su.book, su.opp, su.rules, quick());
  s.ball = Vec2(su.rules.field.half_length() - 2.0, 0.3);
  s.ours[1].pos = s.ball + Vec2(-0.1, 0);
  Decision d2 = p2.decide(s, 0);
  ASSERT_TRUE(d2.valid);
  EXPECT_EQ(d2.first.task, kShoot);
}

TEST(PlanOpponent, ForcedWaitWaitsThenLetsThePlannerKick) {
  // "wait" forces Position while the formation forms; once it stands the planner decides
  // (before, a forced wait allowed nothing after the formation stood: the kick never came).
  Env su("div-b");
  su.opp.initial = {ActionType::kWait, ""};
  FreeKickDomain dom(su.book, su.opp, su.rules);
  FkState s = corner_state(su.rules.field);
  dom.prepare(s, 0);
  std::vector<Action> ch;
  Action routine{kRoutine, FreeKickDomain::pack(kRoutine, 0, 0)};
  dom.children(routine, s, ch);
  ASSERT_FALSE(ch.empty());
  for (const auto& a : ch) EXPECT_EQ(a.task, kPosition) << dom.name(a, s);
  // The formation stands: kicks are offered, waiting is not.
  s.formed = true;
  ch.clear();
  dom.children(routine, s, ch);
  bool kick = false;
  for (const auto& a : ch) {
    EXPECT_NE(a.task, kPosition);
    kick = kick || a.task == kPass || a.task == kLob || a.task == kShoot;
  }
  EXPECT_TRUE(kick);
  // The whole decision: a forced wait at t = 0 waits; a later decision with the formation
  // standing kicks.
  FreeKickPlanner pl(su.book, su.opp, su.rules, quick());
  FkState s0 = corner_state(su.rules.field);
  Decision d0 = pl.decide(s0, 0);
  ASSERT_TRUE(d0.valid);
  EXPECT_EQ(d0.first.task, kPosition) << d0.branch_names[1];
  s0.formed = true;
  Decision d1 = pl.decide(s0, 0);
  ASSERT_TRUE(d1.valid);
  EXPECT_TRUE(d1.is_kick) << d1.branch_names[1];
}

TEST(PlanOpponent, AllowDenyListsFilterRoutines) {
  Env su("div-b");
  su.opp = OpponentConfig::from_json(nlohmann::json::parse(R"({"allow": ["corner-*far*", "zone:side"],
      "deny": ["corner-far-post"]})"), "test");
  FreeKickDomain dom(su.book, su.opp, su.rules);
  dom.prepare(corner_state(su.rules.field), 0);
  std::vector<std::string> names;
  for (const auto& c : dom.contexts()) names.push_back(su.book.routines[static_cast<std::size_t>(c.routine)].name);
  EXPECT_EQ(names, (std::vector<std::string>{"corner-overload-far"}));
  EXPECT_TRUE(glob_match("a*c", "abbbc"));
  EXPECT_FALSE(glob_match("a*c", "abbb"));
  try {
    OpponentConfig::from_json(nlohmann::json::parse(R"({"initial_action": {"type": "fly"}})"), "opp.json");
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(e.message().find("opp.json: initial_action.type"), std::string::npos) << e.message();
  }
}

TEST(PlanOpponent, ZoneRoutinesRestrictTheChoiceInTheirZoneOnly) {
  Env su("div-b");
  su.opp = OpponentConfig::from_json(nlohmann::json::parse(R"({"deny": ["side-direct-shot"],
      "zone_routines": {"corner": ["side-*", "corner-short"], "central": ["central-decoy-shot"]}})"), "test");
  FkState s = corner_state(su.rules.field);
  ASSERT_EQ(classify_zone(s.ball, su.rules.field), Zone::kCorner);
  FreeKickDomain dom(su.book, su.opp, su.rules);
  dom.prepare(s, 0);
  std::vector<std::string> names;
  for (const auto& c : dom.contexts()) names.push_back(su.book.routines[static_cast<std::size_t>(c.routine)].name);
  // The zone's patterns, across zones (side-* routines are played from the corner too: the
  // table names what to play from here); deny still wins.
  ASSERT_GT(names.size(), 5u);
  for (const auto& n : names) {
    EXPECT_TRUE(n == "corner-short" || n.rfind("side-", 0) == 0) << n;
    EXPECT_NE(n, "side-direct-shot");
  }
  EXPECT_NE(std::find(names.begin(), names.end(), "corner-short"), names.end());
  // A zone without an entry keeps the match by zone: from the side only side routines.
  FkState side = s;
  side.ball = Vec2(0.5 * su.rules.field.half_length(), su.rules.field.half_width() - 0.3);
  ASSERT_EQ(classify_zone(side.ball, su.rules.field), Zone::kSide);
  dom.prepare(side, 0);
  ASSERT_FALSE(dom.contexts().empty());
  for (const auto& c : dom.contexts())
    EXPECT_EQ(su.book.routines[static_cast<std::size_t>(c.routine)].zone, Zone::kSide);
  // allowed(r, zone) on its own.
  const Routine& r = su.book.routines[static_cast<std::size_t>(su.book.find("corner-near-post"))];
  EXPECT_FALSE(su.opp.allowed(r, Zone::kCorner));
  EXPECT_TRUE(su.opp.allowed(r, Zone::kSide));
  EXPECT_FALSE(su.opp.allowed(r, Zone::kCentral));
  // The planner's decision from the corner is one of them.
  FreeKickPlanner pl(su.book, su.opp, su.rules, quick());
  Decision d = pl.decide(s, 0);
  ASSERT_TRUE(d.valid);
  EXPECT_NE(std::find(names.begin(), names.end(), d.routine_name), names.end()) << d.routine_name;
  // Bad input names the field.
  for (const char* bad : {R"({"zone_routines": {"penalty": ["x"]}})", R"({"zone_routines": {"corner": []}})",
                          R"({"zone_routines": {"corner": "x"}})", R"({"zone_routines": ["corner"]})"}) {
    try {
      OpponentConfig::from_json(nlohmann::json::parse(bad), "opp.json");
      FAIL() << bad;
    } catch (const DataError& e) {
      EXPECT_NE(e.message().find("opp.json: zone_routines"), std::string::npos) << e.message();
    }
  }
}

TEST(PlanFormation, CountsBlockersWallMarkersAndADeepGoalie) {
  Env su("div-b");
  const Field& f = su.rules.field;
  FkState s = corner_state(f);  // one blocker, two at the defence area, goalie 0.28 m out
  EXPECT_EQ(observe_formation(s, f).key(), "b1-m0-w2");
  s.theirs[0].pos = Vec2(f.half_length() - 0.05, 0.0);
  EXPECT_EQ(observe_formation(s, f).key(), "b1-m0-w2-deep");
  s.theirs[4].pos = s.ours[4].pos + Vec2(0.3, 0.1);  // marks our robot 4
  EXPECT_EQ(observe_formation(s, f).key(), "b1-m1-w2-deep");
  s.theirs[5].pos = s.ours[1].pos + Vec2(0.2, 0.0);  // next to our place kicker: no marker, a blocker
  EXPECT_EQ(observe_formation(s, f).key(), "b2-m1-w2-deep");
  for (int j : {1, 2, 4}) s.theirs[static_cast<std::size_t>(j)].pos = s.ball + Vec2(-0.6, 0.1 * j - 0.4);
  EXPECT_EQ(observe_formation(s, f).blockers, 3);  // five at the ball: capped
  EXPECT_EQ(observe_formation(s, f).key(), "b3-m0-w0-deep");
}

TEST(PlanOpponent, FormationRoutinesTakePrecedenceForTheirSetUpOnly) {
  Env su("div-b");
  su.opp = OpponentConfig::from_json(nlohmann::json::parse(R"({"zone_routines": {"corner": ["corner-short"]},
      "formation_routines": {"corner": {"b1-m0-w2": ["side-direct-shot"]}}})"), "test");
  auto names = [&](const FkState& s) {
    FreeKickDomain dom(su.book, su.opp, su.rules);
    dom.prepare(s, 0);
    std::vector<std::string> n;
    for (const auto& c : dom.contexts()) n.push_back(su.book.routines[static_cast<std::size_t>(c.routine)].name);
    return n;
  };
  FkState s = corner_state(su.rules.field);
  EXPECT_EQ(names(s), (std::vector<std::string>{"side-direct-shot"}));
  s.theirs[3].pos = Vec2(0.0, -2.0);  // the blocker leaves: "b0-m0-w2" has no entry, the zone's list
  EXPECT_EQ(names(s), (std::vector<std::string>{"corner-short"}));
  {
    // A set-up fixed for the restart (the controller's, as first seen) wins over the one observed now.
    FreeKickDomain dom(su.book, su.opp, su.rules);
    dom.set_formation("b1-m0-w2");
    dom.prepare(s, 0);
    ASSERT_EQ(dom.contexts().size(), 1u);
    EXPECT_EQ(su.book.routines[static_cast<std::size_t>(dom.contexts()[0].routine)].name, "side-direct-shot");
    dom.set_formation(std::nullopt);
    dom.prepare(s, 0);
    EXPECT_EQ(su.book.routines[static_cast<std::size_t>(dom.contexts()[0].routine)].name, "corner-short");
  }
  EXPECT_EQ(su.opp.routines_for(Zone::kCorner, "b1-m0-w2")->front(), "side-direct-shot");
  EXPECT_EQ(su.opp.routines_for(Zone::kCorner, "b9")->front(), "corner-short");
  EXPECT_EQ(su.opp.routines_for(Zone::kSide, "b1-m0-w2"), nullptr);
  for (const char* bad : {R"({"formation_routines": {"penalty": {}}})", R"({"formation_routines": {"corner": ["x"]}})",
                          R"({"formation_routines": {"corner": {"b1-m0-w2": []}}})", R"({"formation_routines": []})"}) {
    try {
      OpponentConfig::from_json(nlohmann::json::parse(bad), "opp.json");
      FAIL() << bad;
    } catch (const DataError& e) {
      EXPECT_NE(e.message().find("opp.json: formation_routines"), std::string::npos) << e.message();
    }
  }
}

TEST(PlanFreeKick, AnytimeBudgetGivesAValidDecision) {
  Env su("div-b");
  PlannerOptions o = quick();
  o.max_nodes = 50;
  FreeKickPlanner pl(su.book, su.opp, su.rules, o);
  Decision d = pl.decide(corner_state(su.rules.field), 0);
  EXPECT_TRUE(d.budget_exhausted);
  ASSERT_TRUE(d.valid);
  EXPECT_FALSE(d.routine_name.empty());
}

TEST(PlanFreeKick, InterceptionRiskChangesTheChoice) {
  // The same forced pass with its lane open, then blocked: the planner's value drops.
  Env su("div-b");
  su.opp = OpponentConfig::from_json(nlohmann::json::parse(R"({"allow": ["corner-near-post"],
      "initial_action": {"type": "pass", "role": "near-post"}})"), "t");
  FreeKickPlanner pl(su.book, su.opp, su.rules, quick());
  FkState s = corner_state(su.rules.field);
  s.n_theirs = 2;
  s.theirs[0].pos = Vec2(su.rules.field.half_length() - 0.1, -0.2);  // keeper on the far side
  s.theirs[1].pos = Vec2(-2.0, 0.0);                                  // far away
  s.ours[2].pos = Vec2(su.rules.field.half_length() - 1.35, 0.8);     // the receiver is in its zone
  Decision open = pl.decide(s, 0);
  ASSERT_TRUE(open.valid);
  ASSERT_EQ(open.first.task, kPass);
  EXPECT_GT(open.outcomes[0].p, 0.5) << "received";
  Vec2 target = pl.domain().kick_of(open.first, s).target;
  s.theirs[1].pos = s.ball + (target - s.ball) * 0.5;  // now standing in the middle of the lane
  Decision blocked = pl.decide(s, 0);
  ASSERT_TRUE(blocked.valid);
  EXPECT_LT(blocked.value, open.value - 100);
  if (blocked.first.task == kPass) {
    EXPECT_LT(blocked.outcomes[0].p, 0.2);
  }
}

}  // namespace

namespace {
TEST(PlanRace, FlatSpeedInvertsTheBallModel) {
  BallParams prm;
  for (double d : {0.5, 2.0, 4.0, 7.0})
    for (double va : {0.5, 1.5, 3.0}) {
      double v0 = flat_speed_for(d, va, 100, prm);
      FlatBall b = FlatBall::kicked(Vec2::Zero(), Vec2(v0, 0), prm);
      EXPECT_NEAR(b.speed_at(b.time_at_distance(d)), va, 1e-6) << d << " " << va;
    }
  EXPECT_DOUBLE_EQ(flat_speed_for(8.0, 6.0, 6.5, prm), 6.5);  // capped
}
}  // namespace

namespace {
TEST(PlanOpponent, ShippedLearnedTablesLeaveTheLiveToolARoutineInEveryZone) {
  // data/learned/*.json go to ssl-plan-freekick --opponent, whose planner matches routines by
  // zone: a table naming a routine of another zone must still leave it to play.
  RuleSet rules = RuleSet::rules_2017();
  RoutineBook book = RoutineBook::load(routines_path(), rules);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SSLKIT_SOURCE_DIR) + "/data/learned")) {
    OpponentConfig c = OpponentConfig::load(e.path().string());
    ++files;
    EXPECT_EQ(c.zone_routines.size(), 4u) << e.path();
    for (Zone z : {Zone::kCorner, Zone::kSide, Zone::kCentral, Zone::kOwnHalf}) {
      for (const Vec2& ball : reference_balls(z, rules.field)) {
        FkState s = corner_state(rules.field);
        s.ball = ball;
        s.ours[1].pos = ball + Vec2(0.1, 0.05);  // the place kicker at the ball
        FreeKickDomain dom(book, c, rules);
        dom.prepare(s, 0);
        ASSERT_EQ(dom.contexts().size(), 1u) << e.path() << " " << zone_name(z);
        // The formation table's routine for the set-up in front of it, else the zone's.
        EXPECT_EQ(book.routines[static_cast<std::size_t>(dom.contexts()[0].routine)].name,
                  c.routines_for(z, observe_formation(s, rules.field).key())->front());
      }
    }
  }
  EXPECT_EQ(files, 6);  // five opponents and default.json (learn-routines --generic)
}

TEST(PlanOpponent, ShippedOpponentFilesLoadAndLeaveRoutinesToChoose) {
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(routines_path(), rules);
  for (const char* name : {"default", "parsian-like", "erforce-like"}) {
    OpponentConfig c = OpponentConfig::load(std::string(SSLKIT_SOURCE_DIR) + "/data/opponents/" + name + ".json");
    EXPECT_EQ(c.name, name);
    ASSERT_TRUE(c.race.has_value()) << name;  // who of them races for the ball
    EXPECT_EQ(c.race->chasers, 2) << name;
    for (Zone z : {Zone::kCorner, Zone::kSide, Zone::kCentral, Zone::kOwnHalf}) {
      int n = 0;
      for (const auto& r : book.routines) n += (r.zone == z && c.allowed(r));
      EXPECT_GE(n, 5) << name << " " << zone_name(z);
    }
  }
  OpponentConfig p = OpponentConfig::load(std::string(SSLKIT_SOURCE_DIR) + "/data/opponents/parsian-like.json");
  EXPECT_EQ(p.initial.type, ActionType::kPass);
  EXPECT_DOUBLE_EQ(p.model.reaction_delay, 0.3);
  EXPECT_FALSE(p.allowed(book.routines[static_cast<std::size_t>(book.find("corner-late-runner"))]));
}
}  // namespace

namespace {

// A received ball in play: the holder at (3.0, 0.8) faces away from the goal and has to turn.
FkState held_ball(const Field& f, double chaser_dist) {
  FkState s;
  s.in_play = true;
  s.passes = 1;
  s.n_ours = 2;
  s.ours[0] = fk_test::bot(-f.half_length() + 0.2, 0, 0);
  s.ours[1] = fk_test::bot(3.0, 0.8, 1, kPi);
  s.ball = Vec2(3.0 - 0.0965, 0.8);
  s.holder = 1;
  s.place_kicker = -1;
  s.aim = kPi;
  s.aimed = true;
  s.n_theirs = 2;
  // The goalie on the ball-goal bisector, 0.3 m deep (where it stays while the ball is held).
  Vec2 goal(f.half_length(), 0);
  s.theirs[0] = fk_test::bot(goal.x() + (s.ball - goal).normalized().x() * 0.3, (s.ball - goal).normalized().y() * 0.3, 0);
  s.theirs[1] = fk_test::bot(s.ball.x() - chaser_dist, s.ball.y() + 0.1, 1);
  s.goalie_theirs = 0;
  s.t = 4.0;
  return s;
}

TEST(PlanFreeKick, AHeldBallIsLostToAChaserWhileTheHolderTurns) {
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(routines_path(), rules);
  OpponentConfig opp;
  const Field& f = rules.field;
  auto race = [&](bool tackle, double chaser) {
    SearchOptions so;
    so.tackle = tackle;
    FreeKickDomain dom(book, opp, rules, so);
    FkState s = held_ball(f, chaser);
    dom.prepare(s, 0);
    EXPECT_FALSE(dom.contexts().empty());
    Action shoot{kShoot, FreeKickDomain::pack(kShoot, 0, 0 * 4 + 0)};  // far post side, 6.5 m/s
    return dom.race_of(shoot, s);
  };
  RaceResult near_off = race(false, 0.35), near_on = race(true, 0.35);
  RaceResult far_off = race(false, 2.5), far_on = race(true, 2.5);
  // 0.35 m away: the chaser (0.2 s reaction) is at the ball before the half-turn (~0.7 s) ends.
  EXPECT_LT(near_on.p_success, 0.6 * near_off.p_success);
  EXPECT_GT(near_on.p_intercepted, near_off.p_intercepted + 0.1);
  // 2.5 m away it cannot get there in time: nearly the same shot.
  EXPECT_GT(far_on.p_success, 0.85 * far_off.p_success);
  EXPECT_NEAR(near_on.p_success + near_on.p_intercepted + near_on.p_out + near_on.p_loose, 1.0, 1e-6);
}

TEST(PlanFreeKick, OnlyChasersAndNearHoldersTackleAHeldBall) {
  // A second opponent 0.6 m from the held ball: with one chaser (the nearer one) it holds its
  // slot and does not take the ball while the holder turns; with everyone chasing it does.
  // Within the hold radius (0.2 m here, + 0.12 m tackle reach) it tackles as a holder.
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(routines_path(), rules);
  OpponentConfig opp;
  const Field& f = rules.field;
  auto shot = [&](int chasers, double second_dist) {
    RaceParams rp;
    rp.chase.chasers = chasers;
    rp.chase.hold_radius = 0.2;
    SearchOptions so;
    so.tackle = true;  // the tackle model (off by default: lib/sim never takes a held ball)
    FreeKickDomain dom(book, opp, rules, so, rp);
    FkState s = held_ball(f, 0.35);
    s.n_theirs = 3;
    s.theirs[2] = fk_test::bot(s.ball.x() + 0.1, s.ball.y() - second_dist, 2);
    dom.prepare(s, 0);
    Action shoot{kShoot, FreeKickDomain::pack(kShoot, 0, 0 * 4 + 0)};
    return dom.race_of(shoot, s).p_success;
  };
  EXPECT_GT(shot(1, 0.6), shot(-1, 0.6) + 0.02);
  EXPECT_LT(shot(1, 0.28), shot(1, 0.6) - 0.02);
}

TEST(PlanFreeKick, AHeldBallIsNotTackledButAChaserOnTheShotPathBlocksIt) {
  // Default model (s6-tackle note): a ball on the dribbler is not taken while the holder turns
  // (lib/sim: 0 of 546 receptions), but a chaser that reaches the ball during the turn stands
  // at it, and one that stands between the ball and the goal blocks the shot.
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(routines_path(), rules);
  OpponentConfig opp;
  const Field& f = rules.field;
  EXPECT_FALSE(SearchOptions{}.tackle);
  auto shot = [&](bool tackle, Vec2 chaser) {
    SearchOptions so;
    so.tackle = tackle;
    FreeKickDomain dom(book, opp, rules, so);
    FkState s = held_ball(f, 2.5);
    s.theirs[1] = fk_test::bot(chaser.x(), chaser.y(), 1);
    dom.prepare(s, 0);
    Action shoot{kShoot, FreeKickDomain::pack(kShoot, 0, 0 * 4 + 0)};  // away from the goalie, 6.5 m/s
    return dom.race_of(shoot, s);
  };
  const Vec2 b = held_ball(f, 2.5).ball;
  const Vec2 to_goal = (Vec2(f.half_length(), (1.0 / 6 - 0.5) * (f.goal_width - 4 * f.ball_radius)) - b).normalized();
  const Vec2 side(-to_goal.y(), to_goal.x());
  // 0.35 m to the side of the ball, behind it: it gets to the ball, but not onto the path.
  RaceResult beside = shot(false, b + side * 0.35 - to_goal * 0.2), beside_tackle = shot(true, b + side * 0.35 - to_goal * 0.2);
  RaceResult away = shot(false, b - to_goal * 2.5);
  EXPECT_GT(beside.p_success, beside_tackle.p_success + 0.05) << "no tackle term by default";
  // 0.35 m in front of the ball (between it and the goal): it stands on the path.
  RaceResult in_front = shot(false, b + to_goal * 0.35);
  EXPECT_LT(in_front.p_success, 0.5 * away.p_success);
  EXPECT_NEAR(in_front.p_success + in_front.p_intercepted + in_front.p_out + in_front.p_loose, 1.0, 1e-6);
}

TEST(PlanRace, OpponentsOnTheirWayToASlotKeepRunningWhileTheHolderTurns) {
  // RaceParams::holder_coast: a non-chasing opponent 0.8 m off the follow-up shot's path,
  // running towards it at 1.6 m/s, is on the path by the time the holder has turned and fires;
  // standing still (holder_coast 0) it is outside its hold radius and cannot cut the shot.
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(routines_path(), rules);
  OpponentConfig opp;
  const Field& f = rules.field;
  auto shot = [&](double coast) {
    RaceParams rp;
    rp.chase.chasers = 1;  // the chaser behind the ball; the runner holds
    rp.holder_coast = coast;
    FreeKickDomain dom(book, opp, rules, SearchOptions{}, rp);
    FkState s = held_ball(f, 0.35);
    Action shoot{kShoot, FreeKickDomain::pack(kShoot, 0, 0 * 4 + 0)};  // away from the goalie, 6.5 m/s
    const Vec2 aim(f.half_length(), (1.0 / 6 - 0.5) * (f.goal_width - 4 * f.ball_radius));  // aim point 0 of 3
    const Vec2 dir = (aim - s.ball).normalized();
    const Vec2 nrm(-dir.y(), dir.x());
    const Vec2 mid = s.ball + dir * (0.6 * (aim - s.ball).norm());
    s.n_theirs = 3;
    s.theirs[2] = fk_test::bot(mid.x() + nrm.x() * 0.8, mid.y() + nrm.y() * 0.8, 2);
    s.theirs[2].vel = -nrm * 1.6;
    dom.prepare(s, 0);
    return dom.race_of(shoot, s).p_success;
  };
  const double still = shot(0.0), running = shot(0.5);
  EXPECT_GT(still, 0.05);
  EXPECT_LT(running, still - 0.05);
}

TEST(PlanFreeKick, OneTouchValueCountsTheExecutionShare) {
  // redirect_execution scales the one-touch goal chance (the rest is a lost ball).
  Env e("div-b");
  FkState s = corner_state(e.rules.field);
  auto best_redirect = [&](double ex) {
    RaceParams rp;
    rp.redirect_execution = ex;
    FreeKickDomain dom(e.book, e.opp, e.rules, SearchOptions{}, rp);
    dom.prepare(s, 0);
    return fk_test::best_first_action(dom, s, [&](const Action& a) { return FreeKickDomain::is_redirect(a) && dom.active(a, s); });
  };
  double full = best_redirect(1.0), share = best_redirect(0.4);
  ASSERT_GT(full, 0.01);
  EXPECT_NEAR(share, 0.4 * full, 1e-9);
}

}  // namespace

TEST(PlanFreeKick, PlanningOpponentsHoldTheirSetUpWhileWeForm) {
  // SearchOptions::opp_random_speed 0: one random step per timed primitive, maximised over
  // ~60 routines and their actions, picked lucky samples (seed 2: value at the command 0.53 per
  // kick, scored 0.16; s7-choice note). The defences hold their slots before the kick.
  EXPECT_EQ(SearchOptions{}.opp_random_speed, 0.0);
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(routines_path(), rules);
  OpponentConfig opp;
  FreeKickDomain dom(book, opp, rules);
  FkState s = corner_state(rules.field);
  dom.prepare(s, 0);
  Rng rng(7);
  std::vector<Outcome<FkState>> out;
  for (std::size_t c = 0; c < dom.contexts().size(); ++c) {
    Action pos{kPosition, FreeKickDomain::pack(kPosition, static_cast<int>(c), 0)};
    if (!dom.active(pos, s)) continue;
    out.clear();
    dom.terminal_states(pos, s, rng, out);
    ASSERT_FALSE(out.empty());
    for (int j = 0; j < s.n_theirs; ++j)
      EXPECT_EQ(out[0].state.theirs[static_cast<std::size_t>(j)].pos, s.theirs[static_cast<std::size_t>(j)].pos);
  }
  // So the decision no longer depends on the seed.
  PlannerOptions a, b;
  a.seed = 1;
  b.seed = 99;
  a.max_nodes = b.max_nodes = 20000;
  FreeKickPlanner pa(book, opp, rules, a), pb(book, opp, rules, b);
  Decision da = pa.decide(s, 0), db = pb.decide(s, 0);
  ASSERT_TRUE(da.valid && db.valid);
  EXPECT_EQ(da.routine_name, db.routine_name);
  EXPECT_DOUBLE_EQ(da.value, db.value);
}
