/* SPDX-License-Identifier: MIT */
/* gaitdyn internals: sin/cos and atan2 of the per-sample core in double,
 * inlined, without libm's call, wrapper and slow-path overhead (libm keeps
 * the inputs these kernels do not cover). Never installed.
 *
 * gdi_sincos(x): for |x| <= GDI_TRIG_FAST_MAX, x = k π/2 + r with π/2 split
 * in three parts (33 + 33 + 53 bits: k·P1 and k·P2 are exact for |k| < 2^20,
 * so r carries no cancellation error), |r| <= π/4, then polynomials of sin r
 * (to r^15) and cos r (to r^14) fitted to below 6e-18 relative, and the
 * quadrant of k. Error within about 1 ulp of the correctly rounded value
 * (tests/test_lagrange.c compares with libm over dense grids); other inputs
 * (large, Inf, NaN) go to libm sin and cos.
 *
 * gdi_atan2(y, x): the ratio a = min(|x|, |y|)/max(...) in [0, 1], its
 * nearest c = i/8, atan a = atan c + atan t with t = (a − c)/(1 + a c),
 * |t| <= 1/16, by the Taylor series to t^13 (truncation below 1e-18
 * relative), then the octant: each of the four base angles atan c,
 * π/2 − atan c, π − atan c, π/2 + atan c is tabulated as a double pair
 * (hi + lo, 107 bits), and the sign of y. Error within about 2 ulp; zeros,
 * Inf and NaN go to libm atan2 (its signed-zero rules). */
#ifndef GAITDYN_TRIG_INTERNAL_H
#define GAITDYN_TRIG_INTERNAL_H

#include <float.h>
#include <math.h>

/* largest |x| of the inlined sin/cos (beyond: libm) */
#define GDI_TRIG_FAST_MAX 1e5

/* sin and cos of x */
static inline void gdi_sincos(double x, double* s, double* c) {
  if (!(fabs(x) <= GDI_TRIG_FAST_MAX)) {
    *s = sin(x);
    *c = cos(x);
    return;
  }
  if (fabs(x) < 0x1p-26) {
    /* x³/6 and x²/2 are below half an ulp (also keeps the sign of −0) */
    *s = x;
    *c = 1.0;
    return;
  }
  /* quadrant k = round(x · 2/π) and r = x − k π/2 = rh + rl: x − k P1 and
   * k P2 are exact, rh = (x − k P1) − k P2 rounded, rl its exact error
   * (Fast2Sum, or 0 when the difference is exact) minus k P3 */
  const double kd = (x * 0x1.45f306dc9c883p-1 + 0x1.8p52) - 0x1.8p52; /* round to nearest */
  const int k = (int)kd;
  const double r1 = x - kd * 0x1.921fb54400000p+0, a = kd * 0x1.0b4611a600000p-34;
  const double rh = r1 - a;
  const double rl = ((r1 - rh) - a) - kd * 0x1.3198a2e037073p-69;
  const double z = rh * rh;
  /* sin r = r + r³ (−1/3! + r² (1/5! − ...)), cos r = 1 − r²/2 + r⁴ (1/4! − ...) */
  /* sin r = r + r³ P(r²), cos r = 1 − r²/2 + r⁴ Q(r²): P and Q of degree 6
   * and 5 fitted (Chebyshev, mpmath at 200 bits) to sin and cos on
   * |r| <= π/4 + 1e-3; their error is below 6e-18 and 1.3e-18 relative */
  const double ps =
      -0x1.5555555555555p-3 +
      z * (0x1.1111111111110p-7 +
           z * (-0x1.a01a01a019921p-13 +
                z * (0x1.71de3a545dd92p-19 +
                     z * (-0x1.ae64540e0633bp-26 +
                          z * (0x1.61217b49ad79ap-33 + z * -0x1.ab159dc3b3c21p-41)))));
  const double pc =
      0x1.5555555555555p-5 +
      z * (-0x1.6c16c16c1695ep-10 +
           z * (0x1.a01a019f4c9c5p-16 +
                z * (-0x1.27e4fa1529574p-22 +
                     z * (0x1.1eeb661c764f3p-29 + z * -0x1.907b9fa75dee8p-37))));
  /* sin(rh + rl) = sin rh + rl cos rh; cos(rh + rl) = cos rh − rl sin rh;
   * 1 − r²/2 with its rounding error carried */
  const double hz = 0.5 * z, w = 1.0 - hz;
  const double sr = rh + (rh * z * ps + rl * (1.0 - hz));
  const double cr = w + (((1.0 - w) - hz) + (z * z * pc - rh * rl));
  switch (k & 3) {
    case 0: *s = sr, *c = cr; break;
    case 1: *s = cr, *c = -sr; break;
    case 2: *s = -sr, *c = -cr; break;
    default: *s = -cr, *c = sr; break;
  }
}

