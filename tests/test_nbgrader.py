"""The nbgrader round trip on one chapter: course -> release -> two submissions -> autograde -> gradebook.

Marked ``coursework`` (make test-coursework): nbgrader executes the chapter three times.
"""
from __future__ import annotations

import importlib.util
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parent.parent
CHAPTER = ROOT / "book" / "03-geometry.md"
NBGRADER = Path(sys.executable).with_name("nbgrader")


def _tool(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _checked_labels(md):
    """The labels of the chapter's check cells, read from the MyST text (not by the tool under test)."""
    cells = re.findall(r"```\{code-cell\}[^\n]*\n:tags: \[([^\]]*)\]\n\n(.*?)```", md, re.S)
    return [re.search(r'check\("([\w-]+)"', src).group(1) for tags, src in cells if "check" in tags.split(", ")]


def _nbgrader(course, *args):
    # nbgrader runs `alembic` from PATH: the venv's bin first
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"), MPLBACKEND="Agg",
               PATH=f"{NBGRADER.parent}{os.pathsep}{os.environ.get('PATH', '')}")
    res = subprocess.run([str(NBGRADER), *args], cwd=course, capture_output=True, text=True, env=env, timeout=600)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    return res


def _solution_cells(nb):
    return [c for c in nb.cells if c.metadata.get("nbgrader", {}).get("solution") and c.cell_type == "code"]


@pytest.mark.coursework
def test_round_trip(tmp_path):
    from nbgrader.api import Gradebook
    from prp3lib.exercises import get

    course_tool = _tool("course")
    course = tmp_path / "course"
    course_tool.write_course(course, [CHAPTER])
    name = CHAPTER.stem
    labels = _checked_labels(CHAPTER.read_text())
    numeric = [label for label in labels if get(label).kind == "numeric"]
    written = [label for label in labels if get(label).kind == "written"]
    assert len(numeric) >= 2

    source = nbformat.read(course / "source" / name / f"{name}.ipynb", as_version=4)
    graded = [c.metadata["nbgrader"] for c in source.cells if c.metadata.get("nbgrader", {}).get("grade")]
    assert sorted(m["grade_id"] for m in graded if not m["solution"]) == sorted(f"{x}-check" for x in numeric)
    assert all(m["points"] == 1 for m in graded)

    _nbgrader(course, "generate_assignment", name, "--force")
    release = nbformat.read(course / "release" / name / f"{name}.ipynb", as_version=4)
    answers = _solution_cells(release)
    assert len(answers) == len(numeric)
    for cell in answers:                                   # where to write, and no solution left
        assert cell.source.strip() == "answer = ...  # YOUR CODE HERE"
    assert "BEGIN SOLUTION" not in "\n".join(c.source for c in release.cells)

    solutions = {c.metadata["nbgrader"]["grade_id"]: c.source for c in _solution_cells(source)}
    for student, wrong in (("alice", 0), ("bob", 2)):
        nb = nbformat.read(course / "release" / name / f"{name}.ipynb", as_version=4)
        for k, cell in enumerate(_solution_cells(nb)):
            gid = cell.metadata["nbgrader"]["grade_id"]
            cell.source = solutions[gid].replace("### BEGIN SOLUTION\n", "").replace("\n### END SOLUTION", "")
            if k < wrong:
                cell.source += "\nanswer = 12345.678  # a wrong answer"
        target = course / "submitted" / student / name / f"{name}.ipynb"
        target.parent.mkdir(parents=True)
        nbformat.write(nb, target)
    _nbgrader(course, "autograde", name, "--force")

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        alice = gb.find_submission(name, "alice")
        bob = gb.find_submission(name, "bob")
        print(f"gradebook {name}: alice {alice.score}/{alice.max_score}, bob {bob.score}/{bob.max_score} "
              f"({len(numeric)} autograded checks, {len(written)} written answers graded by hand)")
        assert alice.max_score == len(numeric) + len(written)
        assert alice.score == len(numeric)
        assert bob.score == len(numeric) - 2
        bob_nb = gb.find_submission_notebook(name, name, "bob")
        failed = sorted(g.name for g in bob_nb.grades if g.auto_score == 0 and g.name.endswith("-check"))
        assert failed == sorted(f"{x}-check" for x in numeric[:2])
