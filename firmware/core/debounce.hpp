// Debounce for the IR ball barrier (sampled at 1 kHz): the reported state only
// changes after the raw input has disagreed with it for a number of
// consecutive samples, separately for "ball in" and "ball out".
#pragma once

#include <cstdint>

namespace fw {

class Debounce {
 public:
  Debounce(std::uint16_t on_samples = 3, std::uint16_t off_samples = 10)
      : on_(on_samples), off_(off_samples) {}
  bool update(bool raw) {
    if (raw == state_) {
      count_ = 0;
    } else if (++count_ >= (raw ? on_ : off_)) {
      state_ = raw;
      count_ = 0;
    }
    return state_;
  }
  bool state() const { return state_; }
  void reset(bool s = false) { state_ = s; count_ = 0; }

 private:
  std::uint16_t on_, off_;
  std::uint16_t count_ = 0;
  bool state_ = false;
};

}  // namespace fw
