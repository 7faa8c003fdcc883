// A Hal for host tests: time is set by the test, outputs are recorded, the
// wheels are a MotorModel, and the radio/console are byte queues.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "core/motor_model.hpp"
#include "hal/hal.hpp"

namespace fwtest {

class FakeHal final : public fw::Hal {
 public:
  std::uint32_t now = 0;
  std::uint32_t cycle_count = 0;
  fw::WheelArray motor_duty{};
  bool motors_enabled = false;
  float dribbler = 0.0f;
  bool charger = false, discharge = false;
  std::vector<std::pair<fw::KickMode, std::uint16_t>> pulses;
  float battery = 15.5f;
  float cap = 0.0f;
  bool ir = false;
  std::uint8_t switch_bits = 0x03;  // robot id 3, channel 0, blue
  std::uint8_t leds = 0;
  std::string screen;
  std::vector<std::uint16_t> tones;
  std::uint8_t rf_channel = 255;
  std::deque<std::vector<std::uint8_t>> radio_in;
  std::vector<std::vector<std::uint8_t>> radio_out;
  std::deque<char> console_in;
  std::string console_out;
  int exit_code = -1;
  std::uint32_t watchdog_kicks = 0;
  fw::MotorModel plant;
  bool simulate_charger = false;  // cap rises while the charger is on
  float charge_rate_v_per_ms = 0.5f;

  std::uint32_t millis() override { return now; }
  std::uint32_t cycles() override { return cycle_count += 7; }
  void set_motors(const fw::WheelArray& duty, bool enable) override {
    motor_duty = duty;
    motors_enabled = enable;
  }
  void read_encoders(std::uint16_t out[fw::kWheels]) override { plant.encoders(out); }
  void set_dribbler(float d) override { dribbler = d; }
  void set_charger(bool on) override {
    charger = on;
    if (simulate_charger && on) cap += charge_rate_v_per_ms;
  }
  void set_discharge(bool on) override {
    discharge = on;
    if (simulate_charger && on) cap *= 0.9f;
  }
  void fire(fw::KickMode m, std::uint16_t us) override {
    pulses.emplace_back(m, us);
    if (simulate_charger) cap *= 0.3f;
  }
  float battery_volts() override { return battery; }
  float capacitor_volts() override { return cap; }
  bool ir_barrier_raw() override { return ir; }
  std::uint8_t mode_switch() override { return switch_bits; }
  void set_leds(std::uint8_t m) override { leds = m; }
  void show_text(const char* t) override { screen = t; }
  void beep(std::uint16_t hz) override {
    if (tones.empty() || tones.back() != hz) tones.push_back(hz);
  }
  std::size_t radio_receive(std::uint8_t* buf, std::size_t cap_) override {
    if (radio_in.empty()) return 0;
    auto f = radio_in.front();
    radio_in.pop_front();
    if (f.size() > cap_) return 0;
    for (std::size_t i = 0; i < f.size(); ++i) buf[i] = f[i];
    return f.size();
  }
  void radio_send(const std::uint8_t* d, std::size_t n) override { radio_out.emplace_back(d, d + n); }
  void radio_set_channel(std::uint8_t ch) override { rf_channel = ch; }
  int console_getc() override {
    if (console_in.empty()) return -1;
    const char c = console_in.front();
    console_in.pop_front();
    return static_cast<unsigned char>(c);
  }
  void console_write(const char* s, std::size_t n) override { console_out.append(s, n); }
  void kick_watchdog() override { ++watchdog_kicks; }
  void exit(int code) override { exit_code = code; }

  void type(const std::string& line) {
    for (char c : line) console_in.push_back(c);
    console_in.push_back('\n');
  }
};

}  // namespace fwtest
