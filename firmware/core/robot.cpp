#include "robot.hpp"

#include "text.hpp"

namespace fw {

namespace radio = sslkit::radio;

namespace {
constexpr float kTwoPi = 6.28318531f;
void run_control(void* self, std::uint32_t now) { static_cast<Robot*>(self)->control_step(now); }
void run_supervise(void* self, std::uint32_t now) { static_cast<Robot*>(self)->supervise_step(now); }
void run_screen(void* self, std::uint32_t now) { static_cast<Robot*>(self)->screen_step(now); }
const char* trigger_name(KickTrigger t) {
  return t == KickTrigger::Now ? "now" : t == KickTrigger::OnBall ? "ball" : "off";
}
}  // namespace

Robot::Robot(Hal& hal, const RobotParams& p)
    : hal_(hal), p_(p), kin_(p.kin), ramp_(p.accel), kicker_(p.kicker), battery_(p.battery),
      wd_(p.cmd_timeout_ms) {
  for (auto& pid : pid_) pid = Pid(p.pid);
}

void Robot::init() {
  mode_ = decode_mode_switch(hal_.mode_switch());
  hal_.radio_set_channel(mode_.rf_channel);
  stop_motion();
  hal_.set_charger(false);
  hal_.set_discharge(false);
  const std::uint32_t now = hal_.millis();
  sched_.add(run_control, this, 1, now);
  sched_.add(run_supervise, this, 10, now + 3);  // offsets spread the load
  sched_.add(run_screen, this, 100, now + 7);
  last_control_ms_ = now;
  TextBuf<72> t;
  t.str("fw ready id=").u32(mode_.robot_id).str(" ch=").u32(mode_.channel_index)
      .str(" rf=").u32(mode_.rf_channel).str(mode_.yellow ? " team=yellow" : " team=blue")
      .str(kin_.valid() ? "" : " KINEMATICS INVALID");
  println(t.c_str());
}

void Robot::poll() {
  const std::uint32_t now = hal_.millis();
  std::uint8_t buf[radio::CobsReceiver::kMaxFrame];
  for (int i = 0; i < 4; ++i) {  // bounded: a flood cannot starve the control loop
    const std::size_t n = hal_.radio_receive(buf, sizeof buf);
    if (n == 0) break;
    handle_frame(buf, n, now);
  }
  for (int i = 0; i < 32; ++i) {
    const int c = hal_.console_getc();
    if (c < 0) break;
    if (c == '\n' || c == '\r') {
      if (line_len_ > 0) {
        line_[line_len_] = '\0';
        line_len_ = 0;
        handle_console_line(line_);
      }
    } else if (line_len_ + 1 < sizeof line_) {
      line_[line_len_++] = static_cast<char>(c);
    }
  }
  sched_.run(hal_.millis());
  hal_.kick_watchdog();
}

void Robot::handle_frame(const std::uint8_t* data, std::size_t n, std::uint32_t now) {
  const std::uint32_t bad_before = link_.bad;
  const RxResult r = decode_for_robot(data, n, mode_.robot_id, mode_.yellow, link_);
  if (link_.bad != bad_before && p_.log_commands) {
    TextBuf<48> t;
    t.str("rx bad t=").u32(now).str(": ").str(radio::status_name(link_.last_error));
    println(t.c_str());
  }
  if (!r.for_us) return;
  wd_.feed(now);
  cmd_ = r.cmd;
  last_seq_ = r.seq;
  ++rx_count_;
  stop_flag_ = (r.flags & radio::kFlagStop) != 0;
  if (cmd_.trigger == KickTrigger::Off) kick_consumed_ = false;
  if (p_.log_commands) {
    TextBuf<128> t;
    t.str("cmd t=").u32(now).str(" seq=").u32(r.seq).str(" vx=").fixed(cmd_.vel.vx, 3)
        .str(" vy=").fixed(cmd_.vel.vy, 3).str(" w=").fixed(cmd_.vel.w, 3)
        .str(" kick=").fixed(cmd_.kick_speed, 2).str(cmd_.kick_mode == KickMode::Chip ? "/chip" : "/flat")
        .str(" trig=").str(trigger_name(cmd_.trigger)).str(" charge=").u32(cmd_.charge)
        .str(" drib=").fixed(cmd_.dribbler, 2).str(" flags=").u32(r.flags);
    println(t.c_str());
  }
  if (r.flags & radio::kFlagFeedback) send_feedback();
}

void Robot::stop_motion() {
  ramp_.reset();
  for (auto& pid : pid_) pid.reset();
  wheel_sp_ = WheelArray{};
  duty_ = WheelArray{};
  hal_.set_motors(duty_, false);
  hal_.set_dribbler(0.0f);
  motors_on_ = false;
}

void Robot::control_step(std::uint32_t now) {
  // The scheduler runs us every millisecond; use the real step if one was late.
  std::uint32_t step_ms = now - last_control_ms_;
  if (step_ms == 0 || step_ms > 5) step_ms = 1;
  last_control_ms_ = now;
  const float dt = 0.001f * static_cast<float>(step_ms);

  const bool cutoff = battery_.cutoff();
  const bool fresh = wd_.fresh(now) && !stop_flag_;
  if (fresh_ && !fresh) {
    ++wd_stops_;
    TextBuf<80> t;
    if (stop_flag_) t.str("stop flag t=").u32(now).str(", motors off");
    else t.str("watchdog: stop t=").u32(now).str(" last=").u32(wd_.last_ms())
             .str(" age=").u32(wd_.age_ms(now)).str(" ms, motors off, kicker disarmed");
    println(t.c_str());
  }
  fresh_ = fresh;

  ball_.update(hal_.ir_barrier_raw());

  // Wheel speeds from the encoder deltas; int16 difference handles the wrap.
  std::uint16_t enc[kWheels];
  hal_.read_encoders(enc);
  for (int i = 0; i < kWheels; ++i) {
    const auto delta = static_cast<std::int16_t>(static_cast<std::uint16_t>(enc[i] - enc_prev_[i]));
    wheel_meas_[i] = enc_primed_ ? static_cast<float>(delta) * (kTwoPi / p_.encoder_ticks_per_rev) / dt : 0.0f;
    enc_prev_[i] = enc[i];
  }
  enc_primed_ = true;

  if (fresh && !cutoff) {
    const BodyVel body = ramp_.step(cmd_.vel, dt);
    wheel_sp_ = kin_.to_wheels(body);
    for (int i = 0; i < kWheels; ++i) {
      float sp = wheel_sp_[i];
      if (sp > p_.max_wheel_speed) sp = p_.max_wheel_speed;
      if (sp < -p_.max_wheel_speed) sp = -p_.max_wheel_speed;
      wheel_sp_[i] = sp;
      duty_[i] = pid_[i].step(sp, wheel_meas_[i], dt);
    }
    hal_.set_motors(duty_, true);
    hal_.set_dribbler(cmd_.dribbler);
    motors_on_ = true;
  } else if (motors_on_) {
    stop_motion();
  }

  // Kicker: triggers only while commands are fresh (disarmed otherwise);
  // charging may continue for charge_hold_ms after the last frame.
  const float cap_v = hal_.capacitor_volts();
  KickerInput kin;
  kin.cap_v = cap_v;
  kin.charge = !cutoff && (console_charge_ || (cmd_.charge && wd_.age_ms(now) < p_.charge_hold_ms));
  kin.ball = ball_.state();
  kin.shutdown = cutoff;
  if (test_kick_) {
    kin.trigger = KickTrigger::Now;
    kin.mode = test_kick_mode_;
    kin.speed = test_kick_speed_;
    kin.force = true;
  } else if (fresh && !kick_consumed_) {
    kin.trigger = cmd_.trigger;
    kin.mode = cmd_.kick_mode;
    kin.speed = cmd_.kick_speed;
    kin.force = cmd_.force;
  }
  const KickerState before = kicker_.state();
  const KickerOutput out = kicker_.step(kin, now);
  hal_.set_charger(out.charger_on);
  hal_.set_discharge(out.discharge_on);
  if (out.pulse_us) {
    hal_.fire(out.pulse_mode, out.pulse_us);
    // One kick per request: the host re-arms by sending trigger off.
    kick_consumed_ = true;
    test_kick_ = false;
    TextBuf<64> t;
    t.str("kick t=").u32(now).str(out.pulse_mode == KickMode::Chip ? " chip " : " flat ")
        .u32(out.pulse_us).str(" us at ").fixed(cap_v, 0).str(" V");
    println(t.c_str());
  }
  if (kicker_.state() != before && p_.log_commands) {
    TextBuf<48> t;
    t.str("kicker t=").u32(now).str(" ").str(to_string(before)).str(" -> ").str(to_string(kicker_.state()));
    println(t.c_str());
  }
  cap_v_ = cap_v;
}

void Robot::supervise_step(std::uint32_t now) {
  const bool was_cut = battery_.cutoff();
  battery_.update(hal_.battery_volts(), now, 0.01f);
  if (battery_.cutoff() && !was_cut) {
    TextBuf<48> t;
    t.str("battery cut-off at ").fixed(battery_.voltage(), 2).str(" V");
    println(t.c_str());
  }
  StatusInput si;
  si.robot_id = mode_.robot_id;
  si.channel_index = mode_.channel_index;
  si.link = wd_.fresh(now);
  si.ball = ball_.state();
  si.kicker = kicker_.state();
  si.battery_warn = battery_.warning();
  si.battery_cutoff = battery_.cutoff();
  hal_.set_leds(status_.update(si, now));
  hal_.beep(status_.beeper().tone(now));
}

void Robot::screen_step(std::uint32_t) { hal_.show_text(status_.screen()); }

std::uint16_t Robot::error_flags(std::uint32_t now) const {
  std::uint16_t e = 0;
  if (kicker_.error()) e |= radio::kErrKicker;
  if (battery_.cutoff() || battery_.warning()) e |= radio::kErrBattery;
  if (!wd_.fresh(now)) e |= radio::kErrWatchdog;
  return e;
}

void Robot::send_feedback() {
  radio::Feedback fb;
  fb.id = mode_.robot_id;
  fb.yellow = mode_.yellow;
  fb.ball_in_barrier = ball_.state();
  fb.kicker_ready = kicker_.ready();
  fb.last_seq = last_seq_;
  fb.battery = radio::battery_to_air(battery_.voltage());
  fb.capacitor = radio::capacitor_to_air(cap_v_);
  fb.errors = error_flags(hal_.millis());
  for (int i = 0; i < kWheels; ++i) fb.wheel[i] = radio::wheel_speed_to_air(wheel_meas_[i]);
  fb.rx_count = rx_count_;
  std::uint8_t out[radio::kFeedbackFrameSize];
  if (radio::encode_feedback(fb, out) == sizeof out) {
    hal_.radio_send(out, sizeof out);
    ++feedback_sent_;
  }
}

void Robot::print(const char* s) {
  std::size_t n = 0;
  while (s[n]) ++n;
  hal_.console_write(s, n);
}

void Robot::println(const char* s) {
  print(s);
  hal_.console_write("\r\n", 2);
}

}  // namespace fw
