#pragma once
// Scoring a fusion output against the simulator's truth (`ssl-evaluate vision`):
// errors against truth interpolated at each output time, sliced by regime
// (VISION.md §4.2), and event metrics (kick detection delay and recall,
// chip-vs-flat classification), ID swaps and non-finite values.
//
// Inputs are streams of envelopes: the output holds `world` (or `tracked`)
// payloads, the truth `truth` payloads (lib/sim). Camera seams need the
// camera positions (from a vision log's geometry); without them that regime is
// left out.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geom/vec.hpp"
#include "vision/camera_geometry.hpp"

namespace sslkit {
class Envelope;
class WorldState;
}  // namespace sslkit

namespace sslkit::vision {

struct ScoreOptions {
  double camera_rate = 75;        // camera frame rate for delays in frames [Hz]
  double min_kick_speed = 1.0;    // kicks slower than this do not count for recall [m/s]
  // A kick whose scenario ends (truth stops or the ball is placed) within 0.5 s with fewer than
  // this many raw ball detections after it cannot be seen by any tracker: it is left out of
  // recall and counted as unreadable. Needs the raw detections (add_ball_detection).
  int min_kick_detections = 2;
  double chip_apex = 0.3;         // chips at least this high count for classification [m]
  double chip_frames = 8;         // classification is read this many camera frames after the kick [1]
  double near_robot = 0.2;        // ball centre within this of a robot centre: "near robot" [m]
  double seam_width = 0.3;        // |d1 - d2| to the two nearest cameras below this: "camera seam" [m]
  double static_speed = 0.01;     // [m/s]
  double slide_accel = 1.0;       // truth deceleration above this: "sliding" [m/s^2]
  double catastrophic = 0.3;      // ball errors above this are catastrophic [m]
  double swap_dist = 0.15;        // a robot this far from its own truth but near another's: a swap [m]
  double turning_rate = 0.5;      // truth |angular velocity| above this: the robot "turns" [rad/s]
  double robot_accel = 0.5;       // truth |acceleration| above this: the robot "manoeuvres" [m/s^2]
  double kick_settle = 0.0;       // ball errors within this after a true kick are left out [s]
  double teleport_settle = 0.3;   // ... and within this after the simulator placed the ball [s]
  // True kicks (a launch: the ball speeds up by >= kick_jump between two truth
  // samples with a robot centre within kick_robot_dist) are split into two
  // classes. *Kicker*: the kicker fired (lib/sim kKick): the ball leaves from the
  // robot's dribbler point, i.e. it sits on the robot's heading line
  // (|lateral| <= kicker_lateral) ahead of the centre by >= kicker_ahead, and its
  // velocity relative to the robot points along the heading (<= kicker_angle).
  // *Collision*: anything else (lib/sim kTouch: the hull, the front corner, the
  // front plate off-centre). Both are in the truth set (an SSL tracker's
  // kicked_ball means "a robot launched the ball"; autorefs use it for touches),
  // recall is reported per class and false kicks are detections matching neither.
  // A *deflection* (the velocity changes by >= kick_jump at a robot but the ball
  // does not speed up by that much: it bounced off) is no kick and has no recall
  // bar, but a detection matching it is not a false kick either.
  double kick_jump = 0.5;         // [m/s]
  double kick_robot_dist = 0.25;  // [m]
  double kicker_ahead = 0.085;    // sim robot: centre to dribbler 0.075 + ball radius 0.0215, less 1 cm [m]
  double kicker_lateral = 0.02;   // the kicker launches from the heading line; rotation smears it [m]
  double kicker_angle = 0.15;     // relative launch direction vs heading [rad]
  CameraPositions cameras;        // for the seam regime (count() == 0: no seam regime)
};

struct ErrorStats {
  std::uint64_t n = 0;
  double rmse = 0, median = 0, p95 = 0, max = 0;
  std::uint64_t catastrophic = 0;
  double t_max = 0;              // output time of the largest error [s] (for reading a run)
  std::vector<double> samples;  // kept until finish()
  void add(double e, double t = 0) {
    if (samples.empty() || e > max) max = e, t_max = t;
    samples.push_back(e);
  }
  void finish(double catastrophic_limit);
};

struct KickScore {
  double t_true = 0;
  double speed = 0;        // [m/s] 3-D
  double apex = 0;         // [m], 0 for flat kicks
  bool chip = false;
  bool collision = false;  // launched by a robot's body, not its kicker (see ScoreOptions)
  bool deflection = false; // velocity changed by >= kick_jump at a robot without speeding up: not a kick
  std::uint32_t robot = 0; // robot key (blue: 1000 + id) that launched it
  bool detected = false;
  double delay_frames = 0; // first output with this kick minus the true kick time [camera frames]
  std::optional<bool> chip_at_frames;  // classification chip_frames after the kick
  bool ever_chip = false;  // flagged chip at any time within 0.5 s
};

// A detected kick that matches no true kick, with the truth around its start
// (for reading what the detector saw).
struct FalseKick {
  double t_start = 0, t_first = 0;  // [s]
  double robot_dist = 0;   // truth: nearest robot centre to the ball at t_start [m]
  double max_dv = 0;       // truth: largest ball velocity change between two samples in t_start -0.05..+0.1 s [m/s]
  double speed_before = 0, speed_after = 0;  // truth ball speed at t_start -0.05 / +0.1 s [m/s]
};

struct VisionScore {
  std::map<std::string, ErrorStats> ball;   // regime -> ball position error [m]
  ErrorStats robot_pos;                     // [m]
  ErrorStats robot_orient;                  // [rad]
  ErrorStats robot_orient_turning;          // ... while the truth turns (|omega| > turning_rate) [rad]
  ErrorStats robot_orient_steady;           // ... otherwise [rad]
  ErrorStats robot_pos_maneuver;            // position error while the truth accelerates [m]
  ErrorStats robot_pos_steady;              // ... otherwise (rest or constant velocity) [m]
  ErrorStats robot_vel;                     // [m/s]
  std::uint64_t outputs = 0, truth_samples = 0;
  std::uint64_t nan_values = 0;
  std::uint64_t id_swaps = 0;               // swap episodes
  std::uint64_t swap_frames = 0;
  std::uint64_t ghost_robots = 0;           // published ids that do not exist in truth (frames)
  std::uint64_t missing_ball = 0;           // outputs without a ball while the truth has one
  std::uint64_t teleport_excluded = 0;      // ball samples left out after the simulator placed the ball
  std::vector<KickScore> kicks;
  std::uint64_t false_kicks = 0;            // output kicks matching no true kick
  // Summaries of `kicks`.
  double kick_delay_median = 0, kick_delay_p95 = 0, kick_recall = 0;
  std::uint64_t kicks_counted = 0, kicks_detected = 0;            // both classes, >= min_kick_speed
  std::uint64_t kicker_counted = 0, kicker_detected = 0;          // ... kicker kicks only
  std::uint64_t collision_counted = 0, collision_detected = 0;    // ... robot collisions only
  double kicker_recall = 0, collision_recall = 0;
  double kicker_delay_median = 0, collision_delay_median = 0;     // [camera frames]
  std::uint64_t deflection_counted = 0, deflection_detected = 0;  // deflections, >= min_kick_speed after
  std::vector<FalseKick> false_kick_list;
  std::uint64_t chips_counted = 0, chips_correct = 0;
  // Chips (apex >= chip_apex) whose truth stops or jumps before the read time (a scenario ends or
  // the simulator places the ball within chip_frames of the kick): no output can exist to read,
  // so they are left out of chips_counted and counted here.
  std::uint64_t chips_unreadable = 0;
  std::uint64_t flats_counted = 0, flats_called_chip = 0;
  // Kicks (>= min_kick_speed, not deflections) left out of every count because their scenario
  // ended with fewer than min_kick_detections raw ball detections after them (ScoreOptions).
  std::uint64_t kicks_unreadable = 0;
};

class VisionScorer {
 public:
  explicit VisionScorer(ScoreOptions o) : o_(std::move(o)) {}
  // Truth first (all of it), then the outputs in order.
  void add_truth(const WorldState& w);
  void add_output(const Envelope& env);
  // The capture time of a raw camera frame that saw a ball (any order, before finish()).
  // Without any, no kick is left out as unreadable.
  void add_ball_detection(double t_capture) { detections_.push_back(t_capture); }
  VisionScore finish();

