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
* the forward simulation of the paper's 3 s motions (the vertical lift and the
  rotation, eq. 4) by ``simulate``: under computed-force control (exact model,
  wn = 20 rad/s), under the PD loop alone (same bandwidth, a third of the moving
  mass per actuator), and the open-loop replay of the lift's planned forces (a
  cubic spline of 301 samples), each at simulate's default tolerance (RK45,
  rtol 1e-8, atol 1e-10) and at DOP853, rtol 1e-6, atol 1e-9 (a looser one at
  which every test of tests/test_dynamics.py and tests/test_control.py still
  passes when it is made simulate's default, and which
  ``test_benchmark_tolerance_still_tracks_the_paper_motions`` holds), with the
  single-state right-hand side (``rhs="fast"``, the default) and, for the
  computed-force lift, the vectorised one (``rhs="vectorised"``, the path
  before) for the ratio; 31 output samples; as wall time and as this
  process's CPU time (each the best of 7 runs, 2 for the vectorised path), a
  multiple of real time and the largest error of G against the plan; and
  MuJoCo's ``track`` (mid-step feedforward and PD, RK4, 1e-4 s steps).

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

from prp3lib import CosineTrajectory, PRP3Error, Robot, inverse_dynamics  # noqa: E402
from prp3lib import mujoco as pm  # noqa: E402
from prp3lib.control import ComputedForce, JointPD, gains  # noqa: E402
from prp3lib.dynamics import actuator_forces, bias_forces, forward_dynamics, mass_matrix, simulate  # noqa: E402
from prp3lib.newton_euler import newton_euler  # noqa: E402

ROBOT = Robot()
TRAJ = CosineTrajectory(y_amp=0.025)
ROTATION = CosineTrajectory(phi_amp=math.pi / 12)
DURATION = 3.0
DEFAULT = ("RK45", 1e-8, 1e-10)       # simulate's default
LOOSE = ("DOP853", 1e-6, 1e-9)        # the loosest at which the tests still pass


def best_times(fn, repeats=5):
    """The shortest wall time and the shortest CPU time of this process over ``repeats`` runs (s)."""
    wall = cpu = math.inf
    for _ in range(repeats):
        gc.collect()
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall = min(wall, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    return wall, cpu


def best_time(fn, repeats=5):
    return best_times(fn, repeats)[0]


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
    state = [(q[i], qd[i], dyn.f10[i]) for i in range(k)]
    row("`inverse_dynamics`, one sample of a motion per call", "as above (a Dynamics result)",
        best_time(lambda: [inverse_dynamics(ROBOT, TRAJ, ti) for _, _, _, ti in one], 3), k)
    row("`forward_dynamics`, one (1, 3) block per call", "as above (the block form)",
        best_time(lambda: [forward_dynamics(ROBOT, a, b, f) for a, b, f, _ in one], 3), k)
    row("`forward_dynamics`, one state (3,) per call", "as above (the single-state form)",
        best_time(lambda: [forward_dynamics(ROBOT, a, b, f) for a, b, f in state], 3), k)
    row("`actuator_forces`, one state (3,) per call", "f10 (the single-state form)",
        best_time(lambda: [actuator_forces(ROBOT, a, b, c) for a, b, c in
                           zip(q[:k], qd[:k], qdd[:k])], 3), k)

    m, d = pm.load(ROBOT)
    qpos, qvel, qacc = pm.joint_state(dyn.kin)
    dof = pm.joint_dofs(m)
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
    t_plan = np.linspace(0.0, DURATION, 301)
    replay = inverse_dynamics(ROBOT, TRAJ, t_plan).f10
    wn = 20.0
    cases = [("computed force, vertical lift", TRAJ, ComputedForce(ROBOT, TRAJ, wn)),
             ("computed force, rotation", ROTATION, ComputedForce(ROBOT, ROTATION, wn)),
             ("PD alone, vertical lift", TRAJ, JointPD(ROBOT, TRAJ, *gains(wn, mass=ROBOT.mass / 3))),
             ("open-loop replay, vertical lift", TRAJ, replay)]
    sims = []
    for label, traj, law in cases:
        plan = traj.evaluate(ts)[0].T
        runs = [("fast", DEFAULT), ("fast", LOOSE)]
        if label.startswith("computed force, vertical"):
            runs += [("vectorised", DEFAULT), ("vectorised", LOOSE)]
        for rhs, (method, rtol, atol) in runs:
            out = {}

            def run_sim():
                try:
                    sim = simulate(ROBOT, law, ts if callable(law) else t_plan, [0, 0, 0], [0, 0, 0],
                                   method=method, rtol=rtol, atol=atol, rhs=rhs)
                    note = ""
                except PRP3Error as err:        # the replay may reach a stroke end
                    sim, note = err.result, f", stopped at {err.time:.2f} s"
                q = sim.q if callable(law) else sim.q[::10]
                out.update(sim.stats, err=np.abs(q - plan[:q.shape[0]]).max(), note=note)

            sims.append((label, rhs, method, rtol, atol,
                         *best_times(run_sim, 7 if rhs == "fast" else 2), out))
    t_mj = best_time(lambda: pm.track(ROBOT, TRAJ, DURATION, kp=1e4, kd=200.0, timestep=1e-4,
                                      every=1000), 2)

    print()
    print("| route | computes | time per sample (us) |")
    print("| --- | --- | ---: |")
    for route, computes, us in rows:
        print(f"| {route} | {computes} | {us:,.1f} |")
    print()
    print("| `simulate`, 3 s motion | right-hand side | method, rtol, atol | evaluations | "
          "max error of G (m) | wall time (ms) | x real time | CPU time (ms) | x real time, CPU |")
    print("| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for label, rhs, method, rtol, atol, secs, cpu, out in sims:
        print(f"| {label}{out['note']} | {rhs} | {method}, {rtol:g}, {atol:g} | {out['nfev']} | "
              f"{out['err']:.1e} | {1e3 * secs:.1f} | {DURATION / secs:.0f} | {1e3 * cpu:.1f} | "
              f"{DURATION / cpu:.0f} |")
    print(f"| MuJoCo `track`, vertical lift | | RK4, 30000 steps of 1e-4 s | | | {1e3 * t_mj:.1f} | "
          f"{DURATION / t_mj:.1f} | | |")

if __name__ == "__main__":
    main()
