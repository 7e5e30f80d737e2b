/* SPDX-License-Identifier: MIT */
/* gaitdyn: batch inverse dynamics over structure-of-arrays samples, the
 * fast path of gd_inverse (include/gaitdyn/core/dynamics.h).
 *
 * This one file is compiled with -ffast-math -fopenmp-simd (src/CMakeLists.txt)
 * so that glibc declares its vector sin/cos (libmvec) and gcc vectorises the
 * loops below; each transcendental gets a loop of its own, because a sin/cos
 * pair of one argument becomes a scalar sincos call that does not vectorise.
 * Fast-math assumes finite values, so the inputs are checked for NaN/Inf by
 * their exponent bits (integer logic, unaffected by fast-math) first. On
 * x86-64 (gcc, glibc) the loops are also cloned for AVX2 and AVX-512 and the
 * clone is picked at load time. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "gaitdyn/core/damper.h"
#include "gaitdyn/core/dynamics.h"

/* samples per block: the block's scratch stays in L1 */
#define BLOCK 256

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define GD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define GD_CLONES
#endif

/* exponent bits of a double: all set for NaN and ±Inf */
static inline uint64_t expbits(double x) {
  uint64_t u;
  memcpy(&u, &x, sizeof u);
  return u & 0x7ff0000000000000ull;
}

/* 1 when any of the block's inputs is NaN or ±Inf (integer logic: fast-math
 * may not assume it away) */
GD_CLONES
static int block_nonfinite(size_t nb, const double* restrict qt, const double* restrict qs,
                           const double* restrict qdt, const double* restrict qds,
                           const double* restrict qddt, const double* restrict qdds,
                           const double* restrict valve) {
  const uint64_t e = 0x7ff0000000000000ull;
  uint64_t bad = 0;
#pragma omp simd reduction(| : bad)
  for (size_t j = 0; j < nb; j++) {
    bad |= (uint64_t)(expbits(qt[j]) == e) | (uint64_t)(expbits(qs[j]) == e) |
           (uint64_t)(expbits(qdt[j]) == e) | (uint64_t)(expbits(qds[j]) == e) |
           (uint64_t)(expbits(qddt[j]) == e) | (uint64_t)(expbits(qdds[j]) == e);
  }
  if (valve) {
#pragma omp simd reduction(| : bad)
    for (size_t j = 0; j < nb; j++) bad |= (uint64_t)(expbits(valve[j]) == e);
  }
  return bad != 0;
}

/* rigid-body inverse dynamics of one block of nb <= BLOCK samples */
GD_CLONES
static void block_kernel(double d11, double d22, double h, double g1, double g2, size_t nb,
                         const double* restrict qt, const double* restrict qs,
                         const double* restrict qdt, const double* restrict qds,
                         const double* restrict qddt, const double* restrict qdds,
                         double* restrict tau_hip, double* restrict tau_knee) {
  double st[BLOCK], ss[BLOCK], sk[BLOCK], ck[BLOCK];

  /* the four transcendentals, one vectorised loop each */
#pragma omp simd
  for (size_t j = 0; j < nb; j++) st[j] = sin(qt[j]);
#pragma omp simd
  for (size_t j = 0; j < nb; j++) ss[j] = sin(qs[j]);
#pragma omp simd
  for (size_t j = 0; j < nb; j++) sk[j] = sin(qt[j] + qs[j]);
#pragma omp simd
  for (size_t j = 0; j < nb; j++) ck[j] = cos(qt[j] + qs[j]);

  /* Γ = D θ̈ + C θ̇ + G; τk = Γ2, T1 = Γ1 − Γ2 (docs/conventions.md §3-§4) */
#pragma omp simd
  for (size_t j = 0; j < nb; j++) {
    const double m12 = -h * ck[j];
    const double G0 = d11 * qddt[j] + m12 * qdds[j] + h * sk[j] * qds[j] * qds[j] + g1 * st[j];
    const double G1 = m12 * qddt[j] + d22 * qdds[j] + h * sk[j] * qdt[j] * qdt[j] + g2 * ss[j];
    tau_knee[j] = G1;
    tau_hip[j] = G0 - G1;
  }
}

/* the damper's torque subtracted from the knee row, one block, vectorised:
 * the formulas of damper.c (docs/damper.md) with the same constants */
