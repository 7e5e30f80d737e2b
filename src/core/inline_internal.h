/* SPDX-License-Identifier: MIT */
/* gaitdyn internals: GDI_ALWAYS_INLINE, for the per-sample helpers that must
 * be inlined even where the compiler would call them (GCC/Clang): the fused
 * RK4 stages, the trigonometric kernels, the controller step's body. Never
 * installed. */
#ifndef GAITDYN_INLINE_INTERNAL_H
#define GAITDYN_INLINE_INTERNAL_H

#if defined(__GNUC__)
#define GDI_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define GDI_ALWAYS_INLINE inline
#endif

#endif
