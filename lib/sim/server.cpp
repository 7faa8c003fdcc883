#include "sim/server.hpp"

#include <poll.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "core/signals.hpp"
#include "core/time.hpp"
#include "grSim_Packet.pb.h"
#include "grSim_Robotstatus.pb.h"
#include "io/endpoint.hpp"
#include "io/udp.hpp"
#include "sim/controllers.hpp"
#include "sim/episode.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace sslkit::sim {

namespace {

constexpr double kRpmOn = 1.0;  // [rpm] dribbler_speed above this counts as on
constexpr std::uint64_t kDefenceEvery = 10;  // [steps] the defence controller's period (10 ms, as Episode)

// Wire floats to SI doubles.
inline double d(float f) { return static_cast<double>(f); }

std::unique_ptr<UdpReceiver> open_in(const std::string& uri, const char* option) {
  if (uri.empty()) return nullptr;
  return std::make_unique<UdpReceiver>(parse_endpoint(uri, option));
}
std::unique_ptr<UdpSender> open_out(const std::string& uri, const char* option) {
  if (uri.empty()) return nullptr;
  return std::make_unique<UdpSender>(parse_endpoint(uri, option));
}

void add_error(google::protobuf::RepeatedPtrField<SimulatorError>* errors, const std::string& code,
               const std::string& message) {
  auto* e = errors->Add();
  e->set_code(code);
  e->set_message(message);
}

}  // namespace

struct Server::Impl {
  ServerOptions opt;
  RuleSet rules;
  std::unique_ptr<World> world;
  std::unique_ptr<RefereeModel> referee;
  std::unique_ptr<CameraRig> rig;
  std::unique_ptr<UdpSender> vision_out, referee_out, reply;
  std::unique_ptr<UdpReceiver> grsim_in, control_in, blue_in, yellow_in;
  std::int64_t epoch_ns = 0;
  ServerStats stats;
  double speed = 1;
  // Last Robots_Status sent per team (grSim sends only when something changes).
  std::string last_status[2];
  sockaddr_in grsim_peer[2]{};
  bool has_peer[2] = {false, false};
  std::uint32_t kicked_flat[2] = {0, 0}, kicked_chip[2] = {0, 0};  // bit per robot id, this step
  // free_kick mode: the opponents' controller (the kickers come from the network only).
  bool free_kick = false;
  TeamColor kicking = TeamColor::kBlue;
  Controller defence;
  TeamCommands defence_cmds;
  std::vector<Vec2> start_pos;  // per robot index, at setup
  FreeKickResult result;

  // Runs the opponents' controller and applies its commands (as Episode::control does).
  void control_defence() {
    TeamColor def = opponent(kicking);
    defence_cmds.set_mask = 0;
    defence(*world, *referee, def, defence_cmds);
    for (std::uint32_t id = 0; id < kMaxRobotsPerTeam; ++id) {
      if (!(defence_cmds.set_mask & (1u << id))) continue;
      int i = world->find(def, id);
      if (i >= 0) world->set_command(i, defence_cmds.cmd[id]);
    }
  }

  void finish_free_kick() {
    FreeKickResult& r = result;
    r.outcome = referee->outcome() == Outcome::kNone ? Outcome::kTimeout : referee->outcome();
    r.duration = world->time();
    r.time_to_kick = referee->in_play_time() > 0 ? referee->in_play_time() - referee->free_kick_time() : 0;
    r.kicker_id = referee->kicker() >= 0 ? static_cast<int>(world->robot(referee->kicker()).id) : -1;
    for (std::size_t i = 0; i < start_pos.size() && i < world->robots().size(); ++i) {
      const SimRobot& b = world->robots()[i];
      if (b.team == kicking) r.kickers_moved = std::max(r.kickers_moved, (b.pos - start_pos[i]).norm());
    }
    r.score_blue = referee->score(TeamColor::kBlue);
    r.score_yellow = referee->score(TeamColor::kYellow);
  }

  int robot(TeamColor team, std::uint32_t id) { return world->find(team, id); }

