// The robot application: wires the core modules to a Hal and runs them from
// a cooperative scheduler (1 kHz control, 100 Hz supervision, 10 Hz screen).
//
// Safety rules, in order:
//  1. No valid command for this robot for cmd_timeout_ms (100 ms): motors off,
//     PID and ramp reset, kick trigger cleared (kicker disarmed).
//  2. A command with the stop flag: same, at once.
//  3. Battery cut-off: motors off, charger off, capacitor discharged, latched.
#pragma once

#include <cstddef>
#include <cstdint>

#include "accel_limiter.hpp"
#include "battery.hpp"
#include "debounce.hpp"
#include "hal/hal.hpp"
#include "kicker.hpp"
#include "kinematics.hpp"
#include "mode_switch.hpp"
#include "pid.hpp"
#include "radio_link.hpp"
#include "scheduler.hpp"
#include "status.hpp"
#include "watchdog.hpp"

namespace fw {

struct RobotParams {
  KinematicsParams kin;
  AccelLimits accel;
  PidGains pid;
  KickerParams kicker;
  BatteryParams battery;
  std::uint32_t cmd_timeout_ms = 100;     // motors stop after this without a frame
  std::uint32_t charge_hold_ms = 1000;    // charging stops after this without a frame
  float encoder_ticks_per_rev = 4096.0f;  // quadrature ticks per wheel revolution
  float max_wheel_speed = 80.0f;          // rad/s, set-points are clamped to this
  bool log_commands = false;              // print every applied command on the console
};

class Robot {
 public:
  Robot(Hal& hal, const RobotParams& p = RobotParams{});
  // Reads the mode switch, tunes the radio, prints the banner ("fw ready").
  void init();
  // One pass of the main loop: radio, console, due tasks. Never blocks.
  void poll();

  // The modules, public for the console, the tests and the benchmark.
  void control_step(std::uint32_t now_ms);  // 1 kHz
  void supervise_step(std::uint32_t now_ms);  // 100 Hz
  void screen_step(std::uint32_t now_ms);   // 10 Hz
  void handle_frame(const std::uint8_t* data, std::size_t n, std::uint32_t now_ms);
  void handle_console_line(char* line);

  const ModeConfig& mode() const { return mode_; }
  bool motors_enabled() const { return motors_on_; }
  const WheelArray& wheel_setpoint() const { return wheel_sp_; }
  const WheelArray& wheel_speed() const { return wheel_meas_; }
  const WheelArray& duty() const { return duty_; }
  BodyVel odometry() const { return kin_.to_body(wheel_meas_); }
  const Command& command() const { return cmd_; }
  const CommandWatchdog& watchdog() const { return wd_; }
  const Kicker& kicker() const { return kicker_; }
  const BatteryMonitor& battery() const { return battery_; }
  const LinkStats& link() const { return link_; }
  bool ball() const { return ball_.state(); }
  std::uint32_t watchdog_stops() const { return wd_stops_; }
  std::uint32_t feedback_sent() const { return feedback_sent_; }
  const Status& status() const { return status_; }
  const Scheduler<3>& scheduler() const { return sched_; }
  std::uint16_t error_flags(std::uint32_t now_ms) const;

 private:
  void stop_motion();
  void send_feedback();
  void print(const char* s);
  void println(const char* s);
  void cmd_status();
  void cmd_cal(char** argv, int argc);
  void cmd_bench(std::int32_t n);

  Hal& hal_;
  RobotParams p_;
  ModeConfig mode_;
  Kinematics kin_;
  AccelLimiter ramp_;
  Pid pid_[kWheels];
  Kicker kicker_;
  BatteryMonitor battery_;
  Debounce ball_;
  Status status_;
  CommandWatchdog wd_;
  LinkStats link_;
  Scheduler<3> sched_;

  Command cmd_;
  bool fresh_ = false;       // watchdog state at the last control step
  bool motors_on_ = false;
  bool stop_flag_ = false;
  bool console_charge_ = false;
  std::uint8_t last_seq_ = 0;
  std::uint8_t rx_count_ = 0;
  std::uint32_t wd_stops_ = 0;
  std::uint32_t feedback_sent_ = 0;
  std::uint16_t enc_prev_[kWheels] = {};
  bool enc_primed_ = false;
  std::uint32_t last_control_ms_ = 0;
  WheelArray wheel_sp_{};
  WheelArray wheel_meas_{};
  WheelArray duty_{};
  KickMode test_kick_mode_ = KickMode::Flat;
  float test_kick_speed_ = 0.0f;
  bool test_kick_ = false;
  bool kick_consumed_ = false;  // set by a kick, cleared by trigger off
  float cap_v_ = 0.0f;

  char line_[72] = {};
  std::size_t line_len_ = 0;
};

}  // namespace fw
