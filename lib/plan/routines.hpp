#pragma once
// Free-kick routines as data (data/routines/routines.json; schema in
// docs/tools/ssl-plan-freekick.md): what each teammate does while the place kicker decides.
// Points are written in frames a coach thinks in and mirrored to the ball's side of the field:
//   "goal": origin at the opponent goal centre, x into the field, y towards the ball's touch line;
//   "area": origin at the middle of the opponent defence area's front edge, same axes;
//   "ball": origin at the ball, x towards the opponent goal, y towards the ball's touch line.
// Everything is resolved in the attacking frame (we attack +x).
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "geom/rules.hpp"
#include "plan/rules_check.hpp"

namespace sslkit::plan {

enum class Zone { kCorner, kSide, kCentral, kOwnHalf };
const char* zone_name(Zone z);
// The zone of a free kick from `ball` (attacking frame).
Zone classify_zone(const Vec2& ball, const Field& f);

enum class Behavior { kReceive, kRun, kDecoy, kScreen, kSupport };
const char* behavior_name(Behavior b);

enum class Frame { kGoal, kArea, kBall };

struct RolePoint {
  Frame frame = Frame::kGoal;
  Vec2 p = Vec2::Zero();
  // The point in the attacking frame for a free kick from `ball`.
  Vec2 resolve(const Vec2& ball, const Field& f) const;
};

struct Role {
  std::string name;            // e.g. "near-post", unique in the routine
  Behavior behavior = Behavior::kSupport;
  RolePoint start;             // where it waits during STOP (defaults to target)
  RolePoint target;            // where it goes after the free-kick command (its receive zone)
  double delay = 0;            // [s] after the command before it starts to run
  bool lob = true;             // a chip to this role is allowed (receivers/runners)
  bool receives() const { return behavior == Behavior::kReceive || behavior == Behavior::kRun; }
};

struct Routine {
  std::string name;
  Zone zone = Zone::kCentral;
  std::string description;
  std::vector<Role> roles;   // excluding the place kicker and our goalie
  bool shoot = true;         // the place kicker may shoot directly
};

struct RoutineBook {
  std::vector<Routine> routines;
  // Parses and validates against the rule set; throws DataError("...", "FILE: routine 'NAME'
  // (#i): FIELD") naming the routine and the field.
  static RoutineBook from_json(const nlohmann::json& j, const RuleSet& rules, const std::string& source);
  static RoutineBook load(const std::string& path, const RuleSet& rules);
  // Index of a routine by name, -1 if none.
  int find(const std::string& name) const;
};

// A role point made legal for a kick from `ball`: inside the field, out of both defence areas
// (theirs with the rule set's margin), and clear of the ball (its keep-out circle + 0.1 m).
Vec2 legal_target(Vec2 p, const Vec2& ball, const RuleSet& rules);

// The reference ball positions a routine of `zone` is validated at (ball on the +y side).
std::vector<Vec2> reference_balls(Zone zone, const Field& f);

}  // namespace sslkit::plan
