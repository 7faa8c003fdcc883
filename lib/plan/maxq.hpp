#pragma once
// A generic MAXQ-OP online planner (Bai, Wu, Chen; the SRC 2017 paper's Algorithms 2 and 3).
// It knows nothing about soccer: a Domain describes the task graph (primitive and composite,
// parameterised subtasks), the active/terminal predicates, rewards, the heuristic at the depth
// limit and the terminal-state distribution of each child; the planner runs the depth-first
// AND-OR search:
//   OR  node  EvaluateState(i, s, d): best child k of i, value V(k, s) + C(i, s, k);
//   AND node  EvaluateCompletion(i, s, k, d): weighted average over the terminal states of k,
//             each evaluated as EvaluateState(i, s', d with d[i] + 1).
// Additions over the paper, each optional:
//   - outcome rewards: a transition may carry a reward (e.g. +1000 for a goal) and a discount;
//   - weights are self-normalised, so the Domain may return an enumerated distribution or
//     importance samples (weight = target / proposal likelihood) alike;
//   - a value cache keyed by (subtask instance, abstracted state), reused only if it was
//     computed with at least the remaining depth budget and, with probability reuse_prob, so
//     that a fraction of entries is refreshed (the public Taxi code's rule); the refresh draws
//     from the planner's seeded Rng, so the search stays deterministic;
//   - an anytime budget (expanded nodes and/or a wall-clock deadline), with two behaviours once it
//     is spent (BudgetMode):
//       kFallback: every node still to be expanded returns the domain's cheap fallback value and
//                  the loops run to their end (the search's shape stays fixed; node budgets);
//       kStop:     nothing more is expanded: every open node keeps its best child so far, a node
//                  with no known child takes its first legal child's fallback, and the returned
//                  branch is completed down to a legal primitive by the domain's default order
//                  (first active child at every level); if the search found nothing at all,
//                  a hint branch (e.g. the previous decision) is returned instead when it is
//                  still legal. The work after the deadline is one
//                  completion per open level plus that descent, so the overshoot stays small.
//     The deadline is an absolute time, so a caller can start the clock before its own
//     preparation; it is checked before every expansion and between siblings.
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/rng.hpp"
#include "core/time.hpp"

