// HAL for the real controller board (STM32F407VET6), registers written by
// hand from RM0090. Pin map: board.hpp. Interrupt-driven USART rings, SysTick
// time base, DWT cycle counter, IWDG; everything else is polled and bounded.
#pragma once

#include "hal/hal.hpp"
#include "hal/ring.hpp"
#include "hal/stm32f407/nrf24.hpp"

namespace fw {

class Stm32Hal final : public Hal {
 public:
  // Brings up clocks and peripherals; returns false if the HSE/PLL did not
  // start (the board then runs from the 16 MHz HSI, reported on the console).
  bool init();
  std::uint32_t millis() override { return ms_; }
  std::uint32_t cycles() override;
  void set_motors(const WheelArray& duty, bool enable) override;
  void read_encoders(std::uint16_t out[kWheels]) override;
  void set_dribbler(float duty) override;
  void set_charger(bool on) override;
  void set_discharge(bool on) override;
  void fire(KickMode mode, std::uint16_t pulse_us) override;
  float battery_volts() override;
  float capacitor_volts() override;
  bool ir_barrier_raw() override;
  std::uint8_t mode_switch() override;
  void set_leds(std::uint8_t mask) override;
  void show_text(const char* text) override;
  void beep(std::uint16_t freq_hz) override;
  std::size_t radio_receive(std::uint8_t* buf, std::size_t cap) override;
  void radio_send(const std::uint8_t* data, std::size_t len) override;
  void radio_set_channel(std::uint8_t rf_channel) override;
  int console_getc() override;
  void console_write(const char* s, std::size_t n) override;
  void kick_watchdog() override;

  bool clock_ok() const { return clock_ok_; }
  bool radio_ok() const { return radio_.present(); }
  void on_systick() { ms_ = ms_ + 1; }
  void on_usart(std::uint32_t base);

 private:
  bool clock_init();
  std::uint16_t adc_read(unsigned channel);
  void screen_write(std::uint8_t reg, std::uint8_t value);

  volatile std::uint32_t ms_ = 0;
  bool clock_ok_ = false;
  std::uint32_t pwm_period_ = 0;
  std::uint16_t beep_hz_ = 0;
  std::uint16_t cap_raw_ = 0;
  Ring<128> con_rx_;       // USART1 and USART3 both feed the console
  Ring<512> usart1_tx_;
  Ring<512> usart3_tx_;
  Nrf24 radio_;
  char screen_[9] = {};
};

}  // namespace fw
