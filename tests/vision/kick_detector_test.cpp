#include "vision/kick_detector.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "model/ball_model.hpp"

using namespace sslkit;
using namespace sslkit::vision;

namespace {
std::vector<FusedRobot> kicker_at(const Vec2& pos, double heading, double t) {
  FusedRobot r;
  r.team = TeamColor::kBlue;
  r.id = 4;
  r.state.t = t;
  r.state.pos = pos;
  r.state.orientation = heading;
  r.state.has_orientation = true;
  r.published = true;
  return {r};
}
}  // namespace

TEST(VisionKickDetector, DetectsWithinTwoFramesAndBacktracks) {
  BallParams m;
  const double dt = 1 / 75.0;
  int delays_ok = 0, total = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Rng rng(100 + trial);
    KickDetectorParams p;
    KickDetector det(p);
    const double speed = 1.0 + 0.15 * trial;  // 1 .. 7 m/s
    const double heading = rng.uniform(-3, 3);
    const Vec2 robot(0.5, 0.5);
    const Vec2 ball0 = robot + 0.1 * unit(heading);
    const double t_kick = 1.0 + rng.uniform(0, dt);
    const FlatBall kick = FlatBall::kicked(ball0, speed * unit(heading), m);
    std::optional<KickEvent> ev;
    double t = 0.5;
    for (; t < 1.3 && !ev; t += dt) {
      const Vec2 truth = t < t_kick ? ball0 : kick.pos_at(t - t_kick);
      ev = det.observe(0, t, truth + Vec2(rng.normal(0, 0.002), rng.normal(0, 0.002)), kicker_at(robot, heading, t));
    }
    ++total;
    ASSERT_TRUE(ev.has_value()) << "speed " << speed;
    EXPECT_EQ(ev->robot_id, 4u);
    const double delay = (ev->t_detect - t_kick) / dt;
    if (delay <= 2.0) ++delays_ok;
    EXPECT_LE(delay, 3.0);
    EXPECT_NEAR(ev->t_kick, t_kick, 0.010) << "speed " << speed;
    EXPECT_NEAR((ev->pos - ball0).norm(), 0, 0.02);
    // The detector's speed is a first guess (the model fit refines it); the direction is good.
    EXPECT_GT(ev->vel.norm(), 0.3 * speed);
    EXPECT_LT(ev->vel.norm(), 2.2 * speed);
    EXPECT_LT(std::abs(wrap_angle(angle_of(ev->vel) - heading)), 0.25);
  }
  EXPECT_GE(delays_ok, total * 8 / 10);
}

TEST(VisionKickDetector, NoKickFromNoiseOrDribbling) {
  KickDetectorParams p;
  KickDetector det(p);
  Rng rng(7);
  const double dt = 1 / 75.0;
  // A robot driving at 2 m/s with the ball at its dribbler, for 20 s, noise 3 mm.
  for (int k = 0; k < 1500; ++k) {
    const double t = k * dt;
    const Vec2 robot(-3 + 2 * std::fmod(t, 3.0), 0);
    const Vec2 ball = robot + Vec2(0.1, 0);
    FusedRobot r = kicker_at(robot, 0, t)[0];
    r.state.vel = Vec2(2, 0);
    EXPECT_FALSE(det.observe(0, t, ball + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003)), {r}).has_value()) << t;
  }
  EXPECT_EQ(det.stats().kicks, 0u);
}

// A robot driving into a resting ball and kicking it while moving (camera-seams
// and moving scenarios): the candidate pair spans the kick and its direction
// relative to the kicker is poor, so the confirmation must use the long baseline.
TEST(VisionKickDetector, DetectsKickFromMovingRobot) {
  BallParams m;
  const double dt = 1 / 75.0;
  int detected = 0, total = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Rng rng(300 + trial);
    KickDetector det(KickDetectorParams{});
    const double v_robot = 0.7 + 0.07 * trial;  // 0.7 .. 2.7 m/s
    const double kick = 3.0 + 0.05 * trial;     // relative to the robot [m/s]
    const double heading = rng.uniform(-3, 3);
    const Vec2 h = unit(heading);
    const double t_kick = 1.0 + rng.uniform(0, dt);
    const Vec2 ball0(0.3, -0.2);
    // The robot's front reaches the resting ball at t_kick.
    // It drives at an angle to its heading (the ball leaves neither along its motion nor along h).
    const Vec2 drive = v_robot * unit(heading + (trial % 2 ? 0.7 : -0.7));
    const Vec2 robot_at_kick = ball0 - 0.1 * h;
    const FlatBall ball = FlatBall::kicked(ball0, drive + kick * h, m);
    bool found = false;
    for (double t = 0.6; t < 1.2 && !found; t += dt) {
      FusedRobot r = kicker_at(robot_at_kick + drive * (t - t_kick), heading, t)[0];
      r.state.vel = drive;
      const Vec2 truth = t < t_kick ? ball0 : ball.pos_at(t - t_kick);
      if (auto ev = det.observe(0, t, truth + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)), {r})) {
        EXPECT_GT(ev->t_detect, t_kick - 1e-9);
        EXPECT_LE((ev->t_detect - t_kick) / dt, 4.0);
        found = true;
      }
    }
    ++total;
    detected += found;
  }
  EXPECT_GE(detected, total - 1);  // measured: all
}

