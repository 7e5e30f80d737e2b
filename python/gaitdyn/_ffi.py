# SPDX-License-Identifier: GPL-3.0-or-later
"""The compiled binding, the library's errors as exceptions, and numpy views
of library-owned memory (no copies)."""
from collections.abc import Mapping

import numpy as np

from ._gaitdyn_cffi import ffi, lib

ERR_SIZE = 1024


class Error(Exception):
    """A gaitdyn library error. ``status`` is the gdStatus name (e.g.
    "GD_ERR_FORMAT"), ``code`` its number; the message is the library's
    (file, line, column and what was expected, where it applies)."""

    def __init__(self, message, status="GD_ERR_ARG", code=None):
        super().__init__(message)
        self.status = status
        self.code = code


class ArgumentError(Error, ValueError):
    """Invalid argument or settings (GD_ERR_ARG, GD_ERR_MODEL, GD_ERR_DOMAIN,
    GD_ERR_NONFINITE, GD_ERR_NODATA, GD_ERR_UNITS)."""


class FileError(Error, OSError):
    """A file could not be read or written (GD_ERR_IO)."""


class FormatError(Error, ValueError):
    """A file's content is malformed, truncated or unsupported
    (GD_ERR_FORMAT, GD_ERR_UNSUPPORTED)."""


_CLASSES = {"GD_ERR_IO": FileError, "GD_ERR_FORMAT": FormatError,
            "GD_ERR_UNSUPPORTED": FormatError, "GD_ERR_NOMEM": Error,
            "GD_ERR_SINGULAR": Error, "GD_ERR_WORKSPACE": Error}
_NAMES = {getattr(lib, n): n for n in dir(lib) if n.startswith("GD_ERR_") or n == "GD_OK"}


def errbuf():
    """A fresh error-message buffer for a library call."""
    return ffi.new("char[]", ERR_SIZE)


def check(status, err=None, what=None):
    """Raise the Error subclass of a non-zero gdStatus with the library's
    message (err buffer), or its status text when the buffer is empty."""
    if status == lib.GD_OK:
        return
    name = _NAMES.get(status, "GD_ERR_ARG")
    msg = ffi.string(err).decode("utf-8", "replace") if err is not None else ""
    if not msg:
        msg = ffi.string(lib.gd_status_str(status)).decode()
    if what:
        msg = f"{what}: {msg}"
    raise _CLASSES.get(name, ArgumentError)(msg, name, int(status))


def threads_arg(threads):
    """A threads= argument (a CSV's parsing threads): a whole number 1..64."""
    if isinstance(threads, bool) or int(threads) != threads or not 1 <= threads <= 64:
        raise ArgumentError(f"threads: expected a whole number from 1 to 64, got {threads!r}")
    return int(threads)


_EVENTS_FROM = {"shank": 1, "foot": 2}  # GD_SHANK, GD_FOOT (gyro/gait.h)


def events_from_arg(events_from):
    """An events_from= argument: "shank" or "foot", as GD_SHANK / GD_FOOT."""
    if not isinstance(events_from, str) or events_from not in _EVENTS_FROM:
        raise ArgumentError(f"events_from: expected 'shank' or 'foot', got {events_from!r}")
    return _EVENTS_FROM[events_from]


def toe_offs_arg(toe_offs):
    """A toe_offs= argument: "auto", "shank", "knee" or "foot", as a gdToeOffs (gyro/gait.h)."""
    v = lib.gd_gait_toe_offs_parse(toe_offs.encode()) if isinstance(toe_offs, str) else -1
    if v < 0:
        raise ArgumentError(f"toe_offs: expected 'auto', 'shank', 'knee' or 'foot', got {toe_offs!r}")
    return v


def defaults(ctype, name):
    """A new ctype* holding a copy of the library's default-settings global
    `name` (copied as bytes: the struct may have members not declared here)."""
    p, value = ffi.new(ctype + "*"), getattr(lib, name)
    ffi.memmove(p, ffi.addressof(value), ffi.sizeof(ctype))
    return p


def text(p):
    """A C string (NULL: "") as str."""
    return ffi.string(p).decode("utf-8", "replace") if p != ffi.NULL else ""


_DTYPES = {}


def view(ptr, shape, owner, dtype=np.float64, keeper=None):
    """numpy array over library-owned values at ptr (no copy); the array
    keeps owner (the cffi object whose destructor frees them) alive. A NULL
    pointer or zero size gives an empty array. keeper: a one-argument
    callable that references owner (made here when None; a Result passes
    its own, shared by its views)."""
    dt = _DTYPES.get(dtype)
    if dt is None:
        dt = _DTYPES[dtype] = np.dtype(dtype)
    if shape.__class__ is int:
        count = shape
    else:
        count = 1
        for d in shape:
            count *= d
    if count == 0 or ptr == ffi.NULL:
        return np.zeros(shape, dtype=dt)
    if keeper is None:
        keeper = _keeper(owner)
    # the gc'd pointer's destructor references owner, the buffer the pointer,
    # the array the buffer: the result lives as long as any view of it
    a = np.frombuffer(ffi.buffer(ffi.gc(ptr, keeper), count * dt.itemsize), dt)
    return a if shape.__class__ is int else a.reshape(shape)


def _keeper(owner):
    return lambda _p: owner


class Result(Mapping):
    """A read-only dict of a library result: numpy views of its arrays (no
    copy), each made on first access, and plain values. keys(), items(),
    dict(r) work as for a dict."""

    __slots__ = ("_owner", "_fields", "_values", "_n", "_keeper")

    def __init__(self, owner, fields, values, n=None):
        self._owner = owner    # the cffi result (freed when the last view goes)
        # {key: (C member name, index or None, shape (None: n), dtype)}, or
        # {key: (callable(owner), None, None, None)} for a value made on access
        self._fields = fields
        self._values = values  # {key: value} of the plain entries (and the cache)
        self._n = n
        self._keeper = None

    def __getitem__(self, key):
        try:
            return self._values[key]
        except KeyError:
            member, index, shape, dtype = self._fields[key]
            if dtype is None:
                v = member(self._owner)
            else:
                ptr = getattr(self._owner, member)
                if index is not None:
                    ptr = ptr[index]
                if self._keeper is None:
                    self._keeper = _keeper(self._owner)
                v = view(ptr, self._n if shape is None else shape, self._owner, dtype,
                         self._keeper)
            self._values[key] = v
            return v

    def __iter__(self):
        yield from self._fields
        yield from (k for k in self._values if k not in self._fields)

    def __len__(self):
        return len(self._fields) + sum(1 for k in self._values if k not in self._fields)

    def __repr__(self):
        return f"Result({', '.join(self)})"


def as_doubles(x, name, n=None):
    """x as a C-contiguous float64 numpy array (no copy when it already is)
    and its cffi pointer. Raises ArgumentError for a shape that is not 1-D or
    a length other than n, or values that are not numbers."""
    try:
        a = np.ascontiguousarray(x, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ArgumentError(f"{name}: expected numbers ({e})") from None
    if a.ndim == 0:
        a = a.reshape(1)
    if a.ndim != 1:
        raise ArgumentError(f"{name}: expected a 1-D array, got shape {a.shape}")
    if n is not None and a.shape[0] != n:
        raise ArgumentError(f"{name}: expected {n} samples, got {a.shape[0]}")
    return a, ffi.from_buffer("double[]", a)


def path_bytes(p):
    """A path (str, bytes or os.PathLike) as bytes for the library."""
    import os
    return os.fsencode(p)
