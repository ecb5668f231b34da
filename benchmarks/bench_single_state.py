"""One state per call: the public single-state calls against MuJoCo's mj_forward and mj_inverse.

Usage (from the repository root)::

    .venv/bin/python benchmarks/bench_single_state.py [--loop 10] [--n 1e5] [--ref /tmp/ref/src]

Prints a table (microseconds of CPU time per call, the calls taking turns, and
the ratio to ``mj_forward``, all in one run) of ``forward_dynamics``, ``actuator_forces`` (inverse dynamics of
one state), ``mass_matrix``, ``bias_forces`` and ``slider_states`` at one
state of shape (3,), every input check included (finite real floats, strokes,
type I and II margins), two states taken in turn (no call reuses the pose of
the one before), against ``mujoco.mj_forward`` and ``mujoco.mj_inverse``
on the project's own model (:func:`prp3lib.mujoco.model_xml`, the state set
once; MuJoCo recomputes everything at each call); then the same calls on N
states (samples/s); then a 1 kHz loop of the public calls (a computed-force
controller's ``actuator_forces`` and the plant's ``forward_dynamics``, one
explicit Euler step a tick) for ``--loop`` seconds, run as a controller runs:
a real-time priority (SCHED_FIFO) when the process may take it (else the best
nice level), absolute deadlines (``clock_nanosleep`` with ``TIMER_ABSTIME``),
the garbage collector off during the loop; it reports the ticks whose work
ended after their deadline (overruns) and how late the ticks woke.
``--ref`` times another checkout's single-state calls first, in the same run
(before/after). The BLAS/OpenMP pools are limited to one thread.
"""

import argparse
import gc
import itertools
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
#: A second state: the single-state calls take the two in turn, so that no call finds the
#: pose of the call before (the engine keeps the last pose it solved, which a controller
#: whose pose changes every tick never reuses).
Q2, QD2, QDD2 = [-0.015, 0.01, -0.05], [-0.03, 0.04, -0.1], [-0.2, 0.4, -0.8]
F1, F2 = [10.0, -5.0, 3.0], [-4.0, 6.0, 2.0]


def in_turn(fn, *argsets):
    """A call of ``fn`` with each of ``argsets`` in turn."""
    it = itertools.cycle(argsets)
    return lambda: fn(*next(it))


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


def realtime():
    """Ask for the scheduling a control loop runs with; returns what was granted, in words.

    SCHED_FIFO (a real-time priority: the loop preempts every normal process when its
    tick is due) if the process may (root, or CAP_SYS_NICE), else the highest nice
    priority it may take, else none. Undone by :func:`restore`.
    """
    saved = (os.sched_getscheduler(0), os.sched_getparam(0), os.getpriority(os.PRIO_PROCESS, 0))
    try:
        prio = min(50, os.sched_get_priority_max(os.SCHED_FIFO))
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(prio))
        return saved, f"SCHED_FIFO priority {prio} (real time)"
    except (AttributeError, PermissionError, OSError):
        pass
    for nice in (-19, -10, 0):
        try:
            os.setpriority(os.PRIO_PROCESS, 0, nice)
            return saved, f"SCHED_OTHER, nice {nice} (real-time priority refused)"
        except (AttributeError, PermissionError, OSError):
            continue
    return saved, "SCHED_OTHER, default priority"


def restore(saved):
    policy, param, nice = saved
    try:
        os.sched_setscheduler(0, policy, param)
        os.setpriority(os.PRIO_PROCESS, 0, nice)
    except (AttributeError, PermissionError, OSError):
        pass


def sleeper():
    """A sleep until an absolute time of CLOCK_MONOTONIC (ns): clock_nanosleep(TIMER_ABSTIME) if libc has it.

    An absolute deadline does not drift: a tick that wakes late does not push the next
    ones back. Returns (sleep_until(ns), its name).
    """
    try:
        import ctypes
        import ctypes.util
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        nanosleep = libc.clock_nanosleep

        class Timespec(ctypes.Structure):
            _fields_ = [("tv_sec", ctypes.c_long), ("tv_nsec", ctypes.c_long)]

        ts, clock, absolute = Timespec(), time.CLOCK_MONOTONIC, 1          # TIMER_ABSTIME
        ref = ctypes.byref(ts)

        def sleep_until(ns):
            ts.tv_sec, ts.tv_nsec = divmod(ns, 1_000_000_000)
            while nanosleep(clock, absolute, ref, None) == 4:                # EINTR: again
                pass
        return sleep_until, "clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)"
    except (OSError, AttributeError):                                        # pragma: no cover
        def sleep_until(ns):
            rest = ns - time.clock_gettime_ns(time.CLOCK_MONOTONIC)
            if rest > 0:
                time.sleep(rest * 1e-9)
        return sleep_until, "time.sleep to the absolute deadline"


