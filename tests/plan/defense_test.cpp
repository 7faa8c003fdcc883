// Defence families at a free kick: geometry of each family, legality everywhere, JSON.
#include "plan/defense.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "geom/rules.hpp"
#include "plan/rules_check.hpp"

using namespace sslkit;
using namespace sslkit::plan;

namespace {

DefenseInput input(const RuleSet& rules, Vec2 ball, std::vector<Vec2> attackers = {}) {
  DefenseInput in;
  in.ball = ball;
  in.field = rules.field;
  in.attackers = std::move(attackers);
  in.keep_out = RuleChecker(rules).keep_out_radius();
  return in;
}

TEST(PlanDefense, GoalieStandsOnTheBisectorAtDepth) {
  RuleSet rules = RuleSet::division_b();
  DefenseSetup d;
  d.blockers.clear();
  d.marking.count = 0;
  d.zonal.clear();
  d.goalie.depth = 0.4;
  Vec2 ball(-2.0, 1.5);
  auto pos = defense_positions(d, input(rules, ball), 6);
  ASSERT_EQ(pos.size(), 1u);
  EXPECT_EQ(pos[0].role, DefenseRole::kGoalie);
  Vec2 g(-rules.field.half_length(), 0);
  Vec2 p1(g.x(), rules.field.goal_width / 2), p2(g.x(), -rules.field.goal_width / 2);
  EXPECT_NEAR(pos[0].pos.x() - g.x(), 0.4 * (ball - pos[0].pos).normalized().x(), 0.41);
  EXPECT_LT((pos[0].pos - g).norm(), 0.4 + rules.field.goal_width / 2);
  // Equal angles to both posts, seen from the ball.
  Vec2 to_k = (pos[0].pos - ball).normalized();
  double a1 = std::acos(to_k.dot((p1 - ball).normalized())), a2 = std::acos(to_k.dot((p2 - ball).normalized()));
  EXPECT_NEAR(a1, a2, 0.02);
}

TEST(PlanDefense, BlockersWallMarkersAndZonalPositions) {
  RuleSet rules = RuleSet::division_a();
  DefenseSetup d;
  d.goalie.enabled = false;
  d.blockers = {{0.7, 0.0}, {0.7, 0.34}};
  d.wall = {3, 0.2, 0.1};
  d.marking = {2, "dangerous", 0.35};
  d.zonal = {{{-3.0, 0.0}, {0.5, 0.0}}};
  Vec2 ball(-1.0, 2.0);
  std::vector<Vec2> att{{-1.1, 2.0}, {-4.0, 2.5}, {-3.0, -2.0}, {1.0, 0.0}};
  auto pos = defense_positions(d, input(rules, ball, att), 8);
  ASSERT_EQ(pos.size(), 8u);
  Vec2 goal(-rules.field.half_length(), 0);
  Vec2 to_goal = (goal - ball).normalized();
  EXPECT_EQ(pos[0].role, DefenseRole::kBlocker);
  EXPECT_NEAR((pos[0].pos - ball).norm(), 0.7, 1e-9);
  EXPECT_NEAR((pos[0].pos - ball).normalized().dot(to_goal), 1.0, 1e-9);
  EXPECT_NEAR(std::acos((pos[1].pos - ball).normalized().dot(to_goal)), 0.34, 1e-6);
  for (int i = 2; i < 5; ++i) {
    EXPECT_EQ(pos[static_cast<std::size_t>(i)].role, DefenseRole::kWall);
    double da = rules.field.distance_to_defense_area(pos[static_cast<std::size_t>(i)].pos, -1);
    EXPECT_GT(da, 0.09);
    EXPECT_LT(da, 0.45);
  }
  EXPECT_NEAR((pos[2].pos - pos[3].pos).norm(), 0.2, 0.01);
  // Markers: the two attackers closest to our goal (not the kicker at the ball), goal side.
  EXPECT_EQ(pos[5].role, DefenseRole::kMarker);
  EXPECT_EQ(pos[5].marks, 1);
  EXPECT_EQ(pos[6].marks, 2);
  EXPECT_LT((pos[5].pos - goal).norm(), (att[1] - goal).norm());
  EXPECT_NEAR((pos[5].pos - att[1]).norm(), 0.35, 1e-6);
  // Zonal: base + gain * ball.
  EXPECT_EQ(pos[7].role, DefenseRole::kZonal);
  EXPECT_TRUE(pos[7].pos.isApprox(Vec2(-3.5, 0.0)));
  // "nearest": attackers closest to the ball first.
  d.marking.rule = "nearest";
  auto near = defense_positions(d, input(rules, ball, att), 8);
  EXPECT_EQ(near[5].marks, 3);
}

TEST(PlanDefense, EveryPositionIsLegalForEveryBallAndRuleSet) {
  Rng rng(3);
  DefenseSetup d;
  d.blockers = {{0.3, 0.0}, {0.6, -0.34}, {0.6, 0.34}};  // 0.3 is too close: must be pushed out
  d.wall.count = 2;
  d.marking.count = 3;
  for (const char* rs : {"2017", "div-a", "div-b"}) {
    RuleSet rules = *RuleSet::named(rs);
    RuleChecker rc(rules);
    for (int k = 0; k < 300; ++k) {
      Vec2 ball(rng.uniform(-rules.field.half_length() + 0.2, rules.field.half_length() - 0.2),
                rng.uniform(-rules.field.half_width() + 0.2, rules.field.half_width() - 0.2));
      if (rules.field.in_defense_area(ball, -1, 0.3)) continue;
      std::vector<Vec2> att;
      for (int a = 0; a < 5; ++a)
        att.push_back({rng.uniform(-rules.field.half_length(), rules.field.half_length()),
                       rng.uniform(-rules.field.half_width(), rules.field.half_width())});
      auto pos = defense_positions(d, input(rules, ball, att), rules.robots_per_team);
      ASSERT_EQ(static_cast<int>(pos.size()), rules.robots_per_team);
      for (const auto& p : pos) {
        Violation v = rc.defender_point(p.pos, ball, p.role == DefenseRole::kGoalie);
        ASSERT_EQ(v, Violation::kNone) << rs << " ball " << ball.transpose() << " " << defense_role_name(p.role)
                                       << " at " << p.pos.transpose() << ": " << violation_name(v);
      }
    }
  }
}

TEST(PlanDefense, JsonRoundTripAndErrors) {
  DefenseSetup d;
  d.wall.count = 3;
  d.marking.rule = "nearest";
  d.reaction.chase = "receiver";
  DefenseSetup e = DefenseSetup::from_json(d.to_json(), "x");
  EXPECT_EQ(e.to_json(), d.to_json());
  auto err = [](const char* text) {
    try {
      DefenseSetup::from_json(nlohmann::json::parse(text), "opp.json: defense");
    } catch (const DataError& ex) {
      return ex.message();
    }
    return std::string();
  };
  EXPECT_NE(err(R"({"wall": {"count": 40}})").find("opp.json: defense.wall.count"), std::string::npos);
  EXPECT_NE(err(R"({"marking": {"rule": "random"}})").find("marking.rule"), std::string::npos);
  EXPECT_NE(err(R"({"zonal": [{"base": [1]}]})").find("zonal[0].base"), std::string::npos);
  EXPECT_NE(err(R"({"goalkeeper": {}})").find("unknown field 'goalkeeper'"), std::string::npos);
}

TEST(PlanDefense, AssignmentIsGreedyInPriorityOrder) {
  std::vector<Vec2> robots{{0, 0}, {5, 0}, {1, 1}};
  std::vector<Vec2> spots{{4.5, 0}, {0.2, 0}};
  auto a = assign_positions(robots, spots);
  EXPECT_EQ(a[1], 0);
  EXPECT_EQ(a[0], 1);
  EXPECT_EQ(a[2], -1);
}

}  // namespace

