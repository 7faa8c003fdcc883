// Emulation image for QEMU netduinoplus2: the same Robot as on silicon, on the
// EmuHal. The main loop polls without WFI on purpose: under
// `-icount shift=0,sleep=off` an idle WFI lets QEMU warp emulated time ahead
// of the host, so a host sending at 60 Hz would look like 10x longer gaps to
// the 100 ms watchdog. Busy polling keeps emulated time tied to execution.
#include "core/robot.hpp"
#include "hal/emu/hal_emu.hpp"
#include "hal/emu/semihosting.hpp"
#include "hal/regs.hpp"

namespace {
fw::EmuHal g_hal;
fw::RobotParams emu_params() {
  fw::RobotParams p;
  p.log_commands = true;  // the emulation test reads decoded commands off the console
  return p;
}
fw::Robot g_robot(g_hal, emu_params());
}  // namespace

extern "C" void SysTick_Handler() { g_hal.on_systick(); }
extern "C" void USART1_IRQHandler() { g_hal.on_usart(fw::reg::USART1); }
extern "C" void USART2_IRQHandler() { g_hal.on_usart(fw::reg::USART2); }
extern "C" void HardFault_Handler() {
  g_hal.console_write("hardfault\r\n", 11);
  fw::semihost::exit(7);
}

int main() {
  g_hal.init();
  g_robot.init();
  for (;;) g_robot.poll();
}
