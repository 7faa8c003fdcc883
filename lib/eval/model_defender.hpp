#pragma once
// The opponent in the simulator: a sim::Controller that defends our free kick
// the way a DefenseModel says (SRC: "a simulator written to defend against our
// team"). Positions come from lib/plan's defence families (plan::defense_positions,
// one implementation); this adds only the behaviour in time:
//   - set-up (STOP and until the ball is in play): every robot holds its slot,
//     recomputed each control tick from the current ball and attackers (markers
//     follow their men), plus a per-kick position jitter (model.position_sigma);
//   - reaction (after the ball is in play and reaction.delay has passed): the
//     goalie covers shots on the goal line; the others chase per reaction.chase:
//       "ball"     the two robots with the earliest interception go for the ball,
//       "receiver" the earliest interceptor goes for the ball, markers stay on
//                  their men, the rest hold their (moving) slots,
//       "hold"     only the goalie reacts; the rest shift with the ball.
// Speed and acceleration limits after the kick are the world's robot spec for
// the defending team (set them from reaction.acc / reaction.vel, see
// defender_spec()).
#include <cstdint>
#include <memory>

#include "eval/defense_model.hpp"
#include "sim/controllers.hpp"

namespace sslkit::eval {

// The defending team's robot limits for the model (acc, brake and speed from reaction).
sim::RobotSpec defender_spec(const DefenseModel& m, sim::RobotSpec base = {});

// `seed` draws the per-kick jitter (use the kick's scene seed, so every policy
// meets the same defence). `goalie_id`: the robot id that plays goalie.
sim::Controller make_model_defender(std::shared_ptr<const DefenseModel> model, std::uint64_t seed,
                                    std::uint32_t goalie_id = 0);

// Teleports `team`'s robots onto their set-up slots (with the same jitter as
// make_model_defender with the same seed): the position after a full STOP.
void place_defenders(sim::World& w, const sim::RefereeModel& ref, sim::TeamColor team,
                     std::shared_ptr<const DefenseModel> model, std::uint64_t seed, std::uint32_t goalie_id = 0);

}  // namespace sslkit::eval
