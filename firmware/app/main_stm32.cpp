// Release image for the robot: the Robot core on the STM32F407 HAL.
#include "core/robot.hpp"
#include "hal/regs.hpp"
#include "hal/stm32f407/hal_stm32.hpp"

namespace {
fw::Stm32Hal g_hal;
fw::Robot g_robot(g_hal);
}  // namespace

extern "C" void SysTick_Handler() { g_hal.on_systick(); }
extern "C" void USART1_IRQHandler() { g_hal.on_usart(fw::reg::USART1); }
extern "C" void USART3_IRQHandler() { g_hal.on_usart(fw::reg::USART3); }
extern "C" void HardFault_Handler() {
  // Outputs to a safe state; the IWDG then resets the board within 250 ms.
  fw::WheelArray zero{};
  g_hal.set_motors(zero, false);
  g_hal.set_charger(false);
  g_hal.set_discharge(true);
  for (;;) {
  }
}

int main() {
  const bool clock_ok = g_hal.init();
  g_robot.init();
  if (!clock_ok) g_hal.console_write("clock: HSE/PLL failed, running on HSI 16 MHz\r\n", 47);
  if (!g_hal.radio_ok()) g_hal.console_write("radio: no nRF24L01+ on SPI1\r\n", 29);
  for (;;) {
    g_robot.poll();
    __asm volatile("wfi");  // SysTick or a USART wakes us within 1 ms
  }
}
