#include "eval/restarts.hpp"

#include <gtest/gtest.h>

#include <map>

#include "core/error.hpp"

namespace sslkit::eval {

TEST(EvalRestarts, DefaultMixIsLegalAndDeterministic) {
  for (const char* rules_name : {"2017", "div-a", "div-b"}) {
    RuleSet rules = *RuleSet::named(rules_name);
    auto d = RestartDistribution::default_mix(rules);
    ASSERT_EQ(d.zones.size(), 4u);
    Rng a(3), b(3);
    std::map<std::string, int> per_zone;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      auto s = d.sample(rules.field, a);
      auto t = d.sample(rules.field, b);
      ASSERT_EQ(s.pos, t.pos);
      ASSERT_LE(std::abs(s.pos.x()), rules.field.half_length() - d.line_margin + 1e-12);
      ASSERT_LE(std::abs(s.pos.y()), rules.field.half_width() - d.line_margin + 1e-12);
      ASSERT_GE(rules.field.distance_to_defense_area(s.pos, +1), d.min_defense_area_distance - 1e-9)
          << rules_name << " " << s.pos.transpose();
      per_zone[d.zones[s.zone].name]++;
    }
    // Weights are honoured (±3 points at n = 4000).
    EXPECT_NEAR(per_zone["corner"] / double(n), 0.25, 0.03);
    EXPECT_NEAR(per_zone["side"] / double(n), 0.30, 0.03);
    EXPECT_NEAR(per_zone["central"] / double(n), 0.25, 0.03);
    EXPECT_NEAR(per_zone["own-half"] / double(n), 0.20, 0.03);
  }
}

TEST(EvalRestarts, JsonConfigAndErrors) {
  RuleSet rules = RuleSet::rules_2017();
  auto j = nlohmann::json::parse(R"({"zones": [{"name": "spot", "weight": 2, "u": [0.5, 0.5], "v": [0.1, 0.1]}],
                                    "line_margin": 0.1})");
  auto d = RestartDistribution::from_json(j, rules, "r.json");
  Rng rng(1);
  for (int i = 0; i < 20; ++i) {
    auto s = d.sample(rules.field, rng);
    EXPECT_NEAR(s.pos.x(), 2.25, 1e-12);
    EXPECT_NEAR(std::abs(s.pos.y()), 0.3, 1e-12);
  }
  // Round trip through to_json.
  auto d2 = RestartDistribution::from_json(d.to_json(), rules, "again");
  EXPECT_EQ(d2.to_json(), d.to_json());
  // A zone inside the forbidden band is moved out, not sampled illegally.
  auto inside = RestartDistribution::from_json(
      nlohmann::json::parse(R"({"zones": [{"name": "box", "u": [0.95, 1.0], "v": [0, 0.05]}]})"), rules, "x");
  auto s = inside.sample(rules.field, rng);
  EXPECT_GE(rules.field.distance_to_defense_area(s.pos, +1), inside.min_defense_area_distance);

  for (const char* bad : {R"([])", R"({"zones": []})", R"({"zones": [{"u": [0, 1], "v": [0, 1]}]})",
                          R"({"zones": [{"name": "a", "u": [0.5, 0.2], "v": [0, 1]}]})",
                          R"({"zones": [{"name": "a", "u": [0, 2], "v": [0, 1]}]})",
                          R"({"zones": [{"name": "a", "weight": 0, "u": [0, 1], "v": [0, 1]}]})",
                          R"({"zone": []})", R"({"line_margin": "x"})"}) {
    EXPECT_THROW(RestartDistribution::from_json(nlohmann::json::parse(bad), rules, "bad.json"), UsageError) << bad;
  }
}

}  // namespace sslkit::eval
