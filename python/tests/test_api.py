# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python API against analytic cases and against the gaitdyn command's
outputs on the shared data (same code path: bit-identical numbers)."""
import json
import subprocess

import numpy as np
import pytest

import gaitdyn
from conftest import SRC, need

DEG = np.pi / 180.0  # the library's GD_DEG (deg -> rad factor of gd_table_convert)


def read_cli_csv(path):
    return gaitdyn.read_table(path)


# ---------------------------------------------------------------- models

def test_paper_preset_constants():
    m = gaitdyn.Model.preset("paper")
    s, t = m.shank, m.thigh
    # the paper's eq. 3.6 constants (preset.h): m2 a2² + I2, m2 l1 a2, m2 g a2
    assert s.mass * s.com ** 2 == pytest.approx(0.0804, rel=1e-12)
    assert s.mass * t.length * s.com == pytest.approx(0.2553, rel=1e-12)
    assert m.g2 == pytest.approx(4.57168, rel=1e-12)
    assert m.d22 == pytest.approx(0.0804 + 0.032, rel=1e-12)
    assert m.h == pytest.approx(0.2553, rel=1e-12)
    assert m.source == "paper" and m.gravity == 9.81


def test_anthropometry_default_is_winter75():
    a, b = gaitdyn.Model.from_anthropometry(), gaitdyn.Model.preset("winter75")
    assert a.thigh == b.thigh and a.shank == b.shank
    # Winter 2009: thigh 0.100 M, foot + leg 0.061 M; thigh 0.245 H
    assert a.thigh.mass == pytest.approx(7.5) and a.shank.mass == pytest.approx(0.061 * 75)
    assert a.thigh.length == pytest.approx(0.245 * 1.75)


def test_model_json_roundtrip_and_cli(cli, tmp_path):
    m = gaitdyn.Model.from_anthropometry(mass=68, height=1.72, sex="f", table="deleva")
    back = gaitdyn.Model.from_json_text(m.to_json())
    assert back.thigh == m.thigh and back.shank == m.shank  # bit for bit
    cli("model", "--mass", 68, "--height", 1.72, "--anthro", "deleva", "--sex", "f",
        "-o", tmp_path / "leg.json")
    c = gaitdyn.Model.from_json(tmp_path / "leg.json")
    assert c.thigh == m.thigh and c.shank == m.shank
    assert m.to_dict()["thigh"]["mass_kg"] == m.thigh.mass


def test_model_errors(tmp_path):
    with pytest.raises(gaitdyn.ArgumentError, match="paper"):
        gaitdyn.Model.preset("nonesuch")  # the message lists the presets
    with pytest.raises(gaitdyn.ArgumentError, match="mass"):
        gaitdyn.Model.from_anthropometry(mass=-1)
    with pytest.raises(gaitdyn.FileError, match="nonesuch.json"):
        gaitdyn.Model.from_json(tmp_path / "nonesuch.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"thigh": {"mass_kg": 1}}')
    with pytest.raises(gaitdyn.FormatError, match="bad.json"):
        gaitdyn.Model.from_json(bad)
    with pytest.raises(gaitdyn.FormatError, match=r"x.json:1:\d+"):
        gaitdyn.Model.from_json_text("{", "x.json")


# ---------------------------------------------------------------- inverse

def test_inverse_static_leg_is_gravity():
    """A still leg (constant angles, no filter): the torques hold gravity,
    G = [g1 sin θt, g2 sin θs] (docs/conventions.md §3) and nothing else."""
    m = gaitdyn.Model.preset("paper")
    n, qt, qs = 50, 0.3, 0.4
    r = gaitdyn.inverse(m, np.full(n, qt), np.full(n, qs), rate=100.0, cutoff_hz=0)
    # the time base n/100 s is uniform to rounding: accelerations ~1e-13 rad/s²
    assert np.abs(r["thigh_acc_rad_s2"]).max() < 1e-9 and np.abs(r["shank_vel_rad_s"]).max() < 1e-9
    # generalised forces Γ = G; τk = Γ2, T1 = Γ1 − Γ2 (docs/conventions.md §4)
    g1, g2 = m.g1 * np.sin(qt), m.g2 * np.sin(qs)
    assert np.allclose(r["knee_torque_Nm"], g2, rtol=0, atol=1e-9)
    assert np.allclose(r["hip_torque_Nm"], g1 - g2, rtol=0, atol=1e-9)
    assert np.allclose(r["time_s"], np.arange(n) / 100.0)
    assert r["rate_hz"] == pytest.approx(100.0)


def test_inverse_zero_copy_and_conversion():
    m = gaitdyn.Model.preset("paper")
    t = np.arange(200) / 100.0
    qt, qs = 0.3 * np.sin(2 * np.pi * t), 0.5 * np.sin(2 * np.pi * t + 1)
    r = gaitdyn.inverse(m, qt, qs, time=t)
    # outputs are views of the library's result (base = the owner), kept alive
    assert not r["hip_torque_Nm"].flags.owndata
    h = r["hip_torque_Nm"]
    del r
    assert np.isfinite(h).all()
    # float32 and strided inputs are converted once, same result as float64
    r32 = gaitdyn.inverse(m, qt.astype(np.float32), qs.astype(np.float32), time=t)
    r64 = gaitdyn.inverse(m, qt.astype(np.float32).astype(np.float64),
                          qs.astype(np.float32).astype(np.float64), time=t)
    assert np.array_equal(r32["knee_torque_Nm"], r64["knee_torque_Nm"])
    q2 = np.stack([qt, qt])[:, ::1][0]
    rs = gaitdyn.inverse(m, np.repeat(qt, 2)[::2], qs, time=t)
    assert np.array_equal(rs["hip_torque_Nm"], gaitdyn.inverse(m, q2, qs, time=t)["hip_torque_Nm"])


def test_inverse_errors():
    m = gaitdyn.Model.preset("paper")
    q = np.zeros(20)
    with pytest.raises(gaitdyn.ArgumentError, match="at least 5"):
        gaitdyn.inverse(m, q[:3], q[:3], rate=100)
    bad = q.copy()
    bad[7] = np.nan
    with pytest.raises(gaitdyn.ArgumentError, match="sample 7"):
        gaitdyn.inverse(m, bad, q, rate=100)
    with pytest.raises(gaitdyn.ArgumentError, match="20 samples, got 19"):
        gaitdyn.inverse(m, q, q[:19], rate=100)
    with pytest.raises(gaitdyn.ArgumentError, match="time"):
        gaitdyn.inverse(m, q, q, time=np.zeros(20))
    with pytest.raises(gaitdyn.ArgumentError, match="rate"):
        gaitdyn.inverse(m, q, q)
    with pytest.raises(gaitdyn.ArgumentError, match="half the sampling rate"):
        gaitdyn.inverse(m, q, q, rate=10, cutoff_hz=6)
    with pytest.raises(gaitdyn.ArgumentError, match="1-D"):
        gaitdyn.inverse(m, np.zeros((4, 5)), q, rate=100)
    with pytest.raises(gaitdyn.ArgumentError, match="Model"):
        gaitdyn.inverse("paper", q, q, rate=100)
    with pytest.raises(gaitdyn.ArgumentError, match="shank: expected numbers"):
        gaitdyn.inverse(m, q, ["x"] * 20, rate=100)
    with pytest.raises(gaitdyn.ArgumentError, match="cutoff_hz"):
        gaitdyn.inverse(m, q, q, rate=100, cutoff_hz="six")


def test_inverse_opensim_equals_cli(data, cli, tmp_path):
    """subject01's IK file, left leg: the API on the table read by
    read_table gives the CLI's numbers bit for bit (same code path)."""
    ik = need(data / "opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot")
    cli("inverse", "--mass", 72.6, "--height", 1.80, ik, "--side", "l", "-o", tmp_path / "l.csv")
    ref = read_cli_csv(tmp_path / "l.csv")
    t = gaitdyn.read_table(ik)
    assert t.meta.get("inDegrees") == "yes"
    m = gaitdyn.Model.from_anthropometry(mass=72.6, height=1.80)
    r = gaitdyn.inverse(m, t["hip_flexion_l"] * DEG, -(t["knee_angle_l"] * DEG),
                        time=t["time"], joints=True, pelvis_tilt=t["pelvis_tilt"] * DEG)
    for k in ("time_s", "hip_torque_Nm", "knee_torque_Nm"):
        assert np.array_equal(r[k], ref[k]), k
    assert len(r["time_s"]) == 73


