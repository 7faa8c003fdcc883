#include "radio/stats.hpp"

#include <algorithm>
#include <cstdio>

#include "sslkit.pb.h"

namespace sslkit::radio {
namespace {

// A matched seq older than this is a wrapped counter, not a real answer.
constexpr std::int64_t kMaxLatencyNs = 1'000'000'000;

double percentile(std::vector<std::int64_t> v, double p) {
  if (v.empty()) return -1;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return static_cast<double>(v[k]);
}

}  // namespace

LinkStats::LinkStats(bool feedback_has_seq, bool per_cycle_feedback)
    : has_seq_(feedback_has_seq), per_cycle_(per_cycle_feedback) {
  sent_at_.fill(-1);
}

void LinkStats::on_cycle(const Cycle& c) {
  if (first_cycle_ns_ < 0) first_cycle_ns_ = c.t_ns;
  last_cycle_ns_ = c.t_ns;
  sent_at_[c.seq & 0xFF] = c.t_ns;
  for (std::size_t i = 0; i < c.count; ++i) {
    Robot& r = robots_[c.robots[i].sp.id];
    if (r.sent == 0) r.first_ns = c.t_ns;
    ++r.sent;
    if (c.robots[i].flags & kFlagTimeout) ++r.timeouts;
  }
}

std::int64_t LinkStats::on_feedback(sslkit::RobotFeedback& fb, std::int64_t now_ns) {
  if (fb.id() >= kMaxRobots) return -1;
  Robot& r = robots_[fb.id()];
  ++r.feedback;
  std::int64_t sent = -1;
  if (has_seq_ && fb.has_last_seq())
    sent = sent_at_[fb.last_seq() & 0xFF];
  else if (!has_seq_)
    sent = last_cycle_ns_;
  if (sent < 0 || now_ns < sent || now_ns - sent > kMaxLatencyNs) return -1;
  const std::int64_t lat = now_ns - sent;
  fb.set_latency(static_cast<float>(static_cast<double>(lat) * 1e-9));
  if (r.latencies.size() < kLatencyWindow)
    r.latencies.push_back(lat);
  else
    r.latencies[r.latency_next] = lat;
  r.latency_next = (r.latency_next + 1) % kLatencyWindow;
  return lat;
}

std::string LinkStats::report(std::int64_t now_ns) const {
  std::string out = "robot  sent  tx/s    fb   fb/s  drop%  stale  lat-p50  lat-p99  lat-max [ms]\n";
  char line[160];
  for (std::size_t id = 0; id < kMaxRobots; ++id) {
    const Robot& r = robots_[id];
    if (r.sent == 0 && r.feedback == 0) continue;
    const double span = std::max(1e-9, static_cast<double>(now_ns - r.first_ns) * 1e-9);
    char drop[16] = "    -";
    if (per_cycle_ && r.sent > 0)
      std::snprintf(drop, sizeof drop, "%5.1f",
                    100.0 * (1.0 - std::min(1.0, static_cast<double>(r.feedback) / static_cast<double>(r.sent))));
    char lat[48] = "       -        -        -";
    if (!r.latencies.empty()) {
      const double mx = static_cast<double>(*std::max_element(r.latencies.begin(), r.latencies.end()));
      std::snprintf(lat, sizeof lat, "%8.3f %8.3f %8.3f", percentile(r.latencies, 0.5) * 1e-6,
                    percentile(r.latencies, 0.99) * 1e-6, mx * 1e-6);
    }
    std::snprintf(line, sizeof line, "%5zu %5llu %5.1f %5llu %6.1f  %s  %5llu %s\n", id,
                  static_cast<unsigned long long>(r.sent), static_cast<double>(r.sent) / span,
                  static_cast<unsigned long long>(r.feedback), static_cast<double>(r.feedback) / span,
                  drop, static_cast<unsigned long long>(r.timeouts), lat);
    out += line;
  }
  if (tx_dropped_ > 0) {
    std::snprintf(line, sizeof line, "cycles dropped by the link (not drained): %llu\n",
                  static_cast<unsigned long long>(tx_dropped_));
    out += line;
  }
  return out;
}

}  // namespace sslkit::radio
