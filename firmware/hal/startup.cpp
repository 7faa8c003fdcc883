// Reset handler and vector table for the STM32F407 (also used by the QEMU
// emulation image: netduinoplus2's STM32F405 has the same vector layout).
// Order matters: FPU on first (any float code before that UsageFaults), then
// .data copy, .bss zero, static constructors, main.
#include <cstdint>

extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();

void Reset_Handler();
void Default_Handler();
// Weak: a HAL defines the ones it uses, everything else lands in Default_Handler.
void NMI_Handler() __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler() __attribute__((weak, alias("Default_Handler")));
void MemManage_Handler() __attribute__((weak, alias("Default_Handler")));
void BusFault_Handler() __attribute__((weak, alias("Default_Handler")));
void UsageFault_Handler() __attribute__((weak, alias("Default_Handler")));
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));
void USART1_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void USART2_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void USART3_IRQHandler() __attribute__((weak, alias("Default_Handler")));
}

namespace {

using Handler = void (*)();
constexpr int kIrqCount = 82;  // STM32F407 external interrupts (RM0090 table 61)

struct IrqTable {
  Handler v[kIrqCount];
};

constexpr IrqTable make_irqs() {
  IrqTable t{};
  for (auto& h : t.v) h = Default_Handler;
  t.v[37] = USART1_IRQHandler;
  t.v[38] = USART2_IRQHandler;
  t.v[39] = USART3_IRQHandler;
  return t;
}

struct VectorTable {
  const void* stack;
  Handler core[15];
  IrqTable irq;
};

}  // namespace

__attribute__((section(".isr_vector"), used)) const VectorTable g_vectors = {
    &_estack,
    {Reset_Handler, NMI_Handler, HardFault_Handler, MemManage_Handler, BusFault_Handler,
     UsageFault_Handler, nullptr, nullptr, nullptr, nullptr, SVC_Handler, DebugMon_Handler,
     nullptr, PendSV_Handler, SysTick_Handler},
    make_irqs(),
};

extern "C" void Reset_Handler() {
  // CPACR: CP10/CP11 full access (FPU), then barriers before any FP instruction.
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u) |= 0xFu << 20;
  __asm volatile("dsb\n\tisb" ::: "memory");
  for (std::uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  for (auto* fn = __init_array_start; fn < __init_array_end; ++fn) (*fn)();
  main();
  for (;;) {
  }
}

extern "C" void Default_Handler() {
  // An unexpected interrupt or fault: stop here, the IWDG (silicon) resets us.
  for (;;) {
  }
}
