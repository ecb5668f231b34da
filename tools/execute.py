"""Execute each chapter once: nbval runs the notebook editions, its outputs kept and reused.

Usage::

    python -m tools.execute reader  [--out DIR]             # make nbval (then nbval runs)
    python -m tools.execute student [--seed N] [--out DIR]  # make test-student (then nbval runs)
    python -m tools.execute student --notebooks DIR         # the notebooks of DIR instead

This writes every notebook of an edition (``tools.editions``, without outputs) into
``_build/executed/<edition>-notebooks/``, checks it (below), removes the executed notebooks
of removed chapters and says how many are to execute. Then nbval executes them::

    pytest -p tools.nbval_capture -n auto --dist loadfile --nbval-lax --nbval-current-env \\
           --executed-out _build/executed/<edition> _build/executed/<edition>-notebooks

one notebook per pytest-xdist worker, each in its own kernel. **nbval's run is the check**: a
cell that raises (one not tagged ``raises-exception``) fails it, naming the notebook, the cell
and the error. The plugin ``tools/nbval_capture.py`` keeps what nbval recorded: each notebook
whose cells all passed is written to ``_build/executed/<edition>/`` with its outputs; nothing is
written for a failed notebook.

An executed notebook is reused, not executed again, while its key is unchanged: the
digest of its code cells, of every file of ``src/prp3lib`` and ``requirements.txt``, and
of ``PRP3_SEED``. A change to a chapter executes that chapter again; a change to the
library executes them all. So within one ``make test`` each chapter of each edition is
executed once, and a plain ``make book`` never shows a stale output.

The HTML builds reuse these outputs: with ``PRP3_EXECUTED=_build/executed/<edition>``,
the book's extension (``book/_ext/prp3_course.py``) calls :func:`prefill`, which copies the
outputs into a jupyter-cache of the site's chapters and turns myst-nb's execution mode to
``cache``: every chapter is then a cache hit, and a chapter whose code differs from the
executed notebook is a build warning (``-W``: an error), never a silent re-execution.

In the student edition nbval runs every cell, the ``nbval-skip`` ones too
(``--nbval-run-skipped``: the answer placeholder and its check, whose output "No answer yet"
the student site shows). What skipping them proved, that no other cell uses a name only those
cells bind, is checked on the code (:func:`skip_only_names`) before nbval runs.
"""
from __future__ import annotations

import argparse
import ast
import copy
import hashlib
import json
import os
import shutil
import sys
from pathlib import Path

import nbformat

from . import editions

ROOT = editions.ROOT
EXECUTED = ROOT / "_build" / "executed"
EDITIONS = ("reader", "student")
#: The id of the install cell that tools.editions puts first in every notebook edition.
INSTALL_ID = "prp3-setup"
INSTALL_FIRST_LINE = "# Set-up for Colab, a JupyterHub or Binder"
META = "prp3_execution"
#: The inputs of an execution besides the notebook itself.
LIBRARY = [ROOT / "src" / "prp3lib", ROOT / "requirements.txt"]


class ExecutionError(RuntimeError):
    """A notebook edition does not run, or a site's chapter does not match its executed notebook."""


def timeout() -> int:
    """The per-cell timeout of the book's ``_config.yml`` (``execute.timeout``), the same for every run."""
    import yaml
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    return int((config.get("execute") or {}).get("timeout") or 300)


def library_digest(paths=None) -> str:
    """The SHA-256 of every ``.py`` file under the library and of the pinned requirements."""
    h = hashlib.sha256()
    for base in paths or LIBRARY:
        base = Path(base)
        files = sorted(base.rglob("*.py")) if base.is_dir() else [base]
        for f in files:
            h.update(str(f.relative_to(ROOT) if f.is_relative_to(ROOT) else f).encode() + b"\0")
            h.update(f.read_bytes() + b"\0")
    return h.hexdigest()


def notebook_key(nb, library: str) -> str:
    """The key of one execution: the notebook's code cells (source and metadata), the library, PRP3_SEED."""
    cells = [[c.source, c.get("metadata", {})] for c in nb.cells if c.cell_type == "code"]
    payload = json.dumps({"cells": cells, "kernelspec": nb.metadata.get("kernelspec"), "library": library,
                          "seed": os.environ.get("PRP3_SEED", "").strip()}, sort_keys=True)
    return hashlib.sha256(payload.encode()).hexdigest()


