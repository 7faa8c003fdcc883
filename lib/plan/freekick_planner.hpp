#pragma once
// One free-kick decision: MAXQ-OP over the free-kick hierarchy from the current state, and the
// explainable result (chosen routine, best branch, value, outcome split, top alternatives).
#include <memory>
#include <string>
#include <vector>

#include "plan/freekick_domain.hpp"

namespace sslkit::plan {

struct PlannerOptions {
  SearchOptions search;
  RaceParams race;
  RuleOptions rule_options;      // kick-deadline margin, dribbling limit
  std::uint64_t seed = 1;
  std::uint64_t max_nodes = 0;   // anytime budget in search nodes (deterministic); 0 = none
  double max_seconds = 0;        // [s] wall-time budget from the start of decide() (not
                                 // deterministic); 0 = none. See decide_within().
  double stop_reserve = 100e-6;  // [s] a timed search stops this long before the deadline (at most
                                 // a tenth of the budget): a domain call between two clock checks
                                 // (races, the shot heuristic) takes up to ~80 us with the
                                 // one-touch options, stopping and building the decision ~10 us
                                 // (p50); 50 us gave wall p99 1.03 ms at 1 ms; bench BM_Anytime
  int alternatives = 5;          // top-k routines reported
};

struct OutcomeShare {
  std::string name;  // received, goal, intercepted, out, loose, saved, wide
  double p = 0;
};

struct Decision {
  bool valid = false;            // false: no legal branch (every option broke a rule)
  int context = -1;              // index into the domain's contexts
  int routine = -1;              // index into the routine book
  std::string routine_name;
  std::vector<Action> branch;    // root's child first, down to the primitive
  std::vector<std::string> branch_names;
  Action first;                  // the place kicker's subtask (Pass/Lob/Shoot/Dribble/Position)
  Kick kick;                     // the kick of `first`, if it is one
  bool is_kick = false;
  double value = kNegInf;
  std::vector<OutcomeShare> outcomes;
  struct Alternative {
    std::string routine;
    double value;
  };
  std::vector<Alternative> alternatives;
  std::uint64_t rollouts = 0, nodes = 0;
  bool budget_exhausted = false;
  bool defaulted = false;        // time budget: the branch below the last searched step follows
                                 // the default order (first legal child), not the search
  bool hinted = false;           // time budget: nothing searched in time; the previous decision's
                                 // branch, still legal, was returned
  std::int64_t spent_ns = 0;     // monotonic_ns() when the search found the deadline passed (0: never)
};

class FreeKickPlanner {
 public:
  FreeKickPlanner(const RoutineBook& book, const OpponentConfig& opp, const RuleSet& rules, PlannerOptions opt = {});
  FreeKickPlanner(const FreeKickPlanner& o);
  FreeKickPlanner& operator=(const FreeKickPlanner&) = delete;  // the domain holds references
  ~FreeKickPlanner();
  // Plans from s0 over the applicable routines (or only the listed book indices), within the
  // options' budgets (max_seconds > 0: decide_within(max_seconds)).
  Decision decide(const FkState& s0, int goalie, const std::vector<int>* only = nullptr);
  // Anytime: returns a legal decision by `seconds` of wall time after the call starts, the
  // routines' preparation included (0 = as soon as possible: the previous decision's branch if
  // it is still legal, else the first legal branch in the default order). Once the deadline passes the search stops (MaxqConfig's BudgetMode::kStop):
  // the best branch searched so far, completed by the default order where it was cut. The node
  // budget, if set, applies as well. With a deadline that is never reached the decision is the
  // same as decide()'s.
  Decision decide_within(const FkState& s0, int goalie, const std::vector<int>* only, double seconds);
  // "" if d is a command the robots may execute from s0 (the state of the last decide): valid,
  // each step a child of the one above it, composites active, the primitive legal under the
  // rule set; else what is wrong. For tests and benchmarks of the anytime answer.
  std::string check_decision(const Decision& d, const FkState& s0) const;
  FreeKickDomain& domain() { return domain_; }
  const PlannerOptions& options() const { return opt_; }
  void set_budget(std::uint64_t max_nodes, double max_seconds) {
    opt_.max_nodes = max_nodes;
    opt_.max_seconds = max_seconds;
  }

 private:
  Decision run(const FkState& s0, int goalie, const std::vector<int>* only, std::int64_t deadline_ns);

  PlannerOptions opt_;
  FreeKickDomain domain_;
  // Kept across decisions: its cache (2 MB) would cost more to allocate and clear than a 1 ms
  // search. Entries are per decision (generation), so reuse does not change any result.
  std::unique_ptr<MaxqPlanner<FkState>> search_;
  // The last valid decision (book routine, branch), the hint of a search that finds nothing.
  int last_routine_ = -1;
  Branch last_branch_;
};

}  // namespace sslkit::plan
