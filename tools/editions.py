#!/usr/bin/env python3
"""Write the notebook editions of the book from its MyST Markdown chapters.

Usage::

    python tools/editions.py reader  [--book book] [--out _build/notebooks] [CHAPTER.md ...]
    python tools/editions.py student [--book book] [--out _build/student]   [CHAPTER.md ...]

The chapters ``book/NN-*.md`` (MyST Markdown notebooks, read with jupytext) are
the only source of the book. This tool turns them into ``.ipynb`` files, without
outputs, that a reader downloads or nbval executes; nothing under ``book/`` is
written.

Both editions rewrite the links between chapters (``02-frames.md``) to the
notebooks of the same edition (``02-frames.ipynb``).

The **reader** edition keeps every cell. The **student** edition has

* every cell tagged ``solution`` removed;
* the gated solutions of sphinx-exercise removed: a markdown
  ``{solution-start}`` directive, everything after it up to and including the
  matching ``{solution-end}`` directive (markdown and code cells alike); a
  plain ``{solution}`` directive is removed too. A markdown cell that holds an
  exercise statement before a directive keeps the statement;
* every cell tagged ``check`` replaced by two code cells, both tagged
  ``nbval-skip`` (nbval does not run them): ``answer = ...  # your answer``
  and the check call itself;
* every other cell kept as it is.

Local files that the kept markdown cells show (``![...](path)``, ``{image}``
or ``{figure}`` directives) are copied along, at the same relative path.

The tool exits with status 1, after writing what it could, if a chapter has
a ``{solution-start}`` without its ``{solution-end}``.
"""
from __future__ import annotations

import argparse
import copy
import re
import shutil
import sys
from pathlib import Path

import jupytext
import nbformat

ROOT = Path(__file__).resolve().parent.parent
ANSWER_SOURCE = "answer = ...  # your answer"
SKIP_TAG = "nbval-skip"
#: Where each edition goes by default.
DEFAULT_OUT = {"reader": ROOT / "_build" / "notebooks", "student": ROOT / "_build" / "student"}