namespace sslkit::plan {

using TaskId = int;

// One instance of a subtask: the task and a domain-defined parameter (receiver, direction index,
// target index, ...). Primitive actions are tasks too.
struct Action {
  TaskId task = -1;
  std::int32_t param = 0;
  bool valid() const { return task >= 0; }
  friend bool operator==(const Action& a, const Action& b) { return a.task == b.task && a.param == b.param; }
};

// One terminal state of a child subtask, as EvaluateCompletion averages them.
template <class S>
struct Outcome {
  S state;
  double weight = 1.0;    // probability, or importance weight; normalised by the planner
  double reward = 0.0;    // reward of reaching this terminal state (outcome / pseudo-reward)
  double discount = 1.0;  // gamma^N for the N steps the child took
};

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// The problem. S is a copyable state type. All methods must be deterministic given the Rng.
template <class S>
class Domain {
 public:
  virtual ~Domain() = default;
  virtual int num_tasks() const = 0;
  virtual bool is_primitive(TaskId t) const = 0;
  // Child subtask instances of `a` in state s (parameters expanded). Order matters only for ties
  // (the first best child wins) and for the anytime budget (earlier children get searched first).
  virtual void children(const Action& a, const S& s, std::vector<Action>& out) const = 0;
  // s in S_a (the subtask may run) / s in G_a (the subtask is done).
  virtual bool active(const Action& a, const S& s) const = 0;
  virtual bool terminal(const Action& a, const S& s) const = 0;
  // Expected immediate reward R(s, a) of a primitive.
  virtual double reward(const Action& a, const S& s) const = 0;
  // Value estimate of the rest of subtask a from s, used at the depth limit.
  virtual double heuristic(const Action& a, const S& s) const = 0;
  // Terminal states of child `a` from s (for a primitive: its successor states). May sample.
  virtual void terminal_states(const Action& a, const S& s, Rng& rng, std::vector<Outcome<S>>& out) const = 0;
  // Value used instead of the heuristic once the anytime budget is spent (must be cheap).
  virtual double fallback(const Action& a, const S& s) const { return heuristic(a, s); }
  // Abstracted-state key for the cache (variables irrelevant to `a` left out); 0 = do not cache.
  virtual std::uint64_t abstract_key(const Action& a, const S& s) const {
    (void)a;
    (void)s;
    return 0;
  }
};

enum class BudgetMode {
  kFallback,  // spent: remaining nodes valued by Domain::fallback, loops complete (deterministic shape)
  kStop,      // spent: stop expanding, best so far, branch completed by the default order (anytime)
};

// No deadline (monotonic_ns() never reaches it).
constexpr std::int64_t kNoDeadline = std::numeric_limits<std::int64_t>::max();

struct MaxqConfig {
  std::vector<int> depth_limit;     // D[i] per task id; missing entries mean 1
  std::size_t cache_slots = 1 << 14;  // power of two; 0 disables the cache
  double cache_reuse_prob = 0.9;    // Taxi rule: 10 % of valid hits are recomputed
  std::uint64_t max_nodes = 0;      // anytime budget in EvaluateState calls (0 = unlimited)
  double max_seconds = 0;           // [s] wall time from the start of plan() (0 = unlimited; not
                                    // deterministic); plan_until() takes an absolute deadline instead
  BudgetMode budget_mode = BudgetMode::kFallback;
  // kFallback with a node budget: the root's children share it equally (each gets what is left
  // divided by the children still to search; unused nodes pass on). Depth first (false), the
  // first children take it all: the batch evaluation's 10000 nodes over 60 routines search only
  // the first 13 of the book (the corner routines), the rest keep the fallback value 0. Off by
  // default: with the free-kick domain each routine then gets ~170 nodes, its Position branch
  // (searched first) takes them, and the goals did not rise (training seed 2, fast, 300
  // kicks: 68 vs 72; s7-choice note). A larger choice budget is the other way.
  bool root_share = false;
  std::uint64_t seed = 1;
};

constexpr int kMaxBranch = 12;

// The best branch below a subtask: the chosen child at every level down to the primitive.
struct Branch {
  std::array<Action, kMaxBranch> steps{};
  int size = 0;
  Action primitive() const { return size > 0 ? steps[size - 1] : Action{}; }
};

struct Evaluation {
  double value = kNegInf;
  Branch branch;     // empty when the value is a heuristic, a terminal 0 or -inf
  bool cut = false;  // kStop: the value is a fallback guess (nothing below was searched)
};

struct MaxqStats {
  std::uint64_t nodes = 0;         // EvaluateState calls
  std::uint64_t completions = 0;   // EvaluateCompletion calls
  std::uint64_t outcomes = 0;      // terminal states evaluated
  std::uint64_t cache_hits = 0;
  std::uint64_t heuristic_leaves = 0;
  bool budget_exhausted = false;
  bool defaulted = false;          // kStop: the branch was completed by the default order
  bool hinted = false;             // kStop: nothing searched in time, the hint branch was returned
  std::int64_t spent_ns = 0;       // monotonic time at which the budget was found spent (0: never)
};

// The value of each child of the root, for "top alternatives".
struct ChildValue {
  Action action;
  double value = kNegInf;
  Branch branch;
};

template <class S>
class MaxqPlanner {
 public:
  MaxqPlanner(const Domain<S>& domain, MaxqConfig config)
      : dom_(domain), cfg_(std::move(config)), rng_(cfg_.seed) {
    if (cfg_.cache_slots & (cfg_.cache_slots - 1)) cfg_.cache_slots = 1 << 14;
    cache_.assign(cfg_.cache_slots, CacheEntry{});
  }

  // Algorithm 2 from the root with an all-zero depth array; records the root children's values.
  // The wall-time budget, if any, counts from here.
  Evaluation plan(const Action& root, const S& s) {
    std::int64_t dl = kNoDeadline;
    if (cfg_.max_seconds > 0) dl = monotonic_ns() + static_cast<std::int64_t>(cfg_.max_seconds * 1e9);
    return plan_until(root, s, dl);
  }

  // The same with an absolute deadline on the monotonic_ns() clock (kNoDeadline: none), so the
  // caller's own preparation counts against it. A deadline already past still returns an answer:
  // with kStop, the root's first legal child completed by the default order.
  Evaluation plan_until(const Action& root, const S& s, std::int64_t deadline_ns) {
    deadline_ns_ = deadline_ns;
    stats_ = {};
    share_end_ = 0;
    share_hit_ = false;
    root_children_.clear();
    ++generation_;  // the cache is per decision: a new state of the world invalidates it
    rng_.reseed(cfg_.seed);
    depth_.assign(static_cast<std::size_t>(dom_.num_tasks()), 0);
    Evaluation e = evaluate_state(root, s, depth_, true);
    if (cfg_.budget_mode == BudgetMode::kStop && stats_.budget_exhausted) complete_branch(root, s, e);
    return e;
  }

