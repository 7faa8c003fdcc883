#include "hal/emu/hal_emu.hpp"

#include "hal/emu/semihosting.hpp"
#include "hal/regs.hpp"

#ifndef SSLKIT_EMU_MODE_SWITCH
#define SSLKIT_EMU_MODE_SWITCH 0x03  // robot id 3, channel 0, blue
#endif

namespace fw {

namespace {
constexpr std::uint32_t kSysTickLoad = 168000 - 1;  // 1 kHz at QEMU's 168 MHz CPU clock

void uart_init(std::uint32_t base) {
  // BRR is ignored by QEMU but set as on silicon (84 MHz APB2 / 42 MHz APB1, 115200 Bd).
  reg::at(base + reg::USART_BRR) = base == reg::USART1 ? 729u : 365u;
  reg::at(base + reg::USART_CR1) =
      reg::USART_CR1_UE | reg::USART_CR1_TE | reg::USART_CR1_RE | reg::USART_CR1_RXNEIE;
}

void uart_putc(std::uint32_t base, std::uint8_t c) {
  // QEMU's USART transmits at once; the bound only guards against a stuck model.
  for (int i = 0; i < 100000 && !(reg::at(base + reg::USART_SR) & reg::USART_SR_TXE); ++i) {
  }
  reg::at(base + reg::USART_DR) = c;
}
}  // namespace

void EmuHal::init() {
  // Clock enables as on silicon; QEMU ignores them (its RCC is unimplemented).
  reg::at(reg::RCC_AHB1ENR) |= 1u << 0;                // GPIOA
  reg::at(reg::RCC_APB2ENR) |= 1u << 4;                // USART1
  reg::at(reg::RCC_APB1ENR) |= 1u << 17;               // USART2
  reg::pin_mode(reg::GPIOA, 9, reg::PinMode::Alt, 7);  // USART1 TX/RX
  reg::pin_mode(reg::GPIOA, 10, reg::PinMode::Alt, 7);
  reg::pin_mode(reg::GPIOA, 2, reg::PinMode::Alt, 7);  // USART2 TX/RX
  reg::pin_mode(reg::GPIOA, 3, reg::PinMode::Alt, 7);
  uart_init(reg::USART1);
  uart_init(reg::USART2);
  reg::nvic_enable(reg::IRQ_USART1);
  reg::nvic_enable(reg::IRQ_USART2);
  reg::at(reg::SYST_RVR) = kSysTickLoad;
  reg::at(reg::SYST_CVR) = 0;
  reg::at(reg::SYST_CSR) = reg::SYST_ENABLE | reg::SYST_TICKINT | reg::SYST_CLKSOURCE;
}

std::uint32_t EmuHal::cycles() {
  // Emulated time in ns from the millisecond count and the SysTick down-counter.
  // With -icount shift=0 QEMU advances 1 ns per instruction, so differences
  // count executed instructions.
  std::uint32_t ms, val;
  do {
    ms = ms_;
    val = reg::at(reg::SYST_CVR);
  } while (ms != ms_);
  const std::uint32_t ticks = kSysTickLoad - val;  // 0..167999 since the last tick
  return ms * 1000000u + ticks * 125u / 21u;       // 1000/168 ns per tick
}

void EmuHal::on_systick() {
  ms_ = ms_ + 1;
  plant_.step(duty_, enable_, 0.001f);
  // Capacitor model: 0.25 V/ms while charging (180 V in 0.72 s), dump resistor
  // with a 50 ms time constant.
  float v = cap_v_;
  if (charger_) v += 0.25f;
  if (discharge_) v -= v * 0.02f;
  cap_v_ = v;
}

void EmuHal::on_usart(std::uint32_t base) {
  while (reg::at(base + reg::USART_SR) & reg::USART_SR_RXNE) {
    const auto b = static_cast<std::uint8_t>(reg::at(base + reg::USART_DR));
    if (base == reg::USART1) con_rx_.push(b);
    else radio_rx_.push(b);
  }
}

void EmuHal::set_motors(const WheelArray& duty, bool enable) {
  duty_ = duty;  // read by the SysTick plant step; a torn update lasts one tick
  enable_ = enable;
}

void EmuHal::read_encoders(std::uint16_t out[kWheels]) {
  __asm volatile("cpsid i" ::: "memory");
  plant_.encoders(out);
  __asm volatile("cpsie i" ::: "memory");
}

void EmuHal::fire(KickMode mode, std::uint16_t pulse_us) {
  (void)mode;
  // A solenoid pulse takes energy out of the capacitor: E ~ pulse length.
  float v = cap_v_;
  v *= 1.0f - static_cast<float>(pulse_us) * 0.0001f;
  cap_v_ = v < 0.0f ? 0.0f : v;
}

std::uint8_t EmuHal::mode_switch() { return SSLKIT_EMU_MODE_SWITCH; }

void EmuHal::show_text(const char* text) {
  // No display in QEMU: report changes on the console instead.
  int i = 0;
  bool same = true;
  for (; text[i] && i < 8; ++i) same = same && screen_[i] == text[i];
  same = same && screen_[i] == '\0';
  if (same) return;
  for (int k = 0; k < 9; ++k) screen_[k] = k < i ? text[k] : '\0';
  console_write("screen: ", 8);
  console_write(screen_, static_cast<std::size_t>(i));
  console_write("\r\n", 2);
}

std::size_t EmuHal::radio_receive(std::uint8_t* buf, std::size_t cap) {
  for (int n = 0; n < 256; ++n) {  // bounded work per call
    const int b = radio_rx_.pop();
    if (b < 0) return 0;
    if (deframer_.push(static_cast<std::uint8_t>(b)) == sslkit::radio::CobsReceiver::Event::Frame) {
      if (deframer_.size() > cap) continue;
      for (std::size_t i = 0; i < deframer_.size(); ++i) buf[i] = deframer_.data()[i];
      return deframer_.size();
    }
  }
  return 0;
}

void EmuHal::radio_send(const std::uint8_t* data, std::size_t len) {
  std::uint8_t out[sslkit::radio::kSerialFrameMax + 8];
  const std::size_t n = sslkit::radio::serial_frame(data, len, out, sizeof out);
  for (std::size_t i = 0; i < n; ++i) uart_putc(reg::USART2, out[i]);
}

void EmuHal::console_write(const char* s, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) uart_putc(reg::USART1, static_cast<std::uint8_t>(s[i]));
}

void EmuHal::exit(int code) { semihost::exit(code); }

}  // namespace fw
