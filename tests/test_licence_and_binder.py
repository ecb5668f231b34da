"""Licence, citation, the version and the Binder specification (static checks; one fresh venv, coursework)."""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent


def _pins(path):
    out = {}
    for line in path.read_text().splitlines():
        m = re.match(r"^([A-Za-z0-9_.-]+)==(\S+)$", line.strip())
        if m:
            out[m.group(1).lower()] = m.group(2)
    return out


def test_licences_are_stated_everywhere():
    text = (ROOT / "LICENSE").read_text()
    assert "Attribution 4.0 International Public License" in text and "Section 8" in text
    assert (ROOT / "LICENSE-CODE").read_text().startswith("MIT License")
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["license"] == "MIT" and "LICENSE-CODE" in project["license-files"]
    assert project["requires-python"] == ">=3.11"
    footer = yaml.safe_load((ROOT / "_config.yml").read_text())["html"]["extra_footer"]
    assert "CC BY 4.0" in footer and "MIT" in footer
    preface = (ROOT / "book" / "intro.md").read_text()
    assert re.search(r"^## Licence", preface, re.M) and "CC BY 4.0" in preface and "MIT" in preface


def test_citation_file():
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0" and cff["license"] == ["CC-BY-4.0", "MIT"]
    assert cff["preferred-citation"]["type"] == "book"
    titles = [r["title"] for r in cff["references"]]
    assert any(t.startswith("prp3lib") for t in titles) and any("3-PRP" in t for t in titles)
    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert cff["version"] == version


def test_binder_pins_python_and_the_book_requirements():
    assert (ROOT / "binder" / "runtime.txt").read_text().strip() == "python-3.11"
    binder, book = _pins(ROOT / "binder" / "requirements.txt"), _pins(ROOT / "requirements.txt")
    assert {"numpy", "matplotlib", "ipywidgets", "jupyterlab", "jupytext"} <= set(binder)
    assert {k: book.get(k) for k in binder} == binder          # the same pins as the book
    post = (ROOT / "binder" / "postBuild").read_text()
    assert "pip install --no-cache-dir -e ." in post and "tools/jupyterlab/overrides.json" in post
    assert (ROOT / "binder" / "postBuild").stat().st_mode & 0o100


# ------------------------------------------------------------------ what binder/ must install
def _imported_modules(library=True):
    """Every module the chapters' code cells and (``library``) prp3lib's sources import (absolute imports)."""
    import ast

    import jupytext
    sources = []
    for chapter in sorted((ROOT / "book").glob("[0-9][0-9]-*.md")):
        for cell in jupytext.read(chapter, fmt="md:myst").cells:
            if cell.cell_type == "code":
                code = "\n".join(line for line in cell.source.splitlines() if not line.lstrip().startswith(("%", "!")))
                sources.append((f"{chapter.name}", code))
    for path in sorted((ROOT / "src" / "prp3lib").rglob("*.py")) if library else ():
        sources.append((str(path.relative_to(ROOT)), path.read_text()))
    found = {}
    for where, code in sources:
        for node in ast.walk(ast.parse(code)):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 else [])
            for name in names:
                found.setdefault(name, where)
    return found


def _closure(pins):
    """The distributions that installing ``pins`` installs (their requirements, recursively, no extras)."""
    from importlib.metadata import PackageNotFoundError, requires
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name
    seen, todo = set(), [canonicalize_name(p) for p in pins]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        try:
            reqs = requires(name) or []
        except PackageNotFoundError:
            continue
        for text in reqs:
            req = Requirement(text)
            if req.marker is None or req.marker.evaluate({"extra": ""}):
                todo.append(canonicalize_name(req.name))
    return seen


def _missing_from(pins):
    """Top-level modules imported by the chapters or prp3lib that ``pins`` would not install."""
    from importlib.metadata import packages_distributions
    from packaging.utils import canonicalize_name
    provided = packages_distributions()
    have = _closure(pins)
    missing = {}
    for name, where in _imported_modules().items():
        top = name.split(".")[0]
        if top in sys.stdlib_module_names or top == "prp3lib":     # prp3lib: binder/postBuild
            continue
        dists = {canonicalize_name(d) for d in provided.get(top, [])}
        assert dists, f"{where} imports {name}, which no installed distribution provides"
        if not dists & have:
            missing[top] = where
    return missing


def test_binder_installs_every_module_the_chapters_import():
    pins = _pins(ROOT / "binder" / "requirements.txt")
    assert _missing_from(pins) == {}
    # the check finds a missing requirement: without scipy and mujoco (binder/ before 0.2.0)
    missing = _missing_from({k: v for k, v in pins.items() if k not in ("scipy", "mujoco")})
    assert sorted(missing) == ["mujoco", "scipy"], missing


def test_version_is_single_sourced():
    import prp3lib
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert prp3lib.__version__ == project["version"] == "0.2.0"
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["version"] == project["version"]
    assert [r["version"] for r in cff["references"] if r["title"].startswith("prp3lib")] == [project["version"]]
    assert re.search(rf"^## {re.escape(project['version'])} \(\d{{4}}-\d\d-\d\d\)$",
                     (ROOT / "CHANGELOG.md").read_text(), re.M)


