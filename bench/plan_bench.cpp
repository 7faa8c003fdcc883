// Planner benchmarks (issue #6 bars): one roll-out (interception race), the full choice among
// all 60 routines, the per-frame refinement (p99 reported as a counter), the anytime answer
// (wall time to the returned decision incl. preparation, p99 and overshoot reported).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "plan/fk_fixture.hpp"
#include "core/time.hpp"
#include "plan/freekick_planner.hpp"

using namespace sslkit;
using namespace sslkit::plan;

namespace {

const RuleSet& rules() {
  static RuleSet r = RuleSet::division_b();
  return r;
}
const RoutineBook& book() {
  static RoutineBook b = RoutineBook::load(fk_test::routines_path(), rules());
  return b;
}

// The tests' Div B corner kick, 6 v 6.
FkState corner() { return fk_test::corner_state(rules().field); }

void BM_Rollout(benchmark::State& st) {
  FkState s = corner();
  RaceParams p;
  const Field& f = rules().field;
  int i = 0;
  for (auto _ : st) {
    // Vary the target so nothing is hoisted out of the loop.
    Kick k{s.ball, Vec2(2.5 + 0.01 * (i & 63), -1.0 + 0.02 * (i & 31)), 4.5, (i & 1) != 0};
    benchmark::DoNotOptimize(pass_race(s, k, 2, p, f));
    ++i;
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Rollout);

void BM_FullChoice60(benchmark::State& st) {
  OpponentConfig opp;
  PlannerOptions o;
  o.search.match_zone = false;  // all 60 routines, not only the 15 of the zone
  o.seed = 3;
  FreeKickPlanner pl(book(), opp, rules(), o);
  FkState s = corner();
  std::uint64_t rollouts = 0, nodes = 0;
  std::size_t routines = 0;
  for (auto _ : st) {
    Decision d = pl.decide(s, 0);
    benchmark::DoNotOptimize(d.value);
    rollouts = d.rollouts;
    nodes = d.nodes;
    routines = pl.domain().contexts().size();
  }
  st.counters["routines"] = static_cast<double>(routines);
  st.counters["rollouts"] = static_cast<double>(rollouts);
  st.counters["nodes"] = static_cast<double>(nodes);
  st.counters["rollouts/s"] = benchmark::Counter(static_cast<double>(rollouts) * static_cast<double>(st.iterations()),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FullChoice60)->Unit(benchmark::kMillisecond);

// The per-frame work of the controller: re-plan the top 3 routines with a 2500-node budget
// while the world moves a little every frame. p99 over the frames is reported.
void BM_RefineFrame(benchmark::State& st) {
  OpponentConfig opp;
  PlannerOptions o;
  o.max_nodes = 2500;
  FreeKickPlanner pl(book(), opp, rules(), o);
  FkState s = corner();
  std::vector<int> top;
  {
    FreeKickPlanner full(book(), opp, rules(), PlannerOptions{});
    Decision d = full.decide(s, 0);
    for (std::size_t i = 0; i < d.alternatives.size() && i < 3; ++i) top.push_back(book().find(d.alternatives[i].routine));
  }
  std::vector<double> ms, wall;
  int frame = 0;
  for (auto _ : st) {
    FkState f = s;
    f.t = 0.016 * (frame % 200);
    for (int j = 0; j < f.n_theirs; ++j) f.theirs[static_cast<std::size_t>(j)].pos += Vec2(0.002 * (frame % 50), -0.001 * (frame % 70));
    // Thread CPU time: the bar is "on one core"; the shared machine's wall clock is also given.
    timespec c0, c1;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    auto t0 = std::chrono::steady_clock::now();
    Decision d = pl.decide(f, 0, &top);
    auto t1 = std::chrono::steady_clock::now();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    benchmark::DoNotOptimize(d.value);
    ms.push_back(static_cast<double>(c1.tv_sec - c0.tv_sec) * 1e3 + static_cast<double>(c1.tv_nsec - c0.tv_nsec) * 1e-6);
    wall.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    ++frame;
  }
  std::sort(ms.begin(), ms.end());
  if (!ms.empty()) {
    st.counters["p50_ms"] = ms[ms.size() / 2];
    st.counters["p99_ms"] = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
    st.counters["max_ms"] = ms.back();
    std::sort(wall.begin(), wall.end());
    st.counters["wall_p99_ms"] = wall[std::min(wall.size() - 1, wall.size() * 99 / 100)];
  }
}
BENCHMARK(BM_RefineFrame)->Unit(benchmark::kMillisecond)->Iterations(1000);

// Anytime (issue #6: "a valid command after 1 ms"): all 60 routines, a wall-time budget of
// Arg microseconds counted from the call (the routines' preparation included). Per call: wall
// time until the decision is back, overshoot past the budget, and whether the decision is a
// legal command (FreeKickPlanner::check_decision) and the same routine + first action as the
// unlimited choice. Median / p99 / max over all calls of one run. Counters: wall_* (call to
// return), over_p99 (wall p99 - budget), cpu_p99 (thread CPU), stop_* (search noticing the
// deadline -> decision back), detect_p99 (noticing - (call start + budget): negative = early,
// thanks to the stop reserve), valid_fraction, same_as_full, defaulted, nodes (mean).
void BM_Anytime(benchmark::State& st) {
  OpponentConfig opp;
  PlannerOptions o;
  o.search.match_zone = false;
  o.seed = 3;
  const double budget = static_cast<double>(st.range(0)) * 1e-6;
  FreeKickPlanner pl(book(), opp, rules(), o);
  FkState s = corner();
  Decision full = FreeKickPlanner(book(), opp, rules(), o).decide(s, 0);
  std::vector<double> wall, cpu, after, detect;
  double valid = 0, same = 0, nodes = 0, defaulted = 0;
  for (auto _ : st) {
    timespec c0, c1;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    auto t0 = std::chrono::steady_clock::now();
    Decision d = pl.decide_within(s, 0, nullptr, budget);
    auto t1 = std::chrono::steady_clock::now();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    wall.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    cpu.push_back(static_cast<double>(c1.tv_sec - c0.tv_sec) * 1e3 + static_cast<double>(c1.tv_nsec - c0.tv_nsec) * 1e-6);
    st.PauseTiming();
    // From the search noticing the deadline to the decision being back (the stop's own cost).
    // And from the deadline to the search noticing it (one expansion at most, unless preempted).
    if (d.spent_ns > 0) {
      const auto ns = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
      };
      after.push_back(1e-6 * static_cast<double>(ns(t1) - d.spent_ns));
      detect.push_back(1e-6 * static_cast<double>(d.spent_ns - ns(t0)) - budget * 1e3);
    }
    valid += pl.check_decision(d, s).empty() ? 1 : 0;
    same += d.routine == full.routine && d.first == full.first ? 1 : 0;
    nodes += static_cast<double>(d.nodes);
    defaulted += d.defaulted ? 1 : 0;
    st.ResumeTiming();
  }
  const double n = static_cast<double>(wall.size());
  auto pct = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  st.counters["budget_ms"] = budget * 1e3;
  st.counters["wall_p50_ms"] = pct(wall, 0.5);
  st.counters["wall_p99_ms"] = pct(wall, 0.99);
  st.counters["wall_max_ms"] = pct(wall, 1.0);
  st.counters["over_p99_ms"] = pct(wall, 0.99) - budget * 1e3;
  st.counters["cpu_p99_ms"] = pct(cpu, 0.99);
  if (!after.empty()) {
    st.counters["stop_p50_ms"] = pct(after, 0.5);
    st.counters["stop_p99_ms"] = pct(after, 0.99);
    st.counters["detect_p99_ms"] = pct(detect, 0.99);
  }
  st.counters["valid_fraction"] = valid / n;
  st.counters["same_as_full"] = same / n;
  st.counters["defaulted"] = defaulted / n;
  st.counters["nodes"] = nodes / n;
}
BENCHMARK(BM_Anytime)->Arg(0)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// The part of every decision before the search: resolving the 60 routines for the kick.
void BM_Prepare60(benchmark::State& st) {
  OpponentConfig opp;
  SearchOptions so;
  so.match_zone = false;
  FreeKickDomain dom(book(), opp, rules(), so);
  FkState s = corner();
  for (auto _ : st) {
    dom.prepare(s, 0);
    benchmark::DoNotOptimize(dom.contexts().data());
  }
}
BENCHMARK(BM_Prepare60)->Unit(benchmark::kMicrosecond);

// The deadline check's clock read (done before every expansion when a time budget is set).
void BM_DeadlineClock(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(monotonic_ns());
}
BENCHMARK(BM_DeadlineClock);

// The full choice with a deadline that is never reached: the same decision as BM_FullChoice60,
// and the cost of the per-expansion clock check.
void BM_FullChoice60Deadline(benchmark::State& st) {
  OpponentConfig opp;
  PlannerOptions o;
  o.search.match_zone = false;
  o.seed = 3;
  FreeKickPlanner pl(book(), opp, rules(), o);
  FkState s = corner();
  for (auto _ : st) {
    Decision d = pl.decide_within(s, 0, nullptr, 10.0);
    benchmark::DoNotOptimize(d.value);
  }
}
BENCHMARK(BM_FullChoice60Deadline)->Unit(benchmark::kMillisecond);

}  // namespace