// No kick without a change of the ball's motion over ground (min_deviation):
// a robot backing away from a resting ball, and a ball rolling past a robot at
// 0.12 m, both at 3 mm noise. Before the check, both fired (issue 5: most false
// kicks of the simulator runs were these); the same runs with min_deviation = 0
// must fire, or the test would prove nothing.
namespace {
int false_kicks(double min_deviation) {
  const double dt = 1 / 75.0;
  int kicks = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Rng rng(900 + trial);
    KickDetectorParams p;
    p.min_deviation = min_deviation;
    KickDetector det(p);
    const double heading = rng.uniform(-3, 3);
    const Vec2 h = unit(heading), side(-h.y(), h.x());
    const Vec2 r0(0.3, -0.2);
    const bool backing = trial % 2 == 0;
    const double speed = 1.2 + 0.05 * trial;  // robot (backing) or ball (rolling past) [m/s]
    for (double t = 0.5; t < 2.0; t += dt) {
      const double tau = t - 1.0;
      Vec2 rpos = r0, rvel = Vec2::Zero(), ball;
      if (backing) {
        if (tau > 0) rpos = r0 - speed * tau * h, rvel = -speed * h;
        ball = r0 + 0.1 * h;
      } else {
        ball = r0 + 0.12 * side + speed * tau * h;  // passes the robot's side at t = 1
      }
      std::vector<FusedRobot> robots = kicker_at(rpos, heading, t);
      robots[0].state.vel = rvel;
      kicks += det.observe(0, t, ball + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003)), robots).has_value();
    }
  }
  return kicks;
}
}  // namespace

TEST(VisionKickDetector, NoKickWithoutAChangeOverGround) {
  EXPECT_GT(false_kicks(0.0), 5);  // without the check they fire: it is what stops them
  EXPECT_EQ(false_kicks(KickDetectorParams{}.min_deviation), 0);
}

// Issue 5's remaining misses: a robot dribbling at ~2 m/s kicks softly, the ball
// leaves only 0.5-0.9 m/s faster than the robot, and at 3 mm noise the pair
// directions relative to the robot are too poor for the pair rules. The contact
// cue (ball at the robot, then steadily further away along the contact normal) finds them.
namespace {
struct SoftKickResult {
  int detected = 0, total = 0, wrong_robot = 0, early = 0, releases = 0;
};
SoftKickResult soft_kicks_from_fast_robot(bool release) {
  BallParams m;
  const double dt = 1 / 75.0;
  SoftKickResult res;
  for (int trial = 0; trial < 30; ++trial) {
    Rng rng(500 + trial);
    KickDetectorParams p;
    p.release = release;
    KickDetector det(p);
    const double v_robot = 1.6 + 0.8 * trial / 29.0;  // 1.6 .. 2.4 m/s
    const double kick = 0.5 + 0.4 * (trial % 5) / 4.0;  // 0.5 .. 0.9 m/s relative to the robot
    const double heading = rng.uniform(-3, 3);
    const Vec2 h = unit(heading);
    const double t_kick = 1.0 + rng.uniform(0, dt);
    const Vec2 robot_at_kick(0.2, -0.3);
    const FlatBall ball = FlatBall::kicked(robot_at_kick + 0.09 * h, (v_robot + kick) * h, m);
    // A bystander beside the kick point (the kick must not be given to it).
    FusedRobot other = kicker_at(robot_at_kick + 0.2 * unit(heading + 1.3), heading, 0)[0];
    other.id = 9;
    bool found = false;
    for (double t = 0.6; t < 1.3 && !found; t += dt) {
      const Vec2 rpos = robot_at_kick + v_robot * (t - t_kick) * h;
      FusedRobot r = kicker_at(rpos + Vec2(rng.normal(0, 0.001), rng.normal(0, 0.001)), heading + rng.normal(0, 0.005), t)[0];
      r.state.vel = v_robot * h + Vec2(rng.normal(0, 0.05), rng.normal(0, 0.05));
      other.state.t = t;
      const Vec2 truth = t < t_kick ? Vec2(rpos + 0.09 * h) : ball.pos_at(t - t_kick);
      if (auto ev = det.observe(0, t, truth + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003)), {other, r})) {
        res.early += ev->t_detect < t_kick;
        res.wrong_robot += ev->robot_id != 4u;
        found = true;
      }
    }
    res.releases += static_cast<int>(det.stats().releases);
    ++res.total;
    res.detected += found;
  }
  return res;
}
}  // namespace

TEST(VisionKickDetector, DetectsSoftKickFromFastRobot) {
  const SoftKickResult without = soft_kicks_from_fast_robot(false);
  const SoftKickResult with = soft_kicks_from_fast_robot(true);
  EXPECT_LE(without.detected, with.total - 5);  // the pair rules alone miss many (measured: see issue-5 note)
  EXPECT_GE(with.detected, with.total - 3);  // measured 27/30 (the cue wants a 0.4 m/s gain over ground)
  EXPECT_GT(with.releases, 0);
  EXPECT_EQ(with.early, 0);
  EXPECT_EQ(with.wrong_robot, 0);
}

