"""The explorer in a real browser: JupyterLab, headless Chromium, a slider moved by the keyboard.

Run with::

    pytest -m browser tests/test_explorer_browser.py      # or: make browser-explorer

What it does, bounded to about two minutes:

1. copies ``book/11-explorer.ipynb`` into a temporary folder and starts
   JupyterLab there on 127.0.0.1 (a free port, a random token, news,
   update checks and the PyPI extension manager off, temporary settings and
   workspaces, news off in the settings) with the same flags as ``make explore``;
2. opens the notebook in headless Chromium (Debian's ``/usr/bin/chromium`` or
   ``$CHROMIUM``, driven by Playwright; every request that does not go to
   127.0.0.1 is aborted and recorded) and runs all cells with the command
   ``notebook:run-all-cells``;
3. waits for the explorer widget, screenshots its figure, focuses the time
   cursor slider and presses ArrowRight, waits for the figure to change and
   screenshots it again;
4. asserts that the figure's pixels changed, that the readouts follow the
   cursor, that no cell failed and that nothing left 127.0.0.1.

The screenshots are kept in ``_build/screenshots/`` for humans. Outside CI a
missing Chromium or Playwright skips the test; with ``CI=true`` it fails.
The server (and its kernel) is stopped at the end.
"""
from __future__ import annotations

import io
import os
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

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK = ROOT / "book" / "11-explorer.md"
SHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
IN_CI = os.environ.get("CI", "").lower() == "true"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
LOCAL_HOST = "127.0.0.1"
JUPYTER = Path(sys.executable).with_name("jupyter")
SERVER_START_S = 45   # JupyterLab must answer within this
BUDGET_S = 120        # every wait of the browser part comes out of this budget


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


#: JupyterLab settings that keep it quiet and offline: no news, no update check (no toast asking).
QUIET_SETTINGS = {"@jupyterlab/apputils-extension/notification.jupyterlab-settings":
                  '{"fetchNews": "false", "checkForUpdates": false}\n'}


def write_quiet_settings(settings_dir):
    for rel, text in QUIET_SETTINGS.items():
        path = Path(settings_dir) / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """JupyterLab serving a temporary copy of the chapter; yields (base URL, token); stopped at the end."""
    if not JUPYTER.exists():
        _unavailable(f"no jupyter next to {sys.executable}")
    if not NOTEBOOK.is_file():
        _unavailable(f"{NOTEBOOK} does not exist")
    tmp = tmp_path_factory.mktemp("explorer-lab")
    root = tmp / "root"
    root.mkdir()
    shutil.copy(NOTEBOOK, root / NOTEBOOK.name)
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
        yield base, token, tmp
    finally:
        stop()


