#!/usr/bin/env python3
"""Write the student kit, ``_build/student-kit.zip``, that works without the repository.

Usage::

    python -m tools.kit [--out _build/student-kit.zip] [--seed N] [--iterations 3000000]

The zip holds one folder, ``prp3-student-kit/``:

* ``notebooks/``: the student edition of every chapter (tools/editions.py), whose
  first cell installs the kit's wheel if prp3lib is missing;
* ``prp3lib-VERSION-py3-none-any.whl``, built by setuptools (the project's build backend)
  from a staged copy of the library: the library without the chapters' checker
  modules (``exercises/chNN_*.py``, which compute the reference answers) and
  without ``reference``: its ``exercises`` package is tools/kit_checker.py, which
  judges a whole answer from one salted, slow hash on the tolerance grid (``kit_answers.json``,
  for the kit's seed; see kit_checker's docstring for what that hides and what it
  does not);
* ``requirements.txt`` (the exact pins of the book for what the notebooks import,
  and the wheel), ``README.md`` and the licences.
"""
from __future__ import annotations

import argparse
import itertools
import json
import math
import re
import secrets
import sys
import tomllib
import zipfile
from pathlib import Path

import numpy as np

from . import editions, kit_hash

ROOT = editions.ROOT
TOOLS = Path(__file__).resolve().parent
SRC = ROOT / "src" / "prp3lib"
KIT_DIR = "prp3-student-kit"
#: What the notebooks need besides prp3lib's own dependencies.
NOTEBOOK_PACKAGES = ("ipykernel", "jupyterlab", "ipywidgets", "matplotlib")
_CHECKERS = re.compile(r"^exercises/ch\d\d_[\w]+\.py$")
MAX_POINTS = 4          # a mistake (or the sizes with wrong signs) on more grid points gets no hash set: each hash is slow
#: PBKDF2-SHA256 iterations of each hash of the kit: about 0.75 s of CPU per hash on a quiet core,
#: so that every answer of three numbers or more takes a day of one core to brute-force
#: (benchmarks/bench_kit_hash.py measures it; figures in benchmarks/README.md).
ITERATIONS = 3_000_000


def _grid_point(value, steps, offset):
    """The grid point ``round((value - offset) / step)`` of each element (as the kit's checker rounds)."""
    return [int(round((x - o) / s)) for x, s, o in zip(value.ravel(), steps, offset)]


def _offset(value, steps):
    """Each element's grid offset that puts ``value`` at the centre of its cell (|offset| <= step / 2)."""
    return [float(x - round(x / s) * s) for x, s in zip(value.ravel(), steps)]


def _grid_set(label, value, tol, steps, offset, digest):
    """The hashes of every whole-answer grid point within ``tol`` of ``value`` (None if too many)."""
    ranges = []
    for x, t, s, o in zip(value.ravel(), tol.ravel(), steps, offset):
        kmin, kmax = math.ceil((x - t - o) / s - 1e-9), math.floor((x + t - o) / s + 1e-9)
        if kmax < kmin:
            kmin = kmax = int(round((x - o) / s))
        ranges.append(range(kmin, kmax + 1))
    if math.prod(len(r) for r in ranges) > MAX_POINTS:
        return None
    return sorted(digest(label, ks) for ks in itertools.product(*ranges))


def _entry(label, seed, iterations):
    """The kit's data of exercise ``label`` for ``seed``: its parameter values and its entry (hashes, grid)."""
    from prp3lib.exercises import get, values
    ex = get(label)
    params = values(label, seed)
    if ex.kind == "written":
        return params, {"kind": "written"}
    ref = np.asarray(ex.reference(**params), dtype=float)
    tol = ex.tolerance(ref)
    # a cell of twice the tolerance centred on the reference: one hash accepts exactly the
    # answers within the tolerance (the offsets say nothing of the integer grid point)
    steps = [2.0 * float(t) if t > 0 else 1e-15 for t in tol.ravel()]
    offset = _offset(ref, steps)
    salt = secrets.token_bytes(16)                       # the exercise's own salt
    digest = lambda label, ks, salt=salt: kit_hash.digest(salt, iterations, label, ks)  # noqa: E731
    mistakes = []
    for wrong, hint in ex.mistakes:
        try:
            w = np.asarray(wrong(**params), dtype=float).reshape(ref.shape)
        except Exception:
            continue
        hashes = (_grid_set(label, w, ex.tolerance(w), steps, offset, digest)
                  if np.all(np.isfinite(w)) else None)
        if hashes:
            mistakes.append({"hint": hint, "set": hashes})
    return params, {
        "kind": "numeric", "shape": list(ref.shape), "unit": ex.unit, "hint": ex.hint,
        "rule": ex.describe_tolerance(), "step": steps, "offset": offset, "salt": salt.hex(),
        "nonzero": bool(np.any(ref != 0)),
        "ref": [digest(label, _grid_point(ref, steps, offset))],
        # on the reference's grid too (offsets of their own would give the signs away)
        "abs": _grid_set(label, np.abs(ref), tol, steps, offset, digest) if ref.size > 1 else None,
        "mistakes": mistakes}


