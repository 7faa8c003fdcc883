// Wheel-speed PID (run at 1 kHz). Output is a motor duty in [out_min, out_max].
// Anti-windup: the integrator only grows while the output is not saturated in
// the same direction (conditional integration) and is clamped so that the
// integral term alone never exceeds the output range. The D term acts on the
// measurement, so set-point steps do not kick the motor.
#pragma once

namespace fw {

struct PidGains {
  float kp = 0.02f;      // duty per rad/s
  float ki = 0.4f;       // duty per rad
  float kd = 0.0f;       // duty per rad/s^2
  float out_min = -1.0f;
  float out_max = 1.0f;
};

class Pid {
 public:
  explicit Pid(const PidGains& g = PidGains{}) : g_(g) {}
  float step(float setpoint, float measured, float dt);  // dt in s, > 0
  void reset() { integral_ = 0.0f; prev_meas_ = 0.0f; primed_ = false; }
  float integral() const { return integral_; }
  bool saturated() const { return saturated_; }
  PidGains& gains() { return g_; }
  const PidGains& gains() const { return g_; }

 private:
  PidGains g_;
  float integral_ = 0.0f;  // already multiplied by ki (duty units)
  float prev_meas_ = 0.0f;
  bool primed_ = false;
  bool saturated_ = false;
};

}  // namespace fw
