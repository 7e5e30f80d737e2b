# SPDX-License-Identifier: GPL-3.0-or-later
"""Benchmarks of the Python package.

1. Binding overhead of gaitdyn.inverse against the bare C call
   (lib.gd_trial_inverse through cffi with the arrays, settings and result
   prepared beforehand: the library's work plus cffi's call), for 5 samples
   (the smallest trial) and 1 M samples; median of repeated calls.
2. Cohort throughput: N copies (symlinks) of subject01's IK file through
   gaitdyn.cohort on a warm LocalCluster of 1 and 2 single-threaded worker
   processes (trials/s; cluster start-up excluded and reported apart).

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_binding.py [--data DIR] [--trials N]
"""
import argparse
import os
import pathlib
import statistics
import tempfile
import time

import numpy as np

import gaitdyn
from gaitdyn import cohort
from gaitdyn._ffi import defaults, errbuf, ffi, lib


def _median_time(fn, reps):
    ts = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def bench_inverse(n, reps):
    m = gaitdyn.Model.preset("paper")
    rate = 1000.0
    t = np.arange(n) / rate
    qt, qs = 0.3 * np.sin(2 * np.pi * t), 0.5 * np.sin(2 * np.pi * t + 1)
    s = defaults("gdTrialSettings", "gd_trial_default_settings")
    err = errbuf()
    pt, pqt, pqs = (ffi.cast("double*", ffi.from_buffer(a)) for a in (t, qt, qs))
    res = ffi.new("gdTrial*")

    def c_call():
        lib.gd_trial_inverse(res, m._m, s, n, pt, pqt, pqs, ffi.NULL, err, len(err))
        lib.gd_trial_free(res)

    def py_call():
        gaitdyn.inverse(m, qt, qs, time=t)

    def py_call_read():  # and read two result arrays
        r = gaitdyn.inverse(m, qt, qs, time=t)
        return r["hip_torque_Nm"], r["knee_torque_Nm"]

    c_call(), py_call(), py_call_read()  # warm
    return (_median_time(c_call, reps), _median_time(py_call, reps),
            _median_time(py_call_read, reps))


def bench_cohort(data, ntrials, workers):
    from dask.distributed import Client, LocalCluster
    ik = data / "opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"
    with tempfile.TemporaryDirectory() as tmp:
        d = pathlib.Path(tmp) / "trials"
        d.mkdir()
        for i in range(ntrials):
            os.symlink(ik, d / f"ik{i:03d}.mot")
        t0 = time.perf_counter()
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
        client.run(lambda: __import__("gaitdyn"))  # warm: the package imported everywhere
        startup = time.perf_counter() - t0
        try:
            r = cohort.run_cohort([str(d)], str(pathlib.Path(tmp) / "c.csv"),
                                  scheduler=cluster.scheduler_address,
                                  options={"mass": 72.6, "height": 1.80}, progress=False)
        finally:
            client.close()
            cluster.close()
        assert not r["failed"] and r["ran"] == ntrials
        return r["seconds"], startup


def main():
    p = argparse.ArgumentParser()
    src = pathlib.Path(__file__).resolve().parents[2]
    p.add_argument("--data", default=os.environ.get("GAITDYN_DATA", src.parent / "shared/data"))
    p.add_argument("--trials", type=int, default=24)
    a = p.parse_args()
    for n, reps in ((5, 20000), (1_000_000, 9)):
        tc, tp, tr = bench_inverse(n, reps)
        print(f"inverse n={n}: C call {tc * 1e6:.2f} us, gaitdyn.inverse {tp * 1e6:.2f} us "
              f"(overhead {(tp - tc) * 1e6:.2f} us), with two result arrays read "
              f"{tr * 1e6:.2f} us (overhead {(tr - tc) * 1e6:.2f} us)")
    data = pathlib.Path(a.data)
    if not (data / "opensim-gait2354-subject01").is_dir():
        print(f"cohort: skipped (no data at {data})")
        return
    rates = {}
    for w in (1, 2):
        sec, startup = bench_cohort(data, a.trials, w)
        rates[w] = a.trials / sec
        print(f"cohort: {a.trials} trials of subject01_walk1_ik.mot, {w} worker(s): {sec:.2f} s, "
              f"{rates[w]:.1f} trials/s (cluster start-up {startup:.1f} s, not counted)")
    print(f"cohort scaling 2 vs 1 worker: {rates[2] / rates[1]:.2f}x on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
