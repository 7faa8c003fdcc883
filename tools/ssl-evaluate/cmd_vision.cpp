// ssl-evaluate vision: score a fusion output stream against the simulator's truth.
// Thin: reading and options here; the metrics are lib/vision/score.
#include <cstdio>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/bytes.hpp"
#include "io/stream.hpp"
#include "ssl_vision_wrapper.pb.h"
#include "sslkit.pb.h"
#include "vision/score.hpp"

namespace sslkit::evaluate {
namespace {

struct VisionArgs {
  std::string output, truth, vision, json;
  vision::ScoreOptions opt;
};

}  // namespace

Command add_vision(CLI::App& parent) {
  auto a = std::make_shared<VisionArgs>();
  Command c;
  c.app = parent.add_subcommand("vision", "score a fusion output (world or tracked stream) against simulator truth");
  auto* app = c.app;
  app->add_option("OUTPUT", a->output, "ssl-vision-fuse output (world or tracked envelopes; - = stdin)")->required();
  app->add_option("TRUTH", a->truth, "truth stream from `ssl-evaluate generate --truth`")->required();
  app->add_option("--vision", a->vision, "the vision log the output came from (camera positions: seam regime; ball detections: a kick whose scenario ends before 2 detections is unreadable)");
  app->add_option("--json", a->json, "also write the report as JSON to this file (- = stdout)");
  app->add_option("--camera-rate", a->opt.camera_rate, "camera frame rate for delays in frames [Hz]")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  app->add_option("--min-kick-speed", a->opt.min_kick_speed, "kicks counted for recall from this speed [m/s]")
      ->capture_default_str();
  app->add_option("--chip-apex", a->opt.chip_apex, "chips counted for classification from this apex [m]")
      ->capture_default_str();
  app->add_option("--chip-frames", a->opt.chip_frames, "classification read this many camera frames after the kick")
      ->capture_default_str();
  app->add_option("--kick-settle", a->opt.kick_settle, "leave ball errors this long after a true kick out [s]")
      ->capture_default_str();
  c.run = [a] {
    vision::ScoreOptions opt = a->opt;
    std::vector<double> ball_seen;  // raw ball detection times: which kicks are readable at all
    if (!a->vision.empty()) {
      EnvelopeReader vr(a->vision);
      Envelope env;
      while (vr.next(env)) {
        if (!env.has_vision()) continue;
        if (env.vision().has_geometry()) opt.cameras.update(env.vision().geometry());
        if (env.vision().has_detection() && env.vision().detection().balls_size() > 0)
          ball_seen.push_back(env.vision().detection().t_capture());
      }
    }
    vision::VisionScorer scorer(opt);
    for (double t : ball_seen) scorer.add_ball_detection(t);
    {
      EnvelopeReader tr(a->truth);
      Envelope env;
      std::uint64_t n = 0;
      while (tr.next(env))
        if (env.has_truth()) scorer.add_truth(env.truth()), ++n;
      if (n == 0) throw DataError("no truth samples (payload `truth`) in the stream", a->truth);
    }
    EnvelopeReader out(a->output);
    Envelope env;
    while (out.next(env)) scorer.add_output(env);
    const vision::VisionScore s = scorer.finish();
    if (s.outputs == 0) throw DataError("no world or tracked messages in the output stream", a->output);
    std::fputs(vision::score_table(s).c_str(), stdout);
    if (!a->json.empty()) {
      auto sink = open_output_file(a->json, {});
      sink->write(vision::score_json(s));
      sink->commit();
    }
    return out.damaged() ? 1 : 0;
  };
  return c;
}

}  // namespace sslkit::evaluate
