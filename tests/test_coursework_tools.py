"""The coursework tools on a synthetic chapter: numbers of a seed, MyST -> Markdown, written answers,
the nbgrader source notebook and the answer key (fast; no Sphinx, no nbgrader run)."""
from __future__ import annotations

from pathlib import Path

import jupytext
import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

import prp3lib.exercises as ex_mod
from prp3lib.exercises import Exercise, Param

ROOT = Path(__file__).resolve().parent.parent


from tools import answers, bookconfig, course, editions, myst2md  # noqa: E402
BIB = "@article{staicu2012, author = {Staicu, Stefan and Chablat, Damien}, title = {T}, year = {2012}}\n"
MODEL = "MODEL_ANSWER: the two legs are symmetric."


@pytest.fixture
def demo(monkeypatch, tmp_path):
    ex_mod.exercises()                                   # load the book's exercises first
    monkeypatch.setitem(ex_mod._REGISTRY, "demo-1", Exercise(
        "demo-1", reference=lambda y: 2 * y, unit="m", params={"y": Param(0.010, 0.040, 0.025, 0.005)}))
    monkeypatch.setitem(ex_mod._REGISTRY, "demo-2", Exercise("demo-2", kind="written"))
    book = tmp_path / "book"
    book.mkdir()
    (book / "references.bib").write_text(BIB)

    def code(src, *tags):
        c = new_code_cell(src)
        if tags:
            c.metadata["tags"] = list(tags)
        return c
    nb = new_notebook(cells=[
        new_markdown_cell("# Demo\n\n:::{admonition} Learning objectives\n:class: tip\nLearn it.\n:::\n\n"
                          "As {cite:t}`staicu2012` show, see the [errata](errata.md) and [frames](02-frames.md)."),
        code("from prp3lib.exercises import check, values"),
        new_markdown_cell(":::{exercise}\n:label: ex-demo-1\nMove by $y$ = {{ demo_1__y }} m. Give twice it.\n:::"),
        new_markdown_cell("```{solution-start} ex-demo-1\n:class: dropdown\n```"),
        code("answer = 2 * values('demo-1')['y']", "solution"),
        new_markdown_cell("```{solution-end}\n```"),
        code('check("demo-1", answer)', "check"),
        new_markdown_cell(":::{exercise}\n:label: ex-demo-2\nExplain why.\n:::"),
        new_markdown_cell(f"```{{solution-start}} ex-demo-2\n:class: dropdown\n```\n{MODEL}\n```{{solution-end}}\n```"),
        new_markdown_cell("````{note}\nA note with code:\n```python\nx = 1\n```\n````"),
    ], metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}})
    (book / "01-demo.md").write_text(jupytext.writes(nb, fmt="md:myst"))
    return book


def test_student_notebook_for_a_seed_reads_as_markdown(demo, tmp_path):
    seed = 3
    y = ex_mod.values("demo-1", seed)["y"]
    assert ex_mod.values("demo-1", None)["y"] == 0.025 and y != 0.025      # the seed changes the number
    cfg = bookconfig.BookConfig(repository_url="https://github.com/o/r", site_url="https://o.github.io/r")
    written, problems = editions.write_edition([demo / "01-demo.md"], demo, tmp_path / "out", "student",
                                               seed=seed, config=cfg)
    assert problems == []
    nb = nbformat.read(written[0], as_version=4)
    text = "\n".join(c.source for c in nb.cells)
    assert f"$y$ = {y:.3f} m" in text and "{{" not in text
    assert ":::" not in text and "{cite" not in text and "{exercise}" not in text
    assert "Staicu and Chablat (2012) show" in text
    assert "[errata](https://o.github.io/r/book/errata.html)" in text and "[frames](02-frames.ipynb)" in text
    assert "> **Exercise demo-1**" in text and "> **Learning objectives**" in text
    assert "> ```python\n> x = 1\n> ```" in text                     # code inside an admonition survives
    assert MODEL not in text and "2 * values" not in text
    setup = nb.cells[0]
    assert setup.metadata["tags"] == ["remove-cell"] and f"set_seed({seed})" in setup.source
    # the student edition installs the student kit's wheel of the release (not the library from main)
    assert "https://github.com/o/r/releases/download/v" in setup.source and "git+" not in setup.source
    written_cells = [k for k, c in enumerate(nb.cells) if c.source == editions.WRITTEN_SOURCE]
    assert len(written_cells) == 1 and "Explain why." in nb.cells[written_cells[0] - 1].source


def test_unknown_citation_is_an_error(tmp_path):
    (tmp_path / "r.bib").write_text(BIB)
    assert myst2md.to_markdown("{cite}`staicu2012`", bibfile=tmp_path / "r.bib") == "(Staicu and Chablat 2012)"
    with pytest.raises(myst2md.MystError, match="nope"):
        myst2md.to_markdown("{cite:t}`nope`", bibfile=tmp_path / "r.bib")


def test_unset_site_url_makes_appendix_links_plain_text():
    assert myst2md.to_markdown("see the [errata](errata.md#eq-24).") == "see the errata."
    with pytest.raises(myst2md.MystError, match="substitution"):
        myst2md.to_markdown("{{ nope }}")


def test_course_notebook_has_nbgrader_cells(demo):
    nb = course.course_notebook(editions.read_chapter(demo / "01-demo.md"), "demo", seed=None,
                                substitutions=ex_mod.substitutions(None), bibfile=demo / "references.bib")
    graded = {c.metadata["nbgrader"]["grade_id"]: c for c in nb.cells if "nbgrader" in c.metadata}
    assert sorted(graded) == ["demo-1-answer", "demo-1-check", "demo-2-written"]
    answer, test, manual = graded["demo-1-answer"], graded["demo-1-check"], graded["demo-2-written"]
    assert answer.source.startswith("### BEGIN SOLUTION\n") and answer.source.endswith("\n### END SOLUTION")
    assert "answer = 2 * values" in answer.source and answer.metadata["nbgrader"]["solution"] is True
    assert test.metadata["nbgrader"] == {"grade": True, "grade_id": "demo-1-check", "locked": True, "points": 1,
                                         "schema_version": 3, "solution": False, "task": False}
    assert 'print(check("demo-1", answer))' in test.source          # the student's verdict, then the grader's line
    assert 'print("prp3-answer", json.dumps({"label": "demo-1", "answer": numpy.asarray(answer' in test.source
    assert "assert" not in test.source                               # the score is not decided in the kernel
    assert manual.cell_type == "markdown" and MODEL in manual.source
    assert manual.metadata["nbgrader"]["grade"] is True and manual.metadata["nbgrader"]["solution"] is True
    assert "{{" not in "\n".join(c.source for c in nb.cells)


def test_answer_key_follows_the_seed(demo, tmp_path):
    for seed in (None, 3, 11):
        target, rows = answers.write_key(tmp_path, seed)
        row = next(r for r in rows if r["label"] == "demo-1")
        y = ex_mod.values("demo-1", seed)["y"]
        assert row["params"] == {"y": f"{y:.3f}"} and float(row["answer"]) == pytest.approx(2 * y)
        assert f"<code>{row['answer']}</code>" in target.read_text()
    assert len(rows) == len(ex_mod.exercises())
