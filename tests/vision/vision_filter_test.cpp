// End-to-end on the small synthetic rig: robots, a rolling ball, a flat kick and
// a chip through the whole filter, checked against the truth that made them.
#include "vision/vision_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scene.hpp"
#include "ssl_vision_wrapper.pb.h"

using namespace sslkit;
using namespace sslkit::vision;

namespace {

struct Scenario {
  BallParams m;
  Vec2 robot_pos = Vec2(-1.0, 0.2);
  double heading = 0.3;
  double t_kick = 1.0;
  double t_end = 2.0;
  Vec3 kick_vel = Vec3(4, 0, 0);
  Vec2 ball0() const { return robot_pos + 0.1 * unit(heading); }
  bool ball(double t, Vec3* out) const {
    if (t < t_kick) {
      *out = Vec3(ball0().x(), ball0().y(), 0);
      return true;
    }
    const BallTrajectory tr = kick_vel.z() > 0 ? BallTrajectory(ChipBall(ball0(), kick_vel, m))
                                               : BallTrajectory(FlatBall::kicked(ball0(), kick_vel.head<2>(), m));
    *out = tr.state_at(t - t_kick).pos;
    return true;
  }
  void robots(double t, std::vector<test::TruthRobot>* out) const {
    out->push_back({TeamColor::kBlue, 2, robot_pos, heading});
    // A second robot driving across a camera seam, turning.
    out->push_back({TeamColor::kYellow, 9, Vec2(-2.2 + 1.6 * t, -1.5), 0.8 * t});
  }
};

struct Result {
  double robot_rmse = 0, orient_rmse = 0, ball_static_rmse = 0;
  std::optional<double> kick_detect_t;
  bool chip_at_8 = false;
  bool any_nan = false;
  double after_touchdown_rmse = 0;  // ball, from the chip's first touchdown on (truth model's hops)
};

Result run(const Scenario& sc, const test::Rig& rig) {
  VisionParams vp;
  VisionFilter vf(vp);
  const CameraPositions cams = rig.positions();
  SSL_GeometryData g;
  g.mutable_field()->set_field_length(12000);
  g.mutable_field()->set_field_width(9000);
  g.mutable_field()->set_goal_width(1800);
  g.mutable_field()->set_goal_depth(180);
  g.mutable_field()->set_boundary_width(300);
  for (int c = 0; c < rig.cameras(); ++c) {
    auto* cal = g.add_calib();
    cal->set_camera_id(static_cast<std::uint32_t>(c));
    for (auto f : {&SSL_GeometryCameraCalibration::set_focal_length, &SSL_GeometryCameraCalibration::set_principal_point_x,
                   &SSL_GeometryCameraCalibration::set_principal_point_y, &SSL_GeometryCameraCalibration::set_distortion,
                   &SSL_GeometryCameraCalibration::set_q0, &SSL_GeometryCameraCalibration::set_q1,
                   &SSL_GeometryCameraCalibration::set_q2, &SSL_GeometryCameraCalibration::set_q3,
                   &SSL_GeometryCameraCalibration::set_tx, &SSL_GeometryCameraCalibration::set_ty,
                   &SSL_GeometryCameraCalibration::set_tz})
      (cal->*f)(0);
    const Vec3 p = cams.pos(static_cast<std::uint32_t>(c));
    cal->set_derived_camera_world_tx(static_cast<float>(p.x() * 1000));
    cal->set_derived_camera_world_ty(static_cast<float>(p.y() * 1000));
    cal->set_derived_camera_world_tz(static_cast<float>(p.z() * 1000));
  }
  vf.set_geometry(g);
  Result r;
  const auto frames = rig.run(
      0, sc.t_end, [&](double t, Vec3* b) { return sc.ball(t, b); },
      [&](double t, std::vector<test::TruthRobot>* o) { sc.robots(t, o); });
  double se_r = 0, se_o = 0, se_b = 0, se_h = 0;
  int nr = 0, nb = 0, nh = 0;
  const double t_touch = sc.kick_vel.z() > 0 ? sc.t_kick + ChipBall(sc.ball0(), sc.kick_vel, sc.m).touchdown_time(0) : 1e9;
  for (const auto& f : frames) {
    vf.push_frame(f);
    const Snapshot& s = vf.snapshot(vf.newest_capture());
    std::vector<test::TruthRobot> truth;
    sc.robots(s.t, &truth);
    for (const auto& fr : s.robots) {
      r.any_nan |= !fr.state.pos.allFinite() || !std::isfinite(fr.state.orientation);
      for (const auto& tr : truth)
        if (tr.id == fr.id && tr.team == fr.team && s.t > 0.3) {
          se_r += (fr.state.pos - tr.pos).squaredNorm();
          se_o += std::pow(wrap_angle(fr.state.orientation - tr.orientation), 2);
          ++nr;
        }
    }
    if (!s.ball.balls.empty()) {
      const FusedBall& b = s.ball.balls.front();
      r.any_nan |= !b.pos.allFinite() || !b.vel.allFinite();
      Vec3 tb;
      sc.ball(s.t, &tb);
      if (s.t > 0.3 && s.t < sc.t_kick - 0.02) se_b += (b.pos.head<2>() - tb.head<2>()).squaredNorm(), ++nb;
      if (s.t > t_touch) se_h += (b.pos.head<2>() - tb.head<2>()).squaredNorm(), ++nh;
    }
    if (s.ball.kick && !r.kick_detect_t && s.ball.kick->t_start > sc.t_kick - 0.05) r.kick_detect_t = s.t;
    if (r.kick_detect_t && s.t >= sc.t_kick + 8 / 75.0 && s.t < sc.t_kick + 8 / 75.0 + 0.002)
      r.chip_at_8 = s.ball.kick && s.ball.kick->chip;
  }
  r.robot_rmse = std::sqrt(se_r / std::max(nr, 1));
  r.orient_rmse = std::sqrt(se_o / std::max(nr, 1));
  r.ball_static_rmse = std::sqrt(se_b / std::max(nb, 1));
  r.after_touchdown_rmse = std::sqrt(se_h / std::max(nh, 1));
  return r;
}

}  // namespace

