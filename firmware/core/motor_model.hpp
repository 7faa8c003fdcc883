// A first-order DC motor + quadrature encoder model. Not used on silicon: the
// host tests and the QEMU emulation build close the wheel loop through it
// (QEMU models no timers usable as encoders), so the PID runs against a plant.
#pragma once

#include <cstdint>

#include "types.hpp"

namespace fw {

struct MotorModelParams {
  float free_speed = 100.0f;   // rad/s at duty 1
  float tau_s = 0.02f;         // mechanical time constant
  float ticks_per_rev = 4096.0f;
};

class MotorModel {
 public:
  explicit MotorModel(const MotorModelParams& p = MotorModelParams{}) : p_(p) {}
  void step(const WheelArray& duty, bool enable, float dt) {
    for (int i = 0; i < kWheels; ++i) {
      const float target = enable ? duty[i] * p_.free_speed : 0.0f;
      speed_[i] += (target - speed_[i]) * (dt / (p_.tau_s + dt));
      // Whole ticks move to an integer counter so float precision never decays.
      frac_[i] += speed_[i] * dt * p_.ticks_per_rev / 6.28318531f;
      const auto whole = static_cast<std::int32_t>(frac_[i]);
      count_[i] += static_cast<std::uint32_t>(whole);
      frac_[i] -= static_cast<float>(whole);
    }
  }
  void encoders(std::uint16_t out[kWheels]) const {
    for (int i = 0; i < kWheels; ++i) {
      out[i] = static_cast<std::uint16_t>(count_[i] & 0xFFFFu);  // 16-bit timer view
    }
  }
  const WheelArray& speed() const { return speed_; }

 private:
  MotorModelParams p_;
  WheelArray speed_{};
  float frac_[kWheels] = {};
  std::uint32_t count_[kWheels] = {};  // wraps like a hardware counter
};

}  // namespace fw