GD_CLONES
static void block_damper(const gdDamper* dp, size_t nb, const double* restrict qt,
                         const double* restrict qs, const double* restrict qdt,
                         const double* restrict qds, const double* restrict valve,
                         double* restrict tau_knee) {
  double cg[BLOCK], sg[BLOCK], r[BLOCK], xd[BLOCK], fr[BLOCK];
  const double beta = dp->beta, s = dp->s, b = dp->b, sb = dp->s * dp->b;
  const double lo = dp->min_opening > 0.0 && dp->min_opening <= 1.0 ? dp->min_opening : 1e-3;

  /* included angle γ = β + θk: its cosine and sine, one loop each */
#pragma omp simd
  for (size_t j = 0; j < nb; j++) cg[j] = cos(beta + (qt[j] + qs[j]));
#pragma omp simd
  for (size_t j = 0; j < nb; j++) sg[j] = sin(beta + (qt[j] + qs[j]));

  /* length, moment arm r = s b sin γ / ℓ, piston speed ẋ = r θ̇k */
#pragma omp simd
  for (size_t j = 0; j < nb; j++) {
    const double l2 = s * s + b * b - 2.0 * sb * cg[j];
    const double l = l2 > 0.0 ? sqrt(l2) : 0.0;
    r[j] = l > 0.0 ? sb * sg[j] / l : 0.0;
    xd[j] = r[j] * (qdt[j] + qds[j]);
  }

  /* seal friction −Fc tanh(ẋ / v_f); gcc maps tanh to glibc's vector tanh
   * (libmvec), clang has no vector tanh without -fveclib, so there the loop
   * stays scalar and carries no simd request */
  if (dp->friction > 0.0) {
    const double fc = dp->friction;
#if !defined(__clang__)
#pragma omp simd
#endif
    for (size_t j = 0; j < nb; j++) fr[j] = -fc * tanh(xd[j] / GD_DAMPER_FRICTION_SPEED);
  } else {
#pragma omp simd
    for (size_t j = 0; j < nb; j++) fr[j] = 0.0;
  }

  /* the law at the clamped valve opening, τd = F r */
  if (dp->law == GD_DAMPER_VISCOUS) {
    const double c = dp->viscous;
#pragma omp simd
    for (size_t j = 0; j < nb; j++) {
      double u = valve ? valve[j] : 1.0;
      u = u >= lo ? (u > 1.0 ? 1.0 : u) : lo;
      tau_knee[j] -= (-c / u * xd[j] + fr[j]) * r[j];
    }
  } else {
    const double k0 = dp->density * dp->piston_area * dp->piston_area * dp->piston_area /
                      (2.0 * dp->discharge * dp->discharge);
    const double ao = dp->orifice_area;
#pragma omp simd
    for (size_t j = 0; j < nb; j++) {
      double u = valve ? valve[j] : 1.0;
      u = u >= lo ? (u > 1.0 ? 1.0 : u) : lo;
      const double a = u * ao;
      tau_knee[j] -= (-(k0 / (a * a)) * xd[j] * fabs(xd[j]) + fr[j]) * r[j];
    }
  }
}

/*------------------------------------------------------------------ batch */

/* blocks of: input check -> vector kernel -> optional damper pass */
gdStatus gd_inverse_batch(const gdModel* m, size_t n, const double* qt, const double* qs,
                          const double* qdt, const double* qds, const double* qddt,
                          const double* qdds, const double* valve, double* tau_hip,
                          double* tau_knee) {
  if (n == 0) return GD_OK;
  if (!m || !qt || !qs || !qdt || !qds || !qddt || !qdds || !tau_hip || !tau_knee)
    return GD_ERR_ARG;
  const gdDamper* dp = &m->damper;
  for (size_t i0 = 0; i0 < n; i0 += BLOCK) {
    const size_t nb = n - i0 < BLOCK ? n - i0 : BLOCK;

    /* fast-math below assumes finite inputs */
    if (block_nonfinite(nb, qt + i0, qs + i0, qdt + i0, qds + i0, qddt + i0, qdds + i0,
                        valve ? valve + i0 : NULL))
      return GD_ERR_NONFINITE;

    block_kernel(m->d11, m->d22, m->h, m->g1, m->g2, nb, qt + i0, qs + i0, qdt + i0, qds + i0,
                 qddt + i0, qdds + i0, tau_hip + i0, tau_knee + i0);

    /* the damper torque is passive: the actuation is Γ2 − τd */
    if (dp->law == GD_DAMPER_VISCOUS || dp->law == GD_DAMPER_ORIFICE)
      block_damper(dp, nb, qt + i0, qs + i0, qdt + i0, qds + i0, valve ? valve + i0 : NULL,
                   tau_knee + i0);
  }
  return GD_OK;
}
