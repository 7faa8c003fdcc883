#pragma once
// A raw detection of the kicked ball, as the kick estimators fit them.
#include <cstdint>

#include "geom/vec.hpp"

namespace sslkit::vision {

struct KickSample {
  double t = 0;             // capture time [s]
  Vec2 pos = Vec2::Zero();  // ground projection as the camera reported it [m]
  std::uint32_t camera = 0;
};

}  // namespace sslkit::vision
