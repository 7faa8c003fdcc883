#pragma once
// Re-sorts camera frames by capture time within a bounded window, so frames that
// arrive out of order are still applied in time order (RoboTeam Twente and
// ER-Force drop them instead; VISION.md "What this means", item 2).
//
// A frame is released once a frame `window` seconds newer has arrived (or the
// buffer is full, or at flush). A frame older than one already released is
// *late*: by policy it is either processed at once (the trackers apply it to its
// own camera, whose order is intact) or dropped; either way it is counted.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "vision/detection.hpp"

namespace sslkit::vision {

enum class LatePolicy { kProcess, kDrop };

struct FrameBufferParams {
  double window = 0.004;          // re-sort horizon [s]; 0 = release at once (no added latency)
  std::size_t capacity = 64;      // frames held at most; a full buffer releases its oldest
  LatePolicy late = LatePolicy::kProcess;
};

struct FrameBufferStats {
  std::uint64_t received = 0;
  std::uint64_t released = 0;
  std::uint64_t reordered = 0;     // released after a frame that arrived later than it
  std::uint64_t late = 0;          // older than a frame already released
  std::uint64_t late_dropped = 0;  // ... and dropped by policy
  std::uint64_t overflow = 0;      // released early because the buffer was full
};

class FrameBuffer {
 public:
  explicit FrameBuffer(FrameBufferParams p = {}) : p_(p) {
    if (p_.capacity == 0) p_.capacity = 1;
    held_.reserve(p_.capacity);
  }

  // Call pop() until it returns false after every push: that keeps the buffer bounded.
  void push(CameraFrame&& f);
  // Moves the next frame due for processing into *out; false if none is due yet.
  bool pop(CameraFrame* out);
  // Like pop, but releases everything held (end of input).
  bool pop_any(CameraFrame* out);
  std::size_t held() const { return held_.size() + late_.size(); }
  const FrameBufferStats& stats() const { return s_; }
  const FrameBufferParams& params() const { return p_; }

 private:
  void release(std::size_t i, CameraFrame* out);

  FrameBufferParams p_;
  struct Held {
    CameraFrame f;
    std::uint64_t arrival;
  };
  std::vector<Held> held_;          // sorted by f.t
  std::vector<CameraFrame> late_;   // late frames to process at once (kProcess)
  double newest_ = -1e300;
  double last_released_ = -1e300;
  std::uint64_t arrivals_ = 0;
  std::uint64_t last_arrival_released_ = 0;
  bool any_released_ = false;
  FrameBufferStats s_;
};

}  // namespace sslkit::vision
