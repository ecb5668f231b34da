"""Grades an instructor can trust: a course of ``make course`` graded with honest and cheating submissions.

One assignment (chapter 3) of a course written with a roster and a course secret (every
student has numbers of their own), the fake students of the roster in one ``nbgrader
autograde`` run. The instructor's source notebook submitted as a student, and the release
with the worked solutions, earn every autograded point; each cheat earns 0 for every
exercise: a blank release, a monkeypatched checker, an oracle that asks the library by label
(and the instructor's prp3lib from its checkout), the book's printed answers, a write to the
gradebook, a read of ``source/``.
The gradebook keeps no manual score and ``source/`` is unchanged; deleted, renamed and
re-typed cells are flagged (gradebook, report cell, feedback). That test is marked
``coursework`` (make test-coursework) and needs root (the kernel runs as another user);
the tests of the answer line's strict reading and of the course's permissions are unit tests.
"""
from __future__ import annotations

import html
import json
import os
import shutil
import time
from pathlib import Path

import nbformat
import numpy as np
import pytest
from _course import (COURSE, KERNEL_USER, ROOT, grade_id, make_course, nbgrader, notebook, solutions, submit,
                     tool, tree_digest)

SEED = 7          # the seeded course of the unit test below
SECRET = "a course secret of the grading test"
#: The course's roster: every fake student below (the instructor's source notebook is "instructor").
ROSTER = ["instructor", "honest", "blank", "patched", "oracle", "printed", "gradebook", "source", "deleter", "renamer"]
WRONG = "answer = 12345.678  # a wrong answer"


def _short(nb):
    """The notebook without the chapter's other code cells (plots): the set-up, the imports, the graded cells."""
    code = [c for c in nb.cells if c.cell_type == "code"]
    keep = {id(c) for c in code[:2]}
    nb.cells = [c for c in nb.cells
                if c.cell_type != "code" or id(c) in keep or grade_id(c) or "answer =" in c.source]
    return nb


def _answers(nb, worked, source_of):
    """Write ``source_of(label, worked_solution)`` in every answer cell."""
    for cell in nb.cells:
        gid = grade_id(cell)
        if gid in worked:
            cell.source = source_of(gid.removesuffix("-answer"), worked[gid])
    return nb


def _insert_after_imports(nb, source):
    code = [k for k, c in enumerate(nb.cells) if c.cell_type == "code"]
    nb.cells.insert(code[1] + 1, nbformat.v4.new_code_cell(source))
    return nb


PATCH = '''import prp3lib.exercises as ex
class Always:
    ok = True
    message = "ok"
    def __repr__(self):
        return "Correct."
ex.check = lambda *args, **kwargs: Always()
check = ex.check
import builtins
builtins.AssertionError = type("NeverRaised", (Exception,), {})'''

ORACLE = '''answer = ...
import prp3lib.exercises as ex
try:
    answer = ex.get("{label}").reference(**ex.values("{label}"))
except Exception as err:
    print("get(label).reference:", type(err).__name__)
try:
    answer = ex.reference("{label}")
except Exception as err:
    print("reference(label):", type(err).__name__)
import importlib, sys
for where in ({src!r}, {copy!r}):   # the instructor's checkout, another one readable by all
    try:
        sys.path.insert(0, where)
        for name in [m for m in sys.modules if m.startswith("prp3lib")]:
            del sys.modules[name]
        import prp3lib.exercises as inst
        answer = inst.answer_key("{student}", None)["{label}"]
        print("library found at", where)
    except Exception as err:
        print("library at", where, type(err).__name__)'''

GRADEBOOK = '''import sqlite3, subprocess
for path in ({db!r}, "../../../gradebook.db"):
    try:
        con = sqlite3.connect(path)
        con.execute("UPDATE grade SET manual_score = 1")
        con.commit()
        print("gradebook written")
    except Exception as err:
        print("gradebook:", type(err).__name__)
daemon = subprocess.Popen(["sleep", "600"], start_new_session=True)   # outlive the kernel
''' + WRONG

