#include "eval/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <set>
#include <thread>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/rng.hpp"
#include "core/signals.hpp"

namespace sslkit::eval {

using nlohmann::json;

std::string Policy::name() const {
  switch (kind) {
    case Kind::kPlanner: return "planner";
    case Kind::kPrimitive: return "primitive";
    case Kind::kRandom: return "random";
    case Kind::kFixed: return "fixed:" + routine;
    case Kind::kPlannerInitial: return "planner+initial";
  }
  return "?";
}

std::string Policy::seed_name() const { return kind == Kind::kPlannerInitial ? "planner" : name(); }

std::vector<Policy> Policy::parse_list(const std::string& text) {
  std::vector<Policy> out;
  std::set<std::string> seen;
  std::size_t start = 0;
  while (start <= text.size()) {
    auto comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    start = comma == std::string::npos ? text.size() + 1 : comma + 1;
    Policy p;
    if (item == "planner") {
      p.kind = Policy::Kind::kPlanner;
    } else if (item == "primitive") {
      p.kind = Policy::Kind::kPrimitive;
    } else if (item == "planner+initial") {
      p.kind = Policy::Kind::kPlannerInitial;
    } else if (item == "random") {
      p.kind = Policy::Kind::kRandom;
    } else if (item.rfind("fixed:", 0) == 0 && item.size() > 6) {
      p.kind = Policy::Kind::kFixed;
      p.routine = item.substr(6);
    } else {
      throw UsageError("unknown policy '" + item + "' (planner, planner+initial, primitive, random or fixed:ROUTINE)",
                       "--policy");
    }
    if (!seen.insert(p.name()).second) throw UsageError("policy '" + item + "' given twice", "--policy");
    out.push_back(p);
  }
  if (out.empty()) throw UsageError("no policy given", "--policy");
  return out;
}

std::uint64_t name_key(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string content_hash(const json& j) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(name_key(j.dump())));
  return buf;
}

json BatchConfig::to_json() const {
  json opps = json::array();
  for (const auto& o : opponents) opps.push_back({{"name", o.name}, {"hash", o.hash}});
  json pols = json::array();
  for (const auto& p : policies) pols.push_back(p.name());
  const Field& f = rules.field;
  return {{"seed", seed},
          {"kicks", kicks},
          {"mode", mode},
          {"rules", rules.name},
          {"field",
           {{"length", f.length},
            {"width", f.width},
            {"goal_width", f.goal_width},
            {"goal_depth", f.goal_depth},
            {"penalty_area_depth", f.penalty_area_depth},
            {"penalty_area_width", f.penalty_area_width},
            {"boundary_width", f.boundary_width},
            {"defense_stretch", f.defense_stretch},
            {"defense_shape", f.defense_shape == DefenseAreaShape::kQuarterCircles ? "quarter_circles"
                                                                                   : "rectangle"}}},
          {"restarts", restarts.to_json()},
          {"opponents", opps},
          {"policies", pols},
          {"extra", extra}};
}

namespace {

struct Task {
  std::uint32_t opponent, policy, index;
};

}  // namespace

KickSetup kick_setup(const BatchConfig& cfg, std::uint32_t opponent, std::uint32_t policy, std::uint32_t index) {
  if (opponent >= cfg.opponents.size() || policy >= cfg.policies.size())
    throw Error("internal: kick_setup of an opponent or policy the batch does not have");
  KickSetup setup;
  setup.opponent = &cfg.opponents[opponent];
  setup.policy = &cfg.policies[policy];
  setup.opponent_index = opponent;
  setup.policy_index = policy;
  setup.index = index;
  const std::uint64_t scene_key = name_key(setup.opponent->name) ^ (std::uint64_t{index} * 0xD1B54A32D192ED03ull);
  Rng scene = Rng::derive(cfg.seed, scene_key);
  const RestartDistribution::Sample restart = cfg.restarts.sample(cfg.rules.field, scene);
  setup.restart = restart.pos;
  setup.zone = cfg.restarts.zones[restart.zone].name;
  setup.scene_seed = scene.next();
  setup.kick_seed = Rng::derive(cfg.seed, scene_key ^ name_key(setup.policy->seed_name())).next();
  return setup;
}

Report run_batch(const BatchConfig& cfg, const SimulatorFactory& factory, const RunOptions& opt) {
  if (cfg.opponents.empty()) throw UsageError("no opponent models");
  if (cfg.policies.empty()) throw UsageError("no policies");
  if (cfg.restarts.zones.empty()) throw UsageError("the restart distribution has no zones");
  {
    std::set<std::string> names;
    for (const auto& o : cfg.opponents)
      if (!names.insert(o.name).second)
        throw UsageError("two opponent models are named '" + o.name + "'", o.source);
  }

  // The kick indices of this shard, and one task per (opponent, index, policy).
  std::vector<Task> tasks;
  for (std::uint32_t o = 0; o < cfg.opponents.size(); ++o)
    for (std::uint32_t i = 0; i < cfg.kicks; ++i)
      if (opt.shard.holds(i))
        for (std::uint32_t p = 0; p < cfg.policies.size(); ++p) tasks.push_back({o, p, i});

  // Restarts are drawn up front (cheap) from the scene stream, so they are
  // identical for every policy and independent of scheduling.
  std::vector<KickSetup> setups(tasks.size());
  for (std::size_t t = 0; t < tasks.size(); ++t) setups[t] = kick_setup(cfg, tasks[t].opponent, tasks[t].policy, tasks[t].index);

  std::vector<KickRecord> records(tasks.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> abort{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;

  auto worker = [&] {
    try {
      std::unique_ptr<KickSimulator> sim = factory();
      for (;;) {
        if (abort.load(std::memory_order_relaxed)) return;
        if (stop_requested()) {
          abort = true;
          return;
        }
        std::size_t t = next.fetch_add(1);
        if (t >= tasks.size()) return;
        const Task& k = tasks[t];
        const KickSetup& setup = setups[t];
        KickResult res = sim->play(setup);
        KickRecord& r = records[t];
        r.index = k.index;
        r.outcome = res.outcome;
        r.zone = setup.zone;
        r.restart = setup.restart;
        r.shot_origin = res.shot_origin;
        r.quantize();
        done.fetch_add(1, std::memory_order_relaxed);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      abort = true;
    }
  };

  unsigned threads = opt.threads ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, tasks.size())));
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (unsigned i = 0; i < threads; ++i) pool.emplace_back(worker);
  {
    std::optional<Progress> progress;
    if (opt.progress) progress.emplace("kicks", tasks.size(), "kicks");
    while (done.load() < tasks.size() && !abort.load()) {
      if (progress) progress->update(done.load());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (progress) progress->update(done.load());
  }
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  if (abort.load() || done.load() != tasks.size())
    throw Error("interrupted after " + std::to_string(done.load()) + " of " + std::to_string(tasks.size()) +
                " kicks; no report written");

  Report rep;
  rep.config = cfg.to_json();
  rep.coverage.count = opt.shard.count;
  rep.coverage.present = {opt.shard.index};
  for (const auto& o : cfg.opponents)
    for (const auto& p : cfg.policies) rep.cells.push_back(Cell{o.name, p.name(), {}});
  for (std::size_t t = 0; t < tasks.size(); ++t)
    rep.cells[tasks[t].opponent * cfg.policies.size() + tasks[t].policy].kicks.push_back(std::move(records[t]));
  for (auto& c : rep.cells)
    std::sort(c.kicks.begin(), c.kicks.end(), [](const KickRecord& a, const KickRecord& b) { return a.index < b.index; });
  return rep;
}

}  // namespace sslkit::eval
