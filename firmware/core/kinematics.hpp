// Four-wheel omni kinematics: body velocity -> wheel speeds and back.
// wheel_i = (-sin(t_i) vx + cos(t_i) vy + R w) / r  (FIRMWARE.md 5.3); the
// inverse is the least-squares pseudo-inverse (W^T W)^-1 W^T, precomputed once.
#pragma once

#include "types.hpp"

namespace fw {

struct KinematicsParams {
  // Angle of each wheel's position from robot +x (forward), radians, in the
  // radio feedback order front-right, back-right, back-left, front-left; the
  // wheel drives perpendicular to it. Default 300, 225, 135, 60 deg: front
  // pair 30 deg and back pair 45 deg off the lateral axis (FIRMWARE.md 5.3).
  WheelArray wheel_angle = {5.23598776f, 3.92699082f, 2.35619449f, 1.04719755f};
  float wheel_radius = 0.025f;  // m
  float robot_radius = 0.08f;   // m, centre to wheel contact
};

class Kinematics {
 public:
  explicit Kinematics(const KinematicsParams& p = KinematicsParams{});
  // False when the wheel layout cannot observe all three body velocities.
  bool valid() const { return valid_; }
  WheelArray to_wheels(const BodyVel& v) const;    // rad/s per wheel
  BodyVel to_body(const WheelArray& wheel) const;  // odometry, least squares
  const KinematicsParams& params() const { return p_; }

 private:
  KinematicsParams p_;
  float fwd_[kWheels][3] = {};  // W: wheel speed per (vx, vy, w)
  float inv_[3][kWheels] = {};  // pseudo-inverse of W
  bool valid_ = false;
};

}  // namespace fw