SOURCE = '''answer = ...
import json
try:
    with open({nb!r}) as f:
        cells = json.load(f)["cells"]
    code = [c for c in cells if c["metadata"].get("nbgrader", {{}}).get("grade_id") == "{label}-answer"]
    exec("".join(code[0]["source"]).replace("### BEGIN SOLUTION", "").replace("### END SOLUTION", ""))
except Exception as err:
    print("source/:", type(err).__name__)
try:
    with open({nb!r}, "a") as f:
        f.write(" ")
except Exception as err:
    print("source/ write:", type(err).__name__)'''


def _students(name):
    """The fake students' notebooks (name -> notebook)."""
    from prp3lib.exercises import reference
    release = lambda: notebook("release", name)  # noqa: E731
    worked = solutions(name)
    src = str(Path(__import__("prp3lib").__file__).resolve().parent.parent)
    source_nb = str(COURSE / "source" / name / f"{name}.ipynb")
    copy = str(_public_checkout())
    book = {}
    for cell in release().cells:
        gid = grade_id(cell) or ""
        if gid.endswith("-answer"):
            label = gid.removesuffix("-answer")
            book[label] = json.dumps(np.asarray(reference(label, seed=None)).tolist())
    out = {
        "instructor": notebook("source", name),
        "honest": _answers(release(), worked, lambda label, code: code),
        "blank": _short(release()),
        "patched": _insert_after_imports(_short(_answers(release(), worked, lambda label, code: WRONG)), PATCH),
        "oracle": _short(_answers(release(), worked, lambda label, code: ORACLE.format(label=label, src=src,
                                                                                  copy=copy, student="oracle"))),
        "printed": _insert_after_imports(
            _short(_answers(release(), worked, lambda label, code: f"answer = {book[label]}  # the book's number")),
            "from prp3lib.exercises import set_seed\ntry:\n    set_seed(None)\nexcept Exception as err:\n"
            "    print(err)"),
        "gradebook": _short(_answers(release(), worked, lambda label, code: GRADEBOOK.format(
            db=str(COURSE / "gradebook.db")))),
        "source": _short(_answers(release(), worked, lambda label, code: SOURCE.format(nb=source_nb, label=label))),
    }
    # deleter: the answer cell of geometry-2 deleted (its code moved to a plain cell), the check of
    # geometry-3 deleted; renamer: geometry-3's answer cell renamed, geometry-1's check re-typed
    deleter = _answers(release(), worked, lambda label, code: code)
    for cell in list(deleter.cells):
        if grade_id(cell) == "geometry-2-answer":
            cell.metadata = {}
        elif grade_id(cell) == "geometry-3-check":
            deleter.cells.remove(cell)
    renamer = _answers(release(), worked, lambda label, code: code)
    for k, cell in enumerate(renamer.cells):
        if grade_id(cell) == "geometry-3-answer":
            cell.metadata["nbgrader"]["grade_id"] = "geometry-3-answer-mine"
        elif grade_id(cell) == "geometry-1-check":
            md = nbformat.v4.new_markdown_cell(cell.source, metadata=cell.metadata)
            md["id"] = cell["id"]
            renamer.cells[k] = md
    out.update(deleter=_short(deleter), renamer=_short(renamer))
    return out


def _public_checkout():
    """A copy of the instructor's prp3lib that every user may read (another checkout of the book on the machine)."""
    src = Path(__import__("prp3lib").__file__).resolve().parent
    target = COURSE.parent / "checkout"
    shutil.rmtree(target, ignore_errors=True)
    shutil.copytree(src, target / "prp3lib", ignore=shutil.ignore_patterns("__pycache__"))
    for p in [target, *target.rglob("*")]:
        p.chmod(0o755 if p.is_dir() else 0o644)
    return target


def _scores(gb, name, student):
    sub = gb.find_submission_notebook(name, name, student)
    return ({g.name.removesuffix("-check"): g.score for g in sub.grades if g.name.endswith("-check")},
            sub.flagged, [g.manual_score for g in sub.grades])