// The contact cue must not fire when a robot carrying the ball brakes and the
// ball rolls on, when it backs away from a resting ball, or on a resting ball at
// a robot's front (3 mm noise).
TEST(VisionKickDetector, ReleaseCueIgnoresBrakingAndBackingAway) {
  BallParams m;
  const double dt = 1 / 75.0;
  int kicks = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Rng rng(700 + trial);
    KickDetector det(KickDetectorParams{});
    const double heading = rng.uniform(-3, 3);
    const Vec2 h = unit(heading);
    const double t0 = 1.0;
    const Vec2 r0(0.0, 0.0);
    const int mode = trial % 3;
    const double v0 = 1.5 + 0.03 * trial, decel = 3.0;  // braking [m/s, m/s^2]
    const FlatBall rolling = FlatBall::kicked(r0 + 0.09 * h, v0 * h, m);
    for (double t = 0.5; t < 2.0; t += dt) {
      Vec2 rpos, rvel = Vec2::Zero(), truth;
      if (mode == 0) {  // carrying at v0, braking from t0 to rest; the ball rolls on
        const double tau = std::clamp(t - t0, 0.0, v0 / decel);
        rpos = t < t0 ? Vec2(r0 + v0 * (t - t0) * h) : Vec2(r0 + (v0 * tau - 0.5 * decel * tau * tau) * h);
        rvel = (t < t0 ? v0 : std::max(0.0, v0 - decel * (t - t0))) * h;
        truth = t < t0 ? Vec2(rpos + 0.09 * h) : rolling.pos_at(t - t0);
      } else if (mode == 1) {  // backing away from a resting ball at 1 m/s
        rpos = t < t0 ? r0 : Vec2(r0 - 1.0 * (t - t0) * h);
        rvel = t < t0 ? Vec2::Zero() : Vec2(-1.0 * h);
        truth = r0 + 0.09 * h;
      } else {  // resting at the front
        rpos = r0;
        truth = r0 + 0.09 * h;
      }
      FusedRobot r = kicker_at(rpos + Vec2(rng.normal(0, 0.001), rng.normal(0, 0.001)), heading, t)[0];
      r.state.vel = rvel;
      const bool kicked = det.observe(0, t, truth + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003)), {r}).has_value();
      EXPECT_FALSE(kicked) << "mode " << mode << " t " << t << " releases " << det.stats().releases;
      kicks += kicked;
    }
  }
  EXPECT_EQ(kicks, 0);
}

// Launch cue (issue 5, session 4): a robot's hull drives into a resting ball, as
// lib/sim does it (restitution 0.4: the ball leaves along the contact normal at
// 1.4 x the robot's normal speed, only 0.4 x faster than the robot). The pair
// rules need the ball to leave the robot quickly; the ball's motion over ground
// changes by metres per second at once, which the launch cue sees in the first two
// detections after the contact. `cameras`: 1, or 2 (camera 0 sees the ball until
// the contact, camera 1 only after it: a hand-over as when the robot hides the ball).
namespace {
struct HullHitResult {
  int total = 0, detected = 0, within_two = 0, wrong_robot = 0, early = 0, launches = 0;
  double worst_time = 0;  // largest |t_kick - true contact time| of the launch cue's kicks [s]
};
HullHitResult hull_hits(const KickDetectorParams& p, int cameras) {
  BallParams m;
  const double dt = 1 / 75.0;
  HullHitResult res;
  for (int trial = 0; trial < 40; ++trial) {
    Rng rng(1300 + trial);
    KickDetector det(p);
    const double u = 1.0 + 2.5 * trial / 39.0;                  // robot speed [m/s]
    const double drive = rng.uniform(-3, 3);
    const double phi = (trial % 2 ? 1 : -1) * rng.uniform(0.1, 0.7);  // normal vs drive direction [rad]
    const Vec2 d = unit(drive), n = unit(drive + phi);
    const Vec2 b0(0.4, -0.3);
    const Vec2 rc = b0 - 0.1115 * n;  // robot centre at contact (hull 0.09 + ball 0.0215)
    const double heading = drive + 2.0;  // the ball meets the side of the hull, not the kicker
    const FlatBall ball = FlatBall::kicked(b0, 1.4 * u * d.dot(n) * n, m);
    const double t_hit = 1.0 + rng.uniform(0, dt);
    // A bystander nearby: the launch must not be given to it.
    FusedRobot other = kicker_at(b0 + 0.25 * unit(drive + phi + 2.0), 0.3, 0)[0];
    other.id = 9;
    bool found = false;
    double first_after = 0;
    for (double t = 0.6; t < 1.3 && !found; t += dt) {
      const int cam = cameras == 2 && t >= t_hit ? 1 : 0;
      if (t >= t_hit && first_after == 0) first_after = t;
      FusedRobot r = kicker_at(rc + u * (t - t_hit) * d + Vec2(rng.normal(0, 0.001), rng.normal(0, 0.001)),
                               heading, t)[0];
      r.state.vel = u * d + Vec2(rng.normal(0, 0.05), rng.normal(0, 0.05));
      other.state.t = t;
      const Vec2 truth = t < t_hit ? b0 : ball.pos_at(t - t_hit);
      if (auto ev = det.observe(cam, t, truth + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003)), {other, r})) {
        found = true;
        res.early += ev->t_detect < t_hit;
        res.wrong_robot += ev->robot_id != 4u;
        // Two detections after the contact: the second one is at most 2 frames after it.
        res.within_two += ev->t_detect <= first_after + dt + 1e-6;
        if (det.stats().launches > 0) res.worst_time = std::max(res.worst_time, std::abs(ev->t_kick - t_hit));
      }
    }
    ++res.total;
    res.detected += found;
    res.launches += static_cast<int>(det.stats().launches);
  }
  return res;
}
HullHitResult hull_hits(bool launch, int cameras) {
  KickDetectorParams p;
  p.launch = launch;
  return hull_hits(p, cameras);
}
}  // namespace

TEST(VisionKickDetector, LaunchCueDetectsHullHitsWithinTwoDetections) {
  const HullHitResult with = hull_hits(true, 1);
  const HullHitResult without = hull_hits(false, 1);
  std::cout << "hull hits: with the launch cue " << with.detected << "/" << with.total << " (" << with.within_two
            << " at the second detection, " << with.launches << " by the cue, worst time " << with.worst_time
            << " s); without " << without.detected << " (" << without.within_two << ")\n";
  // Measured 39/40, 22 at the second detection after the contact (the others: the first
  // one came too soon after it to have left the track by launch_dev_first), 17 by the cue;
  // without it 6 at the second detection.
  EXPECT_GE(with.detected, with.total - 1);
  EXPECT_GE(with.within_two, with.total / 2);
  EXPECT_LE(without.within_two, with.within_two - 10);  // the pair and contact rules are later: the cue matters
  EXPECT_GE(with.launches, with.total / 3);
  EXPECT_EQ(with.early, 0);
  EXPECT_EQ(with.wrong_robot, 0);
  EXPECT_LT(with.worst_time, 0.008);  // back-tracked to the contact within ~half a frame
}

