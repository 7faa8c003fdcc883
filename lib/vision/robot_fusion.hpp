#pragma once
// All robots: per-camera trackers (robot_tracker) merged by uncertainty at any
// requested time, as TIGERs does (VISION.md §1.2), plus the rules that make the
// published set trustworthy:
//  - a camera that starts seeing a robot starts from the fused state (hand-over
//    without a jump);
//  - a detection within ghost_radius of a *different* published robot is a ghost
//    (or a wrongly decoded id) and is ignored; several detections of one id in
//    one frame keep only the one nearest the track (duplicate ids);
//  - a robot is published after publish_updates accepted detections and dropped
//    after unpublish_after without any (hysteresis: no flicker).
#include <array>
#include <cstdint>
#include <vector>

#include "vision/detection.hpp"
#include "vision/robot_tracker.hpp"

namespace sslkit::vision {

struct RobotFusionParams {
  RobotTrackerParams tracker;
  double robot_radius = 0.09;        // [m]
  double ghost_radius_factor = 1.5;  // ghost/duplicate suppression radius, in robot radii [1]
  double handover_radius = 0.2;      // a new camera tracker starts from the fused state within this [m]
  // A camera tracker whose last update is this much older than the newest of the robot's
  // trackers is left out of the merge: that camera lost the robot (it left its view), and
  // its extrapolation would carry an old velocity past a collision or a sharp turn
  // (0.035 s: a tracker that missed two frames at 75 Hz still counts) [s].
  double merge_stale = 0.035;
  double tracker_timeout = 0.25;     // a camera tracker not updated for this long restarts at its next detection [s]
  double tracker_lifetime = 1.0;     // ... and is deleted after this [s]
  double merge_outlier = 0.15;       // trackers this far from the best one are left out of the merge [m]
  double max_extrapolation = 0.15;   // an unseen robot is extrapolated at most this far in time [s]
  int publish_updates = 3;           // accepted detections before a robot is published [1]
  double publish_gap = 0.2;          // ... counted only while no gap exceeds this [s]
  double unpublish_after = 0.5;      // a robot unseen this long is dropped [s]
  double visibility_horizon = 0.1;   // visibility falls from 1 to 0 over this time unseen [s]
};

struct FusedRobot {
  TeamColor team = TeamColor::kYellow;
  std::uint32_t id = 0;
  RobotEstimate state;   // orientation wrapped to (-pi, pi]
  double visibility = 0; // 0..1
  double last_seen = 0;  // time of the newest accepted detection [s]
  bool published = false;
};

struct RobotFusionStats {
  std::uint64_t detections = 0;
  std::uint64_t accepted = 0;
  std::uint64_t rejected_position = 0;
  std::uint64_t rejected_orientation = 0;  // includes 90-degree pattern misreads
  std::uint64_t resets = 0;
  std::uint64_t ghosts = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t stale = 0;
  std::uint64_t handovers = 0;
};

class RobotFusion {
 public:
  static constexpr std::uint32_t kSlots = 2 * (kMaxRobotId + 1);
  explicit RobotFusion(const RobotFusionParams& p) : p_(p) {}
  RobotFusion(const RobotFusion&) = delete;
  RobotFusion& operator=(const RobotFusion&) = delete;

  void process(const CameraFrame& f);
  // Fused robots at time t (published and unpublished candidates); also advances
  // the publish state, so call it with non-decreasing t at the output ticks.
  const std::vector<FusedRobot>& fuse(double t);
  // Published robots at time t without changing any state (for ball logic).
  void published_at(double t, std::vector<FusedRobot>* out) const;
  const RobotFusionStats& stats() const { return s_; }
  const RobotFusionParams& params() const { return p_; }

 private:
  struct CamTracker {
    std::uint32_t camera;
    RobotTracker tracker;
  };
  struct Entry {
    std::vector<CamTracker> cams;
    double last_seen = -1e300;
    double first_seen = 0;
    int streak = 0;          // accepted detections without a long gap
    bool published = false;
    bool active = false;
  };
  static std::uint32_t slot(TeamColor team, std::uint32_t id) {
    return (team == TeamColor::kBlue ? kMaxRobotId + 1 : 0) + id;
  }
  bool merge(const Entry& e, double t, RobotEstimate* out) const;
  void apply(std::uint32_t slot, std::uint32_t camera, double t, const RobotDetection& d);
  void note_accept(Entry& e, double t);

  const RobotFusionParams& p_;
  std::array<Entry, kSlots> e_{};
  std::vector<FusedRobot> out_;
  std::vector<std::uint32_t> scratch_;
  std::vector<FusedRobot> pub_;
  RobotFusionStats s_;
};

}  // namespace sslkit::vision
