#pragma once
// The ball: per-camera hypotheses (ball_tracker) -> one primary ball, plus the
// kick logic around it (kick_detector, flat_kick_estimator, chip_estimator) and
// ball-robot contact:
//  - primary choice: per camera, the hypothesis nearest the expected ball (for
//    a ball in flight, its projection along *that camera's* ray) within a radius
//    growing with the time unseen; a new primary needs a mature hypothesis;
//  - after a kick the ball follows the fitted model; a chip is declared when the
//    camera-ray parabola fit explains the detections much better than the flat
//    model and its apex is high enough;
//  - a ball that vanishes next to a robot (dribbler, camera shadow) is kept
//    attached to that robot for up to hidden_timeout (ER-Force keeps 10 s).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "model/ball_model.hpp"
#include "vision/ball_tracker.hpp"
#include "vision/camera_geometry.hpp"
#include "vision/chip_estimator.hpp"
#include "vision/flat_kick_estimator.hpp"
#include "vision/kick_detector.hpp"
#include "vision/robot_fusion.hpp"

namespace sslkit::vision {

struct BallFusionParams {
  BallTrackerParams tracker;
  KickDetectorParams kick;
  FlatKickParams flat;
  ChipFitParams chip;
  double search_radius = 0.3;      // primary search radius right after a sighting [m]
  double search_speed = 15.0;      // ... growing at this speed while unseen [m/s]
  double search_max = 2.0;         // ... up to this [m]
  double merge_window = 0.05;      // camera hypotheses older than the newest by this are left out [s]
  double switch_after = 0.15;      // primary unseen this long: an established ball elsewhere replaces it [s]
  int switch_updates = 10;         // ... if it has at least this many detections [1]
  int replay_samples = 16;         // a new primary's newest detections (its own hypothesis') replayed into the
                                   // kick detector, so a kick just before the switch is still seen [1]
  int kick_min_history = 2;        // a kick needs this many detections of the ball before its kick time since
                                   // the detector's history began: with one the velocity before is unknown,
                                   // a ball first seen already moving is no kick [1]
  int kick_short_history = 4;      // ... and with fewer than this many before it, it must be at least
  double kick_short_min_speed = 1.0;  // this fast: two or three detections of a resting ball cannot tell a
                                      // slow launch from noise [1], [m/s]
  double lost_after = 1.0;         // no ball published after this unseen (unless hidden at a robot) [s]
  double occlusion_delay = 0.05;   // unseen this long next to a robot: attached to it [s]
  double contact_margin = 0.04;    // ball-to-hull gap still counted as contact [m]
  double hidden_timeout = 10.0;    // an attached ball is kept this long [s]
  double robot_radius = 0.09;      // [m]
  double ball_radius = 0.0215;     // [m]
  ChipTestParams chip_test;        // chip vs flat (chip_estimator.hpp)
  KickPrior kick_prior;            // its sigmas; the kicker's line is filled in per kick
  KickerMouth kicker_mouth;        // where the ball rests before a kick along the kicker's line
  int kick_settle_samples = 12;    // ... checked only after this many samples or once chip/flat is final [1]
  double kick_max_rms = 0.08;      // a kick fit worse than this ends the kick (touched, redirected) [m]
  double hop_max_dev = 0.025;      // after a chip's first touchdown, detections this far off the hop model
                                   // twice in a row: the trackers carry the ball instead of the model [m]
  double kick_max_age = 4.0;       // a kick is followed at most this long [s]
  double kick_time_adjust = 0.02;  // the fit may move the detector's kick time by this much [s]
  // How far a detection may be from the primary hypothesis' prediction (ghosts,
  // blobs at a dribbler in a frame that missed the ball must not bend it):
  double max_launch_speed = 6.5;   // fastest ball a robot can give (rules cap, 3-D; a robot at full speed
                                   // pushing the ball stays below it); seen by a camera at horizontal distance d
                                   // and height h a chip's ground projection moves up to sqrt(1 + (d/h)^2) faster [m/s]
  double free_dv_margin = 1.5;     // velocity change of a ball no robot can reach beyond a wall bounce (2 x speed):
                                   // velocity estimate error, spin, friction model [m/s]
  int max_balls = 4;               // balls published at most (primary first) [1]
  double duplicate_dist = 0.15;    // two hypotheses closer than this are one ball [m]
};

struct FusedBall {
  Vec3 pos = Vec3::Zero();   // [m], z = height of the centre above a resting ball's centre
  Vec3 vel = Vec3::Zero();   // [m/s]
  double visibility = 0;     // 0..1
  double last_seen = 0;      // [s]
  bool airborne = false;
  bool attached = false;     // hidden at / carried by a robot
  TeamColor robot_team = TeamColor::kYellow;
  std::uint32_t robot_id = 0;
};

struct KickInfo {
  KickEvent event;           // detection (kicker, back-tracked time and position)
  bool chip = false;
  double t_start = 0;        // fitted kick time [s]
  Vec2 pos = Vec2::Zero();   // fitted kick position [m]
  Vec3 vel = Vec3::Zero();   // fitted initial velocity [m/s]
  double t_stop = 0;         // predicted stop time [s]
  Vec2 stop_pos = Vec2::Zero();
  double rms = 0;            // fit quality [m]
  int samples = 0;
  BallTrajectory trajectory; // time 0 = t_start
};

struct BallOutput {
  std::vector<FusedBall> balls;  // primary first
  std::optional<KickInfo> kick;
};

struct BallFusionStats {
  std::uint64_t primary_changes = 0;
  std::uint64_t kicks = 0;
  std::uint64_t chips = 0;
  std::uint64_t kicks_ended_by_fit = 0;
  std::uint64_t attached = 0;
  std::uint64_t kicks_without_history = 0;  // detector kicks left out (kick_min_history)
  std::uint64_t replayed = 0;               // detections replayed into the detector for a new primary
};

class BallFusion {
 public:
  BallFusion(const BallFusionParams& p, const BallParams& model, const CameraPositions& cams);
  BallFusion(const BallFusion&) = delete;
  BallFusion& operator=(const BallFusion&) = delete;

