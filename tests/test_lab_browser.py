"""Every live widget of the book in a real browser: JupyterLab, headless Chromium, sliders moved by the keyboard.

Run with::

    pytest -m browser tests/test_lab_browser.py      # or: make browser-lab

The chapters with a live widget are found by scanning ``book/*.md`` (see
:func:`live_widget_cells`): a code cell tagged ``remove-output`` and
``nbval-ignore-output`` (the book's mark of a live widget cell) or calling
``interact``, ``interactive``, ``*_interact`` or ``explorer``. A new chapter
with sliders is covered without touching this file. For each chapter:

1. JupyterLab serves a temporary copy of it on 127.0.0.1 (a free port, a
   random token; news, update checks and the PyPI extension manager off;
   temporary settings and workspaces) with the same flags as ``make explore``;
2. headless Chromium (Debian's ``/usr/bin/chromium`` or ``$CHROMIUM``, driven
   by Playwright; every request that does not go to 127.0.0.1 is aborted and
   recorded) opens the ``.md``, which must open as a notebook (jupytext, the
   default viewer set by ``tools/jupyterlab/overrides.json``, which
   ``make venv`` copies into the environment), not in a text editor;
3. all cells run (``notebook:run-all-cells``); no cell may fail. Every chapter is
   opened (a browser context and a JupyterLab workspace of its own) and started
   before the first chapter is checked, so that their kernels run side by side
   on one server; each chapter's checks then wait for its own run to end;
4. in each live widget cell, each group of sliders (the sliders of one box)
   is moved with the keyboard (its first slider, ten steps); the figure (the
   widget's image) must change (pixels compared), the output area must still
   hold one image, drawn at the size it is shown (``naturalWidth`` equal to
   ``clientWidth``), and the kernel's ``plt.get_fignums()`` must not grow;
5. the notebook is saved (``docmanager:save``): the ``.md`` on disk must be
   written again and equal, byte for byte, the chapter it was copied from
   (outputs are not saved into it).

Every wait is for the state the next step needs (the kernel idle, every cell
run, the widget's figure drawn, the figure settled after a slider move, the
image scrolled into view, the save done), each with a generous ceiling
(``WAIT_S``, 180 s) inside a per-chapter budget, so that a loaded machine makes
the test slower, not red; there is no fixed sleep.

The screenshots and a summary (``lab-browser-summary.json``: chapters, slider
groups, pixels changed) are kept in ``_build/screenshots/``. Outside CI a
missing Chromium or Playwright skips the test; with ``CI=true`` it fails. The
server (and its kernels) is stopped at the end.
"""
from __future__ import annotations

import io
import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path
from urllib.parse import urlsplit

import pytest

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
SHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
IN_CI = os.environ.get("CI", "").lower() == "true"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
LOCAL_HOST = "127.0.0.1"
JUPYTER = Path(sys.executable).with_name("jupyter")
SERVER_START_S = 180  # JupyterLab must answer within this
WAIT_S = 180          # the ceiling of any one wait of the browser part
BUDGET_S = 900        # per chapter: every wait of the browser part comes out of this budget
QUIET_S = 0.8         # a figure unchanged this long, the kernel idle, has settled after a move
LIVE_TAGS = {"remove-output", "nbval-ignore-output"}
LIVE_CALL = re.compile(r"\b(interact|interactive|\w+_interact|explorer)\s*\(")
STEPS = 10            # key presses per slider group
#: External requests a chapter's own outputs make, blocked like any other and reported in the
#: summary, but not failures of the widgets: url -> why.
KNOWN_EXTERNAL = {
    "https://maxcdn.bootstrapcdn.com/font-awesome/4.4.0/css/font-awesome.min.css":
        "matplotlib's Animation.to_jshtml output links the stylesheet of its buttons' icons "
        "(chapter 9's animation); book/_ext/prp3_offline.py removes the link from the HTML book",
}


def live_widget_cells(path):
    """Indices (in the notebook jupytext makes of ``path``) of the live widget cells."""
    import jupytext

    nb = jupytext.read(path)
    return [i for i, cell in enumerate(nb.cells) if cell.cell_type == "code"
            and (LIVE_TAGS <= set(cell.metadata.get("tags", [])) or LIVE_CALL.search(cell.source))]


