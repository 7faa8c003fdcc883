// ssl-evaluate generate: scenario logs (vision, geometry, referee) plus the simulator's
// truth, for a seed and a list of scenarios. The logic is in lib/sim/scenario.
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "core/cli.hpp"
#include "core/diag.hpp"
#include "core/error.hpp"
#include "io/log_file.hpp"
#include "io/stream.hpp"
#include "sim/scenario.hpp"

namespace sslkit::evaluate {

namespace {

struct GenerateArgs {
  std::vector<std::string> scenarios{"free-kick"};
  std::string output;
  std::string truth;
  std::string truth_format;  // json | pb; default by the file name
  double noise_mm = -1;      // both sigmas, [mm]
  double ball_sigma_mm = -1, robot_sigma_mm = -1;
  bool verbose = false;
  sim::GenerateOptions opt;
};

}  // namespace

Command add_generate(CLI::App& parent) {
  auto a = std::make_shared<GenerateArgs>();
  Command c;
  c.app = parent.add_subcommand("generate", "write scenario logs (vision, geometry, referee) plus truth");
  auto* app = c.app;
  app->footer("Scenarios:\n" + sim::scenario_help() +
              "\nThe log (.log or .log.gz) holds SSL-Vision frames and geometry (type 4) and referee\n"
              "messages (type 3) in receive-time order; the truth is a stream of sslkit.Envelope with\n"
              "payload `truth` (WorldState, SI units) at --truth-rate. Same options and seed: same bytes.");
  app->add_option("--scenario,-s", a->scenarios, "scenarios to run one after another (comma separated)")
      ->delimiter(',')
      ->check(CLI::IsMember(sim::scenario_names()));
  app->add_option("-o,--output", a->output, "log file to write (.log or .log.gz; '-' = stdout)")->required();
  app->add_option("--truth", a->truth, "truth stream to write (.jsonl or .pb)");
  app->add_option("--truth-format", a->truth_format, "json or pb (default: by the --truth name, else json)")
      ->check(CLI::IsMember({"json", "pb"}));
  app->add_option("--seed", a->opt.seed, "seed for everything random")->capture_default_str();
  app->add_option("--rules", a->opt.rules, "rule set and field: 2017, div-a, div-b")
      ->check(CLI::IsMember({"2017", "div-a", "div-b"}))
      ->capture_default_str();
  app->add_option("--duration", a->opt.duration, "seconds per scenario (default: each scenario's own)")
      ->check(CLI::PositiveNumber);
  app->add_option("--robots", a->opt.robots_per_team, "robots per team (default: the rule set's)")
      ->check(CLI::Range(1, 16));
  app->add_option("--cameras", a->opt.camera.count, "number of cameras (4 or 8 are the usual layouts)")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  app->add_option("--rate", a->opt.camera.rate, "frame rate per camera [Hz]")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  app->add_option("--noise", a->noise_mm, "position noise sigma for ball and robots [mm]")->check(CLI::NonNegativeNumber);
  app->add_option("--ball-noise", a->ball_sigma_mm, "ball position noise sigma [mm] (default 1.4)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--robot-noise", a->robot_sigma_mm, "robot position noise sigma [mm] (default 1.3)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--miss", a->opt.camera.miss_ball, "probability a visible ball is missed per frame")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app->add_option("--miss-robot", a->opt.camera.miss_robot, "probability a visible robot is missed per frame")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app->add_option("--ghost", a->opt.camera.ghost_ball, "probability of a false ball per camera frame")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app->add_option("--ghost-dribbler", a->opt.camera.ghost_dribbler, "false balls at each dribbler [1/s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_flag("!--no-occlusion", a->opt.camera.occlusion, "robots do not hide the ball");
  app->add_option("--truth-rate", a->opt.truth_rate, "truth samples per second (0: none)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  app->add_option("--start-time", a->opt.start_time, "Unix time of the first frame [s]")->capture_default_str();
  app->add_option("--dt", a->opt.dt, "physics step [s]")->check(CLI::Range(1e-4, 0.01))->capture_default_str();
  app->add_flag("-v,--verbose", a->verbose, "one summary line per scenario on stderr");

  c.run = [a] {
    sim::GenerateOptions opt = a->opt;
    opt.scenarios = a->scenarios;
    if (a->noise_mm >= 0) opt.camera.sigma_ball = opt.camera.sigma_robot = a->noise_mm * 1e-3;
    if (a->ball_sigma_mm >= 0) opt.camera.sigma_ball = a->ball_sigma_mm * 1e-3;
    if (a->robot_sigma_mm >= 0) opt.camera.sigma_robot = a->robot_sigma_mm * 1e-3;
    if (a->truth.empty()) opt.truth_rate = opt.truth_rate > 0 ? opt.truth_rate : 0;
    if (!a->truth.empty() && a->truth == a->output) throw UsageError("--truth and --output name the same file");
    LogWriter log(a->output);
    std::unique_ptr<EnvelopeWriter> truth;
    if (!a->truth.empty()) {
      std::string fmt = a->truth_format;
      if (fmt.empty()) fmt = ends_with(a->truth, ".pb") || ends_with(a->truth, ".pb.gz") ? "pb" : "json";
      truth = std::make_unique<EnvelopeWriter>(a->truth, parse_format(fmt));
    }
    sim::ScenarioSink sink;
    sink.log = [&](std::int64_t t_ns, int type, const std::string& payload) { log.write(t_ns, type, payload); };
    if (truth) sink.truth = [&](const Envelope& env) { truth->write(env); };
    auto summaries = sim::generate(opt, sink);
    log.commit();
    if (truth) truth->commit();
    if (a->verbose) {
      for (const auto& s : summaries) {
        std::ostringstream line;
        line << s.name << ": " << (s.t_end - s.t_start) << " s, " << s.vision_frames
             << " vision frames, " << s.referee_messages << " referee messages, " << s.truth_samples
             << " truth samples, outcome " << s.outcome;
        sslkit::note(line.str());
      }
    }
    return 0;
  };
  return c;
}

}  // namespace sslkit::evaluate