def _code(source: str) -> str:
    """A cell's source as Python (IPython magics turned into calls)."""
    from IPython.core.inputtransformer2 import TransformerManager
    return TransformerManager().transform_cell(source)


def _names(source: str):
    """(names the cell binds, names it reads) of a code cell."""
    tree = ast.parse(_code(source))
    bound, read = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name):
            (bound if isinstance(node.ctx, (ast.Store, ast.Del)) else read).add(node.id)
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            bound.add(node.name)
        elif isinstance(node, ast.arg):
            bound.add(node.arg)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            bound.update((a.asname or a.name).split(".")[0] for a in node.names)
    return bound, read


def skip_only_names(nb, name="notebook") -> list[str]:
    """Cells (not tagged ``nbval-skip``) that read a name bound, before them, only by ``nbval-skip`` cells.

    Such a cell runs when the student runs every cell, but not when the skipped cells are
    left out (as nbval left them out). Returns one problem per cell, naming it.

    Examples
    --------
    >>> from nbformat.v4 import new_code_cell, new_notebook
    >>> nb = new_notebook(cells=[new_code_cell("answer = ...", metadata={"tags": ["nbval-skip"]}),
    ...                          new_code_cell("x = 2 * answer")])
    >>> skip_only_names(nb, "ch")
    ['ch, cell 1: reads answer, which only the nbval-skip cells before it bind']
    """
    kept, skipped, problems = set(), set(), []
    for k, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        bound, read = _names(cell.source)
        if editions.SKIP_TAG in (cell.get("metadata", {}).get("tags") or []):
            skipped |= bound
            continue
        missing = sorted((read & skipped) - kept - bound)
        if missing:
            problems.append(f"{name}, cell {k}: reads {', '.join(missing)}, "
                            "which only the nbval-skip cells before it bind")
        kept |= bound
    return problems


def stored_execution(target) -> dict:
    """The ``metadata.prp3_execution`` (its key, its seconds) of an executed notebook; {} if none."""
    try:
        return nbformat.read(target, as_version=4).metadata.get(META, {})
    except (OSError, ValueError):
        return {}


def remove_stale(notebooks, out) -> list[str]:
    """Remove the executed notebooks in ``out`` of a chapter no longer in ``notebooks``; their names."""
    notebooks, out = Path(notebooks), Path(out)
    removed = []
    for old in sorted(out.glob("*.ipynb")):
        if not (notebooks / old.name).is_file():
            old.unlink()
            removed.append(old.name)
    return removed


def pending(notebooks, out) -> list[str]:
    """The notebooks of ``notebooks`` whose key differs from their executed notebook's in ``out``."""
    library = library_digest()
    return [p.name for p in sorted(Path(notebooks).glob("*.ipynb"))
            if stored_execution(Path(out) / p.name).get("key") != notebook_key(nbformat.read(p, as_version=4),
                                                                              library)]


def _is_install(cell) -> bool:
    return cell.get("id") == INSTALL_ID or cell.source.startswith(INSTALL_FIRST_LINE)


def merge_outputs(site_nb, executed_nb, name="notebook"):
    """The site's notebook (as myst-nb reads a chapter) with the outputs of its executed edition.

    The code cells must be the same, in the same order, but for the install cell of the
    edition (first; the site's own, if it has one, gets no output: it is a ``remove-cell``).

    Raises
    ------
    ExecutionError
        Naming the first code cell whose source differs.
    """
    merged = copy.deepcopy(site_nb)
    ours = [c for c in merged.cells if c.cell_type == "code"]
    theirs = [c for c in executed_nb.cells if c.cell_type == "code"]
    if ours and _is_install(ours[0]):
        ours = ours[1:]
    if theirs and _is_install(theirs[0]):
        theirs = theirs[1:]
    if len(ours) != len(theirs):
        raise ExecutionError(f"{name}: {len(ours)} code cells, its executed notebook {len(theirs)} "
                             "(execute the edition again: python -m tools.execute)")
    for k, (cell, done) in enumerate(zip(ours, theirs)):
        if cell.source.strip() != done.source.strip():
            raise ExecutionError(f"{name}: code cell {k + 1} differs from its executed notebook's:\n"
                                 f"{cell.source[:200]!r}\n!=\n{done.source[:200]!r}")
        cell.outputs = copy.deepcopy(done.get("outputs", []))
        cell.execution_count = done.get("execution_count")
    for key in ("widgets",):
        if key in executed_nb.metadata:
            merged.metadata[key] = copy.deepcopy(executed_nb.metadata[key])
    return merged


