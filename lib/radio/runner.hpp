#pragma once
// ssl-radio's main loop: envelopes in (a reader thread), cycles out at the sender's times,
// feedback out as envelopes, stop cycles at the end.
//
//   sslkit::radio::run_radio(source, *transport, sink, opts, stderr);
//
// The input is read on its own thread, because stream readers block and the send cycle must
// not wait for them; each message is time-stamped on arrival (monotonic clock) and handed to
// the loop through a self-pipe, so a fresh command is sent within microseconds.
// The run ends at end of input, on SIGINT/SIGTERM (sslkit::stop_requested()) or on an input
// error; in every case stop cycles are sent first (opts.stop_cycles of them, min_gap apart).
#include <cstdint>
#include <cstdio>
#include <functional>

#include "radio/sender.hpp"

namespace sslkit {
class Envelope;
}

namespace sslkit::radio {

class Transport;

struct RunOptions {
  SenderConfig sender;
  int stop_cycles = 3;             // stop cycles sent at the end (lost packets are not re-sent)
  bool stats = false;              // print LinkStats::report to the stats stream
  double stats_interval_s = 1.0;   // how often [s]; the final report is always printed
  // Team fixed by the user; otherwise the first RobotCommands' team decides (blue if unset).
  bool team_given = true;
};

struct RunResult {
  std::uint64_t messages_in = 0;   // RobotCommands envelopes taken
  std::uint64_t cycles = 0;        // cycles sent, stop cycles included
  std::uint64_t feedback_out = 0;  // feedback envelopes written
  bool interrupted = false;        // SIGINT/SIGTERM
};

// Reads the next envelope, waiting at most timeout_ms: returns 1 for a message, 0 on timeout,
// -1 at end of input. Called on the reader thread only (which rechecks between calls whether
// the run is over); it may still be running briefly after run_radio returned, so capture by
// value or shared_ptr.
using EnvelopeSource = std::function<int(sslkit::Envelope&, int timeout_ms)>;
// Receives each feedback envelope (on the calling thread).
using EnvelopeSink = std::function<void(const sslkit::Envelope&)>;

// Throws what the source or the transport throws, after the stop cycles went out.
RunResult run_radio(EnvelopeSource source, Transport& out, const EnvelopeSink& feedback,
                    const RunOptions& opts, std::FILE* stats_out);

}  // namespace sslkit::radio