def answer_data(seed=None, iterations=ITERATIONS):
    """What the kit's checker needs to judge every exercise for ``seed``, and no reference value.

    The exercises are hashed in threads, one per core (``hashlib.pbkdf2_hmac`` releases the GIL).
    """
    import os
    from concurrent.futures import ThreadPoolExecutor
    from prp3lib.exercises import exercises, substitutions
    out = {"seed": seed, "iterations": iterations, "exercises": {},
           "values": {}, "substitutions": substitutions(seed)}
    labels = exercises()
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        entries = list(pool.map(lambda label: _entry(label, seed, iterations), labels))
    for label, (params, entry) in zip(labels, entries):
        out["values"][label] = params
        out["exercises"][label] = entry
    return out


def _project():
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


def _pins():
    pins = {}
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        m = re.match(r"^([A-Za-z0-9_.-]+)==(\S+)", line.strip())
        if m:
            pins[m.group(1).lower()] = f"{m.group(1)}=={m.group(2)}"
    return pins


def _dist_name(requirement):
    return re.match(r"^[A-Za-z0-9_.-]+", requirement).group(0).lower()


def _toml(value):
    """``value`` (str, list of str, dict of lists) as TOML."""
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    return "{" + ", ".join(f"{json.dumps(k)} = {_toml(v)}" for k, v in value.items()) + "}"


def _stage(answers, where):
    """The kit's source tree in ``where``: the library without its checker modules, the kit's
    exercises package (tools/kit_checker.py, tools/kit_hash.py, the book's ``__init__`` as
    ``_core``, ``kit_answers.json``) and a pyproject.toml of the project's metadata."""
    project = _project()
    pkg = where / "src" / "prp3lib"
    for path in sorted(SRC.rglob("*")):
        rel = path.relative_to(SRC).as_posix()
        if path.is_dir() or "__pycache__" in rel or path.suffix == ".pyc":
            continue
        if _CHECKERS.match(rel) or rel == "exercises/__init__.py":
            continue
        (pkg / rel).parent.mkdir(parents=True, exist_ok=True)
        (pkg / rel).write_bytes(path.read_bytes())
    kit_pkg = pkg / "exercises"
    kit_pkg.mkdir(parents=True, exist_ok=True)
    (kit_pkg / "_core.py").write_bytes((SRC / "exercises" / "__init__.py").read_bytes())
    (kit_pkg / "__init__.py").write_bytes((TOOLS / "kit_checker.py").read_bytes())
    (kit_pkg / "_kit_hash.py").write_bytes((TOOLS / "kit_hash.py").read_bytes())
    (kit_pkg / "kit_answers.json").write_text(json.dumps(answers, indent=0))
    licences = [lic for lic in project.get("license-files", []) if (ROOT / lic).is_file()]
    for lic in licences:
        (where / lic).write_bytes((ROOT / lic).read_bytes())
    lines = ["[build-system]", 'requires = ["setuptools>=77"]', 'build-backend = "setuptools.build_meta"', "",
             "[project]", f"name = {_toml(project['name'])}", f"version = {_toml(project['version'])}",
             f"description = {_toml(project.get('description', '') + ' (student kit: no reference answers)')}",
             f"requires-python = {_toml(project.get('requires-python', '>=3.11'))}",
             f"license = {_toml(project.get('license', 'MIT'))}", f"license-files = {_toml(licences)}",
             f"dependencies = {_toml(list(project.get('dependencies', [])))}", "",
             "[project.optional-dependencies]"]
    lines += [f"{extra} = {_toml(list(reqs))}" for extra, reqs in project.get("optional-dependencies", {}).items()]
    lines += ["", "[tool.setuptools.packages.find]", 'where = ["src"]', "",
              "[tool.setuptools.package-data]", '"prp3lib.exercises" = ["kit_answers.json"]', ""]
    (where / "pyproject.toml").write_text("\n".join(lines))


def wheel_bytes(answers):
    """The kit's wheel of prp3lib (name, bytes), built by setuptools from the staged kit tree (_stage)."""
    import subprocess
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        _stage(answers, tmp / "kit-src")
        res = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                              "--disable-pip-version-check", "-q", "-w", str(tmp / "dist"), str(tmp / "kit-src")],
                             capture_output=True, text=True)
        wheels = sorted((tmp / "dist").glob("*.whl"))
        if res.returncode != 0 or len(wheels) != 1:
            raise SystemExit(f"the kit's wheel did not build (setuptools):\n{res.stdout}{res.stderr}")
        return wheels[0].name, wheels[0].read_bytes()


