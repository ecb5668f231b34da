"""No reference answer in the student edition: its notebooks, its HTML site and its kit.

Needs ``make student`` (marked ``coursework``: ``make test-coursework`` builds it first).
Every element of every numeric exercise's reference answer, for the seed of the build,
is written at several precisions (3 to 6 significant figures, 2 to 6 decimals), and each
form with at least four significant digits as written (three of them not trailing zeros)
is searched for in the visible text of every
student page, in every student notebook and in every text file of the kit. Fewer digits
would match unrelated numbers (and a whole-number answer such as a count of degrees of
freedom cannot be hidden by any search).
"""
from __future__ import annotations

import json
import re
import zipfile
from pathlib import Path

import nbformat
import numpy as np
import pytest
from bs4 import BeautifulSoup

ROOT = Path(__file__).resolve().parent.parent
STUDENT = ROOT / "_build" / "student"
KIT = ROOT / "_build" / "student-kit.zip"
pytestmark = pytest.mark.coursework


def _built():
    if not (STUDENT / "html" / "index.html").is_file() or not KIT.is_file():
        pytest.fail("the student edition is not built: run `make student` first")


def _kit_seed():
    with zipfile.ZipFile(KIT) as zf:
        wheel = next(n for n in zf.namelist() if n.endswith(".whl"))
        with zipfile.ZipFile(zf.open(wheel)) as whl:
            return json.loads(whl.read("prp3lib/exercises/kit_answers.json"))["seed"]


def forms(value):
    """The ways a page could write ``value``, with at least four significant digits."""
    out = set()
    v = abs(float(value))
    if v == 0 or not np.isfinite(v):
        return out
    for p in range(3, 7):
        out.add(f"{v:.{p}g}")
    for d in range(2, 7):
        out.add(f"{v:.{d}f}")
    keep = set()
    for s in out:
        if "e" in s:
            continue
        digits = s.replace(".", "").lstrip("0")        # the significant digits as written
        if len(digits) >= 4 and len(digits.rstrip("0")) >= 3:
            keep.add(s)
    return keep


def references(seed):
    from prp3lib.exercises import exercises, get, reference
    out = {}
    for label in exercises():
        if get(label).kind == "numeric":
            out[label] = sorted({f for x in np.ravel(reference(label, seed)) for f in forms(x)})
    return out


