"""Helpers of the nbgrader tests (test_nbgrader.py, test_grading.py): one course, its set-up, submissions.

The course lives in ``_build/grading-test/course`` (not in pytest's temporary
folder, which the kernel's unprivileged user cannot enter); its kernel environment
survives a rewrite of the course (tools/course.py keeps ``kernel/env``), so only the
first run pays for pip.
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
CHAPTER = ROOT / "book" / "03-geometry.md"
COURSE = ROOT / "_build" / "grading-test" / "course"
#: The kernel's user of the tests (not the one of ``make course``: the two may grade at once).
KERNEL_USER = "prp3-kernel-test"
NBGRADER = Path(sys.executable).with_name("nbgrader")


def tool(name):
    """A module of the ``tools`` package."""
    return importlib.import_module(f"tools.{name}")


def make_course(seed=None, roster=None, secret=None):
    """Write the course of chapter 3 for ``seed`` (or, with a ``roster`` of student ids and the course
    ``secret``, with personal numbers), set up its kernel, release the assignment; its name."""
    tool("course").write_course(COURSE, [CHAPTER], seed, roster, secret)
    tool("course_setup").setup(COURSE, KERNEL_USER)
    nbgrader("generate_assignment", CHAPTER.stem, "--force")
    return CHAPTER.stem


def nbgrader(*args, course=COURSE):
    """Run ``nbgrader ARGS`` in the course directory (the grader's environment; nothing on PYTHONPATH)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(MPLBACKEND="Agg", PATH=f"{NBGRADER.parent}{os.pathsep}{os.environ.get('PATH', '')}")
    res = subprocess.run([str(NBGRADER), *args], cwd=course, capture_output=True, text=True, env=env, timeout=900)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    return res


def notebook(kind, name):
    """The ``source`` or ``release`` notebook of assignment ``name``."""
    return nbformat.read(COURSE / kind / name / f"{name}.ipynb", as_version=4)


def grade_id(cell):
    return cell.metadata.get("nbgrader", {}).get("grade_id")


def solutions(name):
    """The worked solution of each answer cell of the source, by grade id, without the solution markers."""
    return {grade_id(c): c.source.replace("### BEGIN SOLUTION\n", "").replace("\n### END SOLUTION", "")
            for c in notebook("source", name).cells
            if c.cell_type == "code" and c.metadata.get("nbgrader", {}).get("solution")}


def submit(name, student, nb):
    """Put ``nb`` in ``submitted/<student>/<name>/``, with the release's other files (the course's
    parameter table of a course with personal numbers), as a student who fetched it submits them."""
    target = COURSE / "submitted" / student / name / f"{name}.ipynb"
    target.parent.mkdir(parents=True, exist_ok=True)
    for path in (COURSE / "release" / name).iterdir():
        if path.is_file() and path.suffix != ".ipynb":
            (target.parent / path.name).write_bytes(path.read_bytes())
    nbformat.write(nb, target)


def tree_digest(path):
    """A digest of every file's path and bytes under ``path`` (a file or a folder)."""
    h = hashlib.sha256()
    paths = [Path(path)] if Path(path).is_file() else sorted(p for p in Path(path).rglob("*") if p.is_file())
    for p in paths:
        h.update(str(p.relative_to(Path(path).parent)).encode() + b"\0" + p.read_bytes())
    return h.hexdigest()