#: The opening line of a MyST directive: a fence of ``` or ~~~ or :::, then {name}.
_DIRECTIVE = re.compile(r"^(?P<indent>\s*)(?P<fence>`{3,}|~{3,}|:{3,})\{(?P<name>[\w:-]+)\}(?P<arg>.*)$")
_SOLUTION_NAMES = {"solution", "solution-start", "solution-end"}
_IMAGE_LINK = re.compile(r"!\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
_IMAGE_DIRECTIVE = re.compile(r"^\s*(?:`{3,}|:{3,})\{(?:image|figure)\}\s*(\S+)\s*$", re.M)
#: A link to another chapter's source: ``](02-frames.md`` or ``](02-frames.md#anchor``.
_CHAPTER_LINK = re.compile(r"\]\((\d\d-[\w-]+)\.md(?=[#)])")


class EditionError(Exception):
    """A notebook that cannot be turned into a student edition (e.g. an unclosed solution)."""


def _closes(line, fence):
    """Does ``line`` close a directive opened with ``fence``?"""
    s = line.strip()
    return len(s) >= len(fence) and set(s) == {fence[0]}


def _split_markdown(lines, in_solution):
    """Drop the solution parts of one markdown cell.

    Returns ``(kept_lines, in_solution, found)``: the lines outside any
    solution, whether a gated solution is still open at the end of the cell,
    and whether the cell contained a solution directive at all.
    """
    kept, found = [], False
    i = 0
    while i < len(lines):
        line = lines[i]
        m = _DIRECTIVE.match(line.rstrip("\n"))
        if m and m.group("name") in _SOLUTION_NAMES:
            found = True
            fence, name = m.group("fence"), m.group("name")
            j = i + 1
            while j < len(lines) and not _closes(lines[j], fence):
                j += 1
            i = j + 1                              # past the closing fence (or the end)
            if name == "solution-start":
                in_solution = True
            elif name == "solution-end":
                in_solution = False
            continue
        if not in_solution:
            kept.append(line)
        i += 1
    return kept, in_solution, found


def _tags(cell):
    return list(cell.get("metadata", {}).get("tags", []) or [])


def _clean_code(cell):
    cell = copy.deepcopy(cell)
    cell["outputs"] = []
    cell["execution_count"] = None
    cell.get("metadata", {}).pop("execution", None)
    return cell


def _answer_cells(check_cell, index):
    """The two cells that replace a check cell: the answer placeholder and the check call."""
    tags = [t for t in _tags(check_cell) if t not in ("check", SKIP_TAG)]
    base = check_cell.get("id") or f"cell-{index}"
    answer = nbformat.v4.new_code_cell(ANSWER_SOURCE)
    answer["metadata"] = {"tags": ["answer", SKIP_TAG]}
    answer["id"] = f"{base}-answer"[:64]
    check = _clean_code(check_cell)
    check["metadata"] = dict(check.get("metadata", {}), tags=tags + ["check", SKIP_TAG])
    return [answer, check]


def student_notebook(nb, name="notebook"):
    """The student edition of a notebook (a new NotebookNode; ``nb`` is not changed).

    Raises
    ------
    EditionError
        If a ``{solution-start}`` has no ``{solution-end}``.
    """
    out = copy.deepcopy(nb)
    cells = []
    in_solution = False
    opened_at = None
    for index, cell in enumerate(nb.cells):
        kind = cell.get("cell_type")
        if kind == "markdown":
            lines = cell.source.splitlines(keepends=True)
            was_open = in_solution
            kept, in_solution, found = _split_markdown(lines, in_solution)
            if in_solution and not was_open:
                opened_at = index
            if not found:
                if not was_open:
                    cells.append(copy.deepcopy(cell))
                continue
            text = "".join(kept).strip("\n")
            if text.strip():
                new = copy.deepcopy(cell)
                new["source"] = text
                cells.append(new)
            continue
        if in_solution:
            continue
        tags = _tags(cell)
        if "solution" in tags:
            continue
        if kind == "code" and "check" in tags:
            cells.extend(_answer_cells(cell, index))
            continue
        cells.append(_clean_code(cell) if kind == "code" else copy.deepcopy(cell))
    if in_solution:
        raise EditionError(f"{name}: the {{solution-start}} of cell {opened_at} has no {{solution-end}}")
    out.cells = cells
    out.metadata.pop("widgets", None)
    out.metadata["prp3_edition"] = "student"
    return out


def local_assets(nb):
    """Relative paths of local files shown by the notebook's markdown cells."""
    found = []
    for cell in nb.cells:
        if cell.get("cell_type") != "markdown":
            continue
        for path in _IMAGE_LINK.findall(cell.source) + _IMAGE_DIRECTIVE.findall(cell.source):
            if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", path) or path.startswith(("/", "#")):
                continue
            found.append(path.split("#")[0].split("?")[0])
    return sorted(set(found))


def reader_notebook(nb, name="notebook"):
    """The reader edition of a notebook: every cell, no output (a new NotebookNode)."""
    out = copy.deepcopy(nb)
    out.cells = [_clean_code(c) if c.get("cell_type") == "code" else copy.deepcopy(c) for c in nb.cells]
    out.metadata["prp3_edition"] = "reader"
    return out


EDITIONS = {"reader": reader_notebook, "student": student_notebook}


def link_notebooks(nb):
    """Point the links between chapters at the notebooks (``02-frames.md`` -> ``02-frames.ipynb``)."""
    for cell in nb.cells:
        if cell.get("cell_type") == "markdown":
            cell["source"] = _CHAPTER_LINK.sub(r"](\1.ipynb", cell.source)
    return nb


def read_chapter(path):
    """A chapter's MyST Markdown source as a notebook (jupytext), with stable cell ids."""
    nb = jupytext.read(path, fmt="md:myst")
    stem = Path(path).stem
    for k, cell in enumerate(nb.cells):
        cell["id"] = f"{stem[:2]}-{k:03d}"
    nb.metadata.pop("jupytext", None)
    nb.metadata.setdefault("language_info", {"name": "python", "pygments_lexer": "ipython3"})
    return nb


def book_chapters(book):
    """The chapter sources of the book: ``NN-*.md`` in ``book``, sorted."""
    return sorted(p for p in Path(book).glob("[0-9][0-9]-*.md"))


def write_edition(chapters, book, out, edition="student"):
    """Write the ``edition`` of ``chapters`` (MyST sources under ``book``) into ``out``.

    Returns
    -------
    written : list of Path
    problems : list of str
    """
    make = EDITIONS[edition]
    book, out = Path(book), Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written, problems = [], []
    for path in chapters:
        path = Path(path)
        try:
            nb = link_notebooks(make(read_chapter(path), name=str(path)))
        except EditionError as exc:
            problems.append(str(exc))
            continue
        nbformat.validate(nb)
        target = out / path.with_suffix(".ipynb").name
        nbformat.write(nb, target)
        written.append(target)
        for asset in local_assets(nb):
            src = (path.parent / asset).resolve()
            dst = target.parent / asset
            if src.is_file():
                dst.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, dst)
            else:
                problems.append(f"{path}: shows {asset}, which does not exist")
    return written, problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("edition", choices=sorted(EDITIONS), help="which edition to write")
    ap.add_argument("chapters", nargs="*", type=Path, help="chapter sources (default: BOOK/NN-*.md)")
    ap.add_argument("--book", type=Path, default=ROOT / "book", help="the book's folder (default book/)")
    ap.add_argument("--out", type=Path, default=None,
                    help="output folder (default _build/notebooks or _build/student)")
    ap.add_argument("--clean", action="store_true", help="empty the output folder first")
    args = ap.parse_args(argv)
    out = args.out or DEFAULT_OUT[args.edition]
    chapters = args.chapters or book_chapters(args.book)
    if args.clean and out.exists():
        shutil.rmtree(out)
    written, problems = write_edition(chapters, args.book, out, args.edition)
    for problem in problems:
        print(f"error: {problem}", file=sys.stderr)
    print(f"{args.edition} edition: {len(written)} notebook(s) in {out}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
