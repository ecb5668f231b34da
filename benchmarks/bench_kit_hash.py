#!/usr/bin/env python3
"""Time the student kit's hash and the brute force of every answer it hides.

Usage::

    .venv/bin/python benchmarks/bench_kit_hash.py [--repeats 5] [--iterations N]

The kit hashes the grid point of a whole answer once (PBKDF2-HMAC-SHA256,
tools/kit.py ``ITERATIONS``; tools/kit_hash.py). Its grid has a step of twice the tolerance
per number, so one cell per number is accepted, and the step gives the number's decade away.
An attacker who knows the steps needs, for each answer (the book's numbers), at most the
smaller of two searches:

* the plausible range: every cell of the decade the step reveals, both signs
  (``2 * 10**ceil(log10 |x|) / step`` cells per number, one for a zero);
* a scan outwards from zero: the product over the numbers of ``2|k| + 1``, ``k`` the number
  in steps (tests/test_student_kit.py ``search_space``).

On average half of that search, times the CPU time of one hash, is the brute force of one core
(printed in days). A practice check of a right answer costs one hash; a wrong one up to five
(the answer, its sign flip, its absolute values, two unit slips). Prints a Markdown table.
"""
from __future__ import annotations

import argparse
import importlib.util
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def _load(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def plausible_cells(ref, steps):
    """Cells of the decade each number's step reveals, both signs, multiplied over the numbers."""
    return math.prod(max(1.0, 2.0 * 10.0 ** math.ceil(math.log10(abs(x))) / s) if x else 1.0
                     for x, s in zip(ref, steps))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--iterations", type=int, default=None, help="PBKDF2 iterations (default: the kit's)")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))        # the tools package, when run as benchmarks/bench_kit_hash.py
    from tools import kit
    iterations = args.iterations or kit.ITERATIONS
    scan = _load(ROOT / "tests" / "test_student_kit.py", "test_student_kit").search_space
    t0 = time.process_time()
    for k in range(args.repeats):
        kit.kit_hash.digest(bytes(16), iterations, "frames-1", (k, 2, 3))
    per_hash = (time.process_time() - t0) / args.repeats
    from prp3lib.exercises import exercises, get, reference
    print(f"one hash (a practice check of a right answer): {per_hash:.3f} s CPU "
          f"({iterations} PBKDF2-SHA256 iterations); a wrong answer: up to {5 * per_hash:.2f} s\n")
    print("| exercise | numbers | plausible cells | scan from 0 | searched | days of one core |\n"
          "|---|---|---|---|---|---|")
    rows = []
    for label in exercises():
        ex = get(label)
        if ex.kind != "numeric":
            continue
        ref = np.asarray(reference(label), dtype=float).ravel()
        steps = [2.0 * float(t) for t in ex.tolerance(ref).ravel()]
        band, scanned = plausible_cells(ref, steps), float(scan(label))
        space = min(band, scanned)
        rows.append((space / 2 * per_hash / 86400, label, ref.size, band, scanned, space))
    for days, label, size, band, scanned, space in sorted(rows, key=lambda r: (-r[2] < -2, r[0])):
        print(f"| {label} | {size} | {band:.3g} | {scanned:.3g} | {space:.3g} | {days:.3g} |")
    weakest = min((r for r in rows if r[2] >= 3), key=lambda r: r[0])
    print(f"\nweakest answer of three numbers or more: {weakest[1]}, {weakest[0]:.3g} days")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
