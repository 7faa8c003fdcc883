/* STM32F407VET6: 512 KiB flash at 0x08000000, 128 KiB SRAM at 0x20000000
 * (SRAM1 112 KiB + SRAM2 16 KiB, contiguous). The 64 KiB CCM at 0x10000000 is
 * deliberately unused: QEMU 7.2's netduinoplus2 has no CCM, and QEMU maps
 * 1 MiB flash / 192 KiB RAM, so only this script catches an overflow. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 512K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

/* Stack at the top of RAM; the link fails if .data + .bss + stack do not
 * fit. No heap: the firmware never allocates. */
_stack_size = 4K;
_estack = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
  .isr_vector : ALIGN(4)
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    *(.glue_7) *(.glue_7t) *(.eh_frame)
    KEEP(*(.init)) KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  _sidata = LOADADDR(.data);
  .data : ALIGN(4)
  {
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH

  .bss (NOLOAD) : ALIGN(4)
  {
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  /* newlib's nosys _sbrk wants `end`; nothing calls malloc (checked in the map). */
  end = _ebss;
  PROVIDE(_end = _ebss);

  /* The stack grows down from _estack; keep _stack_size free above .bss. */
  ASSERT(_ebss + _stack_size <= _estack, "RAM overflow: .data + .bss + stack exceed 128 KiB")

  /DISCARD/ : { *(.ARM.attributes.discard) }
}
