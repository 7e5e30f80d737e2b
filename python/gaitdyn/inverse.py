# SPDX-License-Identifier: GPL-3.0-or-later
"""Inverse dynamics of a trial (include/gaitdyn/trial/trial.h)."""
import numpy as np

from ._ffi import ArgumentError, Result, as_doubles, check, defaults, errbuf, ffi, lib
from .model import Model

_FIELDS = (("time_s", "time"), ("thigh_rad", "qt"), ("shank_rad", "qs"), ("knee_rad", "knee"),
           ("thigh_vel_rad_s", "qdt"), ("shank_vel_rad_s", "qds"),
           ("thigh_acc_rad_s2", "qddt"), ("shank_acc_rad_s2", "qdds"),
           ("hip_torque_Nm", "tau_hip"), ("knee_torque_Nm", "tau_knee"),
           ("damper_torque_Nm", "tau_damper"), ("hip_acc_x_m_s2", "hip_acc_x"),
           ("hip_acc_y_m_s2", "hip_acc_y"))


def _time_base(n, time, rate):
    if time is not None and rate is not None:
        raise ArgumentError("give time or rate, not both")
    if time is None:
        if rate is None:
            raise ArgumentError("give time (s) or rate (Hz)")
        if not rate > 0:
            raise ArgumentError(f"rate {rate} Hz: expected > 0")
        time = np.arange(n, dtype=np.float64) / float(rate)
    return as_doubles(time, "time", n)


def inverse(model, thigh, shank, time=None, rate=None, cutoff_hz=6.0, order=2,
            joints=False, pelvis_tilt=None, hip_acc_x=None, hip_acc_y=None, valve=None):
    """Inverse dynamics of one leg over a trial (gd_trial_inverse).

    model: Model. thigh, shank: n >= 5 samples, rad: the thigh angle θt from
    the downward vertical (forward +) and the shank angle θs (backward +),
    or, with joints=True, hip flexion and knee flexion (+ flexion; optional
    pelvis_tilt rad, OpenSim sign). time: s, strictly increasing, or rate: Hz
    (uniform samples from 0 s). cutoff_hz: zero-lag Butterworth low-pass of
    the angles, Hz (0 = none); order: of each pass. hip_acc_x / hip_acc_y:
    hip linear acceleration m/s² (forward, up; None = fixed hip); valve:
    damper valve opening 0..1 (None = open).

    Returns a read-only dict (gaitdyn.Result) of numpy float64 arrays
    (views of the library's result, no copy, each made when first read): time_s, thigh_rad, shank_rad, knee_rad, thigh_vel_rad_s,
    shank_vel_rad_s, thigh_acc_rad_s2, shank_acc_rad_s2, hip_torque_Nm (T1
    on the thigh, flexion +), knee_torque_Nm (beyond the damper, flexion +),
    damper_torque_Nm, hip_acc_x_m_s2, hip_acc_y_m_s2; and rate_hz (Hz) and
    warnings ({name: count}). Raises gaitdyn.ArgumentError with the
    library's message (sample index named) for bad input."""
    if not isinstance(model, Model):
        raise ArgumentError("model: expected a gaitdyn.Model")
    qt, pqt = as_doubles(thigh, "thigh")
    n = qt.shape[0]
    qs, pqs = as_doubles(shank, "shank", n)
    t, pt = _time_base(n, time, rate)
    keep = [qt, qs, t]
    ins = ffi.new("gdTrialInputs*")
    for name, arr in (("hip_acc_x", hip_acc_x), ("hip_acc_y", hip_acc_y), ("valve", valve)):
        if arr is not None:
            a, p = as_doubles(arr, name, n)
            keep.append(a)
            setattr(ins, name, p)
    s = _settings(float(cutoff_hz), int(order))
    res = ffi.gc(ffi.new("gdTrial*"), lib.gd_trial_free)
    err = errbuf()
    if joints:
        tilt = ffi.NULL
        if pelvis_tilt is not None:
            a, tilt = as_doubles(pelvis_tilt, "pelvis_tilt", n)
            keep.append(a)
        st = lib.gd_trial_inverse_joints(res, model._m, s, n, pt, pqt, pqs, tilt, ins, err,
                                         len(err))
    else:
        st = lib.gd_trial_inverse(res, model._m, s, n, pt, pqt, pqs, ins, err, len(err))
    check(st, err)
    n = res.n
    return Result(res, {k: (f, None, n, "f8") for k, f in _FIELDS},
                  {"rate_hz": res.rate_hz, "warnings": _warnings(res.warning)})


_SETTINGS = {}


def _settings(cutoff_hz, order):
    """Trial settings (read-only input of the call), one per (cut-off, order)."""
    key = (cutoff_hz, order)
    s = _SETTINGS.get(key)
    if s is None:
        s = defaults("gdTrialSettings", "gd_trial_default_settings")
        s.cutoff_hz, s.order = cutoff_hz, order
        if len(_SETTINGS) < 64:
            _SETTINGS[key] = s
    return s


def _warnings(w):
    names = ("nonfinite", "singular", "knee_range", "hyperextension", "valve", "saturation",
             "edge", "gap")
    return {names[i] if i < len(names) else str(i): w[i].count
            for i in range(lib.GD_NWARNING) if w[i].count}
