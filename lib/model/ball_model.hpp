#pragma once
// Analytic ball models shared by the simulator, vision prediction and planner
// roll-outs (one implementation for all; VISION.md §1.8, PLANNING.md §3.2-3.3).
//
// - FlatBall: two-phase straight model. The ball slides with |acc_slide| until
//   its speed falls to the switch speed (k_switch x kick speed), then rolls with
//   |acc_roll| until it stops. Piecewise quadratic, so every query is O(1).
// - ChipBall: fixed-loss hop model. Parabolic hops under gravity; at each
//   touchdown the horizontal speed is scaled by damping_xy_first_hop (first) or
//   damping_xy_other_hops (later) and the vertical speed by damping_z. Once a hop
//   would be lower than min_hop_height the ball rolls (pure rolling FlatBall).
// - BallTrajectory: either of the two behind one interface.
//
// Times are relative to the trajectory's start [s]; positions [m] in the field
// frame; no allocation anywhere (fixed-size hop table).
#include <array>
#include <limits>

#include "geom/vec.hpp"

class SSL_GeometryModels;
namespace sslkit {
class BallModel;
}

namespace sslkit {

constexpr double kGravity = 9.81;                   // [m/s^2]
constexpr double kInf = std::numeric_limits<double>::infinity();

struct BallParams {
  // Two-phase flat model. Signs as in SSL_GeometryModels: accelerations are negative.
  double acc_slide = -3.0;   // [m/s^2] sliding phase (TIGERs 2025 default)
  double acc_roll = -0.26;   // [m/s^2] rolling phase
  double k_switch = 0.64;    // rolling starts at k_switch x kick speed [1]
  // Chip fixed-loss model.
  double damping_xy_first_hop = 0.8;   // horizontal speed factor at the first touchdown [1]
  double damping_xy_other_hops = 0.85; // ... at later touchdowns [1]
  double damping_z = 0.47;             // vertical speed factor at every touchdown [1]
  double min_hop_height = 0.01;        // [m] lower hops count as rolling
  double max_touch_height = 0.15;      // [m] robots can touch the ball only below this
  double gravity = kGravity;           // [m/s^2]

  // Parameters from a geometry packet's models; absent parts keep `defaults`.
  // Positive accelerations (a common mistake in configs) are taken as magnitudes.
  static BallParams from_geometry(const SSL_GeometryModels& m);
  static BallParams from_geometry(const SSL_GeometryModels& m, const BallParams& defaults);
  static BallParams from_proto(const BallModel& m);
  static BallParams from_proto(const BallModel& m, const BallParams& defaults);
  void to_geometry(SSL_GeometryModels* m) const;
  void to_proto(BallModel* m) const;
};

// A ball state in 3-D (z = 0 on the ground).
struct BallKinematics {
  Vec3 pos = Vec3::Zero();  // [m]
  Vec3 vel = Vec3::Zero();  // [m/s]
};

// Two-phase straight ball on the ground.
class FlatBall {
 public:
  FlatBall() = default;
  // A ball just kicked (or bounced off a robot) with velocity v: slides first.
  static FlatBall kicked(const Vec2& p, const Vec2& v, const BallParams& prm);
  // A ball that already rolls (no sliding phase).
  static FlatBall rolling(const Vec2& p, const Vec2& v, const BallParams& prm);
  // General form: switch_speed is the absolute speed [m/s] at which rolling starts
  // (>= |v| means rolling already).
  FlatBall(const Vec2& p, const Vec2& v, double switch_speed, const BallParams& prm);

  Vec2 pos_at(double t) const;
  Vec2 vel_at(double t) const;
  double speed_at(double t) const;
  // Distance travelled along the path after t seconds.
  double distance_at(double t) const;
  // Time when the ball has travelled `d` metres along its path; kInf if it stops short.
  double time_at_distance(double d) const;
  // Time when the ball passes within `tolerance` of p (at the closest point of the
  // straight path); kInf if it never does.
  double time_to_point(const Vec2& p, double tolerance = 0.0) const;
  // Time when the speed has fallen to `v`; 0 if already slower, kInf if v < 0.
  double time_at_speed(double v) const;
  double stop_time() const { return t_slide_ + t_roll_; }
  Vec2 stop_pos() const { return p0_ + dir_ * (d_slide_ + d_roll_); }
  double stop_distance() const { return d_slide_ + d_roll_; }
  double switch_time() const { return t_slide_; }
  const Vec2& start_pos() const { return p0_; }
  const Vec2& dir() const { return dir_; }
  double start_speed() const { return s0_; }
  double switch_speed() const { return s1_; }

