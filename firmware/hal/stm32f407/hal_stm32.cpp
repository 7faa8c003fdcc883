#include "hal/stm32f407/hal_stm32.hpp"

#include "hal/stm32f407/board.hpp"

namespace fw {

namespace {
using namespace fw::reg;
using board::Pin;

void out_pin(const Pin& p, bool level = false) {
  pin_write(p.port, p.pin, level);
  pin_mode(p.port, p.pin, PinMode::Output);
}
void af_pin(const Pin& p, unsigned af) { pin_mode(p.port, p.pin, PinMode::Alt, af); }

// Bounded wait: true when (reg & mask) == want within `spins` reads.
bool wait_bits(std::uint32_t addr, std::uint32_t mask, std::uint32_t want, std::uint32_t spins) {
  for (std::uint32_t i = 0; i < spins; ++i)
    if ((at(addr) & mask) == want) return true;
  return false;
}

void uart_init(std::uint32_t base, std::uint32_t pclk) {
  at(base + USART_BRR) = (pclk + 57600) / 115200;  // oversampling 16: BRR = fck / baud
  at(base + USART_CR1) = USART_CR1_UE | USART_CR1_TE | USART_CR1_RE | USART_CR1_RXNEIE;
}

// 7-segment patterns (segments dp-a-b-c-d-e-f-g as MAX7219 no-decode bits 7..0).
std::uint8_t seg7(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  static const std::uint8_t digits[10] = {0x7E, 0x30, 0x6D, 0x79, 0x33, 0x5B, 0x5F, 0x70, 0x7F, 0x7B};
  if (c >= '0' && c <= '9') return digits[c - '0'];
  switch (c) {
    case 'A': return 0x77; case 'B': return 0x1F; case 'C': return 0x4E; case 'D': return 0x3D;
    case 'E': return 0x4F; case 'F': return 0x47; case 'H': return 0x37; case 'K': return 0x37;
    case 'L': return 0x0E; case 'O': return 0x7E; case 'R': return 0x05; case 'T': return 0x0F;
    case 'U': return 0x3E; case '-': return 0x01; default: return 0x00;
  }
}
}  // namespace

bool Stm32Hal::clock_init() {
  // HSE 8 MHz -> PLL: /M=8 -> 1 MHz, *N=336, /P=2 -> 168 MHz, /Q=7 -> 48 MHz (RM0090 6.3.2).
  at(RCC_APB1ENR) |= 1u << 28;  // PWR
  at(PWR_CR) |= PWR_CR_VOS;     // voltage scale 1, needed above 144 MHz
  at(RCC_CR) |= RCC_CR_HSEON;
  if (!wait_bits(RCC_CR, RCC_CR_HSERDY, RCC_CR_HSERDY, 500000)) {
    at(RCC_CR) &= ~RCC_CR_HSEON;
    return false;  // stay on HSI 16 MHz; peripherals then run slower
  }
  at(RCC_PLLCFGR) = 8u | (336u << 6) | (0u << 16) | (1u << 22) | (7u << 24);  // P=2 is 00, SRC=HSE
  at(RCC_CR) |= RCC_CR_PLLON;
  if (!wait_bits(RCC_CR, RCC_CR_PLLRDY, RCC_CR_PLLRDY, 500000)) return false;
  // Flash: 5 wait states at 168 MHz / 3.3 V, prefetch + instruction and data caches.
  at(FLASH_ACR) = 5u | (1u << 8) | (1u << 9) | (1u << 10);
  // AHB /1, APB1 /4 (42 MHz), APB2 /2 (84 MHz), then switch SYSCLK to the PLL.
  at(RCC_CFGR) = (at(RCC_CFGR) & ~0xFCF3u) | (5u << 10) | (4u << 13) | 2u;
  return wait_bits(RCC_CFGR, 3u << 2, 2u << 2, 500000);
}

bool Stm32Hal::init() {
  clock_ok_ = clock_init();
  const std::uint32_t sysclk = clock_ok_ ? board::kSysClk : 16000000u;
  const std::uint32_t apb1 = clock_ok_ ? board::kApb1 : 16000000u;
  const std::uint32_t apb2 = clock_ok_ ? board::kApb2 : 16000000u;

  at(RCC_AHB1ENR) |= 0x1Fu;                                         // GPIOA..E
  at(RCC_APB1ENR) |= (0xFu << 0) | (1u << 6) | (1u << 14) | (1u << 18);  // TIM2-5, TIM12, SPI2, USART3
  at(RCC_APB2ENR) |= (1u << 0) | (1u << 1) | (1u << 4) | (1u << 8) | (1u << 9) | (1u << 16);  // TIM1, TIM8, USART1, ADC1/2, TIM9

  // SysTick 1 kHz from the CPU clock; DWT cycle counter for `bench`.
  at(SYST_RVR) = sysclk / 1000 - 1;
  at(SYST_CVR) = 0;
  at(SYST_CSR) = SYST_ENABLE | SYST_TICKINT | SYST_CLKSOURCE;
  at(DEMCR) |= DEMCR_TRCENA;
  at(DWT_CYCCNT) = 0;
  at(DWT_CTRL) |= 1u;

  // Consoles.
  af_pin({GPIOA, 9}, 7);
  af_pin({GPIOA, 10}, 7);
  af_pin({GPIOB, 10}, 7);
  af_pin({GPIOB, 11}, 7);
  uart_init(USART1, apb2);
  uart_init(USART3, apb1);
  nvic_enable(IRQ_USART1);
  nvic_enable(IRQ_USART3);

  // Motors: TIM1 PWM 20 kHz (timer clock 2 * APB2), outputs off until enabled.
  out_pin(board::kMotorEnable);
  for (const Pin& p : board::kMotorDir) out_pin(p);
  for (const Pin& p : board::kMotorPwm) af_pin(p, 1);
  pwm_period_ = 2 * apb2 / 20000;
  at(TIM1 + TIM_CR1) = 0;
  at(TIM1 + TIM_PSC) = 0;
  at(TIM1 + TIM_ARR) = pwm_period_ - 1;
  at(TIM1 + TIM_CCMR1) = (OC_PWM1 | OC_PE) | ((OC_PWM1 | OC_PE) << 8);
  at(TIM1 + TIM_CCMR2) = (OC_PWM1 | OC_PE) | ((OC_PWM1 | OC_PE) << 8);
  at(TIM1 + TIM_CCER) = (1u << 0) | (1u << 4) | (1u << 8) | (1u << 12);
  at(TIM1 + TIM_BDTR) = TIM_BDTR_MOE;
  at(TIM1 + TIM_CNT) = 0;
  at(TIM1 + TIM_EGR) = TIM_EGR_UG;
  at(TIM1 + TIM_CR1) = TIM_CR1_ARPE | TIM_CR1_CEN;

  // Encoders: TI1/TI2 inputs, encoder mode 3 (count both edges of both channels).
  af_pin({GPIOA, 15}, 1);
  af_pin({GPIOB, 3}, 1);
  af_pin({GPIOB, 4}, 2);
  af_pin({GPIOB, 5}, 2);
  af_pin({GPIOD, 12}, 2);
  af_pin({GPIOD, 13}, 2);
  af_pin({GPIOA, 0}, 2);
  af_pin({GPIOA, 1}, 2);
  for (std::uint32_t t : board::kEncoderTimer) {
    at(t + TIM_CR1) = 0;
    at(t + TIM_SMCR) = 3u;                       // SMS = 011
    at(t + TIM_CCMR1) = 1u | (1u << 8) | (3u << 4) | (3u << 12);  // CC1S = CC2S = 01, filter 3
    at(t + TIM_CCER) = 0;
    at(t + TIM_ARR) = 0xFFFFFFFFu;               // 16-bit timers keep the low half
    at(t + TIM_CNT) = 0;
    at(t + TIM_CR1) = TIM_CR1_CEN;
  }

  // Dribbler: TIM8 CH1 PWM 20 kHz.
  af_pin(board::kDribblerPwm, 3);
  at(TIM8 + TIM_PSC) = 0;
  at(TIM8 + TIM_ARR) = pwm_period_ - 1;
  at(TIM8 + TIM_CCMR1) = OC_PWM1 | OC_PE;
  at(TIM8 + TIM_CCER) = 1u;
  at(TIM8 + TIM_BDTR) = TIM_BDTR_MOE;
  at(TIM8 + TIM_CNT) = 0;
  at(TIM8 + TIM_EGR) = TIM_EGR_UG;
  at(TIM8 + TIM_CR1) = TIM_CR1_ARPE | TIM_CR1_CEN;

  // Kicker: charger and discharge off; TIM9 one-pulse at 1 MHz for the solenoids.
  out_pin(board::kChargerEnable);
  out_pin(board::kDischarge);
  af_pin(board::kKickFlat, 3);
  af_pin(board::kKickChip, 3);
  at(TIM9 + TIM_CR1) = 0;
  at(TIM9 + TIM_PSC) = 2 * apb2 / 1000000 - 1;
  at(TIM9 + TIM_CCMR1) = OC_PWM2 | (OC_PWM2 << 8);  // active once CNT >= CCR
  at(TIM9 + TIM_CCR1) = 1;
  at(TIM9 + TIM_CCR2) = 1;
  at(TIM9 + TIM_CCER) = 0;

  // ADC1 = capacitor (read every control step without waiting: each read takes
  // the finished conversion and starts the next), ADC2 = battery (100 Hz, short
  // bounded wait). 12 bit, 84-cycle sampling, ADC clock PCLK2/4 = 21 MHz.
  pin_mode(GPIOC, 0, PinMode::Analog);
  pin_mode(GPIOC, 1, PinMode::Analog);
  at(ADC_CCR) = 1u << 16;
  for (std::uint32_t adc : {ADC1, ADC2}) {
    at(adc + ADC_SMPR1) = (4u << 0) | (4u << 3);  // channels 10, 11
    at(adc + ADC_SQR1) = 0;                       // one conversion
    at(adc + ADC_CR2) = ADC_CR2_ADON;
  }
  at(ADC1 + ADC_SQR3) = board::kAdcCapacitor;
  at(ADC1 + ADC_CR2) |= ADC_CR2_SWSTART;

  // Inputs: IR barrier, mode switch (pull-ups, closed = low).
  pin_mode(board::kIrBarrier.port, board::kIrBarrier.pin, PinMode::Input);
  for (unsigned i = 0; i < 8; ++i) {
    pin_mode(board::kModeSwitchPort, board::kModeSwitchFirstPin + i, PinMode::Input);
    pin_pullup(board::kModeSwitchPort, board::kModeSwitchFirstPin + i);
  }
  for (const Pin& p : board::kLeds) out_pin(p);

  // Speaker: TIM12 CH1, 1 MHz tick; silent until beep().
  af_pin(board::kSpeaker, 9);
  at(TIM12 + TIM_PSC) = 2 * apb1 / 1000000 - 1;
  at(TIM12 + TIM_CCMR1) = OC_PWM1 | OC_PE;
  at(TIM12 + TIM_CCER) = 1u;
  at(TIM12 + TIM_CNT) = 0;

  // LED screen: SPI2 master 16-bit frames, APB1 / 8 = 5.25 MHz.
  af_pin({GPIOB, 13}, 5);
  af_pin({GPIOB, 15}, 5);
  out_pin(board::kScreenCs, true);
  at(SPI2 + SPI_CR1) = SPI_CR1_MSTR | (2u << 3) | SPI_CR1_SSM | SPI_CR1_SSI | SPI_CR1_DFF;
  at(SPI2 + SPI_CR1) |= SPI_CR1_SPE;
  screen_write(0x0C, 1);     // shutdown register: normal operation
  screen_write(0x09, 0x00);  // no BCD decode
  screen_write(0x0A, 0x08);  // intensity 9/16
  screen_write(0x0B, 0x07);  // scan all 8 digits
  screen_write(0x0F, 0x00);  // display test off

  radio_.init(0);

  // Independent watchdog: LSI ~32 kHz / 32 = 1 kHz, reload 250 -> 250 ms.
  at(IWDG_KR) = 0x5555;
  at(IWDG_PR) = 3;
  at(IWDG_RLR) = 250;
  at(IWDG_KR) = 0xCCCC;
  return clock_ok_;
}

std::uint32_t Stm32Hal::cycles() { return at(DWT_CYCCNT); }

void Stm32Hal::on_usart(std::uint32_t base) {
  Ring<512>& tx = base == USART1 ? usart1_tx_ : usart3_tx_;
  const std::uint32_t sr = at(base + USART_SR);
  if (sr & (USART_SR_RXNE | USART_SR_ORE)) con_rx_.push(static_cast<std::uint8_t>(at(base + USART_DR)));
  if ((sr & USART_SR_TXE) && (at(base + USART_CR1) & USART_CR1_TXEIE)) {
    const int b = tx.pop();
    if (b < 0) at(base + USART_CR1) &= ~USART_CR1_TXEIE;  // drained
    else at(base + USART_DR) = static_cast<std::uint32_t>(b);
  }
}

void Stm32Hal::console_write(const char* s, std::size_t n) {
  // Both consoles get the text; a full ring drops bytes rather than block the loop.
  for (std::size_t i = 0; i < n; ++i) {
    usart1_tx_.push(static_cast<std::uint8_t>(s[i]));
    usart3_tx_.push(static_cast<std::uint8_t>(s[i]));
  }
  at(USART1 + USART_CR1) |= USART_CR1_TXEIE;
  at(USART3 + USART_CR1) |= USART_CR1_TXEIE;
}

int Stm32Hal::console_getc() { return con_rx_.pop(); }

void Stm32Hal::set_motors(const WheelArray& duty, bool enable) {
  static constexpr std::uint32_t kCcr[4] = {TIM_CCR1, TIM_CCR2, TIM_CCR3, TIM_CCR4};
  for (int i = 0; i < kWheels; ++i) {
    float d = enable ? duty[i] : 0.0f;
    pin_write(board::kMotorDir[i].port, board::kMotorDir[i].pin, d < 0.0f);
    if (d < 0.0f) d = -d;
    if (d > 1.0f) d = 1.0f;
    at(TIM1 + kCcr[i]) = static_cast<std::uint32_t>(d * static_cast<float>(pwm_period_));
  }
  pin_write(board::kMotorEnable.port, board::kMotorEnable.pin, enable);
}

void Stm32Hal::read_encoders(std::uint16_t out[kWheels]) {
  for (int i = 0; i < kWheels; ++i)
    out[i] = static_cast<std::uint16_t>(at(board::kEncoderTimer[i] + TIM_CNT) & 0xFFFFu);
}

void Stm32Hal::set_dribbler(float duty) {
  if (duty < 0.0f) duty = 0.0f;
  if (duty > 1.0f) duty = 1.0f;
  at(TIM8 + TIM_CCR1) = static_cast<std::uint32_t>(duty * static_cast<float>(pwm_period_));
}

void Stm32Hal::set_charger(bool on) { pin_write(board::kChargerEnable.port, board::kChargerEnable.pin, on); }
void Stm32Hal::set_discharge(bool on) { pin_write(board::kDischarge.port, board::kDischarge.pin, on); }

void Stm32Hal::fire(KickMode mode, std::uint16_t pulse_us) {
  if (at(TIM9 + TIM_CR1) & TIM_CR1_CEN) return;  // a pulse is still running
  set_charger(false);                            // never charge into a firing coil
  at(TIM9 + TIM_CCER) = mode == KickMode::Chip ? (1u << 4) : (1u << 0);
  at(TIM9 + TIM_ARR) = static_cast<std::uint32_t>(pulse_us) + 1;  // high from CNT 1 to ARR
  at(TIM9 + TIM_CNT) = 0;
  at(TIM9 + TIM_EGR) = TIM_EGR_UG;
  at(TIM9 + TIM_CR1) = TIM_CR1_OPM | TIM_CR1_CEN;  // hardware ends the pulse
}

std::uint16_t Stm32Hal::adc_read(unsigned channel) {
  at(ADC2 + ADC_SQR3) = channel;
  at(ADC2 + ADC_CR2) |= ADC_CR2_SWSTART;
  // ~100 ADC cycles at 21 MHz = 5 us; bounded so a dead ADC reads 0 instead of hanging.
  wait_bits(ADC2 + ADC_SR, ADC_SR_EOC, ADC_SR_EOC, 5000);
  return static_cast<std::uint16_t>(at(ADC2 + ADC_DR) & 0xFFFu);
}

float Stm32Hal::battery_volts() { return static_cast<float>(adc_read(board::kAdcBattery)) * board::kBatteryScale; }

float Stm32Hal::capacitor_volts() {
  // The conversion started one control step (1 ms) ago finished after 5 us.
  if (at(ADC1 + ADC_SR) & ADC_SR_EOC) cap_raw_ = static_cast<std::uint16_t>(at(ADC1 + ADC_DR) & 0xFFFu);
  at(ADC1 + ADC_CR2) |= ADC_CR2_SWSTART;
  return static_cast<float>(cap_raw_) * board::kCapacitorScale;
}
bool Stm32Hal::ir_barrier_raw() { return pin_read(board::kIrBarrier.port, board::kIrBarrier.pin); }

std::uint8_t Stm32Hal::mode_switch() {
  return static_cast<std::uint8_t>(~(at(board::kModeSwitchPort + GPIO_IDR) >> board::kModeSwitchFirstPin));
}

void Stm32Hal::set_leds(std::uint8_t mask) {
  for (unsigned i = 0; i < 5; ++i) pin_write(board::kLeds[i].port, board::kLeds[i].pin, (mask >> i) & 1u);
}

void Stm32Hal::screen_write(std::uint8_t r, std::uint8_t v) {
  pin_write(board::kScreenCs.port, board::kScreenCs.pin, false);
  wait_bits(SPI2 + SPI_SR, SPI_SR_TXE, SPI_SR_TXE, 1000);
  at(SPI2 + SPI_DR) = static_cast<std::uint32_t>((r << 8) | v);
  wait_bits(SPI2 + SPI_SR, SPI_SR_TXE, SPI_SR_TXE, 1000);
  wait_bits(SPI2 + SPI_SR, SPI_SR_BSY, 0, 1000);
  pin_write(board::kScreenCs.port, board::kScreenCs.pin, true);
}

void Stm32Hal::show_text(const char* text) {
  // Digit registers 1..8, leftmost character on digit 8; only changes are sent.
  for (std::uint8_t i = 0; i < 8; ++i) {
    const char c = *text ? *text++ : ' ';
    if (screen_[i] == c) continue;
    screen_[i] = c;
    screen_write(static_cast<std::uint8_t>(8 - i), seg7(c));
  }
}

void Stm32Hal::beep(std::uint16_t hz) {
  if (hz == beep_hz_) return;
  beep_hz_ = hz;
  if (hz == 0) {
    at(TIM12 + TIM_CR1) = 0;
    at(TIM12 + TIM_CCR1) = 0;
    return;
  }
  const std::uint32_t period = 1000000u / hz;
  at(TIM12 + TIM_ARR) = period - 1;
  at(TIM12 + TIM_CCR1) = period / 2;
  at(TIM12 + TIM_CNT) = 0;
  at(TIM12 + TIM_EGR) = TIM_EGR_UG;
  at(TIM12 + TIM_CR1) = TIM_CR1_ARPE | TIM_CR1_CEN;
}

std::size_t Stm32Hal::radio_receive(std::uint8_t* buf, std::size_t cap) {
  radio_.poll();
  return radio_.receive(buf, cap);
}

void Stm32Hal::radio_send(const std::uint8_t* data, std::size_t len) { radio_.send(data, len); }
void Stm32Hal::radio_set_channel(std::uint8_t ch) { radio_.set_channel(ch); }

void Stm32Hal::kick_watchdog() { at(IWDG_KR) = 0xAAAA; }

}  // namespace fw
