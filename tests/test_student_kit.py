"""The student kit (tools/kit.py): what the wheel holds, its checker, and the kit in a fresh venv.

The fast tests build a kit with few hash iterations and import its wheel in a
subprocess that cannot see src/ (so the kit's checker, not the book's, answers).
The fresh-venv test (marked ``coursework``) installs ``_build/student-kit.zip`` with
python3.11 and PyPI (pip's cache makes it a few minutes at most), runs a notebook
and calls check().
"""
from __future__ import annotations

import importlib.util
import math
import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
KIT = ROOT / "_build" / "student-kit.zip"


def _tool(name):
    return importlib.import_module(f"tools.{name}")


@pytest.fixture(scope="module")
def kit(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("kit")
    _tool("kit").write_kit(tmp / "kit.zip", seed=None, iterations=50)
    with zipfile.ZipFile(tmp / "kit.zip") as zf:
        zf.extractall(tmp)
    folder = tmp / "prp3-student-kit"
    wheel = next(folder.glob("prp3lib-*.whl"))
    with zipfile.ZipFile(wheel) as whl:
        whl.extractall(tmp / "site")
    return folder, tmp / "site"


def _run_kit(site, code):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PRP3_SEED")}
    res = subprocess.run([sys.executable, "-I", "-c", f"import sys; sys.path.insert(0, {str(site)!r})\n" + code],
                         capture_output=True, text=True, env=env, timeout=300, cwd=site)
    assert res.returncode == 0, res.stderr[-3000:]
    return res.stdout


def test_the_wheel_has_no_answer_source(kit):
    folder, site = kit
    names = sorted(p.relative_to(site).as_posix() for p in site.rglob("*") if p.is_file())
    assert "prp3lib/geometry.py" in names and "prp3lib/exercises/__init__.py" in names
    assert not [n for n in names if re.search(r"exercises/ch\d\d_", n)]
    for path in site.rglob("*.py"):
        assert not re.search(r"^def reference\(", path.read_text(), re.M) or path.name == "_core.py", path
    out = _run_kit(site, "import prp3lib.exercises as e; print(hasattr(e, 'reference'), e.__file__)")
    assert out.startswith("False ") and str(site) in out
    data = json.loads((site / "prp3lib" / "exercises" / "kit_answers.json").read_text())
    for label, entry in data["exercises"].items():     # only hashes, grid decades, shapes and texts
        if entry["kind"] == "written":
            continue
        assert len(entry["step"]) == int(np.prod(entry["shape"])) and all(s > 0 for s in entry["step"]), label
        hashes = entry["ref"] + (entry["abs"] or []) + [h for m in entry["mistakes"] for h in m["set"]]
        assert hashes and all(re.fullmatch(r"[0-9a-f]{16}", h) for h in hashes), label
        assert re.fullmatch(r"[0-9a-f]{32}", entry["salt"]), label
        assert len(entry["ref"]) == 1, label                # one hash of the whole answer
        assert len(entry["offset"]) == len(entry["step"]) and all(
            abs(o) <= s / 2 for o, s in zip(entry["offset"], entry["step"])), label
        assert sorted(entry) == ["abs", "hint", "kind", "mistakes", "nonzero", "offset", "ref", "rule", "salt",
                                 "shape", "step", "unit"], label
    salts = [e["salt"] for e in data["exercises"].values() if e["kind"] == "numeric"]
    assert len(set(salts)) == len(salts)                  # a salt per exercise
    req = (folder / "requirements.txt").read_text()
    assert re.search(r"^numpy==[\d.]+$", req, re.M) and req.rstrip().endswith(".whl")
    assert (folder / "README.md").read_text().count("pip install -r requirements.txt") >= 1
    notebooks = sorted(p.name for p in (folder / "notebooks").glob("*.ipynb"))
    assert notebooks == sorted(p.with_suffix(".ipynb").name for p in (ROOT / "book").glob("[0-9][0-9]-*.md"))


def _cases():
    """Answers and what the book's checker says of them (the kit must say the same)."""
    from prp3lib.exercises import check, exercises, get, reference
    cases = []
    for label in exercises():
        if get(label).kind != "numeric":
            continue
        ref = np.asarray(reference(label), dtype=float)
        three = np.array([float(f"{x:.3g}") for x in ref.ravel()]).reshape(ref.shape)
        for answer in (ref, three, ref * 1.03 + (ref == 0) * 1.0, -ref, ref * 1000.0):
            fb = check(label, answer.tolist())
            cases.append((label, answer.tolist(), fb.ok, fb.message))
    return cases


@pytest.mark.slow
def test_the_kit_checker_judges_as_the_book(kit):
    _, site = kit
    cases = _cases()
    out = _run_kit(site, "import json\nfrom prp3lib.exercises import check\n"
                         f"cases = json.loads({json.dumps(json.dumps(cases))})\n"
                         "print(json.dumps([[check(l, a).ok, check(l, a).message] for l, a, _, _ in cases]))")
    got = json.loads(out)
    assert len(got) == len(cases) > 100
    wrong = [(c[0], c[1], c[2], g[0], c[3], g[1]) for c, g in zip(cases, got) if c[2] != g[0]]
    assert not wrong, wrong[:5]
    # the reference is accepted for every exercise, and most 3 %-off answers are refused
    assert all(c[2] is True for c in cases[0::5])
    assert sum(c[2] is False for c in cases[2::5]) >= 0.8 * len(cases[2::5])
    # the hints agree on the sign flips and unit slips
    same = sum(1 for c, g in zip(cases, got) if c[3] == g[1])
    assert same >= 0.9 * len(cases), same


def test_the_kit_gives_the_students_own_numbers(kit, tmp_path):
    """A course with personal numbers: the kit's values() reads this kernel's student's row of
    prp3-params.json (the grading kernel runs the kit in the submission's folder), else the book's."""
    _, site = kit
    row = {"geometry-1": {"t": 2.45, "y_amp": 0.0311}, "geometry-3": {"x": 0.02914}}
    (tmp_path / "prp3-params.json").write_text(json.dumps({"format": "prp3-params 1", "students": {"alice": row}}))
    code = (f"import sys, json; sys.path.insert(0, {str(site)!r})\n"
            "from prp3lib.exercises import values\n"
            "print(json.dumps([values('geometry-1'), values('geometry-3')]))")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PRP3_SEED", "PRP3_PARAMS",
                                                           "PRP3_SECRET", "JUPYTERHUB_USER")}
    seen = {}
    for student in ("alice", "carol", ""):
        res = subprocess.run([sys.executable, "-I", "-c", code], capture_output=True, text=True, timeout=300,
                             cwd=tmp_path, env=dict(env, PRP3_STUDENT=student))
        assert res.returncode == 0, res.stderr[-3000:]
        seen[student] = json.loads(res.stdout)
    book = [{"y_amp": 0.02, "t": 2.0}, {"x": 0.035}]           # the statements' defaults
    assert seen["alice"] == [row["geometry-1"], row["geometry-3"]]
    assert seen["carol"] == book and seen[""] == book          # not in the table, no student: the book's


