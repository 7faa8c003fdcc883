#include "radio/runner.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <exception>
#include <memory>
#include <mutex>
#include <poll.h>
#include <pthread.h>
#include <thread>
#include <unistd.h>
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

// Longest sleep of the loop: it rechecks stop_requested() at least this often, in case the
// signal was delivered while not inside ppoll.
constexpr std::int64_t kMaxWaitNs = 50'000'000;

struct Inbox {
  std::mutex mu;
  std::deque<std::pair<std::int64_t, sslkit::RobotCommands>> queue;  // arrival time, message
  bool eof = false;
  std::atomic<bool> quit{false};  // set by the loop when the run ends
  std::exception_ptr error;
  int wake[2] = {-1, -1};  // self-pipe: the reader writes a byte per message

  ~Inbox() {
    for (int fd : wake)
      if (fd >= 0) ::close(fd);
  }
  void poke() {
    const char b = 1;
    // A full pipe already guarantees a wake-up; the result does not matter.
    [[maybe_unused]] ssize_t r = ::write(wake[1], &b, 1);
  }
};

void reader_main(std::shared_ptr<Inbox> inbox, EnvelopeSource source) {
  try {
    sslkit::Envelope env;
    while (!inbox->quit) {
      const int r = source(env, 50);
      if (r < 0) break;
      if (r == 0 || !env.has_commands()) continue;
      const std::int64_t t = monotonic_ns();
      {
        std::lock_guard<std::mutex> lock(inbox->mu);
        inbox->queue.emplace_back(t, std::move(*env.mutable_commands()));
      }
      inbox->poke();
      env.Clear();
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(inbox->mu);
    inbox->error = std::current_exception();
  }
  {
    std::lock_guard<std::mutex> lock(inbox->mu);
    inbox->eof = true;
  }
  inbox->poke();
}

void drain_pipe(int fd) {
  char buf[256];
  while (::read(fd, buf, sizeof buf) > 0) {
  }
}

// Waits until deadline (monotonic ns) or until one of the fds is readable.
void wait_until(std::int64_t deadline, int wake_fd, int feedback_fd, bool& wake_ready,
                bool& feedback_ready) {
  const std::int64_t now = monotonic_ns();
  std::int64_t wait = std::clamp<std::int64_t>(deadline - now, 0, kMaxWaitNs);
  pollfd fds[2] = {{wake_fd, POLLIN, 0}, {feedback_fd, POLLIN, 0}};
  const nfds_t n = feedback_fd >= 0 ? 2 : 1;
  timespec ts{static_cast<time_t>(wait / 1'000'000'000), static_cast<long>(wait % 1'000'000'000)};
  const int r = ::ppoll(fds, n, &ts, nullptr);
  wake_ready = r > 0 && (fds[0].revents & POLLIN);
  feedback_ready = r > 0 && n == 2 && (fds[1].revents & (POLLIN | POLLERR | POLLHUP));
}

}  // namespace

RunResult run_radio(EnvelopeSource source, Transport& out, const EnvelopeSink& feedback,
                    const RunOptions& opts, std::FILE* stats_out) {
  RunResult result;
  auto inbox = std::make_shared<Inbox>();
  if (::pipe(inbox->wake) != 0) throw Error(std::string("pipe: ") + std::strerror(errno));
  for (int fd : inbox->wake) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);

  // The reader blocks SIGINT/SIGTERM so they reach this thread and interrupt ppoll.
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  std::thread reader(reader_main, inbox, std::move(source));
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  // Detached: a reader blocked on stdin must not hold up the exit; it owns what it uses.
  reader.detach();

  SenderConfig scfg = opts.sender;
  bool team_fixed = opts.team_given;
  Sender sender(scfg);
  LinkStats stats(out.feedback_has_seq(), out.feedback_has_seq());
  std::vector<sslkit::RobotFeedback> fbs;
  std::uint64_t fb_seq = 0;
  std::uint64_t tx_dropped_seen = 0;
  const std::int64_t stats_period = static_cast<std::int64_t>(opts.stats_interval_s * 1e9);
  std::int64_t next_stats = monotonic_ns() + stats_period;
  std::exception_ptr error;

  auto deliver_feedback = [&] {
    fbs.clear();
    out.receive(fbs);
    if (fbs.empty()) return;
    const std::int64_t now = monotonic_ns();
    sslkit::Envelope env;
    env.set_t_ns(now_ns());
    env.set_source(out.describe());
    env.set_seq(fb_seq++);
    for (auto& fb : fbs) {
      stats.on_feedback(fb, now);
      *env.mutable_feedback()->add_feedback() = std::move(fb);
    }
    feedback(env);
    ++result.feedback_out;
  };
  std::int64_t last_sent_ns = 0;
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

  try {
    bool eof = false;
    while (!eof) {
      if (stop_requested()) {
        result.interrupted = true;
        break;
      }
      // Take what the reader has.
      {
        std::lock_guard<std::mutex> lock(inbox->mu);
        while (!inbox->queue.empty()) {
          auto& [t, msg] = inbox->queue.front();
          if (!team_fixed && msg.has_team() && msg.team() != ::UNKNOWN) {
            team_fixed = true;
            if ((msg.team() == ::YELLOW) != scfg.yellow) {
              scfg.yellow = msg.team() == ::YELLOW;
              sender = Sender(scfg);  // nothing was sent yet: only unset-team commands are lost
            }
          }
          sender.update(msg, t);
          ++result.messages_in;
          inbox->queue.pop_front();
        }
        if (inbox->eof && inbox->queue.empty()) {
          eof = true;
          error = inbox->error;
        }
      }
      std::int64_t now = monotonic_ns();
      if (const Cycle* c = sender.poll(now)) send(*c);
      if (eof) {
        // The last commands go out once before the stop cycles (a dry run shows them).
        while (sender.pending() && !stop_requested()) {
          bool wake = false, fb_ready = false;
          wait_until(sender.next_due_ns(), inbox->wake[0], out.poll_fd(), wake, fb_ready);
          if (fb_ready) deliver_feedback();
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
      bool wake = false, fb_ready = false;
      std::int64_t deadline = sender.next_due_ns();
      if (opts.stats) deadline = std::min(deadline, next_stats);
      wait_until(deadline, inbox->wake[0], out.poll_fd(), wake, fb_ready);
      if (wake) drain_pipe(inbox->wake[0]);
      if (fb_ready) deliver_feedback();
    }
  } catch (...) {
    error = std::current_exception();
  }

  inbox->quit = true;  // the reader ends at its next timeout

  // Stop cycles, whatever ended the run.
  try {
    for (int i = 0; i < opts.stop_cycles && sender.robots() > 0; ++i) {
      if (result.cycles > 0) {  // keep the min gap to the previous cycle (air budget)
        const std::int64_t until = last_sent_ns + scfg.min_gap_ns;
        while (monotonic_ns() < until) {
          bool wake = false, fb_ready = false;
          wait_until(until, inbox->wake[0], out.poll_fd(), wake, fb_ready);
          if (wake) drain_pipe(inbox->wake[0]);
          if (fb_ready) deliver_feedback();
        }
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
