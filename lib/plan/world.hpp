#pragma once
// The planner's view of the world, in the ATTACKING frame: our team attacks the goal at +x
// (the controller mirrors the field frame when our side is positive), SI units.
#include <array>
#include <cstdint>

#include "geom/vec.hpp"

namespace sslkit::plan {

constexpr int kMaxRobots = 11;

struct Robot {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  double theta = 0;  // [rad]
  std::uint32_t id = 0;
};

// How a simulated play ended (or kNone while it runs).
enum class End : std::uint8_t { kNone, kGoal, kSaved, kIntercepted, kOut, kLoose, kTimeout };
const char* end_name(End e);

// The free-kick state. Fixed size, copied by value into outcomes (no allocation).
struct FkState {
  Vec2 ball = Vec2::Zero();
  int n_ours = 0, n_theirs = 0;
  std::array<Robot, kMaxRobots> ours{};
  std::array<Robot, kMaxRobots> theirs{};
  int goalie_theirs = -1;   // index into theirs, -1 unknown
  int holder = -1;          // our robot at the ball (index into ours), -1 none
  int place_kicker = -1;    // index into ours: may not touch again before another robot (double touch)
  bool in_play = false;     // the restart kick was taken
  bool kicked = false;      // a kick primitive was just executed (ends kickTo)
  bool arrived = false;     // a dash was just executed (ends moveTo)
  bool formed = false;      // the routine's formation stands (ends Position/Formation)
  bool aimed = false;       // the holder faces the current kick direction
  double aim = 0;           // direction the holder faces [rad]
  double t = 0;             // time since the free-kick command [s]
  double dribbled = 0;      // [m] carried by the holder since it got the ball (rule: <= 1 m)
  int passes = 0;
  int last_interceptor = -1;
  End end = End::kNone;
};

}  // namespace sslkit::plan
