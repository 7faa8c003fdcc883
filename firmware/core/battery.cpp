#include "battery.hpp"

namespace fw {

void BatteryMonitor::update(float volts, std::uint32_t now_ms, float dt) {
  if (!primed_) {
    filtered_ = volts;  // start from the first sample, not from 0 V
    primed_ = true;
  } else {
    const float a = dt / (p_.filter_tau_s + dt);
    filtered_ += a * (volts - filtered_);
  }
  // Bench power with no pack reads near 0 V: do not latch a cut-off for it.
  const bool low = filtered_ < p_.cutoff_v && !absent();
  if (!low) {
    below_ = false;
    return;
  }
  if (!below_) {
    below_ = true;
    below_since_ = now_ms;
  }
  if (now_ms - below_since_ >= p_.hold_ms) cutoff_ = true;  // latched until reset
}

}  // namespace fw
