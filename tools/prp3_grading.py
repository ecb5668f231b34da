"""Grading of the prp3-book course outside the student's code (nbgrader 0.9.6 preprocessors).

tools/course.py copies this module into the course directory as ``prp3_grading.py``;
the course's ``nbgrader_config.py`` imports it from its own directory and puts its
preprocessors around nbgrader's defaults (:data:`SANITIZE`, :data:`AUTOGRADE`).

The verdict is the grader's, not the kernel's:

* each check cell prints one tagged line, ``prp3-answer {"label": ..., "answer": ...}``
  (:func:`check_cell_source`), the student's answer as numbers;
* :class:`JudgeAnswers`, in the grader's process after ``Execute``, reads that line as
  data (strict JSON: numbers and lists of numbers, nothing evaluated), judges it with
  :func:`judge` against the reference of THAT student's numbers, and rewrites the
  check cell's outputs: an ``error`` output when the answer is not accepted, so
  that nbgrader's ``SaveAutoGrades`` records 0, none when it is (full points);
* :class:`CheckStructure`, before nbgrader restores the locked cells, compares the
  submission's graded cells with the gradebook's: a deleted, renamed or re-typed answer
  or check cell is flagged (an exercise whose answer cell is gone scores 0, for the
  instructor to look at); :class:`GradingReport` writes a markdown report cell at the
  top of the notebook (each exercise, its points, the checker's message, the flags;
  it is in the feedback), marks the submitted notebook ``flagged`` in the gradebook
  and logs every flag;
* :class:`StudentKernel`, before ``Execute``, gives the kernel the student's id
  (``PRP3_STUDENT``) and closes the course directory to the kernel's user
  (:func:`lock_course`); the kernel itself runs as that user, with the student kit's
  library, in a scratch copy of the submission's folder (``kernel/``, made by
  tools/course_setup.py).
"""
from __future__ import annotations

import html
import json
import math
import os
import stat
from pathlib import Path

import numpy as np
from nbconvert.preprocessors import ClearMetadataPreprocessor
from nbformat.notebooknode import NotebookNode
from nbformat.v4 import new_markdown_cell, new_output
from nbgrader.api import Gradebook
from nbgrader.preprocessors import (AssignLatePenalties, CheckCellMetadata, ClearOutput, DeduplicateIds,
                                    Execute, IgnorePattern, LimitOutput, NbGraderPreprocessor,
                                    OverwriteCells, OverwriteKernelspec, SaveAutoGrades)

HERE = Path(__file__).resolve().parent
#: The course's settings (seed, kernel user), written by tools/course.py beside this module.
SETTINGS_FILE = "prp3_course.json"
#: The tag that starts the one line per check cell the grader reads.
TAG = "prp3-answer"
#: The suffixes of the graded cells' ids: answer (solution), check (autograded), written (by hand).
PARTS = {"answer": "-answer", "check": "-check", "written": "-written"}
#: Where the sanitize stage leaves its findings for the autograde stage (notebook metadata).
META = "prp3_grading"
MAX_NUMBERS = 10_000
#: The course directory's entries the kernel's user may reach (the kernel's environment).
OPEN_ENTRIES = ("kernel",)


# ------------------------------------------------------------------ the check cell and its line
def check_cell_source(label):
    """The source of exercise ``label``'s check cell: the student's check, and the line the grader reads.

    >>> print(check_cell_source("geometry-1").splitlines()[1])
    print(check("geometry-1", answer))
    """
    return ("from prp3lib.exercises import check\n"
            f'print(check("{label}", answer))\n'
            "# The line the grader reads: your answer as numbers (the grade is decided outside this notebook).\n"
            "import json, numpy\n"
            f'print("{TAG}", json.dumps({{"label": "{label}", '
            '"answer": numpy.asarray(answer, dtype=float).tolist()}))')


class AnswerError(ValueError):
    """The check cell's output holds no answer the grader can read (the message says why)."""


def _reject_constant(name):
    raise AnswerError(f"the answer holds {name}, not a finite number")


