#pragma once
// Logs of free kicks against a known defence model, recorded through lib/sim's
// camera model and referee model into an SSL log file: what `fit` is tested on
// (generate from a model, recover the model), and what the demo cuts with
// ssl-logcut. Our team ("sslkit", blue, attacking +x) plays the primitive
// routine; the defending team is named after the model.
#include <cstdint>
#include <string>

#include "eval/defense_model.hpp"
#include "eval/restarts.hpp"

namespace sslkit::eval {

struct RecordOptions {
  int kicks = 20;
  std::uint64_t seed = 1;
  std::string rules = "2017";
  int cameras = 4;
  double start_time = 1767225600.0;  // [s] Unix time of the first kick (2026-01-01)
};

struct RecordSummary {
  int kicks = 0;
  std::uint64_t vision_frames = 0, referee_messages = 0;
};

RecordSummary record_free_kicks(const DefenseModel& model, const std::string& path, const RecordOptions& opt);

}  // namespace sslkit::eval
