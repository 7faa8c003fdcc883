// ssl-plan-freekick: Plan free kicks with MAXQ-OP over predefined routines.
// The capability is not built yet; the tool says so instead of pretending.
#include "core/cli.hpp"

namespace {
constexpr const char* kExamples =
    "  ssl-vision-fuse | ssl-plan-freekick --team blue | ssl-radio --out serial:/dev/ttyACM0\n"
    "";
}

int main(int argc, char** argv) {
  sslkit::Tool tool(argc, argv, {"ssl-plan-freekick", "Plan free kicks with MAXQ-OP over predefined routines (not implemented yet)", kExamples});
  return tool.run([] { return sslkit::not_implemented("free-kick planning"); });
}
