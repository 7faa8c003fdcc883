#pragma once
// Where free kicks are taken: a weighted mix of zones (the default a realistic
// mix of corner, side, central and own-half free kicks; configurable as JSON).
//
// Zones are rectangles in normalised attack-frame coordinates: u = x / (L/2)
// in [-1, 1] (u = 1 is the goal line we attack), v = |y| / (W/2) in [0, 1];
// the side (sign of y) is drawn uniformly. Sampled points obey the rules: at
// least `line_margin` inside the field lines and at least
// `min_defense_area_distance` from the opponent's defence area.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/rng.hpp"
#include "geom/rules.hpp"
#include "geom/vec.hpp"

namespace sslkit::eval {

struct RestartZone {
  std::string name;
  double weight = 1;          // relative [1]
  double u_min = 0, u_max = 1;  // along the field [1]
  double v_min = 0, v_max = 1;  // across the field, |y| [1]
};

struct RestartDistribution {
  std::vector<RestartZone> zones;
  double line_margin = 0.2;                 // [m] from touch and goal lines
  double min_defense_area_distance = 0.7;   // [m] from the opponent defence area

  // Corner 25 %, side 30 %, central 25 %, own half 20 % (estimate: attacking
  // free kicks are mostly fouls and outs in the opponent half; SRC's Table 1
  // does not state its mix). `rules` sets the defence-area distance.
  static RestartDistribution default_mix(const RuleSet& rules);
  // {"zones": [{"name", "weight", "u": [lo, hi], "v": [lo, hi]}...],
  //  "line_margin": m, "min_defense_area_distance": m}; UsageError naming `where`.
  static RestartDistribution from_json(const nlohmann::json& j, const RuleSet& rules,
                                       const std::string& where);
  static RestartDistribution load(const std::string& path, const RuleSet& rules);
  nlohmann::json to_json() const;

  struct Sample {
    Vec2 pos = Vec2::Zero();  // attack frame [m]
    std::size_t zone = 0;
  };
  // Deterministic given the rng state.
  Sample sample(const Field& field, Rng& rng) const;
};

}  // namespace sslkit::eval
