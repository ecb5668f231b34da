"""One state per call: the public single-state calls against MuJoCo's mj_forward and mj_inverse.

Usage (from the repository root)::

    .venv/bin/python benchmarks/bench_single_state.py [--loop 10] [--n 1e5]

Prints a table (microseconds per call and the ratio to ``mj_forward``, all in
one run) of ``forward_dynamics``, ``actuator_forces`` (inverse dynamics of
one state), ``mass_matrix``, ``bias_forces`` and ``slider_states`` at one
state of shape (3,), every input check included (finite real floats, strokes,
type I and II margins), against ``mujoco.mj_forward`` and ``mujoco.mj_inverse``
on the project's own model (:func:`prp3lib.mujoco.model_xml`, the state set
once); then the same calls on N states (samples/s); then a 1 kHz loop of the
public calls (a computed-force controller's ``actuator_forces`` and the
plant's ``forward_dynamics``, one explicit Euler step a tick) for ``--loop``
seconds, with the ticks whose work ended after their deadline (overruns).
The BLAS/OpenMP pools are limited to one thread.
"""

import argparse
import gc
import math
import os
import statistics
import time

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import numpy as np  # noqa: E402

from prp3lib import Robot  # noqa: E402
from prp3lib.dynamics import (actuator_forces, bias_forces, forward_dynamics,  # noqa: E402
                              mass_matrix, slider_states)

ROBOT = Robot()
Q, QD, QDD = [0.01, 0.02, 0.1], [0.05, -0.02, 0.2], [0.3, -0.5, 1.0]


def per_call(fn, number=2000, repeat=7):
    """Best time of one call (s) over ``repeat`` runs of ``number`` calls."""
    best = math.inf
    for _ in range(repeat):
        gc.collect()
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def mujoco_calls():
    import mujoco
    from prp3lib.mujoco import model_xml
    m = mujoco.MjModel.from_xml_string(model_xml(ROBOT))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    return (lambda: mujoco.mj_forward(m, d)), (lambda: mujoco.mj_inverse(m, d))


def loop(seconds, period=1e-3):
    """A 1 kHz loop: controller (actuator_forces) and plant (forward_dynamics) each tick."""
    q, qd = np.array(Q), np.zeros(3)
    ticks = int(seconds / period)
    late, work = 0, []
    start = time.perf_counter()
    for k in range(ticks):
        deadline = start + (k + 1) * period
        t0 = time.perf_counter()
        f = actuator_forces(ROBOT, q, qd, -400.0 * (q - Q) - 40.0 * qd, check=False)
        qdd = forward_dynamics(ROBOT, q, qd, f)
        q, qd = q + period * qd, qd + period * qdd
        t1 = time.perf_counter()
        work.append(t1 - t0)
        if t1 > deadline:
            late += 1
        rest = deadline - time.perf_counter()
        if rest > 0:                               # sleep until the next tick
            time.sleep(rest)
    return ticks, late, work


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--loop", type=float, default=10.0, help="seconds of the 1 kHz loop (10)")
    ap.add_argument("--n", type=float, default=1e5, help="states of the vectorised row (1e5)")
    args = ap.parse_args(argv)
    fwd, inv = mujoco_calls()
    calls = {
        "mujoco.mj_forward": fwd,
        "mujoco.mj_inverse": inv,
        "forward_dynamics": lambda: forward_dynamics(ROBOT, Q, QD, [10.0, -5.0, 3.0]),
        "actuator_forces": lambda: actuator_forces(ROBOT, Q, QD, QDD),
        "mass_matrix": lambda: mass_matrix(ROBOT, Q),
        "bias_forces": lambda: bias_forces(ROBOT, Q, QD),
        "mass_matrix + bias_forces": lambda: (mass_matrix(ROBOT, Q), bias_forces(ROBOT, Q, QD)),
        "slider_states": lambda: slider_states(ROBOT, Q, QD),
    }
    times = {k: per_call(fn) for k, fn in calls.items()}
    ref = times["mujoco.mj_forward"]
    print("| call, one state (3,), checks included | us per call | / mj_forward |")
    print("|---|---:|---:|")
    for k, v in times.items():
        print(f"| `{k}` | {v * 1e6:.2f} | {v / ref:.2f}x |")
    n = int(args.n)
    rng = np.random.default_rng(0)
    q = np.column_stack([rng.uniform(-0.03, 0.03, (n, 2)), rng.uniform(-0.3, 0.3, n)])
    qd, qdd = rng.uniform(-0.2, 0.2, (n, 3)), rng.uniform(-1, 1, (n, 3))
    f = actuator_forces(ROBOT, q, qd, qdd)
    print()
    print(f"| call, N = {n:.0e} states (N, 3) | samples/s |")
    print("|---|---:|")
    for k, fn in (("forward_dynamics", lambda: forward_dynamics(ROBOT, q, qd, f)),
                  ("actuator_forces", lambda: actuator_forces(ROBOT, q, qd, qdd)),
                  ("mass_matrix", lambda: mass_matrix(ROBOT, q)),
                  ("bias_forces", lambda: bias_forces(ROBOT, q, qd))):
        print(f"| `{k}` | {n / per_call(fn, number=1, repeat=5):,.0f} |")
    if args.loop > 0:
        ticks, late, work = loop(args.loop)
        print()
        print(f"1 kHz loop for {args.loop:g} s (actuator_forces + forward_dynamics a tick): "
              f"{ticks} ticks, {late} overruns ({100.0 * late / ticks:.2f} %), work per tick "
              f"median {statistics.median(work) * 1e6:.1f} us, max {max(work) * 1e6:.0f} us; "
              f"load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
