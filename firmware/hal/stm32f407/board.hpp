// Pin and peripheral map of the controller board (STM32F407VET6, 8 MHz HSE).
// The SRC 2017 paper names the interfaces but publishes no schematic, so this
// map is ours: every pin below is chosen so no two functions collide, and each
// alternate function number is from the STM32F407 datasheet's AF table.
#pragma once

#include "hal/regs.hpp"

namespace fw::board {

using namespace fw::reg;

struct Pin { std::uint32_t port; unsigned pin; };

// Motors: TIM1 CH1..CH4 PWM (AF1) 20 kHz, direction GPIO, one driver enable.
constexpr Pin kMotorPwm[4] = {{GPIOE, 9}, {GPIOE, 11}, {GPIOE, 13}, {GPIOE, 14}};
constexpr Pin kMotorDir[4] = {{GPIOD, 0}, {GPIOD, 1}, {GPIOD, 2}, {GPIOD, 3}};
constexpr Pin kMotorEnable = {GPIOD, 4};
// Encoders (quadrature, encoder mode 3): TIM2 PA15/PB3 (AF1), TIM3 PB4/PB5 (AF2),
// TIM4 PD12/PD13 (AF2), TIM5 PA0/PA1 (AF2). Order = wheel order FR, BR, BL, FL.
constexpr std::uint32_t kEncoderTimer[4] = {TIM2, TIM3, TIM4, TIM5};
// Dribbler: TIM8 CH1 PC6 (AF3).
constexpr Pin kDribblerPwm = {GPIOC, 6};
// Kicker: booster enable, discharge resistor, solenoids on TIM9 CH1 PE5 (flat) and
// CH2 PE6 (chip) (AF3), one-pulse mode, 1 us resolution.
constexpr Pin kChargerEnable = {GPIOE, 0};
constexpr Pin kDischarge = {GPIOE, 1};
constexpr Pin kKickFlat = {GPIOE, 5};
constexpr Pin kKickChip = {GPIOE, 6};
// Analogue: battery on PC0 (ADC123_IN10, divider 11:1, read by ADC2), capacitor
// on PC1 (ADC123_IN11, divider 101:1, ADC1). VREF = 3.3 V, 12 bit.
constexpr unsigned kAdcBattery = 10, kAdcCapacitor = 11;
constexpr float kBatteryScale = 3.3f / 4095.0f * 11.0f;
constexpr float kCapacitorScale = 3.3f / 4095.0f * 101.0f;
// IR barrier receiver on PB0 (high = beam interrupted).
constexpr Pin kIrBarrier = {GPIOB, 0};
// Mode switch: PD8..PD15, switch closed pulls to ground (read inverted).
constexpr std::uint32_t kModeSwitchPort = GPIOD;
constexpr unsigned kModeSwitchFirstPin = 8;
// LEDs: power, link, kicker, ball, error on PC2, PC3, PC4, PC5, PC7.
constexpr Pin kLeds[5] = {{GPIOC, 2}, {GPIOC, 3}, {GPIOC, 4}, {GPIOC, 5}, {GPIOC, 7}};
// Speaker: TIM12 CH1 PB14 (AF9), square wave.
constexpr Pin kSpeaker = {GPIOB, 14};
// LED screen: MAX7219-class 8-digit driver on SPI2, SCK PB13 / MOSI PB15 (AF5), CS PB12.
constexpr Pin kScreenCs = {GPIOB, 12};
// Radio: nRF24L01+ on SPI1, SCK PA5 / MISO PA6 / MOSI PA7 (AF5), CSN PA4, CE PC9, IRQ PC10.
constexpr Pin kRadioCsn = {GPIOA, 4};
constexpr Pin kRadioCe = {GPIOC, 9};
// Consoles: USART1 PA9/PA10 debug (AF7), USART3 PB10/PB11 Bluetooth module (AF7), 115200 Bd.

// Clocks after clock_init(): SYSCLK 168 MHz, APB1 42 MHz (timers 84 MHz),
// APB2 84 MHz (timers 168 MHz).
constexpr std::uint32_t kSysClk = 168000000, kApb1 = 42000000, kApb2 = 84000000;

}  // namespace fw::board
