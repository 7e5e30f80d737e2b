# SPDX-License-Identifier: GPL-3.0-or-later
"""Whole-cycle three-segment kinetics (include/gaitdyn/trial/kinetics.h)."""
import os

from ._ffi import ArgumentError, Result, check, defaults, errbuf, ffi, lib, path_bytes, text
from .tables import Table, read_table

_JOINTS = (("ankle", 0), ("knee", 1), ("hip", 2))


def kinetics(markers, grf=None, body_mass=None, side="right", cutoff_hz=6.0,
             force_cutoff_hz=None, contact_threshold_N=20.0, table="winter", plate=0):
    """Hip, knee and ankle net internal moments and powers over the whole
    gait cycle of one leg (gd_kinetics_compute) from marker trajectories and
    the ground reaction force of the same foot.

    markers: a Table or a marker file path (.trc, .c3d, CSV). grf: a force
    file (gd_grf_read: OpenSim *_grf.mot/.sto with ExternalLoads .xml, CSV),
    None = the marker table's own force-plate columns (a GaitAnalysisToolKit
    table's FP<plate>: plate 0 = the only one), else the foot is never loaded
    (swing only). body_mass: kg (required).
    side: "right" / "left". cutoff_hz: markers' low-pass, Hz (0 none);
    force_cutoff_hz: the forces' (None: the markers'). table: "winter" or
    "deleva" segment parameters.

    Returns a read-only dict (gaitdyn.Result) of numpy arrays (views, no
    copy, made when first read): time_s; per joint
    (ankle plantarflexion, knee flexion, hip flexion +) <joint>_angle_rad,
    <joint>_angvel_rad_s, <joint>_moment_Nm, <joint>_moment_Nm_kg,
    <joint>_power_W, <joint>_power_W_kg; grf_N and cop_m (n x 2: forward,
    up), contact (0/1); and first/last (valid stretch), rate_hz,
    body_mass_kg, grf_source, marker names."""
    if body_mass is None:
        raise ArgumentError("body_mass: the body mass in kg is required")
    if not isinstance(markers, Table):
        markers = read_table(markers, empty_nan=True, allow_nonfinite=True)  # gaps: NaN
    s = defaults("gdKineticsSettings", "gd_kinetics_default_settings")
    if side not in ("right", "left"):
        raise ArgumentError(f"side '{side}': expected right or left")
    s.markers.side = lib.GD_MARKERS_RIGHT if side == "right" else lib.GD_MARKERS_LEFT
    s.body_mass, s.cutoff_hz = float(body_mass), float(cutoff_hz)
    s.force_cutoff_hz = -1.0 if force_cutoff_hz is None else float(force_cutoff_hz)
    s.contact_threshold_N = float(contact_threshold_N)
    s.table = lib.GD_ANTHRO_DELEVA1996 if table.startswith("deleva") else lib.GD_ANTHRO_WINTER2009
    err = errbuf()
    foot = ffi.NULL
    if grf is not None:
        feet = ffi.gc(ffi.new("gdGrf[2]"), lambda f: (lib.gd_grf_free(f + 0), lib.gd_grf_free(f + 1)))
        check(lib.gd_grf_read(path_bytes(os.fspath(grf)), ffi.NULL, feet, err, len(err)), err)
        foot = feet + (0 if side == "right" else 1)
    elif lib.gd_grf_gtk_plates(markers._owner[0], ffi.NULL, 0) > 0:
        foot = ffi.gc(ffi.new("gdGrf*"), lib.gd_grf_free)
        check(lib.gd_grf_from_gtk(foot, markers._owner[0], int(plate), float(contact_threshold_N),
                                  err, len(err)), err)
    res = ffi.gc(ffi.new("gdKinetics*"), lib.gd_kinetics_free)
    check(lib.gd_kinetics_compute(res, markers._owner[0], foot, s, err, len(err)), err)
    n = res.n
    fields = {"time_s": ("time", None, n, "f8")}
    for j, i in _JOINTS:
        for suffix, member in (("angle_rad", "angle_rad"), ("angvel_rad_s", "angvel_rad_s"),
                               ("moment_Nm", "moment_Nm"), ("moment_Nm_kg", "moment_Nm_per_kg"),
                               ("power_W", "power_W"), ("power_W_kg", "power_W_per_kg")):
            fields[f"{j}_{suffix}"] = (member, i, n, "f8")
    fields.update(grf_N=("grf_N", None, (n, 2), "f8"), cop_m=("cop_m", None, (n, 2), "f8"),
                  contact=("contact", None, n, "u1"))
    values = dict(first=res.first, last=res.last, rate_hz=res.rate_hz, body_mass_kg=res.body_mass,
                  cutoff_hz=res.cutoff_hz, force_cutoff_hz=res.force_cutoff_hz,
                  grf_source=text(res.grf_source),
                  markers={k: text(getattr(res, k + "_name"))
                           for k in ("hip", "knee", "ankle", "heel", "toe")})
    return Result(res, fields, values)
