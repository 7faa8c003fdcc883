#include "eval/batch.hpp"

#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "eval/defense_model.hpp"
#include "eval/full_chain.hpp"
#include "eval/planner_attacker.hpp"
#include "plan/opponent.hpp"
#include "radio/codec.hpp"

namespace sslkit::eval {

namespace {

// {"corner": ..., "side": ...} from a table keyed by plan::Zone (the file format again).
template <class T>
nlohmann::json by_zone_name(const std::map<plan::Zone, T>& m) {
  nlohmann::json z = nlohmann::json::object();
  for (const auto& [zone, x] : m) z[plan::zone_name(zone)] = x;
  return z;
}

// --initial-action: loads each file with lib/plan's loader (the one ssl-plan-freekick uses),
// keeps its initial action per opponent model in c.extra["initial_actions"] (so it is part
// of the report's configuration) and adds the policy planner+initial when missing.
void add_initial_actions(const BatchOptions& o, BatchConfig& c) {
  bool has_policy = false;
  for (const auto& p : c.policies) has_policy |= p.kind == Policy::Kind::kPlannerInitial;
  if (o.initial_actions.empty()) {
    if (has_policy) throw UsageError("policy planner+initial needs --initial-action FILE", "--policy");
    return;
  }
  std::set<std::string> names;
  for (const auto& opp : c.opponents) names.insert(opp.name);
  std::map<std::string, plan::OpponentConfig> given;
  std::optional<plan::OpponentConfig> fallback;
  for (const auto& item : o.initial_actions) {
    std::string target, path = item;
    if (auto eq = item.find('='); eq != std::string::npos) target = item.substr(0, eq), path = item.substr(eq + 1);
    if (path.empty()) throw UsageError("no file in '" + item + "'", "--initial-action");
    plan::OpponentConfig oc = plan::OpponentConfig::load(path);
    if (target.empty()) {
      target = oc.name;
      // A file for "default" (learn-routines --generic) plays every opponent without its own.
      if (target == "default" && !names.count(target)) target = "*";
      else if (!names.count(target))
        throw UsageError("the file is for opponent '" + target +
                             "', which is not among the opponent models; use OPPONENT=FILE (or *=FILE for all)",
                         path);
    } else if (target != "*" && !names.count(target)) {
      throw UsageError("no opponent model named '" + target + "'", "--initial-action " + item);
    }
    if (!oc.initial.forced() && oc.zone_routines.empty() && oc.formation_routines.empty())
      warn("no initial action and no zone_routines in the file: planner+initial plays as planner here", path);
    if (target == "*") {
      if (fallback) throw UsageError("*=FILE given twice", "--initial-action");
      fallback = oc;
    } else if (!given.emplace(target, oc).second) {
      throw UsageError("two initial actions for opponent '" + target + "'", "--initial-action");
    }
  }
  nlohmann::json j = nlohmann::json::object(), zr = nlohmann::json::object(), fr = nlohmann::json::object();
  for (const auto& opp : c.opponents) {
    auto it = given.find(opp.name);
    std::optional<plan::OpponentConfig> oc = it != given.end() ? std::optional(it->second) : fallback;
    if (!oc) continue;
    if (oc->initial.forced()) {
      nlohmann::json e = {{"type", plan::action_type_name(oc->initial.type)}};
      if (!oc->initial.role.empty()) e["role"] = oc->initial.role;
      j[opp.name] = e;
    }
    if (!oc->zone_routines.empty()) zr[opp.name] = by_zone_name(oc->zone_routines);
    if (!oc->formation_routines.empty()) fr[opp.name] = by_zone_name(oc->formation_routines);
  }
  c.extra["initial_actions"] = j;
  // Only when a file has them: reports of initial-action-only batches keep their old form.
  if (!zr.empty()) c.extra["zone_routines"] = zr;
  if (!fr.empty()) c.extra["formation_routines"] = fr;
  if (!has_policy) {
    Policy p;
    p.kind = Policy::Kind::kPlannerInitial;
    c.policies.push_back(p);
  }
}

}  // namespace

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
  add_initial_actions(o, c);
  if (!o.fast) {
    // The chain's settings are part of the experiment: runs with other settings never merge.
    FullChainSettings fc;
    c.extra["full_chain"] = {{"cameras", default_camera_count(c.rules.field)},
                             {"camera_rate", fc.camera.rate},
                             {"predict", fc.predict},
                             {"radio", "codec v" + std::to_string(radio::kVersion)},
                             {"radio_rate", fc.radio.rate_hz}};
  }
  if (!o.routines.empty()) c.extra["routines_file"] = o.routines;
  return c;
}

KickSimSettings make_kick_settings(const BatchOptions& o, const BatchConfig& cfg, ChainProfile* profile) {
  KickSimSettings s;
  s.full_chain = !o.fast;
  bool planner = false;
  for (const auto& p : cfg.policies) planner |= p.kind != Policy::Kind::kPrimitive;
  if (o.fast) {
    if (planner) s.attacker = make_planner_attackers(cfg, o.routines);
  } else {
    s.attacker_run =
        make_full_chain_attackers(cfg, planner ? make_planner_factory(cfg, o.routines) : PlannerFactory{}, {}, profile);
  }
  return s;
}

KickSimSettings make_kick_settings(const BatchOptions& o, const BatchConfig& cfg) {
  return make_kick_settings(o, cfg, nullptr);
}

Report run_evaluation(const BatchOptions& o, ChainProfile* profile) {
  BatchConfig cfg = make_batch_config(o);
  KickSimSettings settings = make_kick_settings(o, cfg, profile);
  RunOptions ro;
  ro.threads = o.threads;
  if (!o.shard.empty()) ro.shard = Shard::parse(o.shard);
  ro.progress = o.progress;
  return run_batch(cfg, make_kick_simulator(cfg, settings), ro);
}

Report run_evaluation(const BatchOptions& o) { return run_evaluation(o, nullptr); }

}  // namespace sslkit::eval