TEST(VisionFilter, FlatKickRobotsAndStaticBall) {
  test::Rig rig;
  rig.miss_ball = 0.05;
  rig.miss_robot = 0.02;
  Scenario sc;
  sc.kick_vel = Vec3(4 * std::cos(sc.heading), 4 * std::sin(sc.heading), 0);
  const Result r = run(sc, rig);
  EXPECT_FALSE(r.any_nan);
  EXPECT_LT(r.robot_rmse, 0.0025);
  EXPECT_LT(r.orient_rmse, 0.008);
  EXPECT_LT(r.ball_static_rmse, 0.0015);
  ASSERT_TRUE(r.kick_detect_t.has_value());
  EXPECT_LE((*r.kick_detect_t - sc.t_kick) * 75, 3.0);
  EXPECT_FALSE(r.chip_at_8);
}

TEST(VisionFilter, ChipIsClassifiedWithinEightFrames) {
  test::Rig rig;
  Scenario sc;
  sc.kick_vel = chip_velocity(5.0, 0.8, sc.heading);  // apex ~0.66 m
  const Result r = run(sc, rig);
  EXPECT_FALSE(r.any_nan);
  ASSERT_TRUE(r.kick_detect_t.has_value());
  EXPECT_TRUE(r.chip_at_8);
}

// The later hops are extrapolated from the fitted first one. A ball whose
// touchdowns take more out of it than the model says (here the truth keeps 0.6 of
// its horizontal and 0.2 of its vertical speed; the filter's model 0.8 and 0.47)
// rolls while the model still has it hopping: once the detections leave the
// model's path, the trackers must carry the ball. (Measured: 4.6 mm after the
// touchdown with that rule, 14.1 mm without.)
TEST(VisionFilter, ChipWhoseLaterHopsDifferFromTheModelFollowsTheDetections) {
  test::Rig rig;
  Scenario sc;
  sc.kick_vel = chip_velocity(5.0, 0.8, sc.heading);
  sc.m.damping_xy_first_hop = 0.6;
  sc.m.damping_z = 0.2;
  sc.t_end = 3.0;
  const Result r = run(sc, rig);
  EXPECT_FALSE(r.any_nan);
  EXPECT_TRUE(r.chip_at_8);
  EXPECT_LT(r.after_touchdown_rmse, 0.008);
}