TEST(VisionKickDetector, LaunchCueTakesTheTrackFromAnotherCamera) {
  const HullHitResult with = hull_hits(true, 2);
  const HullHitResult without = hull_hits(false, 2);
  std::cout << "hand-over hull hits: with " << with.detected << "/" << with.total << " (" << with.within_two
            << " at the second detection); without " << without.detected << " (" << without.within_two << ")\n";
  // Measured 38/40, 16 at the second detection (the older one must be 2 cm off the
  // other camera's track); without the cue 33, none at the second detection.
  EXPECT_GE(with.detected, with.total - 3);
  EXPECT_GE(with.within_two, with.total / 3);
  EXPECT_LE(without.within_two, with.within_two - 10);
  EXPECT_EQ(with.early, 0);
  EXPECT_EQ(with.wrong_robot, 0);
}

// The launch cue must not fire on a ball a robot carries while it turns hard,
// accelerates or drives a tight circle (the ball's path bends by millimetres per
// frame), nor on one wild detection of a carried ball (an outlier is not two
// consistent ones). With centimetre thresholds cut to millimetres it does fire,
// so the thresholds are what stop it.
namespace {
int carried_launches(const KickDetectorParams& p, int* all_kicks) {
  const double dt = 1 / 75.0;
  int launches = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Rng rng(1700 + trial);
    KickDetector det(p);
    const double omega = (trial % 2 ? 1 : -1) * (3.0 + 0.25 * trial);  // [rad/s]
    const double h0 = rng.uniform(-3, 3);
    const Vec2 r0(0.0, 0.0);
    for (double t = 0.5; t < 2.5; t += dt) {
      const double tau = t - 0.5;
      Vec2 rpos, rvel;
      double heading;
      if (trial % 4 < 2) {  // turning on the spot, then accelerating at 6 m/s^2 along the heading
        heading = h0 + omega * tau;
        const double ta = std::max(0.0, tau - 1.0), s = 0.5 * 6.0 * ta * ta;
        rpos = r0 + s * unit(heading);
        rvel = 6.0 * ta * unit(heading);
      } else {  // driving a circle of 0.4 m at 2 m/s
        heading = h0 + 5.0 * tau;
        rpos = r0 + 0.4 * Vec2(std::sin(heading) - std::sin(h0), -std::cos(heading) + std::cos(h0));
        rvel = 2.0 * unit(heading);
      }
      Vec2 ball = rpos + 0.09 * unit(heading);
      if (trial % 4 == 3 && std::abs(tau - 1.0) < 0.5 * dt) ball += 0.06 * unit(heading + 1.0);  // one wild detection
      FusedRobot r = kicker_at(rpos + Vec2(rng.normal(0, 0.001), rng.normal(0, 0.001)), heading, t)[0];
      r.state.vel = rvel;
      r.state.omega = trial % 4 < 2 ? omega : 5.0;
      *all_kicks += det.observe(0, t, ball + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003)), {r}).has_value();
    }
    launches += static_cast<int>(det.stats().launches);
  }
  return launches;
}
}  // namespace

TEST(VisionKickDetector, LaunchCueIgnoresCarriedBallsAndSingleOutliers) {
  int kicks = 0, loose_kicks = 0;
  EXPECT_EQ(carried_launches(KickDetectorParams{}, &kicks), 0);
  KickDetectorParams loose;
  loose.launch_dev = 0.004;
  loose.launch_dev_first = 0.002;
  loose.launch_min_gain = 0.2;
  loose.launch_agree = 1.5;
  loose.launch_max_angle = 3.2;
  EXPECT_GT(carried_launches(loose, &loose_kicks), 0);
  // The older pair rules fire on some of the tight turns (measured 6 of the 20 runs,
  // before and after the launch cue); not the launch cue's doing.
  std::cout << "kicks by any rule on carried balls: " << kicks << "\n";
}

// A kicker driving up to a resting ball hides it from the camera for a few frames
// (seed 9 at 712.9 s, seed 201 at 692.97 s): the last detection on the track is
// seen while the robot is still > contact_dist away, the next one after the kick.
// The launch cue must take the robot where it was at the back-tracked kick time,
// and the kick time must be that of the contact (the scorer matches within 50 ms),
// and the same kick must not be found a second time when the pair rules see the
// ball leave 0.1 s after the back-tracked time. 3 mm noise.
namespace {
struct HiddenResult {
  int total = 0, detected = 0, on_time = 0, extra = 0;
  double worst = 0;
};
HiddenResult hidden_kicks(const KickDetectorParams& p) {
  BallParams m;
  const double dt = 1 / 75.0;
  HiddenResult res;
  for (int trial = 0; trial < 40; ++trial) {
    Rng rng(4400 + trial);
    KickDetector det(p);
    const double v_r = 1.5 + 1.5 * trial / 39.0;      // robot speed [m/s]
    // Odd trials: a slow separation (a collision or a soft kick of a robot driving on
    // with the ball): the ball stays hidden until well after the kick.
    const bool slow = trial % 2 == 1;
    const double ks = slow ? rng.uniform(0.6, 1.0) : rng.uniform(2.0, 5.0);  // relative to the robot [m/s]
    const double heading = rng.uniform(-3, 3);
    const Vec2 h = unit(heading);
    const Vec2 b0(0.4, -0.3);
    const Vec2 rc = b0 - 0.1 * h;                     // robot centre at the kick
    const double t_kick = 1.0 + rng.uniform(0, dt);
    const FlatBall ball = FlatBall::kicked(b0, (v_r + ks) * h, m);
    int kicks = 0;
    bool on_time = false;
    for (double t = 0.6; t < 1.4; t += dt) {
      const Vec2 robot = rc + v_r * (t - t_kick) * h;
      const Vec2 truth = t < t_kick ? b0 : ball.pos_at(t - t_kick);
      // Hidden while the robot is within 0.17 m of the resting ball, and until the
      // kicked ball is 0.15 m (slow: 0.13 m) from the robot centre.
      if (t < t_kick ? (robot - b0).norm() < 0.17 : (truth - robot).norm() < (slow ? 0.13 : 0.15)) continue;
      FusedRobot r = kicker_at(robot + Vec2(rng.normal(0, 0.001), rng.normal(0, 0.001)), heading, t)[0];
      r.state.vel = v_r * h + Vec2(rng.normal(0, 0.05), rng.normal(0, 0.05));
      if (auto ev = det.observe(0, t, truth + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003)), {r})) {
        ++kicks;
        if (kicks == 1) {
          res.worst = std::max(res.worst, std::abs(ev->t_kick - t_kick));
          on_time = std::abs(ev->t_kick - t_kick) < 0.025 && ev->t_detect - t_kick < 0.15;
        }
      }
    }
    ++res.total;
    res.detected += kicks > 0;
    res.on_time += on_time;
    res.extra += std::max(0, kicks - 1);
  }
  return res;
}
}  // namespace

