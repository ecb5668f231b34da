"""Cell builders shared by the chapter generators ``tools/make_ch*.py``.

The generators write the book's notebooks (nbformat v4, without outputs) from
lists of cells, with the cell tags of CONTRIBUTING.md: ``hide-cell`` (setup),
``hide-input`` (self-checks), ``solution`` and ``check`` (exercises).

A generator imports this module (``from nbgen import ...``: the folder of a
script run as ``python tools/make_chXX.py`` is on ``sys.path``), builds its
chapters and ends with::

    if __name__ == "__main__":
        sys.exit(write_chapters(CHAPTERS, sys.argv[1:]))
"""
from __future__ import annotations

from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"

#: The notebook metadata of every generated chapter.
KERNELSPEC = {"name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}
LANGUAGE_INFO = {"name": "python", "pygments_lexer": "ipython3"}


def md(text):
    """A markdown cell; leading and trailing newlines are dropped."""
    return new_markdown_cell(text.strip("\n"))


def code(src, *tags):
    """A code cell with the given tags: ``code(src, "a", "b")`` or ``code(src, ["a", "b"])``."""
    if len(tags) == 1 and isinstance(tags[0], (list, tuple)):
        tags = tuple(tags[0])
    cell = new_code_cell(src.strip("\n"))
    if tags:
        cell.metadata["tags"] = list(tags)
    return cell


def setup(src):
    """The folded setup cell of a chapter: ``%matplotlib inline`` and then ``src``."""
    return code("%matplotlib inline\n" + src.strip("\n"), "hide-cell")


def selfcheck(src):
    """A self-check cell: executed and shown with its output, its input folded."""
    return code(src, "hide-input")


def exercise(label, statement, solutions, after="", *, import_check=False):
    """The cells of one exercise with a gated, folded, executed solution.

    Parameters
    ----------
    label : str
        The exercise's label (``ex-<label>`` in the book) and the key passed to
        ``check``.
    statement : str
        The markdown of the statement.
    solutions : str or list
        The solution: one code string, or a list of code strings and
        ``("md", text)`` tuples for markdown cells between them.
    after : str, optional
        Markdown shown after the solution cells, still inside the solution.
    import_check : bool, optional
        Whether the check cell imports ``check`` itself (otherwise the
        chapter's setup cell does).

    Returns
    -------
    list
        The statement, ``solution-start``, the solution cells, ``after`` if
        any, ``solution-end`` and the check cell ``check("<label>", answer)``.
    """
    if isinstance(solutions, str):
        solutions = [solutions]
    cells = [md(f":::{{exercise}}\n:label: ex-{label}\n{statement.strip()}\n:::"),
             md(f"```{{solution-start}} ex-{label}\n:class: dropdown\n```")]
    for item in solutions:
        if isinstance(item, tuple) and item[0] == "md":
            cells.append(md(item[1]))
        else:
            cells.append(code(item, "solution"))
    if after:
        cells.append(md(after))
    cells.append(md("```{solution-end}\n```"))
    call = f'check("{label}", answer)'
    if import_check:
        call = "from prp3lib.exercises import check\n" + call
    cells.append(code(call, "check"))
    return cells


def notebook(cells):
    """A notebook of these cells with the book's kernel metadata.

    Cell ids are numbered (``cell-000``, ...), so that regenerating a chapter
    changes only what was edited.
    """
    for k, cell in enumerate(cells):
        cell["id"] = f"cell-{k:03d}"
    nb = new_notebook(cells=cells)
    nb.metadata["kernelspec"] = dict(KERNELSPEC)
    nb.metadata["language_info"] = dict(LANGUAGE_INFO)
    return nb


def write_chapters(chapters, argv):
    """Build, validate and write the chapters named in ``argv`` (all if empty).

    ``chapters`` maps a key (``"05"``) to ``(file name in book/, build)``, where
    ``build()`` returns the notebook. Returns the exit status 0.
    """
    for key in argv or list(chapters):
        name, build = chapters[key]
        nb = build()
        nbformat.validate(nb)
        path = BOOK / name
        nbformat.write(nb, path)
        print(f"wrote {path.relative_to(ROOT)} ({len(nb.cells)} cells)")
    return 0
