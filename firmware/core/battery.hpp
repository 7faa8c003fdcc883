// Battery monitor: low-pass filters the measured pack voltage and latches a
// cut-off (motors and kicker off, capacitor discharged) when the filtered
// voltage stays below the cut-off level for hold_ms. A warning level below the
// nominal voltage is reported (and beeped) before that.
#pragma once

#include <cstdint>

namespace fw {

struct BatteryParams {
  float warn_v = 14.0f;     // V, 4S LiPo: 3.5 V per cell
  float cutoff_v = 13.2f;   // V, 3.3 V per cell
  float absent_v = 3.0f;    // V, below this the pack is unplugged (bench power)
  std::uint32_t hold_ms = 500;  // time below cut-off before latching
  float filter_tau_s = 0.2f;    // low-pass time constant
};

class BatteryMonitor {
 public:
  explicit BatteryMonitor(const BatteryParams& p = BatteryParams{}) : p_(p) {}
  // Call periodically with the measured voltage (V) and the time step (s).
  void update(float volts, std::uint32_t now_ms, float dt);
  float voltage() const { return filtered_; }
  bool warning() const { return primed_ && filtered_ < p_.warn_v && !absent(); }
  bool cutoff() const { return cutoff_; }
  bool absent() const { return primed_ && filtered_ < p_.absent_v; }
  BatteryParams& params() { return p_; }

 private:
  BatteryParams p_;
  float filtered_ = 0.0f;
  bool primed_ = false;
  bool below_ = false;
  std::uint32_t below_since_ = 0;
  bool cutoff_ = false;
};

}  // namespace fw