  // `robots`: published robots predicted to f.t.
  void process(const CameraFrame& f, const std::vector<FusedRobot>& robots);
  // The ball state at t; `robots` predicted to t (for a hidden ball).
  void state(double t, const std::vector<FusedRobot>& robots, BallOutput* out);

  const BallFusionStats& stats() const { return s_; }
  const KickDetectorStats& kick_stats() const { return detector_.stats(); }
  BallTrackerStats tracker_stats() const;
  // Fires once per detected kick (the first frame it is known), for latency metrics.
  bool has_kick() const { return kick_.has_value(); }

 private:
  struct Kick {
    KickInfo info;
    std::vector<KickSample> samples;
    FlatKickFit flat;
    ChipFit chip;
    KickPrior prior;    // the kicker's line at the kick
    bool chip_final = false;
    int off_count = 0;  // consecutive detections far from the fit
    int hop_off = 0;    // consecutive detections off the hop model after the first touchdown
    bool hops_trusted = true;  // false: the later hops are not as modelled; the trackers carry the ball
    double t0 = 0;      // current kick-time estimate [s]
  };
  CameraBallTracker& camera(std::uint32_t id);
  std::optional<Vec2> expected(double t, std::uint32_t camera) const;
  bool merged(double t, Vec2* pos, Vec2* vel, double* newest) const;
  void on_primary(std::uint32_t camera, double t, const Vec2& raw, const std::vector<FusedRobot>& robots);
  void start_kick(const KickEvent& e, const std::vector<FusedRobot>& robots);
  void refit_kick();
  void end_kick();
  Vec2 decel_for(std::uint64_t uid, const Vec2& vel, double dt) const;
  double max_dv_for(std::uint32_t camera, std::uint64_t puid, const BallHypothesis& h, double dt,
                    const std::vector<FusedRobot>& robots) const;

  const BallFusionParams& p_;
  const BallParams& model_;
  const CameraPositions& cams_;
  std::vector<std::unique_ptr<CameraBallTracker>> trackers_;
  std::vector<BallAssociation> assoc_;
  // The newest detections of every hypothesis (by uid), oldest first: replayed into
  // the kick detector when that hypothesis becomes the primary.
  struct Trail {
    std::uint64_t uid = 0;
    std::uint32_t camera = 0;
    std::vector<KickSample> s;
  };
  std::vector<Trail> trails_;
  void update_trails(const CameraBallTracker& tr, std::uint32_t camera);
  std::uint64_t next_uid_ = 1;
  // Primary ball: the hypothesis uid it follows on each camera (0 = none).
  std::vector<std::pair<std::uint32_t, std::uint64_t>> primary_uid_;
  bool has_primary_ = false;
  double primary_seen_ = -1e300;   // newest raw detection [s]
  Vec2 primary_raw_ = Vec2::Zero();
  Vec2 primary_vel_ = Vec2::Zero();
  // Contact: ball attached to a robot while hidden.
  bool attached_ = false;
  TeamColor att_team_ = TeamColor::kYellow;
  std::uint32_t att_id_ = 0;
  Vec2 att_offset_ = Vec2::Zero();  // in the robot frame [m]
  // The newest raw primary detections: the resting ball before a kick and the
  // kicked ball's first detections, which come before the detector confirms it.
  std::array<KickSample, 8> recent_{};
  std::size_t recent_n_ = 0;
  KickDetector detector_;
  void reset_detector();
  // Times of the first max(kick_min_history, kick_short_history) detections fed to the detector since its reset.
  std::vector<double> fed_t_;
  std::optional<Kick> kick_;
  BallFusionStats s_;
};

}  // namespace sslkit::vision
