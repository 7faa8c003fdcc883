#pragma once
// The simulated SSL world at a fixed step (1 ms by default): one ball, robots of
// both teams, field walls and goals. Ball flight uses lib/model's analytic
// trajectories between contacts (no second copy of the ball formulas): after a
// kick, bounce or release the ball gets a new trajectory, evaluated each step.
//
//   sslkit::sim::World w({.rules = sslkit::RuleSet::division_b()});
//   int r = w.add_robot(TeamColor::kBlue, 0, {-1, 0}, 0);
//   w.set_command(r, SimCommand::global({1, 0}, 0));
//   w.step_for(1.0);
//
// Hot path: step() allocates nothing and uses no trigonometry for small turns;
// moving robots are stepped four at a time in AVX2 lanes when the CPU has them,
// bit-identical to the one-by-one path (bench/sim_bench.cpp, tests/sim).
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "geom/rules.hpp"
#include "geom/vec.hpp"
#include "model/ball_model.hpp"

// x86-64 with GCC or Clang: robots can be stepped four at a time in AVX2 lanes
// (chosen at run time). Define SSLKIT_SIM_AVX2=0 to build without.
#if !defined(SSLKIT_SIM_AVX2)
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SSLKIT_SIM_AVX2 1
#else
#define SSLKIT_SIM_AVX2 0
#endif
#endif

namespace sslkit {
class WorldState;
}

namespace sslkit::sim {

enum class TeamColor : std::uint8_t { kBlue = 0, kYellow = 1 };
inline TeamColor opponent(TeamColor t) { return t == TeamColor::kBlue ? TeamColor::kYellow : TeamColor::kBlue; }
const char* team_name(TeamColor t);  // "blue" / "yellow"
// The proto enum value of ssl_gc_common.proto's Team (YELLOW = 1, BLUE = 2).
inline int proto_team(TeamColor t) { return t == TeamColor::kBlue ? 2 : 1; }

constexpr int kMaxRobotsPerTeam = 16;  // robot ids 0..15 (SSL pattern count)

// Physical robot description (SSL simulation protocol RobotSpecs, SI units).
struct RobotSpec {
  double radius = 0.09;              // [m]
  double height = 0.15;              // [m]
  double center_to_dribbler = 0.075; // [m] centre to the flat front
  double acc = 3.0;                  // [m/s^2] speed-up limit
  double brake = 6.0;                // [m/s^2] braking limit
  double vel_max = 3.0;              // [m/s]
  double acc_angular = 50.0;         // [rad/s^2]
  double vel_angular_max = 20.0;     // [rad/s]
  double max_kick_speed = 8.0;       // [m/s] hardware limit, flat and chip (3-D)
  double kick_recharge = 0.2;        // [s] between two kicks
  double capture_speed = 4.0;        // [m/s] fastest ball (relative) the dribbler can catch
  // Half width of the flat front, from the radius and the dribbler distance.
  double front_half_width() const;
};

// What a robot was told to do (SSL simulation protocol RobotCommand semantics).
struct SimCommand {
  enum class Frame : std::uint8_t { kLocal, kGlobal };
  Frame frame = Frame::kLocal;
  Vec2 vel = Vec2::Zero();  // local: (forward, left); global: field (x, y) [m/s]
  double vel_angular = 0;   // [rad/s], counter-clockwise
  double kick_speed = 0;    // [m/s] 3-D ball speed; 0 = kicker off
  double kick_angle = 0;    // [rad] elevation; 0 = flat kick, > 0 = chip
  double dribbler = 0;      // 0..1; > 0 = on

  static SimCommand local(const Vec2& v, double w) { return {Frame::kLocal, v, w, 0, 0, 0}; }
  static SimCommand global(const Vec2& v, double w) { return {Frame::kGlobal, v, w, 0, 0, 0}; }
  static SimCommand stop() { return {}; }
};

struct SimRobot {
  TeamColor team = TeamColor::kBlue;
  std::uint32_t id = 0;
  bool present = true;
  Vec2 pos = Vec2::Zero();    // [m]
  Vec2 vel = Vec2::Zero();    // [m/s], field frame
  double orientation = 0;     // [rad], (-pi, pi]
  double vel_angular = 0;     // [rad/s]
  double cos_o = 1, sin_o = 0;  // cached for the hot path
  SimCommand cmd;
  double cmd_time = 0;          // when cmd was set [s, sim time]
  double kick_ready_at = 0;     // kicker recharged at [s]
  bool ball_contact = false;    // ball touches the front (the IR barrier sees it)
  bool dribbling = false;       // ball captured by the dribbler
  const RobotSpec* spec = nullptr;

