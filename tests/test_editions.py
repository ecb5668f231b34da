"""tools/editions.py on a small synthetic chapter (independent of the book's chapters)."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import jupytext
import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output

ROOT = Path(__file__).resolve().parent.parent
from tools import editions  # noqa: E402

STATEMENT = "Compute the total mass. Give `answer` in kg and check it with `check(\"demo-total-mass\", answer)`."
SECRET = "SECRET_WORKED_SOLUTION"


def _code(src, *tags, outputs=()):
    cell = new_code_cell(src)
    if tags:
        cell.metadata["tags"] = list(tags)
    if outputs:
        cell.outputs = list(outputs)
        cell.execution_count = 3
    return cell


def synthetic_notebook():
    cells = [
        new_markdown_cell("# A chapter\n\nSome text. ![robot](images/robot.png), see [frames](02-frames.md#eq)."),
        _code("from prp3lib import Robot\nfrom prp3lib.exercises import check\nrobot = Robot()", "hide-cell",
              outputs=[new_output("stream", name="stdout", text="hello\n")]),
        new_markdown_cell(f":::{{exercise}}\n:label: ex-demo-1\n{STATEMENT}\n:::"),
        new_markdown_cell("```{solution-start} ex-demo-1\n:class: dropdown\n```"),
        _code(f"# {SECRET} 1\nanswer = robot.mass", "solution"),
        new_markdown_cell(f"The trick ({SECRET} 2) is to count seven bodies."),
        _code(f"print('{SECRET} 3', answer)"),                     # untagged, inside the gate
        new_markdown_cell("```{solution-end}\n```"),
        _code('check("demo-total-mass", answer)', "check",
              outputs=[new_output("execute_result", data={"text/plain": "Correct."}, execution_count=5)]),
        new_markdown_cell(":::{exercise}\n:label: ex-demo-2\nA second statement, kept.\n:::\n\n"
                          f"```{{solution-start}} ex-demo-2\n:class: dropdown\n```\n{SECRET} 4 in markdown\n"
                          "```{solution-end}\n```\nText after the gate, kept."),
        _code(f"# {SECRET} 5\nanswer = 2 * robot.mass", "solution"),   # a stray solution cell
        _code('check("demo-total-mass", answer)', "check"),
        new_markdown_cell(f"Inline solution:\n\n````{{solution}} ex-demo-2\n{SECRET} 6\n```python\nx = 1\n```\n````\n"
                          "After the inline solution, kept."),
        _code("mass = robot.mass\nassert mass > 0", "hide-input"),
        new_markdown_cell("## Summary\n\nThe end."),
    ]
    return new_notebook(cells=cells, metadata={
        "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
        "widgets": {"state": {}}})


@pytest.fixture
def book(tmp_path):
    book = tmp_path / "book"
    (book / "images").mkdir(parents=True)
    (book / "images" / "robot.png").write_bytes(b"\x89PNG\r\n\x1a\nfake")
    write_md(synthetic_notebook(), book / "01-demo.md")
    return book


def write_md(nb, path):
    """Write ``nb`` as a MyST Markdown chapter (outputs are not stored in the text)."""
    path.write_text(jupytext.writes(nb, fmt="md:myst"))


def _edition(book, tmp_path):
    out = tmp_path / "student"
    assert editions.main(["student", "--book", str(book), "--out", str(out)]) == 0
    return out, nbformat.read(out / "01-demo.ipynb", as_version=4)


def test_solutions_removed_statements_kept(book, tmp_path):
    out, nb = _edition(book, tmp_path)
    text = "\n".join(c.source for c in nb.cells)
    assert SECRET not in text
    assert "solution-start" not in text and "solution-end" not in text and "{solution}" not in text
    assert STATEMENT in text
    assert "A second statement, kept." in text
    assert "Text after the gate, kept." in text
    assert "After the inline solution, kept." in text
    assert not any("solution" in c.metadata.get("tags", []) for c in nb.cells)
    assert nb.cells[0].id == "prp3-setup" and nb.cells[0].metadata["tags"] == ["remove-cell"]
    assert nb.cells[1].source.startswith("# A chapter")
    assert nb.cells[-1].source == "## Summary\n\nThe end."
    assert "mass = robot.mass" in text                       # ordinary cells are kept
    assert nb.metadata["prp3_edition"] == "student"
    assert "widgets" not in nb.metadata
    nbformat.validate(nb)


def test_check_cells_become_answer_and_check_skipped_by_nbval(book, tmp_path):
    out, nb = _edition(book, tmp_path)
    sources = [c.source for c in nb.cells]
    checks = [i for i, s in enumerate(sources) if s == 'check("demo-total-mass", answer)']
    assert len(checks) == 2
    for i in checks:
        answer, check = nb.cells[i - 1], nb.cells[i]
        assert answer.cell_type == check.cell_type == "code"
        assert answer.source == "answer = ...  # your answer"
        assert "nbval-skip" in answer.metadata["tags"]
        assert "nbval-skip" in check.metadata["tags"] and "check" in check.metadata["tags"]
    # the first check follows the exercise statement directly (the gated solution is gone)
    assert STATEMENT in nb.cells[checks[0] - 2].source


def test_outputs_cleared_and_assets_copied(book, tmp_path):
    out, nb = _edition(book, tmp_path)
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
    assert (out / "images" / "robot.png").read_bytes() == (book / "images" / "robot.png").read_bytes()


def test_the_source_notebook_is_not_changed(book, tmp_path):
    before = (book / "01-demo.md").read_text()
    _edition(book, tmp_path)
    assert (book / "01-demo.md").read_text() == before
    assert sorted(p.name for p in book.iterdir()) == ["01-demo.md", "images"]


def test_unclosed_solution_is_an_error(tmp_path, capsys):
    nb = new_notebook(cells=[new_markdown_cell("```{solution-start} ex-x\n```"), _code("answer = 1", "solution")])
    book = tmp_path / "book"
    book.mkdir()
    write_md(nb, book / "02-broken.md")
    assert editions.main(["student", "--book", str(book), "--out", str(tmp_path / "out")]) == 1
    assert "has no {solution-end}" in capsys.readouterr().err
    with pytest.raises(editions.EditionError):
        editions.student_notebook(nb)


@pytest.mark.slow
def test_the_edition_runs_under_nbval(book, tmp_path):
    """The skipped answer/check cells are not run; everything else runs without the solutions."""
    out, _ = _edition(book, tmp_path)
    (tmp_path / "pytest.ini").write_text("[pytest]\n")
    env = dict(os.environ, MPLBACKEND="Agg")
    res = subprocess.run([sys.executable, "-m", "pytest", "-q", "-c", str(tmp_path / "pytest.ini"),
                          "-p", "no:cacheprovider", "--nbval-lax", "--nbval-current-env", str(out)],
                         capture_output=True, text=True, timeout=240, cwd=tmp_path, env=env)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-2000:]
    assert "skipped" in res.stdout          # the answer and check cells


def test_reader_edition_keeps_every_cell_and_links_notebooks(book, tmp_path):
    out = tmp_path / "reader"
    assert editions.main(["reader", "--book", str(book), "--out", str(out)]) == 0
    nb = nbformat.read(out / "01-demo.ipynb", as_version=4)
    source = jupytext.read(book / "01-demo.md")
    assert len(nb.cells) == len(source.cells) + 1          # the install cell first
    assert [c.metadata.get("tags", []) for c in nb.cells[1:]] == [c.metadata.get("tags", []) for c in source.cells]
    assert SECRET in "\n".join(c.source for c in nb.cells)
    assert "[frames](02-frames.ipynb#eq)" in nb.cells[1].source
    assert nb.metadata["prp3_edition"] == "reader"
    assert len({c.id for c in nb.cells}) == len(nb.cells)
    nbformat.validate(nb)


_MYST_LEFT = re.compile(r"^\s*(:{3,}|`{3,})\{[\w:-]+\}|\{[\w:-]+\}`|\{\{|\]\([\w-]+\.md[#)]", re.M)


@pytest.mark.parametrize("edition", ["reader", "student"])
@pytest.mark.slow
def test_book_notebooks_read_as_plain_markdown(edition, tmp_path):
    """Every chapter of the book (any book/NN-*.md): no MyST directive, role, substitution or .md link left."""
    chapters = editions.book_chapters(ROOT / "book")
    assert len(chapters) >= 11
    written, problems = editions.write_edition(chapters, ROOT / "book", tmp_path, edition)
    assert problems == [] and len(written) == len(chapters)
    for path in written:
        nb = nbformat.read(path, as_version=4)
        assert nb.cells[0].id == "prp3-setup" and "find_spec(\"prp3lib\")" in nb.cells[0].source
        for k, cell in enumerate(nb.cells):
            if cell.cell_type == "markdown":
                m = _MYST_LEFT.search(cell.source)
                assert not m, f"{path.name} cell {k}: {m.group(0)!r} in {cell.source[:200]!r}"
