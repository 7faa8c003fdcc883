#include "sim/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "ssl_vision_geometry.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace sslkit::sim {

bool Camera::project(const Vec3& world, Vec2* px) const {
  Vec3 c = r_wc * (world - pos);
  if (c.z() <= 1e-6) return false;
  *px = Vec2(cx + focal * c.x() / c.z(), cy + focal * c.y() / c.z());
  return true;
}

Vec2 Camera::ground_projection(const Vec3& world, double ball_radius) const {
  double dz = pos.z() - world.z();
  if (dz <= 1e-6) return world.head<2>();
  double s = (pos.z() - ball_radius) / dz;
  return pos.head<2>() + (world.head<2>() - pos.head<2>()) * s;
}

CameraRig::CameraRig(const Field& field, const CameraConfig& cfg, std::uint64_t seed, double start_time,
                     std::int64_t epoch_ns)
    : field_(field), cfg_(cfg), rng_(seed), epoch_(static_cast<double>(epoch_ns) * 1e-9) {
  if (cfg_.count < 1 || cfg_.count > 16) throw UsageError("camera count must be 1..16");
  if (!(cfg_.rate >= 1 && cfg_.rate <= 1000)) throw UsageError("camera rate must be 1..1000 Hz");
  int nx = cfg_.count >= 8 ? cfg_.count / 2 : (cfg_.count >= 2 ? cfg_.count / 2 : 1);
  int ny = cfg_.count >= 2 ? 2 : 1;
  if (cfg_.count == 2) nx = 2, ny = 1;
  const double X = field.half_length() + field.boundary_width_goal_line;
  const double Y = field.half_width() + field.boundary_width;
  const double cw = 2 * X / nx, ch = 2 * Y / ny;
  std::uint32_t id = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      Camera c;
      c.id = id++;
      Vec2 centre(-X + cw * (i + 0.5), -Y + ch * (j + 0.5));
      c.view_min = centre - Vec2(cw, ch) / 2 - Vec2(i > 0 ? cfg_.overlap / 2 : 0, j > 0 ? cfg_.overlap / 2 : 0);
      c.view_max = centre + Vec2(cw, ch) / 2 + Vec2(i + 1 < nx ? cfg_.overlap / 2 : 0, j + 1 < ny ? cfg_.overlap / 2 : 0);
      c.pos = Vec3(centre.x() + rng_.normal(0, cfg_.position_sigma), centre.y() + rng_.normal(0, cfg_.position_sigma),
                   cfg_.height + rng_.normal(0, cfg_.position_sigma));
      // Looking straight down (camera x = world x, camera y = world -y, optical axis = world -z),
      // then a small random tilt and yaw.
      Eigen::Matrix3d down;
      down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
      Eigen::Matrix3d tilt = (Eigen::AngleAxisd(rng_.normal(0, cfg_.tilt_sigma), Vec3::UnitX()) *
                              Eigen::AngleAxisd(rng_.normal(0, cfg_.tilt_sigma), Vec3::UnitY()) *
                              Eigen::AngleAxisd(rng_.normal(0, cfg_.tilt_sigma), Vec3::UnitZ()))
                                 .toRotationMatrix();
      c.r_wc = tilt * down;
      c.cx = cfg_.image_width / 2.0 + rng_.normal(0, 5);
      c.cy = cfg_.image_height / 2.0 + rng_.normal(0, 5);
      // Focal length so the reported region (plus a margin) fits into the image.
      Vec2 half = (c.view_max - c.view_min) / 2 + Vec2(0.3, 0.3);
      c.focal = std::min(cfg_.image_width / 2.0 / (half.x() / cfg_.height),
                         cfg_.image_height / 2.0 / (half.y() / cfg_.height));
      double rate = cfg_.rate * (1 + rng_.uniform(-cfg_.rate_spread, cfg_.rate_spread));
      c.period = 1.0 / rate;
      c.next_capture = start_time + rng_.uniform(0, c.period);
      c.camera_clock_offset = rng_.uniform(100, 10000);  // camera clock: seconds since boot
      c.frame_number = static_cast<std::uint32_t>(rng_.below(100000));
      cams_.push_back(c);
    }
  }
  next_ = 1e300;
  for (const Camera& c : cams_) next_ = std::min(next_, c.next_capture);
}

