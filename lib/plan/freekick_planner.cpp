#include "plan/freekick_planner.hpp"

#include <algorithm>

namespace sslkit::plan {

FreeKickPlanner::FreeKickPlanner(const RoutineBook& book, const OpponentConfig& opp, const RuleSet& rules,
                                 PlannerOptions opt)
    : opt_(std::move(opt)), domain_(book, opp, rules, opt_.search, opt_.race, opt_.rule_options) {
  // Allocated here, not in the first (possibly timed) decision.
  search_ = std::make_unique<MaxqPlanner<FkState>>(domain_, domain_.planner_config(opt_.seed, opt_.max_nodes));
}

// A copy gets its own search (bound to its own domain); nothing of the last decision is shared.
FreeKickPlanner::FreeKickPlanner(const FreeKickPlanner& o)
    : opt_(o.opt_), domain_(o.domain_),
      search_(std::make_unique<MaxqPlanner<FkState>>(domain_, domain_.planner_config(opt_.seed, opt_.max_nodes))),
      last_routine_(o.last_routine_), last_branch_(o.last_branch_) {}

FreeKickPlanner::~FreeKickPlanner() = default;

Decision FreeKickPlanner::decide(const FkState& s0, int goalie, const std::vector<int>* only) {
  if (opt_.max_seconds > 0) return decide_within(s0, goalie, only, opt_.max_seconds);
  return run(s0, goalie, only, kNoDeadline);
}

Decision FreeKickPlanner::decide_within(const FkState& s0, int goalie, const std::vector<int>* only, double seconds) {
  // The clock starts now: the routines' preparation below counts against the budget.
  const std::int64_t start = monotonic_ns();
  const double budget = std::max(0.0, seconds);
  const double search = budget - std::clamp(opt_.stop_reserve, 0.0, 0.1 * budget);
  return run(s0, goalie, only, start + static_cast<std::int64_t>(search * 1e9));
}

Decision FreeKickPlanner::run(const FkState& s0, int goalie, const std::vector<int>* only, std::int64_t deadline_ns) {
  Decision d;
  domain_.prepare(s0, goalie, only);
  domain_.reset_rollouts();
  MaxqConfig cfg = domain_.planner_config(opt_.seed, opt_.max_nodes);
  const bool timed = deadline_ns != kNoDeadline;
  // Past a deadline nothing more is searched (kStop); node budgets alone keep the fixed-shape
  // fallback (their decisions are deterministic and the batch evaluation is tuned on them).
  if (timed) cfg.budget_mode = BudgetMode::kStop;
  search_->configure(std::move(cfg));
  // The hint: the last decision's branch with its routine's current context index (the
  // engine returns it only if nothing was searched in time and it is still legal).
  Branch hint;
  if (timed && last_routine_ >= 0) {
    const auto& ctxs = domain_.contexts();
    for (std::size_t c = 0; c < ctxs.size(); ++c) {
      if (ctxs[c].routine != last_routine_) continue;
      hint = last_branch_;
      for (int i = 0; i < hint.size; ++i) {
        std::int32_t& p = hint.steps[static_cast<std::size_t>(i)].param;
        p = FreeKickDomain::pack(FreeKickDomain::owner_of(p), static_cast<int>(c), FreeKickDomain::local_of(p));
      }
      break;
    }
  }
  search_->set_hint(hint);
  MaxqPlanner<FkState>& planner = *search_;
  Evaluation e = planner.plan_until({kFreeKick, 0}, s0, deadline_ns);
  d.rollouts = domain_.rollouts();
  d.nodes = planner.stats().nodes;
  d.budget_exhausted = planner.stats().budget_exhausted;
  d.defaulted = planner.stats().defaulted;
  d.spent_ns = planner.stats().spent_ns;
  d.hinted = planner.stats().hinted;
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
  last_branch_ = e.branch;
  d.value = e.value;
  for (int i = 0; i < e.branch.size; ++i) {
    d.branch.push_back(e.branch.steps[static_cast<std::size_t>(i)]);
    d.branch_names.push_back(domain_.name(e.branch.steps[static_cast<std::size_t>(i)], s0));
  }
  d.context = FreeKickDomain::ctx_of(d.branch[0].param);
  d.routine = domain_.contexts()[static_cast<std::size_t>(d.context)].routine;
  d.routine_name = domain_.book().routines[static_cast<std::size_t>(d.routine)].name;
  last_routine_ = d.routine;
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

std::string FreeKickPlanner::check_decision(const Decision& d, const FkState& s0) const {
  if (!d.valid) return "not valid";
  if (d.branch.empty() || d.branch.front().task != kRoutine) return "branch does not start with a routine";
  if (!domain_.is_primitive(d.branch.back().task)) return "branch ends above a primitive";
  std::vector<Action> kids;
  Action parent{kFreeKick, 0};
  for (const Action& a : d.branch) {
    kids.clear();
    domain_.children(parent, s0, kids);
    if (std::find(kids.begin(), kids.end(), a) == kids.end())
      return std::string(fk_task_name(a.task)) + " is not a child of " + fk_task_name(parent.task);
    if (domain_.is_primitive(a.task)) {
      if (domain_.reward(a, s0) == kNegInf) return std::string(fk_task_name(a.task)) + " breaks a rule";
    } else {
      if (domain_.terminal(a, s0)) return std::string(fk_task_name(a.task)) + " is already done";
      if (!domain_.active(a, s0)) return std::string(fk_task_name(a.task)) + " is not active";
    }
    parent = a;
  }
  if (d.context != FreeKickDomain::ctx_of(d.branch.front().param)) return "context differs from the branch";
  return "";
}

}  // namespace sslkit::plan
