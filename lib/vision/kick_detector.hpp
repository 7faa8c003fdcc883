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
// front (robot centre + front_offset along its heading).
//
// Second cue ("contact"), for balls a robot's body launches (a robot driving
// into the ball with its hull or front corner, a soft kick from a fast robot):
// there the ball leaves only a little faster than the robot and the pair rules'
// directions relative to the robot are too noisy. The ball was within
// contact_dist of a robot (any side), and then its distance to that robot grows
// on every one of the next release_samples detections, at a mean rate above
// release_speed, along the contact normal (robot centre to ball) within
// release_max_angle, with the ball moving over ground faster than
// release_min_ball_speed and faster along the normal than before the contact by
// release_min_gain (a launch, not a release); not within release_quiet after a kick (the ball still
// leaving its kicker is that kick), and only if the ball left its own motion
// (min_deviation).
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
  // detection must lie at least min_deviation off the ball's pre-kick motion (a line
  // fit through this camera's detections up to the last one before the kick, at
  // least pre_samples within pre_window; a resting ball: its position). This rejects
  // a robot driving off a resting ball and a ball rolling past a robot, where the
  // ball moves relative to the robot but not differently over ground. At 3 mm noise
  // the extrapolation error 2-3 frames ahead is ~5 mm per axis.
  double min_deviation = 0.02;   // [m]
  int pre_samples = 3;           // [1]
  double pre_window = 0.08;      // [s]
  // If this camera saw the ball too little within pre_window (a robot driving up to
  // it hid it for a few frames), the deviation check fits this camera's detections
  // within this longer window, else all cameras' (this one lost the ball for longer
  // than max_gap): without it, a robot passing a resting ball it had hidden looked
  // like a kick (most false kicks of the simulator runs).
  double pre_window_hidden = 0.2;  // [s]
  // Contact cue (see above). Noise at 3 mm over 3 frames gives ~0.12 m/s of
  // spurious relative speed; release_speed is ~2.5 sigma of that.
  bool release = true;                // enable the contact cue
  int release_samples = 3;            // detections after the contact, each further away [1]
  double release_speed = 0.3;         // mean growth of the ball-robot distance [m/s]
  double release_settle = 0.006;      // growth below this still counts as at the robot [m]
  double release_step_tol = 0.002;    // a step may shrink the distance by at most this (noise) [m]
  double release_min_ball_speed = 0.8;  // ball speed over ground since the contact sample [m/s]
  double release_max_angle = 0.5;     // displacement relative to the robot vs the contact normal [rad]
  double release_window = 0.12;       // the separation must be seen within this after contact [s]
  double release_quiet = 0.15;        // no contact cue for a contact this soon after a kick [s]
  double release_min_gain = 0.4;      // ball speed along the normal gained over ground vs before contact [m/s]
  // Launch cue: the ball's motion over ground changed abruptly next to a robot. The
  // last two detections both lie off the pre-contact track (line fit of this camera's
  // detections up to the one before them, >= pre_samples within pre_window), the newer
  // by launch_dev, the older by launch_dev_first (at 3 mm noise the track extrapolates
  // to ~5 mm; if this camera saw too little before, the track comes from all cameras'
  // detections and the older must be launch_dev_handover off), the ball was within contact_dist of a robot at the contact sample, the
  // velocity gained over ground (>= launch_min_gain) points away from that robot
  // (within launch_max_angle of the contact normal) and agrees with where the two
  // detections left the track. The kick time and point are back-tracked to where the
  // new line meets the pre-contact track. A robot's acceleration or turn moves a
  // carried ball by millimetres in two frames; only a launch moves it by centimetres.
  bool launch = true;                 // enable the launch cue
  double launch_dev = 0.03;           // newest detection off the pre-contact track [m]
  double launch_dev_first = 0.01;     // the one before it [m]
  double launch_dev_handover = 0.02;  // ... when the track is from other cameras (calibration offsets) [m]
  double launch_min_gain = 0.8;       // velocity change over ground [m/s]
  double launch_max_angle = 0.7;      // velocity change vs the contact normal [rad]
  double launch_agree = 0.5;          // velocity change vs each detection's offset from the track [rad]
  // The launch cue's robot is looked for where it was at the back-tracked kick time
  // too (not only at the last detection on the track): a robot driving up to the ball
  // hides it from the camera for several frames and touches it only at the end.
  bool launch_robot_at_kick = true;
  // A slow launch (1-1.3 m/s: a hull grazing the ball) is only ~2.5 cm off the track
  // at the second detection after the contact, below launch_dev. The cue therefore
  // also tries contacts up to launch_max_after detections back: the detections since
  // the contact must lie on one straight line (least-squares fit, each within
  // launch_line_tol of it, which also rejects a single wild detection); its velocity
  // is the new one, and the last two must be off the track as above.
  int launch_max_after = 4;          // detections after the contact considered, at most [1]
  double launch_line_tol = 0.012;    // each of them off the fitted post-contact line, at most [m]
  // A robot hiding the ball at the contact (it drives into the ball from the camera's
  // side) hides it for longer than max_gap: the camera's history restarts and the
  // track comes from all cameras' detections before the gap. Then at least three
  // detections after it must fit the line (the back-track across the gap needs a good
  // velocity). The robot is looked for at the back-tracked kick time.
  double launch_max_hidden = 0.25;   // longest gap between the track and the first detection after it [s]
  // The robots are known now; their positions at the contact are extrapolated back at
  // constant velocity, which across a long gap misses a robot that accelerated: the
  // search radius grows by 0.5 * launch_robot_acc * dt^2 (dt = now - contact time).
  double launch_robot_acc = 3.0;     // [m/s^2]
  // After such a gap the pair rules can fire on the first pairs after it, with a kick
  // time back-tracked only to the first detection; the launch cue, which back-tracks
  // across the gap, is asked first while this camera's history is that short.
  bool launch_first_after_gap = true;
  // An instant candidate (one pair faster than instant_speed) is taken to span the
  // kick: its time is the pair's midpoint. But if the older detection of the pair
  // already lies off the ball's pre-kick track (over ground, this camera's line fit up
  // to the detection before it) by pair_moved_min along the kick, the kick came before
  // it (a frame missed, or a moving kicker's ball barely faster than the kicker in the
  // earlier pair): the time and point are back-tracked to where the pair's line meets
  // that track, between the two detections before the newest. A chip's first pair
  // often fires this way 10-20 ms late, and the chip fit then lost the first in-flight
  // detection and took it for the resting ball.
  double pair_moved_min = 0.012;     // [m]
  // A kick back-tracked to before the previous kick's detection, or detected within
  // min_interval of it, is that kick seen again (after a long back-track min_interval
  // from the kick time can end while the ball is still leaving its kicker).
  bool same_kick_check = true;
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
  std::uint64_t releases = 0;    // kicks found by the contact cue (included in kicks)
  std::uint64_t launches = 0;    // kicks found by the launch cue (included in kicks)
  std::uint64_t no_deviation = 0;  // would-be kicks refused: the ball kept its motion over ground
  std::uint64_t same_kick = 0;     // would-be kicks refused: back-tracked to before the last kick's detection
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
  static constexpr int kMaxAfter = 8;  // launch_max_after is clamped to this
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
  // Contact cue state: the ball's last detection at a robot.
  struct Contact {
    bool active = false;
    Candidate k;          // the robot at the contact sample (k.before = that sample)
    double d0 = 0;        // ball-robot distance at contact [m]
    double d_last = 0;    // ... at the newest detection [m]
    int n_after = 0;      // detections since, each further away
  };
  struct Camera {
    std::uint32_t id = 0;
    std::array<Sample, 16> hist{};  // release_window + pre_window at 75 Hz
    int n = 0;
    bool after_gap = false;  // the history is younger than launch_max_after detections
    Candidate cand;
    Contact contact;
  };
  Camera& camera(std::uint32_t id);
  KickEvent make_event(const Candidate& k, const Sample& prev, const Sample& now, std::uint32_t camera,
                       bool pair_has_kick) const;
  // See pair_moved_min: `e` from make_event with the pair (hist[n - 1], now) spanning the kick.
  void backtrack_before_pair(const Camera& c, const Sample& now, KickEvent* e) const;
  // The newest detection `now` is off the ball's motion before `before` (see min_deviation).
  bool deviates(const Camera& c, const Sample& before, const Sample& now);
  // Line fit of this camera's detections up to `before` (position at before.t, velocity).
  bool pre_fit(const Camera& c, const Sample& before, Vec2* p0, Vec2* v, double window = -1) const {
    return pre_fit(c.hist.data(), c.n, before, p0, v, window);
  }
  // window < 0: pre_window.
  bool pre_fit(const Sample* hist, int n, const Sample& before, Vec2* p0, Vec2* v, double window = -1) const;
  std::optional<KickEvent> observe_release(Camera& c, const Sample& now, const std::vector<FusedRobot>& robots);
  std::optional<KickEvent> observe_launch(Camera& c, const Sample& now, const std::vector<FusedRobot>& robots);
  // The launch cue for a contact just before the k-th newest detection (now = 1st).
  std::optional<KickEvent> try_launch(Camera& c, const Sample& now, const std::vector<FusedRobot>& robots, int k);

  KickDetectorParams p_;
  std::vector<Camera> cams_;
  // Every camera's detections in arrival order: the launch cue's pre-contact track
  // when the camera that sees the launch saw too little before it (hand-over).
  std::array<Sample, 16> all_{};
  int all_n_ = 0;
  double last_kick_ = -1e300;    // back-tracked time of the last kick [s]
  double last_detect_ = -1e300;  // ... and the detection that found it [s]
  KickDetectorStats s_;
};

}  // namespace sslkit::vision
