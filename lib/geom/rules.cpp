#include "geom/rules.hpp"

namespace sslkit {

RuleSet RuleSet::division_a() { return RuleSet{}; }

RuleSet RuleSet::division_b() {
  RuleSet r;
  r.name = "div-b";
  r.field = Field::division_b();
  r.robots_per_team = 6;
  r.free_kick_time = 10.0;
  return r;
}

RuleSet RuleSet::rules_2017() {
  RuleSet r;
  r.name = "2017";
  r.field = Field::rules_2017();
  r.robots_per_team = 6;
  r.max_ball_speed = 8.0;
  r.free_kick_time = 10.0;
  r.indirect_free_kicks = true;
  r.free_kick_defense_area_distance = 0.7;
  r.defense_area_margin = 0.2;
  return r;
}

std::optional<RuleSet> RuleSet::named(std::string_view name) {
  if (name == "2017") return rules_2017();
  if (name == "div-a" || name == "a" || name == "A") return division_a();
  if (name == "div-b" || name == "b" || name == "B") return division_b();
  return std::nullopt;
}

}  // namespace sslkit
