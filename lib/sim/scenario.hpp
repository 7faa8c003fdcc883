#pragma once
// Scenario logs for vision fusion and the log tools (`ssl-evaluate generate`):
// a simulated episode seen through the camera model, written as SSL log records
// (vision type 4 with geometry packets, referee type 3) in receive-time order,
// plus the ground truth as a stream of sslkit.Envelope{truth: WorldState}.
//
// Scenarios: static, moving, flat-kicks, chips, passes, camera-seams, free-kick.
// Everything random comes from one seed; the same options give the same bytes.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/camera.hpp"
#include "sim/episode.hpp"

namespace sslkit {
class Envelope;
}

namespace sslkit::sim {

// Names accepted by GenerateOptions::scenarios.
const std::vector<std::string>& scenario_names();
// One line per scenario for --help.
std::string scenario_help();

struct GenerateOptions {
  std::vector<std::string> scenarios = {"free-kick"};
  std::uint64_t seed = 1;
  std::string rules = "div-a";          // "2017", "div-a", "div-b"
  CameraConfig camera;
  double duration = 0;                   // [s] per scenario; 0 = the scenario's own length
  double truth_rate = 100;               // [Hz] truth samples (0 = none)
  double geometry_period = 3.0;          // [s] geometry packets, as ssl-vision
  double start_time = 1767225600.0;      // [s] Unix time of the first scenario (2026-01-01)
  double gap = 1.0;                      // [s] between scenarios
  double dt = 0.001;                     // [s] physics step
  int robots_per_team = 0;               // 0 = the rule set's number (capped at 8 for speed)
};

// Where the records go. log(t_ns, type, payload) gets SSL log records in time order;
// truth(env) gets the truth envelopes in time order.
struct ScenarioSink {
  std::function<void(std::int64_t t_ns, int type, const std::string& payload)> log;
  std::function<void(const Envelope& env)> truth;
};

struct ScenarioSummary {
  std::string name;
  double t_start = 0, t_end = 0;  // [s] Unix
  std::uint64_t vision_frames = 0, referee_messages = 0, truth_samples = 0;
  std::string outcome;            // free-kick: the referee outcome, else "none"
};

// Runs the scenarios. Throws UsageError for an unknown scenario or rule set.
std::vector<ScenarioSummary> generate(const GenerateOptions& opt, const ScenarioSink& sink);

}  // namespace sslkit::sim