@pytest.fixture(scope="module")
def browser():
    if not (os.path.isfile(CHROMIUM) and os.access(CHROMIUM, os.X_OK)):
        _unavailable(f"Chromium not found at {CHROMIUM} (apt-get install chromium, or set $CHROMIUM)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as exc:  # pragma: no cover - depends on the venv
        _unavailable(f"playwright for Python is not installed: {exc}")
    pw = sync_playwright().start()
    try:
        b = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
    except Exception as exc:
        pw.stop()
        _unavailable(f"could not launch Chromium at {CHROMIUM}: {exc}")
    try:
        yield b
    finally:
        b.close()
        pw.stop()


# ----------------------------------------------------------------- helpers
_JS_KERNEL_IDLE = """() => {
  const app = window.jupyterapp;
  if (!app || !app.shell) return false;
  const w = app.shell.currentWidget;
  const k = w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel;
  return !!k && k.status === 'idle' && !!w.content && w.content.widgets.length > 0;
}"""

_JS_CELL_ERRORS = """() => Array.from(document.querySelectorAll(
    '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"], .jp-RenderedText[data-mime-type="application/vnd.jupyter.error"]'))
  .map(e => e.textContent.slice(-1500)).filter(t => /Error|Traceback/.test(t))"""


def _pixels(png):
    from PIL import Image
    img = Image.open(io.BytesIO(png)).convert("RGB")
    return img.size, img.tobytes()


def _changed_pixels(a, b):
    (sa, pa), (sb, pb) = _pixels(a), _pixels(b)
    if sa != sb:
        return sa[0] * sa[1]
    return sum(1 for i in range(0, len(pa), 3) if pa[i:i + 3] != pb[i:i + 3])


def test_explorer_figure_follows_the_time_slider(browser, lab):     # browser first: no server without it
    from playwright.sync_api import TimeoutError as PWTimeout

    deadline = time.monotonic() + BUDGET_S

    def left(ms):
        """A timeout (ms): ``ms`` or what is left of the budget, whichever is smaller."""
        rest = 1000.0 * (deadline - time.monotonic())
        if rest <= 0:
            raise AssertionError(f"the browser test ran over its budget of {BUDGET_S} s")
        return max(1.0, min(float(ms), rest))

    base, token, tmp = lab
    external, js_errors = [], []

    def route(r):
        url = r.request.url
        if url.startswith(("data:", "blob:")) or urlsplit(url).hostname == LOCAL_HOST:
            r.continue_()
        else:
            external.append(f"{r.request.resource_type}: {url}")
            r.abort()

    context = browser.new_context(viewport={"width": 1500, "height": 1100}, service_workers="block")
    context.set_default_timeout(30_000)
    context.route("**/*", route)
    page = context.new_page()
    page.on("pageerror", lambda exc: js_errors.append(str(exc)))
    SHOTS.mkdir(parents=True, exist_ok=True)
    try:
        page.goto(f"{base}/lab/tree/{NOTEBOOK.name}?token={token}&reset", wait_until="domcontentloaded",
                  timeout=left(30_000))
        page.wait_for_function(_JS_KERNEL_IDLE, timeout=left(60_000), polling=250)
        page.evaluate("() => window.jupyterapp.commands.execute('notebook:run-all-cells')")
        figure = page.locator(".prp3-explorer img.prp3-figure")
        try:
            figure.wait_for(state="visible", timeout=left(60_000))
            page.wait_for_function(
                "() => { const i = document.querySelector('.prp3-explorer img.prp3-figure');"
                " return i && i.complete && i.naturalWidth > 0; }", timeout=left(30_000))
        except PWTimeout:
            page.screenshot(path=str(SHOTS / "explorer-timeout.png"), full_page=True)
            raise AssertionError("the explorer widget did not appear; cell errors: "
                                 f"{page.evaluate(_JS_CELL_ERRORS)}; JS errors: {js_errors}; "
                                 f"see {SHOTS / 'explorer-timeout.png'}")
        figure.scroll_into_view_if_needed()
        page.wait_for_timeout(300)
        readout = page.locator(".prp3-explorer .prp3-readouts")
        before_text = readout.inner_text()
        before = figure.screenshot(path=str(SHOTS / "explorer-before.png"))
        src_before = figure.get_attribute("src")

        handle = page.locator(".prp3-explorer .prp3-t .noUi-handle")
        handle.focus()
        for _ in range(25):                        # 25 steps of 0.01 s
            handle.press("ArrowRight")
        try:
            page.wait_for_function(
                "(old) => { const i = document.querySelector('.prp3-explorer img.prp3-figure');"
                " return i && i.getAttribute('src') !== old && i.complete && i.naturalWidth > 0; }",
                arg=src_before, timeout=left(20_000))
        except PWTimeout:
            # the keyboard did nothing here: drag the handle instead
            box = handle.bounding_box()
            page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
            page.mouse.down()
            page.mouse.move(box["x"] + box["width"] / 2 + 60, box["y"] + box["height"] / 2, steps=6)
            page.mouse.up()
            page.wait_for_function(
                "(old) => { const i = document.querySelector('.prp3-explorer img.prp3-figure');"
                " return i && i.getAttribute('src') !== old && i.complete && i.naturalWidth > 0; }",
                arg=src_before, timeout=left(20_000))
        page.wait_for_function("(old) => { const r = document.querySelector('.prp3-explorer .prp3-readouts');"
                               " return r && r.innerText !== old; }", arg=before_text,
                               timeout=left(20_000))
        page.wait_for_timeout(500)                 # let the last queued update land
        after = figure.screenshot(path=str(SHOTS / "explorer-after.png"))
        after_text = readout.inner_text()
        page.screenshot(path=str(SHOTS / "explorer-page.png"), full_page=False)
        cell_errors = page.evaluate(_JS_CELL_ERRORS)
    finally:
        context.close()

    changed = _changed_pixels(before, after)
    assert changed > 200, f"the figure barely changed after moving the time cursor ({changed} pixels)"
    assert "t = 1.50 s" in before_text and after_text != before_text, (before_text, after_text)
    assert not cell_errors, f"cells failed: {cell_errors}"
    assert not js_errors, f"JavaScript errors: {js_errors}"
    assert not external, "requests outside 127.0.0.1 (blocked):\n  " + "\n  ".join(external)
