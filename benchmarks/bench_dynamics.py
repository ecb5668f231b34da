"""Time per sample of the inverse and forward dynamics routes, and of MuJoCo on the same model.

Usage (from the repository root)::

    PYTHONPATH=src .venv/bin/python benchmarks/bench_dynamics.py [--n 10000] [--calls 2000]

In one run, on the motion ``CosineTrajectory(y_amp=0.025)`` over [0, 3] s:

* vectorised over ``--n`` samples (best of several repeats): the virtual-work
  route ``inverse_dynamics`` (eq. 23-25: f10, p10, f21y, f21z, kinematics
  included); the Newton-Euler route ``newton_euler`` (all 21 joint reactions,
  a batched 21x21 solve); ``mass_matrix`` with ``bias_forces``, and
  ``forward_dynamics`` (M, b and the 3x3 solve);
* one sample per call (``--calls`` calls): ``inverse_dynamics`` and
  ``forward_dynamics`` with a single state, MuJoCo's ``mj_inverse`` (the
  7 generalised forces of the tree, constraints off) and ``mj_forward`` (the
  7 accelerations with the two pin constraints solved) on the model of
  ``prp3lib.mujoco.model_xml``;
* the forward simulation of the 3 s motion: ``simulate`` under computed-force
  control (exact model, wn = 20 rad/s; RK45 at simulate's default rtol 1e-8,
  atol 1e-10, and LSODA at rtol 1e-3, atol 1e-6; 31 output samples), and
  MuJoCo's ``track`` (mid-step feedforward and PD, RK4, 1e-4 s steps), as
  wall time and as a multiple of real time.

A markdown table for the README and the book follows. The BLAS/OpenMP pools are
limited to one thread before numpy is imported.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import gc  # noqa: E402
import math  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from prp3lib import CosineTrajectory, Robot, inverse_dynamics  # noqa: E402
from prp3lib import mujoco as pm  # noqa: E402
from prp3lib.control import ComputedForce  # noqa: E402
from prp3lib.dynamics import bias_forces, forward_dynamics, mass_matrix, simulate  # noqa: E402
from prp3lib.newton_euler import newton_euler  # noqa: E402

ROBOT = Robot()
TRAJ = CosineTrajectory(y_amp=0.025)
DURATION = 3.0


def best_time(fn, repeats=5):
    best = math.inf
    for _ in range(repeats):
        gc.collect()
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=10000, help="samples of the vectorised routes")
    ap.add_argument("--calls", type=int, default=2000, help="calls of the one-sample routes")
    args = ap.parse_args(argv)
    n, calls = args.n, args.calls
    print(f"python {platform.python_version()}, numpy {np.__version__}, mujoco {mujoco.__version__}, "
          f"{platform.machine()}, one thread")
    t = np.linspace(0.0, DURATION, n)
    q, qd, qdd = (a.T.copy() for a in TRAJ.evaluate(t))
    dyn = inverse_dynamics(ROBOT, TRAJ, t)
    rows = []

    def row(route, computes, seconds, per):
        rows.append((route, computes, 1e6 * seconds / per))

    row("virtual work, `inverse_dynamics` (vectorised)", "f10, p10, f21y, f21z + kinematics",
        best_time(lambda: inverse_dynamics(ROBOT, TRAJ, t)), n)
    row("Newton-Euler, `newton_euler` (vectorised)", "all 21 joint reactions (21x21 solve)",
        best_time(lambda: newton_euler(ROBOT, TRAJ, t)), n)
    row("`mass_matrix` + `bias_forces` (vectorised)", "M (3x3) and b",
        best_time(lambda: (mass_matrix(ROBOT, q), bias_forces(ROBOT, q, qd))), n)
    row("`forward_dynamics` (vectorised)", "accelerations from f10",
        best_time(lambda: forward_dynamics(ROBOT, q, qd, dyn.f10)), n)

    k = min(calls, n)
    one = [(q[i:i + 1], qd[i:i + 1], dyn.f10[i:i + 1], t[i:i + 1]) for i in range(k)]
    row("`inverse_dynamics`, one sample per call", "as above",
        best_time(lambda: [inverse_dynamics(ROBOT, TRAJ, ti) for _, _, _, ti in one], 3), k)
    row("`forward_dynamics`, one sample per call", "as above",
        best_time(lambda: [forward_dynamics(ROBOT, a, b, f) for a, b, f, _ in one], 3), k)

    m, d = pm.load(ROBOT)
    qpos, qvel, qacc = pm.joint_state(dyn.kin)
    dof = pm._dofs(m)
    m_inv, d_inv = pm.load(ROBOT)
    m_inv.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT

    def run_inverse():
        for i in range(k):
            d_inv.qpos[dof], d_inv.qvel[dof], d_inv.qacc[dof] = qpos[i], qvel[i], qacc[i]
            mujoco.mj_inverse(m_inv, d_inv)

    def run_forward():
        for i in range(k):
            d.qpos[dof], d.qvel[dof] = qpos[i], qvel[i]
            d.ctrl[:] = dyn.f10[i]
            mujoco.mj_forward(m, d)

    row("MuJoCo `mj_inverse`, one sample per call", "7 generalised forces of the tree",
        best_time(run_inverse, 3), k)
    row("MuJoCo `mj_forward`, one sample per call", "7 accelerations, 2 pins solved",
        best_time(run_forward, 3), k)

    ts = np.linspace(0.0, DURATION, 31)
    ctl = ComputedForce(ROBOT, TRAJ, 20.0)
    plan = TRAJ.evaluate(ts)[0].T
    sims = []
    for method, rtol, atol in (("RK45", 1e-8, 1e-10), ("LSODA", 1e-3, 1e-6)):
        out = {}

        def run_sim():
            sim = simulate(ROBOT, ctl, ts, [0, 0, 0], [0, 0, 0], method=method, rtol=rtol, atol=atol)
            out.update(sim.stats, err=np.abs(sim.q - plan).max())

        sims.append((method, rtol, best_time(run_sim, 2), out))
    t_mj = best_time(lambda: pm.track(ROBOT, TRAJ, DURATION, kp=1e4, kd=200.0, timestep=1e-4,
                                      every=1000), 2)

    print()
    print("| route | computes | time per sample (us) |")
    print("| --- | --- | ---: |")
    for route, computes, us in rows:
        print(f"| {route} | {computes} | {us:,.1f} |")
    print()
    print("| forward simulation of the 3 s motion | wall time (s) | x real time |")
    print("| --- | ---: | ---: |")
    for method, rtol, secs, out in sims:
        print(f"| `simulate`, computed-force control, {method} rtol {rtol:g} ({out['nfev']} "
              f"evaluations, error {out['err']:.1e} m) | {secs:.3f} | {DURATION / secs:.1f} |")
    print(f"| MuJoCo `track`, RK4, 30000 steps of 1e-4 s | {t_mj:.3f} | {DURATION / t_mj:.1f} |")


if __name__ == "__main__":
    main()
