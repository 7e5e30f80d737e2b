/* SPDX-License-Identifier: MIT */
/* Startup of the bare-metal image (Cortex-M4F, MPS2 AN386; mps2-an386.ld):
 * the vector table, and a reset handler that turns the FPU on, copies .data
 * from flash, clears .bss, paints the free RAM below the stack, runs main()
 * and reports main's status and the stack it used through semihosting.
 * No C runtime start-up (crt0), no heap, no atexit. */
#include <stdint.h>

#include "semihost.h"

int main(void);
void Reset_Handler(void);

/* symbols of the linker script */
extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];

#define STACK_PAINT 0xC5C5C5C5u
#define CPACR (*(volatile uint32_t*)0xE000ED88u) /* coprocessor access control */

/* the stack pointer now */
static uintptr_t stack_pointer(void) {
  uintptr_t sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

/* bytes of stack ever used: from the top of RAM down to the lowest word
 * that no longer holds the paint */
static unsigned stack_used(void) {
  const uint32_t* p = _ebss;
  while (p < _estack && *p == STACK_PAINT) p++;
  return (unsigned)((uintptr_t)_estack - (uintptr_t)p);
}

void Reset_Handler(void) {
  /* full access to coprocessors 10 and 11 (the FPU) before any float code */
  CPACR |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  for (uint32_t *s = _sidata, *d = _sdata; d < _edata;) *d++ = *s++;
  for (uint32_t* d = _sbss; d < _ebss;) *d++ = 0u;
  /* paint from the end of .bss to 64 bytes below this frame */
  const uintptr_t below = stack_pointer() - 64u;
  for (uint32_t* d = _ebss; (uintptr_t)d < below;) *d++ = STACK_PAINT;
  const int status = main();
  console_printf("stack used by main: %u bytes (high-water mark)\n", stack_used());
  console_printf("main returned %d\n", status);
  semihost_exit(status);
}

static void HardFault_Handler(void) {
  semihost_write0("hard fault\n");
  semihost_exit(2);
}

static void Default_Handler(void) {
  semihost_write0("unexpected exception\n");
  semihost_exit(3);
}

/* the Cortex-M vector table: initial stack pointer, then the handlers of the
 * 15 system exceptions (the example uses no peripheral interrupts) */
typedef union {
  void (*handler)(void);
  uint32_t* stack;
} Vector;

__attribute__((section(".isr_vector"), used)) static const Vector vectors[16] = {
    {.stack = _estack},          {.handler = Reset_Handler},   {.handler = Default_Handler},
    {.handler = HardFault_Handler}, {.handler = Default_Handler}, {.handler = Default_Handler},
    {.handler = Default_Handler}, {0}, {0}, {0}, {0},
    {.handler = Default_Handler}, {.handler = Default_Handler}, {0},
    {.handler = Default_Handler}, {.handler = Default_Handler},
};
