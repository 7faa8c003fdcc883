// The anytime answer of the free-kick planner (issue #6: "a valid command after 1 ms"): with a
// wall-time budget, however small, decide_within() returns a legal command, the search stops,
// and with a budget that never binds the decision is the unbudgeted one. No timing is asserted
// (the benchmark bench_plan BM_Anytime measures it): a zero budget and node budgets make the
// stop deterministic; the 0.1 ms and 1 ms cases check validity only.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fk_fixture.hpp"
#include "plan/freekick_planner.hpp"

using namespace sslkit;
using namespace sslkit::plan;
using fk_test::corner_state;
using fk_test::routines_path;

namespace {

struct Env {
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(routines_path(), rules);
  OpponentConfig opp;
};

PlannerOptions all60() {
  PlannerOptions o;
  o.search.match_zone = false;  // all 60 routines, as in the bar
  o.seed = 3;
  return o;
}

// A central free kick 2 m in front of their area, place kicker behind the ball.
FkState central(const Field& f) {
  FkState s = corner_state(f);
  s.ball = Vec2(f.half_length() - 3.0, 0.4);
  s.ours[1].pos = s.ball + Vec2(-0.1, 0);
  s.aim = 0;
  return s;
}

void expect_same(const Decision& a, const Decision& b) {
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.routine_name, b.routine_name);
  EXPECT_EQ(a.branch_names, b.branch_names);
  EXPECT_EQ(a.value, b.value);
  ASSERT_EQ(a.alternatives.size(), b.alternatives.size());
  for (std::size_t i = 0; i < a.alternatives.size(); ++i) {
    EXPECT_EQ(a.alternatives[i].routine, b.alternatives[i].routine);
    EXPECT_EQ(a.alternatives[i].value, b.alternatives[i].value);
  }
}

TEST(PlanAnytime, TinyBudgetsStillGiveALegalCommand) {
  Env e;
  FreeKickPlanner pl(e.book, e.opp, e.rules, all60());
  for (const FkState& s : {corner_state(e.rules.field), central(e.rules.field)}) {
    const Decision full = pl.decide(s, 0);
    ASSERT_TRUE(pl.check_decision(full, s).empty()) << pl.check_decision(full, s);
    for (double budget : {0.0, 1e-4, 1e-3}) {
      Decision d = pl.decide_within(s, 0, nullptr, budget);
      EXPECT_EQ(pl.check_decision(d, s), "") << "budget " << budget;
      EXPECT_TRUE(d.first.valid()) << budget;  // the place kicker has something to do
      if (d.is_kick) {
        EXPECT_LE(d.kick.speed, e.rules.max_ball_speed + 1e-9) << budget;
      }
      if (budget == 0.0) {
        // Past the deadline before the search begins: the root and one routine, then the default.
        EXPECT_TRUE(d.budget_exhausted);
        EXPECT_TRUE(d.defaulted);
        EXPECT_LE(d.nodes, 2u);
      }
      // The budgeted search stops: never more work than the full choice.
      if (d.budget_exhausted) {
        EXPECT_LT(d.nodes, full.nodes) << budget;
      }
    }
  }
}

TEST(PlanAnytime, EveryCutOfTheSearchGivesALegalCommand) {
  // Node budgets with the stop mode (decide_within with a deadline never reached) cut the search
  // at every depth: after a routine, inside a pass's completion, before the first kick, ...
  Env e;
  const FkState s = corner_state(e.rules.field);
  FreeKickPlanner ref(e.book, e.opp, e.rules, all60());
  const Decision full = ref.decide(s, 0);
  int defaulted = 0;
  for (std::uint64_t n = 1; n < full.nodes; n = n * 3 / 2 + 1) {
    PlannerOptions o = all60();
    o.max_nodes = n;
    FreeKickPlanner pl(e.book, e.opp, e.rules, o);
    Decision d = pl.decide_within(s, 0, nullptr, 3600.0);
    EXPECT_EQ(pl.check_decision(d, s), "") << n << " nodes";
    EXPECT_TRUE(d.budget_exhausted) << n;
    // Stopped: only the open levels' current completions finish after the budget.
    EXPECT_LE(d.nodes, n + 64) << n;
    defaulted += d.defaulted ? 1 : 0;
    // Deterministic: the same budget gives the same decision.
    expect_same(d, pl.decide_within(s, 0, nullptr, 3600.0));
  }
  EXPECT_GT(defaulted, 0);  // some cuts needed the default order
}

TEST(PlanAnytime, AmpleBudgetGivesTheUnbudgetedChoice) {
  Env e;
  for (const FkState& s : {corner_state(e.rules.field), central(e.rules.field)}) {
    FreeKickPlanner pl(e.book, e.opp, e.rules, all60());
    const Decision full = pl.decide(s, 0);
    const Decision timed = pl.decide_within(s, 0, nullptr, 3600.0);
    EXPECT_FALSE(timed.budget_exhausted);
    EXPECT_FALSE(timed.defaulted);
    expect_same(full, timed);
    EXPECT_EQ(timed.nodes, full.nodes);
    // Through the options too (max_seconds > 0 routes decide() to decide_within()).
    PlannerOptions o = all60();
    o.max_seconds = 3600.0;
    FreeKickPlanner pl2(e.book, e.opp, e.rules, o);
    expect_same(full, pl2.decide(s, 0));
  }
}

TEST(PlanAnytime, ZeroBudgetReturnsThePreviousDecisionWhileItIsLegal) {
  Env e;
  FreeKickPlanner pl(e.book, e.opp, e.rules, all60());
  const FkState s = corner_state(e.rules.field);
  const Decision full = pl.decide(s, 0);
  ASSERT_TRUE(full.valid);
  Decision d = pl.decide_within(s, 0, nullptr, 0.0);
  EXPECT_TRUE(d.hinted);
  EXPECT_EQ(pl.check_decision(d, s), "");
  EXPECT_EQ(d.routine, full.routine);
  EXPECT_EQ(d.branch_names, full.branch_names);
  // Its routine no longer offered: the default order, still legal.
  std::vector<int> others;
  for (int k = 0; k < static_cast<int>(e.book.routines.size()); ++k)
    if (k != full.routine) others.push_back(k);
  d = pl.decide_within(s, 0, &others, 0.0);
  EXPECT_FALSE(d.hinted);
  EXPECT_TRUE(d.defaulted);
  EXPECT_NE(d.routine, full.routine);
  EXPECT_EQ(pl.check_decision(d, s), "");
}

TEST(PlanAnytime, DefaultRespectsTheOpponentsInitialAction) {
  Env e;
  e.opp = OpponentConfig::from_json(nlohmann::json::parse(R"({"initial_action": {"type": "pass"}})"), "t");
  FreeKickPlanner pl(e.book, e.opp, e.rules, all60());
  const FkState s = corner_state(e.rules.field);
  Decision d = pl.decide_within(s, 0, nullptr, 0.0);
  EXPECT_EQ(pl.check_decision(d, s), "");
  EXPECT_EQ(d.first.task, kPass);
  EXPECT_TRUE(d.is_kick);
}

TEST(PlanAnytime, CopiedPlannerHasItsOwnSearch) {
  Env e;
  const FkState s = corner_state(e.rules.field);
  FreeKickPlanner a(e.book, e.opp, e.rules, all60());
  const Decision da = a.decide(s, 0);
  FreeKickPlanner b(a);
  expect_same(da, b.decide(s, 0));
  expect_same(da, a.decide(s, 0));  // and the original's cache reuse changes nothing
}

}  // namespace
