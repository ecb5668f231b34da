"""tools/execute.py, tools/nbval_capture.py: each chapter executed once by nbval, shown by the builds."""
from __future__ import annotations

import subprocess
import sys

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

from tools import execute

KERNELSPEC = {"name": "python3", "display_name": "Python 3", "language": "python"}
SKIP = {"tags": ["nbval-skip"]}


def _nb(*cells):
    return new_notebook(cells=list(cells), metadata={"kernelspec": dict(KERNELSPEC)})


def _install():
    cell = new_code_cell(execute.INSTALL_FIRST_LINE + ": install prp3lib if it is missing.\nimport sys")
    cell["id"] = execute.INSTALL_ID
    return cell


# ----------------------------------------------------------------- what nbval's skipping proved
def test_a_cell_reading_a_name_only_the_skipped_cells_bind_is_named():
    nb = _nb(new_code_cell("%matplotlib inline\nx = 1"),
             new_code_cell("answer = ...  # your answer", metadata=SKIP),
             new_code_cell('check("demo", answer)', metadata=SKIP),
             new_markdown_cell("text"),
             new_code_cell("y = answer + x"))
    assert execute.skip_only_names(nb, "ch") == [
        "ch, cell 4: reads answer, which only the nbval-skip cells before it bind"]


@pytest.mark.parametrize("later", ["answer = 2\ny = answer", "def f(answer):\n    return answer",
                                   "import answer\nanswer.x", "z = x"])
def test_a_name_the_cell_or_a_kept_cell_binds_is_no_problem(later):
    nb = _nb(new_code_cell("answer = ...", metadata=SKIP), new_code_cell("x = 1"), new_code_cell(later))
    assert execute.skip_only_names(nb) == []


def test_a_name_bound_by_a_kept_cell_before_is_no_problem():
    nb = _nb(new_code_cell("answer = 3"), new_code_cell("answer = ...", metadata=SKIP),
             new_code_cell("print(answer)"))
    assert execute.skip_only_names(nb) == []


# ----------------------------------------------------------------- the key of an execution
def test_the_key_follows_the_code_the_library_and_the_seed(monkeypatch):
    monkeypatch.delenv("PRP3_SEED", raising=False)
    nb = _nb(new_markdown_cell("a"), new_code_cell("x = 1", metadata={"tags": ["hide-input"]}))
    key = execute.notebook_key(nb, "lib")
    other = _nb(new_markdown_cell("another text"), new_code_cell("x = 1", metadata={"tags": ["hide-input"]}))
    assert execute.notebook_key(other, "lib") == key                      # markdown is not executed
    assert execute.notebook_key(_nb(new_code_cell("x = 2", metadata={"tags": ["hide-input"]})), "lib") != key
    assert execute.notebook_key(_nb(new_code_cell("x = 1")), "lib") != key    # tags: nbval-skip, raises
    assert execute.notebook_key(nb, "lib2") != key
    monkeypatch.setenv("PRP3_SEED", "7")
    assert execute.notebook_key(nb, "lib") != key


def test_the_library_digest_reads_every_file(tmp_path):
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "a.py").write_text("A = 1\n")
    (tmp_path / "req.txt").write_text("numpy==1\n")
    first = execute.library_digest([tmp_path / "pkg", tmp_path / "req.txt"])
    (tmp_path / "pkg" / "a.py").write_text("A = 2\n")
    second = execute.library_digest([tmp_path / "pkg", tmp_path / "req.txt"])
    (tmp_path / "req.txt").write_text("numpy==2\n")
    third = execute.library_digest([tmp_path / "pkg", tmp_path / "req.txt"])
    assert len({first, second, third}) == 3


# ----------------------------------------------------------------- outputs into the site's notebook
def _executed(*sources):
    cells = [_install()] + [new_code_cell(s) for s in sources]
    for k, cell in enumerate(cells):
        cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text=f"out {k}\n")]
        cell.execution_count = k + 1
    return _nb(*cells)