  // Replaces the configuration between decisions, keeping the cache's memory (allocating and
  // clearing it costs more than a short search).
  void configure(MaxqConfig config) {
    cfg_ = std::move(config);
    if (cfg_.cache_slots & (cfg_.cache_slots - 1)) cfg_.cache_slots = 1 << 14;
    if (cache_.size() != cfg_.cache_slots) cache_.assign(cfg_.cache_slots, CacheEntry{});
  }
  const Domain<S>& domain() const { return dom_; }

  // kStop: the branch to return when the search found nothing before the deadline, if it is
  // still legal from the state planned from (size 0: none). Kept until replaced.
  void set_hint(const Branch& b) { hint_ = b; }

  // b is a branch the agent may execute from s below `root`: every step a child of the one
  // above it, composites active and not done, ending in a primitive with a finite reward.
  bool legal(const Action& root, const S& s, const Branch& b) {
    if (b.size <= 0 || !dom_.is_primitive(b.primitive().task)) return false;
    Action parent = root;
    std::vector<Action>& kids = scratch(kid_pool_, level_);
    for (int i = 0; i < b.size; ++i) {
      const Action& a = b.steps[static_cast<std::size_t>(i)];
      kids.clear();
      dom_.children(parent, s, kids);
      bool found = false;
      for (const Action& k : kids) found |= k == a;
      if (!found) return false;
      if (dom_.is_primitive(a.task)) {
        if (i != b.size - 1 || dom_.reward(a, s) == kNegInf) return false;
      } else if (dom_.terminal(a, s) || !dom_.active(a, s)) {
        return false;
      }
      parent = a;
    }
    return true;
  }

  // Evaluates one subtask instance (no root bookkeeping); useful for tests and for refinement.
  // A fresh budget (nodes, max_seconds from now); the cache and Rng carry on.
  Evaluation evaluate(const Action& task, const S& s) {
    stats_ = {};
    share_end_ = 0;
    deadline_ns_ = kNoDeadline;
    if (cfg_.max_seconds > 0) deadline_ns_ = monotonic_ns() + static_cast<std::int64_t>(cfg_.max_seconds * 1e9);
    std::vector<int> d(static_cast<std::size_t>(dom_.num_tasks()), 0);
    return evaluate_state(task, s, d, false);
  }

  const MaxqStats& stats() const { return stats_; }
  const std::vector<ChildValue>& root_children() const { return root_children_; }
  MaxqConfig& config() { return cfg_; }
  void reseed(std::uint64_t seed) { cfg_.seed = seed; }

 private:
  struct CacheEntry {
    std::uint64_t key = 0;
    std::uint64_t generation = 0;
    int depth = 0;  // d[i] at which the value was computed
    Evaluation eval;
  };

  int limit(TaskId t) const {
    auto i = static_cast<std::size_t>(t);
    return i < cfg_.depth_limit.size() ? cfg_.depth_limit[i] : 1;
  }

  bool budget_spent() {
    if (stats_.budget_exhausted) return true;
    if (share_end_ && stats_.nodes >= share_end_) {
      share_hit_ = true;  // this root child's share only; the next one gets its own
      return true;
    }
    if (cfg_.max_nodes && stats_.nodes >= cfg_.max_nodes) stats_.budget_exhausted = true;
    // Reading the clock (vDSO) costs a few tens of ns, an expansion about 0.5 us: check every time.
    if (deadline_ns_ != kNoDeadline) {
      std::int64_t now = monotonic_ns();
      if (now >= deadline_ns_) {
        stats_.budget_exhausted = true;
        stats_.spent_ns = now;
      }
    }
    return stats_.budget_exhausted;
  }
  bool stopping() { return cfg_.budget_mode == BudgetMode::kStop && budget_spent(); }

  static std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
    std::uint64_t z = a ^ (b + 0x9E3779B97F4A7C15ull + (a << 6) + (a >> 2));
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (z ^ (z >> 31)) | 1;  // never 0 (0 marks an empty slot)
  }

