# SPDX-License-Identifier: GPL-3.0-or-later
"""Tables of time series (gdTable: CSV, .mot/.sto, .trc, C3D markers) and
C3D files (include/gaitdyn/io/io.h, c3d.h)."""
import numpy as np

from ._ffi import check, defaults, errbuf, ffi, lib, path_bytes, text, view


class Table:
    """Named float64 columns of equal length with a unit per column.

    columns: {name: numpy array} (views of the library's table, no copy);
    units: {name: unit suffix, e.g. "deg", "mm", "" when unknown};
    meta: {key: value} from the file header; source: the path; warning: the
    reader's non-fatal remark ("" when none). t["name"] is a column;
    to_pandas() gives a DataFrame (pandas needed)."""

    def __init__(self, owner):
        t = owner[0]
        self.nrows, self.source, self.warning = t.nrows, text(t.source), text(t.warning)
        self.columns, self.units, self.meta = {}, {}, {}
        for i in range(t.ncols):
            c = t.col[i]
            name = text(c.name)
            self.columns[name] = view(c.v, t.nrows, owner)
            self.units[name] = text(lib.gd_unit_suffix(c.unit))
        for i in range(t.nmeta):
            self.meta[text(t.meta[i].key)] = text(t.meta[i].value)
        self._owner = owner

    names = property(lambda self: list(self.columns))

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    def __len__(self):
        return self.nrows

    def to_pandas(self):
        """The table as a pandas DataFrame (columns copied)."""
        import pandas as pd
        return pd.DataFrame({k: np.array(v) for k, v in self.columns.items()})

    def __repr__(self):
        return f"Table({self.source!r}, {self.nrows} rows, {len(self.columns)} columns)"


def _table_owner(pp):
    return ffi.gc(pp, lambda p: lib.gd_table_free(p[0]))


def read_table(path, empty_nan=False, allow_nonfinite=False, header_rows=1, delimiter=None):
    """Read a CSV, OpenSim .mot/.sto, .trc or C3D (marker trajectories)
    file by its extension (gd_io_read) into a Table. Values in the file's
    units (the units dict says which; nothing converted). CSV only:
    empty_nan reads empty fields as NaN (else they are an error naming line
    and column); allow_nonfinite reads "nan"/"inf" fields (else an
    error); header_rows rows of column names (joined with '_');
    delimiter ',', '\\t' or ';' (None: detected)."""
    opt = defaults("gdCsvOptions", "gd_csv_default_options")
    opt.empty = lib.GD_CSV_EMPTY_NAN if empty_nan else lib.GD_CSV_EMPTY_ERROR
    opt.allow_nonfinite = int(bool(allow_nonfinite))
    opt.header_rows = int(header_rows)
    if delimiter is not None:
        opt.delim = delimiter.encode()
    pp, err = ffi.new("gdTable**"), errbuf()
    st = lib.gd_io_read(path_bytes(path), lib.GD_FORMAT_AUTO, opt, pp, err, len(err))
    owner = _table_owner(pp)
    check(st, err)
    return Table(owner)


class C3d:
    """A C3D file: points (Table of frame, time_s, LABEL_x_<unit>...: the
    marker trajectories, invalid samples NaN), point_rate / analog_rate (Hz),
    start_time (s), point_units, analog (n x channels float64 array in each
    channel's ANALOG:UNITS), analog_labels, analog_units, events (list of
    (label, context, time s)), body_mass (kg, NaN when the file has none),
    warnings (what the reader repaired)."""

    def __repr__(self):
        return (f"C3d({self.points.source!r}, {self.points.nrows} frames at "
                f"{self.point_rate} Hz, {len(self.analog_labels)} analog channels)")


def read_c3d(path, markers_only=True):
    """Open a C3D file (gd_c3d_open) and read its points, analog channels,
    events and body mass into a C3d. markers_only leaves out the Plug-in
    Gait outputs stored as points (angles, forces, moments, powers)."""
    pc, err = ffi.new("gdC3d**"), errbuf()
    st = lib.gd_c3d_open(pc, path_bytes(path), err, len(err))
    if st != lib.GD_OK:
        check(st, err)
    c = ffi.gc(pc[0], lib.gd_c3d_close)
    info = lib.gd_c3d_info(c)
    r = C3d()
    pp = ffi.new("gdTable**")
    st = lib.gd_c3d_points_table(c, int(bool(markers_only)), pp, err, len(err))
    owner = _table_owner(pp)
    check(st, err)
    r.points = Table(owner)
    r.point_rate, r.analog_rate, r.start_time = info.point_rate, info.analog_rate, info.start_time
    r.point_units, r.warnings = text(info.point_units), text(lib.gd_c3d_warnings(c))
    na = info.analog_count
    r.analog_labels = [text(lib.gd_c3d_analog_label(c, i)) for i in range(na)]
    r.analog_units = [text(lib.gd_c3d_analog_units(c, i)) for i in range(na)]
    ns = info.frame_count * info.analog_per_frame
    r.analog = np.empty((ns, na), dtype=np.float64)
    if ns and na:
        check(lib.gd_c3d_read_analog(c, 0, ns, ffi.cast("double*", ffi.from_buffer(r.analog))))
    r.events = []
    ev = ffi.new("gdC3dEvent*")
    for i in range(info.event_count):
        check(lib.gd_c3d_event(c, i, ev))
        r.events.append((text(ev.label), text(ev.context), ev.time))
    r.body_mass = lib.gd_c3d_body_mass(c)
    return r
