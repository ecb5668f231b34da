"""Every chapter follows the skeleton of CONTRIBUTING.md.

The rules, checked on the MyST sources ``book/NN-*.md``:

* the first cell is the title (``# ...``) with the learning-objectives block;
* exactly one setup cell, tagged ``hide-cell``, with ``%matplotlib inline``,
  before every other code cell;
* at least one self-check: a code cell with an ``assert``;
* every exercise runs statement -> ``solution-start`` -> ``solution`` code
  cells (markdown may sit between them) -> ``solution-end`` -> a ``check``
  cell that calls ``check("<label>", answer)``; a written exercise (kind
  "written") has, between its statement and its ``solution-start``, one
  Markdown cell for the student's answer (``*Your answer:*``), and only it;
* every exercise label has a registered checker, and every registered checker
  a label in the book.

A broken rule is reported with the chapter and the cell (index, first line).
"""
from __future__ import annotations

import re

import jupytext
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

from prp3lib.exercises import exercises, get

from _shared import chapter_cells, chapter_sources

LABEL = re.compile(r"^:label: ex-(\S+)\s*$", re.M)
SOLUTION_END = "```{solution-end}\n```"
ANSWER_CELL = "*Your answer:*"


def _where(name, index, cells):
    first = cells[index].source.strip().splitlines()[0] if cells[index].source.strip() else ""
    return f"{name}, cell {index} ({first[:60]!r})"


def _tags(cell):
    return cell.metadata.get("tags", [])


def structure_problems(name, cells):
    """The rules that chapter ``name`` (its cells) breaks, one line each."""
    problems = []
    if not cells or cells[0].cell_type != "markdown" or not cells[0].source.startswith("# "):
        problems.append(f"{name}, cell 0: the chapter must open with its title (# ...)")
    elif ":::{admonition} Learning objectives" not in cells[0].source:
        problems.append(f"{name}, cell 0: no learning-objectives block (:::{{admonition}} Learning objectives)")
    code = [i for i, c in enumerate(cells) if c.cell_type == "code"]
    setup = [i for i in code if "hide-cell" in _tags(cells[i])]
    if len(setup) != 1:
        problems.append(f"{name}: {len(setup)} setup cells tagged hide-cell (one is required)")
    else:
        i = setup[0]
        if "%matplotlib inline" not in cells[i].source:
            problems.append(f"{_where(name, i, cells)}: the setup cell has no %matplotlib inline")
        if code and code[0] != i:
            problems.append(f"{_where(name, code[0], cells)}: a code cell runs before the setup cell")
    if not any(re.search(r"^\s*assert\b", cells[i].source, re.M) for i in code):
        problems.append(f"{name}: no self-check cell (a code cell with an assert)")
    for i, cell in enumerate(cells):
        if cell.cell_type != "markdown":
            continue
        for label in LABEL.findall(cell.source):
            problems += _exercise_problems(name, cells, i, label)
    return problems


def _exercise_problems(name, cells, i, label):
    where = _where(name, i, cells)
    if label not in exercises():
        return [f"{where}: exercise ex-{label} has no registered checker"]
    start = f"```{{solution-start}} ex-{label}\n:class: dropdown\n```"
    if get(label).kind == "written":
        if i + 1 >= len(cells) or cells[i + 1].cell_type != "markdown" \
                or not cells[i + 1].source.startswith(ANSWER_CELL):
            return [f"{where}: ex-{label}: a written exercise needs an answer cell ({ANSWER_CELL}) "
                    "right after its statement"]
        i += 1
    if i + 1 >= len(cells) or cells[i + 1].source != start:
        return [f"{where}: ex-{label}: the next cell must be its folded solution-start"]
    try:
        j = next(k for k in range(i + 2, len(cells)) if cells[k].source == SOLUTION_END)
    except StopIteration:
        return [f"{where}: ex-{label}: no solution-end after its solution-start"]
    out = []
    inside = cells[i + 2:j]
    sol = [c for c in inside if c.cell_type == "code"]
    if not sol:
        out.append(f"{where}: ex-{label}: no solution code cell between solution-start and solution-end")
    for k, c in enumerate(inside, start=i + 2):
        if c.cell_type == "code" and "solution" not in _tags(c):
            out.append(f"{_where(name, k, cells)}: ex-{label}: a code cell of the solution is not tagged solution")
        if c.cell_type == "markdown" and LABEL.search(c.source):
            out.append(f"{_where(name, k, cells)}: ex-{label}: another exercise inside its solution")
    if sol and not any(re.search(r"^answer\s*=", c.source, re.M) for c in sol):
        out.append(f"{where}: ex-{label}: the solution never sets answer = ...")
    if j + 1 >= len(cells) or "check" not in _tags(cells[j + 1]) \
            or f'check("{label}", answer)' not in cells[j + 1].source:
        out.append(f"{_where(name, j, cells)}: ex-{label}: solution-end must be followed by a cell tagged "
                   f'check that calls check("{label}", answer)')
    return out


