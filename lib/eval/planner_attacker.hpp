#pragma once
// Our team in the simulator for the planner policies: lib/plan's closed-loop
// Controller (MAXQ-OP over the routine book) fed with the simulator's truth
// (--fast) and the referee model's messages; its RobotCommands drive lib/sim.
//   planner         the full choice over the applicable routines
//   random          one routine of the kick's zone, drawn from the kick seed
//   fixed:ROUTINE   only that routine (the planner still picks its actions)
#include <memory>
#include <string>

#include "eval/kick_sim.hpp"
#include "plan/routines.hpp"

namespace sslkit::eval {

// Loads the routine book (`path`, or data/routines/routines.json of the source
// tree when empty) and checks every fixed:ROUTINE policy against it.
AttackerFactory make_planner_attackers(const BatchConfig& cfg, const std::string& routines_path);

}  // namespace sslkit::eval
