#pragma once
// Flat kick: fits the two-phase ball model (lib/model FlatBall: slide, then
// roll) to the detections since the kick by Gauss-Newton over the kick position
// and velocity, the kick time held at the back-tracked value. Dozens of samples
// beat any line fit on speed (VISION.md §2.3).
//
// A ball pushed off a robot (or a kicked ball that grazed the robot's body on
// its way out) may roll from the start, without the sliding phase; fitting only
// the two-phase model then leaves a growing residual that a chip model absorbs
// (a false chip). fit_flat_kick_best fits both and keeps the better.
#include <algorithm>
#include <cmath>
#include <vector>

#include "model/ball_model.hpp"
#include "vision/kick_sample.hpp"

namespace sslkit::vision {

// What is known about a kick besides the ball detections, as a Gaussian prior
// that the flat and the chip fits both get (so comparing them stays fair). A
// kicker drives the ball along its heading, plus its own velocity, from its
// dribbler: a flat ball then runs on that line, while a chip's ground
// projection leaves it sideways (parallax away from the camera). So the line
// is strong evidence in the first frames, when the curvature is still small.
struct KickPrior {
  bool has_line = false;          // the kicker's pose is known (else no prior at all)
  Vec2 p0 = Vec2::Zero();         // kick position (the resting ball at the kicker) [m]
  Vec2 dir = Vec2::UnitX();       // unit kicker heading: direction of (ball - kicker) velocity
  Vec2 base_vel = Vec2::Zero();   // the kicker's velocity, added to the kick [m/s]
  double speed = 0;               // kick speed relative to the kicker, rough [m/s]
  double sigma_lateral = 0.004;   // kick position across the line, std. dev. [m]
  // Direction of the relative velocity, std. dev. [rad]: the fused heading's error
  // (orientation RMSE 5.7-5.9 mrad at both noise levels, BENCHMARKS.md) combined
  // with a kicker misalignment of ~8 mrad. The simulator kicks exactly along the
  // heading; a real kicker's misalignment should be measured and set here.
  double sigma_dir = 0.01;
  // A chip kicker has a fixed chip angle: vz ~ chip_tan x the horizontal kick speed.
  // Only the chip fit uses it (a flat kick has vz = 0). 40 deg +- 0.3 covers 25-55 deg.
  double chip_tan = 0.84;         // tan(elevation) of a chip [1]
  double sigma_chip_tan = 0.3;    // ... std. dev. [1]
  double sigma_meas = 0.0015;     // measurement noise the prior is weighed against, std. dev. [m]
  // Weights of the two prior residuals in units of the measurement noise.
  double w_lateral() const { return sigma_meas / sigma_lateral; }
  double w_dir() const { return sigma_meas / (sigma_dir * std::max(speed, 0.5)); }
  double w_vz() const { return sigma_meas / (sigma_chip_tan * std::max(speed, 0.5)); }
  Vec2 normal() const { return Vec2(-dir.y(), dir.x()); }
  // Signed angle of a ball velocity, relative to the kicker, off the line [rad].
  double deviation(const Vec2& v) const {
    const Vec2 rel = v - base_vel;
    return std::atan2(dir.x() * rel.y() - dir.y() * rel.x(), dir.dot(rel));
  }
  // The prior's share of a fit cost [m^2] (0 without a line).
  double penalty(const Vec2& p0_fit, const Vec2& v_fit) const {
    if (!has_line) return 0;
    const Vec2 n = normal();
    const double a = w_lateral() * n.dot(p0_fit - p0), b = w_dir() * n.dot(v_fit - base_vel);
    return a * a + b * b;
  }
  // The chip's share on top: vz against chip_tan x the speed along the line.
  double chip_penalty(const Vec2& v_fit, double vz) const {
    if (!has_line) return 0;
    const double c = w_vz() * (vz - chip_tan * dir.dot(v_fit - base_vel));
    return c * c;
  }
};

// Geometry of the kicker's mouth: where a ball that is about to be kicked rests,
// in the kicker's frame (x forward from the robot centre) [m].
struct KickerMouth {
  double x_min = 0.05;  // ball centre at least this far ahead of the robot centre
  double x_max = 0.17;  // ... and at most this far (a kicker driving onto the ball: it was still ahead)
  double y_max = 0.05;  // ... and at most this far sideways
};

// The kicker's line for a kick, if the ball rested in its mouth just before
// (`rest`: the last detections before the kick). A ball hit by a robot's side or
// back leaves in any direction: no line then (has_line = false). `tmpl` gives the
// sigmas; `kick_vel`: the detector's rough ball velocity.
KickPrior kicker_line(const KickPrior& tmpl, const KickerMouth& mouth, const Vec2& rest, const Vec2& robot_pos,
                      double robot_heading, const Vec2& robot_vel, const Vec2& kick_vel);

struct FlatKickFit {
  bool ok = false;
  double t0 = 0;             // kick time [s]
  Vec2 p0 = Vec2::Zero();    // kick position [m]
  Vec2 v0 = Vec2::Zero();    // initial velocity [m/s]
  double rms = 0;            // rms ground distance of the samples to the fit [m]
  double cost = 0;           // sum of squared distances plus the prior's penalty [m^2]
  int n = 0;                 // samples used
  bool rolling = false;      // fitted without the sliding phase
  FlatBall traj;             // time 0 = t0
};

struct FlatKickParams {
  int iterations = 4;        // Gauss-Newton steps [1]
  int max_samples = 40;      // the newest samples beyond this are not needed for the fit [1]
};

// Samples must be in time order and after t0 - 0.02 s; p0/v0 are the first guess.
// `rolling`: the ball rolls from t0 on (no sliding phase).
// `prior` (optional) adds the kick line's penalty to the cost.
FlatKickFit fit_flat_kick(const std::vector<KickSample>& s, double t0, const Vec2& p0, const Vec2& v0,
                          const BallParams& model, const FlatKickParams& p = {}, bool rolling = false,
                          const KickPrior* prior = nullptr);
// Both variants (two-phase and rolling from the start); the one with the lower cost.
FlatKickFit fit_flat_kick_best(const std::vector<KickSample>& s, double t0, const Vec2& p0, const Vec2& v0,
                               const BallParams& model, const FlatKickParams& p = {},
                               const KickPrior* prior = nullptr);

}  // namespace sslkit::vision