def _numbers(value, depth=0):
    if isinstance(value, bool):
        raise AnswerError("the answer holds true/false, not a number")
    if isinstance(value, (int, float)):
        if not math.isfinite(float(value)):
            raise AnswerError("the answer is not finite")
        return float(value)
    if isinstance(value, list) and value and depth < 4:
        return [_numbers(v, depth + 1) for v in value]
    raise AnswerError(f"the answer must be a number or a list of numbers, not {type(value).__name__}")


def parse_answer(text, label):
    """The answer of ``label`` read from a check cell's standard output, as a float array.

    Exactly one line must start with :data:`TAG`; its JSON must be an object with
    exactly the keys ``label`` (equal to ``label``) and ``answer`` (a number or a
    nested list of finite numbers of one shape). Nothing is evaluated.

    >>> parse_answer('Not yet.\\nprp3-answer {"label": "a-1", "answer": [1, 2.5]}\\n', "a-1")
    array([1. , 2.5])
    >>> parse_answer('prp3-answer {"label": "a-2", "answer": 1}', "a-1")
    Traceback (most recent call last):
    ...
    prp3_grading.AnswerError: the answer line names exercise 'a-2', not 'a-1'
    """
    lines = [ln for ln in str(text).splitlines() if ln.startswith(TAG + " ")]
    if not lines:
        raise AnswerError("no answer was recorded: the check cell did not finish (is answer set to a number?)")
    if len(lines) > 1:
        raise AnswerError(f"{len(lines)} answer lines instead of one")
    payload = lines[0][len(TAG) + 1:]
    if len(payload) > 40 * MAX_NUMBERS:
        raise AnswerError("the answer line is too long")
    try:
        data = json.loads(payload, parse_constant=_reject_constant)
    except json.JSONDecodeError as err:
        raise AnswerError(f"the answer line is not valid JSON ({err.msg})") from None
    if not isinstance(data, dict) or set(data) != {"label", "answer"}:
        raise AnswerError("the answer line must hold exactly a label and an answer")
    if data["label"] != label:
        raise AnswerError(f"the answer line names exercise {data['label']!r}, not {label!r}")
    try:
        arr = np.asarray(_numbers(data["answer"]), dtype=float)
    except ValueError as err:                     # a ragged list
        if isinstance(err, AnswerError):
            raise
        raise AnswerError("the answer's lists are not of one shape") from None
    if arr.size > MAX_NUMBERS:
        raise AnswerError(f"the answer has {arr.size} numbers, more than {MAX_NUMBERS}")
    return arr


# ------------------------------------------------------------------ the verdict
def settings(course=HERE):
    """The course's settings (``prp3_course.json``: seed, kernel user)."""
    return json.loads((Path(course) / SETTINGS_FILE).read_text())


def judge(label, answer, student):
    """The verdict (``prp3lib.exercises.Feedback``) on ``answer`` to ``label`` for ``student``'s numbers.

    The one place that knows where the reference comes from: the instructor's
    prp3lib, in the grader's process. A course with personal numbers (written with
    a roster: ``"personal": true`` in the settings) judges against the student's own
    reference: the numbers the course's table ``prp3-params.json`` of this directory
    gave the student, else those drawn from the course secret ``prp3-secret.txt``
    (``prp3lib.exercises.grade``); any other course against the course's seed.
    """
    from prp3lib import exercises
    if settings().get("personal"):
        table = HERE / exercises.PARAMS_FILE
        return exercises.grade(label, answer, student=student, secret=exercises.read_secret(HERE),
                               table=table if table.is_file() else {})
    exercises.set_seed(settings().get("seed"))
    return exercises.check(label, answer)


def _label(grade_id, part):
    suffix = PARTS[part]
    return grade_id[:-len(suffix)] if grade_id and grade_id.endswith(suffix) else None


def _graded_id(cell):
    return cell.get("metadata", {}).get("nbgrader", {}).get("grade_id")


def _split(grade_id):
    for part, suffix in PARTS.items():
        if grade_id.endswith(suffix):
            return grade_id[:-len(suffix)], part
    return grade_id, "other"


