/* SPDX-License-Identifier: MIT */
/* A small vsnprintf without heap or FILE, for the bare-metal image: the
 * core's error messages (gdi_errf formats them with vsnprintf, and the
 * model's names with snprintf) and the semihosting console.
 *
 * newlib-nano's vsnprintf links malloc, realloc and free (the growing buffer
 * of asprintf shares its code) and so needs _sbrk; it also prints nothing
 * for %g without _printf_float, which needs the heap as well. The image
 * links this one in their place (-Wl,--wrap=vsnprintf,--wrap=snprintf).
 *
 * Conversions: %s %c %d %i %u %x %f %g %% with the flags '-' and '0', a
 * width, a precision (.N, for %s the maximum length) and the length
 * modifiers h, l, z; integers of 32 bits (with ll, larger values print as
 * 0: no 64-bit division is linked). Floating-point values are converted in float (the
 * FPU's precision: about 7 significant digits, %f up to 9 decimals);
 * anything else is copied as written. Always NUL-terminates (if n > 0) and
 * returns the length the whole output would have, as vsnprintf does. */
#ifndef GAITDYN_EMBEDDED_FORMAT_H
#define GAITDYN_EMBEDDED_FORMAT_H

#include <stdarg.h>
#include <stddef.h>

int fmt_vsnprintf(char* buf, size_t n, const char* fmt, va_list ap);

#endif
