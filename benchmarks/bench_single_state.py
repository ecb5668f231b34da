"""One state per call: the public single-state calls against MuJoCo's mj_forward and mj_inverse.

Usage (from the repository root)::

    .venv/bin/python benchmarks/bench_single_state.py [--loop 10] [--n 1e5] [--ref /tmp/ref/src]

Prints a table (microseconds of CPU time per call, the calls taking turns, and
the ratio to ``mj_forward``, all in one run) of ``forward_dynamics``, ``actuator_forces`` (inverse dynamics of
one state), ``mass_matrix``, ``bias_forces`` and ``slider_states`` at one
state of shape (3,), every input check included (finite real floats, strokes,
type I and II margins), against ``mujoco.mj_forward`` and ``mujoco.mj_inverse``
on the project's own model (:func:`prp3lib.mujoco.model_xml`, the state set
once); then the same calls on N states (samples/s); then a 1 kHz loop of the
public calls (a computed-force controller's ``actuator_forces`` and the
plant's ``forward_dynamics``, one explicit Euler step a tick) for ``--loop``
seconds, with the ticks whose work ended after their deadline (overruns).
``--ref`` times another checkout's single-state calls first, in the same run
(before/after). The BLAS/OpenMP pools are limited to one thread.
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

import prp3lib  # noqa: E402
from prp3lib import Robot  # noqa: E402
from prp3lib.dynamics import actuator_forces, bias_forces, forward_dynamics, mass_matrix  # noqa: E402

try:                                   # (not in a checkout from before the engine)
    from prp3lib.dynamics import slider_states
except ImportError:                    # pragma: no cover
    slider_states = None

ROBOT = Robot()
Q, QD, QDD = [0.01, 0.02, 0.1], [0.05, -0.02, 0.2], [0.3, -0.5, 1.0]


def per_call(fn, number=2000, repeat=7, clock=time.process_time):
    """Best time of one call (s) over ``repeat`` runs of ``number`` calls.

    The clock is the process's CPU time: on a shared machine the time the
    process waits for a core does not count, so the ratios of one run hold.
    """
    best = math.inf
    for _ in range(repeat):
        gc.collect()
        t0 = clock()
        for _ in range(number):
            fn()
        best = min(best, (clock() - t0) / number)
    return best


def round_robin(calls, number=2000, repeat=9):
    """Best time of one call (s) of each of ``calls``, the calls taking turns (a shared machine's
    load then weighs on all of them alike)."""
    best = dict.fromkeys(calls, math.inf)
    for _ in range(repeat):
        for k, fn in calls.items():
            best[k] = min(best[k], per_call(fn, number, 1))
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
    ap.add_argument("--n", type=float, default=1e5, help="states of the vectorised row (1e5; 0: none)")
    ap.add_argument("--ref", help="also time another checkout's src (one state only), first")
    args = ap.parse_args(argv)
    if args.ref:
        import subprocess
        import sys
        env = dict(os.environ, PYTHONPATH=args.ref)
        print(f"reference: {args.ref}")
        subprocess.run([sys.executable, __file__, "--loop", "0", "--n", "0"], env=env, check=True)
        print(f"\nthis: {os.path.dirname(prp3lib.__file__)}")
    fwd, inv = mujoco_calls()
    calls = {
        "mujoco.mj_forward": fwd,
        "mujoco.mj_inverse": inv,
        "forward_dynamics": lambda: forward_dynamics(ROBOT, Q, QD, [10.0, -5.0, 3.0]),
        "actuator_forces": lambda: actuator_forces(ROBOT, Q, QD, QDD),
        "mass_matrix": lambda: mass_matrix(ROBOT, Q),
        "bias_forces": lambda: bias_forces(ROBOT, Q, QD),
        "mass_matrix + bias_forces": lambda: (mass_matrix(ROBOT, Q), bias_forces(ROBOT, Q, QD)),
    }
    if slider_states is not None:
        calls["slider_states"] = lambda: slider_states(ROBOT, Q, QD)
    times = round_robin(calls)
    ref = times["mujoco.mj_forward"]
    print("| call, one state (3,), checks included | CPU us per call | / mj_forward |")
    print("|---|---:|---:|")
    for k, v in times.items():
        print(f"| `{k}` | {v * 1e6:.2f} | {v / ref:.2f}x |")
    n = int(args.n)
    if n <= 0:
        return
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
        print(f"| `{k}` | {n / per_call(fn, number=1, repeat=5):,.0f} |")    # (CPU time)
    if args.loop > 0:
        ticks, late, work = loop(args.loop)
        print()
        over = sum(w > 1e-3 for w in work)
        print(f"1 kHz loop for {args.loop:g} s (actuator_forces + forward_dynamics a tick): "
              f"{ticks} ticks, {late} overruns ({100.0 * late / ticks:.2f} %: the tick's work "
              f"ended after its deadline), {over} ticks whose work alone took over 1 ms; work "
              f"per tick median {statistics.median(work) * 1e6:.1f} us, max "
              f"{max(work) * 1e6:.0f} us; load average {os.getloadavg()[0]:.1f} on "
              f"{os.cpu_count()} cores")


if __name__ == "__main__":
    main()
