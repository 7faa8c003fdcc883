// Plain value types shared by the firmware core modules. Freestanding C++17:
// no heap, no exceptions, no RTTI; everything here is trivially copyable.
#pragma once

#include <array>
#include <cstdint>

namespace fw {

inline constexpr int kWheels = 4;

// Body velocity in the robot frame: x forward, y left, w counter-clockwise.
struct BodyVel {
  float vx = 0.0f;  // m/s
  float vy = 0.0f;  // m/s
  float w = 0.0f;   // rad/s
};

// One value per wheel, index = motor number M1..M4 (rad/s for speeds).
using WheelArray = std::array<float, kWheels>;

enum class KickMode : std::uint8_t { Flat = 0, Chip = 1 };

// When a kick request fires: never, at once (ball required unless forced),
// or as soon as the IR barrier sees the ball.
enum class KickTrigger : std::uint8_t { Off = 0, Now = 1, OnBall = 2 };

// A decoded command for this robot in SI units (filled from the shared radio
// codec by radio_link.cpp; nothing else in the core knows the wire format).
struct Command {
  std::uint8_t robot_id = 0;
  std::uint8_t seq = 0;
  BodyVel vel;                         // robot frame
  float kick_speed = 0.0f;             // m/s requested ball speed
  KickMode kick_mode = KickMode::Flat;
  KickTrigger trigger = KickTrigger::Off;
  bool charge = false;                 // allow charging the kicker capacitor
  bool force = false;                  // fire without the ball in the barrier
  float dribbler = 0.0f;               // -1..1 of full dribbler speed
};

}  // namespace fw
