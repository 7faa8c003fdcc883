// Simulation speed: a 10 s free kick with 12 robots (6 v 6, default attacker and
// defence controllers at 100 Hz, referee model) at a 1 ms step. Bar: <= 2 ms per
// 10 s episode (>= 5000x real time) on one core.
#include <benchmark/benchmark.h>

#include "model/ball_model.hpp"
#include "model/intercept.hpp"
#include "model/robot_model.hpp"
#include "sim/episode.hpp"

namespace {

using namespace sslkit;
using namespace sslkit::sim;

EpisodeConfig bench_config() {
  EpisodeConfig c;
  c.world.rules = RuleSet::division_b();
  c.referee.rules = c.world.rules;
  c.referee.stop_duration = 1.0;
  c.referee.episode_timeout = 1e9;  // never ends by time: we measure exactly 10 s
  c.max_duration = 10.0;
  return c;
}

// 10 simulated seconds: controllers + physics + referee, whatever happens on the field.
// vector_robots: robots in AVX2 lanes where the CPU has them (the default), else one by one.
void free_kick_10s(benchmark::State& state, bool vector_robots) {
  std::uint64_t seed = 1;
  EpisodeConfig cfg = bench_config();
  cfg.world.vector_robots = vector_robots;
  for (auto _ : state) {
    Episode ep(cfg, make_attacker(), make_defender());
    Rng rng(seed++);
    setup_free_kick(ep.world(), ep.referee(), {TeamColor::kBlue, {1.0, -1.0}, 6, 6, 0.3}, rng);
    // Keep stepping the world after an early end, so every iteration is 10 s.
    while (ep.world().time() < 10.0 - 1e-9) {
      if (!ep.step()) ep.world().step();
    }
    benchmark::DoNotOptimize(ep.world().ball().pos);
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(10.0 * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
void BM_FreeKick10s(benchmark::State& state) { free_kick_10s(state, true); }
BENCHMARK(BM_FreeKick10s)->Unit(benchmark::kMillisecond);
// The same with the one-by-one robot step (bit-identical results): the AVX2 gain.
void BM_FreeKick10sScalarRobots(benchmark::State& state) { free_kick_10s(state, false); }
BENCHMARK(BM_FreeKick10sScalarRobots)->Unit(benchmark::kMillisecond);

// Physics only: 12 robots driving around, the ball rolling.
void BM_WorldStep12Robots(benchmark::State& state) {
  WorldConfig c;
  c.rules = RuleSet::division_b();
  World w(c);
  Rng rng(3);
  for (int i = 0; i < 12; ++i)
    w.add_robot(i % 2 ? TeamColor::kYellow : TeamColor::kBlue, static_cast<std::uint32_t>(i / 2),
                {rng.uniform(-4, 4), rng.uniform(-2.5, 2.5)}, rng.uniform(-3, 3));
  for (int i = 0; i < 12; ++i) w.set_command(i, SimCommand::local({1.5, 0.3}, 0.5));
  w.teleport_ball({0, 0, 0}, {2, 1, 0});
  for (auto _ : state) {
    w.step();
    benchmark::DoNotOptimize(w.ball().pos);
  }
}
BENCHMARK(BM_WorldStep12Robots);

// Roll-out primitives (lib/model).
void BM_FlatBallTimeToPoint(benchmark::State& state) {
  BallParams p;
  double x = 0;
  for (auto _ : state) {
    FlatBall b = FlatBall::kicked({0, 0}, {5.0, 0.5 + x}, p);
    benchmark::DoNotOptimize(b.time_to_point({4, 0.4}, 0.1));
    x += 1e-9;
  }
}
BENCHMARK(BM_FlatBallTimeToPoint);

void BM_ChipBallTouchdowns(benchmark::State& state) {
  BallParams p;
  double x = 0;
  for (auto _ : state) {
    ChipBall c(Vec2(0, 0), chip_velocity(6.5, 0.7 + x, 0.2), p);
    benchmark::DoNotOptimize(c.touchable_windows());
    x += 1e-9;
  }
}
BENCHMARK(BM_ChipBallTouchdowns);

void BM_TimeToReach(benchmark::State& state) {
  MotionLimits l = MotionLimits::opponent();
  double x = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(time_to_reach({0, 0}, {0.5, -0.3}, {2.0 + x, 1.0}, l));
    x += 1e-9;
  }
}
BENCHMARK(BM_TimeToReach);

void BM_Interception(benchmark::State& state) {
  BallTrajectory ball(FlatBall::kicked({0, 0}, {4, 0}, BallParams{}));
  InterceptOptions o;
  o.dt = 0.05;
  o.t_max = 3;
  for (auto _ : state) benchmark::DoNotOptimize(earliest_interception(ball, {2, 1}, {0, 0}, MotionLimits::opponent(), o));
}
BENCHMARK(BM_Interception);

}  // namespace
