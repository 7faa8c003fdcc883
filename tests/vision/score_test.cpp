// ssl-evaluate vision's true-kick classes (lib/vision/score): the scorer only
// sees truth samples (100 Hz), not the simulator's events, so it infers
// "kicker kick" vs "robot collision" from geometry. Checked here against the
// events lib/sim emits (kKick vs kTouch) on kicks and collisions run in-process.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/rng.hpp"
#include "sim/world.hpp"
#include "sslkit.pb.h"
#include "vision/score.hpp"

using namespace sslkit;
using namespace sslkit::vision;

namespace {

struct SimEvent {
  double t;
  bool kick;  // kKick, else kTouch
};

struct Trial {
  std::vector<WorldState> truth;
  std::vector<SimEvent> events;
};

// mode 0: a kicker kicks a resting ball at its front (robot at rest or driving);
// mode 1: a robot drives its side into a resting ball;
// mode 2: a robot drives into a resting ball with its front corner (off-centre).
Trial run_trial(int mode, Rng& rng) {
  sim::World w;
  const double heading = rng.uniform(-3, 3);
  const Vec2 h = unit(heading), left(-h.y(), h.x());
  const Vec2 start(rng.uniform(-1, 1), rng.uniform(-1, 1));
  const int r = w.add_robot(sim::TeamColor::kBlue, 3, start, heading);
  // A second robot nearby but not touching: the classifier must pick the right one.
  w.add_robot(sim::TeamColor::kYellow, 1, start - 0.4 * h + 0.3 * left, heading);
  const double v = rng.uniform(0.8, 2.2);  // robot speed [m/s]
  sim::SimCommand cmd = sim::SimCommand::local({v, 0}, 0);
  Vec2 ball;
  if (mode == 0) {
    ball = start + 0.35 * h;  // straight ahead: reaches the kicker plate
    cmd.kick_speed = rng.uniform(1.0, 4.0);
  } else if (mode == 1) {
    cmd = sim::SimCommand::local({0, v}, 0);  // sideways: the hull hits it
    ball = start + 0.35 * left + rng.uniform(-0.03, 0.03) * h;
  } else {
    ball = start + 0.35 * h + rng.uniform(0.045, 0.08) * (rng.chance(0.5) ? left : Vec2(-left));
  }
  w.teleport_ball(Vec3(ball.x(), ball.y(), 0));
  w.set_command(r, cmd);
  Trial out;
  const int steps_per_sample = 10;  // 1 ms physics, 100 Hz truth as `ssl-evaluate generate`
  for (int i = 0; i < 800; ++i) {
    if (i % steps_per_sample == 0) {
      out.truth.emplace_back();
      w.to_truth(&out.truth.back());
    }
    w.step();
    for (const auto& e : w.events())
      if (e.type == sim::EventType::kKick || e.type == sim::EventType::kTouch)
        out.events.push_back({w.time(), e.type == sim::EventType::kKick});
    if (i == 400) w.set_command(r, sim::SimCommand::stop());
  }
  return out;
}

}  // namespace

TEST(VisionScore, KickClassesAgreeWithTheSimulatorsEvents) {
  Rng rng(2026);
  int kicker_ok = 0, kicker_n = 0, collision_ok = 0, collision_n = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int mode = trial % 3;
    const Trial t = run_trial(mode, rng);
    VisionScorer scorer(ScoreOptions{});
    for (const auto& s : t.truth) scorer.add_truth(s);
    const VisionScore s = scorer.finish();
    for (const auto& k : s.kicks) {
      // The simulator's first kick/touch event within the truth interval of the jump.
      const SimEvent* e = nullptr;
      for (const auto& x : t.events)
        if (x.t > k.t_true - 0.012 && x.t < k.t_true + 0.012) {
          e = &x;
          break;
        }
      if (!e) {
        for (const auto& x : t.events) std::cerr << "event " << x.t << " kick " << x.kick << "\n";
      }
      ASSERT_NE(e, nullptr) << "trial " << trial << ": a true kick at " << k.t_true << " without a sim event";
      if (e->kick) {
        ++kicker_n;
        kicker_ok += !k.collision;
      } else if (mode != 0) {
        ++collision_n;
        collision_ok += k.collision;
      }
      // mode 0 with a kTouch: the plate's centre pushed the ball head-on before the
      // kicker fired; along the heading from the dribbler point it is a kick to any
      // camera (the one ambiguity of the inference; measured 3 of 20, all < 1 m/s).
      EXPECT_EQ(k.robot, 1000u + 3u) << "trial " << trial;  // blue 3 launched it, not the bystander
    }
  }
  // Enough of both classes, and the inferred class is the simulator's.
  EXPECT_GE(kicker_n, 15);
  EXPECT_GE(collision_n, 15);
  EXPECT_EQ(kicker_ok, kicker_n);
  EXPECT_EQ(collision_ok, collision_n);
}

