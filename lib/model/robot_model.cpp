#include "model/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sslkit {

namespace {

constexpr double kTiny = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kAlphaIterations = 30;  // bisection on alpha: 30 halvings of pi/2 ~ 1.5e-9 rad

// Time from speed u >= 0 to cover distance D >= 0 with acceleration a up to vmax.
double accelerate_time(double D, double u, double a, double vmax) {
  if (D <= 0) return 0;
  if (u >= vmax) return u > kTiny ? D / u : kInf;
  if (a <= kTiny) return u > kTiny ? D / u : kInf;
  double d_acc = (vmax * vmax - u * u) / (2 * a);
  if (D <= d_acc) return (std::sqrt(u * u + 2 * a * D) - u) / a;
  return (vmax - u) / a + (D - d_acc) / vmax;
}

}  // namespace

// ---------------------------------------------------------------- BangBang1D

void BangBang1D::push(double t, double a) {
  if (t <= 0 || n_ >= static_cast<int>(ph_.size())) return;
  Phase p;
  p.t = t;
  p.a = a;
  if (n_ == 0) {
    p.x = x0_;
    p.v = v0_;
  } else {
    const Phase& q = ph_[n_ - 1];
    p.x = q.x + q.v * q.t + 0.5 * q.a * q.t * q.t;
    p.v = q.v + q.a * q.t;
  }
  ph_[n_++] = p;
  total_ += t;
}

BangBang1D::BangBang1D(double x0, double v0, double x1, double acc, double brake, double vmax)
    : x0_(x0), v0_(v0) {
  acc = std::max(acc, kTiny);
  brake = std::max(brake, kTiny);
  vmax = std::max(vmax, kTiny);
  double d = x1 - x0;
  // Work in the frame where the target lies ahead (s = +1 or -1).
  double s = d > 0 ? 1.0 : d < 0 ? -1.0 : (v0 > 0 ? -1.0 : 1.0);
  d = std::abs(d);
  double v = s * v0;
  if (v < 0) {
    // Moving away: brake to rest, then it is a trapezoid from rest.
    double tb = -v / brake;
    push(tb, s * brake);
    d += v * v / (2 * brake);
    v = 0;
  } else if (v * v / (2 * brake) > d + 1e-12) {
    // Cannot stop in time: brake to rest past the target and come back.
    double tb = v / brake;
    push(tb, -s * brake);
    double back = v * v / (2 * brake) - d;
    s = -s;
    d = back;
    v = 0;
  }
  if (d <= 1e-12 && std::abs(v) <= 1e-12) return;
  if (v > vmax) {
    // Too fast (e.g. the limit just dropped): slow to vmax first.
    double t = (v - vmax) / brake;
    push(t, -s * brake);
    d -= (v * v - vmax * vmax) / (2 * brake);
    v = vmax;
  }
  // Peak speed of an accelerate-then-brake profile covering d.
  double peak = std::sqrt(std::max(0.0, (d + v * v / (2 * acc)) / (1 / (2 * acc) + 1 / (2 * brake))));
  if (peak <= vmax) {
    push((peak - v) / acc, s * acc);
    push(peak / brake, -s * brake);
  } else {
    double d_acc = (vmax * vmax - v * v) / (2 * acc);
    double d_brk = vmax * vmax / (2 * brake);
    push((vmax - v) / acc, s * acc);
    push(std::max(0.0, d - d_acc - d_brk) / vmax, 0.0);
    push(vmax / brake, -s * brake);
  }
}

double BangBang1D::pos_at(double t) const {
  if (n_ == 0) return x0_;
  double acc_t = 0;
  for (int i = 0; i < n_; ++i) {
    const Phase& p = ph_[i];
    if (t < acc_t + p.t || i == n_ - 1) {
      double tau = std::clamp(t - acc_t, 0.0, p.t);
      return p.x + p.v * tau + 0.5 * p.a * tau * tau;
    }
    acc_t += p.t;
  }
  return x0_;
}

double BangBang1D::vel_at(double t) const {
  if (n_ == 0) return 0;
  if (t <= 0) return v0_;
  double acc_t = 0;
  for (int i = 0; i < n_; ++i) {
    const Phase& p = ph_[i];
    if (t < acc_t + p.t) return p.v + p.a * (t - acc_t);
    acc_t += p.t;
  }
  return 0;
}

double BangBang1D::acc_at(double t) const {
  double acc_t = 0;
  for (int i = 0; i < n_; ++i) {
    if (t < acc_t + ph_[i].t) return ph_[i].a;
    acc_t += ph_[i].t;
  }
  return 0;
}

