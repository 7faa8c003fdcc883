#pragma once
// `ssl-evaluate run` as a library call: options as the user gives them ->
// BatchConfig (opponents loaded, policies parsed, restarts, rules) -> run_batch
// with the physics kick simulator -> Report. The tool's main only parses options.
#include <cstdint>
#include <string>
#include <vector>

#include "eval/kick_sim.hpp"
#include "eval/report.hpp"
#include "eval/runner.hpp"

namespace sslkit::eval {

struct BatchOptions {
  std::vector<std::string> opponents;   // empty: built-ins
  std::uint32_t kicks = 200;
  std::string policies = "primitive,planner";
  // --initial-action [OPPONENT=]FILE...: per-opponent configurations (data/opponents/*.json,
  // the format ssl-plan-freekick --opponent reads); only their initial_action and zone_routines
  // (learn-routines) are used, by the
  // policy planner+initial (added to the policies when missing). FILE alone applies to the
  // opponent model of the file's "name"; OPPONENT=FILE to that model; *=FILE to every model
  // without its own.
  std::vector<std::string> initial_actions;
  std::uint64_t seed = 1;
  std::string rules = "2017";
  std::string restarts;                 // FILE, optional
  std::string routines;                 // FILE, optional (planner)
  bool fast = false;                    // truth -> policy -> physics; default: the full chain
  unsigned threads = 0;
  std::string shard;                    // "K/N", optional
  bool progress = true;
};

// Validates and resolves everything (UsageError / DataError before any kick).
BatchConfig make_batch_config(const BatchOptions& o);
// The attackers available in this build for the configured policies.
KickSimSettings make_kick_settings(const BatchOptions& o, const BatchConfig& cfg);
struct ChainProfile;  // eval/full_chain.hpp
KickSimSettings make_kick_settings(const BatchOptions& o, const BatchConfig& cfg, ChainProfile* profile);
Report run_evaluation(const BatchOptions& o);
// run_evaluation with the full chain's per-stage CPU times (profile may be null).
Report run_evaluation(const BatchOptions& o, ChainProfile* profile);

}  // namespace sslkit::eval
