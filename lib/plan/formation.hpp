#pragma once
// The defence's set-up at a free kick as the planner sees it at the command: how many of their
// robots block the ball, mark ours, stand at their defence area, and whether their goalie stands
// deep. A coarse, generic description (no opponent names): learned routine tables may be keyed
// by it (OpponentConfig::formation_routines, `ssl-evaluate learn-routines --formations`), so the
// routine follows the defence in front of it rather than a label somebody typed in.
#include <string>

#include "geom/field.hpp"
#include "plan/world.hpp"

namespace sslkit::plan {

struct FormationParams {
  double blocker_radius = 0.8;  // [m] from the ball: a blocker (the rules keep them >= 0.5 m)
  double marker_radius = 0.6;   // [m] from one of our robots other than the place kicker
  double wall_margin = 0.7;     // [m] beyond the defence area depth from their goal centre: the wall
  double deep_goalie = 0.2;     // [m] their goalie this close to the goal centre stands deep
  int cap = 3;                  // counts above this are this (3 blockers and 4 are one set-up)
};

struct Formation {
  int blockers = 0, markers = 0, wall = 0;
  bool deep_goalie = false;
  // "b1-m0-w3", "-deep" appended for a deep goalie: the key of learned tables.
  std::string key() const;
};

// From s (attacking frame: their goal at +x). Their goalie: the robot nearest their goal centre
// (not the referee's goalkeeper id: the same rule wherever the scene comes from); our place
// kicker: s.place_kicker, else ours nearest the ball.
// Each robot counts once: blocker before wall before marker.
Formation observe_formation(const FkState& s, const Field& f, const FormationParams& p = {});

}  // namespace sslkit::plan
