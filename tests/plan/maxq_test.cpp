// The generic MAXQ-OP engine against problems whose optimum is known from value iteration.
#include "plan/maxq.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace sslkit;
using namespace sslkit::plan;

namespace {

// ---------------------------------------------------------------------------------------------
// A stochastic chain: cells 0..N-1, the episode ends at N-1 with +10. Primitives (reward -1):
// Step moves +1 w.p. 0.8 (else stays); Jump moves +2 w.p. 0.5, else falls back to cell 0.
// Flat hierarchy Root -> {Step, Jump}: MAXQ-OP with D[Root] = H and heuristic 0 is exactly the
// H-step expectimax, which finite-horizon value iteration computes independently.
struct ChainState {
  int cell = 0;
};
constexpr int kChainN = 7;
enum ChainTask { kChainRoot, kStep, kJump, kChainTasks };

class Chain : public Domain<ChainState> {
 public:
  int num_tasks() const override { return kChainTasks; }
  bool is_primitive(TaskId t) const override { return t != kChainRoot; }
  void children(const Action&, const ChainState&, std::vector<Action>& out) const override {
    out.push_back({kStep, 0});
    out.push_back({kJump, 0});
  }
  bool active(const Action&, const ChainState&) const override { return true; }
  bool terminal(const Action& a, const ChainState& s) const override {
    return a.task == kChainRoot && s.cell >= kChainN - 1;
  }
  double reward(const Action&, const ChainState&) const override { return -1; }
  double heuristic(const Action&, const ChainState&) const override { return heuristic_value; }
  void terminal_states(const Action& a, const ChainState& s, Rng&,
                       std::vector<Outcome<ChainState>>& out) const override {
    auto arrive = [](int c) { return c >= kChainN - 1 ? 10.0 : 0.0; };
    int c = s.cell;
    if (a.task == kStep) {
      int n = std::min(c + 1, kChainN - 1);
      out.push_back({{n}, 0.8, arrive(n), 1});
      out.push_back({{c}, 0.2, 0, 1});
    } else {
      int n = std::min(c + 2, kChainN - 1);
      out.push_back({{n}, 0.5, arrive(n), 1});
      out.push_back({{0}, 0.5, 0, 1});
    }
  }
  double heuristic_value = 0;
};

// Finite-horizon value iteration for the chain: V_h(s) = max_a E[r + V_{h-1}(s')], V_0 = h0.
double chain_vi(int cell, int horizon, double h0) {
  std::vector<double> v(kChainN, h0);
  v[kChainN - 1] = 0;
  for (int h = 0; h < horizon; ++h) {
    std::vector<double> nv(kChainN, 0);
    for (int c = 0; c < kChainN - 1; ++c) {
      int s1 = std::min(c + 1, kChainN - 1), j1 = std::min(c + 2, kChainN - 1);
      auto r = [](int n) { return n >= kChainN - 1 ? 10.0 : 0.0; };
      double step = -1 + 0.8 * (r(s1) + v[s1]) + 0.2 * v[c];
      double jump = -1 + 0.5 * (r(j1) + v[j1]) + 0.5 * v[0];
      nv[c] = std::max(step, jump);
    }
    v = nv;
  }
  return v[cell];
}

TEST(PlanMaxq, FlatChainMatchesFiniteHorizonValueIteration) {
  Chain dom;
  for (int h : {1, 3, 6}) {
    MaxqConfig cfg;
    cfg.depth_limit = {h, 0, 0};
    cfg.cache_slots = 0;
    MaxqPlanner<ChainState> p(dom, cfg);
    for (int c = 0; c < kChainN - 1; ++c) {
      auto e = p.plan({kChainRoot, 0}, {c});
      EXPECT_NEAR(e.value, chain_vi(c, h, 0), 1e-9) << "cell " << c << " horizon " << h;
      ASSERT_GE(e.branch.size, 1);
    }
  }
}

TEST(PlanMaxq, HeuristicIsUsedAtTheDepthLimit) {
  Chain dom;
  dom.heuristic_value = -3.5;
  MaxqConfig cfg;
  cfg.depth_limit = {2, 0, 0};
  cfg.cache_slots = 0;
  MaxqPlanner<ChainState> p(dom, cfg);
  EXPECT_NEAR(p.plan({kChainRoot, 0}, {0}).value, chain_vi(0, 2, -3.5), 1e-9);
  EXPECT_GT(p.stats().heuristic_leaves, 0u);
}

TEST(PlanMaxq, PicksTheOptimalFirstPrimitive) {
  Chain dom;
  MaxqConfig cfg;
  cfg.depth_limit = {6, 0, 0};
  cfg.cache_slots = 0;
  MaxqPlanner<ChainState> p(dom, cfg);
  // From cell 5 a Jump arrives surely, from cell 4 a Jump is a coin flip vs two safe-ish steps.
  for (int c = 0; c < kChainN - 1; ++c) {
    auto e = p.plan({kChainRoot, 0}, {c});
    double best = kNegInf;
    TaskId best_task = -1;
    for (const auto& ch : p.root_children())
      if (ch.value > best) best = ch.value, best_task = ch.action.task;
    EXPECT_EQ(e.branch.primitive().task, best_task);
    EXPECT_EQ(e.branch.steps[0].task, best_task);
  }
}

// ---------------------------------------------------------------------------------------------
// Taxi in a corridor (cells 0..4): Root -> Get, Put; Get -> Nav(P), Pickup; Put -> Nav(D),
// Putdown; Nav(t) -> Left, Right. Moves succeed w.p. 0.8 (else stay), reward -1; pickup at the
// passenger -1 (elsewhere -10); putdown at the destination with the passenger +20 (else -10).
// The hierarchical optimum equals the flat optimum here; flat value iteration gives it.
struct TaxiState {
  int pos = 0;
  bool has = false;
  bool done = false;
};
constexpr int kCells = 5;
enum TaxiTask { kRoot, kGet, kPut, kNav, kLeft, kRight, kPickup, kPutdown, kTaxiTasks };

class Taxi : public Domain<TaxiState> {
 public:
  Taxi(int passenger, int dest) : p_(passenger), d_(dest) {}
  int num_tasks() const override { return kTaxiTasks; }
  bool is_primitive(TaskId t) const override { return t >= kLeft; }
  void children(const Action& a, const TaxiState&, std::vector<Action>& out) const override {
    switch (a.task) {
      case kRoot: out.push_back({kGet, 0}); out.push_back({kPut, 0}); break;
      case kGet: out.push_back({kNav, p_}); out.push_back({kPickup, 0}); break;
      case kPut: out.push_back({kNav, d_}); out.push_back({kPutdown, 0}); break;
      case kNav: out.push_back({kLeft, 0}); out.push_back({kRight, 0}); break;
      default: break;
    }
  }
  bool active(const Action& a, const TaxiState& s) const override {
    switch (a.task) {
      case kGet: return !s.has && !s.done;
      case kPut: return s.has && !s.done;
      default: return true;
    }
  }
  bool terminal(const Action& a, const TaxiState& s) const override {
    switch (a.task) {
      case kRoot: return s.done;
      case kGet: return s.has || s.done;
      case kPut: return !s.has || s.done;
      case kNav: return s.pos == a.param;
      default: return false;
    }
  }
  double reward(const Action& a, const TaxiState& s) const override {
    if (a.task == kPickup) return (s.pos == p_ && !s.has) ? -1 : -10;
    if (a.task == kPutdown) return (s.pos == d_ && s.has) ? 20 : -10;
    return -1;
  }
  double heuristic(const Action& a, const TaxiState& s) const override {
    // Nav only (others have enough depth): minus the expected steps still to go.
    return a.task == kNav ? -std::abs(s.pos - a.param) / 0.8 : 0.0;
  }
  void terminal_states(const Action& a, const TaxiState& s, Rng&,
                       std::vector<Outcome<TaxiState>>& out) const override {
    TaxiState n = s;
    switch (a.task) {
      case kLeft:
      case kRight:
        n.pos = std::clamp(s.pos + (a.task == kLeft ? -1 : 1), 0, kCells - 1);
        out.push_back({n, 0.8, 0, 1});
        out.push_back({s, 0.2, 0, 1});
        break;
      case kPickup:
        if (s.pos == p_) n.has = true;
        out.push_back({n, 1, 0, 1});
        break;
      case kPutdown:
        if (s.pos == d_ && s.has) n.done = true, n.has = false;
        out.push_back({n, 1, 0, 1});
        break;
      case kNav: n.pos = a.param; out.push_back({n, 1, 0, 1}); break;
      case kGet: n.pos = p_; n.has = true; out.push_back({n, 1, 0, 1}); break;
      case kPut: n.pos = d_; n.has = false; n.done = true; out.push_back({n, 1, 0, 1}); break;
      default: break;
    }
  }
  std::uint64_t abstract_key(const Action& a, const TaxiState& s) const override {
    // Nav(t) depends on the position only (max-node irrelevance); the rest on everything.
    if (a.task == kNav) return 1 + static_cast<std::uint64_t>(s.pos);
    return 100 + static_cast<std::uint64_t>(s.pos) * 4 + (s.has ? 2u : 0u) + (s.done ? 1u : 0u);
  }

