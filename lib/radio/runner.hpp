#pragma once
// ssl-radio's main loop: envelopes in (a reader thread), cycles out at the sender's times,
// feedback out as envelopes, stop cycles at the end.
//
//   sslkit::radio::run_radio(source, *transport, sink, opts, stderr);
//
// One thread: the loop waits (ppoll, ns resolution) for the input, the transport's feedback or
// the next cycle, whichever comes first; a message is time-stamped on arrival (monotonic clock)
// and a fresh command is sent right away, with no thread hand-off on the way.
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

// The command stream (lib/io's MessageSource in the tool, fakes in tests).
class CommandInput {
 public:
  virtual ~CommandInput() = default;
  // The next envelope, waiting at most timeout_ms: 1 message, 0 nothing yet, -1 end of input.
  virtual int next(sslkit::Envelope& env, int timeout_ms) = 0;
  // A descriptor that becomes readable when input arrives; -1 when there is none.
  virtual int poll_fd() const = 0;
  // next() would return without waiting (buffered data, a regular file).
  virtual bool ready() const = 0;
};
// Receives each feedback envelope (on the calling thread).
using EnvelopeSink = std::function<void(const sslkit::Envelope&)>;

// Throws what the input or the transport throws, after the stop cycles went out.
RunResult run_radio(CommandInput& in, Transport& out, const EnvelopeSink& feedback,
                    const RunOptions& opts, std::FILE* stats_out);

}  // namespace sslkit::radio
