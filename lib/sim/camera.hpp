#pragma once
// SSL-Vision camera model: 4 or 8 ceiling cameras over a grid of the field with
// overlapping views, each with its own frame rate (60-75 Hz), phase, clock offset,
// processing delay, Gaussian position noise, missed and ghost detections, robot
// occlusion of the ball, and airborne balls projected to the ground along the
// camera ray (as SSL-Vision does, which assumes every ball lies on the ground).
// Output: SSL_WrapperPacket detection frames (mm at this boundary) and a geometry
// packet with pinhole calibrations (focal length, principal point, quaternion,
// translation, derived_camera_world_*) consistent with the projection used.
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "geom/field.hpp"
#include "model/ball_model.hpp"
#include "sim/world.hpp"

class SSL_WrapperPacket;
class SSL_GeometryData;

namespace sslkit::sim {

struct CameraConfig {
  int count = 8;                    // 4 (2 x 2) or 8 (4 x 2) cameras; 1 and 2 also work
  double rate = 75.0;               // [Hz] nominal frame rate per camera (60..75 typical)
  double rate_spread = 0.003;       // relative spread of the rates between cameras
  double height = 4.0;              // [m] camera height above the field
  double overlap = 0.5;             // [m] width of the band two neighbouring cameras share
  double tilt_sigma = 0.01;         // [rad] camera tilt from straight down (sigma)
  double position_sigma = 0.05;     // [m] camera offset from its cell centre (sigma)
  double sigma_ball = 0.0014;       // [m] ball position noise (ER-Force "realistic": 1.4 mm)
  double sigma_robot = 0.0013;      // [m] robot position noise
  double sigma_orientation = 0.01;  // [rad]
  double miss_ball = 0.05;          // probability a visible ball is not detected in a frame
  double miss_robot = 0.01;         // ... a visible robot
  double ghost_ball = 0.01;         // probability of a false ball somewhere in a camera's view per frame
  double ghost_dribbler = 0.05;     // [1/s per robot] false balls at a robot's dribbler (red IR light)
  bool occlusion = true;            // robots hide the ball from a camera
  double processing_delay = 0.004;  // [s] capture to send (mean)
  double processing_jitter = 0.0005;// [s] sigma
  double network_delay = 0.0002;    // [s] send to receive
  double timestamp_jitter = 0.0001; // [s] sigma on t_capture
  int image_width = 1280, image_height = 1024;  // [px]
};

struct Camera {
  std::uint32_t id = 0;
  Vec3 pos = Vec3::Zero();          // [m] world
  Eigen::Matrix3d r_wc = Eigen::Matrix3d::Identity();  // world -> camera rotation
  double focal = 1000;              // [px]
  double cx = 640, cy = 512;        // [px] principal point
  Vec2 view_min = Vec2::Zero(), view_max = Vec2::Zero();  // [m] region it reports
  double period = 1.0 / 75;         // [s]
  double next_capture = 0;          // [s] sim time
  double camera_clock_offset = 0;   // [s] t_capture_camera - t_capture
  std::uint32_t frame_number = 0;

  bool sees(const Vec2& p) const {
    return p.x() >= view_min.x() && p.x() <= view_max.x() && p.y() >= view_min.y() && p.y() <= view_max.y();
  }
  // Pixel coordinates of a world point; false if behind the camera.
  bool project(const Vec3& world, Vec2* px) const;
  // Where SSL-Vision would report a ball whose centre is at `world`: the camera ray
  // through it intersected with the plane z = ball_radius.
  Vec2 ground_projection(const Vec3& world, double ball_radius) const;
};

// One frame as received: the packet and its receive time (sim clock, s).
struct CameraFrame {
  double t_receive = 0;
  std::uint32_t camera_id = 0;
  std::string bytes;  // serialized SSL_WrapperPacket
};

class CameraRig {
 public:
  // start_time: world time of the first frames [s]; epoch_ns: Unix time of world time 0,
  // added to every t_capture / t_sent (the receive times in CameraFrame stay world time).
  CameraRig(const Field& field, const CameraConfig& cfg, std::uint64_t seed, double start_time = 0,
            std::int64_t epoch_ns = 0);

  const std::vector<Camera>& cameras() const { return cams_; }
  const CameraConfig& config() const { return cfg_; }
  // Earliest next capture time of any camera [s].
  double next_capture() const { return next_; }
  // Frames captured in (w.time() - w.dt(), w.time()]: each object is moved back to the
  // exact capture time along its velocity. Appends to `out` (unsorted by receive time).
  void capture(const World& w, std::vector<CameraFrame>& out);
  // Builds the detection packet of camera `c` at capture time t (used by capture()).
  void detect(const World& w, Camera& c, double t_capture, SSL_WrapperPacket* out);
  // Geometry packet: field, calibrations, ball models.
  void geometry(const BallParams& ball, SSL_GeometryData* out) const;

 private:
  Field field_;
  CameraConfig cfg_;
  Rng rng_;
  std::vector<Camera> cams_;
  double next_ = 0;
  double epoch_ = 0;  // [s]
};

}  // namespace sslkit::sim