// The case lib/eval reported (eval-to-plan.md #1): 2017 quarter-circle area plus the full
// keep-out circle, ball within ~1.2 m of the defence area, blockers and a wall. Every ball on a
// dense grid of that band must give legal positions (and return at all: a push out of the area
// into the keep-out circle and back must not loop).
TEST(PlanDefense, KeepOutNearThe2017DefenseAreaTerminatesLegally) {
  RuleSet rules = RuleSet::rules_2017();
  const Field& f = rules.field;
  RuleChecker rc(rules);
  DefenseSetup d;
  d.blockers = {{0.61, 0.0}, {0.61, 0.339}, {0.61, -0.339}};
  d.wall.count = 3;
  d.marking.count = 1;
  int checked = 0;
  for (double x = -f.half_length() + 0.1; x < -f.half_length() + 2.6; x += 0.05)
    for (double y = -f.half_width() + 0.1; y < f.half_width() - 0.1; y += 0.05) {
      Vec2 ball(x, y);
      if (f.in_defense_area(ball, -1, 0.0)) continue;
      DefenseInput in = input(rules, ball, {{0, 0}, {-3.0, 1.0}});
      in.keep_out = rules.defender_distance + f.max_robot_radius;
      auto pos = defense_positions(d, in, rules.robots_per_team);
      ASSERT_EQ(static_cast<int>(pos.size()), rules.robots_per_team);
      for (const auto& p : pos) {
        Violation v = rc.defender_point(p.pos, ball, p.role == DefenseRole::kGoalie);
        // The goalie may stand in its area, also when the ball is next to it; nobody else may.
        if (p.role != DefenseRole::kGoalie || v != Violation::kKeepOut)
          ASSERT_EQ(v, Violation::kNone) << "ball " << ball.transpose() << " " << defense_role_name(p.role) << " at "
                                         << p.pos.transpose() << ": " << violation_name(v);
      }
      ++checked;
    }
  EXPECT_GT(checked, 1000);
}
