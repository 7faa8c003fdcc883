#include "pid.hpp"

namespace fw {

float Pid::step(float setpoint, float measured, float dt) {
  const float err = setpoint - measured;
  const float deriv = primed_ ? -(measured - prev_meas_) / dt : 0.0f;
  prev_meas_ = measured;
  primed_ = true;

  const float p = g_.kp * err;
  const float d = g_.kd * deriv;
  const float candidate = integral_ + g_.ki * err * dt;
  const float unsat = p + candidate + d;
  // Integrate unless that pushes further into saturation.
  const bool high = unsat > g_.out_max && err > 0.0f;
  const bool low = unsat < g_.out_min && err < 0.0f;
  if (!high && !low) integral_ = candidate;
  if (integral_ > g_.out_max) integral_ = g_.out_max;
  if (integral_ < g_.out_min) integral_ = g_.out_min;

  float out = p + integral_ + d;
  saturated_ = false;
  if (out > g_.out_max) { out = g_.out_max; saturated_ = true; }
  if (out < g_.out_min) { out = g_.out_min; saturated_ = true; }
  return out;
}

}  // namespace fw
