// Single-producer single-consumer byte ring between an ISR and the main loop.
// N must be a power of two; head/tail only ever grow (wrap as unsigned).
#pragma once

#include <cstdint>

namespace fw {

template <unsigned N>
class Ring {
  static_assert((N & (N - 1)) == 0, "N must be a power of two");

 public:
  bool push(std::uint8_t b) {  // producer side
    if (head_ - tail_ >= N) {
      ++dropped_;
      return false;
    }
    buf_[head_ % N] = b;
    head_ = head_ + 1;
    return true;
  }
  int pop() {  // consumer side
    if (head_ == tail_) return -1;
    const std::uint8_t b = buf_[tail_ % N];
    tail_ = tail_ + 1;
    return b;
  }
  bool empty() const { return head_ == tail_; }
  std::uint32_t dropped() const { return dropped_; }

 private:
  std::uint8_t buf_[N] = {};
  volatile std::uint32_t head_ = 0;
  volatile std::uint32_t tail_ = 0;
  volatile std::uint32_t dropped_ = 0;
};

}  // namespace fw
