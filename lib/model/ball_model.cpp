#include "model/ball_model.hpp"

#include <algorithm>
#include <cmath>

#include "ssl_vision_geometry.pb.h"
#include "sslkit.pb.h"

namespace sslkit {

namespace {

// A deceleration of 0 would make every stop time infinite; a floor keeps all
// queries finite (1 mm/s^2 is far below any real carpet).
constexpr double kMinDecel = 1e-3;

double accel_from(double v, double fallback) {
  if (!std::isfinite(v) || v == 0) return fallback;
  return -std::abs(v);
}
double fraction_from(double v, double fallback) {
  if (!std::isfinite(v)) return fallback;
  return std::clamp(v, 0.0, 1.0);
}

// Time to cover distance d from speed s under deceleration a (d within the reach
// s^2/(2a)); the form 2d/(s + sqrt(...)) stays accurate for small a.
double time_for(double d, double s, double a) {
  double disc = std::max(0.0, s * s - 2 * a * d);
  double den = s + std::sqrt(disc);
  return den > 0 ? 2 * d / den : kInf;
}

}  // namespace

BallParams BallParams::from_geometry(const SSL_GeometryModels& m) { return from_geometry(m, BallParams{}); }
BallParams BallParams::from_proto(const BallModel& m) { return from_proto(m, BallParams{}); }

BallParams BallParams::from_geometry(const SSL_GeometryModels& m, const BallParams& defaults) {
  BallParams p = defaults;
  if (m.has_straight_two_phase()) {
    const auto& s = m.straight_two_phase();
    p.acc_slide = accel_from(s.acc_slide(), p.acc_slide);
    p.acc_roll = accel_from(s.acc_roll(), p.acc_roll);
    p.k_switch = fraction_from(s.k_switch(), p.k_switch);
  }
  if (m.has_chip_fixed_loss()) {
    const auto& c = m.chip_fixed_loss();
    p.damping_xy_first_hop = fraction_from(c.damping_xy_first_hop(), p.damping_xy_first_hop);
    p.damping_xy_other_hops = fraction_from(c.damping_xy_other_hops(), p.damping_xy_other_hops);
    p.damping_z = fraction_from(c.damping_z(), p.damping_z);
  }
  return p;
}

BallParams BallParams::from_proto(const BallModel& m, const BallParams& defaults) {
  BallParams p = defaults;
  if (m.has_acc_slide()) p.acc_slide = accel_from(m.acc_slide(), p.acc_slide);
  if (m.has_acc_roll()) p.acc_roll = accel_from(m.acc_roll(), p.acc_roll);
  if (m.has_k_switch()) p.k_switch = fraction_from(m.k_switch(), p.k_switch);
  if (m.has_damping_xy_first_hop())
    p.damping_xy_first_hop = fraction_from(m.damping_xy_first_hop(), p.damping_xy_first_hop);
  if (m.has_damping_xy_other_hops())
    p.damping_xy_other_hops = fraction_from(m.damping_xy_other_hops(), p.damping_xy_other_hops);
  if (m.has_damping_z()) p.damping_z = fraction_from(m.damping_z(), p.damping_z);
  return p;
}

void BallParams::to_geometry(SSL_GeometryModels* m) const {
  auto* s = m->mutable_straight_two_phase();
  s->set_acc_slide(acc_slide);
  s->set_acc_roll(acc_roll);
  s->set_k_switch(k_switch);
  auto* c = m->mutable_chip_fixed_loss();
  c->set_damping_xy_first_hop(damping_xy_first_hop);
  c->set_damping_xy_other_hops(damping_xy_other_hops);
  c->set_damping_z(damping_z);
}

void BallParams::to_proto(BallModel* m) const {
  m->set_acc_slide(static_cast<float>(acc_slide));
  m->set_acc_roll(static_cast<float>(acc_roll));
  m->set_k_switch(static_cast<float>(k_switch));
  m->set_damping_xy_first_hop(static_cast<float>(damping_xy_first_hop));
  m->set_damping_xy_other_hops(static_cast<float>(damping_xy_other_hops));
  m->set_damping_z(static_cast<float>(damping_z));
}

// ---------------------------------------------------------------- FlatBall

FlatBall FlatBall::kicked(const Vec2& p, const Vec2& v, const BallParams& prm) {
  return FlatBall(p, v, prm.k_switch * v.norm(), prm);
}

FlatBall FlatBall::rolling(const Vec2& p, const Vec2& v, const BallParams& prm) {
  return FlatBall(p, v, kInf, prm);
}

FlatBall::FlatBall(const Vec2& p, const Vec2& v, double switch_speed, const BallParams& prm)
    : p0_(p) {
  s0_ = v.norm();
  if (!std::isfinite(s0_)) s0_ = 0;
  dir_ = s0_ > 1e-12 ? Vec2(v / s0_) : Vec2::UnitX();
  if (s0_ <= 1e-12) s0_ = 0;
  a_slide_ = std::max(std::abs(prm.acc_slide), kMinDecel);
  a_roll_ = std::max(std::abs(prm.acc_roll), kMinDecel);
  s1_ = std::clamp(std::isnan(switch_speed) ? s0_ : switch_speed, 0.0, s0_);
  t_slide_ = (s0_ - s1_) / a_slide_;
  d_slide_ = (s0_ * s0_ - s1_ * s1_) / (2 * a_slide_);
  t_roll_ = s1_ / a_roll_;
  d_roll_ = s1_ * s1_ / (2 * a_roll_);
}

double FlatBall::distance_at(double t) const {
  if (t <= 0) return 0;
  if (t < t_slide_) return s0_ * t - 0.5 * a_slide_ * t * t;
  double tau = t - t_slide_;
  if (tau < t_roll_) return d_slide_ + s1_ * tau - 0.5 * a_roll_ * tau * tau;
  return d_slide_ + d_roll_;
}

double FlatBall::speed_at(double t) const {
  if (t <= 0) return s0_;
  if (t < t_slide_) return s0_ - a_slide_ * t;
  double tau = t - t_slide_;
  if (tau < t_roll_) return s1_ - a_roll_ * tau;
  return 0;
}

Vec2 FlatBall::pos_at(double t) const { return p0_ + dir_ * distance_at(t); }
Vec2 FlatBall::vel_at(double t) const { return dir_ * speed_at(t); }

double FlatBall::time_at_distance(double d) const {
  if (d <= 0) return 0;
  if (d <= d_slide_) return time_for(d, s0_, a_slide_);
  if (d <= d_slide_ + d_roll_) return t_slide_ + time_for(d - d_slide_, s1_, a_roll_);
  return kInf;
}

double FlatBall::time_to_point(const Vec2& p, double tolerance) const {
  Vec2 rel = p - p0_;
  double along = rel.dot(dir_);
  double perp = std::abs(rel.x() * dir_.y() - rel.y() * dir_.x());
  if (perp > tolerance) return kInf;
  double reach = along - std::sqrt(std::max(0.0, tolerance * tolerance - perp * perp));
  if (reach <= 0) return along + std::sqrt(std::max(0.0, tolerance * tolerance - perp * perp)) >= 0 ? 0 : kInf;
  return time_at_distance(reach);
}

double FlatBall::time_at_speed(double v) const {
  if (v < 0) return kInf;
  if (v >= s0_) return 0;
  if (v >= s1_) return (s0_ - v) / a_slide_;
  return t_slide_ + (s1_ - v) / a_roll_;
}

// ---------------------------------------------------------------- ChipBall

ChipBall::ChipBall(const Vec2& p, const Vec3& v, const BallParams& prm) { build(p, 0.0, v, prm, true); }

ChipBall ChipBall::airborne(const Vec3& p, const Vec3& v, const BallParams& prm, bool first_hop) {
  ChipBall c;
  c.build(p.head<2>(), std::max(0.0, p.z()), v, prm, first_hop);
  return c;
}

void ChipBall::build(const Vec2& p, double z, const Vec3& v, const BallParams& prm, bool first) {
  g_ = prm.gravity > 0 ? prm.gravity : kGravity;
  prm_max_touch_ = prm.max_touch_height;
  double vxy = v.head<2>().norm();
  if (!std::isfinite(vxy)) vxy = 0;
  dir_ = vxy > 1e-12 ? Vec2(v.head<2>() / vxy) : Vec2::UnitX();
  double vz = std::isfinite(v.z()) ? v.z() : 0.0;
  n_hops_ = 0;
  double t = 0, d = 0;
  Vec2 pos = p;
  if (z <= 0 && vz <= 0) {
    // Not a chip at all: the ball is on the ground and slides like a flat kick.
    roll_start_ = 0;
    roll_d0_ = 0;
    roll_ = FlatBall::kicked(p, dir_ * vxy, prm);
    return;
  }
  while (n_hops_ < kMaxHops) {
    Hop& h = hop_[n_hops_++];
    h.t0 = t;
    h.p0 = pos;
    h.z0 = z;
    h.vxy = vxy;
    h.vz = vz;
    h.d0 = d;
    h.dur = (vz + std::sqrt(vz * vz + 2 * g_ * z)) / g_;
    t += h.dur;
    d += vxy * h.dur;
    pos += dir_ * (vxy * h.dur);
    double impact = std::abs(vz - g_ * h.dur);  // vertical speed at touchdown
    vxy *= first ? prm.damping_xy_first_hop : prm.damping_xy_other_hops;
    vz = impact * prm.damping_z;
    z = 0;
    first = false;
    if (vz * vz / (2 * g_) < prm.min_hop_height) break;
  }
  roll_start_ = t;
  roll_d0_ = d;
  roll_ = FlatBall::rolling(pos, dir_ * vxy, prm);
}

BallKinematics ChipBall::state_at(double t) const {
  BallKinematics k;
  if (t < 0) t = 0;
  if (t >= roll_start_) {
    double tau = t - roll_start_;
    k.pos.head<2>() = roll_.pos_at(tau);
    k.vel.head<2>() = roll_.vel_at(tau);
    return k;
  }
  int i = 0;
  while (i + 1 < n_hops_ && t >= hop_[i + 1].t0) ++i;
  const Hop& h = hop_[i];
  double tau = t - h.t0;
  k.pos.head<2>() = h.p0 + dir_ * (h.vxy * tau);
  k.pos.z() = std::max(0.0, h.z0 + h.vz * tau - 0.5 * g_ * tau * tau);
  k.vel.head<2>() = dir_ * h.vxy;
  k.vel.z() = h.vz - g_ * tau;
  return k;
}

double ChipBall::distance_at(double t) const {
  if (t <= 0) return 0;
  if (t >= roll_start_) return roll_d0_ + roll_.distance_at(t - roll_start_);
  int i = 0;
  while (i + 1 < n_hops_ && t >= hop_[i + 1].t0) ++i;
  return hop_[i].d0 + hop_[i].vxy * (t - hop_[i].t0);
}

double ChipBall::time_at_distance(double d) const {
  if (d <= 0) return 0;
  for (int i = 0; i < n_hops_; ++i) {
    const Hop& h = hop_[i];
    double end = h.d0 + h.vxy * h.dur;
    if (d <= end) return h.vxy > 0 ? h.t0 + (d - h.d0) / h.vxy : kInf;
  }
  return roll_start_ + roll_.time_at_distance(d - roll_d0_);
}

ChipBall::Windows ChipBall::touchable_windows() const {
  Windows out;
  auto add = [&](double a, double b) {
    if (b < a) return;
    if (out.n > 0 && out.w[out.n - 1].t1 >= a - 1e-12) {
      out.w[out.n - 1].t1 = std::max(out.w[out.n - 1].t1, b);
      return;
    }
    out.w[out.n++] = {a, b};
  };
  const double hmax = prm_max_touch_;
  for (int i = 0; i < n_hops_; ++i) {
    const Hop& h = hop_[i];
    double disc = h.vz * h.vz - 2 * g_ * (hmax - h.z0);
    if (disc <= 0) {  // the whole hop stays below the limit
      add(h.t0, h.t0 + h.dur);
      continue;
    }
    double r = std::sqrt(disc);
    double ta = (h.vz - r) / g_, tb = (h.vz + r) / g_;
    if (ta > 0) add(h.t0, h.t0 + ta);
    add(h.t0 + std::min(tb, h.dur), h.t0 + h.dur);
  }
  add(roll_start_, kInf);
  return out;
}

// ---------------------------------------------------------------- BallTrajectory

BallTrajectory BallTrajectory::from_state(const Vec3& p, const Vec3& v, const BallParams& prm,
                                          bool sliding, bool first_hop) {
  // 0.1 mm / 1 mm/s: below that a ball counts as on the ground (noise of a resting ball).
  if (p.z() > 1e-4 || v.z() > 1e-3) return BallTrajectory(ChipBall::airborne(p, v, prm, first_hop));
  Vec2 v2 = v.head<2>();
  return BallTrajectory(sliding ? FlatBall::kicked(p.head<2>(), v2, prm)
                                : FlatBall::rolling(p.head<2>(), v2, prm));
}

BallKinematics BallTrajectory::state_at(double t) const {
  if (chip_) return chip_ball_.state_at(t);
  BallKinematics k;
  k.pos.head<2>() = flat_.pos_at(t);
  k.vel.head<2>() = flat_.vel_at(t);
  return k;
}

Vec2 BallTrajectory::pos_at(double t) const {
  return chip_ ? chip_ball_.pos_at(t) : flat_.pos_at(t);
}

}  // namespace sslkit