  void handle_grsim(const std::string& bytes, const sockaddr_in& from) {
    grSim_Packet p;
    if (!p.ParseFromString(bytes)) {
      ++stats.bad_packets;
      warn("undecodable grSim packet skipped", opt.grsim);
      return;
    }
    ++stats.grsim_packets;
    if (p.has_commands()) {
      const auto& c = p.commands();
      TeamColor team = c.isteamyellow() ? TeamColor::kYellow : TeamColor::kBlue;
      int t = static_cast<int>(team);
      grsim_peer[t] = from;
      has_peer[t] = true;
      for (const auto& rc : c.robot_commands()) {
        int i = robot(team, rc.id());
        if (i < 0) continue;
        SimCommand cmd = SimCommand::local({rc.veltangent(), rc.velnormal()}, rc.velangular());
        if (rc.wheelsspeed()) cmd = SimCommand::stop();  // wheel mode is not modelled: the robot stops
        double kx = std::max(0.0f, rc.kickspeedx()), kz = std::max(0.0f, rc.kickspeedz());
        if (kx > 0.0001 || kz > 0.0001) {
          cmd.kick_speed = std::hypot(kx, kz);
          cmd.kick_angle = std::atan2(kz, kx);
        }
        cmd.dribbler = rc.spinner() ? 1.0 : 0.0;
        world->set_command(i, cmd);
      }
    }
    if (p.has_replacement()) {
      const auto& r = p.replacement();
      if (r.has_ball()) {
        const auto& b = r.ball();
        const SimBall& cur = world->ball();
        Vec3 pos(b.has_x() ? b.x() : cur.pos.x(), b.has_y() ? b.y() : cur.pos.y(), 0);
        Vec3 vel(b.has_vx() ? b.vx() : 0.0, b.has_vy() ? b.vy() : 0.0, 0);
        world->teleport_ball(pos, vel);
      }
      for (const auto& rr : r.robots()) {
        if (rr.id() >= kMaxRobotsPerTeam) continue;
        TeamColor team = rr.yellowteam() ? TeamColor::kYellow : TeamColor::kBlue;
        double dir = rr.dir() * kPi / 180.0;  // grSim: degrees
        int i = robot(team, rr.id());
        if (!rr.turnon()) {
          if (i >= 0) world->set_present(i, false);
          continue;
        }
        if (i < 0 || !world->robot(i).present) {
          i = world->add_robot(team, rr.id(), {rr.x(), rr.y()}, dir);
        } else {
          world->teleport_robot(i, {rr.x(), rr.y()}, dir);
        }
      }
    }
  }

  void handle_control(const std::string& bytes, const sockaddr_in& from) {
    SimulatorCommand c;
    SimulatorResponse resp;
    if (!c.ParseFromString(bytes)) {
      ++stats.bad_packets;
      add_error(resp.mutable_errors(), "PARSE", "undecodable SimulatorCommand");
    } else {
      ++stats.control_packets;
      if (c.has_control()) {
        const auto& k = c.control();
        if (k.has_teleport_ball()) {
          const auto& b = k.teleport_ball();
          const SimBall& cur = world->ball();
          Vec3 pos(b.has_x() ? d(b.x()) : cur.pos.x(), b.has_y() ? d(b.y()) : cur.pos.y(), b.has_z() ? d(b.z()) : 0.0);
          Vec3 vel(b.vx(), b.vy(), b.vz());
          world->teleport_ball(pos, vel, b.roll());
          if (b.by_force()) add_error(resp.mutable_errors(), "UNSUPPORTED", "teleport_ball.by_force is not supported");
        }
        for (const auto& tr : k.teleport_robot()) {
          TeamColor team = tr.id().team() == YELLOW ? TeamColor::kYellow : TeamColor::kBlue;
          std::uint32_t id = tr.id().id();
          if (id >= kMaxRobotsPerTeam || tr.id().team() == UNKNOWN) {
            add_error(resp.mutable_errors(), "INVALID_ROBOT", "robot id out of range or team unknown");
            continue;
          }
          int i = robot(team, id);
          if (tr.has_present() && !tr.present()) {
            if (i >= 0) world->set_present(i, false);
            continue;
          }
          const SimRobot* cur = i >= 0 ? &world->robot(i) : nullptr;
          Vec2 pos(tr.has_x() ? d(tr.x()) : (cur ? cur->pos.x() : 0.0), tr.has_y() ? d(tr.y()) : (cur ? cur->pos.y() : 0.0));
          double o = tr.has_orientation() ? d(tr.orientation()) : (cur ? cur->orientation : 0.0);
          if (cur == nullptr || !cur->present) i = world->add_robot(team, id, pos, o);
          world->teleport_robot(i, pos, o, {tr.v_x(), tr.v_y()}, tr.v_angular());
        }
        if (k.has_simulation_speed()) speed = std::max(0.0f, k.simulation_speed());
      }
      if (c.has_config()) add_error(resp.mutable_errors(), "UNSUPPORTED", "SimulatorConfig is not supported");
    }
    reply->send_to(resp.SerializeAsString(), from);
  }

