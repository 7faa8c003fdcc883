// ssl-radio: Send robot commands to robots or a simulator; robot feedback back into the stream.
// The capability is not built yet; the tool says so instead of pretending.
#include "core/cli.hpp"

namespace {
constexpr const char* kExamples =
    "  ssl-plan-freekick --team blue | ssl-radio --out grsim://127.0.0.1:20011\n"
    "";
}

int main(int argc, char** argv) {
  sslkit::Tool tool(argc, argv, {"ssl-radio", "Send robot commands to robots or a simulator; robot feedback back into the stream (not implemented yet)", kExamples});
  return tool.run([] { return sslkit::not_implemented("the radio sender"); });
}
