"""Throughput of inverse_dynamics against a reference checkout, alternating runs in one session.

Usage (from the repository root)::

    git -C /path/to/repo worktree add /tmp/ref <commit>      # the reference, read-only
    .venv/bin/python benchmarks/bench_against_ref.py /tmp/ref/src [--n 1e5] [--rounds 7]

Each round runs one fresh interpreter with this checkout's ``src`` and one with
the reference ``src`` (in alternating order), each timing
``inverse_dynamics(Robot(), CosineTrajectory(x_amp=0.01, y_amp=0.025,
phi_amp=pi/12), linspace(0, 3, N))`` as the best of several repeats. It prints
every round, the median samples/s of each side and their ratio (this / reference),
the ratio of the best runs and the median of the per-round ratios (the machine's
load changes from round to round; the paired ratio and the best runs are the
steadiest figures on a shared machine).
The BLAS/OpenMP pools are limited to one thread. ``--clock cpu`` times the
children's CPU time instead of the wall clock (the time a process waits for a
core on a loaded machine then does not count).
"""

import argparse
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OWN_SRC = os.path.join(os.path.dirname(HERE), "src")

CHILD = r"""
import gc, math, sys, time
import numpy as np
import prp3lib
from prp3lib import CosineTrajectory, Robot, inverse_dynamics
n, repeats = int(float(sys.argv[1])), int(sys.argv[2])
clock = time.process_time if sys.argv[3] == "cpu" else time.perf_counter
robot, traj = Robot(), CosineTrajectory(x_amp=0.01, y_amp=0.025, phi_amp=math.pi / 12)
t = np.linspace(0.0, 3.0, n)
inverse_dynamics(robot, traj, t)
best = math.inf
for _ in range(repeats):
    gc.collect()
    t0 = clock()
    inverse_dynamics(robot, traj, t)
    best = min(best, clock() - t0)
print(n / best, prp3lib.__file__)
"""


def rate(src, n, repeats, clock="wall"):
    env = dict(os.environ, PYTHONPATH=src, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1",
               MKL_NUM_THREADS="1")
    out = subprocess.run([sys.executable, "-c", CHILD, str(n), str(repeats), clock], env=env,
                         check=True, capture_output=True, text=True).stdout.split()
    return float(out[0]), out[1]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ref_src", help="the reference checkout's src directory")
    ap.add_argument("--n", type=float, default=1e5, help="time samples (1e5)")
    ap.add_argument("--rounds", type=int, default=7, help="alternating rounds (7)")
    ap.add_argument("--repeats", type=int, default=15, help="timed calls per run, best kept (15)")
    ap.add_argument("--clock", choices=("wall", "cpu"), default="wall",
                    help="wall time, or the process's CPU time (steadier on a loaded machine)")
    args = ap.parse_args(argv)
    n = int(args.n)
    sides = {"this": OWN_SRC, "reference": os.path.abspath(args.ref_src)}
    rates = {k: [] for k in sides}
    print(f"command: {' '.join([os.path.relpath(sys.executable), *sys.argv])}")
    print(f"N = {n:,}, {args.rounds} rounds, best of {args.repeats} calls per run")
    for r in range(args.rounds):
        order = ("this", "reference") if r % 2 == 0 else ("reference", "this")
        line = []
        for side in order:
            v, path = rate(sides[side], n, args.repeats, args.clock)
            if r == 0:
                print(f"  {side}: {path}")
            rates[side].append(v)
            line.append(f"{side} {v:,.0f}/s")
        print(f"round {r + 1}: " + ", ".join(line), flush=True)
    med = {k: statistics.median(v) for k, v in rates.items()}
    best = {k: max(v) for k, v in rates.items()}
    paired = statistics.median(a / b for a, b in zip(rates["this"], rates["reference"]))
    print(f"median samples/s: this {med['this']:,.0f}, reference {med['reference']:,.0f}; "
          f"ratio this/reference = {med['this'] / med['reference']:.3f}")
    print(f"best samples/s: this {best['this']:,.0f}, reference {best['reference']:,.0f}; "
          f"ratio {best['this'] / best['reference']:.3f}; median of the per-round ratios "
          f"{paired:.3f}")


if __name__ == "__main__":
    main()
