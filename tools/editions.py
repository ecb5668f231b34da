#!/usr/bin/env python3
"""Write the notebook editions of the book from its MyST Markdown chapters.

Usage::

    python -m tools.editions reader  [--book book] [--out _build/notebooks] [--seed N] [CHAPTER.md ...]
    python -m tools.editions student [--book book] [--out _build/student]   [--seed N] [CHAPTER.md ...]
    python -m tools.editions student --format myst --out _build/student-src/book   # the student site's sources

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
* before the removed solution of a written exercise (``kind="written"`` in
  prp3lib.exercises), a markdown cell tagged ``answer`` for the student's text,
  unless the chapter has one there already (a cell that starts "*Your answer");
* every other cell kept as it is.

Both notebook editions (``--format ipynb``, the default) are made to read cleanly
in JupyterLab, Colab or a JupyterHub:

* a first code cell, tagged ``remove-cell``, installs prp3lib when it is not
  importable (from ``repository.url`` of _config.yml: tools/bookconfig.py) and,
  for a seed, sets the seed of the exercises' own numbers;
* the MyST markup of the markdown cells becomes plain Markdown
  (tools/myst2md.py): exercise statements, admonitions, figures, citations,
  the ``{{ name }}`` substitutions of the statements (with the numbers of the seed,
  ``--seed`` or ``PRP3_SEED``), links to the appendices (to the site, or plain text).

``--format myst`` writes the student edition as MyST Markdown sources instead
(directives and substitutions kept, for the student site's Sphinx build; the
install cell is there too, hidden by its ``remove-cell`` tag).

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

from . import bookconfig, myst2md

ROOT = Path(__file__).resolve().parent.parent
ANSWER_SOURCE = "answer = ...  # your answer"
#: A markdown cell of the chapter that is already the place of a written answer ("*Your answer:*").
_YOUR_ANSWER = re.compile(r"^\s*\*{1,2}Your answer", re.I)
WRITTEN_SOURCE = "**Your answer** (written; your instructor grades it): *double-click here and write it.*"
SKIP_TAG = "nbval-skip"
#: Where each edition goes by default.
DEFAULT_OUT = {"reader": ROOT / "_build" / "notebooks", "student": ROOT / "_build" / "student"}

#: The opening line of a MyST directive: a fence of ``` or ~~~ or :::, then {name}.
DIRECTIVE = re.compile(r"^(?P<indent>\s*)(?P<fence>`{3,}|~{3,}|:{3,})\{(?P<name>[\w:-]+)\}(?P<arg>.*)$")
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


def split_markdown(lines, in_solution):
    """Drop the solution parts of one markdown cell.

    Returns ``(kept_lines, in_solution, found)``: the lines outside any
    solution, whether a gated solution is still open at the end of the cell,
    and whether the cell contained a solution directive at all.
    """
    kept, found = [], False
    i = 0
    while i < len(lines):
        line = lines[i]
        m = DIRECTIVE.match(line.rstrip("\n"))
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


def _gate_labels(lines):
    """The exercise labels of the ``{solution-start} ex-LABEL`` directives among ``lines``."""
    out = []
    for line in lines:
        m = DIRECTIVE.match(line.rstrip("\n"))
        if m and m.group("name") == "solution-start":
            out.append(m.group("arg").strip().removeprefix("ex-"))
    return out


def _has_params(label):
    """Has ``label`` parameters (numbers a student gets their own of)? Unknown labels have none."""
    try:
        from prp3lib.exercises import get
        return bool(get(label).params)
    except (ImportError, KeyError):
        return False


def is_written(label):
    """Is ``label`` a written exercise (graded by hand)? Unknown labels are not."""
    try:
        from prp3lib.exercises import get
        return get(label).kind == "written"
    except (ImportError, KeyError):
        return False


def tags_of(cell):
    """The tags of a notebook cell, a list (empty when it has none)."""
    return list(cell.get("metadata", {}).get("tags", []) or [])


def clean_code(cell):
    """A copy of a code cell without outputs, execution count or execution metadata."""
    cell = copy.deepcopy(cell)
    cell["outputs"] = []
    cell["execution_count"] = None
    cell.get("metadata", {}).pop("execution", None)
    return cell


def _answer_cells(check_cell, index):
    """The two cells that replace a check cell: the answer placeholder and the check call."""
    tags = [t for t in tags_of(check_cell) if t not in ("check", SKIP_TAG)]
    base = check_cell.get("id") or f"cell-{index}"
    answer = nbformat.v4.new_code_cell(ANSWER_SOURCE)
    answer["metadata"] = {"tags": ["answer", SKIP_TAG]}
    answer["id"] = f"{base}-answer"[:64]
    check = clean_code(check_cell)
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
            kept, in_solution, found = split_markdown(lines, in_solution)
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
            labels = _gate_labels(lines)
            has_cell = bool(cells) and _YOUR_ANSWER.match(cells[-1].get("source", ""))
            if labels and is_written(labels[-1]) and not has_cell:
                answer = nbformat.v4.new_markdown_cell(WRITTEN_SOURCE)
                answer["metadata"] = {"tags": ["answer"]}
                answer["id"] = f"{cell.get('id') or index}-written"[:64]
                cells.append(answer)
            continue
        if in_solution:
            continue
        tags = tags_of(cell)
        if "solution" in tags:
            continue
        if kind == "code" and "check" in tags:
            cells.extend(_answer_cells(cell, index))
            continue
        cells.append(clean_code(cell) if kind == "code" else copy.deepcopy(cell))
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
    out.cells = [clean_code(c) if c.get("cell_type") == "code" else copy.deepcopy(c) for c in nb.cells]
    out.metadata["prp3_edition"] = "reader"
    return out


EDITIONS = {"reader": reader_notebook, "student": student_notebook}
INSTALL_TAG = "remove-cell"


#: A check call of a notebook: ``check("label", answer)``.
_CHECK_LABEL = re.compile(r"""check\(\s*["']([\w-]+)["']""")


def exercise_labels(nb):
    """The labels of the exercises a notebook checks, in order of appearance."""
    out = []
    for cell in nb.cells:
        if cell.get("cell_type") == "code":
            out += [m for m in _CHECK_LABEL.findall(cell.source) if m not in out]
    return out


def install_cell(config, seed=None, kit=False, labels=None, edition="reader"):
    """The first cell of a notebook edition: install prp3lib when it is not importable.

    The reader edition from the configured repository (``config.pip_source()``), the
    student and course editions the student kit's wheel of the released version
    (``config.release_source``), the student kit (``kit=True``) the kit's own wheel;
    for a seed it also sets the seed.
    With ``labels`` (the chapter's exercises) it then shows the numbers of the
    statements for the user of the kernel (``prp3lib.exercises.numbers_table``:
    the student's own in a course, else the book's).
    """
    lines = ["# Set-up for Colab, a JupyterHub or Binder: install prp3lib if it is missing.",
             "import importlib.util, subprocess, sys",
             'if importlib.util.find_spec("prp3lib") is None:']
    if kit:
        lines += ['    import glob',
                  '    wheels = glob.glob("prp3lib-*.whl") + glob.glob("../prp3lib-*.whl")',
                  '    if not wheels:',
                  '        raise ModuleNotFoundError("prp3lib is not installed: run '
                  "`pip install -r requirements.txt` in the kit's folder\")",
                  '    subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", wheels[0]])']
    elif config.pip_source():
        source = config.pip_source() if edition == "reader" else config.release_source(bookconfig.version())
        lines.append(f'    subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", {source!r}])')
    else:
        lines.append('    raise ModuleNotFoundError("prp3lib is not installed: install it from the book\'s '
                     'repository (pip install -e . in a clone)")')
    if seed is not None:
        lines += ["from prp3lib.exercises import set_seed", f"set_seed({int(seed)})  # your own numbers"]
    if labels:
        lines += ["from IPython.display import Markdown, display",
                  "from prp3lib.exercises import numbers_table",
                  f"display(Markdown(numbers_table({list(labels)!r})))  # the numbers of your statements"]
    cell = nbformat.v4.new_code_cell("\n".join(lines))
    cell["metadata"] = {"tags": [INSTALL_TAG]}
    cell["id"] = "prp3-setup"
    return cell


def finish(nb, name, config, seed=None, substitutions=None, bibfile=None, fmt="ipynb", kit=False,
           numbers=False):
    """Add the install cell; for ``fmt="ipynb"`` also turn the MyST markup into Markdown.

    ``numbers=True``: the install cell also shows the numbers of the chapter's
    statements for the kernel's user (the student's own in a course).

    Raises
    ------
    myst2md.MystError
        For an unknown citation key or substitution.
    """
    labels = [lb for lb in exercise_labels(nb) if _has_params(lb)] if numbers else None
    nb.cells.insert(0, install_cell(config, seed, kit=kit, labels=labels,
                                    edition=nb.metadata.get("prp3_edition", "reader")))
    if fmt == "ipynb":
        for k, cell in enumerate(nb.cells):
            if cell.get("cell_type") == "markdown":
                cell["source"] = myst2md.to_markdown(cell.source, substitutions, bibfile, config.site_url,
                                                     where=f"{name}, cell {k}")
        link_notebooks(nb)
    return nb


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


def edition_substitutions(seed):
    """The values of the statements' ``{{ name }}`` substitutions for ``seed`` (None: PRP3_SEED or defaults)."""
    from prp3lib.exercises import get_seed, substitutions
    return substitutions(seed if seed is not None else get_seed())


def write_edition(chapters, book, out, edition="student", seed=None, config=None, fmt="ipynb", kit=False):
    """Write the ``edition`` of ``chapters`` (MyST sources under ``book``) into ``out``.

    ``fmt`` is "ipynb" (the notebook edition) or "myst" (MyST sources for a Sphinx
    build of the edition). ``config`` defaults to the book's _config.yml.

    Returns
    -------
    written : list of Path
    problems : list of str
    """
    make = EDITIONS[edition]
    book, out = Path(book), Path(out)
    config = config or bookconfig.load()
    out.mkdir(parents=True, exist_ok=True)
    written, problems = [], []
    subs = edition_substitutions(seed) if fmt == "ipynb" else {}
    bibfile = book / "references.bib"
    for path in chapters:
        path = Path(path)
        try:
            nb = finish(make(read_chapter(path), name=str(path)), str(path), config, seed, subs,
                        bibfile if bibfile.is_file() else None, fmt, kit=kit,
                        numbers=edition == "student" and fmt == "ipynb" and not kit)
        except (EditionError, myst2md.MystError) as exc:
            problems.append(str(exc))
            continue
        nbformat.validate(nb)
        if fmt == "myst":
            target = out / path.name
            jupytext.write(nb, target, fmt="md:myst")
        else:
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
    ap.add_argument("--seed", default=None,
                    help="the seed of the exercises' own numbers (default: PRP3_SEED, else the book's numbers)")
    ap.add_argument("--format", choices=("ipynb", "myst"), default="ipynb",
                    help="notebooks (default) or MyST sources for a Sphinx build")
    ap.add_argument("--kit", action="store_true", help="the install cell installs the kit's wheel")
    args = ap.parse_intermixed_args(argv)   # chapters may follow the options
    out = args.out or DEFAULT_OUT[args.edition]
    chapters = args.chapters or book_chapters(args.book)
    if args.clean and out.exists():
        shutil.rmtree(out)
    seed = args.seed if args.seed not in (None, "") else None
    seed = None if seed is None else int(seed)
    written, problems = write_edition(chapters, args.book, out, args.edition, seed=seed, fmt=args.format,
                                      kit=args.kit)
    for problem in problems:
        print(f"error: {problem}", file=sys.stderr)
    print(f"{args.edition} edition: {len(written)} notebook(s) in {out}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