def _table_rows(text):
    """``{label: {name: value}}`` of the Markdown lines ``* **label**: name = value; ...``."""
    rows = {}
    for line in text.splitlines():
        m = re.fullmatch(r"\* \*\*([\w-]+)\*\*: (.+)", line)
        if m:
            rows[m.group(1)] = {k: float(v) for k, v in (item.split(" = ") for item in m.group(2).split("; "))}
    return rows


def test_the_kits_numbers_table(kit, tmp_path):
    """The set-up cell's table of numbers, from the kit: every exercise with parameters and the
    book's values without a course table; a student's own row of prp3-params.json with one."""
    from prp3lib.exercises import exercises, get, params_table, values
    _, site = kit
    table = params_table(["alice", "bob"], "a course secret for the kit's test")
    (tmp_path / "prp3-params.json").write_text(json.dumps(table))
    row = table["students"]["alice"]
    code = (f"import sys, json; sys.path.insert(0, {str(site)!r})\n"
            "from prp3lib.exercises import numbers_table\n"
            "print(json.dumps([numbers_table(), numbers_table(['robot-2', 'robot-4', 'nope']),"
            " numbers_table(['robot-4']), numbers_table(['geometry-1'], student='alice')]))")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PRP3_SEED", "PRP3_PARAMS",
                                                           "PRP3_SECRET", "JUPYTERHUB_USER", "PRP3_STUDENT")}
    seen = {}
    for student in ("", "alice"):
        res = subprocess.run([sys.executable, "-I", "-c", code], capture_output=True, text=True, timeout=300,
                             cwd=tmp_path, env=dict(env, PRP3_STUDENT=student))
        assert res.returncode == 0, res.stderr[-3000:]
        seen[student] = json.loads(res.stdout)
    book = {lb: values(lb) for lb in exercises() if get(lb).params}       # the instructor's registry
    every, subset, written, named = seen[""]
    assert every.startswith("**The numbers of your exercises:**")
    assert _table_rows(every) == book and len(book) >= 38
    assert _table_rows(subset) == {"robot-2": book["robot-2"]}            # a written and an unknown label: no line
    assert written == ""
    assert _table_rows(named) == {"geometry-1": row["geometry-1"]}         # the student named, not the kernel's
    mine = _table_rows(seen["alice"][0])
    assert mine == row and sorted(mine) == sorted(book)
    assert all(mine[lb] != book[lb] for lb in book)                       # never the book's numbers
    assert _table_rows(seen["alice"][1]) == {"robot-2": row["robot-2"]}