# ---------------------------------------------------------------- tables and C3D

def test_read_table_trc_equals_cli_convert(data, cli, tmp_path):
    trc = need(data / "opensim-gait2354-subject01/subject01_walk1.trc")
    cli("convert", trc, "-o", tmp_path / "w.csv")
    a, b = gaitdyn.read_table(trc), gaitdyn.read_table(tmp_path / "w.csv")
    assert a.nrows == b.nrows > 100 and a.names == b.names
    for k in a.names:
        assert np.array_equal(a[k], b[k], equal_nan=True), k
    assert a.units == b.units and any(u == "mm" for u in a.units.values())


def test_read_c3d_equals_cli_convert(data, cli, tmp_path):
    c3d = need(data / "c3d-org-samples/sample_03/gait-pig.c3d")
    cli("convert", c3d, "-o", tmp_path / "pig.csv")
    c, ref = gaitdyn.read_c3d(c3d), gaitdyn.read_table(tmp_path / "pig.csv", empty_nan=True)
    assert c.points.nrows == 142 and c.points.names == ref.names
    for k in ref.names:
        assert np.array_equal(c.points[k], ref[k], equal_nan=True), k
    assert c.point_rate > 0 and c.analog.shape[1] == len(c.analog_labels) > 0
    assert c.analog.shape[0] == c.points.nrows * round(c.analog_rate / c.point_rate)
    assert any(lab == "Foot Strike" for lab, _, _ in c.events)
    assert np.isfinite(c.analog).all()


