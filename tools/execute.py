"""Execute each chapter once: the notebook editions run in parallel kernels, their outputs reused.

Usage::

    python -m tools.execute reader  [--jobs N]              # make nbval
    python -m tools.execute student [--seed N] [--jobs N]   # make test-student
    python -m tools.execute student --notebooks DIR         # the notebooks of DIR instead

Every notebook of an edition (written by ``tools.editions``, without outputs, into
``_build/executed/<edition>-notebooks/``, a copy of this tool's own) is executed in its own
kernel, ``--jobs`` at a time (default: one per core), into ``_build/executed/<edition>/``. **The execution is the check**: a cell that raises (one
not tagged ``raises-exception``) fails the command, which names the chapter, the cell and
the error; nothing is written for a failed notebook. What nbval's ``--nbval-lax`` run proved
before, that every notebook of the edition runs in the current environment, this proves
with one execution instead of two.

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

The student edition runs every cell, the ``nbval-skip`` ones too (the answer placeholder and
its check, whose output "No answer yet" the student site shows). What nbval, which skipped
them, proved beyond this run, that no other cell uses a name only those cells bind, is
checked on the code (:func:`skip_only_names`).
"""
from __future__ import annotations

import argparse
import ast
import concurrent.futures
import copy
import hashlib
import json
import multiprocessing
import os
import shutil
import sys
import time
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


def _first_error(nb) -> str:
    for k, cell in enumerate(nb.cells):
        for out in cell.get("outputs", []):
            if out.get("output_type") == "error":
                return f"cell {k}: {out.get('ename')}: {out.get('evalue')}"
    return ""


def execute_notebook(path, out, key, cell_timeout) -> tuple[str, float, str]:
    """Execute the notebook ``path`` into the folder ``out``; (name, seconds, error message or "")."""
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError, CellTimeoutError, DeadKernelError

    path, out = Path(path), Path(out)
    nb = nbformat.read(path, as_version=4)
    start = time.perf_counter()
    client = NotebookClient(nb, timeout=cell_timeout, kernel_name="python3", allow_errors=False,
                            record_timing=False, resources={"metadata": {"path": str(path.parent)}})
    try:
        client.execute()
    except CellExecutionError as exc:
        return path.name, time.perf_counter() - start, f"{_first_error(nb) or 'a cell failed'}\n{exc}"
    except (CellTimeoutError, DeadKernelError) as exc:
        return path.name, time.perf_counter() - start, f"{type(exc).__name__}: {exc}"
    seconds = time.perf_counter() - start
    nb.metadata[META] = {"key": key, "seconds": round(seconds, 2)}
    tmp = out / (path.name + ".tmp")
    nbformat.write(nb, tmp)
    tmp.replace(out / path.name)
    return path.name, seconds, ""


def _stored(target: Path):
    try:
        return nbformat.read(target, as_version=4).metadata.get(META, {})
    except (OSError, ValueError):
        return {}


def execute_edition(notebooks, out, jobs=None, log=print) -> dict:
    """Execute every ``*.ipynb`` of ``notebooks`` whose key changed, ``jobs`` kernels at a time.

    Returns ``{name: seconds or None (reused)}``.

    Raises
    ------
    ExecutionError
        If a notebook fails (every other one is still executed), or the folder has none.
    """
    notebooks, out = Path(notebooks), Path(out)
    paths = sorted(notebooks.glob("*.ipynb"))
    if not paths:
        raise ExecutionError(f"no notebooks in {notebooks}: write the edition first (python -m tools.editions)")
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("*.ipynb"):            # a removed chapter leaves no executed notebook behind
        if not (notebooks / old.name).is_file():
            old.unlink()
    library, todo, done = library_digest(), [], {}
    for path in paths:
        key = notebook_key(nbformat.read(path, as_version=4), library)
        stored = _stored(out / path.name)
        if stored.get("key") == key:
            done[path.name] = None
        else:
            todo.append((path, key, float(stored.get("seconds") or path.stat().st_size / 1e4)))
    log(f"{notebooks}: {len(done)} of {len(paths)} notebooks unchanged since executed, {len(todo)} to execute")
    todo.sort(key=lambda item: -item[2])       # the longest first: the kernels finish together
    failures = []
    jobs = max(1, min(jobs or os.cpu_count() or 1, len(todo) or 1))
    with concurrent.futures.ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = [pool.submit(execute_notebook, path, out, key, timeout()) for path, key, _ in todo]
        for future in concurrent.futures.as_completed(futures):
            name, seconds, error = future.result()
            done[name] = seconds
            log(f"  {name}: {'FAILED' if error else 'ok'} in {seconds:.1f} s")
            if error:
                (out / name).unlink(missing_ok=True)
                failures.append(f"{notebooks / name}: {error}")
    if failures:
        raise ExecutionError("these notebooks do not run:\n" + "\n\n".join(failures))
    return done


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
    ap.add_argument("--notebooks", type=Path, help="execute these notebooks (default: write the edition "
                                                   "into _build/executed/EDITION-notebooks)")
    ap.add_argument("--seed", default="", help="the seed of the exercises' own numbers (default: none)")
    ap.add_argument("--out", type=Path, help="the executed notebooks (default: _build/executed/EDITION)")
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("EXECUTE_JOBS") or 0) or None,
                    help="kernels at a time (default: one per core, or EXECUTE_JOBS)")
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
    problems = []
    if args.edition == "student":
        for path in sorted(Path(notebooks).glob("*.ipynb")):
            problems += skip_only_names(nbformat.read(path, as_version=4), str(path))
    start = time.perf_counter()
    try:
        done = execute_edition(notebooks, out, args.jobs)
    except ExecutionError as exc:
        problems.append(str(exc))
        done = {}
    if problems:
        print("error: " + "\n".join(problems), file=sys.stderr)
        return 1
    ran = [s for s in done.values() if s is not None]
    print(f"{len(done)} notebooks of the {args.edition} edition run ({len(ran)} executed now, "
          f"{sum(ran):.0f} s of kernel time, {time.perf_counter() - start:.0f} s): {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