def live_widget_chapters():
    """``{chapter file name: [live cell indices]}`` for every ``book/*.md`` with a live widget."""
    found = {}
    for path in sorted(BOOK.glob("*.md")):
        text = path.read_text(encoding="utf-8")
        if "{code-cell}" in text or "```{code-cell" in text:
            cells = live_widget_cells(path)
            if cells:
                found[path.name] = cells
    return found


CHAPTERS = live_widget_chapters()


def test_the_live_widget_chapters_are_found():
    """Not a browser test: the discovery finds the book's live widgets (chapters 9 and 11 at least)."""
    assert {"09-simulations.md", "11-explorer.md"} <= set(CHAPTERS), CHAPTERS
    import jupytext
    for name, cells in CHAPTERS.items():
        nb = jupytext.read(BOOK / name)
        for i in cells:
            assert LIVE_TAGS <= set(nb.cells[i].metadata.get("tags", [])), \
                f"{name}: the live widget cell {i} must be tagged remove-output and nbval-ignore-output"


@pytest.mark.parametrize("path", sorted(BOOK.glob("[0-9][0-9]-*.md")), ids=lambda p: p.name)
def test_saving_after_a_run_writes_the_chapter_back_unchanged(path):
    """Not a browser test: what JupyterLab saves after running a chapter, without the browser.

    Once a kernel has run, the notebook carries ``language_info`` (from the
    kernel), and jupytext then writes every ``{code-cell}`` as
    ``{code-cell} ipython3``: a chapter must be written that way already, or
    saving it in JupyterLab rewrites it (the browser test checks the real save).
    """
    import jupytext

    text = path.read_text(encoding="utf-8")
    nb = jupytext.reads(text, fmt="md:myst")
    nb.metadata["language_info"] = {"name": "python", "pygments_lexer": "ipython3",
                                    "codemirror_mode": {"name": "ipython", "version": 3},
                                    "file_extension": ".py", "mimetype": "text/x-python",
                                    "nbconvert_exporter": "python", "version": "3.11.7"}
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.execution_count = 1
            cell.outputs = [{"output_type": "stream", "name": "stdout", "text": "an output\n"}]
    assert jupytext.writes(nb, fmt="md:myst") == text, (
        f"{path.name}: saving it after a run rewrites it (write each code cell as ```{{code-cell}} ipython3)")


def _unavailable(message):
    """Skip outside CI; fail in CI, where Chromium and Playwright must be there."""
    if IN_CI:
        pytest.fail(f"{message} (CI=true: this is a failure, not a skip)", pytrace=False)
    pytest.skip(message)


def _free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((LOCAL_HOST, 0))
        return s.getsockname()[1]


def lab_command(root_dir, port, token, tmp):
    """The JupyterLab command line shared with ``make explore`` (see the Makefile)."""
    cmd = [str(JUPYTER), "lab", "--no-browser",
           f"--ServerApp.ip={LOCAL_HOST}", f"--ServerApp.port={port}", "--ServerApp.port_retries=0",
           f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root_dir}",
           "--LabApp.news_url=None",
           "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
           "--LabApp.extension_manager=readonly",
           f"--LabApp.user_settings_dir={tmp / 'settings'}",
           f"--LabApp.workspaces_dir={tmp / 'workspaces'}",
           "--LabApp.expose_app_in_browser=True"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--allow-root")
    return cmd


#: JupyterLab settings that keep it quiet and offline (no news, no update check), and
#: every cell in the page (no windowing), so that the test finds the widget cells.
QUIET_SETTINGS = {"@jupyterlab/apputils-extension/notification.jupyterlab-settings":
                  '{"fetchNews": "false", "checkForUpdates": false}\n',
                  "@jupyterlab/notebook-extension/tracker.jupyterlab-settings":
                  '{"windowingMode": "none"}\n'}


