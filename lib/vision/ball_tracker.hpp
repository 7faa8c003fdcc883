#pragma once
// Ball hypotheses of one camera: every detection is either claimed by the
// nearest hypothesis whose gate accepts it or starts a new one, so a real ball,
// a pink blob and a false ball at a dribbler each get their own track and the
// choice between them is made later (ball_fusion) with the whole history.
//
// Each hypothesis is a constant-velocity Kalman filter per axis whose mean
// follows a given deceleration (the ball model's rolling or sliding friction).
// Clutter: a detection with more than clutter_count others within clutter_radius
// in the same frame (hands, feet, a shirt) is dropped, as ER-Force does.
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "geom/vec.hpp"
#include "vision/cv_filter.hpp"
#include "vision/detection.hpp"

namespace sslkit::vision {

struct BallTrackerParams {
  double sigma_pos = 0.0015;      // measurement noise, standard deviation [m]
  double sigma_acc = 0.5;         // white-noise acceleration of a free ball, std. dev. [m/s^2]
  double sigma_acc_kick = 20.0;   // ... while a kick/contact is suspected (large innovation) [m/s^2]
  double init_sigma_vel = 3.0;    // initial velocity uncertainty [m/s]
  double gate_speed = 15.0;       // max implied speed between prediction and detection [m/s]
  double gate_min = 0.05;         // gate radius never smaller than this [m]
  double gate_max = 0.5;          // ... never larger than this (hard limit, TIGERs) [m]
  double innovation_kick = 5.0;   // innovation above this many sigmas marks a maneuver [1]
  int max_per_camera = 10;        // hypotheses per camera [1]
  double timeout = 0.5;           // a hypothesis unseen this long is deleted [s]
  int mature_updates = 3;         // updates before a hypothesis may become the ball [1]
  double clutter_radius = 0.5;    // [m]
  int clutter_count = 3;          // more neighbours than this: clutter [1]
};

struct BallHypothesis {
  std::uint64_t uid = 0;          // unique over the run (lets fusion follow a track)
  std::uint32_t camera = 0;
  CvAxis x, y;
  double t = 0;                   // last update [s]
  double t_first = 0;
  std::uint32_t updates = 0;
  Vec2 last_raw = Vec2::Zero();   // newest detection claimed [m]
  bool maneuver = false;          // the newest innovation was large (kick, bounce)
  // When the newest update of an established track was such a jump, the state
  // before it: the next detection decides whether the jump was the ball (a kick,
  // a bounce: it follows the new state) or a false blob in a frame that missed
  // the ball (it follows the old one, and the jump is taken back).
  struct Before {
    CvAxis x, y;
    double t = 0;
    std::uint32_t updates = 0;
    Vec2 last_raw = Vec2::Zero();
  };
  std::optional<Before> before;

  Vec2 pos_at(double t_) const;
  Vec2 vel() const { return {x.vel(), y.vel()}; }
  double pos_var_at(double t_, double sigma_acc) const;
};

// One detection claimed in a frame: which hypothesis took it.
struct BallAssociation {
  std::uint64_t uid;
  std::uint32_t camera;
  double t;
  Vec2 raw;
  bool new_track;
  // This detection took back the hypothesis' previous update (a false blob, see
  // BallHypothesis::before): its time, or a negative value if none.
  double t_retracted = -1;
};

struct BallTrackerStats {
  std::uint64_t detections = 0;
  std::uint64_t clutter = 0;
  std::uint64_t new_tracks = 0;
  std::uint64_t evicted = 0;   // a track replaced because the camera had too many
  std::uint64_t retracted = 0; // jumps taken back (the next detection followed the old state)
};

class CameraBallTracker {
 public:
  CameraBallTracker(const BallTrackerParams& p, std::uint32_t camera) : p_(&p), camera_(camera) {}
  // Associates a frame's detections. `decel(uid, vel, dt)` gives the known
  // acceleration [m/s^2] of a hypothesis' mean (model friction); out gets the claims.
  template <class Decel>
  void process(double t, const std::vector<BallDetection>& balls, std::uint64_t* next_uid, Decel&& decel,
               std::vector<BallAssociation>* out) {
    process(t, balls, next_uid, decel, [](const BallHypothesis&, double) { return std::numeric_limits<double>::infinity(); }, out);
  }
  // The same, and `max_dv(h, dt)` bounds the velocity change [m/s] the ball of
  // hypothesis h can have had since its last update (dt ago): what a kick, a
  // robot or a wall bounce could give it. A detection farther from the
  // prediction than max_dv * dt (plus innovation_kick sigmas of noise) is not
  // this ball (a ghost, a blob at a dribbler) and is left to other hypotheses.
  template <class Decel, class MaxDv>
  void process(double t, const std::vector<BallDetection>& balls, std::uint64_t* next_uid, Decel&& decel,
               MaxDv&& max_dv, std::vector<BallAssociation>* out);
  void expire(double t);
  const std::vector<BallHypothesis>& hypotheses() const { return h_; }
  std::vector<BallHypothesis>& hypotheses() { return h_; }
  BallHypothesis* find(std::uint64_t uid);
  std::uint32_t camera() const { return camera_; }
  const BallTrackerStats& stats() const { return s_; }

 private:
  void predict_to(BallHypothesis& h, double t, const Vec2& acc) const;
  const BallTrackerParams* p_;
  std::uint32_t camera_;
  std::vector<BallHypothesis> h_;
  std::vector<unsigned char> keep_;
  struct Pair {
    double d;
    int det, hyp;
    bool before;  // measured against the state before the hypothesis' last jump
  };
  std::vector<Pair> pairs_;
  std::vector<int> det_used_, hyp_used_;
  BallTrackerStats s_;
};

// Acceleration [m/s^2] for a ball rolling with friction `acc_roll` (negative),
// never reversing it: the mean of a nearly stopped ball stays put.
Vec2 rolling_acceleration(const Vec2& vel, double acc_roll, double dt);

}  // namespace sslkit::vision

#include "vision/ball_tracker_impl.hpp"
