#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "vision/cv_filter.hpp"
#include "vision/imm_axis.hpp"

using namespace sslkit;
using namespace sslkit::vision;

namespace {

// A robot axis as the simulator drives it: rest, accelerate at 3 m/s^2 to 2 m/s,
// cruise, brake at 6 m/s^2, rest.
double truth_at(double t, double* vel) {
  const double t1 = 0.5, t2 = t1 + 2.0 / 3.0, t3 = t2 + 1.0, t4 = t3 + 2.0 / 6.0;
  double x = 0, v = 0;
  if (t < t1) {
  } else if (t < t2) {
    v = 3 * (t - t1), x = 1.5 * (t - t1) * (t - t1);
  } else if (t < t3) {
    v = 2, x = 1.5 * (t2 - t1) * (t2 - t1) + 2 * (t - t2);
  } else {
    const double x3 = 1.5 * (t2 - t1) * (t2 - t1) + 2 * (t3 - t2);
    const double tb = std::min(t, t4) - t3;
    v = t < t4 ? 2 - 6 * tb : 0, x = x3 + 2 * tb - 3 * tb * tb;
  }
  *vel = v;
  return x;
}

}  // namespace

// The IMM beats a constant-velocity filter with manoeuvre-sized process noise
// both at rest/cruise and through the bang-bang phases, and its mode probability
// says which phase it is in.
TEST(VisionImmAxis, TracksRestCruiseAndBangBangBetterThanConstantVelocity) {
  const double sigma = 0.003, dt = 1 / 75.0;
  const ImmAxisParams p{.sigma_steady = 0.3, .sigma_jerk = 10.0, .switch_rate = 0.5, .init_p_maneuver = 0.2};
  double se_imm = 0, se_cv = 0, se_imm_steady = 0, se_cv_steady = 0;
  int n = 0, n_steady = 0;
  double pm_rest = 0, pm_accel = 0;
  int n_rest = 0, n_accel = 0;
  for (int run = 0; run < 20; ++run) {
    Rng rng(100 + run);
    ImmAxis imm;
    CvAxis cv;
    double v;
    imm.reset(truth_at(0, &v), 0, sigma, 1.0, p);
    cv.reset(truth_at(0, &v), 0, sigma, 1.0);
    for (int k = 1; k < 240; ++k) {
      const double t = k * dt;
      const double x = truth_at(t, &v);
      const double z = x + rng.normal(0, sigma);
      imm.update(dt, z, sigma, p);
      cv.predict(dt, 4.0);  // the old tracker's cruise value (10 m/s^2 in a detected manoeuvre)
      cv.update(z, sigma);
      if (k < 20) continue;  // initial convergence
      const double ei = imm.pos() - x, ec = cv.pos() - x;
      se_imm += ei * ei, se_cv += ec * ec, ++n;
      const bool steady = (t > 0.2 && t < 0.5) || (t > 1.3 && t < 2.1) || t > 2.6;
      if (steady) se_imm_steady += ei * ei, se_cv_steady += ec * ec, ++n_steady;
      if (t > 0.25 && t < 0.5) pm_rest += imm.p_maneuver(), ++n_rest;
      if (t > 0.7 && t < 1.1) pm_accel += imm.p_maneuver(), ++n_accel;
      ASSERT_TRUE(imm.finite());
    }
  }
  const double rmse_imm = std::sqrt(se_imm / n), rmse_cv = std::sqrt(se_cv / n);
  EXPECT_LT(rmse_imm, 0.9 * rmse_cv) << rmse_imm << " vs " << rmse_cv;
  EXPECT_LT(std::sqrt(se_imm_steady / n_steady), 0.8 * std::sqrt(se_cv_steady / n_steady));  // measured 0.74
  EXPECT_LT(rmse_imm, sigma);  // better than a single detection
  EXPECT_LT(pm_rest / n_rest, 0.3);
  EXPECT_GT(pm_accel / n_accel, 0.5);
}

// Coasting (no measurement) moves every mode; the unwrap shift keeps the state.
TEST(VisionImmAxis, PredictAndShift) {
  const ImmAxisParams p;
  ImmAxis a;
  a.reset(1.0, 2.0, 0.001, 0.01, p);
  a.predict(0.1, p);
  EXPECT_NEAR(a.pos(), 1.2, 1e-9);
  EXPECT_NEAR(a.pos_ahead(0.1, p), 1.4, 1e-9);
  EXPECT_GT(a.var_ahead(0.1, p), a.pos_var());
  a.shift(-2 * 3.14159);
  EXPECT_NEAR(a.pos(), 1.2 - 2 * 3.14159, 1e-9);
  a.update(0.01, a.pos_ahead(0.01, p), 0.001, p);
  EXPECT_NEAR(a.vel(), 2.0, 0.05);
  EXPECT_TRUE(a.finite());
}

// An acceleration is not extrapolated over a long gap (a robot unseen for half a
// second does not keep speeding up: that put a robot 0.6 m off in a 5-minute run).
TEST(VisionImmAxis, AccelerationIsNotExtrapolatedOverLongGaps) {
  const ImmAxisParams p{.sigma_steady = 0.3, .sigma_jerk = 10.0, .switch_rate = 0.5, .init_p_maneuver = 0.2};
  ImmAxis a;
  a.reset(0, 0, 0.001, 0.1, p);
  const double dt = 1 / 75.0;
  for (int k = 1; k <= 60; ++k) {  // accelerating at 3 m/s^2
    const double t = k * dt;
    a.update(dt, 1.5 * t * t, 0.001, p);
  }
  ASSERT_GT(a.acc(), 2.0);
  ASSERT_GT(a.p_maneuver(), 0.5);
  const double t_gap = 0.6;
  const double cv = a.pos() + a.vel() * t_gap;
  EXPECT_LT(std::abs(a.pos_ahead(t_gap, p) - cv), a.acc() * p.max_accel_time * t_gap + 1e-9);
  EXPECT_NEAR(a.vel_ahead(t_gap, p), a.vel() + a.acc() * p.max_accel_time, 1e-9);
  ImmAxis b = a;
  b.predict(t_gap, p);
  EXPECT_NEAR(b.pos(), a.pos_ahead(t_gap, p), 0.02);
  EXPECT_TRUE(b.finite());
}
