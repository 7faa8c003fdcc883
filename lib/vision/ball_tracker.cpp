#include "vision/ball_tracker.hpp"

#include <algorithm>

namespace sslkit::vision {

Vec2 BallHypothesis::pos_at(double t_) const {
  const double dt = std::max(0.0, t_ - t);
  return {x.pos_ahead(dt), y.pos_ahead(dt)};
}

double BallHypothesis::pos_var_at(double t_, double sigma_acc) const {
  const double dt = std::max(0.0, t_ - t);
  return 0.5 * (x.var_ahead(dt, sigma_acc) + y.var_ahead(dt, sigma_acc));
}

void CameraBallTracker::expire(double t) {
  h_.erase(std::remove_if(h_.begin(), h_.end(), [&](const BallHypothesis& h) { return t - h.t > p_->timeout; }),
           h_.end());
}

BallHypothesis* CameraBallTracker::find(std::uint64_t uid) {
  for (auto& h : h_)
    if (h.uid == uid) return &h;
  return nullptr;
}

Vec2 rolling_acceleration(const Vec2& vel, double acc_roll, double dt) {
  const double s = vel.norm();
  if (s < 1e-6) return Vec2::Zero();
  const double a = std::abs(acc_roll);
  // Do not decelerate past zero within this step.
  const double amax = dt > 0 ? s / dt : a;
  return -vel / s * std::min(a, amax);
}

}  // namespace sslkit::vision
