#include "vision/detection.hpp"

#include <algorithm>
#include <cmath>

#include "ssl_vision_detection.pb.h"

namespace sslkit::vision {
namespace {

bool finite(double v) { return std::isfinite(v); }

void add_robots(const google::protobuf::RepeatedPtrField<SSL_DetectionRobot>& in, TeamColor team,
                CameraFrame* out, ConversionStats* stats) {
  for (const auto& r : in) {
    if (!finite(r.x()) || !finite(r.y()) || (r.has_orientation() && !finite(r.orientation()))) {
      if (stats) ++stats->nonfinite_robots;
      continue;
    }
    if (!r.has_robot_id() || r.robot_id() > kMaxRobotId) {
      if (stats) ++stats->bad_ids;
      continue;
    }
    RobotDetection d;
    d.team = team;
    d.id = r.robot_id();
    d.pos = {mm_to_m(r.x()), mm_to_m(r.y())};
    if (r.has_orientation()) d.orientation = wrap_angle(r.orientation());
    // Real data carries NaN confidences (PROTOCOLS.md §1): treat them as "unknown" = 1.
    d.confidence = finite(r.confidence()) ? std::clamp(static_cast<double>(r.confidence()), 0.0, 1.0) : 1.0;
    out->robots.push_back(d);
  }
}

}  // namespace

bool frame_from_proto(const SSL_DetectionFrame& f, double t_receive, CameraFrame* out,
                      ConversionStats* stats) {
  if (!finite(f.t_capture()) || !finite(f.t_sent())) return false;
  CameraFrame c;
  c.camera = f.camera_id();
  c.frame_number = f.frame_number();
  c.t_capture = f.t_capture();
  c.t = c.t_capture;
  c.t_sent = f.t_sent();
  if (f.has_t_capture_camera() && finite(f.t_capture_camera())) c.t_capture_camera = f.t_capture_camera();
  c.t_receive = finite(t_receive) ? t_receive : 0.0;
  c.balls.reserve(static_cast<std::size_t>(f.balls_size()));
  for (const auto& b : f.balls()) {
    if (!finite(b.x()) || !finite(b.y())) {
      if (stats) ++stats->nonfinite_balls;
      continue;
    }
    BallDetection d;
    d.pos = {mm_to_m(b.x()), mm_to_m(b.y())};
    d.confidence = finite(b.confidence()) ? std::clamp(static_cast<double>(b.confidence()), 0.0, 1.0) : 1.0;
    d.area = b.has_area() ? static_cast<double>(b.area()) : 0.0;
    c.balls.push_back(d);
  }
  c.robots.reserve(static_cast<std::size_t>(f.robots_yellow_size() + f.robots_blue_size()));
  add_robots(f.robots_yellow(), TeamColor::kYellow, &c, stats);
  add_robots(f.robots_blue(), TeamColor::kBlue, &c, stats);
  *out = std::move(c);
  return true;
}

}  // namespace sslkit::vision
