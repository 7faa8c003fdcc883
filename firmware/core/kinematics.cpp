#include "kinematics.hpp"

#include <cmath>

namespace fw {

Kinematics::Kinematics(const KinematicsParams& p) : p_(p) {
  for (int i = 0; i < kWheels; ++i) {
    fwd_[i][0] = -std::sin(p.wheel_angle[i]) / p.wheel_radius;
    fwd_[i][1] = std::cos(p.wheel_angle[i]) / p.wheel_radius;
    fwd_[i][2] = p.robot_radius / p.wheel_radius;
  }
  // A = W^T W (3x3, symmetric), then inv(A) by cofactors.
  float a[3][3] = {};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < kWheels; ++i) a[r][c] += fwd_[i][r] * fwd_[i][c];
  const float c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const float c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const float c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const float det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  float scale = 0.0f;
  for (auto& row : a)
    for (float x : row) scale = std::fmax(scale, std::fabs(x));
  valid_ = std::isfinite(det) && std::fabs(det) > 1e-6f * scale * scale * scale;
  if (!valid_) return;
  float ai[3][3];
  ai[0][0] = c00 / det;
  ai[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det;
  ai[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det;
  ai[1][0] = c01 / det;
  ai[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det;
  ai[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det;
  ai[2][0] = c02 / det;
  ai[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det;
  ai[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det;
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < kWheels; ++i) {
      float s = 0.0f;
      for (int k = 0; k < 3; ++k) s += ai[r][k] * fwd_[i][k];
      inv_[r][i] = s;
    }
}

WheelArray Kinematics::to_wheels(const BodyVel& v) const {
  WheelArray out{};
  for (int i = 0; i < kWheels; ++i)
    out[i] = fwd_[i][0] * v.vx + fwd_[i][1] * v.vy + fwd_[i][2] * v.w;
  return out;
}

BodyVel Kinematics::to_body(const WheelArray& wheel) const {
  float b[3] = {};
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < kWheels; ++i) b[r] += inv_[r][i] * wheel[i];
  return BodyVel{b[0], b[1], b[2]};
}

}  // namespace fw