def prefill(cache_path, chapters, executed, md_extensions=()) -> list[str]:
    """A fresh jupyter-cache in ``cache_path`` holding every chapter with its executed outputs.

    ``chapters`` are the site's MyST sources, read as myst-nb reads them; ``executed`` the
    folder of their executed notebooks (the same stem). Returns the problems (a chapter
    without an executed notebook, or whose code differs), one string each.
    """
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn
    from myst_nb.core.config import NbParserConfig
    from myst_nb.core.read import create_nb_reader
    from myst_parser.config.main import MdParserConfig

    cache_path, executed = Path(cache_path), Path(executed)
    shutil.rmtree(cache_path, ignore_errors=True)
    cache = get_cache(str(cache_path))
    md_config = MdParserConfig(enable_extensions=set(md_extensions))
    problems = []
    for md in chapters:
        md = Path(md)
        done = executed / f"{md.stem}.ipynb"
        if not done.is_file():
            problems.append(f"{md}: no executed notebook {done} (python -m tools.execute)")
            continue
        text = md.read_text(encoding="utf-8")
        reader = create_nb_reader(str(md), md_config, NbParserConfig(), text)
        try:
            merged = merge_outputs(reader.read(text), nbformat.read(done, as_version=4), str(md))
        except ExecutionError as exc:
            problems.append(str(exc))
            continue
        cache.cache_notebook_bundle(CacheBundleIn(merged, str(md)), check_validity=False, overwrite=True)
    return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("edition", choices=EDITIONS)
    ap.add_argument("--notebooks", type=Path, help="check these notebooks (default: write the edition "
                                                   "into _build/executed/EDITION-notebooks)")
    ap.add_argument("--seed", default="", help="the seed of the exercises' own numbers (default: none)")
    ap.add_argument("--out", type=Path, help="the executed notebooks (default: _build/executed/EDITION)")
    ap.add_argument("--count", action="store_true",
                    help="print only the number of notebooks to execute on stdout (the rest on stderr)")
    args = ap.parse_args(argv)
    out = args.out or EXECUTED / args.edition
    notebooks = args.notebooks
    if notebooks is None:
        notebooks = EXECUTED / f"{args.edition}-notebooks"
        shutil.rmtree(notebooks, ignore_errors=True)
        seed = int(args.seed) if str(args.seed).strip() else None
        _, problems = editions.write_edition(editions.book_chapters(ROOT / "book"), ROOT / "book", notebooks,
                                             args.edition, seed=seed)
        if problems:
            print("error: " + "\n".join(problems), file=sys.stderr)
            return 1
    paths = sorted(Path(notebooks).glob("*.ipynb"))
    problems = [] if paths else [f"no notebooks in {notebooks}: write the edition first (python -m tools.editions)"]
    if args.edition == "student":
        for path in paths:
            problems += skip_only_names(nbformat.read(path, as_version=4), str(path))
    if problems:
        print("error: " + "\n".join(problems), file=sys.stderr)
        return 1
    out.mkdir(parents=True, exist_ok=True)
    remove_stale(notebooks, out)
    todo = pending(notebooks, out)
    print(f"{notebooks}: {len(paths) - len(todo)} of {len(paths)} notebooks unchanged since executed, "
          f"{len(todo)} for nbval to execute into {out}", file=sys.stderr if args.count else sys.stdout)
    if args.count:
        print(len(todo))
    return 0


if __name__ == "__main__":
    sys.exit(main())