def write_quiet_settings(settings_dir):
    for rel, text in QUIET_SETTINGS.items():
        path = Path(settings_dir) / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """JupyterLab serving temporary copies of the chapters; yields (base URL, token, root)."""
    if not JUPYTER.exists():
        _unavailable(f"needs jupyter next to {sys.executable}: run `make setup`")
    tmp = tmp_path_factory.mktemp("lab")
    root = tmp / "root"
    root.mkdir()
    for name in CHAPTERS:
        shutil.copy(BOOK / name, root / name)
        old = time.time() - 3600                   # so that a save shows as a newer mtime
        os.utime(root / name, (old, old))
    write_quiet_settings(tmp / "settings")
    port, token = _free_port(), secrets.token_hex(16)
    env = dict(os.environ, JUPYTER_RUNTIME_DIR=str(tmp / "runtime"), IPYTHONDIR=str(tmp / "ipython"),
               MPLBACKEND="Agg", PYDEVD_DISABLE_FILE_VALIDATION="1")
    log = open(tmp / "lab.log", "wb")
    proc = subprocess.Popen(lab_command(root, port, token, tmp), cwd=root, env=env,
                            stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    base = f"http://{LOCAL_HOST}:{port}"

    def stop():
        if proc.poll() is None:
            try:
                os.killpg(proc.pid, signal.SIGTERM)     # the server and its kernels (own session)
            except ProcessLookupError:
                pass
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(timeout=10)
        log.close()

    try:
        deadline = time.monotonic() + SERVER_START_S
        while True:
            if proc.poll() is not None:
                raise RuntimeError(f"JupyterLab exited with {proc.returncode}:\n"
                                   + (tmp / "lab.log").read_text(errors="replace")[-3000:])
            try:
                with urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2) as r:
                    if r.status == 200:
                        break
            except OSError:
                pass
            if time.monotonic() > deadline:
                raise RuntimeError(f"JupyterLab did not answer within {SERVER_START_S} s:\n"
                                   + (tmp / "lab.log").read_text(errors="replace")[-3000:])
            time.sleep(0.3)
        yield base, token, root
    finally:
        stop()