def test_the_kit_refuses_malformed_answers(kit):
    _, site = kit
    out = _run_kit(site, "from prp3lib.exercises import check\n"
                         "for a in ('0.1', True, 1j, float('nan'), 10**400, None, [1, 2]):\n"
                         "    fb = check('geometry-2', a); print(fb.ok, fb.message)\n"
                         "print(check('nope', 1).ok)")
    lines = out.strip().splitlines()
    assert [line.split(" ", 1)[0] for line in lines] == ["False"] * 8
    assert "text" in lines[0] and "True/False" in lines[1] and "complex" in lines[2]


@pytest.mark.coursework
def test_the_kit_works_alone_in_a_fresh_venv(tmp_path):
    """python3.11 -m venv, pip install -r requirements.txt, run a notebook, check right and wrong."""
    if not KIT.is_file():
        pytest.fail("no _build/student-kit.zip: run `make student` first")
    python = shutil.which("python3.11")
    assert python, "python3.11 is needed for the kit's test"
    with zipfile.ZipFile(KIT) as zf:
        zf.extractall(tmp_path)
    folder = tmp_path / "prp3-student-kit"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PRP3_SEED", "VIRTUAL_ENV")}
    env["MPLBACKEND"] = "Agg"

    def run(*cmd, timeout=900):
        res = subprocess.run(cmd, cwd=folder, env=env, capture_output=True, text=True, timeout=timeout)
        assert res.returncode == 0, " ".join(map(str, cmd)) + "\n" + res.stdout[-2000:] + res.stderr[-3000:]
        return res.stdout

    run(python, "-m", "venv", str(tmp_path / "venv"))
    bin_ = tmp_path / "venv" / "bin"
    env["PATH"] = f"{bin_}{os.pathsep}{env.get('PATH', '')}"
    # --no-compile: the modules a student imports are compiled when first imported (the rest of
    # JupyterLab, SciPy, ... never is); the venv is as fresh as theirs
    run(str(bin_ / "pip"), "install", "--disable-pip-version-check", "--no-compile", "-q", "-r", "requirements.txt")
    run(str(bin_ / "jupyter"), "nbconvert", "--to", "notebook", "--execute", "--output-dir", str(tmp_path / "out"),
        "notebooks/01-robot.ipynb")
    assert (tmp_path / "out" / "01-robot.ipynb").is_file()
    from prp3lib.exercises import reference
    wheel = next(folder.glob("prp3lib-*.whl"))
    with zipfile.ZipFile(wheel) as whl:
        seed = json.loads(whl.read("prp3lib/exercises/kit_answers.json"))["seed"]   # make student SEED=...
    right = float(reference("robot-2", seed))
    out = run(str(bin_ / "python"), "-c",
              "import prp3lib, prp3lib.exercises as e\n"
              "assert 'site-packages' in prp3lib.__file__, prp3lib.__file__\n"
              "assert not hasattr(e, 'reference')\n"
              f"print(e.check('robot-2', {right!r}).ok, e.check('robot-2', {right * 1.05!r}).ok)")
    assert out.split() == ["True", "False"]


def search_space(label):
    """The grid points an attacker scans (by increasing size) to reach the answer of ``label``:
    the product over its elements of 2|k| + 1, k the element in the kit's steps (twice its tolerance)."""
    from prp3lib.exercises import get, reference
    ref = np.asarray(reference(label), dtype=float)
    tol = get(label).tolerance(ref)
    return math.prod(2 * abs(round(x / (2 * t))) + 1 for x, t in zip(ref.ravel(), tol.ravel()))


def test_the_kit_hashes_the_whole_answer_slowly():
    """One PBKDF2 hash per whole answer, with a salt per exercise and the kit's iterations;
    every answer of three numbers or more spans at least 1e5 grid points (the time per hash
    and the days they make are measured by benchmarks/bench_kit_hash.py)."""
    kit_tool = _tool("kit")
    digest = kit_tool.kit_hash.digest
    salt = bytes(16)
    assert kit_tool.ITERATIONS >= 100_000
    assert digest(salt, 50, "x", (1, 2, 3)) != digest(salt, 50, "x", (1, 2, 4))      # the whole answer
    assert digest(salt, 50, "x", (1, 2, 3)) != digest(bytes([1]) * 16, 50, "x", (1, 2, 3))
    from prp3lib.exercises import exercises, get, reference
    sizes = {lb: search_space(lb) for lb in exercises()
             if get(lb).kind == "numeric" and np.size(reference(lb)) >= 3}
    assert len(sizes) >= 8 and min(sizes.values()) >= 1e5, min(sizes.items(), key=lambda kv: kv[1])