// False kicks are detections that match no true kick of either class; a
// detection of a collision is a detected collision, not a false kick.
TEST(VisionScore, CollisionDetectionsAreNotFalseKicks) {
  Rng rng(7);
  const Trial t = run_trial(1, rng);
  VisionScorer scorer(ScoreOptions{});
  for (const auto& s : t.truth) scorer.add_truth(s);
  // Find the true collision, then output one kick at its time and one at a quiet time.
  VisionScorer probe(ScoreOptions{});
  for (const auto& s : t.truth) probe.add_truth(s);
  const VisionScore truth_only = probe.finish();
  ASSERT_EQ(truth_only.kicks.size(), 1u);
  ASSERT_TRUE(truth_only.kicks[0].collision);
  const double tk = truth_only.kicks[0].t_true;
  for (double t_out : {tk + 0.03, tk + 3.0}) {
    Envelope env;
    WorldState* w = env.mutable_world();
    w->set_t(t_out);
    w->mutable_kick()->set_t_start(t_out - 0.03);
    scorer.add_output(env);
  }
  const VisionScore s = scorer.finish();
  EXPECT_EQ(s.collision_counted, s.kicks[0].speed >= 1.0 ? 1u : 0u);
  EXPECT_TRUE(s.kicks[0].detected);
  EXPECT_EQ(s.false_kicks, 1u);
  ASSERT_EQ(s.false_kick_list.size(), 1u);
  EXPECT_NEAR(s.false_kick_list[0].t_start, tk + 2.97, 1e-9);
}

// A chip is read chip_frames after the kick. When the truth ends (a scenario's last frame)
// before that time, no output can exist to read: the chip is left out (chips_unreadable), not
// counted as missed; with the truth running on, the same chip and outputs count as correct.
// One robot drives onto a ball and kicks it (chip if kick_angle > 0); truth every 10 ms, 1.5 s.
std::vector<WorldState> one_kick_truth(double kick_speed, double kick_angle) {
  sim::World w;
  const int r = w.add_robot(sim::TeamColor::kBlue, 3, Vec2(0, 0), 0);
  w.teleport_ball(Vec3(0.35, 0, 0));
  sim::SimCommand cmd = sim::SimCommand::local({1.0, 0}, 0);
  cmd.kick_speed = kick_speed;
  cmd.kick_angle = kick_angle;
  w.set_command(r, cmd);
  std::vector<WorldState> truth;
  for (int i = 0; i < 1500; ++i) {
    if (i % 10 == 0) {
      truth.emplace_back();
      w.to_truth(&truth.back());
    }
    w.step();
    if (i == 600) w.set_command(r, sim::SimCommand::stop());
  }
  return truth;
}

// The truth's kicks as the scorer finds them (no outputs).
VisionScore true_kicks(const std::vector<WorldState>& truth) {
  VisionScorer probe(ScoreOptions{});
  for (const auto& s : truth) probe.add_truth(s);
  return probe.finish();
}

