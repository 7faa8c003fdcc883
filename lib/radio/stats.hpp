#pragma once
// Per-robot link figures for ssl-radio --stats: send rate, feedback rate, drops, latency.
//
// Latency is command packet sent -> feedback received. With sequence numbers in the feedback
// (serial radio) it is matched to the cycle the robot names (last_seq); without them
// (simulators) it is measured from the most recent cycle sent before the feedback arrived.
// Drops: cycles sent to the robot that got no feedback naming them (serial), i.e.
// 1 - feedback/sent; for transports whose feedback is not per cycle (grSim reports only
// changes) the figure is not shown.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "radio/sender.hpp"

namespace sslkit {
class RobotFeedback;
}

namespace sslkit::radio {

class LinkStats {
 public:
  // per_cycle_feedback: the transport answers every cycle (drops are meaningful).
  explicit LinkStats(bool feedback_has_seq, bool per_cycle_feedback);

  void on_cycle(const Cycle& c);
  // Sets fb.latency when it can be measured; returns the latency in ns or -1.
  std::int64_t on_feedback(sslkit::RobotFeedback& fb, std::int64_t now_ns);
  void on_tx_dropped(std::uint64_t n) { tx_dropped_ += n; }

  // A table, one line per robot, over the whole run so far (ends with '\n').
  std::string report(std::int64_t now_ns) const;

  struct Robot {
    std::uint64_t sent = 0;        // cycles that carried this robot
    std::uint64_t feedback = 0;    // feedback packets received
    std::uint64_t timeouts = 0;    // cycles in which its command was stale
    std::int64_t first_ns = 0;
    std::vector<std::int64_t> latencies;  // ring of the last kLatencyWindow samples [ns]
    std::size_t latency_next = 0;
  };
  const Robot& robot(std::size_t id) const { return robots_[id]; }
  static constexpr std::size_t kLatencyWindow = 1024;

 private:
  bool has_seq_;
  bool per_cycle_;
  std::array<Robot, kMaxRobots> robots_{};
  std::array<std::int64_t, 256> sent_at_{};   // send time per 8-bit air seq
  std::int64_t last_cycle_ns_ = -1;
  std::int64_t first_cycle_ns_ = -1;
  std::uint64_t tx_dropped_ = 0;
};

}  // namespace sslkit::radio
