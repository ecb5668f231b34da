"""Throughput and memory of prp3lib.inverse_dynamics on one core.

Usage (from the repository root)::

    .venv/bin/python benchmarks/bench_inverse_dynamics.py [--sizes 1e3 1e4 1e5 1e6] [--loop 2000]

For each number N of time samples of the motion
``CosineTrajectory(x_amp=0.01, y_amp=0.025, phi_amp=pi/12)`` on [0, 3] s it
prints, from one run:

* samples/s of ``inverse_dynamics`` (default ``method="planar"``, kinematics
  included), best of several repeats timed with ``time.perf_counter``;
* samples/s of ``method="matrix"`` (the paper's 3x3 recursions);
* samples/s of a per-sample Python loop over the same code path
  (``inverse_dynamics`` called with a one-sample ``t`` for each of ``--loop``
  samples; the same for every N);
* samples/s of ``prp3lib.newton_euler.newton_euler`` ("n/a" if it cannot be
  imported);
* the peak memory per sample of one ``inverse_dynamics`` call, traced with
  ``tracemalloc`` (bytes/sample, results included);
* the ratios vectorised / loop and planar / Newton-Euler.

A markdown table for the README follows. The BLAS/OpenMP pools are limited to
one thread before numpy is imported; the code itself is single-threaded.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import gc  # noqa: E402
import math  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402

import numpy as np  # noqa: E402

from prp3lib import CosineTrajectory, Robot, inverse_dynamics  # noqa: E402

try:
    from prp3lib.newton_euler import newton_euler
except Exception as exc:  # noqa: BLE001 - another engineer's module may be missing or broken
    newton_euler = None
    NE_ERROR = f"{type(exc).__name__}: {exc}"
else:
    NE_ERROR = None

ROBOT = Robot()
TRAJ = CosineTrajectory(x_amp=0.01, y_amp=0.025, phi_amp=math.pi / 12)
DURATION = 3.0


def best_time(fn, *, min_repeats=3, max_repeats=15, budget=2.0):
    """Best wall time of ``fn()`` over repeats: at least ``min_repeats`` unless one run exceeds
    the budget, at most ``max_repeats``, stopping once ``budget`` seconds have been spent."""
    best, spent, k = math.inf, 0.0, 0
    while k < max_repeats:
        gc.collect()
        t0 = time.perf_counter()
        fn()
        dt = time.perf_counter() - t0
        best, spent, k = min(best, dt), spent + dt, k + 1
        if spent > budget and (k >= min_repeats or dt > budget / 2):
            break
    return best


def peak_bytes(fn):
    """Peak traced memory (bytes) during ``fn()``, above what was allocated before."""
    gc.collect()
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    out = fn()
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    del out
    return peak


def loop_rate(n):
    """Samples/s of inverse_dynamics called once per sample."""
    t = np.linspace(0.0, DURATION, n)
    samples = [t[k:k + 1] for k in range(n)]

    def run():
        for tk in samples:
            inverse_dynamics(ROBOT, TRAJ, tk)

    return n / best_time(run, min_repeats=2, max_repeats=3, budget=3.0)


def fmt_rate(r):
    return "n/a" if r is None else f"{r:,.0f}"


def fmt_ratio(a, b):
    return "n/a" if a is None or b is None else f"{a / b:,.1f}x"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e3, 1e4, 1e5, 1e6],
                    help="numbers of time samples (default 1e3 1e4 1e5 1e6)")
    ap.add_argument("--loop", type=int, default=2000, help="samples of the per-sample loop (2000)")
    ap.add_argument("--slow-max-n", type=float, default=math.inf,
                    help="largest N for the slow routes (matrix, Newton-Euler); default: all")
    args = ap.parse_args(argv)
    sizes = [int(round(s)) for s in args.sizes]

    cmd = " ".join([os.path.relpath(sys.executable)] + [os.path.relpath(sys.argv[0])] + sys.argv[1:])
    print(f"command: {cmd}")
    print(f"python {platform.python_version()}, numpy {np.__version__}, {platform.machine()}, "
          f"OMP/OPENBLAS/MKL_NUM_THREADS=1")
    print(f"motion: {TRAJ!r} on [0, {DURATION}] s, robot: {ROBOT}")
    if NE_ERROR:
        print(f"newton_euler unavailable ({NE_ERROR}): printed as n/a")

    loop = loop_rate(args.loop)
    print(f"per-sample loop ({args.loop} calls of inverse_dynamics with a 1-sample t): "
          f"{loop:,.0f} samples/s")
    print()
    head = (f"{'N':>9} {'planar /s':>13} {'matrix /s':>11} {'loop /s':>9} {'Newton-Euler /s':>16} "
            f"{'peak B/sample':>14} {'planar/loop':>12} {'planar/NE':>10} {'planar/matrix':>14}")
    print(head)
    rows = []
    for n in sizes:
        t = np.linspace(0.0, DURATION, n)
        inverse_dynamics(ROBOT, TRAJ, t)                       # warm up
        planar = n / best_time(lambda: inverse_dynamics(ROBOT, TRAJ, t))
        slow = n <= args.slow_max_n
        matrix = n / best_time(lambda: inverse_dynamics(ROBOT, TRAJ, t, method="matrix"),
                               min_repeats=1, max_repeats=5) if slow else None
        ne = None
        if newton_euler is not None and slow:
            try:
                ne = n / best_time(lambda: newton_euler(ROBOT, TRAJ, t), min_repeats=1, max_repeats=5)
            except Exception as exc:  # noqa: BLE001
                print(f"newton_euler failed at N = {n}: {type(exc).__name__}: {exc}")
        mem = peak_bytes(lambda: inverse_dynamics(ROBOT, TRAJ, t)) / n
        row = dict(n=n, planar=planar, matrix=matrix, loop=loop, ne=ne, mem=mem)
        rows.append(row)
        print(f"{n:>9,} {fmt_rate(planar):>13} {fmt_rate(matrix):>11} {fmt_rate(loop):>9} "
              f"{fmt_rate(ne):>16} {mem:>14,.0f} {fmt_ratio(planar, loop):>12} "
              f"{fmt_ratio(planar, ne):>10} {fmt_ratio(planar, matrix):>14}", flush=True)

    print()
    print("Markdown (for the README):")
    print()
    print("| N samples | `inverse_dynamics` (samples/s) | `method=\"matrix\"` (samples/s) "
          "| per-sample loop (samples/s) | `newton_euler` (samples/s) | peak memory (B/sample) "
          "| vectorised / loop | planar / Newton-Euler |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print(f"| {r['n']:,} | {fmt_rate(r['planar'])} | {fmt_rate(r['matrix'])} | "
              f"{fmt_rate(r['loop'])} | {fmt_rate(r['ne'])} | {r['mem']:,.0f} | "
              f"{fmt_ratio(r['planar'], r['loop'])} | {fmt_ratio(r['planar'], r['ne'])} |")
    print()
    print(f"Measured with `{cmd}` (one core, best of repeats; "
          f"loop = {args.loop} one-sample calls).")


if __name__ == "__main__":
    main()
