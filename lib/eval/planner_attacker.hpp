#pragma once
// Our team in the simulator for the planner policies: lib/plan's closed-loop
// Controller (MAXQ-OP over the routine book) fed with the simulator's truth
// (--fast) and the referee model's messages; its RobotCommands drive lib/sim.
//   planner         the full choice over the applicable routines
//   random          one routine of the kick's zone, drawn from the kick seed
//   fixed:ROUTINE   only that routine (the planner still picks its actions)
//   planner+initial the planner with the opponent's initial action forced
#include <functional>
#include <memory>
#include <string>

#include "eval/kick_sim.hpp"
#include "plan/controller.hpp"
#include "plan/routines.hpp"

namespace sslkit::eval {

// The lib/plan Controller that plays one kick of a planner policy (budgets, seed,
// allowed routines; planner+initial: the opponent's initial action from
// cfg.extra["initial_actions"]). The controller refers to the routine book the
// factory holds: keep the factory alive while the controller is used.
using PlannerFactory = std::function<std::unique_ptr<plan::Controller>(const KickSetup& kick)>;
PlannerFactory make_planner_factory(const BatchConfig& cfg, const std::string& routines_path);

// Loads the routine book (`path`, or data/routines/routines.json of the source
// tree when empty) and checks every fixed:ROUTINE policy against it.
AttackerFactory make_planner_attackers(const BatchConfig& cfg, const std::string& routines_path);

}  // namespace sslkit::eval