def test_reader_errors(tmp_path):
    with pytest.raises(gaitdyn.FileError, match="absent.csv"):
        gaitdyn.read_table(tmp_path / "absent.csv")
    f = tmp_path / "ragged.csv"
    f.write_text("time_s,a\n0,1\n1\n")
    with pytest.raises(gaitdyn.FormatError, match="ragged.csv:3"):
        gaitdyn.read_table(f)
    b = tmp_path / "bin.c3d"
    b.write_bytes(bytes(range(256)) * 4)
    with pytest.raises(gaitdyn.Error, match="bin.c3d"):
        gaitdyn.read_c3d(b)
    with pytest.raises(gaitdyn.FormatError, match="x.xyz|unknown|extension"):
        (tmp_path / "x.xyz").write_text("1")
        gaitdyn.read_table(tmp_path / "x.xyz")


# ---------------------------------------------------------------- gyroscopes

def _gaitmap_feet(data, tmp_path):
    src = need(data / "gaitmap-foot-imu-mocap-5047/imu_sample_not_rotated.csv")
    rows = np.genfromtxt(src, delimiter=",", skip_header=2)
    names = ["left_foot_acc_x_m_s2", "left_foot_acc_y_m_s2", "left_foot_acc_z_m_s2",
             "left_foot_gyr_x_dps", "left_foot_gyr_y_dps", "left_foot_gyr_z_dps",
             "right_foot_acc_x_m_s2", "right_foot_acc_y_m_s2", "right_foot_acc_z_m_s2",
             "right_foot_gyr_x_dps", "right_foot_gyr_y_dps", "right_foot_gyr_z_dps"]
    path = tmp_path / "feet.csv"
    with open(path, "w") as f:
        f.write("time_s," + ",".join(names) + "\n")
        for r in rows:
            f.write("%.6f," % (r[0] / 204.8) + ",".join(repr(v) for v in r[1:13]) + "\n")
    return path, rows


