#include "vision/flat_kick_estimator.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace sslkit::vision {
namespace {

FlatBall make_ball(const Vec2& p0, const Vec2& v0, const BallParams& m, bool rolling) {
  return rolling ? FlatBall::rolling(p0, v0, m) : FlatBall::kicked(p0, v0, m);
}

double sum_sq(const std::vector<KickSample>& s, int n, double t0, const Vec2& p0, const Vec2& v0,
              const BallParams& m, bool rolling) {
  const FlatBall b = make_ball(p0, v0, m, rolling);
  double ss = 0;
  for (int i = 0; i < n; ++i) ss += (b.pos_at(std::max(0.0, s[i].t - t0)) - s[i].pos).squaredNorm();
  return ss;
}

double cost_of(const std::vector<KickSample>& s, int n, double t0, const Eigen::Vector4d& th, const BallParams& m,
               bool rolling, const KickPrior* prior) {
  const double ss = sum_sq(s, n, t0, th.head<2>(), th.tail<2>(), m, rolling);
  return prior ? ss + prior->penalty(th.head<2>(), th.tail<2>()) : ss;
}

}  // namespace

FlatKickFit fit_flat_kick(const std::vector<KickSample>& s, double t0, const Vec2& p0_guess,
                          const Vec2& v0_guess, const BallParams& model, const FlatKickParams& p, bool rolling,
                          const KickPrior* prior) {
  if (prior && !prior->has_line) prior = nullptr;
  FlatKickFit f;
  const int n = std::min(static_cast<int>(s.size()), p.max_samples);
  f.t0 = t0;
  f.p0 = p0_guess;
  f.v0 = v0_guess;
  if (n < 2 || !p0_guess.allFinite() || !v0_guess.allFinite()) return f;
  Eigen::Vector4d th(p0_guess.x(), p0_guess.y(), v0_guess.x(), v0_guess.y());
  double cost = cost_of(s, n, t0, th, model, rolling, prior);
  for (int it = 0; it < p.iterations; ++it) {
    // Numeric Jacobian: the model is piecewise quadratic, smooth except at the switch.
    Eigen::Matrix4d JtJ = Eigen::Matrix4d::Zero();
    Eigen::Vector4d Jtr = Eigen::Vector4d::Zero();
    const FlatBall b = make_ball(th.head<2>(), th.tail<2>(), model, rolling);
    FlatBall bd[4];
    const double h[4] = {1e-4, 1e-4, 1e-4, 1e-4};
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d t2 = th;
      t2(k) += h[k];
      bd[k] = make_ball(t2.head<2>(), t2.tail<2>(), model, rolling);
    }
    for (int i = 0; i < n; ++i) {
      const double tau = std::max(0.0, s[i].t - t0);
      const Vec2 pi = b.pos_at(tau);
      const Vec2 r = s[i].pos - pi;
      Eigen::Matrix<double, 2, 4> J;
      for (int k = 0; k < 4; ++k) J.col(k) = (bd[k].pos_at(tau) - pi) / h[k];
      JtJ += J.transpose() * J;
      Jtr += J.transpose() * r;
    }
    if (prior) {
      // Both prior residuals are linear in the parameters: rows w * n^T on p0 and on v.
      const Vec2 nn = prior->normal();
      Eigen::Vector4d jl(nn.x(), nn.y(), 0, 0), jd(0, 0, nn.x(), nn.y());
      jl *= prior->w_lateral();
      jd *= prior->w_dir();
      JtJ += jl * jl.transpose() + jd * jd.transpose();
      Jtr -= jl * (prior->w_lateral() * nn.dot(th.head<2>() - prior->p0)) +
             jd * (prior->w_dir() * nn.dot(th.tail<2>() - prior->base_vel));
    }
    JtJ.diagonal() += Eigen::Vector4d::Constant(1e-9);
    const Eigen::Vector4d step = JtJ.ldlt().solve(Jtr);
    if (!step.allFinite()) break;
    // Halve the step until the cost does not grow (the switch makes it non-smooth).
    double lambda = 1;
    bool improved = false;
    for (int k = 0; k < 4; ++k, lambda *= 0.5) {
      const Eigen::Vector4d cand = th + lambda * step;
      const double c2 = cost_of(s, n, t0, cand, model, rolling, prior);
      if (c2 <= cost) {
        th = cand, cost = c2, improved = true;
        break;
      }
    }
    if (!improved || step.norm() < 1e-7) break;
  }
  f.p0 = th.head<2>();
  f.v0 = th.tail<2>();
  f.n = n;
  f.cost = cost;
  f.rms = std::sqrt(sum_sq(s, n, t0, f.p0, f.v0, model, rolling) / n);
  f.rolling = rolling;
  f.traj = make_ball(f.p0, f.v0, model, rolling);
  f.ok = th.allFinite() && std::isfinite(f.rms);
  return f;
}

KickPrior kicker_line(const KickPrior& tmpl, const KickerMouth& mouth, const Vec2& rest, const Vec2& robot_pos,
                      double robot_heading, const Vec2& robot_vel, const Vec2& kick_vel) {
  KickPrior k = tmpl;
  k.has_line = false;
  const Vec2 h(std::cos(robot_heading), std::sin(robot_heading));
  const Vec2 d = rest - robot_pos;
  const double x = d.dot(h), y = h.x() * d.y() - h.y() * d.x();
  if (!rest.allFinite() || !robot_pos.allFinite() || !std::isfinite(robot_heading) || x < mouth.x_min ||
      x > mouth.x_max || std::abs(y) > mouth.y_max)
    return k;
  k.has_line = true;
  k.p0 = rest;
  k.dir = h;
  k.base_vel = robot_vel.allFinite() ? robot_vel : Vec2::Zero();
  k.speed = kick_vel.allFinite() ? (kick_vel - k.base_vel).norm() : 0.0;
  return k;
}

FlatKickFit fit_flat_kick_best(const std::vector<KickSample>& s, double t0, const Vec2& p0, const Vec2& v0,
                               const BallParams& model, const FlatKickParams& p, const KickPrior* prior) {
  FlatKickFit a = fit_flat_kick(s, t0, p0, v0, model, p, false, prior);
  FlatKickFit b = fit_flat_kick(s, t0, p0, v0, model, p, true, prior);
  if (!b.ok) return a;
  if (!a.ok) return b;
  return b.cost < a.cost ? b : a;
}

}  // namespace sslkit::vision
