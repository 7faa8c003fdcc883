#pragma once
// A constant-velocity Kalman filter for one axis (position, velocity), the
// building block of the robot and ball trackers (x, y and orientation are three
// independent axes: their noises are independent, so the 4x4/6x6 filter
// factorises exactly and costs far less).
//
// Process noise is *white-noise acceleration* with standard deviation sigma_a
// [unit/s^2], piecewise constant over each prediction step:
//   Q = sigma_a^2 * [dt^4/4, dt^3/2; dt^3/2, dt^2].
// Unlike TIGERs' "model error" (a fixed variance per step), the filter bandwidth
// then does not depend on the frame rate (VISION.md "What this means", item 3).
// Measurement noise is given as a standard deviation sigma_z [unit].
#include <Eigen/Core>
#include <cmath>

namespace sslkit::vision {

class CvAxis {
 public:
  CvAxis() = default;
  // pos_sigma / vel_sigma: initial standard deviations [unit], [unit/s].
  CvAxis(double pos, double vel, double pos_sigma, double vel_sigma) { reset(pos, vel, pos_sigma, vel_sigma); }

  void reset(double pos, double vel, double pos_sigma, double vel_sigma) {
    x_ << pos, vel;
    P_ << pos_sigma * pos_sigma, 0, 0, vel_sigma * vel_sigma;
  }
  // Advances by dt [s] (dt <= 0 is a no-op) with acceleration `acc` [unit/s^2]
  // applied to the mean (a known deceleration, e.g. the ball's rolling friction).
  void predict(double dt, double sigma_a, double acc = 0) {
    if (!(dt > 0)) return;
    Eigen::Matrix2d F;
    F << 1, dt, 0, 1;
    x_ = F * x_;
    x_(0) += 0.5 * acc * dt * dt;
    x_(1) += acc * dt;
    const double q = sigma_a * sigma_a;
    const double dt2 = dt * dt;
    Eigen::Matrix2d Q;
    Q << q * dt2 * dt2 / 4, q * dt2 * dt / 2, q * dt2 * dt / 2, q * dt2;
    P_ = F * P_ * F.transpose() + Q;
  }
  // The state dt ahead without changing the filter.
  double pos_ahead(double dt, double acc = 0) const {
    return x_(0) + x_(1) * dt + 0.5 * acc * dt * dt;
  }
  double var_ahead(double dt, double sigma_a) const {
    const double q = sigma_a * sigma_a;
    return P_(0, 0) + 2 * dt * P_(0, 1) + dt * dt * P_(1, 1) + q * dt * dt * dt * dt / 4;
  }
  // Innovation variance for a measurement with standard deviation sigma_z.
  double innovation_var(double sigma_z) const { return P_(0, 0) + sigma_z * sigma_z; }
  void update(double z, double sigma_z) {
    const double s = P_(0, 0) + sigma_z * sigma_z;
    const Eigen::Vector2d k = P_.col(0) / s;
    x_ += k * (z - x_(0));
    // Joseph-free form is fine here: P stays symmetric by construction below.
    const Eigen::Matrix2d KH = k * Eigen::RowVector2d(1, 0);
    P_ = (Eigen::Matrix2d::Identity() - KH) * P_;
    P_(1, 0) = P_(0, 1) = 0.5 * (P_(0, 1) + P_(1, 0));
  }
  void set_velocity(double v, double vel_sigma) {
    x_(1) = v;
    P_(0, 1) = P_(1, 0) = 0;
    P_(1, 1) = vel_sigma * vel_sigma;
  }
  // Shifts the position (used for the orientation unwrap); covariance unchanged.
  void shift(double d) { x_(0) += d; }

  double pos() const { return x_(0); }
  double vel() const { return x_(1); }
  double pos_var() const { return P_(0, 0); }
  double vel_var() const { return P_(1, 1); }
  bool finite() const { return x_.allFinite() && P_.allFinite(); }

 private:
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d P_ = Eigen::Matrix2d::Identity();
};

}  // namespace sslkit::vision
