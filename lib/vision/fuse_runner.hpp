#pragma once
// The ssl-vision-fuse loop, in the library so tests and other tools can run it:
// envelopes in (vision packets; referee passed through), world states out at
// every processed camera frame or at a fixed rate, optionally also the league's
// TrackerWrapperPacket to a second sink. Offline input runs as fast as it can
// and gives the same output for the same input.
#include <cstdint>
#include <string>

#include "vision/vision_filter.hpp"
#include "vision/world_builder.hpp"

namespace sslkit {
class MessageSource;
class MessageSink;
}  // namespace sslkit

namespace sslkit::vision {

struct FuseOptions {
  VisionParams vision;
  WorldBuilderOptions world;
  double rate = 0;              // output rate [Hz] in capture time; 0 = after every camera frame
  double predict = 0;           // latency compensation: state this far past the newest capture [s]
  bool predict_now = false;     // live: state at "now" (our clock mapped onto the capture clock)
  std::string source_name = "ssl-vision-fuse";
  std::uint64_t uuid_seed = 1;  // the tracker packet's uuid (constant per run)
  bool stats = false;           // print the filter's counters to stderr at the end
};

struct FuseResult {
  std::uint64_t inputs = 0;     // envelopes read
  std::uint64_t outputs = 0;    // world states written
  std::uint64_t passed = 0;     // referee messages passed through
  std::uint64_t ignored = 0;    // envelopes of other kinds
  bool damaged = false;         // an input reported bad data
};

// Runs until every source has ended or a stop is requested (SIGINT/SIGTERM).
// `referee` and `tracked` may be null.
FuseResult run_fusion(const FuseOptions& o, MessageSource& vision, MessageSource* referee, MessageSink& out,
                      MessageSink* tracked);

// The counters of a filter as readable lines (for --stats).
std::string describe_stats(const VisionFilter& vf);

}  // namespace sslkit::vision
