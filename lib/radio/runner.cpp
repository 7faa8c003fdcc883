#include "radio/runner.hpp"

#include <algorithm>
#include <cerrno>
#include <exception>
#include <poll.h>
#include <vector>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "core/signals.hpp"
#include "core/time.hpp"
#include "radio/stats.hpp"
#include "radio/transport.hpp"
#include "sslkit.pb.h"

namespace sslkit::radio {
namespace {

// Longest sleep of the loop: it rechecks stop_requested() at least this often.
constexpr std::int64_t kMaxWaitNs = 50'000'000;
// Messages taken per turn before the loop looks at the clock again (a file input is always
// ready; a backlog must not delay a due cycle for long).
constexpr int kMaxMessagesPerTurn = 256;

struct Ready {
  bool input = false;
  bool feedback = false;
};

// Waits until deadline (monotonic ns) or until the input or the feedback fd is readable.
Ready wait_until(std::int64_t deadline, int input_fd, int feedback_fd) {
  const std::int64_t wait = std::clamp<std::int64_t>(deadline - monotonic_ns(), 0, kMaxWaitNs);
  pollfd fds[2];
  nfds_t n = 0;
  int in_idx = -1, fb_idx = -1;
  if (input_fd >= 0) {
    in_idx = static_cast<int>(n);
    fds[n++] = {input_fd, POLLIN, 0};
  }
  if (feedback_fd >= 0) {
    fb_idx = static_cast<int>(n);
    fds[n++] = {feedback_fd, POLLIN, 0};
  }
  timespec ts{static_cast<time_t>(wait / 1'000'000'000), static_cast<long>(wait % 1'000'000'000)};
  const int r = ::ppoll(fds, n, &ts, nullptr);
  Ready out;
  if (r > 0) {
    out.input = in_idx >= 0 && (fds[in_idx].revents & (POLLIN | POLLHUP | POLLERR));
    out.feedback = fb_idx >= 0 && (fds[fb_idx].revents & (POLLIN | POLLHUP | POLLERR));
  }
  return out;
}

}  // namespace

RunResult run_radio(CommandInput& in, Transport& out, const EnvelopeSink& feedback,
                    const RunOptions& opts, std::FILE* stats_out) {
  RunResult result;
  SenderConfig scfg = opts.sender;
  bool team_fixed = opts.team_given;
  Sender sender(scfg);
  LinkStats stats(out.feedback_has_seq(), out.feedback_has_seq());
  std::vector<sslkit::RobotFeedback> fbs;
  std::uint64_t fb_seq = 0;
  std::uint64_t tx_dropped_seen = 0;
  const std::int64_t stats_period = static_cast<std::int64_t>(opts.stats_interval_s * 1e9);
  std::int64_t next_stats = monotonic_ns() + stats_period;
  std::int64_t last_sent_ns = 0;
  std::exception_ptr error;
  sslkit::Envelope env;

  auto deliver_feedback = [&] {
    fbs.clear();
    out.receive(fbs);
    if (fbs.empty()) return;
    const std::int64_t now = monotonic_ns();
    sslkit::Envelope fenv;
    fenv.set_t_ns(now_ns());
    fenv.set_source(out.describe());
    fenv.set_seq(fb_seq++);
    for (auto& fb : fbs) {
      stats.on_feedback(fb, now);
      *fenv.mutable_feedback()->add_feedback() = std::move(fb);
    }
    feedback(fenv);
    ++result.feedback_out;
  };
  auto send = [&](const Cycle& c) {
    if (c.count == 0) return;
    out.send(c);
    last_sent_ns = c.t_ns;
    stats.on_cycle(c);
    ++result.cycles;
    if (out.tx_dropped() != tx_dropped_seen) {
      stats.on_tx_dropped(out.tx_dropped() - tx_dropped_seen);
      tx_dropped_seen = out.tx_dropped();
    }
  };
  // Takes what the input has without waiting. Returns false at end of input.
  auto take_input = [&] {
    for (int k = 0; k < kMaxMessagesPerTurn; ++k) {
      const int r = in.next(env, 0);
      if (r < 0) return false;
      if (r == 0) return true;
      if (!env.has_commands()) continue;
      const auto& msg = env.commands();
      if (!team_fixed && msg.has_team() && msg.team() != ::UNKNOWN) {
        team_fixed = true;
        if ((msg.team() == ::YELLOW) != scfg.yellow && result.cycles == 0) {
          scfg.yellow = msg.team() == ::YELLOW;
          sender = Sender(scfg);  // nothing sent yet: only commands without a team are lost
        }
      }
      sender.update(msg, monotonic_ns());
      ++result.messages_in;
    }
    return true;
  };

  try {
    bool input_readable = true;  // try once at the start
    for (;;) {
      if (stop_requested()) {
        result.interrupted = true;
        break;
      }
      const bool eof = (input_readable || in.ready()) && !take_input();
      std::int64_t now = monotonic_ns();
      if (const Cycle* c = sender.poll(now)) send(*c);
      if (eof) {
        // The last commands go out once before the stop cycles (a dry run shows them).
        while (sender.pending() && !stop_requested()) {
          if (wait_until(sender.next_due_ns(), -1, out.poll_fd()).feedback) deliver_feedback();
          if (const Cycle* c = sender.poll(monotonic_ns())) send(*c);
        }
        break;
      }
      now = monotonic_ns();
      if (opts.stats && now >= next_stats) {
        std::fputs(stats.report(now).c_str(), stats_out);
        std::fflush(stats_out);
        next_stats = now + stats_period;
      }
      std::int64_t deadline = sender.next_due_ns();
      if (opts.stats) deadline = std::min(deadline, next_stats);
      if (in.ready() || in.poll_fd() < 0) deadline = now;  // more input waiting
      const Ready r = wait_until(deadline, in.ready() ? -1 : in.poll_fd(), out.poll_fd());
      input_readable = r.input || in.poll_fd() < 0;
      if (r.feedback) deliver_feedback();
    }
  } catch (...) {
    error = std::current_exception();
  }

  // Stop cycles, whatever ended the run, at least min_gap apart (air budget).
  try {
    for (int i = 0; i < opts.stop_cycles && sender.robots() > 0; ++i) {
      if (result.cycles > 0) {
        const std::int64_t until = last_sent_ns + scfg.min_gap_ns;
        while (monotonic_ns() < until)
          if (wait_until(until, -1, out.poll_fd()).feedback) deliver_feedback();
      }
      send(sender.stop_cycle(monotonic_ns()));
    }
    if (out.poll_fd() >= 0) deliver_feedback();
    out.finish();
  } catch (...) {
    if (!error) error = std::current_exception();
  }
  if (opts.stats) {
    std::fputs(stats.report(monotonic_ns()).c_str(), stats_out);
    std::fflush(stats_out);
  }
  if (sender.ignored_other_team() > 0)
    warn(std::to_string(sender.ignored_other_team()) + " commands for the other team ignored");
  if (sender.ignored_bad_id() > 0)
    warn(std::to_string(sender.ignored_bad_id()) + " commands with a robot id outside 0..15 ignored");
  if (error) std::rethrow_exception(error);
  return result;
}

}  // namespace sslkit::radio
