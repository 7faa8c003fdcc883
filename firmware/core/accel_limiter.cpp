#include "accel_limiter.hpp"

#include <cmath>

namespace fw {

BodyVel AccelLimiter::step(const BodyVel& target, float dt) {
  const float dx = target.vx - cur_.vx;
  const float dy = target.vy - cur_.vy;
  const float norm = std::sqrt(dx * dx + dy * dy);
  const float max_lin = lim_.linear * dt;
  if (norm > max_lin && norm > 0.0f) {
    const float k = max_lin / norm;  // keep the direction of the change
    cur_.vx += dx * k;
    cur_.vy += dy * k;
  } else {
    cur_.vx = target.vx;
    cur_.vy = target.vy;
  }
  const float dw = target.w - cur_.w;
  const float max_ang = lim_.angular * dt;
  cur_.w += dw > max_ang ? max_ang : (dw < -max_ang ? -max_ang : dw);
  return cur_;
}

}  // namespace fw