  void handle_robot_control(TeamColor team, const std::string& bytes, const sockaddr_in& from) {
    RobotControl rc;
    RobotControlResponse resp;
    if (!rc.ParseFromString(bytes)) {
      ++stats.bad_packets;
      add_error(resp.mutable_errors(), "PARSE", "undecodable RobotControl");
    } else {
      ++stats.robot_control_packets;
      for (const auto& c : rc.robot_commands()) {
        int i = robot(team, c.id());
        if (i < 0 || !world->robot(i).present) {
          add_error(resp.mutable_errors(), "UNKNOWN_ROBOT", "no robot " + std::to_string(c.id()));
          continue;
        }
        SimCommand cmd = world->robot(i).cmd;  // unset fields: unchanged
        if (c.has_move_command()) {
          const auto& m = c.move_command();
          if (m.has_local_velocity()) {
            cmd.frame = SimCommand::Frame::kLocal;
            cmd.vel = {m.local_velocity().forward(), m.local_velocity().left()};
            cmd.vel_angular = m.local_velocity().angular();
          } else if (m.has_global_velocity()) {
            cmd.frame = SimCommand::Frame::kGlobal;
            cmd.vel = {m.global_velocity().x(), m.global_velocity().y()};
            cmd.vel_angular = m.global_velocity().angular();
          } else if (m.has_wheel_velocity()) {
            add_error(resp.mutable_errors(), "UNSUPPORTED", "wheel_velocity is not supported");
          }
        }
        if (c.has_kick_speed()) {
          cmd.kick_speed = std::max(0.0f, c.kick_speed());
          cmd.kick_angle = d(c.kick_angle()) * kPi / 180.0;  // degrees on the wire
        }
        if (c.has_dribbler_speed()) cmd.dribbler = d(c.dribbler_speed()) > kRpmOn ? 1.0 : 0.0;
        world->set_command(i, cmd);
      }
    }
    for (const SimRobot& r : world->robots()) {
      if (!r.present || r.team != team) continue;
      auto* f = resp.add_feedback();
      f->set_id(r.id);
      f->set_dribbler_ball_contact(r.ball_contact || r.dribbling);
    }
    reply->send_to(resp.SerializeAsString(), from);
  }

  void send_status() {
    for (int t = 0; t < 2; ++t) {
      if (!has_peer[t]) continue;
      Robots_Status st;
      for (const SimRobot& r : world->robots()) {
        if (!r.present || static_cast<int>(r.team) != t) continue;
        auto* s = st.add_robots_status();
        s->set_robot_id(static_cast<std::int32_t>(r.id));
        s->set_infrared(r.ball_contact || r.dribbling);
        s->set_flat_kick((kicked_flat[t] >> r.id) & 1u);
        s->set_chip_kick((kicked_chip[t] >> r.id) & 1u);
      }
      std::string bytes = st.SerializeAsString();
      if (bytes == last_status[t]) continue;
      last_status[t] = bytes;
      sockaddr_in to = grsim_peer[t];
      to.sin_port = htons(t == 0 ? opt.status_port_blue : opt.status_port_yellow);
      reply->send_to(bytes, to);
    }
  }
};