NAMES = [p.stem for p in chapter_sources()]


def test_there_are_eleven_chapters_or_more():
    assert len(NAMES) >= 11 and NAMES[0] == "01-robot", NAMES


@pytest.mark.parametrize("name", NAMES)
def test_chapter_structure(name):
    problems = structure_problems(name, chapter_cells(name))
    assert not problems, "\n".join(problems)


def test_every_checker_has_an_exercise_and_every_exercise_a_checker():
    labels = {}
    for name in NAMES:
        for cell in chapter_cells(name):
            if cell.cell_type == "markdown":
                for label in LABEL.findall(cell.source):
                    assert label not in labels, f"ex-{label} in {labels.get(label)} and in {name}"
                    labels[label] = name
    orphans = sorted(set(exercises()) - set(labels))
    assert not orphans, f"checkers with no exercise in the book: {orphans}"
    missing = sorted(set(labels) - set(exercises()))
    assert not missing, f"exercises with no checker: {missing}"


# ---------------------------------------------------------------- the rules can fail
def _good_chapter(label):
    return [
        new_markdown_cell("# Title\n\n:::{admonition} Learning objectives\n:class: tip\n* one\n:::"),
        new_code_cell("%matplotlib inline\nx = 1", metadata={"tags": ["hide-cell"]}),
        new_code_cell("assert x == 1", metadata={"tags": ["hide-input"]}),
        new_markdown_cell(f":::{{exercise}}\n:label: ex-{label}\nStatement.\n:::"),
        new_markdown_cell(f"```{{solution-start}} ex-{label}\n:class: dropdown\n```"),
        new_code_cell("answer = 1", metadata={"tags": ["solution"]}),
        new_markdown_cell(SOLUTION_END),
        new_code_cell(f'check("{label}", answer)', metadata={"tags": ["check"]}),
    ]


def test_the_rules_name_the_chapter_and_the_cell():
    label = sorted(exercises())[0]
    assert structure_problems("99-demo", _good_chapter(label)) == []
    cells = _good_chapter(label)
    cells[5].metadata["tags"] = []                       # solution cell not tagged
    del cells[7]                                         # no check cell
    cells[1].metadata["tags"] = []                       # no setup cell
    problems = "\n".join(structure_problems("99-demo", cells))
    assert "99-demo, cell 5" in problems and "not tagged solution" in problems
    assert "99-demo, cell 6" in problems and "tagged check" in problems
    assert "0 setup cells" in problems
    cells = _good_chapter("no-such-exercise")
    assert "has no registered checker" in "\n".join(structure_problems("99-demo", cells))


def test_structure_reads_what_jupytext_reads():
    """The rules see the cells that the book and nbval see (a MyST round trip keeps them)."""
    nb = new_notebook(cells=_good_chapter(sorted(exercises())[0]))
    back = jupytext.reads(jupytext.writes(nb, fmt="md:myst"), fmt="md:myst")
    assert [c.source for c in back.cells] == [c.source for c in nb.cells]
    assert structure_problems("99-demo", back.cells) == []
