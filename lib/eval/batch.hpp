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
  std::string initial_action;           // FILE, optional
  std::uint64_t seed = 1;
  std::string rules = "2017";
  std::string restarts;                 // FILE, optional
  std::string routines;                 // FILE, optional (planner)
  bool fast = false;
  unsigned threads = 0;
  std::string shard;                    // "K/N", optional
  bool progress = true;
};

// Validates and resolves everything (UsageError / DataError before any kick).
BatchConfig make_batch_config(const BatchOptions& o);
// The attackers available in this build for the configured policies.
KickSimSettings make_kick_settings(const BatchOptions& o, const BatchConfig& cfg);
Report run_evaluation(const BatchOptions& o);

}  // namespace sslkit::eval
