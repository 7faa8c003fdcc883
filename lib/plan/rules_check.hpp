#pragma once
// Rule checks by rule set (2017, div-a, div-b) for planned branches and skills. The planner
// treats a violating subtask as outside its scope (value -inf), so it is never chosen.
// Frame: attacking frame (we attack +x; our defence area is at -x).
#include "geom/rules.hpp"
#include "plan/world.hpp"

namespace sslkit::plan {

enum class Violation {
  kNone,
  kBallSpeed,       // kick faster than the rule set's cap (3-D speed)
  kDoubleTouch,     // the place kicker touches again before another robot did
  kDefenseArea,     // an attacker in / too close to the opponent defence area, or ours
  kDribbleDistance, // carried farther than the dribbling limit
  kKickDeadline,    // the restart would not be taken before the deadline minus the margin
  kKeepOut,         // a defender within the keep-out distance of the ball at their free kick
  kOutOfField,
};
const char* violation_name(Violation v);

struct RuleOptions {
  double deadline_margin = 1.5;   // [s] kick this long before the restart deadline (TIGERs keep 1.5 s)
  double dribble_limit = 1.0;     // [m] rules: 1 m
  double keep_out_extra = 0.09;   // [m] robot radius added to the 0.5 m (autoref measures to the hull)
};

class RuleChecker {
 public:
  explicit RuleChecker(const RuleSet& rules, RuleOptions opt = {}) : r_(rules), o_(opt) {}
  const RuleSet& rules() const { return r_; }
  const RuleOptions& options() const { return o_; }

  // Last moment to kick, [s] since the free-kick command.
  double kick_deadline() const { return r_.free_kick_time - o_.deadline_margin; }

  Violation kick_speed(double speed3d) const;
  // Robot `robot` (index into ours) touching the ball in state s.
  Violation touch(const FkState& s, int robot) const;
  // An attacker standing or receiving at p (attacking frame).
  Violation attacker_point(const Vec2& p) const;
  // The holder carrying the ball `extra` metres more.
  Violation dribble(const FkState& s, double extra) const;
  // Spending `extra` seconds more before the restart kick.
  Violation time_before_kick(const FkState& s, double extra) const;
  // One of our defenders at p when THEY take a free kick from `ball` (attacking frame: our
  // goal at -x). `goalie` may stand in our defence area.
  Violation defender_point(const Vec2& p, const Vec2& ball, bool goalie) const;
  double keep_out_radius() const { return r_.defender_distance + o_.keep_out_extra; }

 private:
  RuleSet r_;
  RuleOptions o_;
};

}  // namespace sslkit::plan
