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
import warnings
from pathlib import Path

import numpy as np

import pytest

from prp3lib.exercises import answer_key, exercises, get, grade, params_table, student_values

ROOT = Path(__file__).resolve().parent.parent
SECRET = "a course secret for the tests"
CLASS = [f"s{k:03d}" for k in range(1, 121)]
#: The most students sharing an answer allowed over a class of 120.
MOST = 3


def most_sharing(label, answers):
    """The largest number of students (with oneself) whose answers the checker of ``label`` accepts
    for one student's, either way round."""
    ex = get(label)
    arrays = [np.asarray(a, dtype=float) for a in answers]
    most = 0
    for shape in {a.shape for a in arrays}:          # answers of another shape are never accepted
        refs = np.array([a.ravel() for a in arrays if a.shape == shape])
        tols = np.array([ex.tolerance(r).ravel() for r in refs])
        # took[i, j]: the checker accepts answer j for reference i, all pairs at once
        took = np.isfinite(refs).all(axis=1)[None, :] & np.all(
            np.abs(refs[None, :, :] - refs[:, None, :]) <= tols[:, None, :], axis=2)
        most = max(most, int((took | took.T).sum(axis=1).max()))
    return most


def test_sharing_counts_what_the_checker_accepts():
    """Two answers within three significant figures of each other are shared; 3 % apart they are not."""
    assert most_sharing("robot-2", [[0.2001], [0.2002], [0.3]]) == 2
    assert most_sharing("robot-2", [[0.2], [0.206], [0.3]]) == 1
    assert most_sharing("robot-1", [[0.1, -0.1, 0.1, 0.15]] * 4) == 4


def _class_table():
    with warnings.catch_warnings():
        warnings.simplefilter("error")          # no exercise falls back to a draw shared by more than 3
        return params_table(CLASS, SECRET)


@pytest.fixture(scope="module")
def table(computed_once):
    return computed_once("personal-numbers-table", _class_table)


@pytest.fixture(scope="module")
def sheets(table, computed_once):
    return computed_once("personal-numbers-sheets", lambda: {s: answer_key(s, SECRET, table) for s in CLASS})


def test_every_numeric_exercise_has_parameters():
    numeric = [lb for lb in exercises() if get(lb).kind == "numeric"]
    assert len(numeric) >= 38
    assert [lb for lb in numeric if not get(lb).params] == []


#: The chapters of the numeric exercises (a label is ``chapter-number``): the check of 120 sheets by parts.
CHAPTERS = sorted({lb.rsplit("-", 1)[0] for lb in exercises() if get(lb).kind == "numeric"})


@pytest.mark.slow
@pytest.mark.parametrize("chapter", CHAPTERS)
def test_no_answer_is_shared_by_more_than_three_of_120(sheets, chapter):
    labels = [lb for lb in answer_key("book", None) if lb.rsplit("-", 1)[0] == chapter]
    assert labels, chapter
    worst = {label: most_sharing(label, [sheets[s][label] for s in CLASS]) for label in labels}
    print("\nmost students sharing an answer (of 120):", dict(sorted(worst.items(), key=lambda kv: -kv[1])))
    assert {lb: n for lb, n in worst.items() if n > MOST} == {}


@pytest.mark.slow
def test_the_independent_draws_share_more_than_the_class_table():
    # the independent draws of each student (no table) share far more: the class's draw is what helps
    alone = [answer_key(s, SECRET, {})["virtual-work-3"] for s in CLASS]
    assert most_sharing("virtual-work-3", alone) > MOST


@pytest.mark.slow
def test_a_student_added_later_changes_no_earlier_numbers(table):
    more = params_table(CLASS + ["late1", "late2", "late3", "late4", "late5"], SECRET, existing=table)
    assert {s: more["students"][s] for s in CLASS} == table["students"]
    assert sorted(set(more["students"]) - set(CLASS)) == ["late1", "late2", "late3", "late4", "late5"]
    for label, ex in ((lb, get(lb)) for lb in ("robot-2", "geometry-2")):
        refs = [answer_key(s, SECRET, more)[label] for s in more["students"]]
        assert most_sharing(label, refs) <= MOST


@pytest.mark.slow
def test_grade_judges_with_the_course_table(table, sheets):
    """Each of 3 students' own answer passes; a classmate's not shared with them fails."""
    for student, other in (("s001", "s002"), ("s050", "s051"), ("s120", "s007")):
        for label in ("robot-2", "geometry-1", "virtual-work-3", "control-8"):
            ex = get(label)
            assert grade(label, sheets[student][label], student=student, secret=SECRET, table=table).ok
            mine, theirs = np.array(sheets[student][label]), np.array(sheets[other][label])
            if not (ex.accepts(mine, theirs) or ex.accepts(theirs, mine)):
                assert not grade(label, theirs, student=student, secret=SECRET, table=table).ok, label
    # a student not in the table: the independent draw, as before
    assert grade("robot-2", answer_key("x999", SECRET, {})["robot-2"], student="x999", secret=SECRET,
                 table=table).ok


def test_the_table_extends_and_refuses_bad_rosters():
    small = params_table(["s001", "s002"], SECRET)
    assert params_table(["s002", "s001"], SECRET) == small                    # the roster's order is not
    with pytest.raises(ValueError, match="twice"):
        params_table(["s001", "s001"], SECRET)
    with pytest.raises(ValueError, match="reserved"):
        params_table(["book"], SECRET)
    # an existing row is kept even when the secret now draws differently
    edited = json.loads(json.dumps(small))
    edited["students"]["s001"]["robot-2"] = {"m3": 5.5}
    assert params_table(["s001", "s003"], SECRET, existing=edited)["students"]["s001"]["robot-2"] == {"m3": 5.5}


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


def test_a_students_answers_need_the_secret_even_with_the_table():
    """The released table gives a student's numbers, never their answers: answer_key and grade
    refuse a student without the course secret (the oracle of the grading test used this)."""
    table = params_table(["s001"], SECRET)
    with pytest.raises(ValueError, match="secret"):
        answer_key("s001", None, table)
    with pytest.raises(ValueError, match="secret"):
        grade("robot-2", 0.2, student="s001", secret=None, table=table)