def requirements(wheel):
    """The kit's requirements.txt: exact pins of the book for prp3lib's and the notebooks' packages."""
    project = _project()
    names = [_dist_name(r) for r in project.get("dependencies", [])]
    for reqs in project.get("optional-dependencies", {}).values():
        names += [_dist_name(r) for r in reqs]
    names += list(NOTEBOOK_PACKAGES)
    pins = _pins()
    missing = sorted({n for n in names if n not in pins})
    if missing:
        raise SystemExit(f"requirements.txt pins none of {missing}: the kit needs exact pins")
    lines = ["# The student kit's environment (Python 3.11): pip install -r requirements.txt"]
    lines += sorted({pins[n] for n in names}, key=str.lower)
    lines.append(f"./{wheel}")
    return "\n".join(lines) + "\n"


README = """# {title}: student kit

This folder holds the student edition of the book's chapters as Jupyter notebooks
(`notebooks/`), the book's Python library `prp3lib` as a wheel, and what it needs.{seed_line}

## Install (once)

You need Python 3.11 (or later) and an internet connection to PyPI.

    python3.11 -m venv .venv
    source .venv/bin/activate          # Windows: .venv\\Scripts\\activate
    pip install -r requirements.txt    # run it in this folder

## Open

    jupyter lab notebooks/

Run a chapter with *Run > Run All Cells*. Its first cell installs the wheel if
`prp3lib` is missing (for example on Colab: upload the notebook and the wheel).

## Check your answers

Every exercise ends with two cells:

    answer = ...  # your answer
    check("geometry-1", answer)

Replace `...` with your result (a number, or a list of numbers in the order the
statement gives) and run both cells: `check` says *Correct.* or *Not yet.*, with a hint
(units, sign, the usual mistake). An answer rounded to three significant figures is
accepted. Questions that ask you to explain have a text cell for your answer; your
instructor grades those.

## How the checker works, and its limits

The kit does not contain the answers. For each number of an answer it holds a grid
(a step of twice the tolerance, the answer at the centre of its cell), and for the whole
answer one salted, slow hash (PBKDF2-SHA256, {iterations:,} iterations, a salt per exercise)
of the answer's grid point; `check` hashes the grid point of your answer, all its numbers
together, and compares. This keeps the answers out of sight. An answer of one number can
still be found by trying grid points (minutes of computing): hashing cannot protect it.
An answer of two numbers takes hours to a day, one of three numbers or more a day to years. The point of the exercises is the work: the checker is there
to tell you when you got it, and your course grades your own numbers, not the kit's.

## Licence

Text and figures: CC BY 4.0 (LICENSE). Code: MIT (LICENSE-CODE).
"""


def write_kit(out, seed=None, iterations=ITERATIONS):
    """Write the kit's zip to ``out``; returns the wheel's name."""
    import tempfile
    out = Path(out)
    answers = answer_data(seed, iterations)
    wheel, data = wheel_bytes(answers)
    title = editions.bookconfig.yaml.safe_load((ROOT / "_config.yml").read_text()).get("title", "prp3-book")
    with tempfile.TemporaryDirectory() as tmp:
        written, problems = editions.write_edition(editions.book_chapters(ROOT / "book"), ROOT / "book",
                                                   Path(tmp), "student", seed=seed, kit=True)
        if problems:
            raise SystemExit("\n".join(problems))
        out.parent.mkdir(parents=True, exist_ok=True)
        with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as zf:
            zf.writestr(f"{KIT_DIR}/{wheel}", data)
            zf.writestr(f"{KIT_DIR}/requirements.txt", requirements(wheel))
            seed_line = f"\n\nYour numbers are those of seed {seed}." if seed is not None else ""
            zf.writestr(f"{KIT_DIR}/README.md", README.format(title=title, seed_line=seed_line, iterations=iterations))
            for lic in ("LICENSE", "LICENSE-CODE"):
                if (ROOT / lic).is_file():
                    zf.write(ROOT / lic, f"{KIT_DIR}/{lic}")
            for path in sorted(Path(tmp).rglob("*")):
                if path.is_file():
                    zf.write(path, f"{KIT_DIR}/notebooks/{path.relative_to(tmp).as_posix()}")
    return wheel


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "_build" / "student-kit.zip")
    ap.add_argument("--seed", default="", help="the seed of the exercises' own numbers (default: none)")
    ap.add_argument("--iterations", type=int, default=ITERATIONS, help="PBKDF2 iterations of each hash")
    args = ap.parse_args(argv)
    seed = int(args.seed) if args.seed.strip() else None
    wheel = write_kit(args.out, seed, args.iterations)
    print(f"student kit: {args.out} ({wheel}, seed {seed})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
