#include "geom/field.hpp"

#include <gtest/gtest.h>

#include "geom/rules.hpp"
#include "ssl_vision_geometry.pb.h"

namespace sslkit {

TEST(Field, PresetsMatchTheRules) {
  auto a = Field::division_a();
  EXPECT_DOUBLE_EQ(a.length, 12.0);
  EXPECT_DOUBLE_EQ(a.width, 9.0);
  EXPECT_DOUBLE_EQ(a.penalty_area_width, 3.6);
  auto b = Field::division_b();
  EXPECT_DOUBLE_EQ(b.length, 9.0);
  EXPECT_DOUBLE_EQ(b.goal_width, 1.0);
  auto f17 = Field::rules_2017();
  EXPECT_EQ(f17.defense_shape, DefenseAreaShape::kQuarterCircles);
  EXPECT_FALSE(Field::preset_named("div-c").has_value());
}

TEST(Field, GeometryRoundTripInMillimetres) {
  SSL_GeometryFieldSize g;
  Field::division_b().to_geometry(&g);
  EXPECT_EQ(g.field_length(), 9000);
  EXPECT_EQ(g.field_width(), 6000);
  EXPECT_EQ(g.penalty_area_depth(), 1000);
  Field back = Field::from_geometry(g);
  EXPECT_DOUBLE_EQ(back.length, 9.0);
  EXPECT_DOUBLE_EQ(back.penalty_area_width, 2.0);
  EXPECT_DOUBLE_EQ(back.ball_radius, 0.0215);
}

TEST(Field, DefenseAreaDistances) {
  auto a = Field::division_a();  // right area: x in [4.2, 6], |y| <= 1.8
  EXPECT_TRUE(a.in_defense_area({5.5, 0.0}, +1));
  EXPECT_FALSE(a.in_defense_area({5.5, 0.0}, -1));
  EXPECT_NEAR(a.distance_to_defense_area({4.0, 0.0}, +1), 0.2, 1e-12);
  EXPECT_NEAR(a.distance_to_defense_area({5.0, 2.0}, +1), 0.2, 1e-12);
  auto f = Field::rules_2017();  // quarter circles r = 1 m, stretch 0.5 m
  EXPECT_NEAR(f.distance_to_defense_area({4.5 - 1.2, 0.0}, +1), 0.2, 1e-12);
  EXPECT_NEAR(f.distance_to_defense_area({4.5, 0.25 + 1.3}, +1), 0.3, 1e-12);
}

TEST(Field, GoalCrossing) {
  auto b = Field::division_b();
  EXPECT_TRUE(b.crosses_goal({4.4, 0.1}, {4.6, 0.1}, +1));
  EXPECT_FALSE(b.crosses_goal({4.4, 0.6}, {4.6, 0.6}, +1));
  EXPECT_FALSE(b.crosses_goal({4.4, 0.1}, {4.45, 0.1}, +1));
}

TEST(RuleSet, NamedRuleSets) {
  auto r17 = RuleSet::named("2017");
  ASSERT_TRUE(r17);
  EXPECT_DOUBLE_EQ(r17->max_ball_speed, 8.0);
  EXPECT_EQ(r17->robots_per_team, 6);
  EXPECT_DOUBLE_EQ(RuleSet::named("div-a")->free_kick_time, 5.0);
  EXPECT_DOUBLE_EQ(RuleSet::named("div-b")->free_kick_time, 10.0);
  EXPECT_FALSE(RuleSet::named("2030"));
}

}  // namespace sslkit