  Vec2 heading() const { return {cos_o, sin_o}; }
  // Point on the front where a captured ball's centre sits.
  Vec2 ball_hold_point(double ball_radius) const;
};

struct SimBall {
  Vec3 pos = Vec3::Zero();  // centre above its resting height: z = 0 on the ground [m]
  Vec3 vel = Vec3::Zero();  // [m/s]
  int held_by = -1;         // robot index of the dribbling robot, -1 if free
  bool at_rest = true;
};

enum class EventType : std::uint8_t {
  kKick,        // robot kicked (flat or chip); vel = launch velocity
  kTouch,       // ball touched a robot (bounce or push)
  kCapture,     // dribbler captured the ball
  kRelease,     // dribbler let go
  kWallBounce,  // ball hit a field wall or a goal wall
  kGoal,        // ball completely over the goal line inside the goal; side = goal's sign
  kBallOut,     // ball completely over a field line elsewhere; touch_line says which
  kRobotCollision,
};
const char* event_name(EventType e);

struct WorldEvent {
  EventType type = EventType::kTouch;
  double t = 0;
  int robot = -1;  // robot index, -1 for none
  TeamColor team = TeamColor::kBlue;
  std::uint32_t robot_id = 0;
  Vec3 pos = Vec3::Zero();
  Vec3 vel = Vec3::Zero();
  int side = 0;            // kGoal: +1 right goal, -1 left goal
  bool touch_line = false; // kBallOut: touch line (else goal line)
  bool chip = false;       // kKick
  int other = -1;          // kRobotCollision: the other robot's index
};

struct WorldConfig {
  RuleSet rules = RuleSet::division_a();
  BallParams ball;                  // ball model (VISION.md §1.8 defaults)
  RobotSpec robot_blue, robot_yellow;
  double dt = 0.001;                // [s] physics step
  double restitution_hull = 0.4;    // ball normal speed kept off the round hull
  double restitution_front = 0.1;   // ... off the flat front (kicker plate, damped)
  double restitution_wall = 0.5;    // ... off field and goal walls
  double wall_height = 0.16;        // [m] balls above pass over field/goal walls
  double command_timeout = 0;       // [s] robots stop without a fresh command; 0 = never
  bool cap_kick_to_rules = true;    // clamp kicks to rules.max_ball_speed (else hardware only)
  double start_time = 0;            // [s] value of time() at construction (e.g. a Unix epoch)
  // Step moving robots four at a time in AVX2 lanes when the CPU has them. The
  // results are bit-identical to the one-by-one path (false), which tests compare.
  bool vector_robots = true;
};

class World {
 public:
  explicit World(WorldConfig cfg = {});

  const WorldConfig& config() const { return cfg_; }
  const Field& field() const { return cfg_.rules.field; }
  double time() const { return t_; }
  double dt() const { return cfg_.dt; }
  std::uint64_t steps() const { return steps_; }
  // True when robots are stepped in AVX2 lanes (config().vector_robots and the CPU has them).
  bool vector_robots_active() const { return use_avx2_; }

  // ---- robots
  // Adds (or re-places) robot `id` of `team`; returns its index (stable for the
  // life of the world). Throws UsageError for id >= kMaxRobotsPerTeam.
  int add_robot(TeamColor team, std::uint32_t id, const Vec2& pos, double orientation);
  // Index of a robot, -1 if unknown.
  int find(TeamColor team, std::uint32_t id) const;
  void set_present(int index, bool present);
  void teleport_robot(int index, const Vec2& pos, double orientation, const Vec2& vel = Vec2::Zero(),
                      double vel_angular = 0);
  void set_command(int index, const SimCommand& cmd);
  std::span<const SimRobot> robots() const { return robots_; }
  const SimRobot& robot(int index) const { return robots_[index]; }

