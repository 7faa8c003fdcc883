#include "geom/field.hpp"

#include <cmath>

#include "sslkit.pb.h"
#include "ssl_vision_geometry.pb.h"

namespace sslkit {

Field Field::division_a() { return Field{}; }

Field Field::division_b() {
  Field f;
  f.length = 9.0;
  f.width = 6.0;
  f.goal_width = 1.0;
  f.boundary_width = 0.3;
  f.boundary_width_goal_line = 0.3;
  f.penalty_area_depth = 1.0;
  f.penalty_area_width = 2.0;
  f.penalty_mark_distance = 6.0;
  f.preset = "div-b";
  return f;
}

Field Field::rules_2017() {
  // 9 x 6 m; defense area = two 1 m quarter circles joined by a 0.5 m stretch;
  // penalty mark 1 m from the goal centre; surface 0.7 m beyond the lines.
  Field f;
  f.length = 9.0;
  f.width = 6.0;
  f.goal_width = 1.0;
  f.goal_depth = 0.18;
  f.goal_height = 0.155;
  f.boundary_width = 0.7;
  f.boundary_width_goal_line = 0.7;
  f.penalty_area_depth = 1.0;
  f.penalty_area_width = 2.5;  // 2 * radius + stretch, for code that wants a box
  f.defense_stretch = 0.5;
  f.defense_shape = DefenseAreaShape::kQuarterCircles;
  f.penalty_mark_distance = 1.0;
  f.preset = "2017";
  return f;
}

std::optional<Field> Field::preset_named(std::string_view name) {
  if (name == "div-a" || name == "a" || name == "A") return division_a();
  if (name == "div-b" || name == "b" || name == "B") return division_b();
  if (name == "2017") return rules_2017();
  return std::nullopt;
}

Field Field::from_geometry(const SSL_GeometryFieldSize& g, const Field& d) {
  Field f = d;
  f.length = mm_to_m(g.field_length());
  f.width = mm_to_m(g.field_width());
  f.goal_width = mm_to_m(g.goal_width());
  f.goal_depth = mm_to_m(g.goal_depth());
  f.boundary_width = mm_to_m(g.boundary_width());
  f.boundary_width_goal_line =
      g.has_boundary_width_goal_line() ? mm_to_m(g.boundary_width_goal_line()) : f.boundary_width;
  if (g.has_penalty_area_depth()) f.penalty_area_depth = mm_to_m(g.penalty_area_depth());
  if (g.has_penalty_area_width()) f.penalty_area_width = mm_to_m(g.penalty_area_width());
  if (g.has_penalty_area_depth() || g.has_penalty_area_width()) {
    f.defense_shape = DefenseAreaShape::kRectangle;
    f.defense_stretch = 0;
  }
  if (g.has_center_circle_radius()) f.center_circle_radius = mm_to_m(g.center_circle_radius());
  if (g.has_line_thickness()) f.line_thickness = mm_to_m(g.line_thickness());
  if (g.has_goal_center_to_penalty_mark())
    f.penalty_mark_distance = mm_to_m(g.goal_center_to_penalty_mark());
  if (g.has_goal_height()) f.goal_height = mm_to_m(g.goal_height());
  if (g.has_ball_radius()) f.ball_radius = mm_to_m(g.ball_radius());
  if (g.has_max_robot_radius()) f.max_robot_radius = mm_to_m(g.max_robot_radius());
  f.preset = "geometry";
  return f;
}

bool Field::in_field(const Vec2& p, double margin) const {
  return std::abs(p.x()) <= half_length() + margin && std::abs(p.y()) <= half_width() + margin;
}

double Field::distance_to_defense_area(const Vec2& p, int side) const {
  // Work in the frame of the left goal: x' grows into the field from the goal line.
  double xg = side * half_length();
  double xin = (xg - p.x()) * side;  // distance in front of the goal line
  double y = p.y();
  if (defense_shape == DefenseAreaShape::kRectangle) {
    double dx = std::max({-xin, xin - penalty_area_depth, 0.0});
    double dy = std::max(std::abs(y) - penalty_area_width / 2, 0.0);
    if (xin < 0) dx = 0;  // behind the goal line counts as inside in depth
    return std::hypot(dx, dy);
  }
  // 2017: union of a rectangle (stretch x radius) and two quarter circles.
  double r = penalty_area_depth;
  double half = defense_stretch / 2;
  double ay = std::abs(y);
  double x = std::max(xin, 0.0);
  if (ay <= half) return std::max(x - r, 0.0);
  return std::max(std::hypot(x, ay - half) - r, 0.0);
}

bool Field::in_defense_area(const Vec2& p, int side, double margin) const {
  return distance_to_defense_area(p, side) <= margin;
}

bool Field::crosses_goal(const Vec2& a, const Vec2& b, int side) const {
  double xg = side * half_length();
  if ((a.x() - xg) * side > 0 || (b.x() - xg) * side <= 0) return false;
  double t = (xg - a.x()) / (b.x() - a.x());
  double y = a.y() + t * (b.y() - a.y());
  return std::abs(y) < goal_width / 2;
}

namespace {
void add_line(SSL_GeometryFieldSize* g, const char* name, double x1, double y1, double x2,
              double y2, double thick, SSL_FieldShapeType type) {
  auto* l = g->add_field_lines();
  l->set_name(name);
  l->mutable_p1()->set_x(static_cast<float>(m_to_mm(x1)));
  l->mutable_p1()->set_y(static_cast<float>(m_to_mm(y1)));
  l->mutable_p2()->set_x(static_cast<float>(m_to_mm(x2)));
  l->mutable_p2()->set_y(static_cast<float>(m_to_mm(y2)));
  l->set_thickness(static_cast<float>(m_to_mm(thick)));
  l->set_type(type);
}
int mm(double m) { return static_cast<int>(std::lround(m_to_mm(m))); }
}  // namespace

void Field::to_geometry(SSL_GeometryFieldSize* g) const {
  g->set_field_length(mm(length));
  g->set_field_width(mm(width));
  g->set_goal_width(mm(goal_width));
  g->set_goal_depth(mm(goal_depth));
  g->set_boundary_width(mm(boundary_width));
  double hl = half_length(), hw = half_width(), t = line_thickness;
  add_line(g, "TopTouchLine", -hl, hw, hl, hw, t, TopTouchLine);
  add_line(g, "BottomTouchLine", -hl, -hw, hl, -hw, t, BottomTouchLine);
  add_line(g, "LeftGoalLine", -hl, -hw, -hl, hw, t, LeftGoalLine);
  add_line(g, "RightGoalLine", hl, -hw, hl, hw, t, RightGoalLine);
  add_line(g, "HalfwayLine", 0, -hw, 0, hw, t, HalfwayLine);
  add_line(g, "CenterLine", -hl, 0, hl, 0, t, CenterLine);
  double d = penalty_area_depth, w = penalty_area_width / 2;
  add_line(g, "LeftPenaltyStretch", -hl + d, -w, -hl + d, w, t, LeftPenaltyStretch);
  add_line(g, "RightPenaltyStretch", hl - d, -w, hl - d, w, t, RightPenaltyStretch);
  add_line(g, "LeftFieldLeftPenaltyStretch", -hl, -w, -hl + d, -w, t, LeftFieldLeftPenaltyStretch);
  add_line(g, "LeftFieldRightPenaltyStretch", -hl, w, -hl + d, w, t, LeftFieldRightPenaltyStretch);
  add_line(g, "RightFieldLeftPenaltyStretch", hl, w, hl - d, w, t, RightFieldLeftPenaltyStretch);
  add_line(g, "RightFieldRightPenaltyStretch", hl, -w, hl - d, -w, t, RightFieldRightPenaltyStretch);
  auto* arc = g->add_field_arcs();
  arc->set_name("CenterCircle");
  arc->mutable_center()->set_x(0);
  arc->mutable_center()->set_y(0);
  arc->set_radius(static_cast<float>(m_to_mm(center_circle_radius)));
  arc->set_a1(0);
  arc->set_a2(static_cast<float>(2 * kPi));
  arc->set_thickness(static_cast<float>(m_to_mm(t)));
  arc->set_type(CenterCircle);
  g->set_penalty_area_depth(mm(penalty_area_depth));
  g->set_penalty_area_width(mm(penalty_area_width));
  g->set_center_circle_radius(mm(center_circle_radius));
  g->set_line_thickness(mm(line_thickness));
  g->set_goal_center_to_penalty_mark(mm(penalty_mark_distance));
  g->set_goal_height(mm(goal_height));
  g->set_ball_radius(static_cast<float>(m_to_mm(ball_radius)));
  g->set_max_robot_radius(static_cast<float>(m_to_mm(max_robot_radius)));
  g->set_boundary_width_goal_line(mm(boundary_width_goal_line));
}

void Field::to_info(FieldInfo* info) const {
  info->set_length(static_cast<float>(length));
  info->set_width(static_cast<float>(width));
  info->set_goal_width(static_cast<float>(goal_width));
  info->set_goal_depth(static_cast<float>(goal_depth));
  info->set_boundary_width(static_cast<float>(boundary_width));
  info->set_penalty_area_depth(static_cast<float>(penalty_area_depth));
  info->set_penalty_area_width(static_cast<float>(penalty_area_width));
  info->set_center_circle_radius(static_cast<float>(center_circle_radius));
  info->set_ball_radius(static_cast<float>(ball_radius));
  info->set_max_robot_radius(static_cast<float>(max_robot_radius));
  info->set_preset(preset);
}

}  // namespace sslkit