TEST(VisionKickDetector, KickBehindTheRobotIsBacktrackedToTheContact) {
  const HiddenResult with = hidden_kicks(KickDetectorParams{});
  KickDetectorParams old_robot;
  old_robot.launch_robot_at_kick = false;
  // The later rules that also reach a robot that was further away at the last
  // detection (acceleration slack, launch cue first after a gap) off too.
  old_robot.launch_robot_acc = 0;
  old_robot.launch_first_after_gap = false;
  const HiddenResult without = hidden_kicks(old_robot);
  std::cout << "kicks behind the robot: " << with.detected << "/" << with.total << " found, " << with.on_time
            << " on time (worst first kick time " << with.worst << " s), " << with.extra
            << " found twice; robot at the last detection only: " << without.on_time << " on time\n";
  // Measured: 38 found, 36 within 25 ms (the two others 23 ms, by the pair rules), none twice;
  // robot at the last detection only: 2 on time.
  EXPECT_GE(with.detected, with.total - 3);
  EXPECT_GE(with.on_time, with.total - 5);
  EXPECT_EQ(with.extra, 0);
  EXPECT_LE(without.on_time, with.total / 4);  // the part that matters (else the test proves nothing)
}

// Seed 9 at 712.91 s, noise-free: a robot at 2.9 m/s drives into the resting ball,
// which it hides for 94 ms; the launch cue finds it at the second detection after it
// reappears, back-tracked to the contact, 83 ms after it. One frame later the pair
// rules see the ball leave the robot, 100.3 ms after the back-tracked time (past
// min_interval), and back-track to before the first kick was detected: that is the
// same kick, not a second one.
TEST(VisionKickDetector, SameKickIsNotFoundTwiceAfterALongBacktrack) {
  auto run = [](const KickDetectorParams& p) {
    BallParams m;
    KickDetector det(p);
    const Vec2 b0(2.7368, -3.4724), vr(2.92, -0.70), r0(2.6549, -3.4147);  // robot at the contact (t = 0)
    const FlatBall ball = FlatBall::kicked(b0, Vec2(2.60, -1.68), m);
    std::vector<KickEvent> out;
    for (double t : {-0.0639, -0.0505, -0.0371, -0.0237, 0.0698, 0.0831, 0.0965, 0.1098, 0.1232, 0.1366}) {
      FusedRobot r = kicker_at(r0 + vr * t, -0.57, 10 + t)[0];
      r.state.vel = vr;
      if (auto ev = det.observe(2, 10 + t, t < 0 ? b0 : ball.pos_at(t), {r})) out.push_back(*ev);
    }
    return out;
  };
  const std::vector<KickEvent> with = run(KickDetectorParams{});
  ASSERT_EQ(with.size(), 1u);
  EXPECT_NEAR(with[0].t_kick, 10.0, 0.01);
  KickDetectorParams no_check;
  no_check.same_kick_check = false;
  EXPECT_EQ(run(no_check).size(), 2u);  // the check is what stops the second one
}

// A robot driving past a resting ball at 0.12 m hides it from the camera for a few
// frames; once it has passed, the ball moves relative to the robot as if kicked
// (seeds 3, 5, 10 at 3 mm: false kicks). The deviation check must then fit the
// resting ball's detections from before the robot hid it (pre_window_hidden);
// with the short window only, it had nothing to fit and let the pair rules fire.
namespace {
int passing_false_kicks(double pre_window_hidden) {
  const double dt = 1 / 75.0;
  int kicks = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Rng rng(5100 + trial);
    KickDetectorParams p;
    p.pre_window_hidden = pre_window_hidden;
    KickDetector det(p);
    const double drive = rng.uniform(-3, 3);
    const Vec2 d = unit(drive), side(-d.y(), d.x());
    const double u = 1.2 + 1.3 * trial / 39.0;  // robot speed [m/s]
    const Vec2 b0(0.3, -0.2);
    const double lateral = rng.uniform(0.115, 0.13);
    for (double t = 0.5; t < 1.5; t += dt) {
      const Vec2 robot = b0 + lateral * side + u * (t - 1.0) * d;
      if ((robot - b0).norm() < 0.145) continue;  // hidden by the robot
      FusedRobot r = kicker_at(robot + Vec2(rng.normal(0, 0.001), rng.normal(0, 0.001)), drive + 1.0, t)[0];
      r.state.vel = u * d + Vec2(rng.normal(0, 0.05), rng.normal(0, 0.05));
      kicks += det.observe(0, t, b0 + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003)), {r}).has_value();
    }
  }
  return kicks;
}
}  // namespace

