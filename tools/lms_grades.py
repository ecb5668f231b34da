#!/usr/bin/env python3
"""Turn nbgrader's grades export into one row per student, as a learning-management system imports it.

Usage::

    nbgrader export --to grades.csv                         # in the course directory
    python -m tools.lms_grades grades.csv --out grades-lms.csv

``nbgrader export`` writes one row per student and assignment (``assignment, duedate,
timestamp, student_id, last_name, first_name, email, raw_score, late_submission_penalty,
score, max_score``). Gradebooks of learning-management systems (Moodle, Canvas, ...) import
one row per student, with one column per graded item and a column that identifies the
student (the email, or the id the roster gave). This writes ``student_id, email, last_name,
first_name``, one column per assignment (its score; empty when the student did not submit)
and ``total``; the second line gives each column's maximum (``max`` in ``student_id``),
which the import maps to the item's maximum grade.
"""
from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

ID_COLUMNS = ("student_id", "email", "last_name", "first_name")


def pivot(rows):
    """The LMS table (header, rows) of nbgrader's export rows (dicts)."""
    assignments = sorted({r["assignment"] for r in rows})
    students, maxima = {}, {}
    for r in rows:
        s = students.setdefault(r["student_id"], {k: r.get(k, "") for k in ID_COLUMNS})
        if r.get("timestamp"):                      # an empty timestamp: no submission
            s[r["assignment"]] = float(r["score"])
        maxima[r["assignment"]] = float(r["max_score"])
    header = [*ID_COLUMNS, *assignments, "total"]
    table = [{"student_id": "max", **{a: maxima[a] for a in assignments}, "total": sum(maxima.values())}]
    for sid in sorted(students):
        s = students[sid]
        s["total"] = sum(s.get(a, 0.0) for a in assignments)
        table.append(s)
    return header, table


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("grades", type=Path, help="the CSV of `nbgrader export`")
    ap.add_argument("--out", type=Path, default=Path("grades-lms.csv"))
    args = ap.parse_args(argv)
    with open(args.grades, newline="") as f:
        rows = list(csv.DictReader(f))
    missing = {"assignment", "student_id", "score", "max_score", "timestamp"} - set(rows[0] if rows else ())
    if missing:
        raise SystemExit(f"{args.grades}: not an nbgrader grades export (no column {', '.join(sorted(missing))})")
    header, table = pivot(rows)
    with open(args.out, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=header, restval="")
        writer.writeheader()
        writer.writerows(table)
    print(f"{args.out}: {len(table) - 1} student(s), {len(header) - len(ID_COLUMNS) - 1} assignment(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
