/* SPDX-License-Identifier: MIT */
/* A minimal Cortex-M memory map (the MPS2 boards' under QEMU): code at 0, RAM at 0x20000000,
 * 8 KiB of stack at the top of a 64 KiB RAM, no heap. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}
ENTRY(reset)
SECTIONS
{
  .text : { KEEP(*(.vectors)) *(.text .text.*) *(.rodata .rodata.*) } > FLASH
  .data : { data_start = .; *(.data .data.*) . = ALIGN(4); data_end = .; } > RAM AT > FLASH
  data_load = LOADADDR(.data);
  .bss (NOLOAD) : { bss_start = .; *(.bss .bss.* COMMON) . = ALIGN(4); bss_end = .; } > RAM
  stack_top = ORIGIN(RAM) + LENGTH(RAM);
  ASSERT(bss_end + 8K <= stack_top, "RAM: less than 8 KiB left for the stack")
  /DISCARD/ : { *(.ARM.extab* .ARM.exidx*) }
}
