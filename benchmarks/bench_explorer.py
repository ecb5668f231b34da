#!/usr/bin/env python3
"""Time the explorer's callback: a parameter change (new solve) and a time-cursor move.

Usage::

    .venv/bin/python benchmarks/bench_explorer.py [--n 100] [--samples 301]

Each update is timed from the slider callback to the PNG bytes ready for the
``ipywidgets.Image`` (the solve of the motion and dynamics, the new data in the
artists, the Agg draw and the PNG encoding), with no browser and no kernel.
The widget path sets the slider's ``value`` as the front end would, so it also
counts the syncing of the controls and the readout table.

Two clocks: the wall clock, and the CPU time of this process, which the
other jobs of a shared machine disturb much less (the update is single
threaded, so on an idle machine the two agree). The targets apply
to the median CPU time: at most 40 ms when an amplitude changes, 15 ms for
the time cursor.

The amplitude case draws a new motion at every call; its time axes often
keep their (rounded) limits, whose frames the explorer keeps (see
``Explorer.render_png``). The hit rate is printed, and the "no frame kept"
case times the same updates with the kept frames forgotten before each one
(the worst case: every tick and label drawn again). Prints a Markdown table
for the README.
"""
from __future__ import annotations

import argparse
import math
import platform
import statistics
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

import numpy as np  # noqa: E402

from prp3lib.explorer import Explorer  # noqa: E402

TARGETS_MS = {"update(), amplitudes change": 40.0, "update(), time cursor only": 15.0}


def _stats(ms):
    ms = sorted(ms)
    return statistics.median(ms), float(np.percentile(ms, 90)), ms[-1]


def run(n=100, samples=301, warmup=5):
    ex = Explorer(n=samples)
    ex.widget                                   # build the widget (not displayed)
    controls = ex.controls
    results = {}

    def timed(label, step, before=None):
        for i in range(warmup):
            step(i)
        wall, cpu = [], []
        for i in range(n):
            if before is not None:
                before()
            w0, c0 = time.perf_counter(), time.process_time()
            step(i)
            c1, w1 = time.process_time(), time.perf_counter()
            wall.append(1e3 * (w1 - w0))
            cpu.append(1e3 * (c1 - c0))
        results[label] = dict(wall=_stats(wall), cpu=_stats(cpu))

    amps = np.linspace(-0.03, 0.03, 17)

    def amplitudes(i):                         # a new solve at every call
        ex.update(x_amp=float(amps[i % 17]), y_amp=float(amps[(3 * i + 5) % 17]),
                  phi_amp=0.2 * math.sin(i))

    def cursor(i):                             # the time cursor alone: cached dynamics
        ex.update(t=3.0 * ((7 * i) % 101) / 100.0)

    def slider_amplitude(i):                   # the callback as the front end triggers it
        controls["y_amp"].value = float(amps[i % 17]) + (0.0025 if i % 34 >= 17 else 0.0)

    def slider_cursor(i):
        controls["t"].value = round(3.0 * ((7 * i) % 101) / 100.0, 2)

    def forget_frames():
        for frames in getattr(ex, "_frames", []):
            frames.clear()

    ex.update(x_amp=0.0, y_amp=0.025, phi_amp=0.0, t=1.5)
    kept_before = sum(len(f) for f in getattr(ex, "_frames", []))
    timed("update(), amplitudes change", amplitudes)
    kept = sum(len(f) for f in getattr(ex, "_frames", [])) - kept_before     # frames drawn for new limits
    hits = 1.0 - kept / (3 * (n + warmup)) if hasattr(ex, "_frames") else None
    timed("update(), amplitudes, no frame kept", amplitudes, before=forget_frames)
    solves = ex.n_solves
    timed("update(), time cursor only", cursor)
    assert ex.n_solves == solves, "the time cursor must not solve again"
    ex.update(x_amp=0.0, y_amp=0.0, phi_amp=0.0)
    timed("slider callback, y* changes", slider_amplitude)
    timed("slider callback, time cursor", slider_cursor)
    return ex, results, hits


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=100, help="timed updates per case (default 100)")
    ap.add_argument("--samples", type=int, default=301, help="time samples of the motion (default 301)")
    args = ap.parse_args(argv)
    ex, results, hits = run(args.n, args.samples)
    w, h = ex.figure.canvas.get_width_height(physical=True)
    print(f"explorer benchmark: {args.n} updates per case, {args.samples} time samples, "
          f"figure {w}x{h} px PNG at {ex.dpi:g} dpi ({len(ex.png) / 1024:.0f} KiB), "
          f"Python {platform.python_version()}, matplotlib {matplotlib.__version__}")
    if hits is not None:
        print(f"frames of the time axes found kept in the amplitude case: {100 * hits:.0f} %")
    print()
    print("| case | CPU median (ms) | CPU p90 | wall median (ms) | wall p90 | target (CPU median) |")
    print("|---|---:|---:|---:|---:|---|")
    ok = True
    for label, r in results.items():
        (cm, cp, _), (wm, wp, _) = r["cpu"], r["wall"]
        target = TARGETS_MS.get(label)
        verdict = ""
        if target is not None:
            met = cm <= target
            ok &= met
            verdict = f"<= {target:.0f} ms: {'met' if met else 'NOT met'}"
        print(f"| {label} | {cm:.1f} | {cp:.1f} | {wm:.1f} | {wp:.1f} | {verdict} |")
    print()
    print(f"targets: {'met' if ok else 'NOT met'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
