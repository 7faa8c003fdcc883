#include "eval/batch.hpp"

#include "core/diag.hpp"
#include "core/error.hpp"
#include "eval/defense_model.hpp"
#include "eval/planner_attacker.hpp"

namespace sslkit::eval {

BatchConfig make_batch_config(const BatchOptions& o) {
  BatchConfig c;
  c.seed = o.seed;
  c.kicks = o.kicks;
  if (o.kicks == 0) throw UsageError("--kicks must be at least 1");
  auto rules = RuleSet::named(o.rules);
  if (!rules) throw UsageError("unknown rule set '" + o.rules + "' (2017, div-a, div-b)", "--rules");
  c.rules = *rules;
  c.restarts = o.restarts.empty() ? RestartDistribution::default_mix(c.rules)
                                  : RestartDistribution::load(o.restarts, c.rules);
  c.policies = Policy::parse_list(o.policies);
  c.opponents = load_opponents(o.opponents);
  for (const auto& opp : c.opponents) {
    const auto& m = defense_model_of(opp);
    if (m.rules != c.rules.name)
      warn("defence model '" + m.name + "' was made for rules " + m.rules + ", running under " + c.rules.name,
           opp.source);
  }
  c.mode = o.fast ? "fast" : "full";
  if (!o.initial_action.empty()) c.extra["initial_action_file"] = o.initial_action;
  if (!o.routines.empty()) c.extra["routines_file"] = o.routines;
  return c;
}

KickSimSettings make_kick_settings(const BatchOptions& o, const BatchConfig& cfg) {
  KickSimSettings s;
  s.full_chain = !o.fast;
  bool planner = false;
  for (const auto& p : cfg.policies) planner |= p.kind != Policy::Kind::kPrimitive;
  if (planner) s.attacker = make_planner_attackers(cfg, o.routines);
  if (!o.initial_action.empty())
    throw UsageError("--initial-action is not implemented in this version of ssl-evaluate run");
  return s;
}

Report run_evaluation(const BatchOptions& o) {
  BatchConfig cfg = make_batch_config(o);
  KickSimSettings settings = make_kick_settings(o, cfg);
  RunOptions ro;
  ro.threads = o.threads;
  if (!o.shard.empty()) ro.shard = Shard::parse(o.shard);
  ro.progress = o.progress;
  return run_batch(cfg, make_kick_simulator(cfg, settings), ro);
}

}  // namespace sslkit::eval
