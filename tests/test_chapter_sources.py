"""The chapters are MyST Markdown notebooks: text sources, nothing generated under book/."""
from __future__ import annotations

import subprocess
from pathlib import Path

import jupytext
import pytest

from _shared import chapter_sources

ROOT = Path(__file__).resolve().parent.parent
SOURCES = chapter_sources()


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_round_trip_through_jupytext_is_byte_identical(path):
    text = path.read_text()
    back = jupytext.writes(jupytext.reads(text, fmt="md:myst"), fmt="md:myst")
    assert back == text, f"{path.name}: jupytext rewrites it; open and save it once in JupyterLab"


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_header_is_myst_with_python3(path):
    nb = jupytext.read(path)
    meta = nb.metadata
    assert meta["jupytext"]["text_representation"]["format_name"] == "myst", path.name
    assert meta["kernelspec"]["name"] == "python3" and meta["kernelspec"]["language"] == "python"
    assert any(c.cell_type == "code" for c in nb.cells), f"{path.name}: no {{code-cell}}"


def test_no_notebook_and_no_generated_file_under_book():
    generated = [p.relative_to(ROOT) for p in (ROOT / "book").rglob("*")
                 if p.suffix == ".ipynb" or p.name == "_vendor"]
    generated = [p for p in generated if ".ipynb_checkpoints" not in p.parts]
    assert not generated, f"build products under book/: {generated}"


def test_no_tracked_notebook_generator_or_tracker_name():
    try:
        files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True,
                               check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("needs a git checkout: git ls-files lists the tracked files")
    assert not [f for f in files if f.endswith(".ipynb")]
    assert not [f for f in files if f.startswith("tools/make_ch") or f.endswith("nbgen.py")]
    assert not [f for f in files if "issue" in Path(f).name.lower()], "a file named after a tracker item"


def test_every_chapter_is_in_the_toc():
    toc = (ROOT / "_toc.yml").read_text()
    for path in SOURCES:
        assert f"file: book/{path.stem}\n" in toc, path.name


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_no_substitution_inside_math(path):
    """MyST does not substitute ``{{ name }}`` inside ``$...$``: it would show the braces."""
    import re
    for cell in jupytext.read(path).cells:
        if cell.cell_type != "markdown":
            continue
        for math in re.findall(r"(?<!\$)\$([^$\n]+)\$(?!\$)", cell.source):
            assert "{{" not in math, f"{path.name}: a substitution inside math: ${math}$"