// A scorer fed the truth up to `end` (a scenario cut off there).
void add_truth_until(VisionScorer& sc, const std::vector<WorldState>& truth, double end) {
  for (const auto& s : truth)
    if (s.t() <= end) sc.add_truth(s);
}

TEST(VisionScore, ChipKickedAtTheEndOfTheTruthIsLeftOut) {
  const std::vector<WorldState> truth = one_kick_truth(5.0, 0.7853981633974483);
  const VisionScore found = true_kicks(truth);
  ASSERT_EQ(found.kicks.size(), 1u);
  ASSERT_TRUE(found.kicks[0].chip);
  ASSERT_GE(found.kicks[0].apex, 0.3);
  const double tk = found.kicks[0].t_true;
  const double frame = 1.0 / 75;
  // The fusion's outputs: a chip from 2 frames after the kick, every frame, to `t_end`.
  auto score = [&](double truth_end, double out_end) {
    VisionScorer sc(ScoreOptions{});
    add_truth_until(sc, truth, truth_end);
    for (double t = tk + 2 * frame; t <= out_end; t += frame) {
      Envelope env;
      WorldState* o = env.mutable_world();
      o->set_t(t);
      o->mutable_kick()->set_t_start(tk);
      o->mutable_kick()->set_chip(true);
      sc.add_output(env);
    }
    return sc.finish();
  };
  const VisionScore full = score(1e9, tk + 1.0);
  EXPECT_EQ(full.chips_counted, 1u);
  EXPECT_EQ(full.chips_correct, 1u);
  EXPECT_EQ(full.chips_unreadable, 0u);
  // Truth and outputs end 5 frames after the kick (before the 8-frame read).
  const VisionScore cut = score(tk + 5 * frame, tk + 5 * frame);
  EXPECT_EQ(cut.chips_counted, 0u);
  EXPECT_EQ(cut.chips_correct, 0u);
  EXPECT_EQ(cut.chips_unreadable, 1u);
  EXPECT_TRUE(cut.kicks[0].detected);
}

// A kick its scenario cuts off (the truth stops soon after it) with fewer than two raw ball
// detections after it can be seen by no tracker: left out of recall as unreadable. With two
// detections, or a truth that goes on, it counts (and here is missed: no output has it).
TEST(VisionScore, KickCutOffByTheEndOfItsScenarioIsUnreadable) {
  const std::vector<WorldState> truth = one_kick_truth(4.0, 0.0);
  const VisionScore found = true_kicks(truth);
  ASSERT_EQ(found.kicks.size(), 1u);
  ASSERT_FALSE(found.kicks[0].chip);
  ASSERT_GE(found.kicks[0].speed, 1.0);
  const double tk = found.kicks[0].t_true;
  const double frame = 1.0 / 75;
  auto score = [&](double truth_end, int detections_after) {
    VisionScorer sc(ScoreOptions{});
    add_truth_until(sc, truth, truth_end);
    for (double t = tk - 1.0; t < tk; t += frame) sc.add_ball_detection(t);
    for (int i = 1; i <= detections_after; ++i) sc.add_ball_detection(tk + i * frame);
    Envelope env;
    env.mutable_world()->set_t(tk + 0.01);
    sc.add_output(env);
    return sc.finish();
  };
  const VisionScore cut1 = score(tk + 3 * frame, 1);
  EXPECT_EQ(cut1.kicks_unreadable, 1u);
  EXPECT_EQ(cut1.kicks_counted, 0u);
  EXPECT_EQ(cut1.flats_counted, 0u);
  const VisionScore cut2 = score(tk + 3 * frame, 2);
  EXPECT_EQ(cut2.kicks_unreadable, 0u);
  EXPECT_EQ(cut2.kicks_counted, 1u);
  EXPECT_EQ(cut2.kicks_detected, 0u);
  // The scenario goes on: a long occlusion is the tracker's problem, the kick counts.
  const VisionScore on = score(1e9, 1);
  EXPECT_EQ(on.kicks_unreadable, 0u);
  EXPECT_EQ(on.kicks_counted, 1u);
}