TEST(VisionKickDetector, NoKickWhenARobotPassesABallItHid) {
  const int with = passing_false_kicks(KickDetectorParams{}.pre_window_hidden);
  const int without = passing_false_kicks(0.0);
  std::cout << "robot passing a ball it hid: " << with << " false kicks in 40 (short window only: " << without << ")\n";
  EXPECT_LE(with, 2);     // measured 1 (a noisy fit extrapolated across a 93 ms gap)
  EXPECT_GE(without, 8);  // measured 14: the longer window is what stops them
}

// Slow launches (issue 5, session 6): a robot's hull grazes a resting ball, which
// leaves at ~1 m/s while the robot drives on beside it (the ball stays within 1 cm
// of the hull for 3 frames, so the pair and contact rules see no separation). At
// the second detection after the contact the ball is only 1.5-2.5 cm off its track,
// below launch_dev; from the third on it is further. The camera's detections and the
// robot (from the simulator's truth) of two kicks missed at 1.5 mm: seed 16 at
// 696.02 s (yellow 2, ball 1.01 m/s) and seed 19 at 795.86 s (blue 0, 1.06 m/s).
// The launch cue with contacts up to launch_max_after detections back finds both,
// back-tracked to the contact; looking back 2 detections only, neither.
namespace {
struct Recorded {
  std::vector<std::pair<double, Vec2>> det;  // [s from the true contact], [m]
  Vec2 r0, v0, acc;                           // robot at the contact, its velocity, acceleration
  double heading;
};
std::vector<KickEvent> replay(const Recorded& rec, const KickDetectorParams& p) {
  KickDetector det(p);
  std::vector<KickEvent> out;
  for (const auto& [dt, pos] : rec.det) {
    FusedRobot r = kicker_at(rec.r0 + rec.v0 * dt + 0.5 * dt * dt * rec.acc, rec.heading, 10 + dt)[0];
    r.state.vel = rec.v0 + dt * rec.acc;
    if (auto ev = det.observe(5, 10 + dt, pos, {r})) out.push_back(*ev);
  }
  return out;
}
const Recorded kSeed16{{{-0.0734, {-0.6645, 0.9927}}, {-0.0602, {-0.6646, 0.9937}}, {-0.0466, {-0.6652, 0.9923}},
                        {-0.0332, {-0.6666, 0.9893}}, {-0.0200, {-0.6637, 0.9920}}, {-0.0066, {-0.6673, 0.9915}},
                        {+0.0067, {-0.6685, 0.9961}}, {+0.0202, {-0.6775, 1.0077}}, {+0.0335, {-0.6837, 1.0173}},
                        {+0.0467, {-0.6881, 1.0285}}, {+0.0601, {-0.6988, 1.0423}}, {+0.0735, {-0.7046, 1.0522}},
                        {+0.0869, {-0.7086, 1.0625}}},
                       {-0.6285, 0.9048}, {0.74, 1.53}, {1.6, 2.5}, 2.11};
const Recorded kSeed19{{{-0.0793, {1.5066, -3.9216}}, {-0.0660, {1.5068, -3.9226}}, {-0.0526, {1.5054, -3.9229}},
                        {-0.0393, {1.5092, -3.9226}}, {+0.0005, {1.5036, -3.9251}}, {+0.0140, {1.4942, -3.9307}},
                        {+0.0274, {1.4840, -3.9432}}, {+0.0406, {1.4725, -3.9467}}, {+0.0542, {1.4656, -3.9538}},
                        {+0.0674, {1.4564, -3.9613}}, {+0.0808, {1.4449, -3.9666}}, {+0.0941, {1.4378, -3.9725}}},
                       {1.597, -3.858}, {0.42, -1.87}, {-1.0, 6.0}, 2.68};
}  // namespace

TEST(VisionKickDetector, SlowLaunchesAreFoundOnceOffTheTrack) {
  for (const Recorded* rec : {&kSeed16, &kSeed19}) {
    const std::vector<KickEvent> with = replay(*rec, KickDetectorParams{});
    ASSERT_EQ(with.size(), 1u);
    EXPECT_NEAR(with[0].t_kick, 10.0, 0.02);
    EXPECT_LE(with[0].t_detect - 10.0, 0.045);  // the 3rd or 4th detection after the contact
  }
  // Seed 16, looking back 2 detections only: the pair rules find it at 60 ms,
  // back-tracked to 53 ms after the contact (the scorer's limit is 50 ms). (Seed 19's
  // kick is found on time by this detector alone with the true robot states; the
  // fused run missed it.)
  KickDetectorParams two;
  two.launch_max_after = 2;
  for (const auto& e : replay(kSeed16, two)) EXPECT_GT(std::abs(e.t_kick - 10.0), 0.04);
}

