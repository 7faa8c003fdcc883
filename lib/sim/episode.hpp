#pragma once
// One free kick run in process: a World, a RefereeModel and a controller per
// team, stepped until the referee ends the episode. This is what the evaluator
// runs thousands of times, and what the scenario generator records.
//
//   sslkit::sim::EpisodeConfig cfg;
//   cfg.world.rules = cfg.referee.rules = sslkit::RuleSet::division_b();
//   sslkit::sim::Episode ep(cfg, make_attacker(), make_defender());
//   setup_free_kick(ep.world(), {...});                 // or place robots yourself
//   auto result = ep.run();                              // result.outcome, .duration
#include <cstdint>
#include <functional>

#include "core/rng.hpp"
#include "sim/controllers.hpp"
#include "sim/referee.hpp"
#include "sim/world.hpp"

namespace sslkit::sim {

struct EpisodeConfig {
  WorldConfig world;
  RefereeConfig referee;
  double control_period = 0.01;  // [s] controllers run this often (rounded to whole steps)
  double max_duration = 60.0;    // [s] hard stop, whatever the referee says
};

struct EpisodeResult {
  Outcome outcome = Outcome::kNone;
  double duration = 0;        // [s] from start() to the end
  double time_to_kick = 0;    // [s] free-kick command to ball in play (0 if never)
  int kicker = -1;            // robot index of the first attacker to touch the ball
  std::uint64_t steps = 0;
  std::uint32_t score_blue = 0, score_yellow = 0;
};

class Episode {
 public:
  Episode(EpisodeConfig cfg, Controller blue, Controller yellow);

  World& world() { return world_; }
  const World& world() const { return world_; }
  RefereeModel& referee() { return referee_; }
  const RefereeModel& referee() const { return referee_; }

  // Called after every physics step (cameras, loggers). Optional.
  std::function<void(const World&, const RefereeModel&)> on_step;

  // Starts the referee (STOP) if not yet started; then one physics step (the
  // controllers run first when their period is due). false once the episode ended.
  bool step();
  // Steps until the end (or max_duration); returns the result.
  EpisodeResult run();
  EpisodeResult result() const;

 private:
  void control();
  EpisodeConfig cfg_;
  World world_;
  RefereeModel referee_;
  Controller ctrl_[2];
  TeamCommands cmds_[2];
  std::int64_t control_every_ = 10;
  std::int64_t step_count_ = 0;
  bool started_ = false;
  double t0_ = 0;
};

// A plausible free-kick start: the ball at `ball` (m), `kicking` team's robots
// spread over the attacking half (one near the ball), the defenders in a
// standard defence, all at rest. Robot ids 0..n-1 per team; the goalie is id 0.
struct FreeKickSetup {
  TeamColor kicking = TeamColor::kBlue;
  Vec2 ball = Vec2(1.0, 1.0);
  int attackers = 6;
  int defenders = 6;
  double jitter = 0.3;  // [m] random offset of each robot's spot
};
void setup_free_kick(World& w, const RefereeModel& ref, const FreeKickSetup& s, Rng& rng);

}  // namespace sslkit::sim
