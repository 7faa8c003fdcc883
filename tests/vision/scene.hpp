#pragma once
// A tiny synthetic camera rig for the vision unit tests: cameras on a grid at a
// fixed height, each seeing its cell plus an overlap, at 75 Hz with random phase
// and Gaussian noise; flying balls are projected along each camera's ray. It is
// deliberately small: the simulator's scenario logs are the real test data.
#include <functional>
#include <vector>

#include "core/rng.hpp"
#include "vision/camera_geometry.hpp"
#include "vision/detection.hpp"

namespace sslkit::vision::test {

struct TruthRobot {
  TeamColor team = TeamColor::kYellow;
  std::uint32_t id = 0;
  Vec2 pos = Vec2::Zero();
  double orientation = 0;
};

struct Rig {
  int nx = 4, ny = 2;                 // camera grid
  double length = 12, width = 9;      // field [m]
  double overlap = 0.3;               // [m]
  double height = 4.0;                // camera height [m]
  double rate = 75;                   // [Hz]
  double sigma_ball = 0.0015, sigma_robot = 0.0015, sigma_orient = 0.01;
  double miss_ball = 0, miss_robot = 0;
  double rest_height = 0.0215;
  std::uint64_t seed = 1;

  int cameras() const { return nx * ny; }
  Vec3 camera_pos(int c) const {
    const double cw = length / nx, ch = width / ny;
    return {-length / 2 + cw * (c % nx + 0.5), -width / 2 + ch * (c / nx + 0.5), height};
  }
  bool sees(int c, const Vec2& p) const {
    const Vec3 cp = camera_pos(c);
    return std::abs(p.x() - cp.x()) <= length / nx / 2 + overlap / 2 &&
           std::abs(p.y() - cp.y()) <= width / ny / 2 + overlap / 2;
  }
  CameraPositions positions() const {
    CameraPositions cp;
    for (int c = 0; c < cameras(); ++c) cp.set(static_cast<std::uint32_t>(c), camera_pos(c));
    return cp;
  }

  using BallFn = std::function<bool(double, Vec3*)>;  // false: no ball
  using RobotFn = std::function<void(double, std::vector<TruthRobot>*)>;

  // All frames of all cameras in [t0, t1), in capture-time order.
  std::vector<CameraFrame> run(double t0, double t1, const BallFn& ball, const RobotFn& robots) const {
    Rng rng(seed);
    std::vector<double> phase(static_cast<std::size_t>(cameras()));
    for (auto& p : phase) p = rng.uniform(0, 1 / rate);
    std::vector<CameraFrame> out;
    std::vector<TruthRobot> rs;
    const double dt = 1 / rate;
    for (int k = 0; t0 + k * dt < t1 + dt; ++k) {
      for (int c = 0; c < cameras(); ++c) {
        const double t = t0 + phase[static_cast<std::size_t>(c)] + k * dt;
        if (t >= t1) continue;
        CameraFrame f;
        f.camera = static_cast<std::uint32_t>(c);
        f.frame_number = static_cast<std::uint32_t>(1000 + k);
        f.t_capture = f.t = t;
        f.t_sent = t + 0.002;
        Vec3 b;
        if (ball && ball(t, &b)) {
          const Vec2 g = project_to_ground(b, camera_pos(c), rest_height);
          if (sees(c, g) && !rng.chance(miss_ball)) {
            BallDetection d;
            d.pos = g + Vec2(rng.normal(0, sigma_ball), rng.normal(0, sigma_ball));
            f.balls.push_back(d);
          }
        }
        rs.clear();
        if (robots) robots(t, &rs);
        for (const auto& r : rs) {
          if (!sees(c, r.pos) || rng.chance(miss_robot)) continue;
          RobotDetection d;
          d.team = r.team;
          d.id = r.id;
          d.pos = r.pos + Vec2(rng.normal(0, sigma_robot), rng.normal(0, sigma_robot));
          d.orientation = wrap_angle(r.orientation + rng.normal(0, sigma_orient));
          f.robots.push_back(d);
        }
        out.push_back(std::move(f));
      }
    }
    std::stable_sort(out.begin(), out.end(), [](const CameraFrame& a, const CameraFrame& b) { return a.t < b.t; });
    return out;
  }
};

}  // namespace sslkit::vision::test