Server::Server(const ServerOptions& opt) : impl_(new Impl) {
  Impl& s = *impl_;
  s.opt = opt;
  auto rules = RuleSet::named(opt.rules);
  if (!rules) throw UsageError("unknown rule set '" + opt.rules + "' (use 2017, div-a or div-b)", "--rules");
  s.rules = *rules;
  s.speed = opt.speed;
  s.epoch_ns = now_ns();
  WorldConfig wc;
  wc.rules = s.rules;
  s.world = std::make_unique<World>(wc);
  if (!opt.free_kick.empty() && opt.free_kick != "blue" && opt.free_kick != "yellow")
    throw UsageError("unknown team '" + opt.free_kick + "' (use blue or yellow)", "--free-kick");
  s.free_kick = !opt.free_kick.empty();
  s.kicking = opt.free_kick == "yellow" ? TeamColor::kYellow : TeamColor::kBlue;
  RefereeConfig rc;
  rc.rules = s.rules;
  rc.epoch_ns = s.epoch_ns;
  if (s.free_kick) {
    rc.kicking_team = s.kicking;
    rc.episode_timeout = opt.free_kick_timeout;
  } else {
    rc.force_start = true;
    rc.stop_duration = 1.0;
  }
  s.referee = std::make_unique<RefereeModel>(rc);
  s.rig = std::make_unique<CameraRig>(s.rules.field, opt.camera, opt.seed, 0.0, s.epoch_ns);
  int n = std::clamp(opt.robots_per_team > 0 ? opt.robots_per_team : s.rules.robots_per_team, 0, kMaxRobotsPerTeam);
  const Field& f = s.rules.field;
  if (s.free_kick) {
    // The evaluator's free-kick start (lib/sim/episode), seeded; the defence is the default one.
    const Vec2 b = opt.free_kick_ball;
    if (!(std::abs(b.x()) < f.half_length() && std::abs(b.y()) < f.half_width()))
      throw UsageError("ball spot outside the field", "--ball");
    FreeKickSetup fs;
    fs.kicking = s.kicking;
    fs.ball = b;
    fs.attackers = fs.defenders = n;
    Rng rng(opt.seed);
    setup_free_kick(*s.world, *s.referee, fs, rng);
    s.defence = make_defender();
    for (const SimRobot& r : s.world->robots()) s.start_pos.push_back(r.pos);
  }
  // grSim's start: both teams in two rows on their own halves, the ball at the centre.
  for (int t = 0; t < 2 && !s.free_kick; ++t) {
    double side = t == 0 ? -1 : 1;  // blue on the negative half
    for (int i = 0; i < n; ++i) {
      double x = side * (0.5 + 0.6 * (i % 2) + f.half_length() * 0.3 * (i / 6));
      double y = -f.half_width() * 0.8 + (i / 2 % 3) * f.half_width() * 0.8 + (i % 2) * 0.3;
      s.world->add_robot(static_cast<TeamColor>(t), static_cast<std::uint32_t>(i), {x, y}, t == 0 ? 0.0 : kPi);
    }
  }
  if (!s.free_kick) s.world->teleport_ball(Vec3::Zero());
  s.vision_out = open_out(opt.vision, "--vision");
  s.referee_out = open_out(opt.referee, "--referee");
  s.grsim_in = open_in(opt.grsim, "--grsim");
  s.control_in = open_in(opt.control, "--control");
  s.blue_in = open_in(opt.blue, "--blue");
  s.yellow_in = open_in(opt.yellow, "--yellow");
  // Replies leave from an ephemeral loopback socket, as grSim does.
  s.reply = std::make_unique<UdpSender>(parse_endpoint("udp://127.0.0.1:9", "reply"));
}

Server::~Server() { delete impl_; }

ServerStats Server::stats() const { return impl_->stats; }
const World& Server::world() const { return *impl_->world; }
FreeKickResult Server::free_kick_result() const { return impl_->result; }

