"""Each of the paper's equations (1)-(25) is referred to in the book and in a docstring of prp3lib."""

import ast
import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# "eq. (10)", "eq. (8)-(10)", "eq. (23)-(25)", "(eq. 7)", "eq. 17", "eq. (5), (6)", "eqs. (19)-(22)"
REF = re.compile(r"\beqs?\.\s*((?:\(?\d+\)?(?:\s*(?:-|–|,|and|to)\s*\(?\d+\)?)*))", re.I)


def numbers(text):
    found = set()
    for m in REF.finditer(text):
        parts = re.split(r"\s*(,|and)\s*", m.group(1))
        for part in parts:
            nums = [int(x) for x in re.findall(r"\d+", part)]
            if len(nums) == 2 and re.search(r"-|–|to", part):
                found.update(range(nums[0], nums[1] + 1))
            else:
                found.update(nums)
    return found


def book_text():
    out = []
    for path in sorted((ROOT / "book").glob("*")):
        if path.suffix == ".md":
            out.append(path.read_text())
        elif path.suffix == ".ipynb":
            nb = json.loads(path.read_text())
            out.extend("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    return "\n".join(out)


def docstrings():
    out = []
    for path in sorted((ROOT / "src" / "prp3lib").rglob("*.py")):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, (ast.Module, ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef)):
                doc = ast.get_docstring(node)
                if doc:
                    out.append(doc)
    return "\n".join(out)


def test_reference_parser():
    assert numbers("see eq. (8)-(10) and eq. (23)") == {8, 9, 10, 23}
    assert numbers("(eq. 7), eqs. (19)-(22)") == {7, 19, 20, 21, 22}
    assert numbers("equation 5") == set()


@pytest.mark.parametrize("where, text", [("book", book_text), ("docstrings", docstrings)])
def test_every_equation_is_cited(where, text):
    missing = sorted(set(range(1, 26)) - numbers(text()))
    assert not missing, f"equations never referred to in the {where}: {missing}"
