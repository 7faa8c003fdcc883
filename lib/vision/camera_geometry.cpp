#include "vision/camera_geometry.hpp"

#include <cmath>

#include "ssl_vision_geometry.pb.h"

namespace sslkit::vision {

int CameraPositions::update(const SSL_GeometryData& g) {
  int n = 0;
  for (const auto& c : g.calib()) {
    if (c.camera_id() >= kMaxCameras || !c.has_derived_camera_world_tx() || !c.has_derived_camera_world_ty() ||
        !c.has_derived_camera_world_tz())
      continue;
    const Vec3 p(mm_to_m(c.derived_camera_world_tx()), mm_to_m(c.derived_camera_world_ty()),
                 mm_to_m(c.derived_camera_world_tz()));
    // A calibration with an absurd height is a stale or unused camera (ssl-vision #96).
    if (!p.allFinite() || p.z() < 0.5 || p.z() > 20) continue;
    pos_[c.camera_id()] = p;
    ++n;
  }
  return n;
}

void CameraPositions::set(std::uint32_t camera, const Vec3& pos) {
  if (camera < kMaxCameras) pos_[camera] = pos;
}

int CameraPositions::count() const {
  int n = 0;
  for (const auto& p : pos_) n += p.has_value();
  return n;
}

Vec2 project_to_ground(const Vec3& ball, const Vec3& cam, double rest_height) {
  const double ch = cam.z() - rest_height;  // camera above the projection plane
  const double z = ball.z();
  if (!(ch > z + 1e-3)) return ball.head<2>();
  const double k = ch / (ch - z);
  return cam.head<2>() + (ball.head<2>() - cam.head<2>()) * k;
}

}  // namespace sslkit::vision