def loop(seconds, period=1e-3):
    """A 1 kHz loop as a controller runs it: controller (actuator_forces) and plant (forward_dynamics) each tick.

    Tick k is due at start + k period and must finish its work by start + (k + 1)
    period (absolute deadlines, CLOCK_MONOTONIC); after it the loop sleeps until the next
    tick is due. The process asks for a real-time priority (:func:`realtime`), and the
    garbage collector is off during the loop (``gc.freeze`` then ``gc.disable``: a
    collection would stop the loop for a time that grows with the heap; a control loop
    allocates nothing that lives on, so it makes no garbage cycles).
    """
    q, qd = np.array(Q), np.zeros(3)
    ticks = int(round(seconds / period))
    late, work, wake = 0, [], []
    sleep_until, how = sleeper()
    saved, sched = realtime()
    step = int(round(period * 1e9))
    now = time.clock_gettime_ns
    mono = time.CLOCK_MONOTONIC
    gc.collect()
    gc.freeze()
    gc.disable()
    try:
        start = now(mono) + step
        sleep_until(start)
        for k in range(ticks):
            deadline = start + (k + 1) * step
            t0 = now(mono)
            wake.append((t0 - (deadline - step)) * 1e-9)
            f = actuator_forces(ROBOT, q, qd, -400.0 * (q - Q) - 40.0 * qd, check=False)
            qdd = forward_dynamics(ROBOT, q, qd, f)
            q, qd = q + period * qd, qd + period * qdd
            t1 = now(mono)
            work.append((t1 - t0) * 1e-9)
            if t1 > deadline:
                late += 1
            sleep_until(deadline)                 # returns at once if the deadline has passed
    finally:
        gc.enable()
        gc.unfreeze()
        restore(saved)
    return ticks, late, work, wake, f"{sched}; {how}; gc off during the loop"


def vectorised(n):
    """The same calls on N random states (N, 3), the block form: samples/s (CPU time)."""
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
        "forward_dynamics": in_turn(lambda q, qd, f: forward_dynamics(ROBOT, q, qd, f),
                                    (Q, QD, F1), (Q2, QD2, F2)),
        "actuator_forces": in_turn(lambda q, qd, qdd: actuator_forces(ROBOT, q, qd, qdd),
                                   (Q, QD, QDD), (Q2, QD2, QDD2)),
        "mass_matrix": in_turn(lambda q: mass_matrix(ROBOT, q), (Q,), (Q2,)),
        "bias_forces": in_turn(lambda q, qd: bias_forces(ROBOT, q, qd), (Q, QD), (Q2, QD2)),
        "mass_matrix + bias_forces": in_turn(lambda q, qd: (mass_matrix(ROBOT, q),
                                                            bias_forces(ROBOT, q, qd)),
                                             (Q, QD), (Q2, QD2)),
    }
    if slider_states is not None:
        calls["slider_states"] = in_turn(lambda q, qd: slider_states(ROBOT, q, qd), (Q, QD),
                                         (Q2, QD2))
    times = round_robin(calls)
    ref = times["mujoco.mj_forward"]
    print("| call, one state (3,), checks included | CPU us per call | / mj_forward |")
    print("|---|---:|---:|")
    for k, v in times.items():
        print(f"| `{k}` | {v * 1e6:.2f} | {v / ref:.2f}x |")
    n = int(args.n)
    if n > 0:
        vectorised(n)
    if args.loop > 0:
        ticks, late, work, wake, how = loop(args.loop)
        print()
        over = sum(w > 1e-3 for w in work)
        print(f"1 kHz loop for {args.loop:g} s (actuator_forces + forward_dynamics a tick): "
              f"{ticks} ticks, {late} overruns ({100.0 * late / ticks:.2f} %: the tick's work "
              f"ended after its deadline), {over} ticks whose work alone took over 1 ms; work "
              f"per tick median {statistics.median(work) * 1e6:.1f} us, max "
              f"{max(work) * 1e6:.0f} us; wake-up after the tick was due median "
              f"{statistics.median(wake) * 1e6:.1f} us, max {max(wake) * 1e6:.0f} us; load average {os.getloadavg()[0]:.1f} on "
              f"{os.cpu_count()} cores; {how}")


if __name__ == "__main__":
    main()