 private:
  struct TruthRobot {
    std::uint32_t key;
    Vec2 pos, vel;
    double orient;
    double omega = 0;  // [rad/s]
    double accel = 0;  // |dv/dt| from the neighbouring truth samples [m/s^2]
  };
  struct Truth {
    double t;
    bool has_ball;
    Vec3 ball, ball_vel;
    std::vector<TruthRobot> robots;
  };
  struct OutKick {
    double t_first;     // first output time showing it
    double t_start;
    std::vector<std::pair<double, bool>> chip;  // (output time, chip flag)
  };
  bool truth_at(double t, Truth* out, double* accel) const;
  // Truth without a gap longer than max_gap and without a placement over [t0, t1].
  bool truth_continuous(double t0, double t1, double max_gap) const;
  void find_true_kicks();
  void score_world(const WorldState& w);

  ScoreOptions o_;
  std::vector<Truth> truth_;
  std::vector<OutKick> out_kicks_;
  VisionScore s_;
  std::map<std::uint32_t, bool> swapping_;
  bool kicks_found_ = false;
  std::vector<double> true_kick_times_;
  std::vector<double> teleports_;
  std::vector<double> detections_;  // raw ball detection times (sorted in finish)
};

// A readable table and the JSON report.
std::string score_table(const VisionScore& s);
std::string score_json(const VisionScore& s);

}  // namespace sslkit::vision
