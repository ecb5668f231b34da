#!/usr/bin/env python3
"""Write an nbgrader course directory from the book's chapters.

Usage::

    python -m tools.course [--out _build/course] [--seed N] [CHAPTER.md ...]
    cd _build/course && nbgrader generate_assignment 03-geometry     # then autograde, generate_feedback, export

The course directory holds ``nbgrader_config.py`` (the grading preprocessors,
the grading kernel ``prp3-grading`` that tools/course_setup.py makes in ``kernel/``)
and, for every chapter,
``source/NN-x/NN-x.ipynb``: the reader edition (tools/editions.py: Markdown that
JupyterLab renders, the statements with the seed's numbers, the install cell,
which also sets the seed) with nbgrader cell metadata:

* the worked solution of a numeric exercise becomes ONE solution cell,
  ``answer = ...`` in the release: its code sits between ``### BEGIN SOLUTION`` and
  ``### END SOLUTION`` (nbgrader's ``ClearSolutions.code_stub`` puts back
  ``answer = ...  # YOUR CODE HERE``); the markdown of the worked solution is left out;
* the exercise's check cell becomes an autograded test cell worth ``POINTS``,
  locked: it runs the student's ``check`` and prints the answer as one tagged line,
  which the grader judges in its own process (tools/prp3_grading.py, copied into
  the course directory with the settings ``prp3_course.json``);
* a written exercise (``kind="written"``) gets a manually graded markdown
  solution cell holding the model answer (the markdown of the folded solution),
  which the release replaces by "YOUR ANSWER HERE"; its check cell is left out;
* every other cell is kept, read-only for nbgrader (no metadata).

Personal numbers (one course directory for the whole class): the course secret
is ``prp3-secret.txt`` at the top of the course directory (random, written once,
kept when the directory is written again; never under ``source/``, so never
released). With ``--roster roster.csv`` (nbgrader's roster CSV, header ``id``)
the course directory and every assignment get ``prp3-params.json``, the parameter
values (not the answers) of every student, drawn for the class from the secret so
that at most three students share an answer (``prp3lib.exercises.params_table``;
writing the course again extends the table, every earlier row kept): nbgrader
releases it with the notebook, and the student's kernel reads its own row
(``JUPYTERHUB_USER``) to show and check the student's numbers. The grader computes
the references from the course's table (``prp3lib.exercises.answer_key``).
"""
from __future__ import annotations

import argparse
import json
import re
import secrets
import shutil
import sys
from pathlib import Path

import nbformat

from . import editions, prp3_grading

ROOT = editions.ROOT
POINTS = 1
_CHECK_CALL = re.compile(r"""check\(\s*["']([\w-]+)["']\s*,\s*answer\s*\)""")
CONFIG = '''"""nbgrader configuration of the prp3-book course (written by tools/course.py).

The grade is decided by the grader (prp3_grading.py, beside this file), not by the
student's kernel; the kernel runs as an unprivileged user with the student kit's
library (kernel/, made by tools/course_setup.py). See book/instructors.md.
"""
import importlib.util
import os
import sys
from pathlib import Path

os.umask(0o077)                      # what nbgrader writes here is the instructor's only
HERE = Path(__file__).resolve().parent
if "prp3_grading" not in sys.modules:   # this directory's module, not one found on a path
    _spec = importlib.util.spec_from_file_location("prp3_grading", HERE / "prp3_grading.py")
    sys.modules["prp3_grading"] = importlib.util.module_from_spec(_spec)
    _spec.loader.exec_module(sys.modules["prp3_grading"])
prp3_grading = sys.modules["prp3_grading"]
# the grading kernel's spec: kernel/share/kernels/prp3-grading (c.KernelSpecManager.kernel_dirs is ignored)
os.environ["JUPYTER_PATH"] = os.pathsep.join(
    [str(HERE / "kernel" / "share"), *filter(None, os.environ.get("JUPYTER_PATH", "").split(os.pathsep))])

c = get_config()  # noqa: F821
c.CourseDirectory.root = str(HERE)
c.CourseDirectory.course_id = "prp3-book"
c.CourseDirectory.db_url = "sqlite:///" + str(HERE / "gradebook.db")
# the student sees where to write: answer = ...
c.ClearSolutions.code_stub = {"python": "answer = ...  # YOUR CODE HERE"}
c.ClearSolutions.text_stub = "YOUR ANSWER HERE"
c.ExecutePreprocessor.timeout = 300
c.ExecutePreprocessor.kernel_name = "prp3-grading"
c.Autograde.sanitize_preprocessors = prp3_grading.SANITIZE
c.Autograde.autograde_preprocessors = prp3_grading.AUTOGRADE
c.OverwriteCells.add_missing_cells = True
'''