def test_outputs_go_to_the_same_code_cells_without_the_install_cell():
    site = _nb(new_markdown_cell("# T"), new_code_cell("a = 1", metadata={"tags": ["hide-input"]}),
               new_markdown_cell("x"), new_code_cell("print(a)"))
    merged = execute.merge_outputs(site, _executed("a = 1", "print(a)"))
    code = [c for c in merged.cells if c.cell_type == "code"]
    assert [c.outputs[0]["text"] for c in code] == ["out 1\n", "out 2\n"]
    assert [c.execution_count for c in code] == [2, 3]
    assert code[0].metadata == {"tags": ["hide-input"]}          # the site's tags, not the edition's
    assert [c.cell_type for c in merged.cells] == ["markdown", "code", "markdown", "code"]
    assert not [c for c in site.cells if c.get("outputs")]       # the site's notebook is not changed


def test_the_sites_own_install_cell_gets_no_output():
    site = _nb(_install(), new_code_cell("a = 1"))
    merged = execute.merge_outputs(site, _executed("a = 1"))
    assert merged.cells[0].outputs == [] and merged.cells[1].outputs[0]["text"] == "out 1\n"


@pytest.mark.parametrize("sources, message", [(("a = 2", "print(a)"), "code cell 1 differs"),
                                              (("a = 1",), "2 code cells, its executed notebook 1")])
def test_a_chapter_that_differs_from_its_execution_is_refused(sources, message):
    site = _nb(new_code_cell("a = 1"), new_code_cell("print(a)"))
    with pytest.raises(execute.ExecutionError, match=message):
        execute.merge_outputs(site, _executed(*sources), "ch")


CHAPTER = """---
jupytext:
  text_representation:
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---

# A chapter

```{code-cell} ipython3
:tags: [hide-input]

a = 1
```

Text.

```{code-cell} ipython3
print(a)
```
"""


def test_prefill_gives_myst_nb_a_hit_for_each_chapter(tmp_path):
    """The cache is looked up as myst-nb looks it up (its reader, jupyter-cache's match)."""
    from jupyter_cache import get_cache
    from myst_nb.core.config import NbParserConfig
    from myst_nb.core.read import create_nb_reader
    from myst_parser.config.main import MdParserConfig

    book, executed = tmp_path / "book", tmp_path / "executed"
    book.mkdir(), executed.mkdir()
    (book / "01-a.md").write_text(CHAPTER)
    (book / "02-b.md").write_text(CHAPTER.replace("print(a)", "print(a + 1)"))
    nbformat.write(_executed("a = 1", "print(a)"), executed / "01-a.ipynb")
    nbformat.write(_executed("a = 1", "print(a)"), executed / "02-b.ipynb")      # not b's code
    problems = execute.prefill(tmp_path / "cache", sorted(book.glob("*.md")), executed, ["colon_fence"])
    assert len(problems) == 1 and "02-b.md: code cell 2 differs" in problems[0]
    reader = create_nb_reader(str(book / "01-a.md"), MdParserConfig(), NbParserConfig(), CHAPTER)
    _, nb = get_cache(str(tmp_path / "cache")).merge_match_into_notebook(reader.read(CHAPTER))
    assert [c.outputs[0]["text"] for c in nb.cells if c.cell_type == "code"] == ["out 1\n", "out 2\n"]
    with pytest.raises(KeyError):
        text = (book / "02-b.md").read_text()
        get_cache(str(tmp_path / "cache")).match_cache_notebook(
            create_nb_reader(str(book / "02-b.md"), MdParserConfig(), NbParserConfig(), text).read(text))
    assert execute.prefill(tmp_path / "cache", [book / "03-c.md"], executed)[0].startswith(
        f"{book / '03-c.md'}: no executed notebook")


# ----------------------------------------------------------------- the execution itself: nbval
def _nbval(notebooks, out, *extra):
    """nbval's run with the plugin, in a fresh pytest (as the Makefile runs it); (exit code, output)."""
    cmd = [sys.executable, "-m", "pytest", "-c", str(execute.ROOT / "pytest.ini"), "-p", "tools.nbval_capture",
           "-p", "no:cacheprovider", "-q", "--nbval-lax", "--nbval-current-env", "--executed-out", str(out),
           *extra, str(notebooks)]
    run = subprocess.run(cmd, cwd=execute.ROOT, capture_output=True, text=True, timeout=600)
    return run.returncode, run.stdout + run.stderr


