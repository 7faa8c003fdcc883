#pragma once
// The stream side of ssl-plan-freekick: envelopes in (world states and referee messages, from
// one stream or a separate referee endpoint), robot commands and plan records out. The tool's
// main only parses options and calls run_plan_stream.
#include <string>

#include "plan/controller.hpp"

namespace sslkit::plan {

struct StreamLoopOptions {
  std::string in = "-";        // envelopes with world (and referee) payloads
  std::string referee;         // optional extra referee endpoint (e.g. udp://224.5.23.1:10003)
  std::string out = "-";
  std::string format = "json"; // json | pb
  std::string source = "ssl-plan-freekick";
};

// Runs until the inputs end or a stop is requested. Returns the exit code (1 if an input was
// damaged). Output envelopes carry the triggering world envelope's t_ns, so the same input
// gives byte-identical output.
int run_plan_stream(Controller& controller, const StreamLoopOptions& opt);

}  // namespace sslkit::plan