@pytest.fixture(scope="module")
def browser():
    if not (os.path.isfile(CHROMIUM) and os.access(CHROMIUM, os.X_OK)):
        _unavailable(f"Chromium not found at {CHROMIUM} (apt-get install chromium, or set $CHROMIUM)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as exc:  # pragma: no cover - depends on the venv
        _unavailable(f"needs playwright for Python (requirements.txt, `make setup`): {exc}")
    pw = sync_playwright().start()
    try:
        b = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
    except Exception as exc:
        pw.stop()
        _unavailable(f"needs Chromium at {CHROMIUM} (apt-get install chromium, or set $CHROMIUM): {exc}")
    try:
        yield b
    finally:
        b.close()
        pw.stop()


@pytest.fixture(scope="module")
def summary():
    """What the browser saw, per chapter; written to _build/screenshots at the end."""
    data = {}
    yield data
    if data:
        SHOTS.mkdir(parents=True, exist_ok=True)
        (SHOTS / "lab-browser-summary.json").write_text(json.dumps(data, indent=2) + "\n")


class _Opened:
    """One chapter opened in JupyterLab in a browser context of its own, with its logs."""

    def __init__(self, browser, base, token, chapter):
        self.chapter = chapter
        self.external, self.js_errors = [], []
        self.opened = None
        self.error = None
        self.context = browser.new_context(viewport={"width": 1500, "height": 1100},
                                           service_workers="block")
        self.context.set_default_timeout(1000 * WAIT_S)
        self.context.route("**/*", self._route)
        self.page = self.context.new_page()
        self.page.on("pageerror", lambda exc: self.js_errors.append(str(exc)))
        # a workspace of its own: the chapters are open at the same time, in windows of their own
        self.url = (f"{base}/lab/workspaces/{chapter.removesuffix('.md')}/tree/{chapter}"
                    f"?token={token}&reset")

    def _route(self, r):
        url = r.request.url
        if url.startswith(("data:", "blob:")) or urlsplit(url).hostname == LOCAL_HOST:
            r.continue_()
        else:
            self.external.append(f"{r.request.resource_type}: {url}")
            r.abort()


@pytest.fixture(scope="module")
def opened(browser, lab):
    """Every chapter opened and all its cells started (``notebook:run-all-cells``) before the
    first test, so that the kernels run side by side; ``{chapter: _Opened}``.

    Each chapter's steps wait for the state the next needs (the page, its kernel idle); a
    failure is kept in ``.error`` for the chapter's test to report.
    """
    base, token, _ = lab
    chapters = {c: _Opened(browser, base, token, c) for c in CHAPTERS}
    for o in chapters.values():
        try:
            o.page.goto(o.url, wait_until="domcontentloaded", timeout=1000 * WAIT_S)
        except Exception as exc:  # playwright TimeoutError
            o.error = exc
    for o in chapters.values():
        if o.error is not None:
            continue
        try:
            o.page.wait_for_function(_JS_KERNEL_IDLE, timeout=1000 * WAIT_S, polling=250)
            o.opened = o.page.evaluate(_JS_NOTEBOOK)
            if o.opened and o.opened["notebook"] and not o.opened["editor"]:
                # started, not awaited (the command's promise ends with the run): the chapters run
                # side by side, and each test waits for its own run to end
                o.page.evaluate("() => { window.jupyterapp.commands.execute('notebook:run-all-cells'); }")
        except Exception as exc:  # playwright TimeoutError / JS error
            o.error = exc
    try:
        yield chapters
    finally:
        for o in chapters.values():
            o.context.close()


# ----------------------------------------------------------------- helpers
_JS_NOTEBOOK = """() => {
  const app = window.jupyterapp;
  const w = app && app.shell && app.shell.currentWidget;
  if (!w || !w.context) return null;
  return {path: w.context.path, notebook: w.node.classList.contains('jp-NotebookPanel'),
          cells: w.content && w.content.widgets ? w.content.widgets.length : -1,
          editor: !!w.node.querySelector('.jp-FileEditor')};
}"""

_JS_KERNEL_IDLE = """() => {
  const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
  const k = w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel;
  return !!k && k.status === 'idle' && !!w.content && w.content.widgets.length > 0;
}"""

_JS_ALL_RUN = """() => {
  const w = window.jupyterapp.shell.currentWidget;
  const k = w.sessionContext.session && w.sessionContext.session.kernel;
  if (!k || k.status !== 'idle') return false;
  return w.content.widgets.every(c => c.model.type !== 'code' || c.model.executionCount !== null
                                      || c.model.sharedModel.getSource().trim() === '');
}"""

_JS_CELL_ERRORS = """() => Array.from(document.querySelectorAll(
    '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"], .jp-RenderedText[data-mime-type="application/vnd.jupyter.error"]'))
  .map(e => e.textContent.slice(-1500)).filter(t => /Error|Traceback/.test(t))"""

_JS_KERNEL_RUN = """async (code) => {
  const w = window.jupyterapp.shell.currentWidget;
  const future = w.sessionContext.session.kernel.requestExecute({code, silent: false, store_history: false});
  let out = '';
  future.onIOPub = (msg) => { if (msg.header.msg_type === 'stream') out += msg.content.text; };
  await future.done;
  return out;
}"""

#: The slider groups of a cell: the first slider of each box that holds sliders.
_JS_GROUPS = """(cell) => {
  const node = window.jupyterapp.shell.currentWidget.content.widgets[cell].node;
  const groups = new Map();
  for (const s of node.querySelectorAll('.jp-OutputArea-output .widget-slider')) {
    const box = s.parentElement;
    if (!groups.has(box)) groups.set(box, s);
  }
  return Array.from(groups.values()).map(s => {
    const all = Array.from(node.querySelectorAll('.jp-OutputArea-output .widget-slider'));
    const label = s.querySelector('.widget-label');
    const value = s.querySelector('.widget-readout');
    return {index: all.indexOf(s), label: label ? label.textContent : '',
            value: value ? value.textContent : ''};
  });
}"""

_JS_IMAGES = """(cell) => {
  const node = window.jupyterapp.shell.currentWidget.content.widgets[cell].node;
  return Array.from(node.querySelectorAll('.jp-OutputArea-output img')).map(i => ({
    src: i.getAttribute('src'), complete: i.complete, natural: i.naturalWidth, client: i.clientWidth}));
}"""

#: True once the cell's image has kept its src for ``quiet`` ms with the kernel idle (state kept
#: on the cell's node between polls).
_JS_SETTLED = """([cell, quiet]) => {
  const w = window.jupyterapp.shell.currentWidget;
  const n = w.content.widgets[cell].node;
  const i = n.querySelector('.jp-OutputArea-output img');
  const k = w.sessionContext.session && w.sessionContext.session.kernel;
  const src = i ? i.getAttribute('src') : null;
  const now = performance.now();
  if (n.__prp3Src !== src || !k || k.status !== 'idle' || !(i && i.complete)) {
    n.__prp3Src = src; n.__prp3Since = now; return false;
  }
  return now - n.__prp3Since >= quiet;
}"""

#: Save the notebook; window.__prp3Saved becomes true, or the error, once the save is done.
_JS_SAVE = """() => {
  window.__prp3Saved = undefined;
  window.jupyterapp.commands.execute('docmanager:save').then(
    () => { window.__prp3Saved = true; }, (e) => { window.__prp3Saved = String(e); });
}"""

_FIGNUMS = "import matplotlib.pyplot as _plt; print(len(_plt.get_fignums())); del _plt"


def _pixels(png):
    from PIL import Image
    img = Image.open(io.BytesIO(png)).convert("RGB")
    return img.size, img.tobytes()


def _changed_pixels(a, b):
    (sa, pa), (sb, pb) = _pixels(a), _pixels(b)
    if sa != sb:
        return sa[0] * sa[1]
    return sum(1 for i in range(0, len(pa), 3) if pa[i:i + 3] != pb[i:i + 3])


@pytest.mark.browser
@pytest.mark.parametrize("chapter", list(CHAPTERS))
def test_live_widgets_follow_their_sliders_in_jupyterlab(lab, opened, summary, chapter):
    from playwright.sync_api import TimeoutError as PWTimeout
    from playwright.sync_api import expect

    deadline = time.monotonic() + BUDGET_S
    stem = chapter.removesuffix(".md")

    def left(ms=1000 * WAIT_S):
        """A timeout (ms): ``ms`` or what is left of the budget, whichever is smaller."""
        rest = 1000.0 * (deadline - time.monotonic())
        if rest <= 0:
            raise AssertionError(f"{chapter}: the browser test ran over its budget of {BUDGET_S} s")
        return max(1.0, min(float(ms), rest))

    _, _, root = lab
    source = (BOOK / chapter).read_bytes()
    this = opened[chapter]
    page, external, js_errors = this.page, this.external, this.js_errors
    SHOTS.mkdir(parents=True, exist_ok=True)
    report = summary.setdefault(chapter, {"cells": CHAPTERS[chapter], "groups": []})

    def fail(what):
        shot = SHOTS / f"{stem}-failure.png"
        page.screenshot(path=str(shot), full_page=True)
        raise AssertionError(f"{chapter}: {what}; cell errors: {page.evaluate(_JS_CELL_ERRORS)}; "
                             f"JS errors: {js_errors}; see {shot}")

    def settled(cell, src):
        """Wait until the cell's image differs from ``src``, then until it has settled: the
        kernel idle and the image unchanged for ``QUIET_S`` (the key presses' updates all drawn)."""
        page.wait_for_function(
            "([cell, old]) => { const n = window.jupyterapp.shell.currentWidget.content.widgets[cell].node;"
            " const i = n.querySelector('.jp-OutputArea-output img');"
            " return i && i.getAttribute('src') !== old && i.complete && i.naturalWidth > 0; }",
            arg=[cell, src], timeout=left())
        page.wait_for_function(_JS_SETTLED, arg=[cell, 1000 * QUIET_S], timeout=left(), polling=100)

    try:
        if this.error is not None:
            fail(f"did not open with its kernel idle: {str(this.error).splitlines()[0]}")
        shown = this.opened
        import jupytext
        n_cells = len(jupytext.read(BOOK / chapter).cells)
        assert shown and shown["notebook"] and not shown["editor"], (
            f"{chapter} did not open as a notebook: {shown} (is .venv/share/jupyter/lab/settings/"
            "overrides.json there? `make venv` copies it from tools/jupyterlab/)")
        assert shown["path"] == chapter and shown["cells"] == n_cells, (shown, n_cells)

        # the opened fixture started every cell (notebook:run-all-cells)
        try:
            page.wait_for_function(_JS_ALL_RUN, timeout=left(), polling=500)
        except PWTimeout:
            fail("not every cell ran")
        cell_errors = page.evaluate(_JS_CELL_ERRORS)
        assert not cell_errors, f"{chapter}: cells failed: {cell_errors}"

        for cell in CHAPTERS[chapter]:
            try:
                page.wait_for_function(
                    "(cell) => { const n = window.jupyterapp.shell.currentWidget.content.widgets[cell].node;"
                    " const i = n.querySelector('.jp-OutputArea-output img');"
                    " return i && i.complete && i.naturalWidth > 0 &&"
                    " n.querySelectorAll('.jp-OutputArea-output .widget-slider').length > 0; }",
                    arg=cell, timeout=left())
            except PWTimeout:
                fail(f"cell {cell}: no widget with sliders and a figure appeared")
            groups = page.evaluate(_JS_GROUPS, cell)
            assert groups, f"{chapter}: cell {cell} has no slider"
            figures_before = int(page.evaluate(_JS_KERNEL_RUN, _FIGNUMS))
            cell_loc = page.locator(".jp-Notebook .jp-Cell").nth(cell)
            img = cell_loc.locator(".jp-OutputArea-output img").first
            for g in groups:
                images = page.evaluate(_JS_IMAGES, cell)
                assert len(images) == 1, f"{chapter}: cell {cell} shows {len(images)} images, not 1"
                im = images[0]
                assert abs(im["natural"] - im["client"]) <= 3, (
                    f"{chapter}: the figure is {im['natural']} px wide but shown {im['client']} px wide")
                img.scroll_into_view_if_needed(timeout=left())
                expect(img).to_be_in_viewport(ratio=1, timeout=left())
                shot = f"{stem}-cell{cell}-{g['index']}"
                before = img.screenshot(path=str(SHOTS / f"{shot}-before.png"))
                slider = cell_loc.locator(".jp-OutputArea-output .widget-slider").nth(g["index"])
                handle = slider.locator(".noUi-handle")
                handle.focus()
                for _ in range(STEPS):
                    handle.press("ArrowRight")
                try:
                    settled(cell, im["src"])
                except PWTimeout:
                    fail(f"cell {cell}: the figure did not change after moving {g['label']!r}")
                after = img.screenshot(path=str(SHOTS / f"{shot}-after.png"))
                value = slider.locator(".widget-readout").inner_text()
                changed = _changed_pixels(before, after)
                report["groups"].append(dict(cell=cell, slider=g["label"], moved=f"{g['value']} -> {value}",
                                             pixels_changed=changed, width=im["natural"],
                                             shown=im["client"]))
                assert value != g["value"], f"{chapter}: the slider {g['label']!r} did not move"
                assert changed > 200, (f"{chapter}: the figure barely changed after moving "
                                       f"{g['label']!r} ({changed} pixels)")
            images = page.evaluate(_JS_IMAGES, cell)
            assert len(images) == 1, f"{chapter}: cell {cell} shows {len(images)} images after the moves"
            figures_after = int(page.evaluate(_JS_KERNEL_RUN, _FIGNUMS))
            report.setdefault("pyplot_figures", []).append([figures_before, figures_after])
            assert figures_after <= figures_before, (
                f"{chapter}: pyplot figures pile up in the kernel ({figures_before} -> {figures_after})")

        page.screenshot(path=str(SHOTS / f"{stem}-page.png"), full_page=False)
        # saving writes the .md back: without outputs, otherwise unchanged
        md = root / chapter
        mtime = md.stat().st_mtime
        page.evaluate(_JS_SAVE)
        # the server answers the save's request once the file is written
        page.wait_for_function("() => window.__prp3Saved !== undefined", timeout=left(), polling=100)
        outcome = page.evaluate("() => window.__prp3Saved")
        assert outcome is True, f"{chapter}: saving failed: {outcome}"
        assert md.stat().st_mtime != mtime, f"{chapter}: the save did not write {md}"
        saved = md.read_bytes()
        report["saved_unchanged"] = saved == source
        assert saved == source, (f"{chapter}: saving changed the .md (diff it against book/{chapter}; "
                                 f"saved copy: {md})")
        late_errors = page.evaluate(_JS_CELL_ERRORS)
    finally:
        this.context.close()

    assert not late_errors, f"{chapter}: errors after moving the sliders: {late_errors}"
    assert not js_errors, f"{chapter}: JavaScript errors: {js_errors}"
    report["blocked_known_external"] = sorted({u for u in external if u.split(": ", 1)[1] in KNOWN_EXTERNAL})
    unknown = [u for u in external if u.split(": ", 1)[1] not in KNOWN_EXTERNAL]
    assert not unknown, "requests outside 127.0.0.1 (blocked):\n  " + "\n  ".join(unknown)
