// ssl-radio: robot commands in, radio frames (or simulator packets) out, robot feedback back.
// Thin main: options and wiring; the engine, codec and transports are in lib/radio.
#include <memory>
#include <string>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/diag.hpp"
#include "io/endpoint.hpp"
#include "io/source.hpp"
#include "radio/realtime.hpp"
#include "radio/runner.hpp"
#include "radio/transport.hpp"

namespace {
constexpr const char* kExamples =
    "  ssl-plan-freekick --team blue | ssl-radio --out serial:/dev/ttyACM0?baud=921600 --stats\n"
    "  ssl-plan-freekick --team yellow | ssl-radio --out grsim://127.0.0.1:20011 --team yellow\n"
    "  ssl-radio --in commands.jsonl --out simctl://127.0.0.1:10301 --rate 100\n"
    "  ssl-radio --in commands.jsonl --out - --team blue        # dry run: readable records\n";
}

int main(int argc, char** argv) {
  sslkit::Tool tool(argc, argv, {"ssl-radio",
                                 "Send robot commands to robots (serial radio base station) or a "
                                 "simulator at a fixed rate; robot feedback back into the stream",
                                 kExamples});
  auto& app = tool.app();
  std::string out, in = "-", team, format = "json";
  double rate = 60, timeout_ms = 100, chip_angle = 45, dribbler_rpm = 1000;
  int stop_cycles = 3, status_port = 0, realtime = 0;
  bool stats = false;
  app.add_option("--out", out,
                 "serial:DEVICE[?baud=N] | grsim://HOST:PORT | simctl://HOST:PORT | - | FILE")
      ->required();
  app.add_option("--in", in, "robot-command stream (envelopes: -, FILE, udp://...)")->capture_default_str();
  app.add_option("--rate", rate, "send rate [Hz], 1..200")->capture_default_str()->check(CLI::Range(1.0, 200.0));
  app.add_option("--timeout", timeout_ms, "zero a robot's velocity when its command is older [ms]")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 60000.0));
  app.add_flag("--stats", stats, "print per-robot link figures (rate, drops, latency) to stderr");
  app.add_option("--team", team, "team to send for; default: the stream's, else blue")
      ->check(CLI::IsMember({"yellow", "blue"}));
  app.add_option("--chip-angle", chip_angle, "simulators: elevation of chip kicks [deg]")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 89.0));
  app.add_option("--dribbler-rpm", dribbler_rpm, "simctl: dribbler speed at full command [rpm]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100000.0));
  app.add_option("--status-port", status_port, "grsim: port grSim sends Robots_Status to; default 30011 blue / 30012 yellow")
      ->check(CLI::Range(1, 65535));
  app.add_option("--stop-cycles", stop_cycles, "stop cycles sent at the end")->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--realtime", realtime, "run the send loop with SCHED_FIFO at this priority (1..99)")
      ->check(CLI::Range(1, 99));
  app.add_option("--format", format, "feedback stream format: json | pb")->capture_default_str();

  return tool.run([&] {
    const auto fmt = sslkit::parse_format(format);
    sslkit::radio::RunOptions ro;
    ro.sender.rate_hz = rate;
    ro.sender.timeout_ns = static_cast<std::int64_t>(timeout_ms * 1e6);
    // Without --team: simctl's port names the team; otherwise the stream's first message does.
    ro.sender.yellow = team == "yellow" || (team.empty() && out.rfind("simctl://", 0) == 0 &&
                                            sslkit::parse_endpoint(out, "--out").port == 10302);
    ro.team_given = !team.empty() || ro.sender.yellow;
    ro.stop_cycles = stop_cycles;
    ro.stats = stats;
    sslkit::radio::TransportOptions to;
    to.yellow = ro.sender.yellow;
    to.chip_angle_deg = static_cast<float>(chip_angle);
    to.dribbler_full_rpm = static_cast<float>(dribbler_rpm);
    to.status_port = status_port;

    if (realtime > 0) {
      const std::string why = sslkit::radio::set_realtime_priority(realtime);
      if (!why.empty()) sslkit::warn("cannot switch to real-time scheduling: " + why, "--realtime");
    }
    auto src = sslkit::MessageSource::open(in, {}, "--in");
    auto transport = sslkit::radio::open_transport(out, to);
    std::unique_ptr<sslkit::MessageSink> sink;  // opened at the first feedback
    // lib/io's message source as the runner's command input.
    struct Input : sslkit::radio::CommandInput {
      sslkit::MessageSource& src;
      explicit Input(sslkit::MessageSource& s) : src(s) {}
      int next(sslkit::Envelope& env, int wait_ms) override {
        switch (src.next(env, wait_ms)) {
          case sslkit::MessageSource::Status::kMessage: return 1;
          case sslkit::MessageSource::Status::kTimeout: return 0;
          default: return -1;
        }
      }
      int poll_fd() const override { return src.poll_fd(); }
      bool ready() const override { return src.ready(); }
    } input(*src);
    auto feedback = [&](const sslkit::Envelope& env) {
      if (!sink) {
        sslkit::SinkOptions so;
        so.format = fmt;
        sink = sslkit::MessageSink::open("-", so);
      }
      sink->write(env);
    };
    sslkit::radio::run_radio(input, *transport, feedback, ro, stderr);
    if (sink) sink->commit();
    return src->damaged() ? 1 : 0;
  });
}
