#!/usr/bin/env python3
"""Write the instructor's answer sheets: a student's (or the book's) answer key as HTML and JSON.

Usage::

    python -m tools.answers [--out _build/answers] --student ID [--secret S | --secret-file F | --course DIR]
    python -m tools.answers [--out _build/answers] --roster roster.csv [secret options]
    python -m tools.answers [--out _build/answers]                 # the book's numbers ("book")
    python -m tools.answers [--out _build/answers] --seed N        # the older per-seed key

(``make answers STUDENT=id``, ``make answers ROSTER=file.csv``, ``make answers``; ``SECRET=``,
``SECRET_FILE=`` or ``COURSE=`` give the course secret, by default ``_build/course/prp3-secret.txt``.)

For each student, ``OUT/<id>.html`` (parameters, reference answer to six significant
figures, unit, acceptance rule, recognised mistakes) and ``OUT/<id>.json``,
``{"student": id, "answers": {label: [numbers]}}`` for every numeric exercise. The roster
is the CSV nbgrader's ``db student import`` takes: a header with an ``id`` column, one
student per line. The numbers come from ``prp3lib.exercises.answer_key``, the function
whose references ``grade`` (the autograder) judges against, with the course's parameter
table ``prp3-params.json`` when the secret is the course's.
"""
from __future__ import annotations

import argparse
import csv
import html
import json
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


def answer_key(seed=None, student=None, secret=None, table=None):
    """The rows of the key: dicts with label, chapter, params, answer, unit, rule, mistakes.

    For ``student`` (an id, or "book") the numbers are ``prp3lib.exercises.answer_key``'s,
    with the course's parameter table ``table`` (a path or dict; ``{}``: none);
    otherwise those of ``seed``.
    """
    from prp3lib.exercises import answer_key as key_of, course_values, exercises, get, reference, values
    table = {} if table is None else table
    key = key_of(student, secret, table) if student is not None else None
    rows = []
    for label in exercises():
        ex = get(label)
        if key is not None:
            vals = course_values(label, student, secret, table)
            ref = np.array(key[label]) if label in key else reference(label)
        else:
            vals = values(label, seed)
            ref = reference(label, seed)
        rows.append({
            "label": label, "chapter": _chapter_of(ex), "kind": ex.kind,
            "key": key.get(label) if key is not None else None,
            "params": {k: ex.params[k].format(v) for k, v in vals.items()},
            "answer": (_fmt(ref) if ex.kind == "numeric" else
                       (str(ref) if ref is not None else "model answer: the folded solution of the reader edition")),
            "unit": ex.unit, "rule": ex.describe_tolerance() if ex.kind == "numeric" else "graded by hand",
            "mistakes": [hint for _, hint in ex.mistakes]})
    rows.sort(key=lambda r: (r["chapter"], r["label"]))
    return rows


def page(rows, seed, student=None):
    if student is not None:
        title = "Answer key, the book's numbers" if student == "book" else f"Answer key of {student}"
    else:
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


def read_roster(path):
    """The student ids of an nbgrader roster CSV (header with an ``id`` column)."""
    with open(path, newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        if not reader.fieldnames or "id" not in [f.strip() for f in reader.fieldnames]:
            raise ValueError(f"{path}: the roster needs a header line with an 'id' column")
        ids = [(row.get("id") or row.get(" id") or "").strip() for row in reader]
    ids = [i for i in ids if i]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ValueError(f"{path}: student ids listed twice: {dup}")
    if not ids:
        raise ValueError(f"{path}: no student ids")
    return ids


def write_sheet(out, student, secret=None, table=None):
    """Write ``OUT/<student>.html`` and ``OUT/<student>.json``; returns the JSON's path and its data."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows = answer_key(student=student, secret=secret, table=table)
    (out / f"{student}.html").write_text(page(rows, None, student))
    data = {"student": student, "answers": {r["label"]: r["key"] for r in rows if r["kind"] == "numeric"}}
    target = out / f"{student}.json"
    target.write_text(json.dumps(data, indent=1) + "\n")
    return target, data


def course_secret(secret=None, secret_file=None, course=None):
    """The course secret: given, from a file, or from the course directory's prp3-secret.txt."""
    from prp3lib.exercises import read_secret
    if secret:
        return secret
    if secret_file:
        return Path(secret_file).read_text().strip()
    return read_secret(course or ROOT / "_build" / "course")


def course_table(secret, course=None):
    """The course's parameter table (``COURSE/prp3-params.json``) if it was drawn with ``secret``, else {}.

    The table decides the class's numbers, as the grader's: a secret other than the
    course's (``--secret`` for another course) draws without it.
    """
    from prp3lib.exercises import PARAMS_FILE, SECRET_FILE
    course = Path(course or ROOT / "_build" / "course")
    path, mine = course / PARAMS_FILE, course / SECRET_FILE
    if secret and path.is_file() and mine.is_file() and mine.read_text().strip() == secret.strip():
        return path
    return {}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "_build" / "answers")
    ap.add_argument("--seed", default="", help="the older per-seed key (default: none)")
    ap.add_argument("--student", default="", help="one student id ('book': the book's numbers)")
    ap.add_argument("--roster", default="", help="an nbgrader roster CSV (header 'id')")
    ap.add_argument("--secret", default="", help="the course secret itself")
    ap.add_argument("--secret-file", default="", help="a file holding the course secret")
    ap.add_argument("--course", default="", help="the course directory (its prp3-secret.txt)")
    args = ap.parse_args(argv)
    if args.seed.strip():
        target, rows = write_key(args.out, int(args.seed))
        print(f"answer key: {len(rows)} exercises in {target}")
        return 0
    students = read_roster(args.roster) if args.roster.strip() else [args.student.strip() or "book"]
    secret = None
    if students != ["book"]:
        secret = course_secret(args.secret.strip(), args.secret_file.strip(), args.course.strip() or None)
    table = course_table(secret, args.course.strip() or None)
    for student in students:
        target, data = write_sheet(args.out, student, secret, table)
    print(f"answer sheets: {len(students)} student(s), {len(data['answers'])} numeric exercises each, in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
