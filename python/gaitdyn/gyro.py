# SPDX-License-Identifier: GPL-3.0-or-later
"""Gyroscope gait analysis (include/gaitdyn/gyro/gait.h, gait_read.h)."""
import os

import numpy as np

from ._ffi import (ArgumentError, check, defaults, errbuf, events_from_arg, ffi, lib, path_bytes, text,
                   threads_arg, toe_offs_arg)

_SIDES = {"left": 0, "right": 1}
_SEGS = {"thigh": 0, "shank": 1, "foot": 2}
_EVENT_NAMES = np.array(["HS", "TO", "MS"])

EVENT_DTYPE = np.dtype([("time_s", "f8"), ("index", "i8"), ("type", "U2"), ("side", "U5")])
STRIDE_DTYPE = np.dtype([
    ("side", "U5"), ("hs_time_s", "f8"), ("to_time_s", "f8"), ("ms_time_s", "f8"),
    ("next_hs_time_s", "f8"), ("stride_time_s", "f8"), ("stance_s", "f8"), ("swing_s", "f8"),
    ("stance_pct", "f8"), ("swing_pct", "f8"), ("cadence_steps_min", "f8"),
    ("step_time_s", "f8"), ("double_support_s", "f8"), ("double_support_pct", "f8"),
    ("bout", "i4"), ("flags", "u4"), ("stride_length_m", "f8"), ("velocity_m_s", "f8")])


def _from_arrays(sensors, rate, t0, keep):
    """gdGaitInput from {"left_shank": (n, 1..3) rad/s array, ...}."""
    if not rate or not rate > 0:
        raise ArgumentError("rate: the sampling rate in Hz (> 0) is required with arrays")
    inp = ffi.new("gdGaitInput*")
    n = None
    for key, arr in sensors.items():
        side, _, seg = key.partition("_")
        if side not in _SIDES or seg not in _SEGS:
            raise ArgumentError(f"sensor '{key}': expected {{left,right}}_{{thigh,shank,foot}}")
        a = np.asarray(arr, dtype=np.float64)
        if a.ndim == 1:
            a = a[:, None]
        if a.ndim != 2 or not 1 <= a.shape[1] <= 3:
            raise ArgumentError(f"sensor '{key}': expected n x 1..3 rates (rad/s), got {a.shape}")
        if n is None:
            n = a.shape[0]
        elif a.shape[0] != n:
            raise ArgumentError(f"sensor '{key}': {a.shape[0]} samples, others have {n}")
        full = np.zeros((n, 3))  # interleaved xyz, a missing axis holds zeros
        full[:, :a.shape[1]] = a
        keep.append(full)
        i, j = _SIDES[side], _SEGS[seg]
        inp.gyro[i][j] = ffi.from_buffer("double[]", full)
        inp.naxes[i][j] = a.shape[1]
    if n is None:
        raise ArgumentError("no sensor given")
    inp.n, inp.t0, inp.rate_hz = n, float(t0), float(rate)
    return inp


def _read_map(map_path):
    """A sensor map (gd_gait_map_read), checked."""
    m, err = ffi.new("gdSensorMap*"), errbuf()
    check(lib.gd_gait_map_read(path_bytes(map_path), m, err, len(err)), err)
    return m


