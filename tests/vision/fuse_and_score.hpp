#pragma once
// The accuracy guards' common loop: a scenario log made in-process by the simulator's
// camera model (lib/sim: 8 cameras at 75 Hz, 5 % / 2 % misses, noise sigma), fused with
// the filter tuned for that sigma, scored by the code of `ssl-evaluate vision`.
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "ssl_vision_wrapper.pb.h"
#include "sslkit.pb.h"
#include "vision/score.hpp"
#include "vision/vision_filter.hpp"
#include "vision/world_builder.hpp"

namespace sslkit::vision::test {

inline VisionScore fuse_and_score(const std::vector<std::string>& scenarios, double sigma, std::uint64_t seed,
                                  double duration) {
  sim::GenerateOptions o;
  o.scenarios = scenarios;
  o.seed = seed;
  o.duration = duration;
  o.camera.count = 8;
  o.camera.rate = 75;
  o.camera.sigma_ball = o.camera.sigma_robot = sigma;
  o.camera.miss_ball = 0.05;
  o.camera.miss_robot = 0.02;
  std::vector<SSL_WrapperPacket> packets;
  std::vector<double> t_recv;
  ScoreOptions so;
  std::vector<WorldState> truth;
  sim::ScenarioSink sink;
  sink.log = [&](std::int64_t t_ns, int type, const std::string& payload) {
    if (type != 4) return;
    packets.emplace_back();
    packets.back().ParseFromString(payload);
    t_recv.push_back(static_cast<double>(t_ns) * 1e-9);
    if (packets.back().has_geometry()) so.cameras.update(packets.back().geometry());
  };
  sink.truth = [&](const Envelope& e) { truth.push_back(e.truth()); };
  sim::generate(o, sink);
  VisionScorer scorer(so);
  for (const auto& w : truth) scorer.add_truth(w);
  VisionParams vp;
  vp.robots.tracker.sigma_pos = vp.ball.tracker.sigma_pos = std::max(sigma, 0.001);
  VisionFilter vf(vp);
  Envelope env;
  for (std::size_t i = 0; i < packets.size(); ++i) {
    if (vf.push(packets[i], t_recv[i]) <= 0) continue;
    build_world_state(vf.snapshot(vf.newest_capture()), vf.field(), vf.model(), {}, env.mutable_world());
    scorer.add_output(env);
  }
  VisionScore s = scorer.finish();
  std::cout << score_table(s);  // the numbers behind a failure
  return s;
}

}  // namespace sslkit::vision::test
