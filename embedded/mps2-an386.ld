/* SPDX-License-Identifier: MIT */
/* Linker script of the bare-metal image for the Arm MPS2 AN386 board (a
 * Cortex-M4F; QEMU -M mps2-an386). The board has 4 MB of SSRAM at 0x0 (where
 * the core fetches its vector table at reset) and 4 MB at 0x20000000; the
 * image is given the budget of a typical Cortex-M4F part instead, 512 KB of
 * code memory and 128 KB of RAM, so the link fails if it would not fit one.
 * No heap: nothing is placed between the end of .bss and the stack, and no
 * `end` symbol is defined for an _sbrk to grow from. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 512K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

ENTRY(Reset_Handler)
_estack = ORIGIN(RAM) + LENGTH(RAM);   /* initial stack pointer: top of RAM */
_min_stack = 8K;                       /* the link fails if less is left */

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH      /* must come first */
  .text : {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  /* initialised data: stored in FLASH, copied to RAM by Reset_Handler */
  .data : {
    . = ALIGN(4);
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH
  _sidata = LOADADDR(.data);

  /* zero-initialised data: cleared by Reset_Handler */
  .bss (NOLOAD) : {
    . = ALIGN(4);
    _sbss = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  ASSERT(_ebss + _min_stack <= _estack, "RAM: less than _min_stack left for the stack")
}
