// ssl-evaluate run throughput: free kicks per second through the physics kick
// simulator (fast mode: truth -> policy -> physics) against the five built-in
// defence models, on 1 and 2 worker threads (the 1-thread run is the baseline
// side by side; the reports are identical, only the wall time may differ).
#include <benchmark/benchmark.h>

#include "eval/defense_model.hpp"
#include "eval/kick_sim.hpp"
#include "eval/runner.hpp"

namespace {

void BM_FastKicks(benchmark::State& state) {
  using namespace sslkit::eval;
  BatchConfig cfg;
  cfg.seed = 7;
  cfg.kicks = static_cast<std::uint32_t>(state.range(1));
  cfg.opponents = load_opponents({});
  cfg.policies = Policy::parse_list("primitive");
  auto factory = make_kick_simulator(cfg, {});
  std::size_t kicks = 0;
  for (auto _ : state) {
    Report r = run_batch(cfg, factory, {static_cast<unsigned>(state.range(0)), {}, false});
    for (const auto& c : r.cells) kicks += c.kicks.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["kicks/s"] = benchmark::Counter(static_cast<double>(kicks), benchmark::Counter::kIsRate);
}
// threads, kicks per opponent (x5 opponents)
BENCHMARK(BM_FastKicks)->Args({1, 40})->Args({2, 40})->Args({2, 200})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