def _texts():
    for path in sorted((STUDENT / "html").rglob("*.html")):
        soup = BeautifulSoup(path.read_text(errors="replace"), "html.parser")
        for tag in soup(["script", "style"]):
            tag.decompose()
        yield str(path.relative_to(ROOT)), soup.get_text(" ")
    for path in sorted(STUDENT.rglob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        yield str(path.relative_to(ROOT)), "\n".join(c.source for c in nb.cells)
    with zipfile.ZipFile(KIT) as zf:
        for name in zf.namelist():
            if name.endswith(".whl"):
                with zipfile.ZipFile(zf.open(name)) as whl:
                    for inner in whl.namelist():
                        yield f"{name}!{inner}", whl.read(inner).decode(errors="replace")
            elif not name.endswith("/"):
                yield name, zf.read(name).decode(errors="replace")


def test_forms_find_a_planted_answer():
    """The search itself: a value written at 4 or 5 significant figures is found, 3 is not searched."""
    found = forms(0.0433012)
    assert "0.04330" in found and "0.0433" not in found and "0.043301" in found
    text = "the slider moves 0.04330 m"
    assert any(re.search(rf"(?<![\d.]){re.escape(f)}(?!\d)", text) for f in found)


def test_no_reference_answer_in_the_student_edition():
    _built()
    refs = references(_kit_seed())
    assert sum(map(len, refs.values())) > 50          # the search has something to look for
    pattern = {label: [re.compile(rf"(?<![\d.]){re.escape(f)}(?!\d)") for f in fs] for label, fs in refs.items()}
    hits = []
    n_files = 0
    for where, text in _texts():
        n_files += 1
        for label, regexes in pattern.items():
            for rx in regexes:
                m = rx.search(text)
                if m:
                    hits.append(f"{label}: {m.group(0)!r} in {where}: ...{text[max(0, m.start() - 80):m.end() + 40]!r}")
    assert n_files > 30
    assert not hits, f"{len(hits)} reference values in the student edition:\n" + "\n".join(hits[:40])


def test_no_solution_and_answer_cells_ready():
    _built()
    for path in sorted(STUDENT.glob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        text = "\n".join(c.source for c in nb.cells)
        assert "solution-start" not in text and "BEGIN SOLUTION" not in text, path
        checks = [k for k, c in enumerate(nb.cells) if "check" in c.metadata.get("tags", [])]
        for k in checks:
            assert nb.cells[k - 1].source.startswith("answer = ..."), (path, k)
    for page in sorted((STUDENT / "html" / "book").glob("[0-9][0-9]-*.html")):
        html = page.read_text()
        assert "Correct." not in html, page
        assert f'href="{page.stem}.ipynb"' in html, page            # the download link of the page ...
        assert (page.parent / f"{page.stem}.ipynb").is_file(), page    # ... and its student notebook
        nb = nbformat.read(page.parent / f"{page.stem}.ipynb", as_version=4)
        assert nb.metadata["prp3_edition"] == "student"
    assert not (STUDENT / "html" / "book" / "instructors.html").exists()
    assert "instructor" not in (STUDENT / "html" / "book" / "intro.html").read_text().lower()


def accepted_forms(value, digits=3):
    """The accepted ways of writing ``value`` the search looks for: ``digits`` to 6 significant
    figures, with at least ``digits`` significant digits written; not a section, figure or
    exercise number (one or two digits, a point, one digit: 10.5, 2.4)."""
    out = set()
    v = abs(float(value))
    if v == 0 or not np.isfinite(v):
        return out
    for p in range(digits, 7):
        s = f"{v:.{p}g}"
        if "e" in s or len(s.replace(".", "").lstrip("0").rstrip("0")) < digits:
            continue
        if re.fullmatch(r"\d{1,2}\.\d", s):
            continue
        out.add(s)
    return out


LEAK_STUDENTS = ("s001", "s002", "s003")
LEAK_SECRET = "leak-search secret"
#: A book answer that is also a number the library's API page prints for another purpose: the
#: half-width l0 / (2 sqrt 3) of the workspace (explorer-3) is a coordinate of A1 in the frames'
#: doctests. Its statement needs another l0 (chapter 11's text); until then it is reported.
COINCIDENCES = {("book/explorer-3", "api.html")}


def _pattern(forms):
    return re.compile(r"(?<![\d.])(" + "|".join(re.escape(f) for f in sorted(forms, key=len, reverse=True))
                      + r")(?!\d)")


def test_no_accepted_answer_in_the_student_pages():
    """The book's answers (3 significant figures up) and three students' (4 up: shorter random
    numbers match unrelated ones), as written and scaled by 1e3 and 1e-3 (mm for m, kN for N),
    in no student page. A one-number answer is searched for alone; an answer of several numbers
    as all its non-zero numbers within 300 characters (one of them alone is no answer: 0.866 is
    sin 60 degrees before it is a unit vector's component)."""
    if not (STUDENT / "html" / "index.html").is_file():
        pytest.fail("the student site is not built: run `make student` first")
    from prp3lib.exercises import answer_key
    keys = {"book": answer_key("book", None)}
    keys.update({s: answer_key(s, LEAK_SECRET) for s in LEAK_STUDENTS})
    searches = []                           # (who/label, scale, [pattern per non-zero element])
    for who, key in keys.items():
        digits = 3 if who == "book" else 4
        for label, answer in key.items():
            for scale in (1.0, 1e3, 1e-3):
                forms = [accepted_forms(x * scale, digits) for x in answer if x != 0]
                if forms and all(forms):
                    searches.append((f"{who}/{label}", scale, [_pattern(f) for f in forms]))
    assert len(searches) > 300
    pages = []
    for path in sorted((STUDENT / "html").rglob("*.html")):
        soup = BeautifulSoup(path.read_text(errors="replace"), "html.parser")
        for tag in soup(["script", "style"]):
            tag.decompose()
        pages.append((path.name, soup.get_text(" ")))
    assert len(pages) > 15
    hits, known = [], []
    for name, text in pages:
        for who, scale, patterns in searches:
            for m in patterns[0].finditer(text):
                window = text[max(0, m.start() - 300):m.end() + 300]
                if all(p.search(window) for p in patterns[1:]):
                    line = f"{who} x{scale:g}: {m.group(1)!r} in {name}: ...{text[max(0, m.start() - 60):m.end() + 30]!r}"
                    (known if (who, name) in COINCIDENCES else hits).append(line)
                    break
    print(f"\nleak search: {len(searches)} answers in {len(pages)} pages: {len(hits)} hits, "
          f"{len(known)} known coincidences")
    assert not hits, f"{len(hits)} accepted answers in the student pages:\n" + "\n".join(hits[:60])
