#include "status.hpp"

#include "text.hpp"

namespace fw {

int Beeper::notes(Beep b, const Note** out) {
  // Rising = good news, falling = bad news, low and long = stop.
  static const Note link_up[] = {{1000, 60}, {0, 30}, {1500, 60}};
  static const Note link_lost[] = {{1500, 60}, {0, 30}, {1000, 60}};
  static const Note ready[] = {{2000, 40}};
  static const Note error[] = {{400, 100}, {0, 60}, {400, 100}, {0, 60}, {400, 100}};
  static const Note low[] = {{800, 150}, {0, 100}, {800, 150}};
  static const Note cutoff[] = {{300, 800}};
  static const Note boot[] = {{1000, 50}, {1300, 50}, {1700, 50}};
  switch (b) {
    case Beep::LinkUp: *out = link_up; return 3;
    case Beep::LinkLost: *out = link_lost; return 3;
    case Beep::KickerReady: *out = ready; return 1;
    case Beep::KickerError: *out = error; return 5;
    case Beep::BatteryLow: *out = low; return 3;
    case Beep::Cutoff: *out = cutoff; return 1;
    case Beep::Boot: *out = boot; return 3;
    case Beep::None: break;
  }
  *out = nullptr;
  return 0;
}

void Beeper::play(Beep b, std::uint32_t now_ms) {
  if (current_ == Beep::None) {
    current_ = b;
    started_ = now_ms;
  } else if (queued_ < 4) {
    queue_[queued_++] = b;
  }  // a full queue drops the beep: indication must never block control
}

std::uint16_t Beeper::tone(std::uint32_t now_ms) {
  while (current_ != Beep::None) {
    const Note* n = nullptr;
    const int count = notes(current_, &n);
    std::uint32_t t = now_ms - started_;
    for (int i = 0; i < count; ++i) {
      if (t < n[i].ms) return n[i].hz;
      t -= n[i].ms;
    }
    // Finished: next in queue starts now.
    current_ = Beep::None;
    if (queued_ > 0) {
      current_ = queue_[0];
      for (int i = 1; i < queued_; ++i) queue_[i - 1] = queue_[i];
      --queued_;
      started_ = now_ms;
    }
  }
  return 0;
}

std::uint8_t Status::update(const StatusInput& in, std::uint32_t now_ms) {
  if (primed_) {
    if (in.link && !prev_.link) event(Beep::LinkUp, now_ms);
    if (!in.link && prev_.link) event(Beep::LinkLost, now_ms);
    if (in.kicker == KickerState::Ready && prev_.kicker == KickerState::Charging)
      event(Beep::KickerReady, now_ms);
    if (in.kicker == KickerState::Error && prev_.kicker != KickerState::Error)
      event(Beep::KickerError, now_ms);
    if (in.battery_warn && !prev_.battery_warn) event(Beep::BatteryLow, now_ms);
    if (in.battery_cutoff && !prev_.battery_cutoff) event(Beep::Cutoff, now_ms);
  } else {
    event(Beep::Boot, now_ms);
    primed_ = true;
  }
  prev_ = in;

  std::uint8_t leds = 0;
  // 1 Hz heartbeat; fast 4 Hz blink when something is wrong.
  const bool fault = in.battery_cutoff || in.kicker == KickerState::Error;
  if (((now_ms / (fault ? 125u : 500u)) & 1u) == 0) leds |= kLedPowerBit;
  if (in.link) leds |= kLedLinkBit;
  if (in.kicker == KickerState::Ready || in.kicker == KickerState::Armed) leds |= kLedKickerBit;
  if (in.ball) leds |= kLedBallBit;
  if (fault || in.battery_warn) leds |= kLedErrorBit;

  // Screen: the most important thing first; otherwise who we are.
  Text t(screen_, sizeof screen_);
  if (in.battery_cutoff) t.str("BAT OFF");
  else if (in.kicker == KickerState::Error) t.str("KICK ERR");
  else if (in.battery_warn) t.str("BAT LOW");
  else t.str("R").u32(in.robot_id).str(" C").u32(in.channel_index).str(in.link ? " OK" : " --");
  return leds;
}

}  // namespace fw