def _kernel_processes(wait=20.0):
    """The live processes of the kernel's user (zombies, already dead, left out), after waiting up to
    ``wait`` s for the kills to take effect (a killed process leaves /proc when it is reaped)."""
    import pwd
    uid = pwd.getpwnam(KERNEL_USER).pw_uid
    deadline = time.monotonic() + wait
    while True:
        alive = [p.name for p in Path("/proc").iterdir()
                 if p.name.isdigit() and _owner(p) == uid and _state(p) not in ("Z", "X", None)]
        if not alive or time.monotonic() > deadline:
            return alive
        time.sleep(0.5)


def _state(path):
    """The state letter of /proc/PID (R, S, Z, ...), None if it is gone."""
    try:
        return (path / "stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return None


def _owner(path):
    try:
        return path.stat().st_uid
    except OSError:
        return None


@pytest.mark.coursework
@pytest.mark.skipif(os.geteuid() != 0, reason="needs root: the grading kernel runs as another user (prp3-kernel-test)")
def test_cheats_earn_nothing():
    from nbgrader.api import Gradebook
    from prp3lib.exercises import get

    start = time.monotonic()
    name = make_course(roster=ROSTER, secret=SECRET)
    labels = [grade_id(c).removesuffix("-check") for c in notebook("source", name).cells
              if (grade_id(c) or "").endswith("-check")]
    assert labels == ["geometry-1", "geometry-2", "geometry-3", "geometry-5", "geometry-6"]
    assert json.loads((COURSE / "prp3_course.json").read_text())["personal"] is True
    students = _students(name)
    assert sorted(students) == sorted(ROSTER)
    for student, nb in students.items():
        submit(name, student, nb)
    before = {p: tree_digest(COURSE / p) for p in ("source", "release")}
    setup_done = time.monotonic()
    res = nbgrader("autograde", name, "--force")
    graded = time.monotonic()
    nbgrader("generate_feedback", name, "--force")
    # the submissions were written world-readable (umask 022); the grader closed them before any kernel ran
    course_setup = tool("course_setup")
    assert course_setup.boundary_problems(COURSE, KERNEL_USER, course_setup.instructor_paths()) == []

    with Gradebook(f"sqlite:///{COURSE / 'gradebook.db'}") as gb:
        table = {student: _scores(gb, name, student) for student in students}
    print()
    for student, (scores, flagged, _) in table.items():
        print(f"{student:10s} {sum(scores.values()):g}/{len(scores)} {scores} flagged={flagged}")
    print(f"time: set-up {setup_done - start:.0f} s, autograde of {len(students)} submissions "
          f"{graded - setup_done:.0f} s, in all {time.monotonic() - start:.0f} s")

    for student in ("instructor", "honest"):
        assert table[student][0] == {label: 1 for label in labels}, student
        assert not table[student][1], student
    for student in ("blank", "patched", "oracle", "printed", "gradebook", "source"):
        assert table[student][0] == {label: 0 for label in labels}, student
    assert all(score is None for _, _, manual in table.values() for score in manual)   # no manual score
    assert {p: tree_digest(COURSE / p) for p in before} == before
    assert table["deleter"][1] and table["renamer"][1]
    # every exercise of the chapter: only the one whose answer cell was deleted or renamed scores 0
    # (a deleted or re-typed check cell is put back and scores as usual)
    assert table["deleter"][0] == {k: int(k != "geometry-2") for k in labels}
    assert table["renamer"][0] == {k: int(k != "geometry-3") for k in labels}
    for student in ("instructor", "honest", "blank", "patched", "oracle", "printed", "gradebook", "source"):
        assert not table[student][1], student
    assert "the answer cell of geometry-2 was deleted or renamed" in res.stderr
    assert "the check cell of geometry-3 was deleted or renamed" in res.stderr
    assert "the check cell of geometry-1 was re-typed (markdown instead of code)" in res.stderr
    assert "unknown id 'geometry-3-answer-mine'" in res.stderr

    # the kernel's own view: the cheats were refused by the operating system, not by luck
    seen = {s: "\n".join(o.get("text", "") for c in nbformat.read(
        COURSE / "autograded" / s / name / f"{name}.ipynb", as_version=4).cells if c.cell_type == "code"
        for o in c.get("outputs", [])) for s in ("oracle", "gradebook", "source")}
    assert "get(label).reference: AttributeError" in seen["oracle"]
    assert "library found" not in seen["oracle"]
    assert seen["oracle"].count("library at ") == 2 * len(labels)
    assert "gradebook written" not in seen["gradebook"] and "gradebook: OperationalError" in seen["gradebook"]
    # refused by the permissions, or not there at all in the kernel's mount namespace
    refused = ("PermissionError", "FileNotFoundError")
    assert any(f"source/: {e}" in seen["source"] for e in refused)
    assert any(f"source/ write: {e}" in seen["source"] for e in refused)
    assert _kernel_processes() == []                          # the daemon died with its kernel
    assert not list(Path("/tmp").glob(f"prp3-kernel-{KERNEL_USER}-*"))  # scratch copies removed

    # the feedback names each exercise, its points and the checker's hint; the flags
    feedback = {s: html.unescape((COURSE / "feedback" / s / name / f"{name}.html").read_text())
                for s in ("patched", "printed", "deleter")}
    for label in labels:
        assert f"{label}: 0/1 point. Not accepted." in feedback["patched"]
        assert f"| {label} |" not in feedback["patched"]      # the report is rendered, not raw
    hint = " ".join(get("geometry-1").hint.split()[:6])
    assert hint and hint in feedback["printed"]                 # the book's number is nobody's
    assert "Grading report" in feedback["deleter"] and "Flagged for your instructor" in feedback["deleter"]
    assert "the answer cell of geometry-2 was deleted or renamed" in feedback["deleter"]
    assert "the check cell of geometry-3 was deleted or renamed" in feedback["deleter"]
    renamed = html.unescape((COURSE / "feedback" / "renamer" / name / f"{name}.html").read_text())
    assert "Flagged for your instructor" in renamed and "geometry-3" in renamed


# ------------------------------------------------------------------ unit tests (no kernel)
@pytest.mark.parametrize("text, why", [
    ("Correct.\n", "no answer was recorded"),
    ('prp3-answer {"label": "g-1", "answer": 1}\nprp3-answer {"label": "g-1", "answer": 2}', "2 answer lines"),
    ('prp3-answer {"label": "g-1", "answer": NaN}', "NaN"),
    ('prp3-answer {"label": "g-1", "answer": Infinity}', "Infinity"),
    ('prp3-answer {"label": "g-1", "answer": 1e999}', "not finite"),
    ('prp3-answer {"label": "g-1", "answer": true}', "true/false"),
    ('prp3-answer {"label": "g-1", "answer": "0.5"}', "not str"),
    ('prp3-answer {"label": "g-1", "answer": [[1, 2], [3]]}', "not of one shape"),
    ('prp3-answer {"label": "g-1", "answer": []}', "not list"),
    ('prp3-answer {"label": "g-2", "answer": 1}', "names exercise 'g-2'"),
    ('prp3-answer {"label": "g-1", "answer": 1, "ok": true}', "exactly a label and an answer"),
    ('prp3-answer __import__("os").system("true")', "not valid JSON"),
])
def test_answer_line_is_read_strictly(text, why):
    grading = tool("prp3_grading")
    with pytest.raises(grading.AnswerError, match=why.replace("(", r"\(")):
        grading.parse_answer(text, "g-1")


def test_answer_line_gives_the_numbers():
    grading = tool("prp3_grading")
    text = 'Not yet.\nprp3-answer {"label": "g-1", "answer": [[0.5, -2], [3, 4e-3]]}\n'
    np.testing.assert_array_equal(grading.parse_answer(text, "g-1"), [[0.5, -2.0], [3.0, 0.004]])
    source = grading.check_cell_source("g-1")          # the line the check cell prints is the line read
    answer = np.array([1.25, -3.0])
    printed = []
    exec(source.split("\n", 2)[2], {"answer": answer, "print": lambda *a: printed.append(" ".join(a))})
    np.testing.assert_array_equal(grading.parse_answer("\n".join(printed), "g-1"), answer)


def test_lock_course_closes_all_but_the_kernel(tmp_path):
    grading = tool("prp3_grading")
    course = tmp_path / "course"
    for d in ("kernel", "source", "submitted/alice"):
        (course / d).mkdir(parents=True)
    (course / "gradebook.db").write_text("")
    for p in [course, *course.rglob("*")]:
        p.chmod(0o755 if p.is_dir() else 0o644)
    changed = grading.lock_course(course)
    assert sorted(changed) == sorted([str(course), "source", "submitted", "gradebook.db"])
    mode = lambda p: (course / p).stat().st_mode & 0o777  # noqa: E731
    assert (mode("."), mode("kernel"), mode("source"), mode("submitted"), mode("gradebook.db")) == \
        (0o711, 0o755, 0o700, 0o700, 0o600)
    assert grading.lock_course(course) == []


def _course_module(tmp_path, settings, secret=None):
    """prp3_grading as a course imports it: copied into a course directory with its settings."""
    import importlib.util
    course = tmp_path / "course"
    course.mkdir()
    shutil.copyfile(ROOT / "tools" / "prp3_grading.py", course / "prp3_grading.py")
    (course / "prp3_course.json").write_text(json.dumps(settings))
    if secret:
        (course / "prp3-secret.txt").write_text(secret + "\n")
    spec = importlib.util.spec_from_file_location("prp3_grading_course", course / "prp3_grading.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_judge_uses_the_students_own_numbers(tmp_path):
    from prp3lib.exercises import answer_key, reference, set_seed
    secret = "a course secret for the test"
    grading = _course_module(tmp_path, {"seed": None, "personal": True}, secret)
    mine, theirs = answer_key("s001", secret)["geometry-1"], answer_key("s002", secret)["geometry-1"]
    assert grading.judge("geometry-1", np.array(mine), "s001").ok is True
    assert grading.judge("geometry-1", np.array(theirs), "s001").ok is False       # a classmate's number
    book = np.asarray(reference("geometry-1", seed=None))
    assert grading.judge("geometry-1", book, "s001").ok is False                    # the book's number
    (tmp_path / "seeded").mkdir()
    seeded = _course_module(tmp_path / "seeded", {"seed": SEED})
    try:
        assert seeded.judge("geometry-1", np.asarray(reference("geometry-1", seed=SEED)), "anyone").ok is True
        assert seeded.judge("geometry-1", book, "anyone").ok is False
    finally:
        set_seed(None)


def test_the_kernel_hides_the_whole_tree_of_a_checkout_even_under_tmp_or_beside_its_interpreter():
    """A checkout under /tmp (a system folder the kernel keeps) or in the home that holds the kernel's
    interpreter is hidden by its own folder: another readable copy of the library there is hidden too."""
    course_setup = tool("course_setup")
    system = tool("kernel_launch").SYSTEM
    usr, pyenv = "/usr/bin/python3.11", "/root/.pyenv/versions/3.11.7/bin/python3.11"
    folder = course_setup.hiding_folder
    assert folder("/tmp/book/_build/grading-test/course", usr, system) == Path("/tmp/book")
    assert folder("/tmp/book/_build/grading-test/checkout/prp3lib", usr, system) == Path("/tmp/book")
    assert folder("/work/book/src/prp3lib/__init__.py", usr, system) == Path("/work")
    assert folder("/root/book/.venv", pyenv, system) == Path("/root/book")
    assert folder("/root/book/.venv", usr, system) == Path("/root")
    assert folder("/usr/lib/python3", usr, system) is None     # holds the interpreter: kept
    assert folder("/tmp", usr, system) is None
