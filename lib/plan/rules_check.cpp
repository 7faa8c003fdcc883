#include "plan/rules_check.hpp"

namespace sslkit::plan {

const char* violation_name(Violation v) {
  switch (v) {
    case Violation::kNone: return "none";
    case Violation::kBallSpeed: return "ball-speed";
    case Violation::kDoubleTouch: return "double-touch";
    case Violation::kDefenseArea: return "defense-area";
    case Violation::kDribbleDistance: return "dribble-distance";
    case Violation::kKickDeadline: return "kick-deadline";
    case Violation::kKeepOut: return "keep-out";
    case Violation::kOutOfField: return "out-of-field";
  }
  return "?";
}

Violation RuleChecker::kick_speed(double speed3d) const {
  // A hair of tolerance: candidates computed at exactly the cap must pass.
  return speed3d > r_.max_ball_speed + 1e-9 ? Violation::kBallSpeed : Violation::kNone;
}

Violation RuleChecker::touch(const FkState& s, int robot) const {
  // Before another robot touched, the place kicker may touch once: the restart kick itself.
  if (s.in_play && s.passes == 0 && robot == s.place_kicker && s.end == End::kNone) return Violation::kDoubleTouch;
  return Violation::kNone;
}

Violation RuleChecker::attacker_point(const Vec2& p) const {
  if (!r_.field.in_field(p)) return Violation::kOutOfField;
  if (r_.field.in_defense_area(p, +1, r_.defense_area_margin)) return Violation::kDefenseArea;
  if (r_.field.in_defense_area(p, -1, 0)) return Violation::kDefenseArea;
  return Violation::kNone;
}

Violation RuleChecker::dribble(const FkState& s, double extra) const {
  return s.dribbled + extra > o_.dribble_limit + 1e-9 ? Violation::kDribbleDistance : Violation::kNone;
}

Violation RuleChecker::time_before_kick(const FkState& s, double extra) const {
  if (s.in_play) return Violation::kNone;
  return s.t + extra > kick_deadline() ? Violation::kKickDeadline : Violation::kNone;
}

Violation RuleChecker::defender_point(const Vec2& p, const Vec2& ball, bool goalie) const {
  if (!r_.field.in_field(p, r_.field.boundary_width)) return Violation::kOutOfField;
  if ((p - ball).norm() < keep_out_radius() - 1e-9) return Violation::kKeepOut;
  if (!goalie && r_.field.in_defense_area(p, -1, 0)) return Violation::kDefenseArea;
  return Violation::kNone;
}

}  // namespace sslkit::plan