/* base angles of gdi_atan2, hi + lo: [octant][i] for c = i/8 —
 * atan c, π/2 − atan c, π − atan c, π/2 + atan c */
static const double gdi_atan_base[4][9][2] = {
    {{0x0.0p+0, 0x0.0p+0},
     {0x1.fd5ba9aac2f6ep-4, -0x1.cd37686760c17p-59},
     {0x1.f5b75f92c80ddp-3, 0x1.8ab6e3cf7afbdp-57},
     {0x1.6f61941e4def1p-2, -0x1.c63aae6f6e918p-56},
     {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56},
     {0x1.1e00babdefeb4p-1, -0x1.928df287a668fp-58},
     {0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56},
     {0x1.700a7c5784634p-1, -0x1.8c34d25aadef6p-56},
     {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}},
    {{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54},
     {0x1.7249faa996a21p+0, 0x1.a8cc1e7480c68p-54},
     {0x1.5368c951e9cfdp+0, -0x1.96f47948a99f1p-54},
     {0x1.3647503caf55cp+0, 0x1.17e21d9a42c9ap-55},
     {0x1.1b6e192ebbe44p+0, 0x1.b1b466a88828ep-54},
     {0x1.031f57e54adbep+0, 0x1.338b4259c0270p-54},
     {0x1.dac670561bb4fp-1, 0x1.a2b7f222f65e2p-55},
     {0x1.b434ee31013fdp-1, -0x1.0520d0701d877p-55},
     {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}},
    {{0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53},
     {0x1.8234d7f6ecb9dp+1, -0x1.3cd17e5a39792p-54},
     {0x1.72c43f4b1650ap+1, 0x1.c1b6f4f44e10bp-53},
     {0x1.643382c07913ap+1, 0x1.a65371fe67254p-54},
     {0x1.56c6e7397f5aep+1, 0x1.660b64ece6f4bp-53},
     {0x1.4a9f8694c6d6bp+1, 0x1.26f6d2c582f3bp-53},
     {0x1.3fc176b7a8560p+1, -0x1.441a3bd3f1083p-58},
     {0x1.361d162e61b8bp+1, 0x1.4be8fd7c9b7e6p-53},
     {0x1.2d97c7f3321d2p+1, 0x1.a79394c9e8a0ap-54}},
    {{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54},
     {0x1.b1f56fdeef00fp+0, 0x1.17f14fdc1574cp-55},
     {0x1.d0d6a1369bd34p+0, -0x1.a23602a65700cp-57},
     {0x1.edf81a4bd64d4p+0, 0x1.a8d3b7956a1c1p-54},
     {0x1.0468a8ace4df6p+1, 0x1.0620bf7406affp-55},
     {0x1.109009519d639p+1, 0x1.01398408cb59ep-54},
     {0x1.1b6e192ebbe44p+1, 0x1.b1b466a88828ep-53},
     {0x1.251279b802819p+1, 0x1.6eaa5d3534893p-55},
     {0x1.2d97c7f3321d2p+1, 0x1.a79394c9e8a0ap-54}},
};

/* atan2(y, x) in [−π, π] */
static inline double gdi_atan2(double y, double x) {
  const double ax = fabs(x), ay = fabs(y);
  const int swap = ay > ax;
  const double num = swap ? ax : ay, den = swap ? ay : ax;
  /* zeros, Inf and NaN (every comparison false) keep libm's rules */
  if (!(den > 0.0 && den <= DBL_MAX && num <= den)) return atan2(y, x);
  const double a = num / den; /* [0, 1] */
  const int i = (int)(a * 8.0 + 0.5);
  const double cc = 0.125 * (double)i;
  const double t = (a - cc) / (1.0 + a * cc);
  const double z = t * t;
  const double p =
      t + t * z *
              (-0x1.5555555555555p-2 +
               z * (0x1.999999999999ap-3 +
                    z * (-0x1.2492492492492p-3 +
                         z * (0x1.c71c71c71c71cp-4 +
                              z * (-0x1.745d1745d1746p-4 + z * 0x1.3b13b13b13b14p-4)))));
  /* octant: x < 0 adds 2, |y| > |x| adds 1; atan t enters with + in the
   * octants atan c and π/2 + atan c, with − in the other two */
  const int o = (x < 0.0 ? 2 : 0) + swap;
  const double* b = gdi_atan_base[o][i];
  const double res = (o == 0 || o == 3) ? b[0] + (b[1] + p) : b[0] + (b[1] - p);
  return copysign(res, y);
}

#endif
