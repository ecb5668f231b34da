"""Licence, citation and the Binder specification (static checks of the files)."""
from __future__ import annotations

import re
import tomllib
from pathlib import Path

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
