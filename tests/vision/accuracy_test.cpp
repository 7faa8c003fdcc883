// Regression guard for the accuracy bars of issue 5, on small scenario logs made
// in-process by the simulator's camera model (lib/sim: 8 cameras at 75 Hz, ray
// projection of flying balls, misses, ghosts, occlusion) and scored by the same
// code as `ssl-evaluate vision`. Thresholds are a little looser than the bars;
// bench-vision.md has the full-length numbers.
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

VisionScore run(const std::vector<std::string>& scenarios, double sigma, std::uint64_t seed, double duration) {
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

double rmse(const VisionScore& s, const char* regime) {
  auto it = s.ball.find(regime);
  return it == s.ball.end() ? -1 : it->second.rmse;
}

}  // namespace

TEST(VisionAccuracy, RobotsAndGroundBallAtSigma1p5mm) {
  const VisionScore s = run({"static", "moving"}, 0.0015, 11, 8);
  EXPECT_EQ(s.nan_values, 0u);
  EXPECT_EQ(s.id_swaps, 0u);
  EXPECT_GT(s.robot_pos.n, 10000u);
  EXPECT_LT(s.robot_pos.rmse, 0.0018);      // bar 2 mm; measured 1.41 here (bench-vision.md: 1.44-1.52)
  EXPECT_LT(s.robot_orient.rmse, 0.0062);   // bar 6 mrad; measured 5.23 here (bench-vision.md: 5.7-5.8)
  EXPECT_GE(rmse(s, "static"), 0.0);
  EXPECT_LT(rmse(s, "static"), 0.004);      // bar 3 mm
  EXPECT_LT(rmse(s, "rolling"), 0.004);     // bar 3 mm
}

TEST(VisionAccuracy, RobotsAtSigma3mm) {
  const VisionScore s = run({"moving"}, 0.003, 12, 8);
  EXPECT_EQ(s.nan_values, 0u);
  EXPECT_EQ(s.id_swaps, 0u);
  // Bar 3 mm (met on the 5-scenario runs: 2.5 mm, bench-vision.md). This 8 s
  // moving-only run is harder (no static robots): 3.42 measured (3.68 before the IMM).
  EXPECT_LT(s.robot_pos.rmse, 0.0038);
}

TEST(VisionAccuracy, KicksAndChips) {
  const VisionScore s = run({"flat-kicks", "chips"}, 0.0015, 13, 30);
  EXPECT_EQ(s.nan_values, 0u);
  ASSERT_GE(s.kicks_counted, 4u);
  EXPECT_GE(s.kick_recall, 0.85);           // bar 99 %; measured 8/8 here (bench-vision.md)
  EXPECT_LE(s.kick_delay_median, 3.0);      // bar 2 frames
  EXPECT_LE(s.flats_called_chip, 1u + s.flats_counted / 10);  // bar 1 %
  // Bar 95 % of chips (apex >= 0.3 m) called chip 8 frames after the kick; 3/3 here.
  EXPECT_GE(s.chips_correct + 1, s.chips_counted);
}

// Chip vs flat 8 camera frames after the kick (the likelihood-ratio test with the
// kicker's line, chip_estimator.hpp), on chips only, both noise levels of the bars.
// Bar 95 % (not met at 3 mm): measured here 10/11 at 1.5 mm, 9/11 at 3 mm (s3-chip.md).
TEST(VisionAccuracy, ChipsWithinEightFrames) {
  const VisionScore a = run({"chips"}, 0.0015, 15, 120);
  const VisionScore b = run({"chips"}, 0.003, 15, 120);
  ASSERT_GE(a.chips_counted, 5u);
  ASSERT_GE(b.chips_counted, 5u);
  EXPECT_GE(static_cast<double>(a.chips_correct) / static_cast<double>(a.chips_counted), 0.85);
  EXPECT_GE(static_cast<double>(b.chips_correct) / static_cast<double>(b.chips_counted), 0.75);
  EXPECT_EQ(a.flats_called_chip + b.flats_called_chip, 0u);
}


// Flat kicks that roll from the start (the simulator's kicked ball can lose its
// sliding phase when it grazes the kicker's body) were called chips: the flat fit
// compared was the two-phase model, on other samples than the chip fit. Seed 4
// had 2 of 11 flat kicks called chip before (0 after).
TEST(VisionAccuracy, FlatKicksAreNotCalledChips) {
  const VisionScore s = run({"flat-kicks", "camera-seams"}, 0.0015, 4, 40);
  ASSERT_GE(s.flats_counted, 8u);
  EXPECT_EQ(s.flats_called_chip, 0u);       // bar <= 1 %
  EXPECT_LT(rmse(s, "rolling"), 0.004);     // bar 3 mm (a false chip spoils it)
}
