// ssl-vision-fuse: Fuse SSL-Vision detections from several cameras into one world state.
// The capability is not built yet; the tool says so instead of pretending.
#include "core/cli.hpp"

namespace {
constexpr const char* kExamples =
    "  ssl-vision-fuse --in udp://224.5.23.2:10006 --referee udp://224.5.23.1:10003 | ssl-plan-freekick --team blue\n"
    "  ssl-vision-fuse --in match.log.gz -o world.jsonl\n"
    "";
}

int main(int argc, char** argv) {
  sslkit::Tool tool(argc, argv, {"ssl-vision-fuse", "Fuse SSL-Vision detections from several cameras into one world state (not implemented yet)", kExamples});
  return tool.run([] { return sslkit::not_implemented("multi-camera fusion"); });
}
