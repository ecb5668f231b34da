"""The docs name what the tree holds: README's module table (and subpackages), CONTRIBUTING's lists.

Each test reads the tree (``src/prp3lib/``, ``book/``, the ``Makefile``) and the
document, and fails naming what is missing from the document or named there but
gone from the tree, so that a module, a chapter or a ``make`` target added
without docs turns the suite red.
"""
from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PKG = ROOT / "src" / "prp3lib"
README = ROOT / "README.md"
CONTRIBUTING = ROOT / "CONTRIBUTING.md"
MAKEFILE = ROOT / "Makefile"
README_MAX_LINES = 160

#: A rule line of the Makefile: ``name:`` or ``name: prerequisites`` (not ``NAME := value``).
RULE = re.compile(r"^([a-zA-Z][a-zA-Z0-9_-]*)\s*:(?!=)")


def library_modules() -> set[str]:
    """The modules of prp3lib: ``name`` for ``name.py`` (not ``__init__``), ``name/`` for a subpackage."""
    found = {p.stem for p in PKG.glob("*.py") if p.name != "__init__.py"}
    found |= {f"{p.name}/" for p in PKG.iterdir() if (p / "__init__.py").is_file()}
    return found


def module_table_rows(text: str):
    """The cells of each body row of README's table whose header is ``| module |``."""
    in_table = False
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.startswith("|") else []
        if not cells:
            in_table = False
        elif cells[0] == "module":
            in_table = True
        elif in_table and not set(cells[0]) <= set("-: "):
            yield cells


def readme_module_table(text: str) -> set[str]:
    """The names in backticks in the first column of README's table whose header is ``| module |``."""
    return {name for cells in module_table_rows(text) for name in re.findall(r"`([^`]+)`", cells[0])}


def subpackage_modules() -> dict[str, set[str]]:
    """``{"engine/": {"stages.py", ...}, ...}``: the public modules (no ``_`` prefix) of each subpackage."""
    return {f"{d.name}/": {p.name for p in d.glob("*.py") if not p.name.startswith("_")}
            for d in sorted(PKG.iterdir()) if (d / "__init__.py").is_file()}


def readme_subpackage_rows(text: str) -> dict[str, set[str]]:
    """``{"engine/": {"stages.py", ...}}``: the ``name.py`` in backticks in the row of each ``pkg/`` of the table."""
    rows = {}
    for cells in module_table_rows(text):
        for name in re.findall(r"`([^`]+/)`", cells[0]):
            rows[name] = set(re.findall(r"`([A-Za-z0-9_]+\.py)`", " ".join(cells[1:])))
    return rows


def makefile_targets() -> dict[str, bool]:
    """``{target: listed by make help}``: a target is listed when a ``## `` comment sits above it."""
    targets, described = {}, False
    for line in MAKEFILE.read_text(encoding="utf-8").splitlines():
        match = RULE.match(line)
        if match and not line.startswith((".PHONY", "$")):
            targets.setdefault(match.group(1), described)
        if not line.startswith("## "):
            described = False
        else:
            described = True
    return targets


def test_readme_is_at_most_160_lines():
    n = len(README.read_text(encoding="utf-8").splitlines())
    assert n <= README_MAX_LINES, f"README.md has {n} lines, more than {README_MAX_LINES}"


def test_readme_module_table_lists_exactly_the_modules_of_prp3lib():
    table = {name.rstrip("/") for name in readme_module_table(README.read_text(encoding="utf-8"))}
    modules = {name.rstrip("/") for name in library_modules()}
    assert table, "README.md has no module table (a table with the header | module | ...)"
    missing, gone = sorted(modules - table), sorted(table - modules)
    assert not missing and not gone, (
        f"README.md's module table: modules of src/prp3lib/ not listed {missing}; "
        f"listed but not in src/prp3lib/ {gone}")


