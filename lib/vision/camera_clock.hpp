#pragma once
// Per-camera time model: frame interval and jitter from a sliding regression of
// t_capture on frame_number (TIGERs uses the same idea for its fps statistics),
// missed frames from frame-number gaps, the offset of the optional camera clock
// (t_capture_camera) and of our receive clock against t_capture.
//
// It also offers a corrected capture time: the regression line removes the
// periodic host-clock noise of some capture drivers (ssl-vision #173), and the
// camera clock plus its offset is better still when the camera sends it.
#include <array>
#include <cstdint>

namespace sslkit::vision {

struct CameraFrame;

enum class TimeSource {
  kCapture,      // t_capture as sent (default: what every other tool uses)
  kRegression,   // t_capture smoothed by the frame-number regression
  kCameraClock,  // t_capture_camera + estimated offset, when the camera sends it
};

struct CameraClockParams {
  int window = 100;          // frames in the regression [1], <= kMaxWindow
  std::uint32_t reset_gap = 10;  // a frame-number jump above this restarts the model [frames]
  double min_interval = 1e-3;    // plausible frame interval range [s]
  double max_interval = 0.2;
};

class CameraClock {
 public:
  static constexpr int kMaxWindow = 256;
  explicit CameraClock(CameraClockParams p = {});

  // Feeds one frame (in arrival order). Returns the frame-number gap minus one
  // (frames missed since the previous one), 0 on the first frame or after a reset.
  std::uint32_t observe(const CameraFrame& f);

  // Corrected capture time of a frame already observed (falls back to t_capture
  // while the model is not ready).
  double corrected_time(const CameraFrame& f, TimeSource src) const;

  bool ready() const { return n_ >= 10; }
  double frame_interval() const;   // [s]; 0 if not ready
  double frame_rate() const;       // [Hz]; 0 if not ready
  double jitter() const;           // rms residual of t_capture about the line [s]
  // Mean (t_capture - t_capture_camera) [s]; valid if has_camera_clock().
  double camera_clock_offset() const { return cam_n_ > 0 ? cam_offset_ : 0.0; }
  bool has_camera_clock() const { return cam_n_ > 0; }
  // Smallest (t_receive - t_capture) seen recently [s]: transport delay + clock offset
  // between the vision PC and us; maps our clock onto the capture clock.
  double receive_offset() const { return recv_n_ > 0 ? recv_offset_ : 0.0; }
  bool has_receive_offset() const { return recv_n_ > 0; }
  std::uint64_t frames() const { return frames_; }
  std::uint64_t missed() const { return missed_; }
  std::uint64_t resets() const { return resets_; }

 private:
  void restart(const CameraFrame& f);
  void refit() const;
  void rebase(std::uint32_t frame, double t);

  CameraClockParams p_;
  std::array<double, kMaxWindow> fx_{};  // frame number - base
  std::array<double, kMaxWindow> ft_{};  // t_capture - t_base
  int n_ = 0, head_ = 0;
  std::uint32_t base_frame_ = 0;
  double base_t_ = 0;
  bool started_ = false;
  std::uint32_t last_frame_ = 0;
  double sx_ = 0, sy_ = 0, sxx_ = 0, sxy_ = 0;
  mutable bool dirty_ = true;
  mutable double slope_ = 0, icept_ = 0, jitter_ = 0;
  double cam_offset_ = 0;
  std::uint64_t cam_n_ = 0;
  double recv_offset_ = 0;
  std::uint64_t recv_n_ = 0;
  std::uint64_t frames_ = 0, missed_ = 0, resets_ = 0;
};

}  // namespace sslkit::vision
