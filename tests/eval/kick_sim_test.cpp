#include "eval/kick_sim.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "eval/defense_model.hpp"
#include "eval/model_defender.hpp"

namespace sslkit::eval {
namespace {

TEST(EvalKickSim, ClassifyMapsRefereeOutcomes) {
  KickTrace none, shot, saved, fast;
  shot.shot = true;
  shot.shot_origin = {3, 1};
  saved = shot;
  saved.since_shot_defender_touch = true;
  fast.too_fast = true;
  EXPECT_EQ(classify(sim::Outcome::kGoal, shot).outcome, Outcome::kGoal);
  EXPECT_EQ(classify(sim::Outcome::kGoal, shot).shot_origin, Vec2(3, 1));
  EXPECT_EQ(classify(sim::Outcome::kGoal, fast).outcome, Outcome::kRuleViolation);  // speed cap first
  EXPECT_EQ(classify(sim::Outcome::kInvalidGoal, shot).outcome, Outcome::kRuleViolation);
  EXPECT_EQ(classify(sim::Outcome::kDoubleTouch, none).outcome, Outcome::kRuleViolation);
  EXPECT_EQ(classify(sim::Outcome::kPossessionLost, none).outcome, Outcome::kIntercepted);
  EXPECT_EQ(classify(sim::Outcome::kPossessionLost, shot).outcome, Outcome::kSaved);
  EXPECT_EQ(classify(sim::Outcome::kBallOut, shot).outcome, Outcome::kOut);    // missed
  EXPECT_EQ(classify(sim::Outcome::kBallOut, saved).outcome, Outcome::kSaved); // deflected out
  EXPECT_EQ(classify(sim::Outcome::kBallOut, none).outcome, Outcome::kOut);
  EXPECT_EQ(classify(sim::Outcome::kTimeout, none).outcome, Outcome::kTimeout);
  EXPECT_EQ(classify(sim::Outcome::kPlacementFailed, none).outcome, Outcome::kTimeout);
  EXPECT_FALSE(classify(sim::Outcome::kTimeout, none).shot_origin.has_value());
}

TEST(EvalKickSim, TraceSeesShotsAndSpeedViolations) {
  sim::WorldConfig wc;
  wc.rules = RuleSet::rules_2017();
  wc.cap_kick_to_rules = false;
  auto kick = [&](Vec2 robot, double heading, double speed) {
    sim::World w(wc);
    int r = w.add_robot(sim::TeamColor::kBlue, 0, robot, heading);
    const auto& spec = w.robot(r);
    w.teleport_ball(Vec3(robot.x() + std::cos(heading) * (spec.spec->center_to_dribbler + 0.022),
                         robot.y() + std::sin(heading) * (spec.spec->center_to_dribbler + 0.022), 0));
    sim::SimCommand c = sim::SimCommand::local({0.2, 0}, 0);
    c.kick_speed = speed;
    w.set_command(r, c);
    KickTrace tr;
    for (int i = 0; i < 100; ++i) {
      w.step();
      trace_step(w, wc.rules.max_ball_speed, tr);
    }
    return tr;
  };
  KickTrace at_goal = kick({2.5, 0.2}, 0.0, 6.0);
  EXPECT_TRUE(at_goal.shot);
  EXPECT_FALSE(at_goal.too_fast);
  EXPECT_NEAR(at_goal.shot_origin.x(), 2.6, 0.1);
  KickTrace wide = kick({2.5, 0.2}, 1.2, 6.0);  // towards the touch line
  EXPECT_FALSE(wide.shot);
  wc.rules = RuleSet::division_b();
  KickTrace hard = kick({2.5, 0.2}, 0.0, 7.5);  // over today's cap of 6.5 m/s
  EXPECT_TRUE(hard.too_fast);
  EXPECT_FALSE(kick({2.5, 0.2}, 0.0, 6.4).too_fast);
}

TEST(EvalKickSim, DefendersStandOnTheirModelSlotsLegally) {
  for (const auto& opp : load_opponents({})) {
    sim::WorldConfig wc;
    wc.rules = RuleSet::rules_2017();
    sim::World w(wc);
    sim::RefereeConfig rc;
    rc.rules = wc.rules;
    sim::RefereeModel ref(rc);
    Rng rng(4);
    sim::FreeKickSetup fs;
    fs.ball = {2.0, 1.5};
    sim::setup_free_kick(w, ref, fs, rng);
    place_defenders(w, ref, sim::TeamColor::kYellow, opp.model, 99);
    int yellow = 0;
    for (const auto& r : w.robots()) {
      if (r.team != sim::TeamColor::kYellow) continue;
      ++yellow;
      EXPECT_GE((r.pos - fs.ball).norm(), wc.rules.defender_distance) << opp.name;
      EXPECT_TRUE(w.field().in_field(r.pos)) << opp.name;
    }
    EXPECT_EQ(yellow, 6);
  }
}

TEST(EvalKickSim, PrimitiveKicksAreDeterministicAndPlannerSaysWhatIsMissing) {
  BatchConfig cfg;
  cfg.seed = 3;
  cfg.kicks = 4;
  cfg.opponents = load_opponents({"builtin:zonal"});
  cfg.policies = Policy::parse_list("primitive");
  auto factory = make_kick_simulator(cfg, {});
  Report a = run_batch(cfg, factory, {2, {}, false});
  Report b = run_batch(cfg, factory, {1, {}, false});
  EXPECT_EQ(report_json_text(a), report_json_text(b));
  ASSERT_EQ(a.cells.size(), 1u);
  EXPECT_EQ(a.cells[0].kicks.size(), 4u);
  KickSimSettings full;
  full.full_chain = true;
  EXPECT_THROW(make_kick_simulator(cfg, full), UsageError);
}

}  // namespace
}  // namespace sslkit::eval

#include "eval/batch.hpp"

namespace sslkit::eval {
namespace {
TEST(EvalKickSim, PlannerPoliciesRunDeterministically) {
  BatchOptions o;
  o.opponents = {"builtin:deep-goalie"};
  o.kicks = 2;
  o.policies = "planner,fixed:" + std::string("__missing__");
  o.fast = true;
  o.progress = false;
  EXPECT_THROW(run_evaluation(o), UsageError);  // unknown routine, before any kick
  o.policies = "planner,random";
  o.threads = 1;
  std::string a = report_json_text(run_evaluation(o));
  o.threads = 2;
  EXPECT_EQ(a, report_json_text(run_evaluation(o)));
}
}  // namespace
}  // namespace sslkit::eval
