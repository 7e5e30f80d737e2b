/* SPDX-License-Identifier: MIT */
/* The bare-metal image's console: Arm semihosting (the debugger or QEMU,
 * -semihosting-config enable=on,target=native, does the I/O for the target)
 * and a printf on it. newlib's printf is not used: it allocates its stdout
 * buffer, needs the _write system call, and its float conversion the heap;
 * this one formats with format.h into a line on the stack. */
#ifndef GAITDYN_EMBEDDED_SEMIHOST_H
#define GAITDYN_EMBEDDED_SEMIHOST_H

/* write a NUL-terminated string to the host's console (SYS_WRITE0) */
void semihost_write0(const char* s);

/* end the program with exit status `status` (SYS_EXIT_EXTENDED) */
_Noreturn void semihost_exit(int status);

/* printf to the host's console, with the conversions of format.h; lines
 * of up to 159 characters (longer output is cut). Returns the length the
 * output would have. */
int console_printf(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

#endif