  Evaluation evaluate_state(const Action& a, const S& s, std::vector<int>& d, bool is_root) {
    ++stats_.nodes;
    Evaluation out;
    if (dom_.is_primitive(a.task)) {
      out.value = dom_.reward(a, s);
      out.branch.steps[0] = a;
      out.branch.size = 1;
      return out;
    }
    const bool term = dom_.terminal(a, s);
    if (!term && !dom_.active(a, s)) return out;  // -inf: outside the subtask's scope
    if (term) {
      out.value = 0;
      return out;
    }
    const auto ti = static_cast<std::size_t>(a.task);
    if (!is_root && budget_spent()) {
      ++stats_.heuristic_leaves;
      out.value = dom_.fallback(a, s);
      out.cut = cfg_.budget_mode == BudgetMode::kStop;
      return out;
    }
    if (d[ti] >= limit(a.task)) {
      ++stats_.heuristic_leaves;
      out.value = dom_.heuristic(a, s);
      return out;
    }

    // Cache lookup by abstracted state.
    std::uint64_t key = 0;
    CacheEntry* slot = nullptr;
    if (!cache_.empty() && !is_root) {
      std::uint64_t ak = dom_.abstract_key(a, s);
      if (ak != 0) {
        key = mix(mix(static_cast<std::uint64_t>(a.task), static_cast<std::uint64_t>(a.param)), ak);
        slot = &cache_[key & (cache_.size() - 1)];
        if (slot->key == key && slot->generation == generation_ && slot->depth <= d[ti] &&
            rng_.chance(cfg_.cache_reuse_prob)) {
          ++stats_.cache_hits;
          return slot->eval;
        }
      }
    }

    const auto my_level = static_cast<std::size_t>(level_);
    dom_.children(a, s, scratch(kid_pool_, level_));
    ++level_;
    const bool share = is_root && cfg_.root_share && cfg_.max_nodes > 0 && cfg_.budget_mode == BudgetMode::kFallback;
    std::uint64_t share_left = share ? kid_pool_[my_level].size() : 0;
    for (std::size_t ki = 0; ki < kid_pool_[my_level].size(); ++ki) {
      // Copy: deeper levels may grow kid_pool_ and move this level's vector.
      const Action k = kid_pool_[my_level][ki];
      if (share) {
        const std::uint64_t left = cfg_.max_nodes > stats_.nodes ? cfg_.max_nodes - stats_.nodes : 0;
        share_end_ = stats_.nodes + std::max<std::uint64_t>(1, left / std::max<std::uint64_t>(1, share_left--));
      }
      if (!dom_.is_primitive(k.task) && dom_.terminal(k, s)) continue;
      // kStop: past the deadline a node with a known best child closes at once.
      if (out.value != kNegInf && stopping()) break;
      Evaluation ek = evaluate_state(k, s, d, false);
      double v = ek.value;
      if (ek.cut) {
        // Not searched (the deadline passed on the way down): its fallback stands in only while
        // nothing real is known here, and carries no completion (that would be more search).
        if (out.value != kNegInf) break;
        if (v == kNegInf) continue;
        out.value = v;
        out.cut = true;
        prepend(out.branch, k, ek.branch);
        break;
      }
      if (v != kNegInf) v += evaluate_completion(a, s, k, d);
      if (is_root) {
        ChildValue cv{k, v, {}};
        prepend(cv.branch, k, ek.branch);
        root_children_.push_back(cv);
      }
      if (v > out.value) {
        out.value = v;
        prepend(out.branch, k, ek.branch);
      }
    }
    --level_;
    if (share) {
      share_end_ = 0;
      if (share_hit_) stats_.budget_exhausted = true;  // some child was cut short by its share
    }
    // A node closed early by kStop holds a partial value: not for the cache.
    if (slot && !(cfg_.budget_mode == BudgetMode::kStop && stats_.budget_exhausted)) {
      slot = &cache_[key & (cache_.size() - 1)];
      slot->key = key;
      slot->generation = generation_;
      slot->depth = d[ti];
      slot->eval = out;
    }
    return out;
  }

  // Algorithm 3 over the child's (weighted or importance-sampled) terminal states.
  double evaluate_completion(const Action& i, const S& s, const Action& k, std::vector<int>& d) {
    ++stats_.completions;
    std::vector<Outcome<S>>& outs = scratch(out_pool_, level_);
    dom_.terminal_states(k, s, rng_, outs);
    if (outs.empty()) return 0;  // (outs may dangle below: deeper levels grow the pool)
    const auto ti = static_cast<std::size_t>(i.task);
    const int my_level = level_;
    ++level_;
    ++d[ti];
    double sum = 0, wsum = 0;
    for (std::size_t oi = 0; oi < out_pool_[static_cast<std::size_t>(my_level)].size(); ++oi) {
      const Outcome<S> o = out_pool_[static_cast<std::size_t>(my_level)][oi];
      if (o.weight <= 0) continue;
      ++stats_.outcomes;
      double v = o.reward + o.discount * evaluate_state(i, o.state, d, false).value;
      if (v == kNegInf) {
        // A terminal state outside the parent's scope: the parent cannot follow this child.
        sum = kNegInf;
        wsum = 1;
        break;
      }
      sum += o.weight * v;
      wsum += o.weight;
    }
    --d[ti];
    --level_;
    return wsum > 0 ? sum / wsum : 0;
  }

