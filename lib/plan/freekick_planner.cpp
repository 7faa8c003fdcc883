#include "plan/freekick_planner.hpp"

#include <algorithm>

namespace sslkit::plan {

FreeKickPlanner::FreeKickPlanner(const RoutineBook& book, const OpponentConfig& opp, const RuleSet& rules,
                                 PlannerOptions opt)
    : opt_(std::move(opt)), domain_(book, opp, rules, opt_.search, opt_.race, opt_.rule_options) {}

Decision FreeKickPlanner::decide(const FkState& s0, int goalie, const std::vector<int>* only) {
  Decision d;
  domain_.prepare(s0, goalie, only);
  domain_.reset_rollouts();
  MaxqConfig cfg = domain_.planner_config(opt_.seed, opt_.max_nodes);
  cfg.max_seconds = opt_.max_seconds;
  MaxqPlanner<FkState> planner(domain_, cfg);
  Evaluation e = planner.plan({kFreeKick, 0}, s0);
  d.rollouts = domain_.rollouts();
  d.nodes = planner.stats().nodes;
  d.budget_exhausted = planner.stats().budget_exhausted;
  // Alternatives: every routine's value, best first (ties by book order, so output is stable).
  std::vector<ChildValue> kids = planner.root_children();
  std::stable_sort(kids.begin(), kids.end(), [](const ChildValue& a, const ChildValue& b) { return a.value > b.value; });
  for (const auto& k : kids) {
    if (static_cast<int>(d.alternatives.size()) >= opt_.alternatives) break;
    if (k.value == kNegInf) continue;
    int c = FreeKickDomain::ctx_of(k.action.param);
    d.alternatives.push_back({domain_.book().routines[static_cast<std::size_t>(domain_.contexts()[static_cast<std::size_t>(c)].routine)].name, k.value});
  }
  if (e.value == kNegInf || e.branch.size == 0) return d;
  d.valid = true;
  d.value = e.value;
  for (int i = 0; i < e.branch.size; ++i) {
    d.branch.push_back(e.branch.steps[static_cast<std::size_t>(i)]);
    d.branch_names.push_back(domain_.name(e.branch.steps[static_cast<std::size_t>(i)], s0));
  }
  d.context = FreeKickDomain::ctx_of(d.branch[0].param);
  d.routine = domain_.contexts()[static_cast<std::size_t>(d.context)].routine;
  d.routine_name = domain_.book().routines[static_cast<std::size_t>(d.routine)].name;
  if (d.branch.size() >= 2) d.first = d.branch[1];
  if (d.first.task == kPass || d.first.task == kLob || d.first.task == kShoot) {
    d.is_kick = true;
    d.kick = domain_.kick_of(d.first, s0);
    RaceResult r = domain_.race_of(d.first, s0);
    bool shot = d.first.task == kShoot;
    d.outcomes.push_back({shot ? "goal" : "received", r.p_success});
    d.outcomes.push_back({shot ? "saved" : "intercepted", r.p_intercepted + (shot ? r.p_loose : 0.0)});
    d.outcomes.push_back({shot ? "wide" : "out", r.p_out});
    if (!shot) d.outcomes.push_back({"loose", r.p_loose});
  } else if (d.first.valid()) {
    d.outcomes.push_back({d.first.task == kPosition ? "wait" : "dribble", 1.0});
  }
  return d;
}

}  // namespace sslkit::plan
