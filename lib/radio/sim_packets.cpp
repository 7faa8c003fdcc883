// grSim and SSL simulation-protocol packets for a cycle, and their feedback datagrams.
#include <cmath>

#include "grSim_Packet.pb.h"
#include "radio/transport.hpp"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "sslkit.pb.h"

namespace sslkit::radio {
namespace {

constexpr float kDegToRad = 3.14159265358979f / 180.0f;

// The kick speed the simulator should get: zero when no kick is commanded.
float kick_speed(const OutCommand& o) {
  return o.sp.kick == Kick::None ? 0.0f : o.sp.kick_speed;
}

}  // namespace

void make_grsim_packet(const Cycle& c, const TransportOptions& opts, double timestamp_s,
                       ::grSim_Packet& out) {
  out.Clear();
  auto* cmds = out.mutable_commands();
  cmds->set_timestamp(timestamp_s);
  cmds->set_isteamyellow(c.yellow);
  const float chip = opts.chip_angle_deg * kDegToRad;
  for (std::size_t i = 0; i < c.count; ++i) {
    const OutCommand& o = c.robots[i];
    auto* r = cmds->add_robot_commands();
    r->set_id(o.sp.id);
    const float v = kick_speed(o);
    if (o.sp.kick == Kick::Chip) {
      r->set_kickspeedx(v * std::cos(chip));
      r->set_kickspeedz(v * std::sin(chip));
    } else {
      r->set_kickspeedx(v);
      r->set_kickspeedz(0.0f);
    }
    r->set_veltangent(o.sp.vel_forward);
    r->set_velnormal(o.sp.vel_left);
    r->set_velangular(o.sp.vel_angular);
    r->set_spinner(o.sp.dribbler > 0.0f);
    r->set_wheelsspeed(false);
  }
}

void make_robot_control(const Cycle& c, const TransportOptions& opts, ::RobotControl& out) {
  out.Clear();
  for (std::size_t i = 0; i < c.count; ++i) {
    const OutCommand& o = c.robots[i];
    auto* r = out.add_robot_commands();
    r->set_id(o.sp.id);
    auto* local = r->mutable_move_command()->mutable_local_velocity();
    local->set_forward(o.sp.vel_forward);
    local->set_left(o.sp.vel_left);
    local->set_angular(o.sp.vel_angular);
    r->set_kick_speed(kick_speed(o));
    r->set_kick_angle(o.sp.kick == Kick::Chip ? opts.chip_angle_deg : 0.0f);
    r->set_dribbler_speed(o.sp.dribbler * opts.dribbler_full_rpm);
  }
}

bool simulator_errors(const void* data, std::size_t n, std::vector<std::string>& errors) {
  ::RobotControlResponse resp;
  if (n > static_cast<std::size_t>(INT32_MAX) || !resp.ParsePartialFromArray(data, static_cast<int>(n)))
    return false;
  for (const auto& e : resp.errors())
    errors.push_back(e.code() + (e.message().empty() ? "" : ": " + e.message()));
  return true;
}

}  // namespace sslkit::radio