// A robot drives into a rolling or resting ball from the camera's side and hides it
// from 50 ms before the contact until 70-150 ms after it (seeds 16, 17, 19, 26: gaps
// of 110-140 ms, longer than max_gap, so the camera's history restarts and no rule had
// a track). The launch cue takes the track from the detections before the gap and,
// with three detections after it on one line, back-tracks across it. 3 mm noise.
namespace {
struct HiddenLaunchResult {
  int total = 0, on_time = 0, extra = 0;
  double worst = 0;
};
HiddenLaunchResult hidden_launches(const KickDetectorParams& p) {
  BallParams m;
  const double dt = 1 / 75.0;
  HiddenLaunchResult res;
  for (int trial = 0; trial < 40; ++trial) {
    Rng rng(6300 + trial);
    KickDetector det(p);
    const double u = 1.5 + 1.5 * trial / 39.0;                          // robot speed [m/s]
    const double phi = (trial % 2 ? 1 : -1) * rng.uniform(0.0, 0.6);     // contact normal vs drive [rad]
    const double drive = rng.uniform(-3, 3);
    const Vec2 d = unit(drive), n = unit(drive + phi);
    const Vec2 v_roll = (trial % 3 == 0 ? 0.0 : 0.7) * unit(drive + 1.2 * (trial % 2 ? 1 : -1));
    const FlatBall before = FlatBall::kicked(Vec2(0.4, -0.3), v_roll, m);
    const double t_hit = 1.0 + rng.uniform(0, dt);
    const Vec2 b_hit = before.pos_at(t_hit - 0.5);
    const Vec2 rc = b_hit - 0.1115 * n;  // robot centre at the contact
    // The ball leaves along the normal at 1.4 x the robot's normal speed, plus what it had.
    const FlatBall after = FlatBall::kicked(b_hit, 1.4 * u * d.dot(n) * n + before.vel_at(t_hit - 0.5), m);
    const double hidden_after = rng.uniform(0.07, 0.15);
    int kicks = 0;
    bool on_time = false;
    for (double t = 0.5; t < 1.5; t += dt) {
      if (t > t_hit - 0.05 && t < t_hit + hidden_after) continue;
      // The robot accelerates at 3 m/s^2 (seed 16 at 720.37 s: 2.5 -> 3 m/s in 0.16 s).
      const double tau = t - t_hit;
      FusedRobot r = kicker_at(rc + (u * tau + 1.5 * tau * tau) * d + Vec2(rng.normal(0, 0.001), rng.normal(0, 0.001)),
                               drive + 2.0, t)[0];
      r.state.vel = (u + 3.0 * tau) * d + Vec2(rng.normal(0, 0.05), rng.normal(0, 0.05));
      const Vec2 truth = t < t_hit ? before.pos_at(t - 0.5) : after.pos_at(t - t_hit);
      if (auto ev = det.observe(0, t, truth + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003)), {r})) {
        if (++kicks > 1) continue;
        res.worst = std::max(res.worst, std::abs(ev->t_kick - t_hit));
        on_time = std::abs(ev->t_kick - t_hit) < 0.025;
      }
    }
    ++res.total;
    res.on_time += on_time;
    res.extra += std::max(0, kicks - 1);
  }
  return res;
}
}  // namespace

TEST(VisionKickDetector, LaunchHiddenLongerThanMaxGapIsBacktracked) {
  const HiddenLaunchResult with = hidden_launches(KickDetectorParams{});
  KickDetectorParams short_gap;
  short_gap.launch_max_hidden = short_gap.max_gap;
  const HiddenLaunchResult without = hidden_launches(short_gap);
  std::cout << "launches hidden > max_gap: " << with.on_time << "/" << with.total << " on time (worst kick time "
            << with.worst << " s, " << with.extra << " twice); gap limited to max_gap: " << without.on_time << "\n";
  KickDetectorParams pairs_first;
  pairs_first.launch_first_after_gap = false;
  const HiddenLaunchResult late = hidden_launches(pairs_first);
  KickDetectorParams no_slack;
  no_slack.launch_robot_acc = 0;
  const HiddenLaunchResult far = hidden_launches(no_slack);
  std::cout << "  pair rules first: " << late.on_time << "; no robot acceleration slack: " << far.on_time << "\n";
  // Measured 36/40 on time (the others 27-31 ms off), none with max_gap, 23 without the slack.
  EXPECT_GE(with.on_time, with.total - 4);
  EXPECT_EQ(with.extra, 0);
  EXPECT_LE(without.on_time, with.on_time - 15);
  EXPECT_LE(far.on_time, with.on_time - 8);  // the robot accelerated while the ball was hidden
  EXPECT_GE(late.on_time, with.on_time - 2);
}

// Seed 19 at 846.31 s (1.5 mm, both noise levels missed): yellow 3 at 1.8 m/s hits a
// ball rolling at 1.1 m/s; camera 5 loses it from 45 ms before the contact to 88 ms
// after it. At the third detection after the gap the pair rules fired with the kick
// time back-tracked within the detections after the gap (+90 ms: a miss and a false
// kick); asked first, the launch cue back-tracks across the gap to the contact.
TEST(VisionKickDetector, LaunchCueFirstAfterAGap) {
  const Recorded rec{{{-0.0986, {-0.6405, 0.6344}}, {-0.0855, {-0.6302, 0.6433}}, {-0.0719, {-0.6204, 0.6527}},
                      {-0.0588, {-0.6110, 0.6620}}, {-0.0454, {-0.6000, 0.6737}}, {+0.0879, {-0.4286, 0.6561}},
                      {+0.1014, {-0.4112, 0.6499}}, {+0.1148, {-0.3901, 0.6411}}, {+0.1282, {-0.3721, 0.6330}},
                      {+0.1415, {-0.3561, 0.6267}}, {+0.1546, {-0.3393, 0.6190}}},
                     {-0.628, 0.800}, {1.79, 0.0}, {3.0, 0.0}, 1.84};
  const std::vector<KickEvent> with = replay(rec, KickDetectorParams{});
  ASSERT_EQ(with.size(), 1u);
  EXPECT_NEAR(with[0].t_kick, 10.0, 0.03);
  KickDetectorParams pairs_first;
  pairs_first.launch_first_after_gap = false;
  const std::vector<KickEvent> late = replay(rec, pairs_first);
  ASSERT_FALSE(late.empty());
  EXPECT_GT(std::abs(late[0].t_kick - 10.0), 0.05);
}