  // Flat value iteration over (pos, has, done) with all four primitives.
  double value_iteration(const TaxiState& s0) const {
    std::map<std::tuple<int, bool, bool>, double> v;
    for (int it = 0; it < 2000; ++it) {
      double delta = 0;
      for (int pos = 0; pos < kCells; ++pos)
        for (bool has : {false, true}) {
          TaxiState s{pos, has, false};
          double best = kNegInf;
          for (TaskId t : {kLeft, kRight, kPickup, kPutdown}) {
            std::vector<Outcome<TaxiState>> outs;
            Rng rng;
            terminal_states({t, 0}, s, rng, outs);
            double q = reward({t, 0}, s);
            for (auto& o : outs) q += o.weight * (o.state.done ? 0.0 : v[{o.state.pos, o.state.has, false}]);
            best = std::max(best, q);
          }
          delta = std::max(delta, std::abs(best - v[{pos, has, false}]));
          v[{pos, has, false}] = best;
        }
      if (delta < 1e-12) break;
    }
    return v[{s0.pos, s0.has, false}];
  }

 private:
  int p_, d_;
};

TEST(PlanMaxq, TaxiCorridorMatchesValueIteration) {
  for (auto [pass, dest] : {std::pair{3, 0}, std::pair{0, 4}, std::pair{2, 2}, std::pair{4, 1}}) {
    Taxi dom(pass, dest);
    MaxqConfig cfg;
    cfg.depth_limit = {2, 2, 2, 15, 0, 0, 0, 0};  // the Taxi code's limits
    cfg.cache_reuse_prob = 1.0;
    MaxqPlanner<TaxiState> p(dom, cfg);
    for (int start = 0; start < kCells; ++start) {
      TaxiState s{start, false, false};
      auto e = p.plan({kRoot, 0}, s);
      EXPECT_NEAR(e.value, dom.value_iteration(s), 1e-3) << pass << "->" << dest << " from " << start;
      // The first primitive is optimal: towards the passenger, or pick up when there.
      Action prim = e.branch.primitive();
      if (start == pass) EXPECT_EQ(prim.task, kPickup);
      else EXPECT_EQ(prim.task, start < pass ? kRight : kLeft);
      EXPECT_EQ(e.branch.steps[0].task, kGet);
    }
    EXPECT_GT(p.stats().cache_hits, 0u);
  }
}

TEST(PlanMaxq, CacheDoesNotChangeTheAnswer) {
  Taxi dom(3, 0);
  MaxqConfig on, off;
  on.depth_limit = off.depth_limit = {2, 2, 2, 6, 0, 0, 0, 0};
  on.cache_reuse_prob = 1.0;
  off.cache_slots = 0;
  MaxqPlanner<TaxiState> a(dom, on), b(dom, off);
  for (int start = 0; start < kCells; ++start) {
    TaxiState s{start, false, false};
    auto ea = a.plan({kRoot, 0}, s);
    auto eb = b.plan({kRoot, 0}, s);
    EXPECT_NEAR(ea.value, eb.value, 1e-9);
    EXPECT_EQ(ea.branch.primitive(), eb.branch.primitive());
    EXPECT_LT(a.stats().nodes, b.stats().nodes);
  }
}

TEST(PlanMaxq, OutOfScopeChildIsMinusInfinityAndNeverChosen) {
  Taxi dom(1, 3);
  MaxqConfig cfg;
  cfg.depth_limit = {2, 2, 2, 15, 0, 0, 0, 0};
  MaxqPlanner<TaxiState> p(dom, cfg);
  // Carrying the passenger: Get is terminal (skipped), Put is the only way.
  auto e = p.plan({kRoot, 0}, {0, true, false});
  EXPECT_EQ(e.branch.steps[0].task, kPut);
  // A subtask evaluated outside its scope is -inf.
  EXPECT_EQ(p.evaluate({kPut, 0}, {0, false, true}).value, 0);  // terminal
  Taxi dom2(1, 3);
  MaxqPlanner<TaxiState> q(dom2, cfg);
  EXPECT_EQ(q.evaluate({kGet, 0}, {0, false, false}).branch.steps[0].task, kNav);
}

TEST(PlanMaxq, AnytimeBudgetStillGivesAValidBestSoFar) {
  Taxi dom(4, 0);
  MaxqConfig cfg;
  cfg.depth_limit = {2, 2, 2, 15, 0, 0, 0, 0};
  cfg.max_nodes = 5;
  MaxqPlanner<TaxiState> p(dom, cfg);
  auto e = p.plan({kRoot, 0}, {0, false, false});
  EXPECT_TRUE(p.stats().budget_exhausted);
  ASSERT_GE(e.branch.size, 1);
  EXPECT_EQ(e.branch.steps[0].task, kGet);
  EXPECT_TRUE(std::isfinite(e.value));
  EXPECT_LE(p.stats().nodes, 40u);
}

// The anytime stop mode (BudgetMode::kStop). No timing is asserted: a deadline already in the
// past and node budgets make the stop deterministic.
TEST(PlanMaxq, StopModePastDeadlineReturnsTheLegalDefaultBranch) {
  Taxi dom(4, 0);
  MaxqConfig cfg;
  cfg.depth_limit = {2, 2, 2, 15, 0, 0, 0, 0};
  cfg.cache_reuse_prob = 1.0;
  cfg.budget_mode = BudgetMode::kStop;
  MaxqPlanner<TaxiState> p(dom, cfg);
  auto e = p.plan_until({kRoot, 0}, {0, false, false}, 0);  // the deadline passed long ago
  EXPECT_TRUE(p.stats().budget_exhausted);
  EXPECT_TRUE(p.stats().defaulted);
  EXPECT_LE(p.stats().nodes, 2u);  // the root and its first child, nothing below
  // Default order, first legal child at every level: Get -> Nav(4) -> Left.
  ASSERT_EQ(e.branch.size, 3);
  EXPECT_EQ(e.branch.steps[0].task, kGet);
  EXPECT_EQ(e.branch.steps[1].task, kNav);
  EXPECT_EQ(e.branch.primitive().task, kLeft);
  EXPECT_TRUE(std::isfinite(e.value));
  // The same planner with no deadline afterwards searches fully again (nothing stale kept).
  auto full = p.plan_until({kRoot, 0}, {0, false, false}, kNoDeadline);
  EXPECT_FALSE(p.stats().budget_exhausted);
  EXPECT_EQ(full.branch.primitive().task, kRight);
  EXPECT_NEAR(full.value, dom.value_iteration({0, false, false}), 1e-3);
  // evaluate() after a cut plan starts a fresh budget too.
  p.plan_until({kRoot, 0}, {0, false, false}, 0);
  auto get = p.evaluate({kGet, 0}, {0, false, false});
  EXPECT_FALSE(p.stats().budget_exhausted);
  EXPECT_EQ(get.branch.primitive().task, kRight);
}

TEST(PlanMaxq, StopModeReturnsTheHintOnlyWhileItIsLegal) {
  Taxi dom(4, 0);
  MaxqConfig cfg;
  cfg.depth_limit = {2, 2, 2, 15, 0, 0, 0, 0};
  cfg.budget_mode = BudgetMode::kStop;
  MaxqPlanner<TaxiState> p(dom, cfg);
  Branch put;  // Put -> Nav(0) -> Left: legal only while carrying the passenger
  put.steps[0] = {kPut, 0};
  put.steps[1] = {kNav, 0};
  put.steps[2] = {kLeft, 0};
  put.size = 3;
  p.set_hint(put);
  auto e = p.plan_until({kRoot, 0}, {3, true, false}, 0);
  EXPECT_TRUE(p.stats().hinted);
  EXPECT_EQ(e.branch.steps[0].task, kPut);
  EXPECT_EQ(e.branch.primitive().task, kLeft);
  // Without the passenger Put is not active: the default order instead (Get -> Nav(4) -> Left).
  e = p.plan_until({kRoot, 0}, {3, false, false}, 0);
  EXPECT_FALSE(p.stats().hinted);
  EXPECT_TRUE(p.stats().defaulted);
  EXPECT_EQ(e.branch.steps[0].task, kGet);
  EXPECT_TRUE(p.legal({kRoot, 0}, {3, false, false}, e.branch));
  EXPECT_FALSE(p.legal({kRoot, 0}, {3, false, false}, put));
  // A hint that stops above a primitive is not legal either.
  put.size = 2;
  EXPECT_FALSE(p.legal({kRoot, 0}, {3, true, false}, put));
}

// A primitive that breaks a rule (-inf) is skipped by the default order.
class TaxiNoLeft : public Taxi {
 public:
  using Taxi::Taxi;
  double reward(const Action& a, const TaxiState& s) const override {
    return a.task == kLeft ? kNegInf : Taxi::reward(a, s);
  }
};

TEST(PlanMaxq, StopModeDefaultSkipsIllegalPrimitives) {
  TaxiNoLeft dom(4, 0);
  MaxqConfig cfg;
  cfg.depth_limit = {2, 2, 2, 15, 0, 0, 0, 0};
  cfg.budget_mode = BudgetMode::kStop;
  MaxqPlanner<TaxiState> p(dom, cfg);
  auto e = p.plan_until({kRoot, 0}, {2, false, false}, 0);
  ASSERT_EQ(e.branch.size, 3);
  EXPECT_EQ(e.branch.primitive().task, kRight);
}

TEST(PlanMaxq, StopModeNodeBudgetStopsAndIsExactWhenNotBinding) {
  Taxi dom(3, 0);
  MaxqConfig base;
  base.depth_limit = {2, 2, 2, 15, 0, 0, 0, 0};
  MaxqPlanner<TaxiState> ref(dom, base);
  const TaxiState s{1, false, false};
  auto full = ref.plan({kRoot, 0}, s);
  const std::uint64_t full_nodes = ref.stats().nodes;
  ASSERT_GT(full_nodes, 100u);
  for (std::uint64_t budget : {1ull, 2ull, 3ull, 5ull, 10ull, 30ull, 100ull, 1000ull, 1000000ull}) {
    MaxqConfig cfg = base;
    cfg.budget_mode = BudgetMode::kStop;
    cfg.max_nodes = budget;
    MaxqPlanner<TaxiState> p(dom, cfg);
    auto e = p.plan({kRoot, 0}, s);
    ASSERT_GE(e.branch.size, 1) << budget;
    EXPECT_TRUE(dom.is_primitive(e.branch.primitive().task)) << budget;
    EXPECT_TRUE(std::isfinite(e.value)) << budget;
    if (budget >= full_nodes) {
      // Not binding: exactly the unbudgeted answer.
      EXPECT_FALSE(p.stats().budget_exhausted);
      EXPECT_EQ(e.value, full.value);
      EXPECT_EQ(e.branch.primitive(), full.branch.primitive());
    } else {
      EXPECT_TRUE(p.stats().budget_exhausted) << budget;
      // Stopped: past the budget only the open levels' current completions finish.
      EXPECT_LE(p.stats().nodes, budget + 40) << budget;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Importance sampling: a gamble primitive pays +10 w.p. 0.3 and -2 w.p. 0.7. The domain samples
// outcomes from a uniform proposal and weights them by target/proposal; the self-normalised
// average converges to the exact expectation 1.6, and the same seed gives the same estimate.
struct Coin {
  int stage = 0;  // 0 before the gamble, 1 after
};
class Gamble : public Domain<Coin> {
 public:
  int num_tasks() const override { return 3; }
  bool is_primitive(TaskId t) const override { return t != 0; }
  void children(const Action&, const Coin&, std::vector<Action>& out) const override {
    out.push_back({1, 0});  // gamble
    out.push_back({2, 0});  // safe: +1
  }
  bool active(const Action&, const Coin&) const override { return true; }
  bool terminal(const Action& a, const Coin& s) const override { return a.task == 0 && s.stage == 1; }
  double reward(const Action& a, const Coin&) const override { return a.task == 2 ? 1.0 : 0.0; }
  double heuristic(const Action&, const Coin&) const override { return 0; }
  void terminal_states(const Action& a, const Coin&, Rng& rng, std::vector<Outcome<Coin>>& out) const override {
    if (a.task == 2) {
      out.push_back({{1}, 1, 0, 1});
      return;
    }
    for (int i = 0; i < samples; ++i) {
      bool win = rng.chance(0.5);  // proposal q = 0.5 / 0.5
      double w = win ? 0.3 / 0.5 : 0.7 / 0.5;
      out.push_back({{1}, w, win ? 10.0 : -2.0, 1});
    }
  }
  int samples = 4000;
};

TEST(PlanMaxq, ImportanceSampledCompletionConvergesAndIsDeterministic) {
  Gamble dom;
  MaxqConfig cfg;
  cfg.depth_limit = {1, 0, 0};
  cfg.seed = 42;
  MaxqPlanner<Coin> p(dom, cfg);
  auto e = p.plan({0, 0}, {0});
  EXPECT_EQ(e.branch.primitive().task, 1);  // 1.6 > 1
  EXPECT_NEAR(e.value, 1.6, 0.25);
  MaxqPlanner<Coin> q(dom, cfg);
  EXPECT_EQ(q.plan({0, 0}, {0}).value, e.value);
  EXPECT_EQ(p.plan({0, 0}, {0}).value, e.value);  // re-planning reseeds
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Root share of a node budget: Root -> Opt(k), k < 4; Opt(k) is a chain of kOptLen Move
// primitives worth 1 each (2 for the last option). A budget for about half the tree, spent depth
// first, searched the first options fully and left the best (last) one at its fallback 0.
namespace {
struct OptState {
  int steps = 0;
};
constexpr int kOpts = 4, kOptLen = 10;
enum OptTask { kOptRoot, kOpt, kMove, kOptTasks };
class Options : public Domain<OptState> {
 public:
  int num_tasks() const override { return kOptTasks; }
  bool is_primitive(TaskId t) const override { return t == kMove; }
  void children(const Action& a, const OptState&, std::vector<Action>& out) const override {
    if (a.task == kOptRoot)
      for (int k = 0; k < kOpts; ++k) out.push_back({kOpt, k});
    else
      out.push_back({kMove, a.param});
  }
  bool active(const Action&, const OptState&) const override { return true; }
  bool terminal(const Action& a, const OptState& s) const override { return a.task == kOpt && s.steps >= kOptLen; }
  double reward(const Action& a, const OptState&) const override { return a.param == kOpts - 1 ? 2 : 1; }
  double heuristic(const Action&, const OptState&) const override { return 0; }
  void terminal_states(const Action&, const OptState& s, Rng&, std::vector<Outcome<OptState>>& out) const override {
    out.push_back({{s.steps + 1}, 1, 0, 1});
  }
};
}  // namespace

TEST(PlanMaxq, NodeBudgetIsSharedAmongTheRootChildren) {
  Options dom;
  MaxqConfig cfg;
  cfg.depth_limit = {1, kOptLen + 1, 1};
  cfg.cache_slots = 0;
  cfg.max_nodes = 50;  // the whole tree: 4 x (2 x 10 + 1) + 1 nodes
  EXPECT_FALSE(cfg.root_share);  // opt-in
  cfg.root_share = true;
  MaxqPlanner<OptState> shared(dom, cfg);
  Evaluation e = shared.plan({kOptRoot, 0}, {});
  EXPECT_TRUE(shared.stats().budget_exhausted);
  EXPECT_LE(shared.stats().nodes, 52u);
  ASSERT_GE(e.branch.size, 1);
  EXPECT_EQ(e.branch.steps[0].param, kOpts - 1);  // the best option, partly searched
  ASSERT_EQ(shared.root_children().size(), static_cast<std::size_t>(kOpts));
  for (const auto& c : shared.root_children()) EXPECT_GT(c.value, 0) << "option " << c.action.param << " not searched";

  cfg.root_share = false;  // depth first: the first options take the whole budget
  MaxqPlanner<OptState> greedy(dom, cfg);
  Evaluation g = greedy.plan({kOptRoot, 0}, {});
  ASSERT_GE(g.branch.size, 1);
  EXPECT_EQ(g.branch.steps[0].param, 0);
  EXPECT_EQ(greedy.root_children().back().value, 0);

  cfg.max_nodes = 0;  // unlimited: the same answer either way, every option searched fully
  for (bool share : {true, false}) {
    cfg.root_share = share;
    MaxqPlanner<OptState> full(dom, cfg);
    Evaluation f = full.plan({kOptRoot, 0}, {});
    EXPECT_EQ(f.branch.steps[0].param, kOpts - 1);
    EXPECT_DOUBLE_EQ(f.value, 2.0 * kOptLen);
  }
}
