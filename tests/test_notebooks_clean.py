"""Notebooks are committed without outputs: run `make strip` to clean them.

Every ``book/**/*.ipynb`` on disk (tracked or not), except under ``_build``
and ``.ipynb_checkpoints``, must have no outputs and no execution_count in
its code cells. The book build and nbval execute them afresh anyway.
"""
from __future__ import annotations

from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
SKIP_PARTS = {"_build", ".ipynb_checkpoints"}


def book_notebooks() -> list[Path]:
    return sorted(
        p for p in (ROOT / "book").rglob("*.ipynb") if not SKIP_PARTS & set(p.parts)
    )


def test_notebooks_have_no_outputs():
    problems = []
    for path in book_notebooks():
        nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
        for index, cell in enumerate(nb.cells):
            if cell.get("cell_type") != "code":
                continue
            where = f"{path.relative_to(ROOT)} cell {index}"
            if cell.get("outputs"):
                problems.append(f"{where}: has {len(cell['outputs'])} output(s)")
            if cell.get("execution_count") is not None:
                problems.append(f"{where}: execution_count={cell['execution_count']}")
    assert not problems, (
        "notebooks must be committed without outputs; run `make strip`:\n  "
        + "\n  ".join(problems)
    )
