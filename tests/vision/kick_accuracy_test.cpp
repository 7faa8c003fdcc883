// Regression guard for issue 5's kick bars, per class of true kick (score.hpp:
// kicker kicks vs robot collisions), on a scenario log made in-process (lib/sim,
// 8 cameras at 75 Hz, 5 % / 2 % misses) and scored by `ssl-evaluate vision`'s code.
// Thresholds a little looser than the measured values; /work/notes/s3-kick.md and
// bench-vision.md have the full-length numbers.
// (The log-and-fuse loop is the one of accuracy_test.cpp; shared once both settle.)
#include <gtest/gtest.h>

#include <iostream>

#include "sim/scenario.hpp"
#include "ssl_vision_wrapper.pb.h"
#include "sslkit.pb.h"
#include "vision/score.hpp"
#include "vision/vision_filter.hpp"
#include "vision/world_builder.hpp"

using namespace sslkit;
using namespace sslkit::vision;

namespace {

VisionScore fuse_and_score(const std::vector<std::string>& scenarios, double sigma, std::uint64_t seed,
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

}  // namespace

// Kicker kicks and robot collisions (robots wandering through a rolling ball, a
// kicker, camera seams), both noise levels of the bars.
TEST(VisionKickAccuracy, RecallPerClassAndFalseKicks) {
  for (double sigma : {0.0015, 0.003}) {
    const VisionScore s = fuse_and_score({"moving", "flat-kicks", "camera-seams"}, sigma, 21, 40);
    EXPECT_EQ(s.nan_values, 0u);
    ASSERT_GE(s.kicker_counted, 5u);
    // Bar 99 % for kicks >= 1 m/s: kicker kicks 186/186 on seeds 1-6 (s3-kick.md).
    EXPECT_GE(s.kicker_recall, 0.95) << "sigma " << sigma;
    EXPECT_LE(s.kicker_delay_median, 2.2) << "sigma " << sigma;  // bar 2 frames; 1.5-1.8 measured
    // Collisions are harder (75-100 % per run on seeds 1-6); the guard only catches a collapse.
    if (s.collision_counted >= 3) EXPECT_GE(s.collision_recall, 0.6) << "sigma " << sigma;
    // 0-4 per 5 min measured after the over-ground check (3-17 before).
    EXPECT_LE(s.false_kicks, 3u) << "sigma " << sigma;
  }
}
