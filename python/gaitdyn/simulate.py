# SPDX-License-Identifier: GPL-3.0-or-later
"""Forward simulation of the free leg (include/gaitdyn/trial/simulate.h)."""
import numpy as np

from ._ffi import ArgumentError, check, defaults, ffi, lib, view

SAMPLE_DTYPE = np.dtype([
    ("time_s", "f8"), ("q_rad", "f8", (2,)), ("qd_rad_s", "f8", (2,)),
    ("qdd_rad_s2", "f8", (2,)), ("tau_hip_Nm", "f8"), ("tau_knee_Nm", "f8"),
    ("tau_damper_Nm", "f8"), ("valve", "f8"), ("energy_J", "f8", (2,))])
_METHODS = {"rk8pd": "GD_SIM_RK8PD", "rkf45": "GD_SIM_RKF45"}


def simulate(model, thigh, shank, thigh_vel=0.0, shank_vel=0.0, duration=1.0, rate=1000.0,
             method="rk8pd", abs_tol=1e-10, rel_tol=1e-10, hip_acc=(0.0, 0.0)):
    """Passive swing of the leg from an initial state (gd_simulate_alloc):
    no joint torques, damper valve open. thigh, shank: θt, θs (rad);
    thigh_vel, shank_vel: rad/s; duration s; rate: output samples per s;
    method "rk8pd" or "rkf45" (GSL) with abs_tol (rad, rad/s) and rel_tol;
    hip_acc: constant hip acceleration (forward, up) m/s².

    Returns a numpy structured array, one row per output sample (view of
    the library's buffer, no copy): time_s, q_rad [θt, θs], qd_rad_s,
    qdd_rad_s2, tau_hip_Nm, tau_knee_Nm, tau_damper_Nm, valve, energy_J
    [kinetic, potential]."""
    if method not in _METHODS:
        raise ArgumentError(f"method '{method}': expected rk8pd or rkf45")
    d = ffi.new("gdData*")
    lib.gd_data_init(d)
    d.q[0], d.q[1], d.qd[0], d.qd[1] = thigh, shank, thigh_vel, shank_vel
    d.hip_acc[0], d.hip_acc[1] = hip_acc
    s = defaults("gdSimSettings", "gd_simulate_default_settings")
    s.duration, s.rate = float(duration), float(rate)
    s.method = getattr(lib, _METHODS[method])
    s.abs_tol, s.rel_tol = float(abs_tol), float(rel_tol)
    out, n = ffi.new("gdSimSample**"), ffi.new("size_t*")
    st = lib.gd_simulate_alloc(model._m, d, s, out, n)
    owner = ffi.gc(out, lambda p: lib.gd_free(p[0]))
    check(st, None, "simulate")
    assert ffi.sizeof("gdSimSample") == SAMPLE_DTYPE.itemsize
    return view(out[0], n[0], owner, SAMPLE_DTYPE)
