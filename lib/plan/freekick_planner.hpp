#pragma once
// One free-kick decision: MAXQ-OP over the free-kick hierarchy from the current state, and the
// explainable result (chosen routine, best branch, value, outcome split, top alternatives).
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
  double max_seconds = 0;        // wall-time budget (not deterministic); 0 = none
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
};

class FreeKickPlanner {
 public:
  FreeKickPlanner(const RoutineBook& book, const OpponentConfig& opp, const RuleSet& rules, PlannerOptions opt = {});
  // Plans from s0 over the applicable routines (or only the listed book indices).
  Decision decide(const FkState& s0, int goalie, const std::vector<int>* only = nullptr);
  FreeKickDomain& domain() { return domain_; }
  const PlannerOptions& options() const { return opt_; }
  void set_budget(std::uint64_t max_nodes, double max_seconds) {
    opt_.max_nodes = max_nodes;
    opt_.max_seconds = max_seconds;
  }

 private:
  PlannerOptions opt_;
  FreeKickDomain domain_;
};

}  // namespace sslkit::plan