void CameraRig::capture(const World& w, std::vector<CameraFrame>& out) {
  const double t = w.time();
  if (next_ > t) return;
  next_ = 1e300;
  for (Camera& c : cams_) {
    while (c.next_capture <= t) {
      SSL_WrapperPacket pkt;
      double tc = c.next_capture;
      detect(w, c, tc, &pkt);
      CameraFrame f;
      f.camera_id = c.id;
      f.t_receive = pkt.detection().t_sent() - epoch_ + cfg_.network_delay;  // world time
      pkt.SerializeToString(&f.bytes);
      out.push_back(std::move(f));
      c.next_capture += c.period;
    }
    next_ = std::min(next_, c.next_capture);
  }
}

void CameraRig::detect(const World& w, Camera& c, double t_capture, SSL_WrapperPacket* out) {
  out->Clear();
  auto* d = out->mutable_detection();
  d->set_frame_number(c.frame_number++);
  double tc = epoch_ + t_capture + rng_.normal(0, cfg_.timestamp_jitter);
  d->set_t_capture(tc);
  d->set_t_sent(tc + std::max(0.001, rng_.normal(cfg_.processing_delay, cfg_.processing_jitter)));
  d->set_t_capture_camera(t_capture + c.camera_clock_offset);
  d->set_camera_id(c.id);
  const double back = t_capture - w.time();  // <= 0: move objects back to the capture instant
  const double br = field_.ball_radius;

  // Robots.
  for (const SimRobot& r : w.robots()) {
    if (!r.present) continue;
    Vec2 p = r.pos + r.vel * back;
    if (!c.sees(p) || rng_.chance(cfg_.miss_robot)) continue;
    auto* o = r.team == TeamColor::kBlue ? d->add_robots_blue() : d->add_robots_yellow();
    o->set_confidence(static_cast<float>(rng_.uniform(0.85, 1.0)));
    o->set_robot_id(r.id);
    Vec2 n(p.x() + rng_.normal(0, cfg_.sigma_robot), p.y() + rng_.normal(0, cfg_.sigma_robot));
    o->set_x(static_cast<float>(m_to_mm(n.x())));
    o->set_y(static_cast<float>(m_to_mm(n.y())));
    o->set_orientation(static_cast<float>(wrap_angle(r.orientation + r.vel_angular * back +
                                                     rng_.normal(0, cfg_.sigma_orientation))));
    Vec2 px;
    if (!c.project(Vec3(p.x(), p.y(), r.spec->height), &px)) px = Vec2::Zero();
    o->set_pixel_x(static_cast<float>(px.x()));
    o->set_pixel_y(static_cast<float>(px.y()));
    o->set_height(static_cast<float>(m_to_mm(r.spec->height)));
  }

  // The ball: its centre at the capture time, then what this camera makes of it.
  const SimBall& b = w.ball();
  Vec3 bc = b.pos + b.vel * back;
  bc.z() = b.pos.z() > 0 ? std::max(0.0, b.pos.z() + b.vel.z() * back - 0.5 * kGravity * back * back) : 0.0;
  Vec3 centre(bc.x(), bc.y(), bc.z() + br);
  Vec2 seen = c.ground_projection(centre, br);
  bool visible = c.sees(seen) && !rng_.chance(cfg_.miss_ball);
  if (visible && cfg_.occlusion) {
    // Hidden if the sight line from the ball to the camera passes through a robot body.
    for (const SimRobot& r : w.robots()) {
      if (!r.present) continue;
      double h = r.spec->height;
      if (centre.z() >= h) continue;
      double s = (h - centre.z()) / (c.pos.z() - centre.z());  // fraction of the ray below the robot top
      Vec2 a = centre.head<2>(), e = a + (c.pos.head<2>() - a) * s;
      Vec2 rp = r.pos + r.vel * back;
      if (dist_to_segment(rp, a, e) < r.spec->radius - 0.3 * br) {
        visible = false;
        break;
      }
    }
  }
  auto add_ball = [&](const Vec2& p, double conf) {
    auto* o = d->add_balls();
    o->set_confidence(static_cast<float>(conf));
    o->set_x(static_cast<float>(m_to_mm(p.x())));
    o->set_y(static_cast<float>(m_to_mm(p.y())));
    Vec2 px;
    Vec3 on_ground(p.x(), p.y(), br);
    double depth = (c.pos - on_ground).norm();
    if (!c.project(on_ground, &px)) px = Vec2::Zero();
    o->set_pixel_x(static_cast<float>(px.x()));
    o->set_pixel_y(static_cast<float>(px.y()));
    double rad_px = c.focal * br / depth;
    o->set_area(static_cast<std::uint32_t>(std::lround(kPi * rad_px * rad_px)));
  };
  if (visible)
    add_ball({seen.x() + rng_.normal(0, cfg_.sigma_ball), seen.y() + rng_.normal(0, cfg_.sigma_ball)},
             rng_.uniform(0.7, 1.0));
  // Ghosts: clutter anywhere in view, and red light at the dribblers.
  if (rng_.chance(cfg_.ghost_ball))
    add_ball({rng_.uniform(c.view_min.x(), c.view_max.x()), rng_.uniform(c.view_min.y(), c.view_max.y())},
             rng_.uniform(0.2, 0.8));
  double p_dribbler = cfg_.ghost_dribbler * c.period;
  for (const SimRobot& r : w.robots()) {
    if (!r.present || !c.sees(r.pos) || !rng_.chance(p_dribbler)) continue;
    add_ball(r.pos + r.heading() * (r.spec->center_to_dribbler + 0.01), rng_.uniform(0.3, 0.9));
  }
}