double bang_bang_time_1d(double x0, double v0, double x1, double acc, double brake, double vmax) {
  // The same case analysis as the BangBang1D constructor, summing durations only.
  acc = std::max(acc, kTiny);
  brake = std::max(brake, kTiny);
  vmax = std::max(vmax, kTiny);
  double d = x1 - x0;
  double s = d > 0 ? 1.0 : d < 0 ? -1.0 : (v0 > 0 ? -1.0 : 1.0);
  d = std::abs(d);
  double v = s * v0, t = 0;
  if (v < 0) {
    t += -v / brake;
    d += v * v / (2 * brake);
    v = 0;
  } else if (v * v / (2 * brake) > d + 1e-12) {
    t += v / brake;
    d = v * v / (2 * brake) - d;
    v = 0;
  }
  if (d <= 1e-12 && std::abs(v) <= 1e-12) return t;
  if (v > vmax) {
    t += (v - vmax) / brake;
    d -= (v * v - vmax * vmax) / (2 * brake);
    v = vmax;
  }
  double peak = std::sqrt(std::max(0.0, (d + v * v / (2 * acc)) / (1 / (2 * acc) + 1 / (2 * brake))));
  if (peak <= vmax) return t + std::max(0.0, (peak - v) / acc) + peak / brake;
  double d_acc = (vmax * vmax - v * v) / (2 * acc), d_brk = vmax * vmax / (2 * brake);
  return t + std::max(0.0, (vmax - v) / acc) + std::max(0.0, d - d_acc - d_brk) / vmax + vmax / brake;
}

double pass_time_1d(double x0, double v0, double x1, double acc, double brake, double vmax) {
  double d = x1 - x0;
  if (std::abs(d) <= 1e-12) return 0;
  double s = d > 0 ? 1.0 : -1.0;
  d = std::abs(d);
  double v = s * v0;
  if (v >= 0) return accelerate_time(d, v, acc, vmax);
  double tb = -v / std::max(brake, kTiny);
  return tb + accelerate_time(d + v * v / (2 * std::max(brake, kTiny)), 0.0, acc, vmax);
}

// ---------------------------------------------------------------- 2-D

namespace {

// Bisection on the split angle: axis 1 gets cos(alpha) of the limits, axis 2 sin(alpha).
// f(alpha) returns {time axis 1, time axis 2}; time 1 grows with alpha, time 2 shrinks.
template <typename F>
double synchronise(F&& f, double* alpha_out) {
  double lo = 0, hi = kPi / 2;
  for (int i = 0; i < kAlphaIterations; ++i) {
    double mid = 0.5 * (lo + hi);
    auto [t1, t2] = f(mid);
    if (t1 < t2)
      lo = mid;
    else
      hi = mid;
  }
  double alpha = 0.5 * (lo + hi);
  if (alpha_out) *alpha_out = alpha;
  auto [t1, t2] = f(alpha);
  return std::max(t1, t2);
}

}  // namespace

BangBang2D::BangBang2D(const Vec2& p0, const Vec2& v0, const Vec2& target, const MotionLimits& l)
    : p0_(p0), v0_(v0), delay_(std::max(0.0, l.reaction_delay)) {
  Vec2 start = p0 + v0 * delay_;
  auto axes = [&](double alpha) {
    double c = std::cos(alpha), s = std::sin(alpha);
    return std::pair<double, double>(
        bang_bang_time_1d(start.x(), v0.x(), target.x(), l.acc * c, l.brake * c, l.vel * c),
        bang_bang_time_1d(start.y(), v0.y(), target.y(), l.acc * s, l.brake * s, l.vel * s));
  };
  double alpha = kPi / 4;
  synchronise(axes, &alpha);
  double c = std::cos(alpha), s = std::sin(alpha);
  x_ = BangBang1D(start.x(), v0.x(), target.x(), l.acc * c, l.brake * c, l.vel * c);
  y_ = BangBang1D(start.y(), v0.y(), target.y(), l.acc * s, l.brake * s, l.vel * s);
}

Vec2 BangBang2D::pos_at(double t) const {
  if (t < delay_) return p0_ + v0_ * std::max(0.0, t);
  return {x_.pos_at(t - delay_), y_.pos_at(t - delay_)};
}

Vec2 BangBang2D::vel_at(double t) const {
  if (t < delay_) return v0_;
  return {x_.vel_at(t - delay_), y_.vel_at(t - delay_)};
}

double time_to_stop_at(const Vec2& p0, const Vec2& v0, const Vec2& target, const MotionLimits& l) {
  return BangBang2D(p0, v0, target, l).duration();
}

double time_to_reach(const Vec2& p0, const Vec2& v0, const Vec2& target, const MotionLimits& l) {
  double delay = std::max(0.0, l.reaction_delay);
  Vec2 start = p0 + v0 * delay;
  Vec2 rel = target - start;
  double dist = rel.norm();
  if (dist <= 1e-9) return delay;
  // Frame along the line to the target: the along axis may pass through, the
  // lateral axis must be back on the line at the same moment.
  Vec2 e = rel / dist, n(-e.y(), e.x());
  double u = v0.dot(e), w = v0.dot(n);
  auto axes = [&](double alpha) {
    double c = std::cos(alpha), s = std::sin(alpha);
    return std::pair<double, double>(pass_time_1d(0, u, dist, l.acc * c, l.brake * c, l.vel * c),
                                     bang_bang_time_1d(0, w, 0, l.acc * s, l.brake * s, l.vel * s));
  };
  return delay + synchronise(axes, nullptr);
}

}  // namespace sslkit
