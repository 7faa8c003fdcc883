#pragma once
// Chip kick: fits a 3-D parabola to the ground projections of the ball, each
// sample projected along the ray of the camera that saw it (camera positions
// from the geometry calibration). For a known kick time the model
//   cam_h * (p0 + v_xy*tau) + z(tau) * (g - c_xy) = cam_h * g,  z = vz*tau - G*tau^2/2
// is *linear* in (p0, v_xy, vz), so each kick time costs one 5x5 solve; a 1-D
// search over the kick-time offset picks the best (TIGERs' idea, our algebra).
// Only samples of the first hop are used; lib/model's ChipBall continues the
// trajectory through the hops.
#include <vector>

#include "model/ball_model.hpp"
#include "vision/camera_geometry.hpp"
#include "vision/flat_kick_estimator.hpp"
#include "vision/kick_sample.hpp"

namespace sslkit::vision {

struct ChipFitParams {
  double t0_search = 0.012;    // kick-time search half-width around the guess [s]
  double t0_step = 0.002;      // search step [s]
  double rest_height = 0.0215; // height of a resting ball's centre (the projection plane) [m]
  int max_samples = 40;        // [1]
};

struct ChipFit {
  bool ok = false;
  double t0 = 0;              // kick time [s]
  Vec2 p0 = Vec2::Zero();     // kick position [m]
  Vec3 v0 = Vec3::Zero();     // initial velocity [m/s] (z up)
  double rms = 0;             // rms ground-projection error [m]
  double cost = 0;            // sum of squared projection errors plus the prior's penalty [m^2]
  int n = 0;                  // samples used (of the first hop)
  double t_end = kInf;        // samples after this (the fitted first touchdown) were left out [s]
  ChipBall traj;              // time 0 = t0
  double apex() const { return v0.z() > 0 ? v0.z() * v0.z() / (2 * kGravity) : 0.0; }
};

// Samples whose camera has no known position are skipped. `prior` (optional): the
// kick line's penalty is part of the cost (and of the linear solve).
ChipFit fit_chip(const std::vector<KickSample>& s, double t0_guess, const CameraPositions& cams,
                 const BallParams& model, const ChipFitParams& p = {}, const KickPrior* prior = nullptr);

// Exactly the samples a fit used (before its fitted touchdown, camera
// known), so a competing model can be fitted to the same data for a fair comparison.
std::vector<KickSample> chip_fit_samples(const ChipFit& f, const std::vector<KickSample>& s,
                                         const CameraPositions& cams, const ChipFitParams& p = {});

// Chip or flat? A likelihood-ratio test of the camera-ray chip model against the
// flat model (two-phase or rolling, the better), both fitted to the same samples
// with the same kick prior. With Gaussian noise of known sigma, the statistic
//   llr = (cost_flat - cost_chip) / sigma^2
// is -2 log of the likelihood ratio; for a flat ball it is ~chi^2 with one degree
// of freedom (the height), so a fixed threshold is a fixed false-chip rate.
struct ChipTestParams {
  int min_samples = 5;          // chip-fit samples before the test is made [1]
  double min_apex = 0.1;        // a chip fit lower than this is a flat kick [m]
  // A chip fit must explain the data down to the noise: rms <= this x sigma. If
  // it does not (wrong detections in the kick, a touch), neither model holds and
  // their likelihood ratio means nothing.
  double max_rms_sigmas = 3.0;  // [1]
  double max_vz = 7.0;          // faster upwards than any kicker: no chip [m/s]
  double max_elevation = 1.05;  // steeper than a chip kicker (60 deg, TIGERs' limit): no chip [rad]
  // llr above which it is a chip [1]. For a flat ball one test exceeds 10 with
  // p = 0.0016 (chi^2, 1 dof); tested at every detection, the highest flat llr
  // seen on the tuning logs (388 flat kicks, 1.5 and 3 mm) was 6.2.
  double threshold = 10;
  double sigma_floor = 0.001;   // the noise sigma used is at least this [m]
  // A ball kicked from the kicker's mouth is hit at its centre height and slides
  // first: with a kicker's line the flat model is the two-phase one only (the
  // rolling-from-start variant could mimic a chip's rising apparent speed).
  bool line_kicks_slide = true;
  // The ball leaves the kicker's line by more than this (even a chip's parallax
  // does not): the line is wrong and not used [rad].
  double max_line_dev = 0.7;
  double keep_fraction = 0.5;   // a chip stays one while llr > this x threshold [1]
  // ... and while its elevation is below max_elevation + this: seen by one camera,
  // height and speed along its ray trade, and the fitted elevation of a steep chip
  // wobbles across the limit from one detection to the next [rad].
  double keep_elevation_margin = 0.15;
};

struct ChipTest {
  bool comparable = false;      // both fits made, on the same samples, enough of them
  bool chip = false;
  double llr = 0;               // see above [1]
  ChipFit chip_fit;
  FlatKickFit flat_fit;         // on the chip fit's samples
};

// `flat_p0`/`flat_v0`: the flat fit's start (the current flat kick estimate);
// `sigma`: the ball's measurement noise (std. dev.) [m]; `was_chip`: the last
// test said chip (hysteresis).
ChipTest test_chip(const std::vector<KickSample>& s, double t0, const Vec2& flat_p0, const Vec2& flat_v0,
                   const KickPrior& prior, double sigma, const CameraPositions& cams, const BallParams& model,
                   const ChipFitParams& cp, const FlatKickParams& fp, const ChipTestParams& tp,
                   bool was_chip = false);

}  // namespace sslkit::vision
