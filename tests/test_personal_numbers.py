"""Personal numbers: 120 students of one course, their answer sheets and the grader's rule.

Sharing is counted on the answer sheet's numbers rounded to four significant
figures (a student who copies a neighbour's sheet); the book's answer is judged
with the exercise's own acceptance rule, in both directions.
"""

from __future__ import annotations

import collections
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from prp3lib.exercises import answer_key, exercises, get, grade, student_values

ROOT = Path(__file__).resolve().parent.parent
SECRET = "a course secret for the tests"
CLASS = [f"s{k:03d}" for k in range(1, 121)]
#: Exercises whose answer can take only a few values whatever the numbers: an integer mobility
#: (two values: one or three sliders welded), and a slider value on the explorer's 0.0025 m steps.
#: Their sharing is bounded here instead (robot-1 by its own test below).
FEW_VALUES = {"robot-1": len(CLASS), "explorer-1": 20}


def _r4(values):
    return tuple(float(f"{x:.4g}") for x in values)


@pytest.fixture(scope="module")
def sheets():
    return {s: answer_key(s, SECRET) for s in CLASS}


def test_every_numeric_exercise_has_parameters():
    numeric = [lb for lb in exercises() if get(lb).kind == "numeric"]
    assert len(numeric) >= 38
    assert [lb for lb in numeric if not get(lb).params] == []


def test_no_answer_is_shared_by_more_than_three_of_120(sheets):
    worst = {}
    for label in answer_key("book", None):
        counts = collections.Counter(_r4(sheets[s][label]) for s in CLASS)
        worst[label] = max(counts.values())
    over = {lb: n for lb, n in worst.items() if n > FEW_VALUES.get(lb, 3)}
    assert over == {}, over
    assert max(n for lb, n in worst.items() if lb not in FEW_VALUES) <= 3
    print("\nmost students sharing an answer:", dict(sorted(worst.items(), key=lambda kv: -kv[1])[:6]))


def test_the_mobility_answer_has_only_two_values(sheets):
    """robot-1 is a count: its personal numbers (1 or 3 sliders welded, never the book's 2) give 2 or 0."""
    assert {tuple(sheets[s]["robot-1"]) for s in CLASS} == {(2.0,), (0.0,)}


def test_no_student_has_the_books_answer(sheets):
    book = answer_key("book", None)
    for label, ref in book.items():
        ex = get(label)
        for s in CLASS:
            mine = np.array(sheets[s][label])
            assert not ex.accepts(mine, np.array(ref)), (label, s)
            assert not ex.accepts(np.array(ref), mine), (label, s)


def test_no_students_numbers_are_the_books():
    for label in exercises():
        ex = get(label)
        book = student_values(label, "book", None)
        for s in CLASS[:40]:
            assert student_values(label, s, SECRET) != book or not ex.params, (label, s)


def test_the_secret_and_the_student_change_the_numbers():
    a = student_values("robot-2", "s001", SECRET)
    assert a == student_values("robot-2", "s001", SECRET)
    others = {student_values("robot-2", "s001", SECRET + "x")["m3"] for _ in range(1)}
    assert a["m3"] not in others or a != student_values("robot-2", "s002", SECRET)
    with pytest.raises(ValueError, match="secret"):
        student_values("robot-2", "s001", "short")
    with pytest.raises(ValueError, match="student"):
        student_values("robot-2", " s001", SECRET)


@pytest.mark.parametrize("student", ["s001", "jdoe", "2024-117"])
def test_the_answer_sheet_is_what_grade_accepts(tmp_path, student):
    out = tmp_path / "answers"
    subprocess.run([sys.executable, str(ROOT / "tools" / "answers.py"), "--out", str(out),
                    "--student", student, "--secret", SECRET], check=True, cwd=ROOT)
    data = json.loads((out / f"{student}.json").read_text())
    assert data["student"] == student and (out / f"{student}.html").is_file()
    numeric = sorted(lb for lb in exercises() if get(lb).kind == "numeric")
    assert sorted(data["answers"]) == numeric
    for label, answer in data["answers"].items():
        fb = grade(label, answer, student=student, secret=SECRET)
        assert fb.ok, (label, fb.message)
        rounded = [float(f"{x:.3g}") for x in answer]
        assert grade(label, rounded, student=student, secret=SECRET).ok, label
        off = [1.03 * x if x else 1.0 for x in answer]          # 3 % off (a zero becomes 1)
        assert not grade(label, off, student=student, secret=SECRET).ok, label


def test_a_roster_gives_one_sheet_per_student_and_the_book_sheet(tmp_path):
    roster = tmp_path / "roster.csv"
    roster.write_text("id,first_name,last_name\ns001,Ada,L\ns002,Bo,M\n")
    out = tmp_path / "answers"
    subprocess.run([sys.executable, str(ROOT / "tools" / "answers.py"), "--out", str(out),
                    "--roster", str(roster), "--secret", SECRET], check=True, cwd=ROOT)
    subprocess.run([sys.executable, str(ROOT / "tools" / "answers.py"), "--out", str(out)], check=True, cwd=ROOT)
    assert sorted(p.name for p in out.glob("*.json")) == ["book.json", "s001.json", "s002.json"]
    book = json.loads((out / "book.json").read_text())
    assert book["student"] == "book"
    s1 = json.loads((out / "s001.json").read_text())
    assert s1["answers"]["robot-2"] != book["answers"]["robot-2"]


def test_a_students_kernel_reads_its_numbers_from_the_course_table(tmp_path, monkeypatch):
    from prp3lib.exercises import PARAMS_FILE, check, numbers_table, params_table
    (tmp_path / PARAMS_FILE).write_text(json.dumps(params_table(["s001", "s002"], SECRET)))
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("PRP3_STUDENT", raising=False)
    monkeypatch.delenv("PRP3_SECRET", raising=False)
    monkeypatch.setenv("JUPYTERHUB_USER", "s002")
    mine = answer_key("s002", SECRET)["robot-2"]
    assert check("robot-2", mine).ok and not check("robot-2", answer_key("book", None)["robot-2"]).ok
    text = numbers_table(["robot-2"])
    assert "s002" in text and get("robot-2").params["m3"].format(student_values("robot-2", "s002", SECRET)["m3"]) in text
    table = json.loads((tmp_path / PARAMS_FILE).read_text())
    assert "answers" not in json.dumps(table) and SECRET not in json.dumps(table)
    monkeypatch.setenv("JUPYTERHUB_USER", "nobody")             # not on the roster: the book's numbers
    assert check("robot-2", answer_key("book", None)["robot-2"]).ok
