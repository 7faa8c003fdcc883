#pragma once
// Camera positions from the geometry packet's calibrations (derived_camera_world_*,
// mm -> m), and the ray projection of an airborne ball onto the ground plane,
// which is what SSL-Vision reports for a ball in flight.
#include <array>
#include <cstdint>
#include <optional>

#include "geom/vec.hpp"

class SSL_GeometryData;

namespace sslkit::vision {

class CameraPositions {
 public:
  static constexpr std::uint32_t kMaxCameras = 32;
  // Takes every calibration with a plausible derived position (0.5..20 m high).
  // Returns the number of cameras taken.
  int update(const SSL_GeometryData& g);
  void set(std::uint32_t camera, const Vec3& pos);
  bool has(std::uint32_t camera) const { return camera < kMaxCameras && pos_[camera].has_value(); }
  const Vec3& pos(std::uint32_t camera) const { return *pos_[camera]; }
  int count() const;

 private:
  std::array<std::optional<Vec3>, kMaxCameras> pos_{};
};

// Where the ray from camera `cam` through the ball centre `ball` meets the plane
// of a resting ball's centre (`rest_height` above the ground). `ball.z()` is the
// height above that plane, as in lib/model. Undefined (returns the ball's ground
// point) if the ball is at or above the camera.
Vec2 project_to_ground(const Vec3& ball, const Vec3& cam, double rest_height);

}  // namespace sslkit::vision
