/* SPDX-License-Identifier: MIT */
/* Arm semihosting (SYS_WRITE0, SYS_EXIT_EXTENDED) and the console printf of
 * semihost.h. A semihosting call is `bkpt 0xAB` with the operation in r0 and
 * its argument in r1; the debugger or emulator performs it. Without one
 * attached the breakpoint faults: this console is for the emulator and the
 * bench, not for a deployed device. */
#include "semihost.h"

#include <stdarg.h>

#include "format.h"

enum { SYS_WRITE0 = 0x04, SYS_EXIT_EXTENDED = 0x20 };
enum { ADP_STOPPED_APPLICATION_EXIT = 0x20026 };

static int semihost_call(int op, const void* arg) {
  register int r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void semihost_write0(const char* s) { (void)semihost_call(SYS_WRITE0, s); }

_Noreturn void semihost_exit(int status) {
  const int block[2] = {ADP_STOPPED_APPLICATION_EXIT, status};
  for (;;) (void)semihost_call(SYS_EXIT_EXTENDED, block);
}

int console_printf(const char* fmt, ...) {
  char line[160];
  va_list ap;
  va_start(ap, fmt);
  const int len = fmt_vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  semihost_write0(line);
  return len;
}
