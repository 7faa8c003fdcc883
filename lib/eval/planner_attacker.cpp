#include "eval/planner_attacker.hpp"

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "eval/kick_sim.hpp"
#include "plan/opponent.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "sslkit.pb.h"

namespace sslkit::eval {

namespace {
constexpr double kChipElevation = 0.7853981633974483;  // [rad] 45 deg, the kicker's chip angle
// [nodes] refinement budget per fused frame in the full chain (fast mode: 250).
constexpr std::uint64_t kFullChainRefineNodes = 150;

// The planner's decisions into the diagnostic kick trace (kick_sim.hpp: SSLKIT_KICK_TRACE).
void trace_plan(const KickSetup& k, const Plan& p, double t) {
  nlohmann::json j{{"kind", "plan"}, {"o", k.opponent->name}, {"pol", k.policy->name()}, {"i", k.index},
                   {"t", std::round(t * 1e4) / 1e4}, {"ph", p.phase()}, {"r", p.routine()},
                   {"v", p.expected_value()}};
  j["b"] = std::vector<std::string>(p.branch().begin(), p.branch().end());
  nlohmann::json oc = nlohmann::json::object();
  for (const auto& o : p.outcomes()) oc[o.name()] = o.probability();
  j["oc"] = std::move(oc);
  // The routines' root values of the last full choice (every routine while tracing, below).
  nlohmann::json alt = nlohmann::json::array();
  for (const auto& a : p.alternatives()) alt.push_back({a.routine(), a.expected_value()});
  j["alt"] = std::move(alt);
  kick_trace_write(j.dump());
}

struct PlannerRun {
  std::unique_ptr<plan::Controller> ctl;
  std::uint64_t frame = 0;
};
}  // namespace

PlannerFactory make_planner_factory(const BatchConfig& cfg, const std::string& routines_path) {
  std::string path = routines_path.empty() ? std::string(SSLKIT_DATA_DIR) + "/routines/routines.json" : routines_path;
  auto book = std::make_shared<const plan::RoutineBook>(plan::RoutineBook::load(path, cfg.rules));
  for (const auto& p : cfg.policies)
    if (p.kind == Policy::Kind::kFixed && book->find(p.routine) < 0)
      throw UsageError("no routine '" + p.routine + "' in the routine book", path);
  // planner+initial: per-opponent initial actions as batch.cpp stored them (lib/plan's own
  // parser reads them back, so the format is the one of data/opponents/*.json).
  auto initial = std::make_shared<std::map<std::string, plan::InitialAction>>();
  if (cfg.extra.contains("initial_actions"))
    for (const auto& [name, a] : cfg.extra["initial_actions"].items())
      (*initial)[name] =
          plan::OpponentConfig::from_json(nlohmann::json{{"initial_action", a}}, "initial action of " + name).initial;
  // ... and their routine tables per zone and defence set-up (learn-routines), parsed by lib/plan too.
  auto tables = std::make_shared<std::map<std::string, plan::OpponentConfig>>();
  for (const char* key : {"zone_routines", "formation_routines"})
    if (cfg.extra.contains(key))
      for (const auto& [name, z] : cfg.extra[key].items()) {
        plan::OpponentConfig t = plan::OpponentConfig::from_json(nlohmann::json{{key, z}}, std::string(key) + " of " + name);
        plan::OpponentConfig& into = (*tables)[name];
        if (!t.zone_routines.empty()) into.zone_routines = std::move(t.zone_routines);
        if (!t.formation_routines.empty()) into.formation_routines = std::move(t.formation_routines);
      }
  const RuleSet rules = cfg.rules;
  const bool full_chain = cfg.mode == "full";
  return [book, rules, initial, tables, full_chain](const KickSetup& k) -> std::unique_ptr<plan::Controller> {
    plan::OpponentConfig opp;
    opp.name = k.opponent->name;
    if (k.policy->kind == Policy::Kind::kFixed) {
      opp.allow = {k.policy->routine};
    } else if (k.policy->kind == Policy::Kind::kRandom) {
      plan::Zone z = plan::classify_zone(k.restart, rules.field);
      std::vector<std::string> names;
      for (const auto& r : book->routines)
        if (r.zone == z) names.push_back(r.name);
      if (!names.empty()) {
        Rng rng(k.kick_seed);
        opp.allow = {names[rng.below(names.size())]};
      }
    } else if (k.policy->kind == Policy::Kind::kPlannerInitial) {
      auto it = initial->find(k.opponent->name);
      if (it != initial->end()) opp.initial = it->second;
      if (auto t = tables->find(k.opponent->name); t != tables->end()) {
        opp.zone_routines = t->second.zone_routines;
        opp.formation_routines = t->second.formation_routines;
      }
    }
    plan::ControllerOptions co;
    co.team = BLUE;
    co.rules = rules;
    co.planner.seed = k.kick_seed;
    // Batch budgets (deterministic node counts): a tenth of the live tool's defaults
    // per frame, so 1000 kicks fit in minutes; the live tool keeps its own.
    co.choice_nodes = 10000;
    co.refine_nodes = 250;
    // The full chain adds the camera model and fusion (~22 ms per kick) and decides on every
    // fused frame: a smaller refinement keeps 1000 kicks within a minute on 2 cores.
    if (full_chain) co.refine_nodes = kFullChainRefineNodes;
    // --fast hands the controller the simulator's truth: its robot velocities do not lag.
    co.commanded_velocity = full_chain;
    // Our robots' limits as lib/sim gives them (acceleration, braking, 3 m/s).
    co.planner.race.own = MotionLimits{3.0, 6.0, 3.0, 0.0};
    co.skills.limits = co.planner.race.own;
    // A fixed routine is played from every restart (the "one script always" baseline), not
    // only from its own zone (where the others would get no routine at all).
    // random keeps its draw from the kick's zone (opp.allow above).
    // The planner may choose any routine from any restart, too: it then has every fixed
    // routine among its options (measured, seed 2017, 400 kicks: 22 -> 26 goals).
    co.planner.search.match_zone = false;
    // Tracing: every routine's root value goes into the plan lines (reporting only).
    if (kick_trace_enabled()) co.planner.alternatives = 64;
    // The book outlives the controller: the factory (holding `book`) lives for the whole batch.
    return std::make_unique<plan::Controller>(*book, opp, co);
  };
}

AttackerFactory make_planner_attackers(const BatchConfig& cfg, const std::string& routines_path) {
  PlannerFactory planners = make_planner_factory(cfg, routines_path);
  return [planners](const KickSetup& k, const sim::World&) -> sim::Controller {
    if (k.policy->kind == Policy::Kind::kPrimitive) return primitive_attacker();
    auto run = std::make_shared<PlannerRun>();
    run->ctl = planners(k);
    const bool diag = kick_trace_enabled();
    const KickSetup ks = k;
    return [run, planners, diag, ks](const sim::World& w, const sim::RefereeModel& ref, sim::TeamColor,
                                     sim::TeamCommands& out) {
      WorldState ws;
      w.to_truth(&ws, run->frame++);
      Referee msg;
      ref.fill(w.time(), &msg);
      auto o = run->ctl->step(ws, &msg, w.time());
      if (diag)
        for (const auto& pl : o.plans) trace_plan(ks, pl, w.time());
      for (const auto& c : o.commands.commands()) {
        sim::SimCommand sc = sim::SimCommand::local({c.vel_forward(), c.vel_left()}, c.vel_angular());
        if (c.kick() != KICK_NONE) {
          sc.kick_speed = c.kick_speed();
          sc.kick_angle = c.kick() == KICK_CHIP ? kChipElevation : 0.0;
        }
        sc.dribbler = c.dribbler();
        out.set(c.id(), sc);
      }
    };
  };
}

}  // namespace sslkit::eval
