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

// The full chain (default mode): camera model -> fusion -> policy -> radio codec -> physics,
// 2 worker threads, with the CPU time per kick of each stage as counters (ms/kick).
// The bar (1000 full-chain kicks <= 60 s on 2 cores) is the whole-tool run recorded in
// /work/notes/bench-eval.md; this is the quick, repeatable side-by-side figure.
#include "eval/batch.hpp"
#include "eval/full_chain.hpp"

namespace {

void full_chain(benchmark::State& state, const char* policy, bool fast) {
  using namespace sslkit::eval;
  BatchOptions o;
  o.kicks = static_cast<std::uint32_t>(state.range(0));
  o.policies = policy;
  o.seed = 7;
  o.threads = 2;
  o.progress = false;
  o.fast = fast;
  std::size_t kicks = 0;
  ChainProfile prof;
  for (auto _ : state) {
    Report r = run_evaluation(o, &prof);
    for (const auto& c : r.cells) kicks += c.kicks.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["kicks/s"] = benchmark::Counter(static_cast<double>(kicks), benchmark::Counter::kIsRate);
  if (prof.kicks > 0) {
    const double n = static_cast<double>(prof.kicks);
    state.counters["camera_ms/kick"] = prof.camera * 1e3 / n;
    state.counters["fusion_ms/kick"] = prof.fusion * 1e3 / n;
    state.counters["policy_ms/kick"] = prof.planner * 1e3 / n;
    state.counters["radio_ms/kick"] = prof.radio * 1e3 / n;
    state.counters["frames/kick"] = static_cast<double>(prof.frames) / n;
  }
}
void BM_FullChainPrimitive(benchmark::State& s) { full_chain(s, "primitive", false); }
void BM_FastPrimitive(benchmark::State& s) { full_chain(s, "primitive", true); }
void BM_FullChainPlanner(benchmark::State& s) { full_chain(s, "planner", false); }
void BM_FastPlanner(benchmark::State& s) { full_chain(s, "planner", true); }
// kicks per opponent (x5 built-in opponents); fast mode side by side as the baseline
BENCHMARK(BM_FullChainPrimitive)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FastPrimitive)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullChainPlanner)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FastPlanner)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