@pytest.mark.slow
def test_nbval_executes_once_reuses_and_a_failing_cell_writes_nothing(tmp_path):
    notebooks, out = tmp_path / "nb", tmp_path / "out"
    notebooks.mkdir()
    nbformat.write(_nb(new_code_cell("x = 6 * 7\nprint(x)"), new_code_cell("x + 1"),
                       new_code_cell("import matplotlib.pyplot as plt\nplt.plot([1, 2]);"),
                       new_code_cell("answer = ...", metadata=SKIP),
                       new_code_cell("raise KeyError('expected')", metadata={"tags": ["raises-exception"]})),
                   notebooks / "01-ok.ipynb")
    nbformat.write(_nb(new_code_cell("y = 1"), new_code_cell("raise ValueError('leg 2 out of stroke')")),
                   notebooks / "02-bad.ipynb")
    code, log = _nbval(notebooks, out)
    assert code == 1 and "02-bad.ipynb::Cell 1" in log and "leg 2 out of stroke" in log
    assert not (out / "02-bad.ipynb").exists()
    ok = nbformat.read(out / "01-ok.ipynb", as_version=4)
    nbformat.validate(ok)
    cells = ok.cells
    assert cells[0].outputs[0]["output_type"] == "stream" and cells[0].outputs[0]["text"] == "42\n"
    assert cells[1].outputs[0]["output_type"] == "execute_result"
    assert cells[1].outputs[0]["data"]["text/plain"] == "43" and cells[1].outputs[0]["execution_count"] == 2
    # the figure is display_data (PNG), and the trailing ";" shows no result, as in Jupyter
    assert [o["output_type"] for o in cells[2].outputs] == ["display_data"]
    assert "image/png" in cells[2].outputs[0]["data"] and "metadata" in cells[2].outputs[0]
    assert cells[3].outputs == [] and cells[3].execution_count is None               # nbval-skip: not run
    assert cells[4].outputs[0]["output_type"] == "error" and cells[4].outputs[0]["ename"] == "KeyError"
    assert [c.execution_count for c in cells] == [1, 2, 3, None, 4]
    assert ok.metadata[execute.META]["key"] == execute.notebook_key(
        nbformat.read(notebooks / "01-ok.ipynb", as_version=4), execute.library_digest())
    (notebooks / "02-bad.ipynb").unlink()
    stamp = (out / "01-ok.ipynb").stat().st_mtime_ns
    code, log = _nbval(notebooks, out, "-n", "2", "--dist", "loadfile")     # as the Makefile runs it
    assert code == 0, log                       # nothing to run (every notebook deselected) is a success
    assert (out / "01-ok.ipynb").stat().st_mtime_ns == stamp                  # reused, not executed again
    nbformat.write(_nb(new_code_cell("print(6 * 8)"), new_code_cell("answer = 5\nprint(answer)", metadata=SKIP)),
                   notebooks / "01-ok.ipynb")
    code, log = _nbval(notebooks, out, "--nbval-run-skipped")
    assert code == 0, log
    again = nbformat.read(out / "01-ok.ipynb", as_version=4)
    assert [c.outputs[0]["text"] for c in again.cells] == ["48\n", "5\n"]             # the skipped cell ran


def test_stale_notebooks_are_removed_and_changed_ones_pending(tmp_path):
    notebooks, out = tmp_path / "nb", tmp_path / "out"
    notebooks.mkdir(), out.mkdir()
    nb = _nb(new_code_cell("x = 1"))
    nbformat.write(nb, notebooks / "01-a.ipynb")
    nbformat.write(nb, notebooks / "02-b.ipynb")
    done = _nb(new_code_cell("x = 1"))
    done.metadata[execute.META] = {"key": execute.notebook_key(nb, execute.library_digest())}
    nbformat.write(done, out / "01-a.ipynb")
    nbformat.write(done, out / "03-gone.ipynb")
    assert execute.remove_stale(notebooks, out) == ["03-gone.ipynb"]
    assert sorted(p.name for p in out.iterdir()) == ["01-a.ipynb"]
    assert execute.pending(notebooks, out) == ["02-b.ipynb"]


def test_an_empty_folder_is_refused(tmp_path, capsys):
    assert execute.main(["reader", "--notebooks", str(tmp_path), "--out", str(tmp_path / "out")]) == 1
    assert "no notebooks in" in capsys.readouterr().err