def test_every_library_module_has_its_test_module():
    """``src/prp3lib/<name>.py`` and the subpackage ``<name>/`` are tested in ``tests/test_<name>.py`` (no exception)."""
    modules = library_modules()
    assert "robot" in modules and "engine/" in modules, sorted(modules)      # the reader of the tree works
    missing = sorted(f"tests/test_{name.rstrip('/')}.py" for name in modules
                     if not (ROOT / "tests" / f"test_{name.rstrip('/')}.py").is_file())
    assert missing == [], f"library modules without their test module: {missing}"


def test_readme_names_every_module_of_each_subpackage():
    rows = readme_subpackage_rows(README.read_text(encoding="utf-8"))
    tree = subpackage_modules()
    assert {"engine/", "plotting/", "explorer/", "exercises/"} <= set(tree), sorted(tree)
    for pkg, modules in tree.items():
        named = rows.get(pkg, set())
        missing, gone = sorted(modules - named), sorted(named - modules)
        assert not missing and not gone, (
            f"README.md's row of {pkg}: modules of src/prp3lib/{pkg} not named {missing}; "
            f"named but not in src/prp3lib/{pkg} {gone}")


def test_contributing_names_every_chapter():
    text = CONTRIBUTING.read_text(encoding="utf-8")
    chapters = {f"book/{p.name}" for p in (ROOT / "book").glob("[0-9][0-9]-*.md")}
    named = set(re.findall(r"book/[0-9][0-9]-[A-Za-z0-9_-]+\.md", text))
    assert len(chapters) >= 12, sorted(chapters)
    missing, gone = sorted(chapters - named), sorted(named - chapters)
    assert not missing and not gone, (
        f"CONTRIBUTING.md: chapters not named {missing}; named but not in book/ {gone}")


def test_every_make_target_is_listed_by_make_help():
    targets = makefile_targets()
    assert {"help", "setup", "book", "check", "unit", "test"} <= set(targets), sorted(targets)
    silent = sorted(t for t, listed in targets.items() if not listed)
    assert not silent, f"Makefile targets without a `## ` description (make help omits them): {silent}"


def test_contributing_names_every_make_target():
    text = CONTRIBUTING.read_text(encoding="utf-8")
    targets = set(makefile_targets())
    named = set(re.findall(r"`make ([a-zA-Z][a-zA-Z0-9_-]*)", text))
    missing, gone = sorted(targets - named), sorted(named - targets)
    assert not missing and not gone, (
        f"CONTRIBUTING.md: make targets not named {missing}; named but not in the Makefile {gone}")


def test_readme_and_contributing_name_make_check_as_the_loop():
    for doc in (README, CONTRIBUTING):
        assert "make check" in doc.read_text(encoding="utf-8"), f"{doc.name} does not name `make check`"


def test_the_parsers_see_what_they_should():
    """The parsers themselves, on small made-up inputs (so that an empty parse cannot pass)."""
    table = ("text\n\n| module | the paper |\n|---|---|\n| `robot` | data |\n"
             "| `plotting`, `engine/` | none |\n\n| other | x |\n|---|---|\n| `no` | y |\n")
    assert readme_module_table(table) == {"robot", "plotting", "engine/"}
    rows = ("| module | x |\n|---|---|\n| `engine/` | eq. | `stages.py` and `block.py`, `f(x)` |\n"
            "| `robot` | data | `robot.py` |\n")
    assert readme_subpackage_rows(rows) == {"engine/": {"stages.py", "block.py"}}
    assert RULE.match("check: setup").group(1) == "check"
    assert RULE.match("VENV := .venv") is None


def test_long_modules_state_why_they_stay_whole():
    """A module of the library or the tools over 600 lines says at its top why it is not split."""
    long = []
    for path in sorted((ROOT / "src" / "prp3lib").rglob("*.py")) + sorted((ROOT / "tools").glob("*.py")):
        lines = path.read_text(encoding="utf-8").splitlines()
        if len(lines) > 600 and not lines[0].startswith("# Kept whole (over 600 lines): "):
            long.append(f"{path.relative_to(ROOT)} ({len(lines)} lines)")
    assert not long, "split these modules or state why they stay whole on line 1: " + ", ".join(long)
