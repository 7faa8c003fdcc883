#pragma once
// One camera's detections in SI units: the single place where SSL-Vision's
// millimetres become metres (DESIGN.md). Non-finite values are dropped here, so
// nothing downstream ever sees a NaN from the wire.
#include <cstdint>
#include <optional>
#include <vector>

#include "geom/vec.hpp"

class SSL_DetectionFrame;

namespace sslkit::vision {

enum class TeamColor : std::uint8_t { kYellow = 1, kBlue = 2 };  // values as in ssl_gc_common Team

struct BallDetection {
  Vec2 pos = Vec2::Zero();  // ground projection [m], as SSL-Vision reports it
  double confidence = 1;    // 0..1
  double area = 0;          // blob area [px], 0 if absent
};

struct RobotDetection {
  TeamColor team = TeamColor::kYellow;
  std::uint32_t id = 0;
  Vec2 pos = Vec2::Zero();          // [m]
  std::optional<double> orientation;  // [rad], absent if the pattern had none
  double confidence = 1;
};

struct CameraFrame {
  std::uint32_t camera = 0;
  std::uint32_t frame_number = 0;
  double t_capture = 0;       // vision PC clock [s]
  double t_sent = 0;          // [s]
  std::optional<double> t_capture_camera;  // camera clock [s], if sent
  double t_receive = 0;       // our clock when the packet arrived [s] (0 if unknown)
  double t = 0;               // the time the filter uses (t_capture or a corrected one) [s]
  std::vector<BallDetection> balls;
  std::vector<RobotDetection> robots;
};

// Counts of what the boundary conversion threw away.
struct ConversionStats {
  std::uint64_t nonfinite_balls = 0;
  std::uint64_t nonfinite_robots = 0;
  std::uint64_t bad_ids = 0;  // robot ids above kMaxRobotId
};

// Robot pattern ids beyond this are treated as garbage (ssl-vision has 16 patterns;
// a margin for custom setups). Bounds the per-id state, whatever the input says.
constexpr std::uint32_t kMaxRobotId = 31;

// Converts a detection frame (mm) to SI (m). Returns false (and leaves `out`
// untouched) if the frame's times are not finite: such a frame cannot be ordered.
bool frame_from_proto(const SSL_DetectionFrame& f, double t_receive, CameraFrame* out,
                      ConversionStats* stats = nullptr);

}  // namespace sslkit::vision