  // ---- ball
  const SimBall& ball() const { return ball_; }
  // Places the ball (z >= 0: height of the centre above its resting height).
  // rolling: a ground ball starts in the rolling phase, else it slides.
  void teleport_ball(const Vec3& pos, const Vec3& vel = Vec3::Zero(), bool rolling = false);
  // Current analytic trajectory (time 0 = trajectory_start()).
  const BallTrajectory& trajectory() const { return traj_; }
  double trajectory_start() const { return traj_t0_; }

  // ---- stepping
  void step();
  void step_for(double seconds);
  // Events of the last step() (cleared at the start of each step).
  std::span<const WorldEvent> events() const { return events_; }
  // The last robot that touched the ball (-1: none since the last teleport) and when.
  int last_touch() const { return last_touch_; }
  double last_touch_time() const { return last_touch_t_; }
  // Highest ball z since the last touch [m] (rules: chips over 0.15 m cannot score directly).
  double max_height_since_touch() const { return max_z_since_touch_; }

  // Ground truth as the stream's WorldState (SI units), stamped epoch + time() [s].
  void to_truth(WorldState* out, std::uint64_t frame_number = 0, std::int64_t epoch_ns = 0) const;

 private:
  void step_robots(double dt);
  void step_robot(SimRobot& r, double dt);
  void step_robots_avx2(SimRobot* const group[4], double dt);
  void update_armed(int index);
  void collide_robots();
  bool resolve_pair(int a, int b, bool report);
  static inline void rotate_robot(SimRobot& r, double delta);
  void step_ball(double dt);
  void try_kicks();
  void ball_robot_contacts();
  void ball_walls();
  void check_out_of_play(const Vec3& before);
  void restart_trajectory(bool sliding, bool first_hop = true);
  void emit(EventType type, int robot);
  const RobotSpec& spec_of(TeamColor t) const {
    return t == TeamColor::kBlue ? cfg_.robot_blue : cfg_.robot_yellow;
  }

  // Per-team motion limits of one step, derived once from the spec, the field and dt.
  struct MotionConsts {
    double vmax, vmax2;      // [m/s], its square
    double acc_dt, brake_dt; // [m/s] speed change per step
    double wmax, accw_dt;    // [rad/s], [rad/s] per step
    double xw, yw;           // [m] largest |x|, |y| of a robot centre (field walls)
  };

  // The same for four AVX2 lanes: [team pattern (bit l: lane l yellow)][constant][lane].
  enum LaneLimit { kLimVmax2, kLimVmax, kLimAcc, kLimBrake, kLimWmax, kLimAccw, kLimXw, kLimYw, kLimCount };

  WorldConfig cfg_;
  std::array<MotionConsts, 2> motion_{};
  double lane_limits_[16][kLimCount][4] = {};
  double t_ = 0;
  std::uint64_t steps_ = 0;
  std::vector<SimRobot> robots_;
  std::vector<int> sorted_;  // robot indices sorted by x (sweep and prune)
  std::vector<std::pair<int, int>> near_;  // pairs checked at every step
  std::array<std::array<int, kMaxRobotsPerTeam>, 2> index_{};
  SimBall ball_;
  BallTrajectory traj_;
  double traj_t0_ = 0;
  bool out_reported_ = false;
  int last_touch_ = -1;
  double last_touch_t_ = 0;
  double max_z_since_touch_ = 0;
  std::vector<WorldEvent> events_;
  double max_radius_ = 0.09;
  double max_speed_ = 3.0;  // [m/s] bound on every robot's speed
  std::uint64_t next_collision_check_ = 0;  // step index of the next robot-robot check
  bool use_avx2_ = false;  // cfg_.vector_robots and the CPU has AVX2
  std::uint64_t armed_ = 0;  // bit i: robot i is present with its kicker on (try_kicks)
  SimRobot pad_[3];        // robots at rest that fill the last group of four (stay at rest)
};

}  // namespace sslkit::sim
