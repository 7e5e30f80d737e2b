/* SPDX-License-Identifier: GPL-3.0-or-later */
/* shared declaration of the double reference of test_controller_float. */
#ifndef GD_CONTROLLER_FLOAT_REF_H
#define GD_CONTROLLER_FLOAT_REF_H

/* inputs per sample: θt, θ̇t, θk, θ̇k, θa, θ̇a, load, knee_ref */
#define CTRL_REF_NIN 8

void ctrl_ref_run(int type, int set_b, int n, const double* in, double* knee, double* hip,
                  double* ankle, int* state);

#endif
