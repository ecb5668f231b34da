"""Poses per second of the direct kinematics, ``prp3lib.forward_kinematics``, vectorised.

Usage (from the repository root)::

    .venv/bin/python benchmarks/bench_forward_kinematics.py [--n 100000] [--repeat 7]

The slider positions (and velocities) of ``--n`` random poses inside the strokes
(G within 0.4 l0 of the centre, phi in [-pi/3, pi/3 - 0.05]) are computed once by the
inverse problem; then, best of ``--repeat`` runs, the time of
``forward_kinematics(robot, lam10)`` (positions, every check included) and of
``forward_kinematics(robot, lam10, v10)`` (positions and rates), and for the ratio
that of ``geometry.leg_geometry`` (the inverse problem) on the same poses. The
round-trip error (largest |q - q_back|) is printed too. BLAS/OpenMP pools are
limited to one thread before numpy is imported.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from prp3lib import Robot, forward_kinematics  # noqa: E402
from prp3lib.geometry import leg_geometry  # noqa: E402
from prp3lib.velocities import v10 as inverse_v10  # noqa: E402


def best(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    robot = Robot()
    rng = np.random.default_rng(0)
    m = 3 * args.n
    q = np.stack([rng.uniform(-0.4, 0.4, m) * robot.l0, rng.uniform(-0.4, 0.4, m) * robot.l0,
                  rng.uniform(-math.pi / 3, math.pi / 3 - 0.05, m)])
    g = leg_geometry(robot, q, check=False)
    lo, hi = robot.lam_min, robot.lam_max
    ok = ((g.lam10 > lo) & (g.lam10 < hi) & (g.lam32 > lo) & (g.lam32 < hi)).all(axis=1)
    q = np.ascontiguousarray(q[:, ok][:, :args.n])
    n = q.shape[1]
    lam10 = np.ascontiguousarray(leg_geometry(robot, q).lam10)
    qd = rng.normal(size=q.shape)
    v10 = np.ascontiguousarray(inverse_v10(robot, q, qd))
    fk = forward_kinematics(robot, lam10, v10)
    err_q, err_qd = np.abs(fk.q - q.T).max(), np.abs(fk.qd - qd.T).max()
    t_pos = best(lambda: forward_kinematics(robot, lam10), args.repeat)
    t_rates = best(lambda: forward_kinematics(robot, lam10, v10), args.repeat)
    t_inv = best(lambda: leg_geometry(robot, q), args.repeat)
    print(f"N = {n:,} poses; numpy {np.__version__}; load average {os.getloadavg()[0]:.1f}")
    print("| N poses | `forward_kinematics` positions (poses/s) | with rates (poses/s) | "
          "`leg_geometry` inverse (poses/s) | direct / inverse | round-trip error q | rates |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    print(f"| {n:,} | {n / t_pos:,.0f} | {n / t_rates:,.0f} | {n / t_inv:,.0f} | "
          f"{t_inv / t_pos:.2f}x | {err_q:.1e} | {err_qd:.1e} |")


if __name__ == "__main__":
    main()
