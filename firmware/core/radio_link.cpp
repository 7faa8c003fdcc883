#include "radio_link.hpp"

namespace fw {

namespace radio = sslkit::radio;

Command from_air(const radio::Command& c, std::uint8_t seq) {
  Command out;
  out.robot_id = c.id;
  out.seq = seq;
  out.vel.vx = radio::velocity_from_air(c.vx);
  out.vel.vy = radio::velocity_from_air(c.vy);
  out.vel.w = radio::angular_from_air(c.omega);
  out.kick_speed = radio::kick_speed_from_air(c.kick_speed);
  out.kick_mode = c.kick_mode == radio::KickMode::Chip ? KickMode::Chip : KickMode::Flat;
  switch (c.trigger) {
    case radio::Trigger::Now: out.trigger = KickTrigger::Now; break;
    case radio::Trigger::OnBarrier: out.trigger = KickTrigger::OnBall; break;
    default: out.trigger = KickTrigger::Off; break;
  }
  out.charge = c.charge;
  out.dribbler = radio::dribbler_from_air(c.dribbler);
  return out;
}

RxResult decode_for_robot(const std::uint8_t* data, std::size_t n, std::uint8_t robot_id,
                          bool yellow, LinkStats& stats) {
  RxResult r;
  radio::CommandFrame frame;
  const radio::Status st = radio::decode_command(data, n, frame);
  if (st != radio::Status::Ok) {
    ++stats.bad;
    stats.last_error = st;
    return r;
  }
  ++stats.packets;
  if (frame.yellow != yellow) return r;
  for (std::uint8_t i = 0; i < frame.count; ++i) {
    const radio::Command& c = frame.robots[i];
    if (c.id != robot_id) continue;
    ++stats.for_us;
    r.for_us = true;
    r.cmd = from_air(c, frame.seq);
    r.flags = c.flags;
    r.seq = frame.seq;
    return r;
  }
  return r;
}

}  // namespace fw
