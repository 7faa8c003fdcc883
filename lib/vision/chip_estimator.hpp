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
  int n = 0;                  // samples used (of the first hop)
  double t_end = kInf;        // samples after this (the fitted first touchdown) were left out [s]
  ChipBall traj;              // time 0 = t0
  double apex() const { return v0.z() > 0 ? v0.z() * v0.z() / (2 * kGravity) : 0.0; }
};

// Samples whose camera has no known position are skipped.
ChipFit fit_chip(const std::vector<KickSample>& s, double t0_guess, const CameraPositions& cams,
                 const BallParams& model, const ChipFitParams& p = {});

// Exactly the samples a fit used (after its kick time, before its touchdown, camera
// known), so a competing model can be fitted to the same data for a fair comparison.
std::vector<KickSample> chip_fit_samples(const ChipFit& f, const std::vector<KickSample>& s,
                                         const CameraPositions& cams, const ChipFitParams& p = {});

}  // namespace sslkit::vision
