// The seam between the portable core and a board. The core (Robot) only talks
// to this interface; stm32f407/ drives the real registers, emu/ runs on QEMU's
// netduinoplus2, and the host tests use a fake. All calls are non-blocking.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/types.hpp"

namespace fw {

class Hal {
 public:

  // Time since reset in milliseconds (SysTick), and a free-running counter for
  // measuring code: CPU cycles (DWT CYCCNT) on silicon; under QEMU emulated
  // nanoseconds, which equal executed instructions with -icount shift=0.
  virtual std::uint32_t millis() = 0;
  virtual std::uint32_t cycles() = 0;
  virtual const char* cycle_unit() const { return "cycles"; }

  // Motors: duty in [-1, 1] (sign = direction); 0 with enable=false coasts.
  virtual void set_motors(const WheelArray& duty, bool enable) = 0;
  // Raw quadrature counters, 16 bits used (the core handles the wrap).
  virtual void read_encoders(std::uint16_t out[kWheels]) = 0;
  virtual void set_dribbler(float duty) = 0;

  // Kicker: booster enable, discharge resistor, one solenoid pulse (timed by
  // hardware, so the 1 kHz loop needs no microsecond waits).
  virtual void set_charger(bool on) = 0;
  virtual void set_discharge(bool on) = 0;
  virtual void fire(KickMode mode, std::uint16_t pulse_us) = 0;

  // Analogue inputs in volts after the board's dividers.
  virtual float battery_volts() = 0;
  virtual float capacitor_volts() = 0;
  virtual bool ir_barrier_raw() = 0;  // true = beam interrupted
  virtual std::uint8_t mode_switch() = 0;

  // Indicators.
  virtual void set_leds(std::uint8_t mask) = 0;  // kLed*Bit, core/status.hpp
  virtual void show_text(const char* text) = 0;  // LED screen, up to 8 chars
  virtual void beep(std::uint16_t freq_hz) = 0;  // 0 = silent

  // Radio: one received frame payload per call (0 = none), the link layer
  // (nRF24 payload or COBS over USART) already stripped.
  virtual std::size_t radio_receive(std::uint8_t* buf, std::size_t cap) = 0;
  virtual void radio_send(const std::uint8_t* data, std::size_t len) = 0;
  virtual void radio_set_channel(std::uint8_t rf_channel) = 0;

  // Text console (debug USART and Bluetooth): bytes in, text out.
  virtual int console_getc() = 0;  // -1 = nothing
  virtual void console_write(const char* s, std::size_t n) = 0;

  // Kicks the hardware watchdog (IWDG on silicon; nothing under QEMU).
  virtual void kick_watchdog() = 0;
  // Ends an emulation run with a code (semihosting); no-op on silicon.
  virtual void exit(int code) { (void)code; }

 protected:
  // Not virtual: HALs are never deleted through a Hal* (no heap), and a
  // virtual destructor would link operator delete and malloc into the image.
  ~Hal() = default;
};

}  // namespace fw
