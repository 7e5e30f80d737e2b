# SPDX-License-Identifier: GPL-3.0-or-later
"""The main job (include/gaitdyn/app/analyze.h): `gaitdyn analyze`."""
import json
import os

from ._ffi import (ArgumentError, check, defaults, errbuf, events_from_arg, ffi, lib, path_bytes, text,
                   threads_arg, toe_offs_arg)
from .model import Model

_AGES = {"18-25": "GD_MVT_AGE_18_25", "55-65": "GD_MVT_AGE_55_65", "65+": "GD_MVT_AGE_65_PLUS"}


def analyze(inputs, out_dir, model=None, mass=None, height=None, sex=None, age_group=None,
            cutoff_hz=None, grf=None, speeds=None, strides=None, map=None, hs_impact=False,
            threads=None, events_from="shank", toe_offs="auto"):
    """Analyse input files into the results directory out_dir (gd_analyze;
    what `gaitdyn analyze INPUT... -o out_dir --no-report` writes:
    summary.json, timeseries.csv, cycle.csv, events.csv, strides.csv,
    actuator.csv, kinetics.csv with forces; docs/results.md).

    inputs: a path or a list of paths ([] = the built-in synthetic trial).
    model: a Model (default: from_anthropometry(mass, height, sex), as the
    CLI: Winter 2009, 75 kg, 1.75 m; mass and height go together, as with
    the CLI, unless a model is given). mass (kg), height (m), sex
    ("male"/"female"), age_group ("18-25", "55-65", "65+"): the strength
    subject, and mass the whole-cycle kinetics' body mass. cutoff_hz: angle
    low-pass, Hz (default 6). grf: a ground reaction force file for every
    input. speeds (m/s) and strides: the synthetic trial. map: a sensor map
    (MAP.json) through which every input is read as a gyroscope recording;
    hs_impact: heel strikes timed by the shank accelerometers' impact;
    threads: threads that parse a gyroscope CSV; events_from: "shank"
    (default) or "foot", where a leg with both takes its events; toe_offs:
    "auto" (default), "shank", "knee" or "foot", what times a leg's toe-offs
    (as `gaitdyn analyze --map, --hs-impact, --threads, --events-from,
    --toe-offs`).

    Returns a dict: the call's summary (synthetic, n_inputs, n_gyro_inputs,
    n_strides {left, right}, knee_peak_torque_Nm, n_kinetics,
    n_clean_strides {left, right}) and "summary": summary.json as a dict."""
    if model is None and (mass is None) != (height is None):
        raise ArgumentError("mass and height go together (body mass kg, height m)")
    if isinstance(inputs, (str, bytes, os.PathLike)):
        inputs = [inputs]
    s = defaults("gdAnalyzeSettings", "gd_analyze_default_settings")
    if mass is not None:
        s.subject.mass = s.body_mass_kg = float(mass)
    if height is not None:
        s.subject.height = float(height)
    if sex is not None:
        s.subject.sex = lib.GD_MVT_FEMALE if str(sex).lower()[:1] == "f" else lib.GD_MVT_MALE
    if age_group is not None:
        if age_group not in _AGES:
            raise ArgumentError(f"age_group '{age_group}': expected 18-25, 55-65 or 65+")
        s.subject.age = getattr(lib, _AGES[age_group])
    if cutoff_hz is not None:
        s.trial.cutoff_hz = float(cutoff_hz)
    keep = []
    if grf is not None:
        keep.append(ffi.new("char[]", path_bytes(grf)))
        s.grf_path = keep[-1]
    if speeds is not None:
        speeds = list(speeds)
        if not 1 <= len(speeds) <= lib.GD_ANALYZE_MAX_SPEEDS:
            raise ArgumentError(f"speeds: 1 to {lib.GD_ANALYZE_MAX_SPEEDS} values expected")
        s.n_speeds = len(speeds)
        for i, v in enumerate(speeds):
            s.speeds[i] = float(v)
    if strides is not None:
        s.n_strides = int(strides)
    if map is not None:
        keep.append(ffi.new("char[]", path_bytes(map)))
        s.map_path = keep[-1]
    s.hs_impact = 1 if hs_impact else 0
    if threads is not None:
        s.threads = threads_arg(threads)
    s.events_from = events_from_arg(events_from)
    s.toe_offs = toe_offs_arg(toe_offs)
    if model is None:
        model = Model.from_anthropometry(
            mass=75.0 if mass is None else mass, height=1.75 if height is None else height,
            sex="male" if sex is None else sex)
    if not isinstance(model, Model):
        raise ArgumentError("model: expected a gaitdyn.Model")
    cin = [ffi.new("char[]", path_bytes(p)) for p in inputs]
    arr = ffi.new("char*[]", cin) if cin else ffi.NULL
    summ, err = ffi.new("gdAnalyzeSummary*"), errbuf()
    check(lib.gd_analyze(model._m, arr, len(cin), path_bytes(out_dir), s, summ, err, len(err)),
          err)
    out = {"synthetic": bool(summ.synthetic), "n_inputs": summ.n_inputs,
           "n_gyro_inputs": summ.n_gyro_inputs,
           "n_strides": {"left": summ.n_strides[0], "right": summ.n_strides[1]},
           "knee_peak_torque_Nm": summ.knee_peak_torque, "n_kinetics": summ.n_kinetics,
           "n_clean_strides": {"left": summ.n_clean_strides[0],
                               "right": summ.n_clean_strides[1]},
           "first_file": text(summ.first_file)}
    sj = os.path.join(os.fsdecode(out_dir), "summary.json")
    if os.path.exists(sj):
        with open(sj, encoding="utf-8") as f:
            out["summary"] = json.load(f)
    return out
