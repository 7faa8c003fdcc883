// ssl-evaluate serve: a live simulator on loopback speaking grSim's UDP protocols
// (vision, referee, grSim commands, the SSL simulation protocol). Logic: lib/sim/server.
#include <cstdio>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "core/cli.hpp"
#include "core/diag.hpp"
#include "core/error.hpp"
#include "core/signals.hpp"
#include "sim/server.hpp"

namespace sslkit::evaluate {

namespace {
struct ServeArgs {
  sim::ServerOptions opt;
  bool realtime = false;
  bool no_referee = false;
  bool verbose = false;
  double noise_mm = -1;
  std::string ball;  // "X,Y" [m]
};

// "X,Y" in metres.
Vec2 parse_ball(const std::string& text) {
  double x = 0, y = 0;
  char comma = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lf %c %lf %c", &x, &comma, &y, &extra) != 3 || comma != ',')
    throw UsageError("expected X,Y in metres, got '" + text + "'", "--ball");
  return {x, y};
}
}  // namespace

Command add_serve(CLI::App& parent) {
  auto a = std::make_shared<ServeArgs>();
  Command c;
  c.app = parent.add_subcommand("serve", "run a live simulator on loopback (grSim's UDP protocols)");
  auto* app = c.app;
  app->footer(
      "Vision goes out as SSL_WrapperPacket (grSim's 224.5.23.2:10020 by default), the referee as\n"
      "Referee (STOP, then FORCE_START). Commands come in as grSim_Packet on 20011 (Robots_Status\n"
      "answers go to the sender's address, ports 30011/30012) and as the SSL simulation protocol\n"
      "(SimulatorCommand on 10300, RobotControl on 10301 blue / 10302 yellow, with responses).\n"
      "Multicast is sent on 127.0.0.1 with TTL 0 unless an address says ?iface=.\n"
      "--free-kick TEAM: one free kick instead of free play (the evaluator's setup, lib/sim): STOP,\n"
      "DIRECT_FREE for TEAM, ball in play, end. The other team plays the default defence; TEAM's\n"
      "robots move only by the commands that arrive. At the end one line goes to stdout:\n"
      "  outcome=goal team=blue duration=7.412 time_to_kick=3.050 kicker=0 moved=2.315 robot_control=431\n"
      "(duration [s] since the first STOP, moved [m]: the farthest any TEAM robot got from its start).\n"
      "Example: ssl-evaluate serve --free-kick blue --ball 1.5,-1 --seed 3 --duration 30");
  auto& o = a->opt;
  app->add_option("--vision", o.vision, "vision output endpoint (udp://GROUP_OR_HOST:PORT)")->capture_default_str();
  app->add_option("--referee", o.referee, "referee output endpoint")->capture_default_str();
  app->add_flag("--no-referee", a->no_referee, "send no referee messages");
  app->add_option("--grsim-port", o.grsim, "grSim command input endpoint")->capture_default_str();
  app->add_option("--control-port", o.control, "simulation protocol control input")->capture_default_str();
  app->add_option("--blue-port", o.blue, "simulation protocol blue robot control input")->capture_default_str();
  app->add_option("--yellow-port", o.yellow, "simulation protocol yellow robot control input")->capture_default_str();
  app->add_option("--status-port-blue", o.status_port_blue, "Robots_Status reply port, blue")->capture_default_str();
  app->add_option("--status-port-yellow", o.status_port_yellow, "Robots_Status reply port, yellow")->capture_default_str();
  app->add_option("--speed", o.speed, "simulated seconds per wall-clock second (0: as fast as possible)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  app->add_flag("--realtime", a->realtime, "same as --speed 1");
  app->add_option("--duration", o.duration, "simulated seconds to run (0: until interrupted)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--rules", o.rules, "rule set and field: 2017, div-a, div-b")
      ->check(CLI::IsMember({"2017", "div-a", "div-b"}))
      ->capture_default_str();
  app->add_option("--robots", o.robots_per_team, "robots per team (default: the rule set's)")->check(CLI::Range(0, 16));
  app->add_option("--seed", o.seed, "seed for the camera model")->capture_default_str();
  app->add_option("--cameras", o.camera.count, "number of cameras")->check(CLI::Range(1, 16))->capture_default_str();
  app->add_option("--rate", o.camera.rate, "frame rate per camera [Hz]")->check(CLI::Range(1.0, 1000.0))->capture_default_str();
  app->add_option("--noise", a->noise_mm, "position noise sigma for ball and robots [mm]")->check(CLI::NonNegativeNumber);
  app->add_option("--miss", o.camera.miss_ball, "probability a visible ball is missed per frame")->check(CLI::Range(0.0, 1.0));
  app->add_option("--ghost", o.camera.ghost_ball, "probability of a false ball per frame")->check(CLI::Range(0.0, 1.0));
  app->add_option("--free-kick", o.free_kick, "run one free kick for this team (blue|yellow), print its outcome, exit")
      ->check(CLI::IsMember({"blue", "yellow"}));
  app->add_option("--ball", a->ball, "free kick: ball spot X,Y [m] (default 1,1)");
  app->add_option("--kick-timeout", o.free_kick_timeout, "free kick: episode ends this long after DIRECT_FREE [s]")
      ->check(CLI::Range(1.0, 600.0))
      ->capture_default_str();
  app->add_flag("-v,--verbose", a->verbose, "print packet counts at the end");
  c.run = [a] {
    sim::ServerOptions opt = a->opt;
    if (a->realtime) opt.speed = 1.0;
    if (a->no_referee) opt.referee.clear();
    if (a->noise_mm >= 0) opt.camera.sigma_ball = opt.camera.sigma_robot = a->noise_mm * 1e-3;
    if (!a->ball.empty()) {
      if (opt.free_kick.empty()) throw UsageError("--ball needs --free-kick", "--ball");
      opt.free_kick_ball = parse_ball(a->ball);
    }
    install_signal_handlers();
    sim::Server server(opt);
    server.run();
    int rc = 0;
    if (!opt.free_kick.empty()) {
      if (stop_requested()) {
        note("interrupted before the free kick ended");
        rc = 1;
      } else {
        auto r = server.free_kick_result();
        std::printf("outcome=%s team=%s duration=%.3f time_to_kick=%.3f kicker=%d moved=%.3f robot_control=%llu\n",
                    sim::outcome_name(r.outcome), opt.free_kick.c_str(), r.duration, r.time_to_kick, r.kicker_id,
                    r.kickers_moved, static_cast<unsigned long long>(server.stats().robot_control_packets));
        std::fflush(stdout);
      }
    }
    if (a->verbose) {
      auto s = server.stats();
      std::ostringstream line;
      line << s.steps << " steps, " << s.vision_sent << " vision frames, " << s.referee_sent << " referee messages, "
           << s.grsim_packets << " grSim packets, " << s.control_packets << " control, " << s.robot_control_packets
           << " robot control, " << s.bad_packets << " bad";
      note(line.str());
    }
    return rc;
  };
  return c;
}

}  // namespace sslkit::evaluate
