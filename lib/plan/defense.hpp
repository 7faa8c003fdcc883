#pragma once
// Parametric defence set-ups at a free kick (PLANNING.md §3.5): used by our robots at the
// opponent's free kick and, by the evaluator (#9), as the opponent models at ours.
// Families, combined in this priority order until the robots run out:
//   goalie   on the bisector of the post-ball-post angle, `depth` from where it meets the goal line;
//   blockers at `distance` from the ball, `angle` off the ball-goal line (a ZJU-style
//            3-robot wall is three blockers at -0.34, 0, +0.34 rad);
//   wall     k robots on the defence-area boundary (+ offset), centred on the ball-goal line;
//   markers  k man-markers, `goal_side` metres from their attacker towards the goal;
//            assignment: "dangerous" (attackers closest to the goal first) or "nearest"
//            (attackers closest to the ball first), each to the nearest free defender;
//   zonal    fixed points that move linearly with the ball: p = base + gain (*) ball.
// Everything is in the DEFENDER frame: the defended goal is at -x (mirror_point converts).
// Every position is made legal: outside the keep-out circle around the ball, inside the field,
// out of the own defence area (except the goalie).
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "geom/field.hpp"
#include "model/robot_model.hpp"

namespace sslkit::plan {

struct DefenseSetup {
  struct Goalie {
    bool enabled = true;
    double depth = 0.3;  // [m] along the bisector from where it meets the goal line
  } goalie;
  struct Blocker {
    double distance = 0.65;  // [m] ball to robot centre (>= keep-out + robot radius)
    double angle = 0;        // [rad] offset from the ball-goal line, + = counter-clockwise
  };
  std::vector<Blocker> blockers{Blocker{}};
  struct Wall {
    int count = 0;
    double spacing = 0.2;  // [m] between robot centres
    double offset = 0.1;   // [m] outside the defence-area boundary
  } wall;
  struct Marking {
    int count = 2;
    std::string rule = "dangerous";  // "dangerous" or "nearest"
    double goal_side = 0.35;         // [m] from the attacker towards our goal
  } marking;
  struct Zonal {
    Vec2 base = Vec2::Zero();  // [m] defender frame
    Vec2 gain = Vec2::Zero();  // per metre of ball position (component-wise)
  };
  std::vector<Zonal> zonal{Zonal{{-2.5, 1.0}, {0.2, 0.3}}, Zonal{{-2.5, -1.0}, {0.2, 0.3}}};
  // After the kick: how the defenders react (used by races and by opponent simulation).
  struct Reaction {
    double delay = 0.2;   // [s]
    double acc = 4.0;     // [m/s^2]
    double vel = 3.0;     // [m/s]
    std::string chase = "ball";  // "ball", "receiver" or "hold"
    MotionLimits limits() const { return {acc, acc, vel, delay}; }
  } reaction;

  // Throws DataError naming `where` and the field on bad input.
  static DefenseSetup from_json(const nlohmann::json& j, const std::string& where);
  nlohmann::json to_json() const;
};

struct DefenseInput {
  Vec2 ball = Vec2::Zero();
  std::vector<Vec2> attackers;  // the kicking team's robots (the place kicker included)
  Field field;
  double keep_out = 0.59;       // [m] ball to defender centre (0.5 m + robot radius)
};

// Role of each returned position, for logs and tests.
enum class DefenseRole { kGoalie, kBlocker, kWall, kMarker, kZonal };
const char* defense_role_name(DefenseRole r);

struct DefensePosition {
  Vec2 pos = Vec2::Zero();
  DefenseRole role = DefenseRole::kZonal;
  int marks = -1;  // attacker index for markers
};

// Up to n_robots positions (fewer only if the set-up has fewer slots and no zonal points).
std::vector<DefensePosition> defense_positions(const DefenseSetup& d, const DefenseInput& in, int n_robots);

// Robot i -> position index, minimising the sum of distances greedily (deterministic; ties by
// index). robots.size() may differ from positions.size(); unassigned robots get -1.
std::vector<int> assign_positions(const std::vector<Vec2>& robots, const std::vector<Vec2>& positions);

// Point reflection through the centre: attacking frame <-> defender frame of the other team.
inline Vec2 mirror_point(const Vec2& p) { return -p; }

}  // namespace sslkit::plan