void Server::run() {
  Impl& s = *impl_;
  World& w = *s.world;
  std::vector<pollfd> fds;
  struct In {
    UdpReceiver* r;
    int kind;  // 0 grsim, 1 control, 2 blue, 3 yellow
  };
  std::vector<In> ins;
  for (auto [r, k] : {std::pair{s.grsim_in.get(), 0}, {s.control_in.get(), 1}, {s.blue_in.get(), 2}, {s.yellow_in.get(), 3}})
    if (r) ins.push_back({r, k});
  for (const In& in : ins) fds.push_back({in.r->fd(), POLLIN, 0});
  std::string data;
  sockaddr_in from{};
  std::vector<CameraFrame> frames;
  Referee ref;
  double next_geometry = 0;
  const std::int64_t wall0 = monotonic_ns();
  double sim_at_wall0 = 0, speed_at = s.speed;
  std::int64_t wall_base = wall0;
  s.referee->start(w);
  while (!stop_ && !stop_requested()) {
    if (s.opt.duration > 0 && w.time() >= s.opt.duration - 1e-9) break;
    // How far simulated time may run now.
    if (s.speed != speed_at) {  // a SimulatorControl changed the speed: rebase the clock
      sim_at_wall0 = w.time();
      wall_base = monotonic_ns();
      speed_at = s.speed;
    }
    double target = speed_at > 0 ? sim_at_wall0 + ns_to_s(monotonic_ns() - wall_base) * speed_at : w.time() + 0.01;
    int timeout_ms = 0;
    if (w.time() + w.dt() > target) {
      double wait = (w.time() + w.dt() - target) / std::max(speed_at, 1e-6);
      timeout_ms = std::clamp(static_cast<int>(wait * 1000), 0, 20);
    }
    if (!fds.empty() && ::poll(fds.data(), fds.size(), timeout_ms) > 0) {
      for (std::size_t i = 0; i < ins.size(); ++i) {
        if (!(fds[i].revents & POLLIN)) continue;
        while (ins[i].r->receive(data, 0, &from)) {
          switch (ins[i].kind) {
            case 0: s.handle_grsim(data, from); break;
            case 1: s.handle_control(data, from); break;
            case 2: s.handle_robot_control(TeamColor::kBlue, data, from); break;
            default: s.handle_robot_control(TeamColor::kYellow, data, from); break;
          }
        }
      }
    } else if (fds.empty() && timeout_ms > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    }
    // Step up to the target (at most 50 ms of simulated time per round, so sockets stay served).
    for (int k = 0; k < 50 && w.time() + w.dt() <= target + 1e-12; ++k) {
      if (s.free_kick && s.stats.steps % kDefenceEvery == 0) s.control_defence();
      w.step();
      ++s.stats.steps;
      s.referee->update(w);
      for (const WorldEvent& e : w.events()) {
        if (e.type != EventType::kKick) continue;
        int t = static_cast<int>(e.team);
        (e.chip ? s.kicked_chip : s.kicked_flat)[t] |= 1u << e.robot_id;
      }
      const double t = w.time();
      if (s.vision_out && t >= next_geometry) {
        SSL_WrapperPacket g;
        s.rig->geometry(w.config().ball, g.mutable_geometry());
        s.vision_out->send(g.SerializeAsString());
        next_geometry += s.opt.geometry_period;
      }
      frames.clear();
      s.rig->capture(w, frames);
      if (s.vision_out)
        for (const CameraFrame& f : frames) {
          s.vision_out->send(f.bytes);
          ++s.stats.vision_sent;
        }
      if (s.referee->poll(t, &ref) && s.referee_out) {
        s.referee_out->send(ref.SerializeAsString());
        ++s.stats.referee_sent;
      }
      s.send_status();
      s.kicked_flat[0] = s.kicked_flat[1] = s.kicked_chip[0] = s.kicked_chip[1] = 0;
      if (s.free_kick && s.referee->ended()) break;
      if (s.opt.duration > 0 && w.time() >= s.opt.duration - 1e-9) break;
    }
    if (s.free_kick && s.referee->ended()) break;
  }
  if (s.free_kick) s.finish_free_kick();
}

}  // namespace sslkit::sim
