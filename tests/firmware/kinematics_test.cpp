#include <gtest/gtest.h>

#include <cmath>

#include "core/accel_limiter.hpp"
#include "core/kinematics.hpp"
#include "core/motor_model.hpp"

namespace {

constexpr float kDeg = 3.14159265f / 180.0f;

TEST(FirmwareKinematics, WorkedExampleFromReference) {
  // FIRMWARE.md 5.3: theta 30 deg, vx 1, vy 0.5, w 2, R 0.08, r 0.025 -> 3.72 rad/s.
  fw::KinematicsParams p;
  p.wheel_angle = {30 * kDeg, 150 * kDeg, 225 * kDeg, 315 * kDeg};
  p.robot_radius = 0.08f;
  p.wheel_radius = 0.025f;
  fw::Kinematics k(p);
  const fw::WheelArray w = k.to_wheels({1.0f, 0.5f, 2.0f});
  EXPECT_NEAR(w[0], (-0.5f + 0.8660254f * 0.5f + 0.16f) / 0.025f, 1e-4);
  EXPECT_NEAR(w[0], 3.72f, 0.01f);
}

TEST(FirmwareKinematics, DefaultLayoutSignsAndRotation) {
  fw::Kinematics k;
  ASSERT_TRUE(k.valid());
  // Pure rotation: every wheel turns the same way at R w / r.
  const fw::WheelArray rot = k.to_wheels({0, 0, 1.0f});
  for (float s : rot) EXPECT_NEAR(s, 0.08f / 0.025f, 1e-4);
  // Forward: right wheels (FR, BR) positive, left wheels (BL, FL) negative.
  const fw::WheelArray fwd = k.to_wheels({1.0f, 0, 0});
  EXPECT_GT(fwd[0], 0);
  EXPECT_GT(fwd[1], 0);
  EXPECT_LT(fwd[2], 0);
  EXPECT_LT(fwd[3], 0);
}

TEST(FirmwareKinematics, OdometryInvertsForwardKinematics) {
  for (const float front : {30.0f, 33.0f, 40.0f}) {
    fw::KinematicsParams p;
    p.wheel_angle = {(360 - 90 + front) * kDeg, 225 * kDeg, 135 * kDeg, (90 - front) * kDeg};
    p.wheel_radius = 0.027f;
    p.robot_radius = 0.079f;
    fw::Kinematics k(p);
    ASSERT_TRUE(k.valid());
    const fw::BodyVel v{0.7f, -1.3f, 2.5f};
    const fw::BodyVel back = k.to_body(k.to_wheels(v));
    EXPECT_NEAR(back.vx, v.vx, 1e-4);
    EXPECT_NEAR(back.vy, v.vy, 1e-4);
    EXPECT_NEAR(back.w, v.w, 1e-4);
  }
}

TEST(FirmwareKinematics, OdometryIsLeastSquaresForInconsistentWheels) {
  fw::Kinematics k;
  fw::WheelArray w = k.to_wheels({1.0f, 0.0f, 0.0f});
  w[0] += 4.0f;  // one wheel slips: the estimate moves, but far less than 4 rad/s worth
  const fw::BodyVel b = k.to_body(w);
  const fw::WheelArray refit = k.to_wheels(b);
  float resid = 0;
  for (int i = 0; i < 4; ++i) resid += (refit[i] - w[i]) * (refit[i] - w[i]);
  // The residual of the least-squares fit is orthogonal to W's column space: tiny
  // perturbations of b cannot reduce it.
  for (float d : {1e-3f, -1e-3f}) {
    fw::BodyVel b2 = b;
    b2.vx += d;
    const fw::WheelArray r2 = k.to_wheels(b2);
    float resid2 = 0;
    for (int i = 0; i < 4; ++i) resid2 += (r2[i] - w[i]) * (r2[i] - w[i]);
    EXPECT_GE(resid2, resid - 1e-5f);
  }
}

TEST(FirmwareKinematics, DegenerateLayoutIsInvalid) {
  fw::KinematicsParams p;
  p.wheel_angle = {0.3f, 0.3f, 0.3f, 0.3f};
  EXPECT_FALSE(fw::Kinematics(p).valid());
}

TEST(FirmwareAccelLimiter, LimitsVectorChangeAndRotation) {
  fw::AccelLimiter lim({4.0f, 30.0f});
  fw::BodyVel out = lim.step({3.0f, 4.0f, 10.0f}, 0.01f);
  EXPECT_NEAR(std::hypot(out.vx, out.vy), 0.04f, 1e-6);
  EXPECT_NEAR(out.vx / out.vy, 0.75f, 1e-5);  // direction kept
  EXPECT_NEAR(out.w, 0.3f, 1e-6);
  for (int i = 0; i < 200; ++i) out = lim.step({3.0f, 4.0f, 10.0f}, 0.01f);
  EXPECT_FLOAT_EQ(out.vx, 3.0f);
  EXPECT_FLOAT_EQ(out.vy, 4.0f);
  EXPECT_FLOAT_EQ(out.w, 10.0f);
  out = lim.step({0, 0, -10.0f}, 0.001f);  // braking is limited too
  EXPECT_NEAR(std::hypot(out.vx, out.vy), 5.0f - 0.004f, 1e-5);
  EXPECT_NEAR(out.w, 10.0f - 0.03f, 1e-5);
}

TEST(FirmwareMotorModel, EncoderWrapsAt16Bits) {
  fw::MotorModel m({100.0f, 0.001f, 4096.0f});
  fw::WheelArray duty{1, -1, 0, 0.5f};
  std::uint16_t prev[4];
  m.encoders(prev);
  std::int64_t sum0 = 0, sum1 = 0;
  for (int i = 0; i < 3000; ++i) {  // 3 s at ~65k ticks/s: several wraps
    m.step(duty, true, 0.001f);
    std::uint16_t cur[4];
    m.encoders(cur);
    sum0 += static_cast<std::int16_t>(static_cast<std::uint16_t>(cur[0] - prev[0]));
    sum1 += static_cast<std::int16_t>(static_cast<std::uint16_t>(cur[1] - prev[1]));
    for (int k = 0; k < 4; ++k) prev[k] = cur[k];
  }
  EXPECT_NEAR(static_cast<double>(sum0), 3.0 * 100 * 4096 / 6.2831853, 100.0);  // 1 ms of start-up lag
  EXPECT_EQ(sum0, -sum1);
}

}  // namespace
