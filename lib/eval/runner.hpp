#pragma once
// The batch runner: plays N free kicks per (opponent, policy) with a pluggable
// kick simulator, on several threads, and gathers a Report.
//
// Determinism: every kick's randomness derives from the run seed and the
// kick's identity (opponent name, policy name, kick index) via
// sslkit::Rng::derive, never from the thread or the order of execution, so
// the report is the same for any thread count and any --shard split.
// The restart position of kick i against opponent o is the same for every
// policy (common random numbers: policies are compared on the same kicks).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/report.hpp"
#include "eval/restarts.hpp"
#include "geom/rules.hpp"

namespace sslkit::eval {

// What plays our free kick (issue 9): the MAXQ-OP planner, SRC's "primitive
// routine" baseline, a uniformly random routine per kick, one fixed routine, or
// the planner with the opponent's initial action forced (--initial-action; SRC's
// Table 4 change).
struct Policy {
  enum class Kind { kPlanner, kPrimitive, kRandom, kFixed, kPlannerInitial };
  Kind kind = Kind::kPlanner;
  std::string routine;  // kFixed only
  std::string name() const;  // "planner", "primitive", "random", "fixed:NAME", "planner+initial"
  // The name the kick seed derives from: planner+initial shares the planner's, so the
  // two differ only by the initial action (a paired comparison).
  std::string seed_name() const;
  // "planner,primitive,fixed:near-post"; UsageError on an unknown name or a duplicate.
  static std::vector<Policy> parse_list(const std::string& text);
};

// An opponent defence model as loaded from JSON: the name it is reported
// under, the file it came from and its parsed content. `hash` fingerprints the
// content so reports of different model versions never merge.
struct DefenseModel;  // eval/defense_model.hpp
struct OpponentModel {
  std::string name;
  std::string source;       // file path, or "builtin:NAME"
  nlohmann::json content;   // the whole model document
  std::string hash;         // 16 hex digits (FNV-1a 64 of the canonical JSON)
  std::shared_ptr<const DefenseModel> model;  // parsed (set by load_opponents)
};
std::string content_hash(const nlohmann::json& j);

// Stable 64-bit key of a string (FNV-1a), used to derive seeds from names.
std::uint64_t name_key(const std::string& s);

// One kick as handed to the simulator.
struct KickSetup {
  const OpponentModel* opponent = nullptr;
  const Policy* policy = nullptr;
  std::size_t opponent_index = 0, policy_index = 0;
  std::uint32_t index = 0;        // kick index
  Vec2 restart = Vec2::Zero();    // ball at the restart, attack frame [m]
  std::string zone;               // restart zone name
  std::uint64_t scene_seed = 0;   // same for every policy (opponent jitter, noise common to the scene)
  std::uint64_t kick_seed = 0;    // this policy's own randomness (planner sampling, execution noise)
};

struct KickResult {
  Outcome outcome = Outcome::kTimeout;
  std::optional<Vec2> shot_origin;  // attack frame [m]
};

// Plays one kick. One instance per worker thread (it may keep caches); play()
// must depend only on its argument, never on earlier calls.
class KickSimulator {
 public:
  virtual ~KickSimulator() = default;
  virtual KickResult play(const KickSetup& kick) = 0;
};
using SimulatorFactory = std::function<std::unique_ptr<KickSimulator>()>;

struct BatchConfig {
  std::uint64_t seed = 1;
  std::uint32_t kicks = 200;              // per (opponent, policy)
  std::vector<OpponentModel> opponents;
  std::vector<Policy> policies;
  RuleSet rules = RuleSet::rules_2017();
  RestartDistribution restarts = RestartDistribution::default_mix(RuleSet::rules_2017());
  std::string mode = "fast";              // "fast" or "full"
  nlohmann::json extra = nlohmann::json::object();  // e.g. initial actions, simulator settings
  // The configuration echo stored in the report (no machine- or time-dependent values).
  nlohmann::json to_json() const;
};

struct RunOptions {
  unsigned threads = 0;  // 0: std::thread::hardware_concurrency()
  Shard shard;
  bool progress = true;  // draw sslkit::Progress (shown only on a terminal)
};

// Kick `index` of opponent `opponent` and policy `policy` (indices into cfg) as run_batch hands it
// to the simulator: restart, zone and seeds; e.g. to look at a kick's scene without playing it.
KickSetup kick_setup(const BatchConfig& cfg, std::uint32_t opponent, std::uint32_t policy, std::uint32_t index);

// Runs the batch. Exceptions from the simulator stop all workers and are
// rethrown; SIGINT/SIGTERM (sslkit::stop_requested) stop it with an Error.
Report run_batch(const BatchConfig& config, const SimulatorFactory& factory, const RunOptions& options);

}  // namespace sslkit::eval