  // kStop, after the search: if the best branch stops above a primitive (its last step was not
  // searched), extend it by the default order: the first active child at every level whose own
  // default reaches a primitive with a finite (legal) reward. If the chosen root child has no
  // legal default, the root's children are tried in order. O(depth x branching) checks, no
  // terminal-state evaluation.
  void complete_branch(const Action& root, const S& s, Evaluation& e) {
    if (e.cut && hint_.size > 0 && legal(root, s, hint_)) {
      e.branch = hint_;
      e.value = dom_.fallback(hint_.steps[0], s);
      stats_.defaulted = stats_.hinted = true;
      return;
    }
    if (e.branch.size > 0 && dom_.is_primitive(e.branch.primitive().task)) return;
    Branch b = e.branch;
    const Action from = b.size > 0 ? b.steps[static_cast<std::size_t>(b.size - 1)] : root;
    if (b.size > 0 && default_descent(from, s, b)) {
      e.branch = b;
      stats_.defaulted = true;
      return;
    }
    b.size = 0;
    if (default_descent(root, s, b)) {
      e.branch = b;
      if (e.value == kNegInf) e.value = dom_.fallback(b.steps[0], s);
      e.cut = true;
      stats_.defaulted = true;
    }
  }

  bool default_descent(const Action& a, const S& s, Branch& b) {
    if (b.size >= kMaxBranch) return false;
    const auto my_level = static_cast<std::size_t>(level_);
    dom_.children(a, s, scratch(kid_pool_, level_));
    ++level_;
    bool ok = false;
    for (std::size_t ki = 0; ki < kid_pool_[my_level].size() && !ok; ++ki) {
      const Action k = kid_pool_[my_level][ki];
      if (dom_.is_primitive(k.task)) {
        if (dom_.reward(k, s) == kNegInf) continue;
        b.steps[static_cast<std::size_t>(b.size++)] = k;
        ok = true;
      } else {
        if (dom_.terminal(k, s) || !dom_.active(k, s)) continue;
        const int keep = b.size;
        b.steps[static_cast<std::size_t>(b.size++)] = k;
        ok = default_descent(k, s, b);
        if (!ok) b.size = keep;
      }
    }
    --level_;
    return ok;
  }

  // Branch of i through child k: [k, k's own branch]; a primitive's branch is itself.
  void prepend(Branch& out, const Action& k, const Branch& tail) const {
    out.steps[0] = k;
    out.size = 1;
    if (dom_.is_primitive(k.task)) return;
    for (int j = 0; j < tail.size && out.size < kMaxBranch; ++j) out.steps[out.size++] = tail.steps[j];
  }

  // Scratch vectors per recursion level, so the search does not allocate per node.
  template <class T>
  static std::vector<T>& scratch(std::vector<std::vector<T>>& pool, int level) {
    if (static_cast<std::size_t>(level) >= pool.size()) pool.resize(static_cast<std::size_t>(level) + 1);
    auto& v = pool[static_cast<std::size_t>(level)];
    v.clear();
    return v;
  }

  const Domain<S>& dom_;
  MaxqConfig cfg_;
  Rng rng_;
  std::vector<CacheEntry> cache_;
  std::uint64_t generation_ = 0;
  std::int64_t deadline_ns_ = kNoDeadline;
  std::uint64_t share_end_ = 0;  // root_share: node count at which the current root child's share ends (0: none)
  bool share_hit_ = false;       // some root child ran out of its share in this decision
  std::vector<int> depth_;
  Branch hint_;
  MaxqStats stats_;
  std::vector<ChildValue> root_children_;
  std::vector<std::vector<Action>> kid_pool_;
  std::vector<std::vector<Outcome<S>>> out_pool_;
  int level_ = 0;
};

}  // namespace sslkit::plan

#include <string>
namespace sslkit::plan {
// One line for logs: "nodes=… completions=… outcomes=… cache_hits=… leaves=… [budget]".
std::string describe(const MaxqStats& st);
}  // namespace sslkit::plan