namespace {
// A kicker driving at `robot_speed` along its heading kicks a ball at `speed` (over
// ground, flat). `ball_rest`: the ball rests (the robot drives onto it) instead of
// being carried along. Frames at 75 Hz from `t_first_after`, the first detection after
// the kick; `skip`: frame indices (0 = the first after the kick) the camera missed.
// Returns the event and the true kick time.
std::optional<KickEvent> kick_scene(Rng& rng, double sigma, double robot_speed, double speed, double after_kick,
                                    bool ball_rest, std::initializer_list<int> skip, double* t_kick_out,
                                    const KickDetectorParams& p) {
  BallParams m;
  KickDetector det(p);
  const double dt = 1 / 75.0;
  const double heading = rng.uniform(-3, 3);
  const Vec2 h = unit(heading);
  const double t_kick = 1.0;
  const Vec2 r_kick(0.3, -0.2);  // robot centre at the kick
  const Vec2 ball0 = r_kick + 0.1 * h;
  const FlatBall kick = FlatBall::kicked(ball0, (speed + robot_speed) * h, m);
  *t_kick_out = t_kick;
  std::optional<KickEvent> ev;
  const double t_first = t_kick + after_kick;
  for (int k = -20; k < 12 && !ev; ++k) {
    if (std::find(skip.begin(), skip.end(), k) != skip.end()) continue;
    const double t = t_first + k * dt;
    const Vec2 robot = r_kick + robot_speed * (t - t_kick) * h;
    const Vec2 rest = ball_rest ? ball0 : Vec2(robot + 0.1 * h);
    const Vec2 truth = t < t_kick ? rest : kick.pos_at(t - t_kick);
    std::vector<FusedRobot> rs = kicker_at(robot, heading, t);
    rs[0].state.vel = robot_speed * h;
    ev = det.observe(0, t, truth + Vec2(rng.normal(0, sigma), rng.normal(0, sigma)), rs);
  }
  return ev;
}
}  // namespace

// A moving kicker drives onto a resting ball and kicks it; the camera's first detection
// after the kick comes 3-6 ms after it (the ball 1.4-3.3 cm out) and the next frame is
// missed, so the first fast pair starts in flight (seed 241 at 3 mm, 647.63 s: a chip
// whose detector kick time was 20 ms late; the chip fit then lost that detection and
// took it for the resting ball). The kick time goes back before that detection
// (measured: 40 of 40 within 4 ms; with pair_moved_min = 0, 1 of 40).
TEST(VisionKickDetector, InstantPairStartingInFlightIsBacktrackedBeforeIt) {
  int on_time = 0, on_time_without = 0, found = 0;
  for (int trial = 0; trial < 40; ++trial) {
    for (int ablate = 0; ablate < 2; ++ablate) {
      Rng rng(700 + trial);
      KickDetectorParams p;
      if (ablate) p.pair_moved_min = 0;
      double t_kick = 0;
      const double after = rng.uniform(0.003, 0.0045);
      const auto ev = kick_scene(rng, 0.0015, rng.uniform(0.7, 0.9), rng.uniform(4.5, 5.0), after, true, {-1, 1},
                                 &t_kick, p);
      if (!ev) continue;
      found += !ablate;
      const bool ok = std::abs(ev->t_kick - t_kick) < 0.004 && (ev->pos - (Vec2(0.3, -0.2))).norm() < 0.14;
      (ablate ? on_time_without : on_time) += ok;
      if (!ablate) {
        EXPECT_LT(std::abs(ev->t_kick - t_kick), 0.006) << "trial " << trial;
      }
    }
  }
  std::cout << "on time " << on_time << " / without the back-track " << on_time_without << " of " << found << "\n";
  EXPECT_EQ(found, 40);
  EXPECT_GE(on_time, 36);
  EXPECT_LE(on_time_without, 4);   // the pair's midpoint: >= 13 ms late
}

// Guard: a kick inside the first fast pair (no frame missed, the older detection still
// at rest or carried along by the robot) keeps the pair's time, at 3 mm noise too:
// the back-track must not move it before the older detection.
TEST(VisionKickDetector, KickInsideTheFirstPairKeepsItsTime) {
  int early[2] = {0, 0}, found[2] = {0, 0};
  double err_sum[2] = {0, 0};
  for (int trial = 0; trial < 80; ++trial) {
    for (int ablate = 0; ablate < 2; ++ablate) {
      Rng rng(800 + trial);
      KickDetectorParams p;
      if (ablate) p.pair_moved_min = 0;
      double t_kick = 0;
      const double after = rng.uniform(0.001, 1 / 75.0 - 0.001);
      const bool rest = trial % 2 == 0;  // resting ball / ball carried at up to 2 m/s
      const auto ev = kick_scene(rng, 0.003, rest ? 0.0 : rng.uniform(0.0, 2.0), rng.uniform(3.0, 6.5), after, rest,
                                 {}, &t_kick, p);
      if (!ev) continue;
      ++found[ablate];
      const double t_prev = t_kick + after - 1 / 75.0;  // the last detection before the kick
      early[ablate] += ev->t_kick < t_prev - 0.001;
      err_sum[ablate] += std::abs(ev->t_kick - t_kick);
    }
  }
  std::cout << "early " << early[0] << " / " << early[1] << ", mean error " << err_sum[0] / found[0] << " / "
            << err_sum[1] / found[1] << "\n";
  EXPECT_GE(found[0], 78);
  EXPECT_EQ(found[0], found[1]);
  EXPECT_LE(early[0], early[1] + 1);
  EXPECT_LT(err_sum[0] / found[0], err_sum[1] / found[1] + 0.0005);
}
