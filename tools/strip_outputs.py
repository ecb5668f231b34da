#!/usr/bin/env python3
"""Strip outputs and execution counts from Jupyter notebooks, in place.

Usage: python tools/strip_outputs.py [NOTEBOOK ...]

With no argument, every ``book/**/*.ipynb`` (except ``_build`` and
``.ipynb_checkpoints``) is stripped. Only files that change are rewritten.
"""
from __future__ import annotations

import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
SKIP_PARTS = {"_build", ".ipynb_checkpoints"}


def book_notebooks() -> list[Path]:
    return sorted(
        p for p in (ROOT / "book").rglob("*.ipynb") if not SKIP_PARTS & set(p.parts)
    )


def strip(path: Path) -> bool:
    """Strip one notebook; return True if the file was rewritten."""
    nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
    changed = False
    for cell in nb.cells:
        if cell.get("cell_type") != "code":
            continue
        if cell.get("outputs"):
            cell["outputs"] = []
            changed = True
        if cell.get("execution_count") is not None:
            cell["execution_count"] = None
            changed = True
        # per-cell execution timing written by some front ends
        if "execution" in cell.get("metadata", {}):
            del cell["metadata"]["execution"]
            changed = True
    if "widgets" in nb.metadata:  # saved ipywidgets state
        del nb.metadata["widgets"]
        changed = True
    if changed:
        nbformat.write(nb, path)
    return changed


def main(argv: list[str]) -> int:
    paths = [Path(a) for a in argv] if argv else book_notebooks()
    for path in paths:
        if strip(path):
            print(f"stripped {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
