// Text console of the robot (debug USART and Bluetooth): status and
// calibration commands. Integers only on input (milli-units), so no float
// parsing code is linked.
#include "robot.hpp"
#include "text.hpp"

namespace fw {

namespace {
const char kHelp[] =
    "commands: help | status | log on|off | charge on|off | kick clear\r\n"
    "  cal show | cal flat|chip I SPEED_MM_S PULSE_US   (kick table point I=0..3)\r\n"
    "  fire flat|chip SPEED_MM_S   (test kick, forced, needs a charged capacitor)\r\n"
    "  pid KP KI KD   (milli-units: duty per rad/s, per rad, per rad/s^2)\r\n"
    "  bench N   (time N control steps) | quit [CODE] (emulation only)";

void wheels(Text& t, const WheelArray& w) {
  for (int i = 0; i < kWheels; ++i) t.str(i ? " " : "").fixed(w[i], 2);
}
}  // namespace

void Robot::handle_console_line(char* line) {
  char* argv[6];
  int argc = 0;
  for (char* p = line; *p && argc < 6;) {
    while (*p == ' ') *p++ = '\0';
    if (!*p) break;
    argv[argc++] = p;
    while (*p && *p != ' ') ++p;
  }
  if (argc == 0) return;
  const char* c = argv[0];
  std::int32_t a = 0;
  if (str_eq(c, "help")) {
    println(kHelp);
  } else if (str_eq(c, "status")) {
    cmd_status();
  } else if (str_eq(c, "log") && argc == 2) {
    p_.log_commands = str_eq(argv[1], "on");
    println(p_.log_commands ? "log on" : "log off");
  } else if (str_eq(c, "charge") && argc == 2) {
    console_charge_ = str_eq(argv[1], "on");
    println(console_charge_ ? "charge on" : "charge off");
  } else if (str_eq(c, "kick") && argc == 2 && str_eq(argv[1], "clear")) {
    println(kicker_.clear_error(cap_v_) ? "kicker error cleared" : "error: kicker not in error or not discharged");
  } else if (str_eq(c, "cal")) {
    cmd_cal(argv, argc);
  } else if (str_eq(c, "fire") && argc == 3 && parse_int(argv[2], &a) && a > 0 &&
             (str_eq(argv[1], "flat") || str_eq(argv[1], "chip"))) {
    if (!kicker_.ready()) {
      println("error: kicker not ready (charge on, wait for ready)");
    } else {
      test_kick_mode_ = str_eq(argv[1], "chip") ? KickMode::Chip : KickMode::Flat;
      test_kick_speed_ = static_cast<float>(a) * 0.001f;
      test_kick_ = true;
      println("fire requested");
    }
  } else if (str_eq(c, "pid") && argc == 4) {
    std::int32_t kp = 0, ki = 0, kd = 0;
    if (!parse_int(argv[1], &kp) || !parse_int(argv[2], &ki) || !parse_int(argv[3], &kd) ||
        kp < 0 || ki < 0 || kd < 0) {
      println("error: pid KP KI KD expects three non-negative integers (milli-units)");
      return;
    }
    for (auto& pid : pid_) {
      pid.gains().kp = static_cast<float>(kp) * 0.001f;
      pid.gains().ki = static_cast<float>(ki) * 0.001f;
      pid.gains().kd = static_cast<float>(kd) * 0.001f;
      pid.reset();
    }
    println("pid set");
  } else if (str_eq(c, "bench") && argc == 2 && parse_int(argv[1], &a) && a > 0 && a <= 100000) {
    cmd_bench(a);
  } else if (str_eq(c, "quit")) {
    std::int32_t code = 0;
    if (argc == 2 && !parse_int(argv[1], &code)) code = 1;
    println("bye");
    hal_.exit(static_cast<int>(code));
  } else {
    TextBuf<64> t;
    t.str("error: unknown command '").str(c).str("' (try help)");
    println(t.c_str());
  }
}

void Robot::cmd_status() {
  const std::uint32_t now = hal_.millis();
  TextBuf<200> t;
  t.str("status t=").u32(now).str(" id=").u32(mode_.robot_id).str(" ch=").u32(mode_.channel_index)
      .str(" link=").str(wd_.fresh(now) ? "ok" : "lost").str(" rx=").u32(link_.for_us)
      .str(" bad=").u32(link_.bad).str(" fb=").u32(feedback_sent_).str(" wdstops=").u32(wd_stops_)
      .str(" bat=").fixed(battery_.voltage(), 2).str("V").str(battery_.cutoff() ? " CUTOFF" : "")
      .str(" cap=").fixed(cap_v_, 0).str("V kicker=").str(to_string(kicker_.state()))
      .str(" kicks=").u32(kicker_.kicks()).str(" ball=").u32(ball_.state())
      .str(" err=0x").hex8(static_cast<std::uint8_t>(error_flags(now) >> 8))
      .hex8(static_cast<std::uint8_t>(error_flags(now)));
  println(t.c_str());
  t.clear();
  t.str("wheels sp=");
  wheels(t, wheel_sp_);
  t.str(" meas=");
  wheels(t, wheel_meas_);
  t.str(" duty=");
  wheels(t, duty_);
  t.str(motors_on_ ? " motors=on" : " motors=off");
  println(t.c_str());
  const BodyVel odo = odometry();
  t.clear();
  t.str("odometry vx=").fixed(odo.vx, 3).str(" vy=").fixed(odo.vy, 3).str(" w=").fixed(odo.w, 3)
      .str(" overruns=").u32(sched_.overruns(0));
  println(t.c_str());
}

void Robot::cmd_cal(char** argv, int argc) {
  if (argc == 2 && str_eq(argv[1], "show")) {
    for (int m = 0; m < 2; ++m) {
      const KickTable& tab = m ? kicker_.params().chip : kicker_.params().flat;
      TextBuf<96> t;
      t.str(m ? "chip" : "flat");
      for (int i = 0; i < KickTable::kPoints; ++i)
        t.str(" ").u32(static_cast<std::uint32_t>(tab.speed[i] * 1000.0f + 0.5f)).str("mm/s=")
            .u32(tab.pulse_us[i]).str("us");
      println(t.c_str());
    }
    return;
  }
  std::int32_t i = 0, speed = 0, pulse = 0;
  if (argc != 5 || !(str_eq(argv[1], "flat") || str_eq(argv[1], "chip")) ||
      !parse_int(argv[2], &i) || !parse_int(argv[3], &speed) || !parse_int(argv[4], &pulse)) {
    println("error: cal show | cal flat|chip I SPEED_MM_S PULSE_US");
    return;
  }
  KickTable& tab = str_eq(argv[1], "chip") ? kicker_.params().chip : kicker_.params().flat;
  const float v = static_cast<float>(speed) * 0.001f;
  if (i < 0 || i >= KickTable::kPoints || speed <= 0 || pulse <= 0 ||
      pulse > kicker_.params().max_pulse_us) {
    println("error: need 0 <= I <= 3, SPEED_MM_S > 0, 0 < PULSE_US <= max pulse");
    return;
  }
  // Keep the table strictly increasing in speed and non-decreasing in pulse.
  if ((i > 0 && (v <= tab.speed[i - 1] || pulse < tab.pulse_us[i - 1])) ||
      (i + 1 < KickTable::kPoints && (v >= tab.speed[i + 1] || pulse > tab.pulse_us[i + 1]))) {
    println("error: point must keep the table increasing (see cal show)");
    return;
  }
  tab.speed[i] = v;
  tab.pulse_us[i] = static_cast<std::uint16_t>(pulse);
  println("cal set");
}

void Robot::cmd_bench(std::int32_t n) {
  // Times the real 1 kHz step with the current state (motors as commanded).
  const std::uint32_t now = hal_.millis();
  std::uint32_t worst = 0;
  const std::uint32_t start = hal_.cycles();
  for (std::int32_t k = 0; k < n; ++k) {
    const std::uint32_t t0 = hal_.cycles();
    control_step(now);
    const std::uint32_t d = hal_.cycles() - t0;
    if (d > worst) worst = d;
  }
  const std::uint32_t total = hal_.cycles() - start;
  TextBuf<120> t;
  t.str("bench n=").u32(static_cast<std::uint32_t>(n)).str(" total=").u32(total).str(" ")
      .str(hal_.cycle_unit()).str(" mean=").u32(total / static_cast<std::uint32_t>(n))
      .str(" worst=").u32(worst).str(" motors=").str(motors_on_ ? "on" : "off");
  println(t.c_str());
}

}  // namespace fw
