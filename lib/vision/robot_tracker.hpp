#pragma once
// One robot as seen by one camera: two-mode IMM filters (imm_axis.hpp: steady
// constant velocity / constant acceleration with jerk noise) for x, y and the
// orientation (unwrapped, so it is continuous over many turns), with gates on
// the implied speed and turn rate. The turn-rate gate (30 rad/s x dt, about
// 0.4 rad at 75 Hz) rejects SSL-Vision's 90-degree pattern misreads.
#include <cstdint>
#include <optional>

#include "geom/vec.hpp"
#include "vision/cv_filter.hpp"
#include "vision/imm_axis.hpp"

namespace sslkit::vision {

struct RobotTrackerParams {
  double sigma_pos = 0.0015;     // measurement noise, standard deviation [m]
  double sigma_orient = 0.01;    // measurement noise, standard deviation [rad]
  // Position and orientation filters (imm_axis.hpp), tuned on ssl-evaluate generate
  // (5 scenarios x 60 s, seeds 1 and 2, sigma 1.5 and 3 mm, 10 mrad; bench-vision.md).
  // Low jerk noise in the manoeuvre mode fits the simulator's robots, which accelerate
  // with piecewise-constant limits (3 m/s^2 up, 6 down, 50 rad/s^2) and settle
  // exponentially; mode switches are rare (a few per second at most).
  ImmAxisParams pos_imm{.sigma_steady = 0.3, .sigma_jerk = 10.0, .switch_rate = 0.5, .init_p_maneuver = 0.2};
  ImmAxisParams orient_imm{.sigma_steady = 0.3, .sigma_jerk = 150.0, .switch_rate = 0.3, .init_p_maneuver = 0.2};
  double init_sigma_vel = 1.0;   // initial velocity uncertainty [m/s]
  double init_sigma_omega = 5.0; // initial angular-velocity uncertainty [rad/s]
  double gate_speed = 6.0;       // max implied speed between prediction and detection [m/s]
  double gate_turn_rate = 30.0;  // max implied turn rate [rad/s]
  double gate_min_pos = 0.02;    // position gate never smaller than this [m] (noise, tiny dt)
  double gate_min_orient = 0.15; // orientation gate never smaller than this [rad]
  // Velocity steps (robot-robot contacts: the simulator's and the real ones change the
  // velocity within a frame): a detection whose squared innovation exceeds jump_chi2
  // times its predicted variance (2 dof; 40 is ~6.3 sigma, never reached by noise)
  // opens the velocity by jump_sigma_vel before the update (ImmAxis::open_velocity).
  // 0 disables.
  double jump_chi2 = 40.0;        // [1]
  double jump_sigma_vel = 2.0;    // [m/s]
  int reset_after_rejects = 4;   // consecutive position rejects before re-initialising [1]
  double reset_min_gap = 0.08;   // ... and at least this long since the last accepted one [s]
};

// A robot state with uncertainty, at time t.
struct RobotEstimate {
  double t = 0;                    // [s]
  Vec2 pos = Vec2::Zero();         // [m]
  Vec2 vel = Vec2::Zero();         // [m/s]
  double orientation = 0;          // [rad], unwrapped (continuous)
  double omega = 0;                // [rad/s]
  double pos_var = 1;              // mean position variance per axis [m^2]
  double orient_var = 1;           // [rad^2]
  bool has_orientation = false;
};

enum class RobotUpdate { kAccepted, kRejectedPosition, kRejectedOrientation, kReset, kStale };

class RobotTracker {
 public:
  RobotTracker() = default;
  // From a first detection.
  RobotTracker(const RobotTrackerParams& p, double t, const Vec2& pos, std::optional<double> orientation);
  // From an already fused robot (a camera hand-over): continues its motion.
  RobotTracker(const RobotTrackerParams& p, const RobotEstimate& fused);

  RobotUpdate update(double t, const Vec2& pos, std::optional<double> orientation);
  // Prediction to t without changing the tracker.
  RobotEstimate predict(double t) const;

  double last_update() const { return t_; }
  std::uint32_t updates() const { return updates_; }
  bool finite() const { return x_.finite() && y_.finite() && th_.finite(); }

 private:
  const RobotTrackerParams* p_ = nullptr;
  ImmAxis x_, y_, th_;
  double t_ = 0;
  double t_accept_ = 0;
  bool has_orient_ = false;
  std::uint32_t updates_ = 0;
  int rejects_ = 0;
};

}  // namespace sslkit::vision
