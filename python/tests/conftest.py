# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures: the data sets (GAITDYN_DATA or GD_SHARED_DATA_DIR, else
../shared/data beside the source tree, as the C tests) and the gaitdyn
command (GAITDYN_CLI, else <build>/cli/gaitdyn beside the imported package)."""
import os
import pathlib
import subprocess

import pytest

import gaitdyn

SRC = pathlib.Path(__file__).resolve().parents[2]


def _data_dir():
    for env in ("GAITDYN_DATA", "GD_SHARED_DATA_DIR"):
        if os.environ.get(env):
            return pathlib.Path(os.environ[env])
    return SRC.parent / "shared" / "data"


@pytest.fixture(scope="session")
def data():
    d = _data_dir()
    if not d.is_dir():
        pytest.skip(f"shared data not found at {d} (set GAITDYN_DATA)")
    return d


def need(path):
    """Skip the test with a clear message when a data file is absent."""
    if not pathlib.Path(path).exists():
        pytest.skip(f"data file absent: {path}")
    return path


@pytest.fixture(scope="session")
def cli():
    exe = os.environ.get("GAITDYN_CLI")
    if not exe:
        exe = pathlib.Path(gaitdyn.__file__).resolve().parents[2] / "cli" / "gaitdyn"
    exe = pathlib.Path(exe)
    if not exe.is_file():
        pytest.skip(f"gaitdyn command not found at {exe} (set GAITDYN_CLI)")

    def run(*args, cwd=None):
        r = subprocess.run([str(exe), *map(str, args)], cwd=cwd, capture_output=True, text=True)
        if r.returncode != 0:
            raise AssertionError(f"gaitdyn {' '.join(map(str, args))} failed ({r.returncode}): "
                                 f"{r.stderr}")
        return r
    run.path = exe
    return run