def test_citation_names_the_repository():
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    url = (yaml.safe_load((ROOT / "_config.yml").read_text())["repository"] or {}).get("url") or ""
    if url:
        assert cff["repository-code"] == url.rstrip("/")
    else:          # the documented placeholder until the repository is published
        assert cff["repository-code"] == "https://github.com/ORG/prp3-book"
        assert "placeholder" in (ROOT / "CITATION.cff").read_text()


@pytest.mark.coursework
def test_binder_and_the_install_cell_in_a_fresh_venv(tmp_path):
    """binder/requirements.txt in a fresh python3.11 venv, then the two ways prp3lib gets there.

    1. The student notebooks' first cell (Colab, a hub without prp3lib): it installs the student
       kit's wheel of the release; the release is served here from 127.0.0.1 at the path GitHub
       gives release assets (the cell's host is the only thing changed). Every module the
       chapters import then imports, and the library has no reference answers.
    2. The course guide's users' environment (book/course-guide.md, block guide-users-env), then
       binder/postBuild (as repo2docker runs it), each in a copy of the repository: prp3lib from
       the repository; every module the chapters and prp3lib import then imports.
    """
    import importlib
    import zipfile

    from tools.serve import serve

    def tool(name):
        return importlib.import_module(f"tools.{name}")

    python = shutil.which("python3.11")
    assert python, "python3.11 is needed (binder/runtime.txt)"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PRP3_SEED", "VIRTUAL_ENV")}
    venv = tmp_path / "venv"
    env.update(PATH=f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}", MPLBACKEND="Agg")

    def run(*cmd, cwd=tmp_path, timeout=1200):
        res = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True,
                             timeout=timeout)
        assert res.returncode == 0, " ".join(map(str, cmd)) + "\n" + res.stdout[-3000:] + res.stderr[-3000:]
        return res.stdout

    run(python, "-m", "venv", venv)
    run(venv / "bin" / "pip", "install", "--disable-pip-version-check", "--no-compile", "-q", "-r",
        ROOT / "binder" / "requirements.txt")              # compiled on first import, as needed
    py = venv / "bin" / "python"
    assert run(py, "-c", "import importlib.util as u; print(u.find_spec('prp3lib'))").strip() == "None"

    # 1. the install cell, against the release served locally: the wheel of the kit `make student`
    #    built, the one `make release` attaches
    version = tool("bookconfig").version()
    kit = ROOT / "_build" / "student-kit.zip"
    if not kit.is_file():
        pytest.fail("no _build/student-kit.zip: run `make student` first")
    assets = tmp_path / "www" / "test-org" / "test-book" / "releases" / "download" / f"v{version}"
    assets.mkdir(parents=True)
    with zipfile.ZipFile(kit) as zf:
        wheel = next(n for n in zf.namelist() if n.endswith(".whl"))
        (assets / wheel.rsplit("/", 1)[1]).write_bytes(zf.read(wheel))
    with serve(tmp_path / "www") as base:
        cfg = tool("bookconfig").BookConfig(repository_url="https://github.com/test-org/test-book")
        cell = tool("editions").install_cell(cfg, edition="student").source
        assert cell.count("https://github.com/") == 1
        cell = cell.replace("https://github.com/", base + "/")
        run(py, "-c", cell)
    chapter_modules = sorted(_imported_modules(library=False))
    out = run(py, "-c", "import importlib, prp3lib, prp3lib.exercises as e\n"
                        f"for m in {chapter_modules!r}: importlib.import_module(m)\n"
                        "print(prp3lib.__version__, hasattr(e, 'reference'), "
                        "importlib.util.find_spec('prp3lib.exercises.ch03_geometry'))")
    assert out.split() == [version, "False", "None"]
    run(py, "-c", cell.replace("subprocess.check_call", "raise SystemExit"))   # installed: the cell does nothing

    # 2. the course guide's users' environment (a hub's), then binder/postBuild (Binder's), each in a
    #    copy of the repository; the guide's block without sudo, the venv's pip first on PATH
    clone = tmp_path / "clone"
    for item in ("binder", "src", "tools", "pyproject.toml", "README.md", "LICENSE", "LICENSE-CODE"):
        copy = shutil.copytree if (ROOT / item).is_dir() else shutil.copy2
        copy(ROOT / item, clone / item, **({"ignore": shutil.ignore_patterns("__pycache__", "*.egg-info")}
                                             if (ROOT / item).is_dir() else {}))
    guide = (ROOT / "book" / "course-guide.md").read_text()
    block = re.search(r"^```\{code-block\} bash\n:name: guide-users-env\n(?::\w+:[^\n]*\n)*\n(.*?)^```$",
                      guide, re.M | re.S).group(1)
    modules = sorted(_imported_modules())
    importer = ("import importlib, prp3lib, prp3lib.exercises as e\n"
                f"for m in {modules!r}: importlib.import_module(m)\n"
                "print(prp3lib.__version__, hasattr(e, 'reference'), prp3lib.__file__)")
    for step in (block.replace("sudo -E ", ""), f"bash {clone / 'binder' / 'postBuild'}"):
        run(venv / "bin" / "pip", "uninstall", "-y", "-q", "prp3lib")
        run("bash", "-c", step, cwd=clone)
        out = run(py, "-c", importer)
        assert out.split()[:2] == [version, "True"], (step, out)
    assert str(clone / "src") in out                     # postBuild: editable, from the repository
    assert (venv / "share" / "jupyter" / "lab" / "settings" / "overrides.json").is_file()
