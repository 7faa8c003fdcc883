// Limits how fast the commanded body velocity may change, so wheels do not
// slip: the (vx, vy) change is clamped as a vector, w separately.
#pragma once

#include "types.hpp"

namespace fw {

struct AccelLimits {
  float linear = 4.0f;    // m/s^2, magnitude of the (vx, vy) change
  float angular = 30.0f;  // rad/s^2
};

class AccelLimiter {
 public:
  explicit AccelLimiter(const AccelLimits& l = AccelLimits{}) : lim_(l) {}
  // Moves the output toward target by at most the limits times dt (s).
  BodyVel step(const BodyVel& target, float dt);
  void reset(const BodyVel& v = BodyVel{}) { cur_ = v; }
  const BodyVel& current() const { return cur_; }
  AccelLimits& limits() { return lim_; }

 private:
  AccelLimits lim_;
  BodyVel cur_;
};

}  // namespace fw
