// Status indication: LED mask, LED-screen text and speaker beeps derived from
// the robot state. Beeps are queued on state *changes* only (link up/lost,
// kicker ready, kicker error, low battery, cut-off), never repeated per tick.
#pragma once

#include <cstdint>

#include "kicker.hpp"

namespace fw {

// LED mask bits (the coloured LEDs on the controller board).
inline constexpr std::uint8_t kLedPowerBit = 1u << 0;   // green: alive, blinks
inline constexpr std::uint8_t kLedLinkBit = 1u << 1;    // blue: commands fresh
inline constexpr std::uint8_t kLedKickerBit = 1u << 2;  // yellow: capacitor charged
inline constexpr std::uint8_t kLedBallBit = 1u << 3;    // white: ball in the barrier
inline constexpr std::uint8_t kLedErrorBit = 1u << 4;   // red: battery or kicker fault

struct StatusInput {
  std::uint8_t robot_id = 0;
  std::uint8_t channel_index = 0;
  bool link = false;          // commands fresh
  bool ball = false;
  KickerState kicker = KickerState::Disabled;
  bool battery_warn = false;
  bool battery_cutoff = false;
};

enum class Beep : std::uint8_t { None, LinkUp, LinkLost, KickerReady, KickerError, BatteryLow, Cutoff, Boot };

class Beeper {
 public:
  void play(Beep b, std::uint32_t now_ms);
  // Speaker frequency to output at now_ms (0 = silent).
  std::uint16_t tone(std::uint32_t now_ms);
  Beep playing() const { return current_; }

 private:
  struct Note { std::uint16_t hz; std::uint16_t ms; };
  static int notes(Beep b, const Note** out);
  Beep queue_[4] = {};
  int queued_ = 0;
  Beep current_ = Beep::None;
  std::uint32_t started_ = 0;
};

class Status {
 public:
  // Returns the LED mask; screen() and the beeper follow the same input.
  std::uint8_t update(const StatusInput& in, std::uint32_t now_ms);
  const char* screen() const { return screen_; }
  Beeper& beeper() { return beeper_; }
  Beep last_event() const { return last_event_; }

 private:
  void event(Beep b, std::uint32_t now_ms) { beeper_.play(b, now_ms); last_event_ = b; }
  Beeper beeper_;
  StatusInput prev_;
  bool primed_ = false;
  Beep last_event_ = Beep::None;
  char screen_[9] = {};
};

}  // namespace fw
