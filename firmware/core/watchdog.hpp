// Command watchdog: "fresh" while the last valid frame for this robot is
// younger than the timeout. The control step checks it every millisecond, so
// the motors stop at most timeout_ms after the last frame.
#pragma once

#include <cstdint>

namespace fw {

class CommandWatchdog {
 public:
  explicit CommandWatchdog(std::uint32_t timeout_ms = 100) : timeout_ms_(timeout_ms) {}
  void feed(std::uint32_t now_ms) { last_ms_ = now_ms; seen_ = true; }
  // Unsigned subtraction keeps this right across the 49-day tick wrap.
  bool fresh(std::uint32_t now_ms) const {
    return seen_ && now_ms - last_ms_ < timeout_ms_;
  }
  bool ever_fed() const { return seen_; }
  std::uint32_t last_ms() const { return last_ms_; }
  std::uint32_t age_ms(std::uint32_t now_ms) const { return seen_ ? now_ms - last_ms_ : UINT32_MAX; }
  std::uint32_t timeout_ms() const { return timeout_ms_; }

 private:
  std::uint32_t timeout_ms_;
  std::uint32_t last_ms_ = 0;
  bool seen_ = false;
};

}  // namespace fw