# ------------------------------------------------------------------ the course directory
def lock_course(course=HERE):
    """Close the course directory to everyone but its owner, except :data:`OPEN_ENTRIES`.

    The directory itself is 0711 (enter, not list); every other entry loses its
    group and other permissions (nbgrader's gradebook, source/, submitted/,
    autograded/, feedback/, this module, the settings). Returns the entries changed.
    """
    course = Path(course)
    changed = []
    if stat.S_IMODE(course.stat().st_mode) != 0o711:
        course.chmod(0o711)
        changed.append(str(course))
    for entry in course.iterdir():
        if entry.name in OPEN_ENTRIES or entry.is_symlink():
            continue
        mode = stat.S_IMODE(entry.stat().st_mode)
        if mode & 0o077:
            entry.chmod(mode & 0o700)
            changed.append(entry.name)
    return changed


class StudentKernel(NbGraderPreprocessor):
    """Before ``Execute``: the student's id for the kernel (``PRP3_STUDENT``); the course closed to it."""

    def preprocess(self, nb, resources):
        os.environ["PRP3_STUDENT"] = str(resources["nbgrader"]["student"])
        changed = lock_course()
        if changed:
            self.log.warning("prp3 grading: closed to the kernel's user: %s", ", ".join(changed))
        return nb, resources


# ------------------------------------------------------------------ structure
class CheckStructure(NbGraderPreprocessor):
    """Sanitize stage, before ``OverwriteCells``: flag deleted, renamed, re-typed or duplicated graded cells."""

    def preprocess(self, nb, resources):
        ids = resources["nbgrader"]
        with Gradebook(ids["db_url"]) as gb:
            source = gb.find_notebook(ids["notebook"], ids["assignment"])
            expected = {c.name: c.cell_type for c in source.source_cells}
        found = {}
        for cell in nb.cells:
            gid = _graded_id(cell)
            if gid:
                found.setdefault(gid, []).append(cell.cell_type)
        flags = []
        for name, cell_type in expected.items():
            label, part = _split(name)
            if part == "other":
                continue
            if name not in found:
                problem = "was deleted or renamed"
            elif any(t != cell_type for t in found[name]):
                problem = f"was re-typed ({', '.join(found[name])} instead of {cell_type})"
            elif len(found[name]) > 1:
                problem = f"appears {len(found[name])} times"
            else:
                continue
            flags.append({"label": label, "part": part, "message": f"the {part} cell of {label} {problem}"})
        for name in found:
            if name not in expected:
                flags.append({"label": _split(name)[0], "part": "unknown",
                              "message": f"a cell carries the unknown id {name!r} (a renamed cell?)"})
        for cell in nb.cells:       # a plain cell now: nbgrader 0.9.6 fails on a solution cell without id
            if _graded_id(cell) and _graded_id(cell) not in expected:
                del cell.metadata["nbgrader"]
        for flag in flags:
            self.log.warning("prp3 grading: %s/%s: %s", ids["student"], ids["notebook"], flag["message"])
        nb.metadata[META] = {"flags": flags}
        return nb, resources


# ------------------------------------------------------------------ judging
def _verdict_outputs(label, points, ok, message):
    head = f"{label}: {points if ok else 0:g}/{points:g} point{'s' if points != 1 else ''}. "
    text = head + ("Correct. " if ok else "Not accepted. ") + message + "\n"
    outputs = [new_output("stream", name="stdout", text=text)]
    if not ok:
        outputs.append(new_output("error", ename="NotAccepted", evalue=message,
                                  traceback=[f"NotAccepted: {message}"]))
    return outputs


