// HAL for QEMU 7.2 netduinoplus2 (STM32F405): what QEMU models and nothing
// else. USART1 = debug console/log, USART2 = radio link (the same COBS-framed
// packets ssl-radio's serial transport writes), SysTick = time. No RCC ready
// polling (QEMU's RCC reads 0), no CCM, no GPIO inputs. Motors, encoders and
// the kicker capacitor are simulated (core/motor_model.hpp) so the control
// loop runs against a plant; semihosting ends the run with an exit code.
#pragma once

#include "core/motor_model.hpp"
#include "hal/hal.hpp"
#include "hal/ring.hpp"
#include "radio/codec.hpp"

namespace fw {

class EmuHal final : public Hal {
 public:
  void init();
  std::uint32_t millis() override { return ms_; }
  std::uint32_t cycles() override;
  const char* cycle_unit() const override { return "emu-ns"; }
  void set_motors(const WheelArray& duty, bool enable) override;
  void read_encoders(std::uint16_t out[kWheels]) override;
  void set_dribbler(float) override {}
  void set_charger(bool on) override { charger_ = on; }
  void set_discharge(bool on) override { discharge_ = on; }
  void fire(KickMode mode, std::uint16_t pulse_us) override;
  float battery_volts() override { return 15.8f; }
  float capacitor_volts() override { return cap_v_; }
  bool ir_barrier_raw() override { return false; }  // QEMU cannot inject GPIO inputs
  std::uint8_t mode_switch() override;
  void set_leds(std::uint8_t mask) override { leds_ = mask; }
  void show_text(const char* text) override;
  void beep(std::uint16_t) override {}
  std::size_t radio_receive(std::uint8_t* buf, std::size_t cap) override;
  void radio_send(const std::uint8_t* data, std::size_t len) override;
  void radio_set_channel(std::uint8_t) override {}
  int console_getc() override { return con_rx_.pop(); }
  void console_write(const char* s, std::size_t n) override;
  void kick_watchdog() override {}
  void exit(int code) override;

  // Called from the interrupt handlers.
  void on_systick();
  void on_usart(std::uint32_t base);

 private:
  volatile std::uint32_t ms_ = 0;
  Ring<256> con_rx_;
  Ring<512> radio_rx_;
  sslkit::radio::CobsReceiver deframer_;
  MotorModel plant_;
  WheelArray duty_{};
  volatile bool enable_ = false;
  volatile bool charger_ = false, discharge_ = false;
  volatile float cap_v_ = 0.0f;
  std::uint8_t leds_ = 0;
  char screen_[9] = {};
};

}  // namespace fw
