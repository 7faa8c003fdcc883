#pragma once
// The whole fusion, in the order data flows: wrapper packet -> boundary
// conversion (detection) -> per-camera clock (camera_clock) -> re-sorting
// (frame_buffer) -> robots (robot_fusion) -> ball, kicks, chips, contact
// (ball_fusion). snapshot(t) merges everything at any output time; predicting
// ahead of the newest capture (latency compensation) is just a later t.
//
// Deterministic: the same packets in the same order give the same output.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "geom/field.hpp"
#include "model/ball_model.hpp"
#include "vision/ball_fusion.hpp"
#include "vision/camera_clock.hpp"
#include "vision/camera_geometry.hpp"
#include "vision/detection.hpp"
#include "vision/frame_buffer.hpp"
#include "vision/robot_fusion.hpp"

class SSL_WrapperPacket;
class SSL_GeometryData;

namespace sslkit::vision {

struct VisionParams {
  TimeSource time_source = TimeSource::kCapture;
  CameraClockParams clock;
  FrameBufferParams buffer;
  RobotFusionParams robots;
  BallFusionParams ball;
  BallParams model;                 // ball model; replaced by the geometry packet's unless fixed
  bool model_from_geometry = true;
  double camera_timeout = 0.5;      // a camera silent this long no longer "contributes" [s]
};

struct Snapshot {
  double t = 0;                     // state time [s]
  double t_capture_latest = 0;      // newest capture time processed [s]
  std::uint64_t frame = 0;          // output counter
  std::vector<FusedRobot> robots;   // published robots at t
  BallOutput ball;
  std::vector<std::uint32_t> cameras;  // cameras heard from recently
};

struct VisionStats {
  std::uint64_t packets = 0;
  std::uint64_t frames = 0;          // detection frames processed
  std::uint64_t bad_frames = 0;      // non-finite times, camera id out of range
  std::uint64_t geometry = 0;
  std::uint64_t missed_frames = 0;   // from frame-number gaps
  ConversionStats conversion;
};

class VisionFilter {
 public:
  explicit VisionFilter(const VisionParams& p = {});
  VisionFilter(const VisionFilter&) = delete;
  VisionFilter& operator=(const VisionFilter&) = delete;

  // One wrapper packet (detection and/or geometry); t_receive is our clock [s]
  // (0 if unknown). Returns the number of camera frames processed now.
  int push(const SSL_WrapperPacket& w, double t_receive = 0);
  int push_frame(CameraFrame f);
  void set_geometry(const SSL_GeometryData& g);
  // Processes everything still held by the re-sorting buffer (end of input).
  int flush();

  // The fused world at time t (t >= newest capture predicts ahead).
  const Snapshot& snapshot(double t);
  double newest_capture() const { return newest_; }
  bool has_data() const { return stats_.frames > 0; }
  // Our clock mapped onto the capture clock, for "predict to now" [s].
  std::optional<double> capture_time_of(double t_local) const;

  const VisionParams& params() const { return p_; }
  const VisionStats& stats() const { return stats_; }
  const FrameBufferStats& buffer_stats() const { return buffer_.stats(); }
  const RobotFusionStats& robot_stats() const { return robots_.stats(); }
  const BallFusionStats& ball_stats() const { return ball_.stats(); }
  const KickDetectorStats& kick_stats() const { return ball_.kick_stats(); }
  const CameraClock* clock(std::uint32_t camera) const;
  const std::optional<Field>& field() const { return field_; }
  const BallParams& model() const { return p_.model; }
  const CameraPositions& cameras() const { return cams_; }

 private:
  void process(const CameraFrame& f);

  VisionParams p_;
  CameraPositions cams_;
  std::vector<std::unique_ptr<CameraClock>> clocks_;  // indexed by camera id (< kMaxCameras)
  std::array<double, CameraPositions::kMaxCameras> last_heard_{};
  FrameBuffer buffer_;
  RobotFusion robots_;
  BallFusion ball_;
  std::optional<Field> field_;
  double newest_ = 0;
  Snapshot snap_;
  std::vector<FusedRobot> pub_;
  VisionStats stats_;
};

}  // namespace sslkit::vision
