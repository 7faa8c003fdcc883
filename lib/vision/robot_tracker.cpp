#include "vision/robot_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace sslkit::vision {

RobotTracker::RobotTracker(const RobotTrackerParams& p, double t, const Vec2& pos,
                           std::optional<double> orientation)
    : p_(&p), t_(t), t_accept_(t) {
  x_.reset(pos.x(), 0, p.sigma_pos, p.init_sigma_vel, p.pos_imm);
  y_.reset(pos.y(), 0, p.sigma_pos, p.init_sigma_vel, p.pos_imm);
  has_orient_ = orientation.has_value();
  th_.reset(orientation.value_or(0), 0, has_orient_ ? p.sigma_orient : 10.0, p.init_sigma_omega, p.orient_imm);
  updates_ = 1;
}

RobotTracker::RobotTracker(const RobotTrackerParams& p, const RobotEstimate& e)
    : p_(&p), t_(e.t), t_accept_(e.t) {
  const double sp = std::sqrt(std::max(e.pos_var, p.sigma_pos * p.sigma_pos));
  // The fused velocity is good, but this camera has not confirmed it yet.
  x_.reset(e.pos.x(), e.vel.x(), sp, p.init_sigma_vel * 0.3, p.pos_imm);
  y_.reset(e.pos.y(), e.vel.y(), sp, p.init_sigma_vel * 0.3, p.pos_imm);
  has_orient_ = e.has_orientation;
  const double so = std::sqrt(std::max(e.orient_var, p.sigma_orient * p.sigma_orient));
  th_.reset(e.orientation, e.omega, so, p.init_sigma_omega * 0.3, p.orient_imm);
  updates_ = 0;
}

RobotEstimate RobotTracker::predict(double t) const {
  RobotEstimate e;
  const double dt = std::max(0.0, t - t_);
  e.t = t;
  e.pos = {x_.pos_ahead(dt, p_->pos_imm), y_.pos_ahead(dt, p_->pos_imm)};
  e.vel = {x_.vel_ahead(dt, p_->pos_imm), y_.vel_ahead(dt, p_->pos_imm)};
  e.orientation = th_.pos_ahead(dt, p_->orient_imm);
  e.omega = th_.vel_ahead(dt, p_->orient_imm);
  e.pos_var = 0.5 * (x_.var_ahead(dt, p_->pos_imm) + y_.var_ahead(dt, p_->pos_imm));
  e.orient_var = th_.var_ahead(dt, p_->orient_imm);
  e.has_orientation = has_orient_;
  return e;
}

RobotUpdate RobotTracker::update(double t, const Vec2& pos, std::optional<double> orientation) {
  const RobotTrackerParams& p = *p_;
  if (t < t_ - 1e-6) return RobotUpdate::kStale;  // this camera's frames arrive in order
  const double dt = std::max(0.0, t - t_);
  const Vec2 pred{x_.pos_ahead(dt, p_->pos_imm), y_.pos_ahead(dt, p_->pos_imm)};
  const double gate = std::max(p.gate_min_pos, p.gate_speed * (t - t_accept_));
  if ((pos - pred).norm() > gate) {
    ++rejects_;
    if (rejects_ >= p.reset_after_rejects && t - t_accept_ >= p.reset_min_gap) {
      // The robot was moved (placement, a long misassignment): start over here.
      *this = RobotTracker(p, t, pos, orientation);
      return RobotUpdate::kReset;
    }
    return RobotUpdate::kRejectedPosition;
  }
  // Orientation gate before any state changes: a 90-degree misread also rejects
  // the position of that detection (it came from a wrongly decoded pattern).
  double z_th = 0;
  if (orientation && has_orient_) {
    const double pred_th = th_.pos_ahead(dt, p_->orient_imm);
    const double innov = wrap_angle(*orientation - pred_th);
    const double ogate = std::max(p.gate_min_orient, p.gate_turn_rate * (t - t_accept_));
    if (std::abs(innov) > ogate) {
      ++rejects_;
      return RobotUpdate::kRejectedOrientation;
    }
    z_th = pred_th + innov;  // unwrapped measurement
  }
  rejects_ = 0;
  // The IMM weighs the steady and the manoeuvre mode by how well each predicted
  // this detection (imm_axis.hpp).
  x_.predict(dt, p.pos_imm);
  y_.predict(dt, p.pos_imm);
  if (p.jump_chi2 > 0 && dt > 0) {
    const double s = x_.pos_var() + y_.pos_var() + 2 * p.sigma_pos * p.sigma_pos;
    if ((pos - pred).squaredNorm() > p.jump_chi2 * 0.5 * s) {
      x_.open_velocity(p.jump_sigma_vel, dt);
      y_.open_velocity(p.jump_sigma_vel, dt);
    }
  }
  x_.correct(pos.x(), p.sigma_pos);
  y_.correct(pos.y(), p.sigma_pos);
  if (!orientation) {
    th_.predict(dt, p.orient_imm);  // this detection has no orientation: coast
  } else {
    if (has_orient_) {
      th_.update(dt, z_th, p.sigma_orient, p.orient_imm);
    } else {
      th_.reset(*orientation, 0, p.sigma_orient, p.init_sigma_omega, p.orient_imm);
      has_orient_ = true;
    }
  }
  // Keep the unwrapped angle near zero turns where possible, to preserve precision.
  if (std::abs(th_.pos()) > 64 * kPi) th_.shift(-2 * kPi * std::round(th_.pos() / (2 * kPi)));
  t_ = t;
  t_accept_ = t;
  ++updates_;
  if (!finite()) *this = RobotTracker(p, t, pos, orientation);  // never carry a NaN forward
  return RobotUpdate::kAccepted;
}

}  // namespace sslkit::vision