void CameraRig::geometry(const BallParams& ball, SSL_GeometryData* out) const {
  out->Clear();
  field_.to_geometry(out->mutable_field());
  for (const Camera& c : cams_) {
    auto* k = out->add_calib();
    k->set_camera_id(c.id);
    k->set_focal_length(static_cast<float>(c.focal));
    k->set_principal_point_x(static_cast<float>(c.cx));
    k->set_principal_point_y(static_cast<float>(c.cy));
    k->set_distortion(0.0f);
    // q0..q2: vector part, q3: scalar part of the world -> camera rotation (ssl-vision's
    // order, partly unverified: PROTOCOLS.md §1); t: camera = R * world + t, in mm.
    Eigen::Quaterniond q(c.r_wc);
    k->set_q0(static_cast<float>(q.x()));
    k->set_q1(static_cast<float>(q.y()));
    k->set_q2(static_cast<float>(q.z()));
    k->set_q3(static_cast<float>(q.w()));
    Vec3 t = -(c.r_wc * c.pos) * 1000.0;
    k->set_tx(static_cast<float>(t.x()));
    k->set_ty(static_cast<float>(t.y()));
    k->set_tz(static_cast<float>(t.z()));
    k->set_derived_camera_world_tx(static_cast<float>(m_to_mm(c.pos.x())));
    k->set_derived_camera_world_ty(static_cast<float>(m_to_mm(c.pos.y())));
    k->set_derived_camera_world_tz(static_cast<float>(m_to_mm(c.pos.z())));
    k->set_pixel_image_width(static_cast<std::uint32_t>(cfg_.image_width));
    k->set_pixel_image_height(static_cast<std::uint32_t>(cfg_.image_height));
  }
  ball.to_geometry(out->mutable_models());
}

}  // namespace sslkit::sim
