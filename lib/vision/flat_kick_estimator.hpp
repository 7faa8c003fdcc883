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
#include <vector>

#include "model/ball_model.hpp"
#include "vision/kick_sample.hpp"

namespace sslkit::vision {

struct FlatKickFit {
  bool ok = false;
  double t0 = 0;             // kick time [s]
  Vec2 p0 = Vec2::Zero();    // kick position [m]
  Vec2 v0 = Vec2::Zero();    // initial velocity [m/s]
  double rms = 0;            // rms ground distance of the samples to the fit [m]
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
FlatKickFit fit_flat_kick(const std::vector<KickSample>& s, double t0, const Vec2& p0, const Vec2& v0,
                          const BallParams& model, const FlatKickParams& p = {}, bool rolling = false);
// Both variants (two-phase and rolling from the start); the one with the lower residual.
FlatKickFit fit_flat_kick_best(const std::vector<KickSample>& s, double t0, const Vec2& p0, const Vec2& v0,
                               const BallParams& model, const FlatKickParams& p = {});

}  // namespace sslkit::vision