def _analyze_file(recording, rate, map_path, hs_impact, threads, gs):
    """Read and analyse a recording file (gs: its gdGaitSettings*): the gdGaitResult and
    the gdGaitRecording (without its arrays when a long CSV was read and analysed in one)."""
    opt = defaults("gdGaitReadOptions", "gd_gait_read_default_options")
    if rate:
        opt.rate_hz = float(rate)
    if threads is not None:
        opt.threads = threads_arg(threads)
    m = _read_map(map_path) if map_path is not None else ffi.NULL
    paths = [recording] if isinstance(recording, (str, bytes, os.PathLike)) else list(recording)
    if not paths:
        raise ArgumentError("recording: no file given")
    rec = ffi.gc(ffi.new("gdGaitRecording*"), lib.gd_gait_recording_free)
    res = ffi.gc(ffi.new("gdGaitResult*"), lib.gd_gait_free)
    err = errbuf()
    one = os.fsdecode(paths[0]).lower()
    if len(paths) == 1 and not hs_impact and not one.endswith((".sto", ".mot")) and \
            (map_path is None or not os.path.isdir(paths[0])):
        # a CSV read and analysed in one: a long one in little memory (gd_gait_read_analyze_csv)
        analysed = ffi.new("int*")
        st = lib.gd_gait_read_analyze_csv(res, rec, path_bytes(paths[0]), m, opt, gs, analysed,
                                          err, len(err))
        check(st, err if not analysed[0] else None, None if not analysed[0] else "gyroscope analysis")
        return res, rec
    if m == ffi.NULL:
        if len(paths) > 1:
            raise ArgumentError("recording: several files are for an Xsens map (map=...)")
        check(lib.gd_gait_read(rec, path_bytes(paths[0]), opt, err, len(err)), err)
    else:
        cp = [ffi.new("char[]", path_bytes(p)) for p in paths]
        check(lib.gd_gait_read_map(rec, ffi.new("char*[]", cp), len(cp), m, opt, err, len(err)), err)
    inp = ffi.addressof(rec, "in")
    if hs_impact:
        acc = ffi.new("gdGaitAcc*")
        for i in range(2):
            acc.acc[i][1] = rec.acc[i][1]  # the shanks' accelerometers
        st = lib.gd_gait_analyze_acc(res, inp, acc, gs)
    else:
        st = lib.gd_gait_analyze(res, inp, gs)
    check(st, None, "gyroscope analysis")
    return res, rec


def _segment_lengths(height, thigh_length, shank_length):
    """(thigh, shank) lengths in m from height= or thigh_length= + shank_length= (as
    --height, --thigh-length, --shank-length), or None."""
    def positive(v, name):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 < v < float("inf"):
            raise ArgumentError(f"{name}: expected a length in m > 0, got {v!r}")
        return float(v)
    if height is not None and (thigh_length is not None or shank_length is not None):
        raise ArgumentError("give either height or thigh_length and shank_length, not both")
    if (thigh_length is None) != (shank_length is None):
        raise ArgumentError("thigh_length and shank_length go together")
    if height is not None:
        h = positive(height, "height")
        return 0.245 * h, 0.246 * h  # Winter 2009, as gaitdyn gyro --height
    if thigh_length is not None:
        return positive(thigh_length, "thigh_length"), positive(shank_length, "shank_length")
    return None


def _stride_lengths(res, rec, lengths):
    """Stride length and velocity per stride, as `gaitdyn gyro`: from the thigh and
    shank rates with the segment lengths (gd_spatial_compute, human settings) on the
    legs with a thigh, by the foot IMU's zero-velocity updates (gd_zupt_gait) on legs
    with a foot accelerometer and no thigh (rec: the recording's arrays); NaN elsewhere."""
    sp = ffi.new("gdSpatial[]", res.nst + 1)
    lib.gd_spatial_init(sp, res.st, res.nst)
    if lengths is not None and any(res.w[s][0] != ffi.NULL for s in range(2)):
        si = ffi.new("gdSpatialInput*")
        for s in range(2):
            si.thigh_rate[s], si.shank_rate[s] = res.w[s][0], res.w[s][1]
            si.thigh_length[s], si.shank_length[s] = lengths
        si.n, si.t0, si.rate_hz = res.n, res.t0, res.rate_hz
        check(lib.gd_spatial_compute(sp, res.st, res.nst, si, ffi.addressof(lib.gd_spatial_human_settings)),
              None, "stride length")
    if rec is not None:
        check(lib.gd_zupt_gait(sp, ffi.NULL, res, rec, ffi.NULL), None, "foot stride length")
    return [(sp[i].stride_length, sp[i].velocity) for i in range(res.nst)]


