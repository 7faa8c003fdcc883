// Kicker state machine (FIRMWARE.md 5.5). It decides when the booster charges
// the capacitor, when the flat or chip solenoid fires and for how long, and
// when the capacitor is dumped through the discharge resistor. Time and the
// measured capacitor voltage come in, charger/discharge/pulse requests go out;
// the HAL applies them.
#pragma once

#include <cstdint>

#include "types.hpp"

namespace fw {

enum class KickerState : std::uint8_t {
  Disabled,     // charger off, capacitor left as is
  Charging,     // charger on until the target voltage
  Ready,        // charged; recharges below target - hysteresis
  Armed,        // waits for the ball in the IR barrier
  Firing,       // charger off; one pulse issued
  Cooldown,     // lets the solenoid return before recharging
  Discharging,  // dumps the capacitor (shutdown, cut-off, fault)
  Error,        // charge timeout or over-voltage; charger off, dumping
};

const char* to_string(KickerState s);

// Ball speed (m/s) -> solenoid pulse length (us), piecewise linear between
// points sorted by speed; clamped at both ends. Calibrated from the console.
struct KickTable {
  static constexpr int kPoints = 4;
  float speed[kPoints] = {1.0f, 3.0f, 5.0f, 6.5f};            // m/s
  std::uint16_t pulse_us[kPoints] = {600, 1800, 3200, 4500};  // us
  std::uint16_t pulse_for(float speed_mps) const;
};

struct KickerParams {
  float target_v = 180.0f;        // V, stop charging
  float hysteresis_v = 10.0f;     // V, recharge below target - hysteresis
  float overvoltage_v = 210.0f;   // V, fault
  float safe_v = 20.0f;           // V, discharge done below this
  float min_fire_v = 50.0f;       // V, a pulse below this would not move the ball
  std::uint32_t charge_timeout_ms = 5000;
  std::uint32_t cooldown_ms = 100;
  std::uint16_t max_pulse_us = 6000;
  KickTable flat;
  KickTable chip{{0.5f, 1.5f, 3.0f, 4.0f}, {800, 2000, 3800, 5000}};
};

// What the robot asks of the kicker this tick.
struct KickerInput {
  float cap_v = 0.0f;      // measured capacitor voltage
  bool charge = false;     // charging allowed (command and not cut off)
  KickTrigger trigger = KickTrigger::Off;
  KickMode mode = KickMode::Flat;
  float speed = 0.0f;      // requested ball speed, m/s
  bool force = false;      // fire without the ball
  bool ball = false;       // debounced IR barrier
  bool shutdown = false;   // battery cut-off, power-down or fault elsewhere
};

struct KickerOutput {
  bool charger_on = false;
  bool discharge_on = false;
  // A pulse to start now (0 = none); issued exactly once per kick.
  std::uint16_t pulse_us = 0;
  KickMode pulse_mode = KickMode::Flat;
};

class Kicker {
 public:
  explicit Kicker(const KickerParams& p = KickerParams{}) : p_(p) {}
  KickerOutput step(const KickerInput& in, std::uint32_t now_ms);
  KickerState state() const { return state_; }
  bool ready() const { return state_ == KickerState::Ready || state_ == KickerState::Armed; }
  bool error() const { return state_ == KickerState::Error; }
  std::uint8_t error_code() const { return error_code_; }  // kErr* bits
  std::uint32_t kicks() const { return kicks_; }
  std::uint32_t refused_no_ball() const { return refused_no_ball_; }
  // Leaves Error (console "kick clear") once the capacitor is safe.
  bool clear_error(float cap_v);
  KickerParams& params() { return p_; }
  const KickerParams& params() const { return p_; }

  static constexpr std::uint8_t kErrChargeTimeout = 1;
  static constexpr std::uint8_t kErrOvervoltage = 2;

 private:
  void enter(KickerState s, std::uint32_t now_ms) { state_ = s; since_ms_ = now_ms; }
  KickerParams p_;
  KickerState state_ = KickerState::Disabled;
  std::uint32_t since_ms_ = 0;
  std::uint8_t error_code_ = 0;
  std::uint32_t kicks_ = 0;
  std::uint32_t refused_no_ball_ = 0;
  KickMode armed_mode_ = KickMode::Flat;
  float armed_speed_ = 0.0f;
};

}  // namespace fw
