// ssl-vision-fuse: fuse SSL-Vision detections from several cameras into one world state.
// Thin main: options and wiring; the fusion is lib/vision (run_fusion).
#include <unistd.h>

#include <memory>
#include <string>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/source.hpp"
#include "io/stream.hpp"
#include "vision/fuse_runner.hpp"

namespace {
constexpr const char* kExamples =
    "  ssl-vision-fuse --in udp://224.5.23.2:10006 --referee udp://224.5.23.1:10003 | ssl-plan-freekick --team blue\n"
    "  ssl-vision-fuse --in match.log.gz -o world.jsonl --stats\n"
    "  ssl-vision-fuse --in match.log.gz -o world.pb --tracked tracked.jsonl --rate 100\n"
    "  ssl-vision-fuse --tracked        # live, also publish TrackerWrapperPacket on 224.5.23.2:10010\n";
}

int main(int argc, char** argv) {
  sslkit::Tool tool(argc, argv, {"ssl-vision-fuse",
                                 "Fuse SSL-Vision detections from several cameras into one world state "
                                 "(robots, ball, kicks, chips) and the standard tracked format",
                                 kExamples});
  auto& app = tool.app();
  std::string in, referee, out = "-", format, tracked, time_source = "capture", late = "process";
  sslkit::vision::FuseOptions o;
  auto& vp = o.vision;
  app.add_option("--in", in,
                 "vision input: udp://GROUP:PORT, a log (.log/.log.gz), a stream file or -; default: "
                 "udp://224.5.23.2:10006 when stdin is a terminal, else stdin");
  app.add_option("--referee", referee, "referee input (udp://224.5.23.1:10003, a file), passed through to -o");
  app.add_option("-o,--out", out, "world-state output (-, FILE.jsonl, FILE.pb, udp://...)")->capture_default_str();
  app.add_option("--format", format, "output encoding: json | pb (default: by file name, else json)")
      ->check(CLI::IsMember({"json", "pb"}));
  app.add_option("--tracked", tracked,
                 "also write the league's TrackerWrapperPacket (without a value: udp://224.5.23.2:10010)")
      ->expected(0, 1)
      ->default_str("udp://224.5.23.2:10010");
  app.add_option("--rate", o.rate, "output rate [Hz] (0: after every camera frame)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  app.add_option("--predict", o.predict, "latency compensation: predict this far past the newest capture [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--predict-now", o.predict_now, "live: predict to now (our clock mapped onto the capture clock)");
  app.add_option("--time-source", time_source,
                 "frame time: capture (t_capture) | regression (smoothed by frame number) | camera "
                 "(t_capture_camera + offset)")
      ->capture_default_str()
      ->check(CLI::IsMember({"capture", "regression", "camera"}));
  app.add_option("--reorder-window", vp.buffer.window, "re-sort frames arriving this much out of order [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.2));
  app.add_option("--late", late, "frames older than one already processed: process | drop (always counted)")
      ->capture_default_str()
      ->check(CLI::IsMember({"process", "drop"}));
  app.add_option("--sigma-robot", vp.robots.tracker.sigma_pos, "robot position noise, standard deviation [m]")
      ->capture_default_str()
      ->check(CLI::Range(1e-5, 0.1));
  app.add_option("--sigma-orientation", vp.robots.tracker.sigma_orient, "robot orientation noise, std. dev. [rad]")
      ->capture_default_str()
      ->check(CLI::Range(1e-5, 1.0));
  app.add_option("--sigma-ball", vp.ball.tracker.sigma_pos, "ball position noise, standard deviation [m]")
      ->capture_default_str()
      ->check(CLI::Range(1e-5, 0.1));
  app.add_option("--robot-accel", vp.robots.tracker.pos_imm.sigma_steady,
                 "white-noise acceleration of a cruising robot (the filter's steady mode), std. dev. [m/s^2]")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 100.0));
  app.add_option("--uuid-seed", o.uuid_seed, "seed of the tracker packet's uuid")->capture_default_str();
  app.add_option("--source-name", o.source_name, "source_name of the tracker packet and envelopes")
      ->capture_default_str();
  app.add_flag("--stats", o.stats, "print the filter's counters to stderr at the end");

  return tool.run([&] {
    vp.time_source = time_source == "regression" ? sslkit::vision::TimeSource::kRegression
                     : time_source == "camera"   ? sslkit::vision::TimeSource::kCameraClock
                                                 : sslkit::vision::TimeSource::kCapture;
    vp.buffer.late = late == "drop" ? sslkit::vision::LatePolicy::kDrop : sslkit::vision::LatePolicy::kProcess;
    if (in.empty()) in = isatty(STDIN_FILENO) ? "udp://224.5.23.2:10006" : "-";
    sslkit::SourceOptions vo, ro;
    vo.kind = sslkit::DatagramKind::kVision;
    ro.kind = sslkit::DatagramKind::kReferee;
    auto vision = sslkit::MessageSource::open(in, vo, "--in");
    std::unique_ptr<sslkit::MessageSource> ref;
    if (!referee.empty()) ref = sslkit::MessageSource::open(referee, ro, "--referee");
    sslkit::SinkOptions so;
    if (!format.empty()) so.format = sslkit::parse_format(format);
    so.out.file.refuse_inputs = {in};
    if (!referee.empty()) so.out.file.refuse_inputs.push_back(referee);
    auto sink = sslkit::MessageSink::open(out, so, "-o");
    std::unique_ptr<sslkit::MessageSink> tsink;
    if (app.count("--tracked")) tsink = sslkit::MessageSink::open(tracked, so, "--tracked");
    const auto r = sslkit::vision::run_fusion(o, *vision, ref.get(), *sink, tsink.get());
    sink->commit();
    if (tsink) tsink->commit();
    return r.damaged ? 1 : 0;
  });
}
