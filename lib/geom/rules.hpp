#pragma once
// Rule sets that change free-kick play: 2017 (SRC's year), current Division A and B.
#include <optional>
#include <string>
#include <string_view>

#include "geom/field.hpp"

namespace sslkit {

struct RuleSet {
  std::string name = "div-a";
  Field field = Field::division_a();
  int robots_per_team = 11;
  double max_ball_speed = 6.5;          // [m/s], 3-D
  double free_kick_time = 5.0;          // [s] until the ball is in play regardless
  double ball_in_play_distance = 0.05;  // [m] the ball must move to be in play
  double defender_distance = 0.5;       // [m] keep-out from the ball at a free kick
  double stop_distance = 0.5;           // [m] keep-out from the ball during STOP
  double stop_max_speed = 1.5;          // [m/s] during STOP
  double defense_area_margin = 0.2;     // [m] attackers keep off the opponent defense area
  double placement_time = 30.0;         // [s]
  double placement_tolerance = 0.15;    // [m]
  bool indirect_free_kicks = false;     // only 2017 had them
  double free_kick_defense_area_distance = 0.0;  // 2017: kick moved to 0.7 m from the area

  static RuleSet rules_2017();
  static RuleSet division_a();
  static RuleSet division_b();
  // "2017", "div-a", "div-b"; nullopt for anything else.
  static std::optional<RuleSet> named(std::string_view name);
};

}  // namespace sslkit
