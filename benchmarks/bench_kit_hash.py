#!/usr/bin/env python3
"""Time one hash of the student kit and the brute force of its answers of several numbers.

Usage::

    .venv/bin/python benchmarks/bench_kit_hash.py [--repeats 10]

The kit hashes a whole answer once (PBKDF2-HMAC-SHA256, ``tools/kit.py`` ITERATIONS). An
attacker who knows each element's step (its tolerance) and scans grid points by increasing
size needs, on average, half the product over the elements of 2|k| + 1 hashes
(tests/test_student_kit.py ``search_space``). Prints the CPU time of one hash and, for every
answer of two numbers or more (the book's numbers), the days of one core: a Markdown table.
"""
from __future__ import annotations

import argparse
import importlib.util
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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=10)
    args = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))        # the tools package, when run as benchmarks/bench_kit_hash.py
    from tools import kit
    space = _load(ROOT / "tests" / "test_student_kit.py", "test_student_kit").search_space
    digest = kit._kit_digest().digest
    t0 = time.process_time()
    for k in range(args.repeats):
        digest(bytes(16), kit.ITERATIONS, "frames-1", (k, 2, 3))
    per_hash = (time.process_time() - t0) / args.repeats
    from prp3lib.exercises import exercises, get, reference
    print(f"one hash: {per_hash * 1e3:.1f} ms CPU ({kit.ITERATIONS} PBKDF2-SHA256 iterations)\n")
    print("| exercise | numbers | grid points | days of one core |\n|---|---|---|---|")
    rows = []
    for label in exercises():
        if get(label).kind == "numeric" and np.size(reference(label)) >= 2:
            n = space(label)
            rows.append((n / 2 * per_hash / 86400, label, np.size(reference(label)), n))
    for days, label, size, n in sorted(rows):
        print(f"| {label} | {size} | {n:.3g} | {days:.3g} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
