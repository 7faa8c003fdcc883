#include "vision/frame_buffer.hpp"

#include <algorithm>

namespace sslkit::vision {

void FrameBuffer::push(CameraFrame&& f) {
  ++s_.received;
  if (any_released_ && f.t < last_released_) {
    ++s_.late;
    if (p_.late == LatePolicy::kDrop) {
      ++s_.late_dropped;
      return;
    }
    if (late_.size() >= p_.capacity) {  // bounded, like everything else
      ++s_.late_dropped;
      return;
    }
    late_.push_back(std::move(f));
    return;
  }
  newest_ = std::max(newest_, f.t);
  Held h{std::move(f), arrivals_++};
  auto it = std::upper_bound(held_.begin(), held_.end(), h.f.t,
                             [](double t, const Held& x) { return t < x.f.t; });
  held_.insert(it, std::move(h));
}

void FrameBuffer::release(std::size_t i, CameraFrame* out) {
  Held& h = held_[i];
  if (any_released_ && h.arrival < last_arrival_released_) ++s_.reordered;
  last_arrival_released_ = std::max(last_arrival_released_, h.arrival);
  last_released_ = std::max(last_released_, h.f.t);
  any_released_ = true;
  *out = std::move(h.f);
  held_.erase(held_.begin() + static_cast<std::ptrdiff_t>(i));
  ++s_.released;
}

bool FrameBuffer::pop(CameraFrame* out) {
  if (!late_.empty()) {
    *out = std::move(late_.front());
    late_.erase(late_.begin());
    ++s_.released;
    return true;
  }
  if (held_.empty()) return false;
  if (held_.size() > p_.capacity) {
    ++s_.overflow;
    release(0, out);
    return true;
  }
  if (held_.front().f.t <= newest_ - p_.window) {
    release(0, out);
    return true;
  }
  return false;
}

bool FrameBuffer::pop_any(CameraFrame* out) {
  if (pop(out)) return true;
  if (held_.empty()) return false;
  release(0, out);
  return true;
}

}  // namespace sslkit::vision