def gyro(recording, rate=None, t0=0.0, as_pandas=None, map=None, hs_impact=False, threads=None,
         events_from="shank", height=None, thigh_length=None, shank_length=None, toe_offs="auto"):
    """Gyroscope gait analysis (gd_gait_analyze): events, strides and
    temporal parameters, as `gaitdyn gyro`.

    recording: a path (gyroscope CSV with {left,right}_{thigh,shank,foot}_
    gyr_{x,y,z}_{dps|rad_s} columns, or an OpenSim .sto of IMU angular
    velocities), or a dict {"left_shank": array, ...} of angular rates in
    rad/s (n x 1..3, uniform samples) with rate (Hz) and t0 (s).
    map: a sensor map (MAP.json, docs/gyro.md section 4; examples/maps/) to
    read a file with its own column names, scales and units; with an Xsens
    map, recording is the directory of the exports or a list of them.
    hs_impact: heel strikes timed by the shank accelerometers' impact (as
    --hs-impact). threads: threads that parse a CSV (default one per CPU, at
    most 4; the results are the same). A plain CSV is read and analysed in
    one (a day's recording in little memory, gd_gait_read_analyze_csv).
    events_from: a leg with both a shank and a foot sensor takes its events
    from the "shank" (default) or the "foot" (foot rules), as --events-from.
    toe_offs: what times the toe-offs of a leg whose events come from its
    shank, as --toe-offs: "auto" (default: the knee's flexion-rate peak with a
    thigh, the foot's toe-off with a foot, their mean with both), "shank" (the
    pre-swing valley), "knee" or "foot" (that marker where the sensor is).
    height (m), or thigh_length and shank_length (m): the segment lengths of the
    stride length from thigh and shank (as --height, --thigh-length,
    --shank-length); a leg with a 3-axis foot IMU and no thigh gets its stride
    length from the foot (zero-velocity updates) without them.

    Returns a dict: events (time_s, index, type HS/TO/MS, side) and strides
    (side, event times s, stride/stance/swing s and %, cadence steps/min,
    step time and double support s/%, bout, flags, stride length m and
    velocity m/s, NaN where not computed) as numpy structured
    arrays, or pandas DataFrames when pandas is importable (as_pandas None)
    or as_pandas=True; n_bouts, n_turns, still_s (s) and rate_hz (Hz); toe_offs:
    per leg with events, what timed its toe-offs (as summary.json's
    events.<side>.toe_offs); notes: what the reader interpolated, left out or
    overrode ("" when nothing; `gaitdyn gyro` prints it as "note:" on stderr),
    e.g. a sensor at half the rate, a sensor left out for having no data, the
    clock a map took."""
    keep = []
    lengths = _segment_lengths(height, thigh_length, shank_length)
    rec = None
    gs = defaults("gdGaitSettings", "gd_gait_default_settings")
    gs.events_from = events_from_arg(events_from)
    check(lib.gd_gait_set_toe_offs(gs, toe_offs_arg(toe_offs)), None, "toe_offs")
    if isinstance(recording, dict):
        if map is not None or hs_impact:
            raise ArgumentError("map and hs_impact are for files (arrays are rates in rad/s)")
        inp = _from_arrays(recording, rate, t0, keep)
        res = ffi.gc(ffi.new("gdGaitResult*"), lib.gd_gait_free)
        check(lib.gd_gait_analyze(res, inp, gs), None, "gyroscope analysis")
    else:
        res, rec = _analyze_file(recording, rate, map, hs_impact, threads, gs)
    out = {"events": _events(res), "strides": _strides(res, _stride_lengths(res, rec, lengths)),
           "n_bouts": res.nbout,
           "n_turns": res.n_turn, "still_s": res.still_s, "rate_hz": res.rate_hz,
           "toe_offs": {side: text(lib.gd_gait_toe_off_marker_str(res.toe_off_marker[k]))
                        for side, k in _SIDES.items() if res.event_segment[k]},
           "notes": text(rec.note) if rec is not None else ""}
    if as_pandas or as_pandas is None:
        try:
            import pandas as pd
            out["events"] = pd.DataFrame(out["events"])
            out["strides"] = pd.DataFrame(out["strides"])
        except ImportError:
            if as_pandas:
                raise
    return out


def _side(s):
    return "left" if s == 0 else "right"


def _events(res):
    ev = np.zeros(res.nev, dtype=EVENT_DTYPE)
    for i in range(res.nev):
        e = res.ev[i]
        ev[i] = (e.time, e.index, _EVENT_NAMES[e.type], _side(e.side))
    return ev


def _strides(res, lengths):
    st = np.zeros(res.nst, dtype=STRIDE_DTYPE)
    for i in range(res.nst):
        s, t = res.st[i], res.tp[i]
        st[i] = (_side(s.side), s.hs_time, s.to_time, s.ms_time, s.next_hs_time, t.stride_time,
                 t.stance, t.swing, t.stance_pct, t.swing_pct, t.cadence, t.step_time,
                 t.double_support, t.double_support_pct, s.bout, s.flags) + lengths[i]
    return st
