#!/usr/bin/env python3
"""Time the explorer's callback: a parameter change (new solve) and a time-cursor move.

Usage::

    .venv/bin/python benchmarks/bench_explorer.py [--n 100] [--samples 301]

Each update is timed from the slider callback to the PNG bytes ready for the
``ipywidgets.Image`` (the solve of the motion and dynamics, the new data in the
artists, the Agg draw and the PNG encoding), with no browser and no kernel.
The widget path sets the slider's ``value`` as the front end would, so it also
counts the syncing of the controls and the readout table.

Target: a median of at most 100 ms per update on the project's machines
(2 cores). Prints a Markdown line for the README.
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

TARGET_MS = 100.0


def _stats(ms):
    ms = sorted(ms)
    return statistics.median(ms), float(np.percentile(ms, 90)), ms[-1]


def run(n=100, samples=301, warmup=5):
    ex = Explorer(n=samples)
    ex.widget                                   # build the widget (not displayed)
    controls = ex._controls
    results = {}

    def timed(label, step):
        for i in range(warmup):
            step(i)
        ms = []
        for i in range(n):
            t0 = time.perf_counter()
            step(i)
            ms.append(1e3 * (time.perf_counter() - t0))
        results[label] = _stats(ms)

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

    ex.update(x_amp=0.0, y_amp=0.025, phi_amp=0.0, t=1.5)
    timed("update(), amplitudes change", amplitudes)
    solves = ex.n_solves
    timed("update(), time cursor only", cursor)
    assert ex.n_solves == solves, "the time cursor must not solve again"
    ex.update(x_amp=0.0, y_amp=0.0, phi_amp=0.0)
    timed("slider callback, y* changes", slider_amplitude)
    timed("slider callback, time cursor", slider_cursor)
    return ex, results


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=100, help="timed updates per case (default 100)")
    ap.add_argument("--samples", type=int, default=301, help="time samples of the motion (default 301)")
    args = ap.parse_args(argv)
    ex, results = run(args.n, args.samples)
    w, h = ex.figure.canvas.get_width_height(physical=True)
    print(f"explorer benchmark: {args.n} updates per case, {args.samples} time samples, "
          f"figure {w}x{h} px PNG ({len(ex.png) / 1024:.0f} KiB), "
          f"Python {platform.python_version()}, matplotlib {matplotlib.__version__}")
    print(f"{'case':34s} {'median ms':>10s} {'p90 ms':>8s} {'max ms':>8s}")
    ok = True
    for label, (med, p90, mx) in results.items():
        print(f"{label:34s} {med:10.1f} {p90:8.1f} {mx:8.1f}")
        ok &= med <= TARGET_MS
    a, c = results["update(), amplitudes change"], results["update(), time cursor only"]
    print()
    print("Markdown line for the README:")
    print(f"| explorer update (solve + draw + PNG, {w}x{h} px) | amplitudes: median {a[0]:.0f} ms, "
          f"p90 {a[1]:.0f} ms | time cursor: median {c[0]:.0f} ms, p90 {c[1]:.0f} ms | "
          f"`.venv/bin/python benchmarks/bench_explorer.py` |")
    print()
    print(f"target median <= {TARGET_MS:.0f} ms: {'met' if ok else 'NOT met'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
