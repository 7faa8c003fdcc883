#include "radio/sender.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sslkit.pb.h"

namespace sslkit::radio {
namespace {

float finite_or_zero(float x) { return std::isfinite(x) ? x : 0.0f; }

}  // namespace

bool setpoint_from_proto(const sslkit::RobotCommand& in, Setpoint& out) {
  if (!in.has_id() || in.id() > kMaxRobotId) return false;
  out = Setpoint{};
  out.id = static_cast<std::uint8_t>(in.id());
  out.vel_forward = finite_or_zero(in.vel_forward());
  out.vel_left = finite_or_zero(in.vel_left());
  out.vel_angular = finite_or_zero(in.vel_angular());
  switch (in.kick()) {
    case sslkit::KICK_FLAT: out.kick = Kick::Flat; break;
    case sslkit::KICK_CHIP: out.kick = Kick::Chip; break;
    default: out.kick = Kick::None; break;
  }
  out.kick_speed = std::max(0.0f, finite_or_zero(in.kick_speed()));
  if (out.kick_speed <= 0.0f) out.kick = Kick::None;
  out.kick_on_ball = in.kick_on_ball();
  out.charge = in.charge();
  out.dribbler = std::clamp(finite_or_zero(in.dribbler()), 0.0f, 1.0f);
  return true;
}

Command to_air(const OutCommand& c) {
  Command a;
  a.id = c.sp.id;
  a.vx = velocity_to_air(c.sp.vel_forward);
  a.vy = velocity_to_air(c.sp.vel_left);
  a.omega = angular_to_air(c.sp.vel_angular);
  a.charge = c.sp.charge;
  if (c.sp.kick != Kick::None) {
    a.kick_mode = c.sp.kick == Kick::Chip ? KickMode::Chip : KickMode::Flat;
    a.trigger = c.sp.kick_on_ball ? Trigger::OnBarrier : Trigger::Now;
    a.kick_speed = kick_speed_to_air(c.sp.kick_speed);
    if (a.kick_speed == 0) a.trigger = Trigger::Off;
  }
  a.dribbler = dribbler_to_air(c.sp.dribbler);
  a.flags = c.flags & kFlagsMask;
  return a;
}

std::size_t encode_cycle(const Cycle& cycle, std::uint8_t (*frames)[kCommandFrameSize]) {
  const std::size_t packets = std::min<std::size_t>(
      (cycle.count + kRobotsPerPacket - 1) / kRobotsPerPacket, kMaxPacketsPerCycle);
  for (std::size_t p = 0; p < packets; ++p) {
    CommandFrame f;
    f.seq = static_cast<std::uint8_t>(cycle.seq);
    f.yellow = cycle.yellow;
    f.index = static_cast<std::uint8_t>(p);
    f.last = p + 1 == packets;
    const std::size_t first = p * kRobotsPerPacket;
    f.count = static_cast<std::uint8_t>(std::min(kRobotsPerPacket, cycle.count - first));
    for (std::size_t i = 0; i < f.count; ++i) f.robots[i] = to_air(cycle.robots[first + i]);
    encode_command(f, frames[p]);  // cannot fail: ids <= 15 and enums valid by construction
  }
  return packets;
}

Sender::Sender(const SenderConfig& cfg) : cfg_(cfg) {
  const double rate = std::clamp(cfg_.rate_hz, 1.0, 200.0);
  period_ns_ = static_cast<std::int64_t>(std::llround(1e9 / rate));
  cfg_.min_gap_ns = std::clamp<std::int64_t>(cfg_.min_gap_ns, 0, period_ns_);
  cycle_.yellow = cfg_.yellow;
}

std::size_t Sender::update(const sslkit::RobotCommands& msg, std::int64_t now_ns) {
  if (msg.has_team() && msg.team() != (cfg_.yellow ? ::YELLOW : ::BLUE) && msg.team() != ::UNKNOWN) {
    ignored_team_ += static_cast<std::uint64_t>(msg.commands_size());
    return 0;
  }
  std::size_t taken = 0;
  for (const auto& c : msg.commands()) {
    Setpoint sp;
    if (!setpoint_from_proto(c, sp)) {
      ++ignored_id_;
      continue;
    }
    taken += update(sp, now_ns);
  }
  return taken;
}

bool Sender::update(const Setpoint& sp, std::int64_t now_ns) {
  if (sp.id > kMaxRobotId) {
    ++ignored_id_;
    return false;
  }
  Slot& s = slots_[sp.id];
  s.known = true;
  s.sp = sp;
  s.t_ns = now_ns;
  fresh_ = true;
  return true;
}

std::size_t Sender::robots() const {
  return static_cast<std::size_t>(
      std::count_if(slots_.begin(), slots_.end(), [](const Slot& s) { return s.known; }));
}

std::int64_t Sender::next_due_ns() const {
  if (!sent_any_) return fresh_ ? std::numeric_limits<std::int64_t>::min() : std::numeric_limits<std::int64_t>::max();
  if (fresh_) return std::min(due_ns_, last_sent_ns_ + cfg_.min_gap_ns);
  return due_ns_;
}

const Cycle* Sender::poll(std::int64_t now_ns) {
  if (now_ns < next_due_ns()) return nullptr;
  const bool scheduled = !fresh_;
  build(now_ns, false);
  if (scheduled && due_ns_ + period_ns_ > now_ns)
    due_ns_ += period_ns_;
  else
    due_ns_ = now_ns + period_ns_;  // fresh commands (or a stall) restart the schedule
  return &cycle_;
}

const Cycle& Sender::stop_cycle(std::int64_t now_ns) {
  build(now_ns, true);
  return cycle_;
}

void Sender::build(std::int64_t now_ns, bool stop) {
  cycle_.seq = seq_++;
  cycle_.t_ns = now_ns;
  cycle_.yellow = cfg_.yellow;
  cycle_.stop = stop;
  cycle_.count = 0;
  for (const Slot& s : slots_) {
    if (!s.known) continue;
    OutCommand& o = cycle_.robots[cycle_.count++];
    o.flags = cfg_.request_feedback ? kFlagFeedback : 0;
    if (stop) {
      o.sp = Setpoint{};
      o.sp.id = s.sp.id;
      o.sp.charge = false;
      o.flags |= kFlagStop;
    } else if (now_ns - s.t_ns > cfg_.timeout_ns) {
      o.sp = Setpoint{};
      o.sp.id = s.sp.id;
      o.sp.charge = s.sp.charge;
      o.flags |= kFlagTimeout;
    } else {
      o.sp = s.sp;
    }
  }
  fresh_ = false;
  sent_any_ = true;
  last_sent_ns_ = now_ns;
}

}  // namespace sslkit::radio
