// STM32F407 register map, written by hand from RM0090 (rev 19) and the
// Cortex-M4 generic user guide; only what the HALs use. Addresses are checked
// against RM0090 section 2.3 (memory map) and each peripheral's register map.
#pragma once

#include <cstdint>

namespace fw::reg {

inline volatile std::uint32_t& at(std::uint32_t addr) {
  return *reinterpret_cast<volatile std::uint32_t*>(addr);
}

// --- Cortex-M4 core -----------------------------------------------------------------
constexpr std::uint32_t SYST_CSR = 0xE000E010, SYST_RVR = 0xE000E014, SYST_CVR = 0xE000E018;
constexpr std::uint32_t SYST_ENABLE = 1u << 0, SYST_TICKINT = 1u << 1, SYST_CLKSOURCE = 1u << 2;
constexpr std::uint32_t NVIC_ISER0 = 0xE000E100;   // + 4 * (irq / 32)
constexpr std::uint32_t SCB_CPACR = 0xE000ED88;
constexpr std::uint32_t DEMCR = 0xE000EDFC, DEMCR_TRCENA = 1u << 24;
constexpr std::uint32_t DWT_CTRL = 0xE0001000, DWT_CYCCNT = 0xE0001004;

inline void nvic_enable(unsigned irq) { at(NVIC_ISER0 + 4 * (irq / 32)) = 1u << (irq % 32); }
constexpr unsigned IRQ_USART1 = 37, IRQ_USART2 = 38, IRQ_USART3 = 39;

// --- RCC (RM0090 7.3) ---------------------------------------------------------------
constexpr std::uint32_t RCC = 0x40023800;
constexpr std::uint32_t RCC_CR = RCC + 0x00, RCC_PLLCFGR = RCC + 0x04, RCC_CFGR = RCC + 0x08;
constexpr std::uint32_t RCC_AHB1ENR = RCC + 0x30, RCC_APB1ENR = RCC + 0x40, RCC_APB2ENR = RCC + 0x44;
constexpr std::uint32_t RCC_CSR = RCC + 0x74;
constexpr std::uint32_t RCC_CR_HSEON = 1u << 16, RCC_CR_HSERDY = 1u << 17;
constexpr std::uint32_t RCC_CR_PLLON = 1u << 24, RCC_CR_PLLRDY = 1u << 25;
// AHB1ENR: GPIOA..E = bits 0..4. APB1ENR: TIM2..5 bits 0..3, TIM12 bit 6, SPI2 bit 14,
// USART2 bit 17, USART3 bit 18, PWR bit 28. APB2ENR: TIM1 bit 0, TIM8 bit 1, USART1 bit 4,
// ADC1 bit 8, ADC2 bit 9, SPI1 bit 12, TIM9 bit 16.
constexpr std::uint32_t FLASH_ACR = 0x40023C00;
constexpr std::uint32_t PWR_CR = 0x40007000, PWR_CR_VOS = 1u << 14;
constexpr std::uint32_t IWDG_KR = 0x40003000, IWDG_PR = 0x40003004, IWDG_RLR = 0x40003008;

// --- GPIO (RM0090 8.4) --------------------------------------------------------------
constexpr std::uint32_t GPIOA = 0x40020000, GPIOB = 0x40020400, GPIOC = 0x40020800,
                        GPIOD = 0x40020C00, GPIOE = 0x40021000;
constexpr std::uint32_t GPIO_MODER = 0x00, GPIO_OTYPER = 0x04, GPIO_OSPEEDR = 0x08,
                        GPIO_PUPDR = 0x0C, GPIO_IDR = 0x10, GPIO_ODR = 0x14, GPIO_BSRR = 0x18,
                        GPIO_AFRL = 0x20, GPIO_AFRH = 0x24;
enum class PinMode : std::uint32_t { Input = 0, Output = 1, Alt = 2, Analog = 3 };

inline void pin_mode(std::uint32_t port, unsigned pin, PinMode m, unsigned af = 0) {
  volatile std::uint32_t& moder = at(port + GPIO_MODER);
  moder = (moder & ~(3u << (2 * pin))) | (static_cast<std::uint32_t>(m) << (2 * pin));
  if (m == PinMode::Alt) {
    volatile std::uint32_t& afr = at(port + (pin < 8 ? GPIO_AFRL : GPIO_AFRH));
    const unsigned shift = 4 * (pin % 8);
    afr = (afr & ~(0xFu << shift)) | (af << shift);
  }
}
inline void pin_pullup(std::uint32_t port, unsigned pin) {
  volatile std::uint32_t& p = at(port + GPIO_PUPDR);
  p = (p & ~(3u << (2 * pin))) | (1u << (2 * pin));
}
inline void pin_write(std::uint32_t port, unsigned pin, bool high) {
  at(port + GPIO_BSRR) = high ? (1u << pin) : (1u << (pin + 16));  // atomic set/reset
}
inline bool pin_read(std::uint32_t port, unsigned pin) { return (at(port + GPIO_IDR) >> pin) & 1u; }

// --- USART (RM0090 30.6) ------------------------------------------------------------
constexpr std::uint32_t USART1 = 0x40011000, USART2 = 0x40004400, USART3 = 0x40004800;
constexpr std::uint32_t USART_SR = 0x00, USART_DR = 0x04, USART_BRR = 0x08, USART_CR1 = 0x0C;
constexpr std::uint32_t USART_SR_RXNE = 1u << 5, USART_SR_TC = 1u << 6, USART_SR_TXE = 1u << 7;
constexpr std::uint32_t USART_SR_ORE = 1u << 3;
constexpr std::uint32_t USART_CR1_UE = 1u << 13, USART_CR1_TXEIE = 1u << 7,
                        USART_CR1_RXNEIE = 1u << 5, USART_CR1_TE = 1u << 3, USART_CR1_RE = 1u << 2;

// --- Timers (RM0090 17.4 TIM1/8, 18.4 TIM2-5, 19.4 TIM9-14) --------------------------
constexpr std::uint32_t TIM1 = 0x40010000, TIM8 = 0x40010400, TIM2 = 0x40000000,
                        TIM3 = 0x40000400, TIM4 = 0x40000800, TIM5 = 0x40000C00,
                        TIM9 = 0x40014000, TIM12 = 0x40001800;
constexpr std::uint32_t TIM_CR1 = 0x00, TIM_SMCR = 0x08, TIM_DIER = 0x0C, TIM_SR = 0x10,
                        TIM_EGR = 0x14, TIM_CCMR1 = 0x18, TIM_CCMR2 = 0x1C, TIM_CCER = 0x20,
                        TIM_CNT = 0x24, TIM_PSC = 0x28, TIM_ARR = 0x2C, TIM_CCR1 = 0x34,
                        TIM_CCR2 = 0x38, TIM_CCR3 = 0x3C, TIM_CCR4 = 0x40, TIM_BDTR = 0x44;
constexpr std::uint32_t TIM_CR1_CEN = 1u << 0, TIM_CR1_OPM = 1u << 3, TIM_CR1_ARPE = 1u << 7;
constexpr std::uint32_t TIM_EGR_UG = 1u << 0, TIM_BDTR_MOE = 1u << 15;
// CCMRx output compare: OCxM = 110 PWM mode 1, 111 PWM mode 2; OCxPE preload.
constexpr std::uint32_t OC_PWM1 = 6u << 4, OC_PWM2 = 7u << 4, OC_PE = 1u << 3;

// --- ADC (RM0090 13.13) -------------------------------------------------------------
constexpr std::uint32_t ADC1 = 0x40012000, ADC2 = 0x40012100, ADC_CCR = 0x40012304;
constexpr std::uint32_t ADC_SR = 0x00, ADC_CR2 = 0x08, ADC_SMPR1 = 0x0C, ADC_SQR1 = 0x2C,
                        ADC_SQR3 = 0x34, ADC_DR = 0x4C;
constexpr std::uint32_t ADC_SR_EOC = 1u << 1, ADC_CR2_ADON = 1u << 0, ADC_CR2_SWSTART = 1u << 30;

// --- SPI (RM0090 28.5) --------------------------------------------------------------
constexpr std::uint32_t SPI1 = 0x40013000, SPI2 = 0x40003800;
constexpr std::uint32_t SPI_CR1 = 0x00, SPI_SR = 0x08, SPI_DR = 0x0C;
constexpr std::uint32_t SPI_SR_RXNE = 1u << 0, SPI_SR_TXE = 1u << 1, SPI_SR_BSY = 1u << 7;
constexpr std::uint32_t SPI_CR1_MSTR = 1u << 2, SPI_CR1_SPE = 1u << 6, SPI_CR1_SSI = 1u << 8,
                        SPI_CR1_SSM = 1u << 9, SPI_CR1_DFF = 1u << 11;

}  // namespace fw::reg