def test_gyro_equals_cli(data, cli, tmp_path):
    feet, rows = _gaitmap_feet(data, tmp_path)
    cli("gyro", feet, "-o", tmp_path / "strides.csv", "--events", tmp_path / "events.csv")
    g = gaitdyn.gyro(feet, as_pandas=False)
    ref = np.genfromtxt(tmp_path / "events.csv", delimiter=",", names=True, dtype=None,
                        encoding="utf-8", comments="#")
    assert len(g["events"]) == len(ref) > 20
    assert np.allclose(g["events"]["time_s"], ref[ref.dtype.names[0]], atol=6e-5)  # CSV: 4 decimals
    assert list(g["events"]["type"]) == list(ref["event"])
    assert list(g["events"]["side"]) == list(ref["side"])
    # the same recording as arrays (rad/s) + rate: the same events
    w = {s: rows[:, c:c + 3] * DEG for s, c in (("left_foot", 4), ("right_foot", 10))}
    ga = gaitdyn.gyro(w, rate=204.8, as_pandas=False)
    assert len(ga["events"]) == len(g["events"])
    assert np.allclose(ga["events"]["time_s"], g["events"]["time_s"], atol=0.02)
    st = g["strides"]
    assert 0.9 < np.median(st["stride_time_s"]) < 1.3  # walking (the turn strides are longer)


def _events_of(path):
    return np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8", comments="#")


def _same_events(g, ref):
    assert len(g["events"]) == len(ref) > 20
    assert np.allclose(g["events"]["time_s"], ref["time_s"], atol=6e-5)  # CSV: 4 decimals
    assert list(g["events"]["type"]) == list(ref["event"])
    assert list(g["events"]["side"]) == list(ref["side"])


