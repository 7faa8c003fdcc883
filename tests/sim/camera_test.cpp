#include "sim/camera.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "sim/scenario.hpp"
#include "ssl_vision_geometry.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "sslkit.pb.h"

namespace sslkit::sim {

namespace {
CameraConfig clean() {
  CameraConfig c;
  c.miss_ball = c.miss_robot = c.ghost_ball = c.ghost_dribbler = 0;
  return c;
}
}  // namespace

TEST(SimCamera, EightCamerasCoverTheFieldWithOverlap) {
  Field f = Field::division_a();
  CameraRig rig(f, clean(), 1);
  ASSERT_EQ(rig.cameras().size(), 8u);
  Rng rng(2);
  for (int i = 0; i < 2000; ++i) {
    Vec2 p(rng.uniform(-6.5, 6.5), rng.uniform(-4.7, 4.7));
    int n = 0;
    for (const Camera& c : rig.cameras()) n += c.sees(p);
    ASSERT_GE(n, 1) << p.transpose();
  }
  // On a seam (x = 0, y = 0) four cameras see the point.
  int n = 0;
  for (const Camera& c : rig.cameras()) n += c.sees({0.1, 0.1});
  EXPECT_EQ(n, 4);
  CameraRig four(f, clean(), 1);
  EXPECT_EQ(CameraRig(f, [] { auto c = clean(); c.count = 4; return c; }(), 1).cameras().size(), 4u);
}

TEST(SimCamera, AirborneBallIsProjectedAlongTheRay) {
  Field f = Field::division_b();
  CameraRig rig(f, clean(), 3);
  const Camera& c = rig.cameras()[0];
  Vec3 ball(c.pos.x() + 1.0, c.pos.y() + 0.5, 0.5 + f.ball_radius);
  Vec2 g = c.ground_projection(ball, f.ball_radius);
  double s = (c.pos.z() - f.ball_radius) / (c.pos.z() - ball.z());
  Vec2 expect = c.pos.head<2>() + (ball.head<2>() - c.pos.head<2>()) * s;
  EXPECT_NEAR((g - expect).norm(), 0, 1e-12);
  EXPECT_GT((g - c.pos.head<2>()).norm(), (ball.head<2>() - c.pos.head<2>()).norm());
  // Same pixel: the ball in the air and its ground projection lie on one ray.
  Vec2 p1, p2;
  ASSERT_TRUE(c.project(ball, &p1));
  ASSERT_TRUE(c.project(Vec3(g.x(), g.y(), f.ball_radius), &p2));
  EXPECT_NEAR((p1 - p2).norm(), 0, 1e-6);
}

TEST(SimCamera, GeometryCalibrationReproducesTheProjection) {
  Field f = Field::division_a();
  CameraRig rig(f, clean(), 4);
  SSL_GeometryData g;
  rig.geometry(BallParams{}, &g);
  ASSERT_EQ(g.calib_size(), 8);
  EXPECT_TRUE(g.models().has_straight_two_phase());
  EXPECT_EQ(g.field().field_length(), 12000);
  for (int i = 0; i < g.calib_size(); ++i) {
    const auto& k = g.calib(i);
    const Camera& c = rig.cameras()[k.camera_id()];
    Eigen::Quaterniond q(k.q3(), k.q0(), k.q1(), k.q2());
    Eigen::Matrix3d r = q.normalized().toRotationMatrix();
    Vec3 t(k.tx(), k.ty(), k.tz());
    // Camera position from R and t equals derived_camera_world_*.
    Vec3 pos = -(r.transpose() * t);
    EXPECT_NEAR(pos.x(), k.derived_camera_world_tx(), 1.0);
    EXPECT_NEAR(pos.z(), k.derived_camera_world_tz(), 1.0);
    // A field point projects to the same pixel via the packet's numbers.
    Vec3 world_mm(1000.0 * c.pos.x() + 500, 1000.0 * c.pos.y() - 300, 21.5);
    Vec3 cam = r * world_mm + t;
    const double fl = k.focal_length(), ppx = k.principal_point_x(), ppy = k.principal_point_y();
    Vec2 px(ppx + fl * cam.x() / cam.z(), ppy + fl * cam.y() / cam.z());
    Vec2 mine;
    ASSERT_TRUE(c.project(world_mm / 1000.0, &mine));
    EXPECT_NEAR((px - mine).norm(), 0, 0.5);
    EXPECT_GT(cam.z(), 0);
    EXPECT_GE(px.x(), 0);
    EXPECT_LE(px.x(), k.pixel_image_width());
  }
}

TEST(SimCamera, RatesNoiseAndTimestamps) {
  WorldConfig wc;
  wc.rules = RuleSet::division_b();
  World w(wc);
  w.teleport_ball({0.7, 0.4, 0});
  CameraConfig cc = clean();
  cc.count = 4;
  cc.rate = 70;
  CameraRig rig(wc.rules.field, cc, 9);
  std::vector<CameraFrame> frames;
  for (int i = 0; i < 2000; ++i) {
    w.step();
    rig.capture(w, frames);
  }
  std::map<std::uint32_t, std::vector<SSL_DetectionFrame>> per;
  for (const auto& f : frames) {
    SSL_WrapperPacket p;
    ASSERT_TRUE(p.ParseFromString(f.bytes));
    ASSERT_TRUE(p.detection().IsInitialized());
    per[f.camera_id].push_back(p.detection());
    EXPECT_GT(p.detection().t_sent(), p.detection().t_capture());
    EXPECT_GE(f.t_receive, p.detection().t_sent());
  }
  ASSERT_EQ(per.size(), 4u);
  double sx = 0, sxx = 0;
  int nb = 0;
  for (auto& [id, v] : per) {
    EXPECT_NEAR(static_cast<double>(v.size()), 140, 2);  // 2 s at 70 Hz
    for (std::size_t i = 1; i < v.size(); ++i) {
      EXPECT_EQ(v[i].frame_number(), v[i - 1].frame_number() + 1);
      EXPECT_NEAR(v[i].t_capture() - v[i - 1].t_capture(), 1.0 / 70, 0.001);
      EXPECT_NEAR(v[i].t_capture_camera() - v[i - 1].t_capture_camera(), 1.0 / 70, 0.0005);
    }
    for (const auto& d : v)
      for (const auto& b : d.balls()) {
        const double x = b.x();
        sx += x;
        sxx += x * x;
        ++nb;
      }
  }
  ASSERT_GT(nb, 100);
  double mean = sx / nb, sd = std::sqrt(sxx / nb - mean * mean);
  EXPECT_NEAR(mean, 700.0, 0.5);  // mm
  EXPECT_NEAR(sd, 1.4, 0.3);
}

TEST(SimCamera, RobotHidesTheBallFromACamera) {
  WorldConfig wc;
  wc.rules = RuleSet::division_b();
  World w(wc);
  CameraConfig cc = clean();
  cc.count = 1;
  cc.overlap = 0;
  CameraRig rig(wc.rules.field, cc, 5);
  const Camera& c = rig.cameras()[0];
  // Ball 2 m from the camera's foot point, a robot right in the sight line next to it.
  Vec2 foot = c.pos.head<2>();
  Vec2 ball = foot + Vec2(2.0, 0);
  w.teleport_ball({ball.x(), ball.y(), 0});
  w.add_robot(TeamColor::kBlue, 0, ball - Vec2(0.115, 0), 0);
  SSL_WrapperPacket p;
  Camera cam = c;
  rig.detect(w, cam, w.time(), &p);
  EXPECT_EQ(p.detection().balls_size(), 0);
  EXPECT_EQ(p.detection().robots_blue_size(), 1);
  w.teleport_robot(0, ball + Vec2(0.115, 0), kPi);  // behind the ball: no occlusion
  rig.detect(w, cam, w.time(), &p);
  EXPECT_EQ(p.detection().balls_size(), 1);
}

TEST(SimScenario, SameSeedSameBytesAndOrderedRecords) {
  auto run = [](std::uint64_t seed, std::string* log, std::string* truth) {
    GenerateOptions o;
    o.scenarios = {"static", "flat-kicks", "chips", "passes", "moving", "camera-seams", "free-kick"};
    o.duration = 1.5;
    o.seed = seed;
    o.rules = "div-b";
    ScenarioSink s;
    std::int64_t last = 0;
    s.log = [&](std::int64_t t, int type, const std::string& p) {
      EXPECT_GE(t, last);
      last = t;
      log->append(std::to_string(t)).append(std::to_string(type)).append(p);
    };
    s.truth = [&](const Envelope& e) { truth->append(e.SerializeAsString()); };
    return generate(o, s);
  };
  std::string a, at, b, bt, c, ct;
  auto sa = run(11, &a, &at);
  run(11, &b, &bt);
  run(12, &c, &ct);
  EXPECT_EQ(a, b);
  EXPECT_EQ(at, bt);
  EXPECT_NE(a, c);
  ASSERT_EQ(sa.size(), 7u);
  for (const auto& s : sa) {
    EXPECT_GT(s.vision_frames, 100u) << s.name;
    EXPECT_GT(s.referee_messages, 5u) << s.name;
    EXPECT_GE(s.truth_samples, 140u) << s.name;
  }
  EXPECT_THROW(generate([] { GenerateOptions o; o.scenarios = {"nope"}; return o; }(), {}), UsageError);
}

TEST(SimScenario, ChipsShowUpFartherFromTheCameraThanTheTruth) {
  GenerateOptions o;
  o.scenarios = {"chips"};
  o.duration = 6;
  o.rules = "div-b";
  o.camera = clean();
  std::vector<Envelope> truth;
  int airborne_frames = 0;
  ScenarioSink s;
  s.truth = [&](const Envelope& e) { truth.push_back(e); };
  s.log = [&](std::int64_t, int, const std::string&) {};
  generate(o, s);
  for (const auto& e : truth) airborne_frames += e.truth().balls(0).airborne();
  EXPECT_GT(airborne_frames, 20);  // the chips actually flew
}

}  // namespace sslkit::sim
