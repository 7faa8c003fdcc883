#include "vision/chip_estimator.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace sslkit::vision {
namespace {

struct Solve {
  bool ok = false;
  Eigen::Matrix<double, 5, 1> th;
  double rms = 0;
  double cost = 0;
  int n = 0;
};

// The samples a chip fit uses: before the fitted first touchdown, camera known.
// A sample before the kick time is the ball still resting at the kick point (tau
// clamped to 0, as in the flat fit): dropping it instead would make every later
// kick time cheaper by the dropped residual, and bias the fitted kick late.
bool in_first_hop(const KickSample& x, double t_end, const CameraPositions& cams) {
  return x.t <= t_end && cams.has(x.camera);
}

// One linear solve for a fixed kick time; then the true projection error.
Solve solve_at(const std::vector<KickSample>& s, int n, double t0, const CameraPositions& cams,
               const BallParams& model, double rest_h, double t_end, const KickPrior* prior) {
  Solve r;
  const double G = model.gravity;
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> b = Eigen::Matrix<double, 5, 1>::Zero();
  int used = 0;
  for (int i = 0; i < n; ++i) {
    if (!in_first_hop(s[i], t_end, cams)) continue;
    const double tau = std::max(0.0, s[i].t - t0);
    const Vec3& c = cams.pos(s[i].camera);
    const double ch = c.z() - rest_h;
    const Vec2 g = s[i].pos;
    const Vec2 gc = (g - c.head<2>()) / ch;
    Eigen::Matrix<double, 2, 5> J;
    J << 1, 0, tau, 0, tau * gc.x(), 0, 1, 0, tau, tau * gc.y();
    const Eigen::Vector2d y(g.x() + 0.5 * G * tau * tau * gc.x(), g.y() + 0.5 * G * tau * tau * gc.y());
    A += J.transpose() * J;
    b += J.transpose() * y;
    ++used;
  }
  if (used < 4) return r;
  if (prior) {
    // The prior rows are linear: w * n^T (p0 - p0_prior) and w * n^T (v_xy - base_vel).
    const Eigen::Vector2d nl = prior->normal();
    const double wl = prior->w_lateral() * prior->w_lateral(), wd = prior->w_dir() * prior->w_dir();
    A.block<2, 2>(0, 0) += wl * nl * nl.transpose();
    b.segment<2>(0) += wl * nl * nl.dot(prior->p0);
    A.block<2, 2>(2, 2) += wd * nl * nl.transpose();
    b.segment<2>(2) += wd * nl * nl.dot(prior->base_vel);
    // Elevation row: w * (vz - chip_tan * dir^T (v_xy - base_vel)).
    Eigen::Matrix<double, 5, 1> je = Eigen::Matrix<double, 5, 1>::Zero();
    je << 0, 0, -prior->chip_tan * prior->dir.x(), -prior->chip_tan * prior->dir.y(), 1;
    const double we = prior->w_vz() * prior->w_vz();
    A += we * je * je.transpose();
    b += we * je * (-prior->chip_tan * prior->dir.dot(prior->base_vel));
  }
  r.th = A.ldlt().solve(b);
  if (!r.th.allFinite()) return r;
  // True ground-projection residual of the fitted parabola.
  double ss = 0;
  for (int i = 0; i < n; ++i) {
    if (!in_first_hop(s[i], t_end, cams)) continue;
    const double tau = std::max(0.0, s[i].t - t0);
    const double z = r.th(4) * tau - 0.5 * G * tau * tau;
    const Vec3 ball(r.th(0) + r.th(2) * tau, r.th(1) + r.th(3) * tau, std::max(0.0, z));
    ss += (project_to_ground(ball, cams.pos(s[i].camera), rest_h) - s[i].pos).squaredNorm();
  }
  r.n = used;
  r.rms = std::sqrt(ss / used);
  if (prior)
    ss += prior->penalty(Vec2(r.th(0), r.th(1)), Vec2(r.th(2), r.th(3))) +
          prior->chip_penalty(Vec2(r.th(2), r.th(3)), r.th(4));
  r.cost = ss;
  r.ok = std::isfinite(r.cost);
  return r;
}

}  // namespace

