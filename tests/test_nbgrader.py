"""The nbgrader round trip on one chapter: course -> release -> two submissions -> autograde -> gradebook.

Marked ``coursework`` (make test-coursework): nbgrader executes the chapter twice, in the
course's grading kernel (tests/_course.py; tests/test_grading.py tries to cheat it).
"""
from __future__ import annotations

import re

import pytest
from _course import CHAPTER, COURSE, grade_id, make_course, nbgrader, notebook, solutions, submit


def _checked_labels(md):
    """The labels of the chapter's check cells, read from the MyST text (not by the tool under test)."""
    cells = re.findall(r"```\{code-cell\}[^\n]*\n:tags: \[([^\]]*)\]\n\n(.*?)```", md, re.S)
    return [re.search(r'check\("([\w-]+)"', src).group(1) for tags, src in cells if "check" in tags.split(", ")]


def _solution_cells(nb):
    return [c for c in nb.cells if c.metadata.get("nbgrader", {}).get("solution") and c.cell_type == "code"]


@pytest.mark.coursework
def test_round_trip():
    from nbgrader.api import Gradebook
    from prp3lib.exercises import get

    name = make_course(seed=None)
    labels = _checked_labels(CHAPTER.read_text())
    numeric = [label for label in labels if get(label).kind == "numeric"]
    written = [label for label in labels if get(label).kind == "written"]
    assert len(numeric) >= 2

    source = notebook("source", name)
    graded = [c.metadata["nbgrader"] for c in source.cells if c.metadata.get("nbgrader", {}).get("grade")]
    assert sorted(m["grade_id"] for m in graded if not m["solution"]) == sorted(f"{x}-check" for x in numeric)
    assert all(m["points"] == 1 for m in graded)

    release = notebook("release", name)
    answers = _solution_cells(release)
    assert len(answers) == len(numeric)
    for cell in answers:                                   # where to write, and no solution left
        assert cell.source.strip() == "answer = ...  # YOUR CODE HERE"
    assert "BEGIN SOLUTION" not in "\n".join(c.source for c in release.cells)

    worked = solutions(name)
    for student, wrong in (("alice", 0), ("bob", 2)):
        nb = notebook("release", name)
        for k, cell in enumerate(_solution_cells(nb)):
            cell.source = worked[grade_id(cell)]
            if k < wrong:
                cell.source += "\nanswer = 12345.678  # a wrong answer"
        submit(name, student, nb)
    nbgrader("autograde", name, "--force")

    with Gradebook(f"sqlite:///{COURSE / 'gradebook.db'}") as gb:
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