def test_gyro_map_equals_cli(cli, tmp_path):
    """The shipped gaitmap recording (two header rows, no time column, 204.8 Hz)
    read through its sensor map, as `gaitdyn gyro --map`; and by gaitdyn.analyze(map=...)."""
    rec = SRC / "data/examples/gaitmap-5047/imu_sample.csv"
    m = SRC / "examples/maps/gaitmap.json"
    cli("gyro", "--map", m, rec, "-o", tmp_path / "strides.csv", "--events", tmp_path / "events.csv")
    g = gaitdyn.gyro(rec, map=m, as_pandas=False)
    _same_events(g, _events_of(tmp_path / "events.csv"))
    assert g["rate_hz"] == pytest.approx(204.8)
    cli("analyze", "-q", "--no-report", "--map", m, rec, "-o", tmp_path / "cli")
    gaitdyn.analyze([rec], tmp_path / "py", map=m)
    for f in ("events.csv", "strides.csv"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f


MARPINO_MAP = SRC / "examples/maps/marpino.json"


def _marpino_map_without(tmp_path, segment):
    """examples/maps/marpino.json without both legs' `segment` sensors, as a file."""
    with open(MARPINO_MAP) as f:
        mj = json.load(f)
    for s in ("left_" + segment, "right_" + segment):
        del mj["sensors"][s]
    m = tmp_path / f"no_{segment}.json"
    m.write_text(json.dumps(mj))
    return m


def test_gyro_threads_and_hs_impact(data, cli, tmp_path):
    """A Marpino walk through examples/maps/marpino.json without its foot IMUs
    (each leg's events from its shank): 1 thread and the default give the
    same events; hs_impact=True equals `--hs-impact` and moves heel strikes."""
    rec = need(data / "marpino-walking-young/20180518_1.csv")
    m = _marpino_map_without(tmp_path, "foot")
    a = gaitdyn.gyro(rec, map=m, threads=1, as_pandas=False)
    b = gaitdyn.gyro(rec, map=m, as_pandas=False)
    for k in ("events", "strides"):  # bit for bit (NaN fields too)
        assert len(a[k]) == len(b[k]) > 3 and a[k].tobytes() == b[k].tobytes(), k
    cli("gyro", "--map", m, rec, "--hs-impact", "-o", tmp_path / "s.csv", "--events", tmp_path / "e.csv")
    h = gaitdyn.gyro(rec, map=m, hs_impact=True, as_pandas=False)
    _same_events(h, _events_of(tmp_path / "e.csv"))
    hs = lambda g: g["events"]["time_s"][g["events"]["type"] == "HS"]  # noqa: E731
    assert not np.array_equal(hs(h), hs(b))  # the impact moved the heel strikes


def test_gyro_events_from(data, cli, tmp_path):
    """The full Marpino map (thigh, shank and foot IMUs): the events come from
    the shanks (the heel strikes and mid-swings of the map without its feet;
    the toe-offs move halfway to the feet's, within the 0.15 s they are sought
    in); events_from="foot" takes the feet's, as `--events-from foot`, in
    gyro() and analyze()."""
    rec = need(data / "marpino-walking-young/20180518_1.csv")
    full, m = MARPINO_MAP, _marpino_map_without(tmp_path, "foot")
    a = gaitdyn.gyro(rec, map=full, as_pandas=False)
    b = gaitdyn.gyro(rec, map=m, as_pandas=False)
    ea, eb = a["events"], b["events"]
    assert len(ea) == len(eb) > 20 and list(ea["type"]) == list(eb["type"])
    to = ea["type"] == "TO"
    assert ea[~to].tobytes() == eb[~to].tobytes()
    d = np.abs(ea["time_s"][to] - eb["time_s"][to])
    assert (d > 0).sum() >= to.sum() - 1 and d.max() <= 0.075
    cli("gyro", "--map", full, rec, "--events-from", "foot", "-o", tmp_path / "s.csv",
        "--events", tmp_path / "e.csv")
    f = gaitdyn.gyro(rec, map=full, events_from="foot", as_pandas=False)
    _same_events(f, _events_of(tmp_path / "e.csv"))
    assert f["events"].tobytes() != a["events"].tobytes()
    cli("analyze", "-q", "--no-report", "--map", full, "--events-from", "foot", rec, "-o", tmp_path / "cli")
    gaitdyn.analyze([rec], tmp_path / "py", map=full, events_from="foot")
    for k in ("events.csv", "strides.csv"):
        assert (tmp_path / "py" / k).read_bytes() == (tmp_path / "cli" / k).read_bytes(), k
    for bad in ("knee", 2, None):
        with pytest.raises(gaitdyn.ArgumentError, match="events_from"):
            gaitdyn.gyro(rec, map=full, events_from=bad)


def test_gyro_notes(data, tmp_path):
    """The reader's notes come back as `notes`: a Marpino walk's half-rate left foot
    and repeated last row; with its left thigh's columns zeroed (a sensor not
    recording) the thigh is left out, as `gaitdyn gyro` notes it, and the right
    leg's events are unchanged."""
    rec = need(data / "marpino-walking-young/20180518_1.csv")
    a = gaitdyn.gyro(rec, map=MARPINO_MAP, as_pandas=False)
    assert "left_foot: 700 of 1400 samples repeat the previous one" in a["notes"]
    assert "right_foot: 1 repeated sample" in a["notes"] and "no data" not in a["notes"]
    lines = rec.read_text().splitlines()
    head = [c.strip() for c in lines[0].split(",")]
    dead = [i for i, c in enumerate(head) if c.endswith("_4") and c.startswith(("Acc_read", "Gyro_read"))]
    assert len(dead) == 6
    rows = [lines[0]]
    for ln in lines[1:]:
        f = ln.split(",")
        for i in dead:
            f[i] = "0"
        rows.append(",".join(f))
    zeroed = tmp_path / "no_left_thigh.csv"
    zeroed.write_text("\n".join(rows) + "\n")
    b = gaitdyn.gyro(zeroed, map=MARPINO_MAP, as_pandas=False)
    assert "left_thigh: no data (each of its 1400 rows the same: a sensor not recording): left out" in b["notes"]
    right = lambda g: g["events"][g["events"]["side"] == "right"]  # noqa: E731
    assert len(right(b)) > 10 and right(b).tobytes() == right(a).tobytes()
    assert b["toe_offs"]["left"] == "the foot's toe-off"


def test_gyro_toe_offs(data, cli, tmp_path):
    """toe_offs= picks what times the toe-offs, as `--toe-offs`: the events of
    gyro() and analyze() equal the CLI's for each choice; the heel strikes do
    not depend on it; other values raise ArgumentError."""
    rec = need(data / "marpino-walking-young/20180518_1.csv")
    full = MARPINO_MAP
    marker = {"knee": "the knee's flexion-rate peak", "foot": "the foot's toe-off",
              "shank": "the shank's pre-swing valley"}
    a = gaitdyn.gyro(rec, map=full, as_pandas=False)
    auto = a["events"]
    assert a["toe_offs"]["left"] == "the mean of the knee's flexion-rate peak and the foot's toe-off"
    for c in ("knee", "foot", "shank"):
        cli("gyro", "--map", full, rec, "--toe-offs", c, "-o", tmp_path / "s.csv", "--events", tmp_path / "e.csv")
        g = gaitdyn.gyro(rec, map=full, toe_offs=c, as_pandas=False)
        _same_events(g, _events_of(tmp_path / "e.csv"))
        hs = g["events"]["type"] != "TO"
        assert g["events"][hs].tobytes() == auto[auto["type"] != "TO"].tobytes(), c
        assert (g["events"]["time_s"][~hs] != auto["time_s"][auto["type"] == "TO"]).any(), c
        assert set(g["toe_offs"]) == {"left", "right"}
        assert g["toe_offs"]["left"] == g["toe_offs"]["right"] == marker[c], c
    cli("analyze", "-q", "--no-report", "--map", full, "--toe-offs", "foot", rec, "-o", tmp_path / "cli")
    gaitdyn.analyze([rec], tmp_path / "py", map=full, toe_offs="foot")
    for k in ("events.csv", "strides.csv"):
        assert (tmp_path / "py" / k).read_bytes() == (tmp_path / "cli" / k).read_bytes(), k
    for bad in ("valley", "Knee", 1, None):
        with pytest.raises(gaitdyn.ArgumentError, match="toe_offs"):
            gaitdyn.gyro(rec, map=full, toe_offs=bad)
        with pytest.raises(gaitdyn.ArgumentError, match="toe_offs"):
            gaitdyn.analyze([rec], tmp_path / "bad", map=full, toe_offs=bad)


def test_gyro_stride_length(data, cli, tmp_path):
    """Stride length and velocity as `gaitdyn gyro` writes them (4 decimals): from
    thigh and shank with height=, and from the foot IMUs (zero-velocity updates)
    through a map without the thighs, with no lengths given."""
    rec = need(data / "marpino-walking-young/20180518_1.csv")
    full, nothigh = MARPINO_MAP, _marpino_map_without(tmp_path, "thigh")
    for m, extra, kw in ((full, ["--height", "1.7"], {"height": 1.7}), (nothigh, [], {}),
                         (full, ["--thigh-length", "0.42", "--shank-length", "0.43"],
                          {"thigh_length": 0.42, "shank_length": 0.43})):
        cli("gyro", "-q", "--map", m, rec, *extra, "-o", tmp_path / "s.csv")
        ref = np.genfromtxt(tmp_path / "s.csv", delimiter=",", names=True, dtype=None, encoding="utf-8")
        st = gaitdyn.gyro(rec, map=m, as_pandas=False, **kw)["strides"]
        assert len(st) == len(ref) > 5
        for k in ("stride_length_m", "velocity_m_s"):
            assert np.isfinite(st[k]).sum() == np.isfinite(ref[k]).sum() >= 5, k
            assert np.allclose(st[k], ref[k], atol=6e-5, equal_nan=True), k
    # no lengths: the thigh and shank give none
    st = gaitdyn.gyro(rec, map=full, as_pandas=False)["strides"]
    assert np.isnan(st["stride_length_m"]).all()
    for bad in ({"height": 0}, {"height": -1.7}, {"height": "1.7"}, {"thigh_length": 0.4},
                {"height": 1.7, "shank_length": 0.4}):
        with pytest.raises(gaitdyn.ArgumentError, match="height|length"):
            gaitdyn.gyro(rec, map=full, **bad)


def test_gyro_xsens_map(tmp_path):
    """Xsens MT Manager exports (one per sensor, the CLI tests' generator) through
    examples/maps/xsens.json, as their directory and as files: the events of
    the same recording read as one CSV (the same samples; times on the
    exports' own clock)."""
    lib = SRC / "tests/cli/lib"
    subprocess.run(["bash", "-c", f'. "{lib}/xsens_export.sh" && awk -v dur=20 -v stand=3 -v unit=rad_s '
                    f'-f "{lib}/gyro_gen.awk" > walk.csv && export_xsens_all walk.csv exports'],
                   cwd=tmp_path, check=True)
    m = SRC / "examples/maps/xsens.json"
    ref = gaitdyn.gyro(tmp_path / "walk.csv", as_pandas=False)
    files = sorted((tmp_path / "exports").glob("*.txt"))
    assert len(files) == 4
    for rec in (tmp_path / "exports", files):
        g = gaitdyn.gyro(rec, map=m, as_pandas=False)
        e, r = g["events"], ref["events"]
        assert len(e) == len(r) > 20
        for k in ("index", "type", "side"):
            assert list(e[k]) == list(r[k]), k
        assert np.allclose(e["time_s"] - e["time_s"][0], r["time_s"] - r["time_s"][0], atol=1e-9)


def test_gyro_errors(tmp_path):
    with pytest.raises(gaitdyn.ArgumentError, match="rate"):
        gaitdyn.gyro({"left_shank": np.zeros(1000)})
    with pytest.raises(gaitdyn.ArgumentError, match="left_hand"):
        gaitdyn.gyro({"left_hand": np.zeros(1000)}, rate=100)
    with pytest.raises(gaitdyn.ArgumentError, match="walking|mid-swing|no "):
        gaitdyn.gyro({"left_shank": np.zeros((1000, 3))}, rate=100)
    f = tmp_path / "g.csv"
    f.write_text("time_s,left_shank_gyr_z_rpm\n0,1\n0.01,2\n")
    with pytest.raises(gaitdyn.Error, match="rpm"):
        gaitdyn.gyro(f)
    with pytest.raises(gaitdyn.Error, match="nomap.json"):
        gaitdyn.gyro(f, map=tmp_path / "nomap.json")
    with pytest.raises(gaitdyn.ArgumentError, match="threads"):
        gaitdyn.gyro(f, threads=0)
    with pytest.raises(gaitdyn.ArgumentError, match="map and hs_impact"):
        gaitdyn.gyro({"left_shank": np.zeros(1000)}, rate=100, hs_impact=True)


# ---------------------------------------------------------------- analyze and kinetics

def test_analyze_equals_cli(data, cli, tmp_path):
    """subject01's IK file with its forces (strides from the contacts)."""
    d = data / "opensim-gait2354-subject01"
    ik = need(d / "OutputReference/subject01_walk1_ik.mot")
    grf = need(d / "subject01_walk1_grf.xml")
    cli("analyze", "-q", "--no-report", ik, "--grf", grf, "--mass", 72.6, "--height", 1.80,
        "-o", tmp_path / "cli")
    r = gaitdyn.analyze([ik], tmp_path / "py", mass=72.6, height=1.80, grf=grf)
    assert r["n_inputs"] == 1 and r["n_strides"]["left"] >= 1 and r["n_strides"]["right"] >= 1
    csvs = sorted(p.name for p in (tmp_path / "cli").glob("*.csv"))
    assert sorted(p.name for p in (tmp_path / "py").glob("*.csv")) == csvs
    assert "timeseries.csv" in csvs and "strides.csv" in csvs
    for f in csvs:
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    with open(tmp_path / "cli" / "summary.json") as f:
        ref = json.load(f)
    assert r["summary"]["legs"] == ref["legs"]


def test_analyze_errors(tmp_path):
    f = tmp_path / "bad.csv"
    f.write_text("time_s,hip_flexion_deg,knee_flexion_deg\n0,1,nan\n")
    with pytest.raises(gaitdyn.Error, match="bad.csv"):
        gaitdyn.analyze([f], tmp_path / "out")
    with pytest.raises(gaitdyn.ArgumentError, match="age_group"):
        gaitdyn.analyze([f], tmp_path / "out", age_group="40")
    with pytest.raises(gaitdyn.ArgumentError, match="go together"):
        gaitdyn.analyze([f], tmp_path / "out", mass=70)


def test_kinetics_equals_cli(data, cli, tmp_path):
    """GTK subject 7: markers and the table's own force-plate columns through
    the three-segment model; the CLI writes the valid stretch with 17
    digits, so the numbers must agree bit for bit."""
    raw = need(data / "gtk-leg2d-treadmill-subject7/rawdata.txt")
    cli("inverse", "--mass", 77, raw, "-o", tmp_path / "k.csv")
    ref = gaitdyn.read_table(tmp_path / "k.csv", empty_nan=True)
    k = gaitdyn.kinetics(raw, body_mass=77)
    sl = slice(k["first"], k["last"] + 1)
    assert ref.nrows == k["last"] - k["first"] + 1 == 301
    assert np.array_equal(k["time_s"][sl], ref["time_s"])
    for j, name in (("hip", "hip_flexion"), ("knee", "knee_flexion"),
                    ("ankle", "ankle_plantarflexion")):
        assert np.array_equal(k[f"{j}_moment_Nm"][sl], ref[f"{name}_moment_Nm"]), j
        assert np.array_equal(k[f"{j}_power_W_kg"][sl], ref[f"{name}_power_W_per_kg"]), j
    assert np.array_equal(k["contact"][sl], ref["contact"])
    assert k["contact"][sl].sum() == 199
    with pytest.raises(gaitdyn.ArgumentError, match="body_mass"):
        gaitdyn.kinetics(raw)


# ---------------------------------------------------------------- simulate

def test_simulate_equals_cli_and_conserves_energy(cli, tmp_path):
    """A passive swing (no damper, no torque): the CLI's trajectory bit for
    bit, and kinetic + potential energy constant to the integrator's
    tolerance."""
    m = gaitdyn.Model.from_anthropometry(mass=72.6, height=1.80)
    cli("simulate", "--mass", 72.6, "--height", 1.80, "--thigh-deg", 30, "--shank-deg", -10,
        "--duration", 0.5, "-o", tmp_path / "sim.csv")
    ref = gaitdyn.read_table(tmp_path / "sim.csv")
    r = gaitdyn.simulate(m, 30 * DEG, -10 * DEG, duration=0.5)
    assert len(r) == ref.nrows == 501 and r.base is not None  # a view, no copy
    assert np.array_equal(r["time_s"], ref["time_s"])
    assert np.array_equal(r["q_rad"][:, 0], ref["thigh_angle_rad"])
    assert np.array_equal(r["qd_rad_s"][:, 1], ref["shank_velocity_rad_s"])
    e = r["energy_J"].sum(axis=1)
    assert np.abs(e - e[0]).max() < 1e-7 * abs(e[0])
    with pytest.raises(gaitdyn.ArgumentError, match="rk4"):
        gaitdyn.simulate(m, 0.1, 0.0, method="rk4")
    with pytest.raises(gaitdyn.ArgumentError):
        gaitdyn.simulate(m, 0.1, 0.0, duration=-1)