ChipFit fit_chip(const std::vector<KickSample>& s, double t0_guess, const CameraPositions& cams,
                 const BallParams& model, const ChipFitParams& p, const KickPrior* prior) {
  if (prior && !prior->has_line) prior = nullptr;
  ChipFit f;
  const int n = std::min(static_cast<int>(s.size()), p.max_samples);
  if (n < 4) return f;
  double t_end = 1e300;
  Solve best;
  double best_t0 = t0_guess, best_t_end = t_end;
  // Two passes: the second drops samples after the fitted first touchdown.
  for (int pass = 0; pass < 2; ++pass) {
    Solve pass_best;
    double pass_t0 = t0_guess;
    const int steps = static_cast<int>(std::round(p.t0_search / std::max(p.t0_step, 1e-4)));
    for (int k = -steps; k <= steps; ++k) {
      const double t0 = t0_guess + k * p.t0_step;
      Solve r = solve_at(s, n, t0, cams, model, p.rest_height, t_end, prior);
      if (r.ok && (!pass_best.ok || r.cost < pass_best.cost)) pass_best = r, pass_t0 = t0;
    }
    if (!pass_best.ok) break;
    best = pass_best;
    best_t0 = pass_t0;
    best_t_end = t_end;
    const double vz = best.th(4);
    if (vz <= 0) break;
    const double t_land = best_t0 + 2 * vz / model.gravity;
    if (t_land >= s[n - 1].t) break;  // all samples are in the first hop already
    t_end = t_land;
  }
  if (!best.ok) return f;
  f.ok = true;
  f.t0 = best_t0;
  f.p0 = {best.th(0), best.th(1)};
  f.v0 = {best.th(2), best.th(3), best.th(4)};
  f.rms = best.rms;
  f.cost = best.cost;
  f.n = best.n;
  f.t_end = best_t_end;
  if (f.v0.z() > 0) f.traj = ChipBall(f.p0, f.v0, model);
  return f;
}

std::vector<KickSample> chip_fit_samples(const ChipFit& f, const std::vector<KickSample>& s,
                                         const CameraPositions& cams, const ChipFitParams& p) {
  std::vector<KickSample> out;
  const int n = std::min(static_cast<int>(s.size()), p.max_samples);
  for (int i = 0; i < n; ++i)  // the same test as solve_at's
    if (in_first_hop(s[i], f.t_end, cams)) out.push_back(s[i]);
  return out;
}

ChipTest test_chip(const std::vector<KickSample>& s, double t0, const Vec2& flat_p0, const Vec2& flat_v0,
                   const KickPrior& prior, double sigma, const CameraPositions& cams, const BallParams& model,
                   const ChipFitParams& cp, const FlatKickParams& fp, const ChipTestParams& tp, bool was_chip) {
  ChipTest r;
  KickPrior pr = prior;
  if (pr.has_line) {
    // The direction prior's scale: the kick speed relative to the kicker, from a
    // flat fit without the prior (the data fix it well in either model).
    const FlatKickFit f0 = fit_flat_kick(s, t0, flat_p0, flat_v0, model, fp, false);
    if (f0.ok) {
      pr.speed = (f0.v0 - pr.base_vel).norm();
      // Far off the line even for a chip's parallax: the line was wrong (another
      // robot hit the ball, a misread heading).
      if (std::abs(pr.deviation(f0.v0)) > tp.max_line_dev) pr.has_line = false;
    }
  }
  pr.sigma_meas = std::max(sigma, tp.sigma_floor);
  r.chip_fit = fit_chip(s, t0, cams, model, cp, &pr);
  const ChipFit& c = r.chip_fit;
  // The chip fit may have cut its samples at a fitted touchdown: with fewer than
  // min_samples left the test has too few degrees of freedom to mean anything.
  if (!c.ok || c.n < tp.min_samples) return r;
  const std::vector<KickSample> sub = chip_fit_samples(c, s, cams, cp);
  r.flat_fit = pr.has_line && tp.line_kicks_slide ? fit_flat_kick(sub, t0, flat_p0, flat_v0, model, fp, false, &pr)
                                                   : fit_flat_kick_best(sub, t0, flat_p0, flat_v0, model, fp, &pr);
  const FlatKickFit& f = r.flat_fit;
  if (!f.ok || f.n != c.n) return r;
  r.comparable = true;
  r.llr = (f.cost - c.cost) / (pr.sigma_meas * pr.sigma_meas);
  const double v_h = (c.v0.head<2>() - (pr.has_line ? pr.base_vel : Vec2::Zero())).norm();
  const double max_elevation = tp.max_elevation + (was_chip ? tp.keep_elevation_margin : 0.0);
  const bool plausible = c.apex() >= tp.min_apex && c.v0.z() <= tp.max_vz &&
                         c.v0.z() <= std::tan(max_elevation) * v_h && c.rms <= tp.max_rms_sigmas * pr.sigma_meas;
  // Once called a chip, it stays one unless the evidence falls well below the threshold
  // (a chip decided at one frame and dropped at the next is worse than either).
  r.chip = plausible && r.llr > (was_chip ? tp.keep_fraction * tp.threshold : tp.threshold);
  return r;
}

}  // namespace sslkit::vision
