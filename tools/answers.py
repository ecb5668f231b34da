#!/usr/bin/env python3
"""Write the answer key of every exercise, for one seed, as one HTML page (instructors only).

Usage::

    python tools/answers.py [--out _build/answers] [--seed N]     # make answers SEED=N

Writes ``OUT/answers-seed-N.html`` (``answers-default.html`` without a seed): for each
exercise, in the book's order, its parameters for that seed, the reference answer
(six significant figures), its unit, the acceptance rule, and the mistakes the checker
recognises. The numbers come from ``prp3lib.exercises.reference``: the same as the
checker and the autograder of that seed use.
"""
from __future__ import annotations

import argparse
import html
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def _fmt(value):
    a = np.asarray(value, dtype=float)
    if a.ndim == 0:
        return f"{float(a):.6g}"
    return "[" + ", ".join(f"{x:.6g}" for x in a.ravel()) + "]"


def _chapter_of(ex):
    """The checker module that registered ``ex`` (``ch03_geometry``), from its reference function."""
    return str(getattr(ex.reference, "__module__", "") or "").rsplit(".", 1)[-1]


def answer_key(seed=None):
    """The rows of the key: dicts with label, chapter, params, answer, unit, rule, mistakes."""
    from prp3lib.exercises import exercises, get, reference, values
    rows = []
    for label in exercises():
        ex = get(label)
        ref = reference(label, seed)
        rows.append({
            "label": label, "chapter": _chapter_of(ex), "kind": ex.kind,
            "params": {k: ex.params[k].format(v) for k, v in values(label, seed).items()},
            "answer": (_fmt(ref) if ex.kind == "numeric" else
                       (str(ref) if ref is not None else "model answer: the folded solution of the reader edition")),
            "unit": ex.unit, "rule": ex.describe_tolerance() if ex.kind == "numeric" else "graded by hand",
            "mistakes": [hint for _, hint in ex.mistakes]})
    rows.sort(key=lambda r: (r["chapter"], r["label"]))
    return rows


def page(rows, seed):
    title = f"Answer key, seed {seed}" if seed is not None else "Answer key, the book's numbers"
    out = [f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>{title}</title>",
           "<style>body{font-family:sans-serif;margin:2em}td,th{border:1px solid #ccc;padding:4px 8px;"
           "vertical-align:top}table{border-collapse:collapse}</style></head><body>",
           f"<h1>{html.escape(title)}</h1><p>For instructors only: do not publish. Written by "
           "<code>make answers</code> (tools/answers.py).</p><table><tr><th>exercise</th><th>module</th>"
           "<th>parameters</th><th>answer</th><th>unit</th><th>accepted</th><th>recognised mistakes</th></tr>"]
    for r in rows:
        params = ", ".join(f"{k} = {v}" for k, v in r["params"].items()) or "-"
        mistakes = "<br>".join(html.escape(m) for m in r["mistakes"]) or "-"
        out.append(f"<tr id='{r['label']}'><td>{r['label']}</td><td>{r['chapter']}</td><td>{html.escape(params)}</td>"
                   f"<td><code>{html.escape(r['answer'])}</code></td><td>{html.escape(r['unit'])}</td>"
                   f"<td>{html.escape(r['rule'])}</td><td>{mistakes}</td></tr>")
    out.append("</table></body></html>")
    return "\n".join(out) + "\n"


def write_key(out, seed=None):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    target = out / (f"answers-seed-{seed}.html" if seed is not None else "answers-default.html")
    rows = answer_key(seed)
    target.write_text(page(rows, seed))
    return target, rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "_build" / "answers")
    ap.add_argument("--seed", default="", help="the seed of the exercises' own numbers (default: none)")
    args = ap.parse_args(argv)
    seed = int(args.seed) if args.seed.strip() else None
    target, rows = write_key(args.out, seed)
    print(f"answer key: {len(rows)} exercises in {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
