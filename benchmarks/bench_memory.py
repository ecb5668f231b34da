"""Peak memory per sample of inverse_dynamics and newton_euler, traced with tracemalloc.

Usage (from the repository root)::

    .venv/bin/python benchmarks/bench_memory.py [--sizes 1e4 1e5 1e6]

For each N it runs one call of each on ``CosineTrajectory(x_amp=0.01,
y_amp=0.025, phi_amp=pi/12)`` over N samples of [0, 3] s and prints the peak
of traced allocations during the call above what was allocated before, per
sample (results included), and the wall time of that (traced, so slower) call.
Target: at most 1 kB a sample for both at N = 1e6.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import gc  # noqa: E402
import math  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402

import numpy as np  # noqa: E402

from prp3lib import CosineTrajectory, Robot, inverse_dynamics  # noqa: E402
from prp3lib.newton_euler import newton_euler  # noqa: E402

TRAJ = CosineTrajectory(x_amp=0.01, y_amp=0.025, phi_amp=math.pi / 12)


def peak_per_sample(fn, t):
    gc.collect()
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    t0 = time.perf_counter()
    out = fn(Robot(), TRAJ, t)
    dt = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    del out
    return peak / t.shape[0], dt


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e4, 1e5, 1e6])
    args = ap.parse_args(argv)
    print(f"command: {' '.join([os.path.relpath(sys.executable), *sys.argv])}")
    print(f"{'N':>10} {'inverse_dynamics B/sample':>26} {'newton_euler B/sample':>22} {'NE time (s)':>12}")
    rows = []
    for n in (int(round(s)) for s in args.sizes):
        t = np.linspace(0.0, 3.0, n)
        vw, _ = peak_per_sample(inverse_dynamics, t)
        ne, dt = peak_per_sample(newton_euler, t)
        rows.append((n, vw, ne))
        print(f"{n:>10,} {vw:>26,.0f} {ne:>22,.0f} {dt:>12.2f}", flush=True)
    print()
    print("| N samples | `inverse_dynamics` peak (B/sample) | `newton_euler` peak (B/sample) |")
    print("|---:|---:|---:|")
    for n, vw, ne in rows:
        print(f"| {n:,} | {vw:,.0f} | {ne:,.0f} |")


if __name__ == "__main__":
    main()