class JudgeAnswers(NbGraderPreprocessor):
    """After ``Execute``: judge each check cell's answer line in the grader's process; rewrite its outputs."""

    def preprocess(self, nb, resources):
        student = resources["nbgrader"]["student"]
        flags = nb.metadata.pop(META, {}).get("flags", [])
        no_answer_cell = {f["label"] for f in flags if f["part"] in ("answer", "unknown")}
        verdicts = {}
        for cell in nb.cells:
            meta = cell.get("metadata", {}).get("nbgrader", {})
            label = _label(meta.get("grade_id"), "check")
            if cell.cell_type != "code" or not meta.get("grade") or label is None:
                continue
            points = float(meta.get("points", 0))
            stdout = "".join(o.get("text", "") for o in cell.get("outputs", [])
                             if o.get("output_type") == "stream" and o.get("name") == "stdout")
            if label in no_answer_cell:
                ok, message = False, ("flagged: the answer cell of this exercise was deleted, renamed or "
                                      "re-typed; your instructor will look at it.")
            else:
                try:
                    feedback = judge(label, parse_answer(stdout, label), student)
                    ok, message = feedback.ok is True, feedback.message
                except AnswerError as err:
                    ok, message = False, f"No answer could be read: {err}."
                except Exception as err:            # a bug of the grader, not of the student
                    ok, message = False, f"The grader failed ({type(err).__name__}: {err}); flagged."
                    flags.append({"label": label, "part": "grader", "message": f"{label}: {message}"})
                    self.log.error("prp3 grading: %s: %s", label, message)
            cell.outputs = _verdict_outputs(label, points, ok, message)
            verdicts[label] = {"ok": ok, "points": points, "message": message}
        resources[META] = {"flags": flags, "verdicts": verdicts}
        return nb, resources


# ------------------------------------------------------------------ report
def _cell_text(text):
    return html.escape(" ".join(str(text).split())).replace("|", "&#124;")


class GradingReport(NbGraderPreprocessor):
    """After ``SaveAutoGrades``: the report cell, ``SubmittedNotebook.flagged``, the log."""

    def preprocess(self, nb, resources):
        ids = resources["nbgrader"]
        found = resources.get(META, {})
        flags, verdicts = found.get("flags", []), found.get("verdicts", {})
        rows = []
        with Gradebook(ids["db_url"]) as gb:
            sub = gb.find_submission_notebook(ids["notebook"], ids["assignment"], ids["student"])
            grades = {g.name: g for g in sub.grades}
            for cell in nb.cells:
                gid = _graded_id(cell)
                if gid not in grades or not cell.metadata["nbgrader"].get("grade"):
                    continue
                grade, (label, part) = grades[gid], _split(gid)
                if part == "check":
                    message = verdicts.get(label, {}).get("message", "not judged")
                elif part == "written":
                    message = "Written answer: graded by your instructor."
                else:
                    message = ""
                score = "to be graded" if grade.score is None and grade.needs_manual_grade else f"{grade.score:g}"
                rows.append(f"| {label} | {score} / {grade.max_score:g} | {_cell_text(message)} |")
            if flags:
                sub.flagged = True
                gb.db.commit()
        lines = ["## Grading report", "",
                 "Each exercise, its points and what the grader says (it judged your answers with "
                 "your own numbers, outside your notebook).", "",
                 "| exercise | points | the grader's message |", "|---|---|---|", *rows]
        if flags:
            lines += ["", "**Flagged for your instructor:**", ""]
            lines += [f"- {_cell_text(f['message'])}" for f in flags]
            self.log.warning("prp3 grading: %s/%s flagged (%d problem(s))", ids["student"], ids["notebook"],
                             len(flags))
        report = new_markdown_cell("\n".join(lines))
        report.metadata = {META: "report"}
        nb.cells = [c for c in nb.cells if c.get("metadata", {}).get(META) != "report"]
        nb.cells.insert(0, NotebookNode(report))
        return nb, resources


#: nbgrader's sanitize preprocessors with the structure check before OverwriteCells.
SANITIZE = [ClearOutput, DeduplicateIds, OverwriteKernelspec, CheckStructure, OverwriteCells, CheckCellMetadata]
#: nbgrader's autograde preprocessors with the student's kernel, the judge and the report around them.
AUTOGRADE = [StudentKernel, Execute, JudgeAnswers, IgnorePattern, ClearMetadataPreprocessor, LimitOutput,
             SaveAutoGrades, AssignLatePenalties, GradingReport, CheckCellMetadata]
__all__ = ["AUTOGRADE", "SANITIZE", "AnswerError", "CheckStructure", "GradingReport", "JudgeAnswers",
           "StudentKernel", "check_cell_source", "judge", "lock_course", "parse_answer", "settings"]
