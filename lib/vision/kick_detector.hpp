#pragma once
// Early kick detection on the primary ball's raw detections, per camera (so two
// cameras' calibration offsets never look like a kick), as TIGERs' early
// detector does, but fed relative to the nearest robot so a ball carried by a
// dribbling robot is not "kicked".
//
// A *candidate* is a detection pair whose speed relative to a nearby robot
// exceeds fire_speed while moving away from it, starting within contact_dist
// of the robot; it becomes a kick when the next pair confirms it (validators:
// speed, direction consistency, distance to the kicker increasing, below the
// outlier speed). A strong candidate (> instant_speed) fires at once. The kick
// time and position are back-tracked along the post-kick line to the kicker's
// front (robot centre + front_offset along its heading). No kick fires unless the
// ball also left its own pre-kick motion over ground (min_deviation).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "geom/vec.hpp"
#include "vision/detection.hpp"
#include "vision/robot_fusion.hpp"

namespace sslkit::vision {

struct KickDetectorParams {
  double contact_dist = 0.16;    // ball centre to robot centre before a kick, at most [m]
  double fire_speed = 0.5;       // candidate: relative speed above this [m/s]
  double confirm_speed = 0.6;    // confirming pair: relative speed above this [m/s]
  double instant_speed = 2.5;    // a candidate this fast fires without confirmation [m/s]
  double max_speed = 10.0;       // implied speeds above this are outliers [m/s]
  double max_angle = 0.45;       // confirming pair within this of the candidate direction [rad]
  double min_radial = 0.6;       // fraction of the relative velocity pointing away from the robot [1]
  double max_gap = 0.1;          // detections further apart than this do not form a pair [s]
  double front_offset = 0.1;     // robot centre to ball centre at the kicker [m]
  double front_agree = 0.03;     // front-line kick point used if this close to the resting ball [m]
  double min_interval = 0.1;     // kicks closer than this in time are one kick [s]
  double min_travel = 0.02;      // over two pairs the ball left the robot by at least this [m]
  double two_pair_speed = 0.3;   // ... and the earlier pair moved away at least this fast [m/s]
  double max_backtrack = 0.05;   // the kick time is at most this before the first moving sample [s]
  // A kick changes the ball's motion over ground. Before any kick fires, the newest
  // detection must lie at least min_deviation off the ball's motion before the kick
  // (a line fit through this camera's detections up to the candidate's pre-kick
  // sample, at least pre_samples within pre_window; with less history this check
  // is skipped). It rejects a robot driving away from a resting ball and a ball
  // rolling past a robot: the ball moves relative to the robot, but not differently
  // over ground. At 3 mm noise the extrapolation 2-3 frames ahead errs ~5 mm per axis.
  double min_deviation = 0.02;   // [m], 0 = off
  int pre_samples = 3;           // [1]
  double pre_window = 0.08;      // [s]
};

struct KickEvent {
  double t_detect = 0;           // capture time of the detection that confirmed it [s]
  double t_kick = 0;             // back-tracked kick time [s]
  Vec2 pos = Vec2::Zero();       // back-tracked kick position [m]
  Vec2 vel = Vec2::Zero();       // initial velocity estimate [m/s]
  TeamColor team = TeamColor::kYellow;
  std::uint32_t robot_id = 0;
  std::uint32_t camera = 0;
};

struct KickDetectorStats {
  std::uint64_t candidates = 0;
  std::uint64_t kicks = 0;
  std::uint64_t rejected = 0;    // candidates a validator refused
  std::uint64_t no_deviation = 0;  // would-be kicks held back: the ball kept its motion over ground
};

class KickDetector {
 public:
  explicit KickDetector(const KickDetectorParams& p) : p_(p) {}
  // One raw detection of the primary ball; `robots` are the published robots at t.
  std::optional<KickEvent> observe(std::uint32_t camera, double t, const Vec2& pos,
                                   const std::vector<FusedRobot>& robots);
  // Forget the history (the primary ball changed).
  void reset();
  const KickDetectorStats& stats() const { return s_; }

 private:
  struct Sample {
    double t = 0;
    Vec2 pos = Vec2::Zero();
  };
  struct Candidate {
    bool active = false;
    TeamColor team = TeamColor::kYellow;
    std::uint32_t id = 0;
    Vec2 robot_pos = Vec2::Zero();  // kicker position at robot_t
    double robot_t = 0;
    Vec2 robot_vel = Vec2::Zero();
    double robot_heading = 0;
    bool has_heading = false;
    Sample before{}, after{};  // the candidate pair
  };
  struct Camera {
    std::uint32_t id = 0;
    std::array<Sample, 8> hist{};
    int n = 0;
    Candidate cand;
  };
  Camera& camera(std::uint32_t id);
  // Is `now` off the ball's motion up to `before` (see min_deviation)?
  bool deviates(const Camera& c, const Sample& before, const Sample& now);
  KickEvent make_event(const Camera& c, const Sample& prev, const Sample& now, std::uint32_t camera,
                       bool pair_has_kick) const;

  KickDetectorParams p_;
  std::vector<Camera> cams_;
  double last_kick_ = -1e300;
  KickDetectorStats s_;
};

}  // namespace sslkit::vision