def _meta(grade_id, *, solution, grade, locked, points=None):
    meta = {"grade": grade, "grade_id": grade_id, "locked": locked, "schema_version": 3,
            "solution": solution, "task": False}
    if points is not None:
        meta["points"] = points
    return {"nbgrader": meta}


def course_notebook(nb, name="notebook", seed=None, substitutions=None, bibfile=None, config=None):
    """The nbgrader source notebook of a chapter (``nb``: the chapter as read by editions.read_chapter)."""
    from prp3lib.exercises import get
    config = config or editions.bookconfig.load()
    cells, in_gate, label, code, model = [], False, None, [], []
    seen = set()

    def flush_solution(check_label):
        kind = get(check_label).kind if check_label else "numeric"
        if kind == "written":
            text = "\n\n".join(model).strip() or "(model answer)"
            cell = nbformat.v4.new_markdown_cell(text)
            cell.metadata = _meta(f"{check_label}-written", solution=True, grade=True, locked=False,
                                  points=POINTS)
            cells.append(cell)
        elif code:
            cell = nbformat.v4.new_code_cell("### BEGIN SOLUTION\n" + "\n\n".join(code) + "\n### END SOLUTION")
            cell.metadata = _meta(f"{check_label}-answer", solution=True, grade=False, locked=False)
            cells.append(cell)
        code.clear()
        model.clear()
        return kind

    for index, cell in enumerate(nb.cells):
        kind = cell.get("cell_type")
        tags = editions.tags_of(cell)
        if kind == "markdown":
            lines = cell.source.splitlines(keepends=True)
            for line in lines:
                m = editions.DIRECTIVE.match(line.rstrip("\n"))
                if m and m.group("name") == "solution-start":
                    label = m.group("arg").strip().removeprefix("ex-")
            was = in_gate
            kept, in_gate, found = editions.split_markdown(lines, in_gate)
            if was or in_gate or found:
                inside = [ln for ln in lines if ln not in kept and not editions.DIRECTIVE.match(ln.rstrip("\n"))
                          and not re.match(r"^\s*(`{3,}|:{3,})\s*$", ln) and not re.match(r"^\s*:\w+:", ln)]
                if "".join(inside).strip():
                    model.append("".join(inside).strip())
            text = "".join(kept).strip("\n") if found else (cell.source if not was else "")
            if text.strip():
                cells.append(nbformat.v4.new_markdown_cell(text))
            if (was or found) and not in_gate and label and editions.is_written(label):
                flush_solution(label)           # a written answer is graded by hand, check cell or not
                seen.add(label)
            continue
        if kind != "code":
            continue
        if in_gate or "solution" in tags:
            code.append(cell.source)
            continue
        if "check" in tags:
            m = _CHECK_CALL.search(cell.source)
            if not m:
                raise editions.EditionError(f"{name}: check cell {index} has no check(\"label\", answer) call")
            check_label = m.group(1)
            if check_label in seen:
                if editions.is_written(check_label):
                    continue                     # its manually graded cell is already there
                raise editions.EditionError(f"{name}: exercise {check_label} is checked twice")
            seen.add(check_label)
            if flush_solution(check_label) == "written":
                continue
            test = nbformat.v4.new_code_cell(prp3_grading.check_cell_source(check_label))
            test.metadata = _meta(f"{check_label}-check", solution=False, grade=True, locked=True, points=POINTS)
            cells.append(test)
            continue
        cells.append(editions.clean_code(cell))
    out = nbformat.v4.new_notebook(cells=cells, metadata={
        "kernelspec": {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"},
        "language_info": {"name": "python"}, "prp3_edition": "course"})
    editions.finish(out, name, config, seed=seed, substitutions=substitutions, bibfile=bibfile, numbers=True)
    for k, c in enumerate(out.cells):
        c["id"] = f"c{k:03d}"
    return out


# ------------------------------------------------------------------ personal numbers
def keep_secret(out, secret=None):
    """The course secret of ``out``: the one given, else the existing prp3-secret.txt, else a new one."""
    from prp3lib.exercises import SECRET_FILE
    path = Path(out) / SECRET_FILE
    if secret is None and path.is_file():
        secret = path.read_text().strip()
    return secret or secrets.token_hex(32)


def write_secret(out, secret):
    from prp3lib.exercises import SECRET_FILE
    path = Path(out) / SECRET_FILE
    path.write_text(secret + "\n")
    path.chmod(0o600)
    return path


def keep_table(out, secret):
    """The parameter table of the course ``out`` if it has one drawn with ``secret``, else None.

    A course written again with the same secret extends its table (every existing
    row kept): a student added to the roster never changes another student's numbers.
    """
    from prp3lib.exercises import PARAMS_FILE, SECRET_FILE
    path, mine = Path(out) / PARAMS_FILE, Path(out) / SECRET_FILE
    if not (path.is_file() and mine.is_file() and mine.read_text().strip() == secret):
        return None
    return json.loads(path.read_text())


def write_params(out, roster, secret, existing=None):
    """Draw the class's table (:func:`prp3lib.exercises.params_table`) into ``OUT/prp3-params.json``.

    ``existing``: the course's earlier table (its rows are kept). Returns the table.
    """
    from prp3lib.exercises import PARAMS_FILE, params_table
    table = params_table(roster, secret, existing=existing)
    (Path(out) / PARAMS_FILE).write_text(json.dumps(table, indent=0, sort_keys=True) + "\n")
    return table


# ------------------------------------------------------------------ the course
def _keep_kernel_env(out):
    """Move an existing kernel environment (minutes of pip) aside, to survive the rewrite; its path or None."""
    env = Path(out) / "kernel" / "env"
    if not env.is_dir() or env.is_symlink():
        return None
    aside = Path(out).parent / f".{Path(out).name}-kernel-env"
    shutil.rmtree(aside, ignore_errors=True)
    env.rename(aside)
    return aside


def write_course(out, chapters=None, seed=None, roster=None, secret=None):
    """Write the course directory (emptied first, its secret kept); returns the source notebooks written.

    ``roster``: student ids; the course's parameter table ``prp3-params.json`` is then
    drawn for the class (an existing table of the same secret extended, its rows kept)
    and each assignment gets a copy.
    """
    from prp3lib.exercises import PARAMS_FILE
    out = Path(out)
    secret = keep_secret(out, secret)
    existing = keep_table(out, secret) if roster else None
    kept = _keep_kernel_env(out)
    if out.exists():
        shutil.rmtree(out)
    (out / "source").mkdir(parents=True)
    write_secret(out, secret)
    (out / "nbgrader_config.py").write_text(CONFIG)
    shutil.copyfile(Path(prp3_grading.__file__), out / "prp3_grading.py")
    (out / prp3_grading.SETTINGS_FILE).write_text(json.dumps({"seed": seed, "personal": bool(roster)},
                                                             indent=1) + "\n")
    if kept:
        (out / "kernel").mkdir()
        kept.rename(out / "kernel" / "env")
    if roster:
        write_params(out, roster, secret, existing)
    book = ROOT / "book"
    chapters = chapters or editions.book_chapters(book)
    subs = editions.edition_substitutions(seed)
    written = []
    for path in map(Path, chapters):
        nb = course_notebook(editions.read_chapter(path), str(path), seed, subs, book / "references.bib")
        nbformat.validate(nb)
        target = out / "source" / path.stem / f"{path.stem}.ipynb"
        target.parent.mkdir(parents=True)
        nbformat.write(nb, target)
        if roster:
            shutil.copyfile(out / PARAMS_FILE, target.parent / PARAMS_FILE)
        written.append(target)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("chapters", nargs="*", type=Path)
    ap.add_argument("--out", type=Path, default=ROOT / "_build" / "course")
    ap.add_argument("--seed", default="", help="the seed of the exercises' own numbers (default: none)")
    ap.add_argument("--roster", default="", help="nbgrader's roster CSV (header id): personal numbers")
    args = ap.parse_args(argv)
    seed = int(args.seed) if args.seed.strip() else None
    roster = None
    if args.roster.strip():
        from . import answers
        roster = answers.read_roster(args.roster.strip())
    written = write_course(args.out, args.chapters, seed, roster)
    print(f"nbgrader course: {len(written)} assignment(s) in {args.out}/source (seed {seed})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
