#pragma once
// The field in SI units (m), from a geometry packet or a preset. Frame: SSL-Vision's
// (origin at the centre, x along the field length towards the right goal).
#include <optional>
#include <string>
#include <string_view>

#include "geom/vec.hpp"

class SSL_GeometryFieldSize;
class SSL_GeometryData;
namespace sslkit {
class FieldInfo;
}

namespace sslkit {

enum class DefenseAreaShape {
  kRectangle,     // current rules: penalty_area_depth x penalty_area_width
  kQuarterCircles // 2017 rules: two quarter circles (radius = depth) joined by a stretch
};

struct Field {
  double length = 12.0;          // between goal lines
  double width = 9.0;            // between touch lines
  double goal_width = 1.8;
  double goal_depth = 0.18;
  double goal_height = 0.16;
  double boundary_width = 0.3;   // touch line to wall
  double boundary_width_goal_line = 0.6;  // goal line to wall
  double penalty_area_depth = 1.8;
  double penalty_area_width = 3.6;
  double defense_stretch = 0.0;  // 2017 only: straight part between the quarter circles
  DefenseAreaShape defense_shape = DefenseAreaShape::kRectangle;
  double center_circle_radius = 0.5;
  double penalty_mark_distance = 8.0;  // from the goal centre
  double line_thickness = 0.01;
  double ball_radius = 0.0215;
  double max_robot_radius = 0.09;
  std::string preset = "div-a";

  static Field division_a();
  static Field division_b();
  static Field rules_2017();
  // "div-a", "div-b", "2017"; std::nullopt for an unknown name.
  static std::optional<Field> preset_named(std::string_view name);
  // From a geometry packet (mm -> m); absent optional fields keep the preset's values.
  static Field from_geometry(const SSL_GeometryFieldSize& g, const Field& defaults = division_a());

  double half_length() const { return length / 2; }
  double half_width() const { return width / 2; }
  // Goal centre of the goal on the side with sign +1 (right) or -1 (left).
  Vec2 goal_center(int side) const { return {side * half_length(), 0.0}; }

  bool in_field(const Vec2& p, double margin = 0) const;
  // Inside the defense area on `side` (+1 right, -1 left), grown by `margin`.
  bool in_defense_area(const Vec2& p, int side, double margin = 0) const;
  // Distance from p to the defense area on `side` (0 inside).
  double distance_to_defense_area(const Vec2& p, int side) const;
  // Did the segment from a to b cross the goal line between the posts on `side`?
  bool crosses_goal(const Vec2& a, const Vec2& b, int side) const;

  // Writes the field back as a geometry packet (m -> mm), with generated lines.
  void to_geometry(SSL_GeometryFieldSize* g) const;
  void to_info(FieldInfo* info) const;
};

}  // namespace sslkit
