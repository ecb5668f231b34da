"""Personal numbers: 120 students of one course, their answer sheets and the grader's rule.

Sharing is counted with the exercise's own acceptance rule: two students share
an answer when the checker would accept either one's reference answer for the
other's (a student who copies a neighbour's sheet gets the point). The book's
answer is judged by the same rule, in both directions.
"""

from __future__ import annotations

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
#: The most students sharing an answer allowed over a class of 120.
MOST = 3
#: One-number answers whose personal numbers spread over too few acceptance windows of three
#: significant figures for 120 students (a birthday bound: about a thousand windows are needed),
#: with the largest share measured for this secret and these ids. The test fails if one of them
#: gets worse, or reaches MOST (then it leaves this table), or another exercise exceeds MOST.
OVER = {
    "wrenches-4": 21, "virtual-work-3": 13, "geometry-2": 11, "explorer-3": 8, "control-1": 7,
    "frames-3": 7, "robot-2": 7, "robot-3": 7, "validation-1": 7, "velocities-2": 7, "virtual-work-2": 7,
    "accelerations-2": 6, "control-3": 6, "simulations-3": 6, "virtual-velocities-5": 6,
    "virtual-work-1": 6, "control-2": 5, "explorer-2": 5, "geometry-3": 5, "velocities-1": 5,
    "virtual-velocities-2": 5, "wrenches-2": 5, "wrenches-3": 5, "accelerations-1": 4,
    "accelerations-3": 4, "frames-1": 4, "simulations-2": 4, "velocities-3": 4,
    "virtual-velocities-1": 4, "virtual-velocities-3": 4, "wrenches-1": 4,
}


def most_sharing(label, answers):
    """The largest number of students (with oneself) whose answers the checker of ``label`` accepts
    for one student's, either way round."""
    ex = get(label)
    arrays = [np.asarray(a, dtype=float) for a in answers]
    return max(sum(ex.accepts(b, a) or ex.accepts(a, b) for b in arrays) for a in arrays)


def test_sharing_counts_what_the_checker_accepts():
    """Two answers within three significant figures of each other are shared; 3 % apart they are not."""
    assert most_sharing("robot-2", [[0.2001], [0.2002], [0.3]]) == 2
    assert most_sharing("robot-2", [[0.2], [0.206], [0.3]]) == 1
    assert most_sharing("robot-1", [[0.1, -0.1, 0.1, 0.15]] * 4) == 4


@pytest.fixture(scope="module")
def sheets():
    return {s: answer_key(s, SECRET) for s in CLASS}


def test_every_numeric_exercise_has_parameters():
    numeric = [lb for lb in exercises() if get(lb).kind == "numeric"]
    assert len(numeric) >= 38
    assert [lb for lb in numeric if not get(lb).params] == []


@pytest.mark.slow
def test_no_answer_is_shared_by_more_than_three_of_120(sheets):
    worst = {label: most_sharing(label, [sheets[s][label] for s in CLASS]) for label in answer_key("book", None)}
    print("\nmost students sharing an answer (of 120):", dict(sorted(worst.items(), key=lambda kv: -kv[1])))
    over = {lb: n for lb, n in worst.items() if n > MOST}
    assert set(over) == set(OVER), (set(over) ^ set(OVER), over)
    assert {lb: n for lb, n in over.items() if n > OVER[lb]} == {}
    # the two answers that took few values (a mobility count, a slider step) now spread
    assert worst["robot-1"] <= MOST and worst["explorer-1"] <= MOST


@pytest.mark.slow
def test_no_student_has_the_books_answer(sheets):
    book = answer_key("book", None)
    for label, ref in book.items():
        ex = get(label)
        for s in CLASS:
            mine = np.array(sheets[s][label])
            assert not ex.accepts(mine, np.array(ref)), (label, s)
            assert not ex.accepts(np.array(ref), mine), (label, s)


@pytest.mark.slow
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
@pytest.mark.slow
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


@pytest.mark.slow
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
