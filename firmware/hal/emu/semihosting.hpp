// Arm semihosting, compiled into the QEMU emulation image only: on silicon
// without a debugger a `bkpt 0xAB` faults (FIRMWARE.md 3.5).
#pragma once

#ifndef SSLKIT_FW_EMU
#error "semihosting is for the emulation build only"
#endif

#include <cstdint>

namespace fw::semihost {

// SYS_EXIT_EXTENDED (0x20) with ADP_Stopped_ApplicationExit: QEMU exits with `code`.
[[noreturn]] inline void exit(int code) {
  volatile std::uint32_t block[2] = {0x20026u, static_cast<std::uint32_t>(code)};
  register std::uint32_t r0 __asm("r0") = 0x20u;
  register const volatile std::uint32_t* r1 __asm("r1") = block;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  for (;;) {
  }
}

}  // namespace fw::semihost
