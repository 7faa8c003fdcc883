#include "kicker.hpp"

namespace fw {

const char* to_string(KickerState s) {
  switch (s) {
    case KickerState::Disabled: return "off";
    case KickerState::Charging: return "charging";
    case KickerState::Ready: return "ready";
    case KickerState::Armed: return "armed";
    case KickerState::Firing: return "firing";
    case KickerState::Cooldown: return "cooldown";
    case KickerState::Discharging: return "discharging";
    case KickerState::Error: return "error";
  }
  return "?";
}

std::uint16_t KickTable::pulse_for(float v) const {
  if (v <= speed[0]) return pulse_us[0];
  for (int i = 1; i < kPoints; ++i) {
    if (v <= speed[i]) {
      const float span = speed[i] - speed[i - 1];
      const float t = span > 0.0f ? (v - speed[i - 1]) / span : 1.0f;
      const float us = static_cast<float>(pulse_us[i - 1]) +
                       t * static_cast<float>(pulse_us[i] - pulse_us[i - 1]);
      return static_cast<std::uint16_t>(us + 0.5f);
    }
  }
  return pulse_us[kPoints - 1];
}

KickerOutput Kicker::step(const KickerInput& in, std::uint32_t now_ms) {
  KickerOutput out;
  const std::uint32_t in_state = now_ms - since_ms_;

  // Faults first, from any state: over-voltage means the charger misbehaves.
  if (in.cap_v > p_.overvoltage_v && state_ != KickerState::Error) {
    error_code_ |= kErrOvervoltage;
    enter(KickerState::Error, now_ms);
  }
  if (in.shutdown && state_ != KickerState::Error && state_ != KickerState::Discharging) {
    enter(KickerState::Discharging, now_ms);
  }

  switch (state_) {
    case KickerState::Disabled:
      if (in.charge) enter(KickerState::Charging, now_ms);
      break;
    case KickerState::Charging:
      if (!in.charge) {
        enter(KickerState::Disabled, now_ms);
      } else if (in.cap_v >= p_.target_v) {
        enter(KickerState::Ready, now_ms);
      } else if (in_state >= p_.charge_timeout_ms) {
        error_code_ |= kErrChargeTimeout;
        enter(KickerState::Error, now_ms);
      } else {
        out.charger_on = true;
      }
      break;
    case KickerState::Ready:
    case KickerState::Armed: {
      if (!in.charge) {
        enter(KickerState::Disabled, now_ms);
        break;
      }
      // Top up while waiting; firing switches the charger off below.
      out.charger_on = in.cap_v < p_.target_v - p_.hysteresis_v;
      const bool fire_ok = in.cap_v >= p_.min_fire_v;
      if (in.trigger == KickTrigger::Off) {
        if (state_ == KickerState::Armed) enter(KickerState::Ready, now_ms);  // disarmed
      } else if (in.trigger == KickTrigger::Now) {
        if ((in.ball || in.force) && fire_ok) {
          armed_mode_ = in.mode;
          armed_speed_ = in.speed;
          enter(KickerState::Firing, now_ms);
        } else if (!in.ball && !in.force) {
          ++refused_no_ball_;
        }
      } else {  // OnBall
        armed_mode_ = in.mode;
        armed_speed_ = in.speed;
        if (state_ != KickerState::Armed) enter(KickerState::Armed, now_ms);
        if ((in.ball || in.force) && fire_ok) enter(KickerState::Firing, now_ms);
      }
      if (state_ == KickerState::Firing) {
        // Charger forced off in the same tick as the pulse starts.
        out.charger_on = false;
        const KickTable& t = armed_mode_ == KickMode::Chip ? p_.chip : p_.flat;
        std::uint16_t us = t.pulse_for(armed_speed_);
        if (us > p_.max_pulse_us) us = p_.max_pulse_us;
        out.pulse_us = us;
        out.pulse_mode = armed_mode_;
        ++kicks_;
      }
      break;
    }
    case KickerState::Firing:
      // The pulse went out last tick (the HAL times it); wait for the coil.
      enter(KickerState::Cooldown, now_ms);
      break;
    case KickerState::Cooldown:
      if (in_state >= p_.cooldown_ms)
        enter(in.charge ? KickerState::Charging : KickerState::Disabled, now_ms);
      break;
    case KickerState::Discharging:
      out.discharge_on = in.cap_v > p_.safe_v;
      if (!out.discharge_on && !in.shutdown) enter(KickerState::Disabled, now_ms);
      break;
    case KickerState::Error:
      out.discharge_on = in.cap_v > p_.safe_v;  // never leave energy in a faulty kicker
      break;
  }
  if (state_ == KickerState::Error || state_ == KickerState::Discharging) {
    // Also in the tick that entered the state: no energy left in a fault.
    out.charger_on = false;
    out.pulse_us = 0;
    out.discharge_on = in.cap_v > p_.safe_v;
  }
  return out;
}

bool Kicker::clear_error(float cap_v) {
  if (state_ != KickerState::Error || cap_v > p_.safe_v) return false;
  error_code_ = 0;
  state_ = KickerState::Disabled;
  return true;
}

}  // namespace fw
