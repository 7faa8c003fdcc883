// ssl-logcut: Inspect, slice, merge, index and convert SSL log files.
// The capability is not built yet; the tool says so instead of pretending.
#include "core/cli.hpp"

namespace {
constexpr const char* kExamples =
    "  ssl-logcut info match.log.gz\n"
    "  ssl-logcut cut match.log.gz --command DIRECT_FREE_YELLOW --before 1s --until STOP -o kicks.log\n"
    "";
}

int main(int argc, char** argv) {
  sslkit::Tool tool(argc, argv, {"ssl-logcut", "Inspect, slice, merge, index and convert SSL log files (not implemented yet)", kExamples});
  return tool.run([] { return sslkit::not_implemented("log slicing"); });
}
