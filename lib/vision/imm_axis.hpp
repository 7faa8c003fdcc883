#pragma once
// One axis (x, y or the unwrapped orientation) of a robot as an interacting
// multiple model (IMM) filter with two modes on the state [pos, vel, acc]:
//
//  - "steady": constant velocity with a small white-noise acceleration
//    sigma_steady [unit/s^2] (the acceleration state is held at zero). A robot
//    that cruises or stands still is tracked with little noise.
//  - "manoeuvre": constant acceleration with white-noise jerk sigma_jerk
//    [unit/s^3]. Bang-bang starts and stops and the exponential tail of a
//    controller (a turn settling on its heading) are followed without the lag
//    of a constant-velocity model.
//
// The modes switch as a Markov chain with rate switch_rate [1/s] (per step:
// 1 - exp(-rate dt)), so the mode probabilities do not depend on the frame
// rate. Each measurement reweights the modes by their innovation likelihood;
// the output is the probability-weighted mixture. This replaces a one-step
// manoeuvre switch (innovation > k sigma -> large process noise), whose false
// alarms on plain noise (1 % of the steps at 2.5 sigma) kept throwing the
// estimate at a single noisy detection.
//
// Measurement noise is a standard deviation sigma_z [unit].
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace sslkit::vision {

struct ImmAxisParams {
  double sigma_steady = 1.0;     // steady mode: white-noise acceleration, std. dev. [unit/s^2]
  double sigma_jerk = 300.0;     // manoeuvre mode: white-noise jerk, std. dev. [unit/s^3]
  double switch_rate = 3.0;      // mode switches per second (both directions) [1/s]
  double init_p_maneuver = 0.2;  // manoeuvre probability of a new track [1]
  // An acceleration is extrapolated at most this long; beyond it the velocity is
  // held (a robot unseen for a while does not keep speeding up) [s].
  double max_accel_time = 0.1;
};

class ImmAxis {
 public:
  ImmAxis() = default;

  // pos_sigma / vel_sigma: initial standard deviations [unit], [unit/s].
  void reset(double pos, double vel, double pos_sigma, double vel_sigma, const ImmAxisParams& p) {
    Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
    P(0, 0) = pos_sigma * pos_sigma;
    P(1, 1) = vel_sigma * vel_sigma;
    for (int j = 0; j < 2; ++j) {
      x_[j] << pos, vel, 0;
      P_[j] = P;
    }
    P_[1](2, 2) = std::pow(p.sigma_jerk * 0.05, 2);  // ~ the jerk over 50 ms
    P_[0](2, 2) = kTinyVar;
    mu_[1] = std::clamp(p.init_p_maneuver, 0.0, 1.0);
    mu_[0] = 1 - mu_[1];
    combine();
  }

  // Predicts by dt [s] (dt <= 0: only the update) and updates with z.
  void update(double dt, double z, double sigma_z, const ImmAxisParams& p) {
    predict(dt, p);
    correct(z, sigma_z);
  }
  // Advances by dt [s] without a measurement (dt <= 0 is a no-op).
  void predict(double dt, const ImmAxisParams& p) {
    if (dt > p.max_accel_time) {
      // A long gap: the acceleration for max_accel_time, then constant velocity.
      predict(p.max_accel_time, p);
      const double rest = dt - p.max_accel_time;
      const double sa = p.sigma_jerk * p.max_accel_time;  // the acceleration the jerk can build
      predict_steady(rest, p.sigma_steady, x_[0], P_[0]);
      predict_steady(rest, std::max(sa, p.sigma_steady), x_[1], P_[1]);
      combine();
      return;
    }
    if (dt > 0) {
      // Mixing: each mode starts from the mixture of both, weighted by the
      // probability that the mode was the other one before this step.
      const double ps = 1 - std::exp(-p.switch_rate * dt);
      const double pi[2][2] = {{1 - ps, ps}, {ps, 1 - ps}};  // pi[i][j]: i -> j
      Eigen::Vector3d x0[2];
      Eigen::Matrix3d P0[2];
      double c[2];
      for (int j = 0; j < 2; ++j) {
        c[j] = pi[0][j] * mu_[0] + pi[1][j] * mu_[1];
        const double w0 = c[j] > 0 ? pi[0][j] * mu_[0] / c[j] : 0.5, w1 = 1 - w0;
        x0[j] = w0 * x_[0] + w1 * x_[1];
        const Eigen::Vector3d d0 = x_[0] - x0[j], d1 = x_[1] - x0[j];
        P0[j] = w0 * (P_[0] + d0 * d0.transpose()) + w1 * (P_[1] + d1 * d1.transpose());
      }
      mu_[0] = c[0];
      mu_[1] = c[1];
      predict_steady(dt, p.sigma_steady, x0[0], P0[0]);
      predict_maneuver(dt, p.sigma_jerk, x0[1], P0[1]);
      x_[0] = x0[0], P_[0] = P0[0];
      x_[1] = x0[1], P_[1] = P0[1];
      combine();
    }
  }
  void correct(double z, double sigma_z) {
    const double r = sigma_z * sigma_z;
    double like[2];
    for (int j = 0; j < 2; ++j) {
      const double s = P_[j](0, 0) + r;
      const double nu = z - x_[j](0);
      like[j] = std::exp(-0.5 * nu * nu / s) / std::sqrt(s);  // the common 1/sqrt(2 pi) cancels
      const Eigen::Vector3d k = P_[j].col(0) / s;
      x_[j] += k * nu;
      P_[j] -= k * P_[j].row(0);
      P_[j] = 0.5 * (P_[j] + P_[j].transpose());
    }
    const double m0 = mu_[0] * like[0], m1 = mu_[1] * like[1];
    const double sum = m0 + m1;
    if (sum > 1e-300 && std::isfinite(sum)) {
      // A floor keeps either mode able to take over within a few steps.
      mu_[1] = std::clamp(m1 / sum, kMinMu, 1 - kMinMu);
      mu_[0] = 1 - mu_[1];
    }
    combine();
  }

  // Mixture state dt ahead without changing the filter.
  // (`p` only for max_accel_time.)
  double pos_ahead(double dt, const ImmAxisParams& p) const {
    const double da = std::min(dt, p.max_accel_time);
    return x_c_(0) + x_c_(1) * dt + x_c_(2) * (da * dt - 0.5 * da * da);
  }
  double vel_ahead(double dt, const ImmAxisParams& p) const {
    return x_c_(1) + x_c_(2) * std::min(dt, p.max_accel_time);
  }
  // Position variance dt ahead (mixture covariance, constant-acceleration propagation,
  // plus the steady mode's process noise).
  double var_ahead(double dt, const ImmAxisParams& p) const {
    const double h = 0.5 * dt * dt;
    const double v = P_c_(0, 0) + dt * dt * P_c_(1, 1) + h * h * P_c_(2, 2) + 2 * dt * P_c_(0, 1) +
                     2 * h * P_c_(0, 2) + 2 * dt * h * P_c_(1, 2);
    const double q = p.sigma_steady * p.sigma_steady;
    return std::max(v, 0.0) + q * dt * dt * dt * dt / 4;
  }
  // A velocity step of standard deviation sigma_v [unit/s] may have happened at the start
  // of the last dt [s] (a collision): its covariance is added to every mode, so the next
  // correct() moves position and velocity to the measurement instead of trusting the
  // old motion. Call between predict() and correct().
  void open_velocity(double sigma_v, double dt) {
    const double q = sigma_v * sigma_v;
    for (auto& P : P_) {
      P(0, 0) += q * dt * dt;
      P(0, 1) += q * dt;
      P(1, 0) += q * dt;
      P(1, 1) += q;
    }
    combine();
  }
  // Shifts the position of every mode (the orientation unwrap); covariance unchanged.
  void shift(double d) {
    x_[0](0) += d;
    x_[1](0) += d;
    x_c_(0) += d;
  }

  double pos() const { return x_c_(0); }
  double vel() const { return x_c_(1); }
  double acc() const { return x_c_(2); }
  double pos_var() const { return P_c_(0, 0); }
  double p_maneuver() const { return mu_[1]; }
  bool finite() const {
    return x_[0].allFinite() && x_[1].allFinite() && P_[0].allFinite() && P_[1].allFinite() && std::isfinite(mu_[1]);
  }

 private:
  static constexpr double kTinyVar = 1e-12;  // acceleration variance of the steady mode
  static constexpr double kMinMu = 1e-4;

  static void predict_steady(double dt, double sigma_a, Eigen::Vector3d& x, Eigen::Matrix3d& P) {
    // Constant velocity; the acceleration state is forgotten (set to zero).
    x(0) += x(1) * dt;
    x(2) = 0;
    const double q = sigma_a * sigma_a, dt2 = dt * dt;
    const double p00 = P(0, 0) + 2 * dt * P(0, 1) + dt2 * P(1, 1) + q * dt2 * dt2 / 4;
    const double p01 = P(0, 1) + dt * P(1, 1) + q * dt2 * dt / 2;
    const double p11 = P(1, 1) + q * dt2;
    P << p00, p01, 0, p01, p11, 0, 0, 0, kTinyVar;
  }
  static void predict_maneuver(double dt, double sigma_j, Eigen::Vector3d& x, Eigen::Matrix3d& P) {
    Eigen::Matrix3d F;
    F << 1, dt, 0.5 * dt * dt, 0, 1, dt, 0, 0, 1;
    x = F * x;
    // Continuous white-noise jerk.
    const double q = sigma_j * sigma_j, d2 = dt * dt, d3 = d2 * dt, d4 = d3 * dt, d5 = d4 * dt;
    Eigen::Matrix3d Q;
    Q << d5 / 20, d4 / 8, d3 / 6, d4 / 8, d3 / 3, d2 / 2, d3 / 6, d2 / 2, dt;
    P = F * P * F.transpose() + q * Q;
  }
  void combine() {
    x_c_ = mu_[0] * x_[0] + mu_[1] * x_[1];
    const Eigen::Vector3d d0 = x_[0] - x_c_, d1 = x_[1] - x_c_;
    P_c_ = mu_[0] * (P_[0] + d0 * d0.transpose()) + mu_[1] * (P_[1] + d1 * d1.transpose());
  }

  Eigen::Vector3d x_[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Matrix3d P_[2] = {Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  double mu_[2] = {0.8, 0.2};
  Eigen::Vector3d x_c_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d P_c_ = Eigen::Matrix3d::Identity();
};

}  // namespace sslkit::vision