 private:
  Vec2 p0_ = Vec2::Zero();
  Vec2 dir_ = Vec2::UnitX();  // unit direction of travel
  double s0_ = 0;             // initial speed [m/s]
  double s1_ = 0;             // speed when rolling starts [m/s]
  double a_slide_ = 3.0;      // deceleration magnitudes [m/s^2]
  double a_roll_ = 0.26;
  double t_slide_ = 0, d_slide_ = 0;  // sliding phase duration [s], length [m]
  double t_roll_ = 0, d_roll_ = 0;    // rolling phase duration [s], length [m]
};

// A closed time interval [t0, t1] relative to the trajectory start [s].
struct TimeWindow {
  double t0 = 0, t1 = 0;
};

// Chip kick: fixed-loss hops, then rolling.
class ChipBall {
 public:
  static constexpr int kMaxHops = 16;
  // Touchable windows: each hop contributes at most two, merged where contiguous,
  // plus the final rolling phase.
  struct Windows {
    std::array<TimeWindow, 2 * kMaxHops + 1> w{};
    int n = 0;
  };

  ChipBall() = default;
  // Kicked from ground point p with 3-D velocity v (v.z() > 0 for a chip).
  ChipBall(const Vec2& p, const Vec3& v, const BallParams& prm);
  // Airborne ball at height z >= 0 (e.g. a simulator state or a tracker fit).
  // first_hop: the next touchdown ends the first hop (damping_xy_first_hop applies).
  static ChipBall airborne(const Vec3& p, const Vec3& v, const BallParams& prm,
                           bool first_hop = true);

  BallKinematics state_at(double t) const;
  Vec2 pos_at(double t) const { return state_at(t).pos.head<2>(); }
  double height_at(double t) const { return state_at(t).pos.z(); }
  bool airborne_at(double t) const { return t < roll_start_; }
  // Touchdown i (0 = first): time and ground point. i < hops().
  int hops() const { return n_hops_; }
  double touchdown_time(int i) const { return hop_[i].t0 + hop_[i].dur; }
  Vec2 touchdown_pos(int i) const { return hop_[i].p0 + dir_ * hop_[i].vxy * hop_[i].dur; }
  // When the hopping ends and the ball rolls.
  double roll_start_time() const { return roll_start_; }
  const FlatBall& roll() const { return roll_; }
  double stop_time() const { return roll_start_ + roll_.stop_time(); }
  Vec2 stop_pos() const { return roll_.stop_pos(); }
  // Ground distance travelled after t seconds; and its inverse (kInf if never).
  double distance_at(double t) const;
  double time_at_distance(double d) const;
  // Windows in which the ball is below max_touch_height (robots can touch it).
  Windows touchable_windows() const;
  bool touchable_at(double t) const { return height_at(t) < prm_max_touch_; }

 private:
  struct Hop {
    double t0 = 0;    // start time [s]
    double dur = 0;   // flight time [s]
    Vec2 p0 = Vec2::Zero();  // ground point where the hop starts [m]
    double z0 = 0;    // start height [m] (non-zero only for the first hop of an airborne ball)
    double vxy = 0;   // horizontal speed [m/s]
    double vz = 0;    // vertical speed at start [m/s]
    double d0 = 0;    // ground distance travelled before this hop [m]
  };
  void build(const Vec2& p, double z, const Vec3& v, const BallParams& prm, bool first);

  std::array<Hop, kMaxHops> hop_{};
  int n_hops_ = 0;
  Vec2 dir_ = Vec2::UnitX();
  double g_ = kGravity;
  double prm_max_touch_ = 0.15;
  double roll_start_ = 0;
  double roll_d0_ = 0;  // ground distance before rolling [m]
  FlatBall roll_;
};

// Either a flat or a chip trajectory, starting at time 0.
class BallTrajectory {
 public:
  BallTrajectory() = default;
  explicit BallTrajectory(const FlatBall& f) : chip_(false), flat_(f) {}
  explicit BallTrajectory(const ChipBall& c) : chip_(true), chip_ball_(c) {}
  // From any state: z > 0 or vz > 0 gives a chip, otherwise a flat ball that slides
  // if `sliding` (just kicked / bounced) or rolls.
  // first_hop as for ChipBall.
  static BallTrajectory from_state(const Vec3& p, const Vec3& v, const BallParams& prm,
                                   bool sliding = true, bool first_hop = true);

  bool is_chip() const { return chip_; }
  const FlatBall& flat() const { return flat_; }
  const ChipBall& chip() const { return chip_ball_; }

  BallKinematics state_at(double t) const;
  Vec2 pos_at(double t) const;
  double stop_time() const { return chip_ ? chip_ball_.stop_time() : flat_.stop_time(); }
  Vec2 stop_pos() const { return chip_ ? chip_ball_.stop_pos() : flat_.stop_pos(); }
  double time_at_distance(double d) const {
    return chip_ ? chip_ball_.time_at_distance(d) : flat_.time_at_distance(d);
  }
  bool touchable_at(double t) const { return !chip_ || chip_ball_.touchable_at(t); }

 private:
  bool chip_ = false;
  FlatBall flat_;
  ChipBall chip_ball_;
};

// Chip velocity from a 3-D kick speed [m/s] and elevation angle [rad] in direction `heading` [rad].
inline Vec3 chip_velocity(double speed, double elevation, double heading) {
  double vxy = speed * std::cos(elevation);
  return {vxy * std::cos(heading), vxy * std::sin(heading), speed * std::sin(elevation)};
}

}  // namespace sslkit
