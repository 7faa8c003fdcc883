// ssl-evaluate: Simulate and evaluate free kicks against opponent defence models.
// The capability is not built yet; the tool says so instead of pretending.
#include "core/cli.hpp"

namespace {
constexpr const char* kExamples =
    "  ssl-evaluate run --kicks 200 --seed 7 --json report.json\n"
    "";
}

int main(int argc, char** argv) {
  sslkit::Tool tool(argc, argv, {"ssl-evaluate", "Simulate and evaluate free kicks against opponent defence models (not implemented yet)", kExamples});
  return tool.run([] { return sslkit::not_implemented("free-kick evaluation"); });
}
