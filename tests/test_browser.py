"""Open every page of the built book in headless Chromium, fully offline.

Run after the book is built (``make book``)::

    pytest -m browser tests/test_browser.py

The built site ``_build/html`` is served on 127.0.0.1 (free port). Chromium
(Debian's, ``/usr/bin/chromium``, or ``$CHROMIUM``) is driven by Playwright;
every request that does not go to 127.0.0.1 is aborted and recorded. Each
page (all ``*.html`` except under ``_static/`` and ``_sources/``) must:

* load no script, stylesheet, font or image from outside 127.0.0.1, and name
  no absolute (CDN: cdn, unpkg, jsdelivr ...) URL in a ``<script src>`` or ``<link href>``;
* get every local resource it asks for (no 4xx/5xx), and raise no JS error;
* if it has math: be typeset by the vendored MathJax (``mjx-container``
  elements, and no raw ``\\(`` / ``\\[`` / ``$$`` left in visible text);
* show every ``<img>`` (naturalWidth > 0);
* show no Python traceback or error output from a notebook cell;
* have every internal ``<a href>`` point at a file that exists.

Every page is also checked by axe-core (npm ``axe-core``, pinned in package.json,
served from node_modules and injected into the page, no CDN): no violation of
impact "serious" or "critical" (WCAG 2.1 AA rules and axe's best practices).

A page whose name contains "simulation" must carry a matplotlib ``to_jshtml``
animation (``div.animation`` with an ``img#_anim_img...``) that displays.

Each page is opened once: :func:`_inspect` gathers what every test of the page
checks (network log, JS errors, math, images, the animation, then axe-core on
the typeset page), and the tests of one page are the methods of one class
(``TestPage_book_01_robot_html``, ...), which ``--dist loadscope`` (as
``make browser`` runs them) keeps on one pytest-xdist worker; with another
distribution a page is opened once on each worker that runs one of its tests.
The largest pages come first, so that the workers finish together.

Every wait is for the state the check needs (the page's load event, MathJax's
``MathJax.startup.promise``, every image loaded or failed), with a generous
ceiling (``WAIT_MS``, 180 s) so that a loaded machine slows the tests down
rather than failing them; no fixed sleep.

Outside CI, a missing Chromium or build skips the tests; with ``CI=true``
they fail instead.
"""
from __future__ import annotations

import functools
import os
import re
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import pytest

from tools.serve import serve

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parent.parent
HTML = Path(os.environ.get("PRP3_BOOK_HTML", ROOT / "_build" / "html")).resolve()
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
IN_CI = os.environ.get("CI", "").lower() == "true"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
LOCAL_HOST = "127.0.0.1"
SCHEME_RE = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")
RAW_TEX_RE = re.compile(r"\\\(|\\\[|\$\$")
NO_BOOK = "<no built book in _build/html>"
AXE = ROOT / "node_modules" / "axe-core" / "axe.min.js"
AXE_BLOCKING = ("serious", "critical")
#: Ceiling of every wait (ms): the state is usually there in well under a second.
WAIT_MS = 180_000


def _unavailable(message: str) -> None:
    """Skip outside CI; fail in CI (where the build and Chromium must exist)."""
    if IN_CI:
        pytest.fail(f"{message} (CI=true: this is a failure, not a skip)", pytrace=False)
    pytest.skip(message)


def _html_pages() -> list[str]:
    if not (HTML / "index.html").is_file():
        return []
    pages = []
    for path in HTML.rglob("*.html"):
        rel = path.relative_to(HTML)
        if rel.parts[0] in ("_static", "_sources"):
            continue
        pages.append(rel.as_posix())
    return sorted(pages)


PAGES = _html_pages()


# ----------------------------------------------------------------- fixtures
@pytest.fixture(scope="session")
def site():
    """Serve _build/html on 127.0.0.1 on a free port; yield the base URL."""
    if not (HTML / "index.html").is_file():
        _unavailable(f"no built book at {HTML}/index.html: run `make book` first")
    with serve(HTML, LOCAL_HOST) as base:
        yield base + "/"


@pytest.fixture(scope="session")
def browser():
    """Headless Debian Chromium driven by Playwright (no `playwright install`)."""
    if not (os.path.isfile(CHROMIUM) and os.access(CHROMIUM, os.X_OK)):
        _unavailable(
            f"Chromium not found at {CHROMIUM} (apt-get install chromium, "
            "or set $CHROMIUM)"
        )
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as exc:  # pragma: no cover - depends on the venv
        _unavailable(f"needs playwright for Python (requirements.txt, `make setup`): {exc}")
    playwright = sync_playwright().start()
    try:
        browser = playwright.chromium.launch(
            executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS
        )
    except Exception as exc:
        playwright.stop()
        _unavailable(f"needs Chromium at {CHROMIUM} (apt-get install chromium, or set $CHROMIUM): {exc}")
    try:
        yield browser
    finally:
        browser.close()
        playwright.stop()


# ----------------------------------------------------------------- helpers
@functools.lru_cache(maxsize=None)
def _soup(rel: str):
    """The page's HTML parsed once per worker (read only: every check below only reads it)."""
    from bs4 import BeautifulSoup

    return BeautifulSoup((HTML / rel).read_text(encoding="utf-8"), "html.parser")


def _static_text(soup) -> str:
    """Text of the page outside code, scripts and styles."""
    from bs4 import BeautifulSoup

    copy = BeautifulSoup(str(soup), "html.parser")
    for tag in copy(["pre", "code", "script", "style", "textarea", "noscript", "template"]):
        tag.decompose()
    return copy.get_text(" ")


def _has_math(soup) -> bool:
    return bool(soup.select(".math")) or bool(RAW_TEX_RE.search(_static_text(soup)))


@functools.lru_cache(maxsize=None)
def _page_has_math(rel: str) -> bool:
    return _has_math(_soup(rel))


def _is_redirect(rel: str) -> bool:
    """Whether the page is a meta-refresh redirect; a page whose text never says
    ``http-equiv`` cannot be one, and is not parsed for the question."""
    if not re.search("http-equiv", (HTML / rel).read_text(encoding="utf-8"), re.I):
        return False
    return _redirect_target(_soup(rel)) is not None


def _redirect_target(soup) -> str | None:
    meta = soup.find("meta", attrs={"http-equiv": re.compile("^refresh$", re.I)})
    if not meta:
        return None
    match = re.search(r"url\s*=\s*['\"]?([^'\";]+)", meta.get("content", ""), re.I)
    return match.group(1).strip() if match else None


def _external_asset_tags(soup) -> list[str]:
    found = []
    for tag in soup.find_all("script", src=True):
        src = tag["src"]
        if SCHEME_RE.match(src) or src.startswith("//"):
            found.append(f"<script src={src!r}>")
    for tag in soup.find_all("link", href=True):
        rel = " ".join(tag.get("rel") or [])
        if not re.search(r"stylesheet|preload|modulepreload|prefetch|icon", rel):
            continue
        href = tag["href"]
        if SCHEME_RE.match(href) or href.startswith("//"):
            found.append(f"<link rel={rel!r} href={href!r}>")
    for tag in soup.find_all(["img", "iframe", "source", "video", "audio"], src=True):
        src = tag["src"]
        if not src.startswith("data:") and (SCHEME_RE.match(src) or src.startswith("//")):
            found.append(f"<{tag.name} src={src!r}>")
    return found


def _broken_internal_links(rel: str, soup) -> list[str]:
    base = (HTML / rel).parent
    broken = []
    for tag in soup.find_all("a", href=True):
        href = tag["href"].strip()
        if not href or href.startswith(("#", "//")) or SCHEME_RE.match(href):
            continue
        path = unquote(urlsplit(href).path)
        if not path:
            continue
        target = (HTML / path.lstrip("/")) if path.startswith("/") else (base / path)
        target = target.resolve()
        if target.is_dir():
            target = target / "index.html"
        if not target.is_file():
            broken.append(href)
    return broken


def _cell_errors(soup) -> list[str]:
    errors = []
    for tag in soup.select(".traceback, .output.error, .output.traceback"):
        errors.append(tag.get_text(" ", strip=True)[:300])
    for tag in soup.select(".stderr, .output.stderr"):
        text = tag.get_text(" ", strip=True)
        if "Traceback (most recent call last)" in text or re.search(r"\b\w+Error\b:", text):
            errors.append(text[:300])
    return errors


_JS_RAW_TEX = r"""
() => {
  const skip = new Set(['PRE', 'CODE', 'SCRIPT', 'STYLE', 'TEXTAREA', 'NOSCRIPT',
                        'TEMPLATE', 'MJX-CONTAINER']);
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT, {
    acceptNode(node) {
      for (let el = node.parentElement; el; el = el.parentElement) {
        if (skip.has(el.tagName)) return NodeFilter.FILTER_REJECT;
      }
      return /\\\(|\\\[|\$\$/.test(node.nodeValue)
        ? NodeFilter.FILTER_ACCEPT : NodeFilter.FILTER_REJECT;
    }
  });
  const raw = [];
  while (walker.nextNode()) raw.push(walker.currentNode.nodeValue.trim().slice(0, 80));
  const untypeset = Array.from(document.querySelectorAll('.math'))
    .filter(el => !el.querySelector('mjx-container'))
    .map(el => el.textContent.trim().slice(0, 80));
  return {
    containers: document.querySelectorAll('mjx-container').length,
    raw, untypeset,
  };
}
"""

#: Every image asked for now (lazy ones too); true once each has loaded or failed.
_JS_IMAGES_SETTLED = r"""
() => {
  const imgs = Array.from(document.images);
  imgs.forEach(img => { if (img.loading !== 'eager') img.loading = 'eager'; });
  return imgs.every(img => img.complete);
}
"""

_JS_IMAGES = r"""
() => Array.from(document.images).filter(img => !(img.naturalWidth > 0))
  .map(img => img.id ? '#' + img.id : (img.getAttribute('src') || img.outerHTML).slice(0, 120))
"""

_JS_MATHJAX_STARTED = "() => window.MathJax && MathJax.startup && MathJax.startup.promise"


def _wait_for_mathjax(page) -> None:
    """Wait until MathJax has started and typeset the page (its startup promise resolved)."""
    page.wait_for_function(_JS_MATHJAX_STARTED, timeout=WAIT_MS)
    page.evaluate("() => MathJax.startup.promise.then(() => true)")


def _broken_images(page) -> list[str]:
    """The page's images that did not display, once every image has loaded or failed."""
    page.wait_for_function(_JS_IMAGES_SETTLED, timeout=WAIT_MS, polling=100)
    return page.evaluate(_JS_IMAGES)


class _Visit:
    """One page opened in a fresh browser context, with its network log."""

    def __init__(self, browser, url: str):
        self.external: list[str] = []
        self.failed_local: list[str] = []
        self.js_errors: list[str] = []
        self.context = browser.new_context(
            viewport={"width": 1280, "height": 900}, service_workers="block"
        )
        self.context.set_default_timeout(WAIT_MS)
        self.context.route("**/*", self._route)
        self.page = self.context.new_page()
        self.page.on("pageerror", lambda exc: self.js_errors.append(str(exc)))
        self.page.on("response", self._response)
        self.page.on("requestfailed", self._request_failed)
        self.page.goto(url, wait_until="load", timeout=WAIT_MS)

    def _route(self, route):
        request = route.request
        if urlsplit(request.url).hostname == LOCAL_HOST:
            route.continue_()
        else:
            self.external.append(f"{request.resource_type}: {request.url}")
            route.abort()

    def _is_local(self, url: str) -> bool:
        return urlsplit(url).hostname == LOCAL_HOST

    def _response(self, response):
        if (
            self._is_local(response.url)
            and response.status >= 400
            and not response.url.endswith("/favicon.ico")
        ):
            self.failed_local.append(f"{response.status} {response.url}")

    def _request_failed(self, request):
        if self._is_local(request.url):
            self.failed_local.append(f"failed ({request.failure}) {request.url}")

    def close(self):
        self.context.close()


#: The pages with content: a meta-refresh redirect page (index.html) is checked at its target.
CONTENT_PAGES = [p for p in PAGES if not _is_redirect(p)]
#: The pages that must carry an animation.
SIMULATION_PAGES = [p for p in PAGES if "simulation" in Path(p).name]

_JS_ANIMATION_LOADED = """() => { const imgs = document.querySelectorAll('img[id^="_anim_img"]');
  return imgs.length > 0 && Array.from(imgs).every(img => img.getAttribute('src') && img.complete); }"""

_JS_ANIMATION_WIDTHS = """() => Array.from(document.querySelectorAll('img[id^="_anim_img"]'))
  .map(img => img.naturalWidth)"""

_JS_AXE = r"""
async () => {
  const result = await axe.run(document, {
    runOnly: {type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice']},
    resultTypes: ['violations'],
  });
  return result.violations.map(v => ({
    id: v.id, impact: v.impact, help: v.help,
    nodes: v.nodes.slice(0, 3).map(n => n.target.join(' ')),
    count: v.nodes.length,
  }));
}
"""


def _has_animation_markup(soup) -> bool:
    return bool(soup.select("div.animation")) and bool(soup.select('img[id^="_anim_img"]'))


def _inspect(browser, site: str, rel: str) -> dict:
    """Open the page once and gather what every test of the page checks.

    In this order, each wait for the state the next step needs: the load event (and, for a
    redirect, the target's), MathJax's startup promise (a page with math), every image loaded
    or failed, the animation's frames (a simulations page); the network log and the JS errors
    are taken then, and axe-core runs last, on the typeset page (a content page).
    """
    url = urljoin(site, rel)
    target = _redirect_target(_soup(rel)) if _is_redirect(rel) else None
    found = {"problems": [], "mathjax_error": None, "animation": None, "violations": None}
    problems = found["problems"]
    visit = _Visit(browser, url)
    try:
        page = visit.page
        rel_final = rel
        if target:
            # jupyter-book's index.html is a meta-refresh redirect to the root page
            expected = urljoin(url, target)
            page.wait_for_url(expected)
            page.wait_for_load_state("load")
            rel_final = urlsplit(expected).path.lstrip("/")
        if _page_has_math(rel_final):
            try:
                _wait_for_mathjax(page)
            except Exception as exc:  # playwright TimeoutError / JS error
                found["mathjax_error"] = str(exc).split("\n")[0]
                problems.append(f"page has math but MathJax did not start: {exc}".split("\n")[0])
            math = page.evaluate(_JS_RAW_TEX)
            if math["containers"] == 0:
                problems.append("page has math but MathJax rendered no mjx-container")
            problems += [f"math not typeset: {t!r}" for t in math["untypeset"]]
            problems += [f"raw TeX left in visible text: {t!r}" for t in math["raw"]]
        problems += [f"image not displayed: {i}" for i in _broken_images(page)]
        if rel in SIMULATION_PAGES and _has_animation_markup(_soup(rel)):
            # the animation's script sets the frame's src: wait until each frame has loaded or failed
            error = None
            try:
                page.wait_for_function(_JS_ANIMATION_LOADED, timeout=WAIT_MS, polling=100)
            except Exception as exc:  # playwright TimeoutError
                error = f"no animation frame loaded: {exc}".split("\n")[0]
            found["animation"] = (error, page.evaluate(_JS_ANIMATION_WIDTHS))
        found["external"] = list(visit.external)
        found["failed_local"] = list(visit.failed_local)
        found["js_errors"] = list(visit.js_errors)
        if rel in CONTENT_PAGES and AXE.is_file() and found["mathjax_error"] is None:
            page.add_script_tag(path=str(AXE))
            found["violations"] = page.evaluate(_JS_AXE)
    finally:
        visit.close()
    return found


@pytest.fixture(scope="session")
def inspected(site, browser):
    """``inspected(rel)``: the findings of :func:`_inspect`, one page load per page and worker
    shared by the tests of that page (one class, on one worker with ``--dist loadscope``)."""
    cache: dict[str, dict] = {}

    def get(rel: str) -> dict:
        if rel not in cache:
            cache[rel] = _inspect(browser, site, rel)
        return cache[rel]

    return get


def _class_name(rel: str) -> str:
    """``book/01-robot.html`` -> ``TestPage_book_01_robot_html``."""
    return "TestPage_" + re.sub(r"\W", "_", rel)


# ----------------------------------------------------------------- tests
class _PageTest:
    """The page's own checks: its HTML, its network log, its JS errors, its math, its images."""

    rel = NO_BOOK

    def test_page(self, inspected):
        rel = self.rel
        if rel == NO_BOOK:
            _unavailable(f"no pages found under {HTML}: run `make book` first")
        soup = _soup(rel)
        problems: list[str] = []

        problems += [f"external asset tag: {t}" for t in _external_asset_tags(soup)]
        problems += [f"broken internal link: {h}" for h in _broken_internal_links(rel, soup)]
        problems += [f"error in cell output: {e}" for e in _cell_errors(soup)]

        found = inspected(rel)
        problems += found["problems"]
        problems += [f"request outside {LOCAL_HOST} (blocked): {r}" for r in found["external"]]
        problems += [f"local resource failed: {r}" for r in found["failed_local"]]
        problems += [f"JavaScript error: {e}" for e in found["js_errors"]]
        assert not problems, f"{rel}:\n  " + "\n  ".join(problems)


class _AccessibilityTest:
    def test_page_accessibility(self, inspected):
        """axe-core finds no serious or critical violation (WCAG 2.1 AA) on the page."""
        rel = self.rel
        if not AXE.is_file():
            _unavailable(f"axe-core not installed at {AXE}: run `npm ci`")
        found = inspected(rel)
        assert found["mathjax_error"] is None, (
            f"{rel}: MathJax did not start, so axe-core did not run: {found['mathjax_error']}")
        violations = found["violations"]
        blocking = [v for v in violations if v["impact"] in AXE_BLOCKING]
        assert not blocking, f"{rel}:\n  " + "\n  ".join(
            f"{v['impact']} {v['id']} ({v['count']}x): {v['help']}; e.g. {v['nodes']}" for v in blocking)


class _AnimationTest:
    def test_simulation_page_has_animation(self, inspected):
        """The page's matplotlib ``to_jshtml`` animation shows its frames."""
        rel = self.rel
        if not _has_animation_markup(_soup(rel)):
            pytest.fail(f"{rel}: no matplotlib to_jshtml animation (div.animation + img#_anim_img...)")
        error, shown = inspected(rel)["animation"]
        problems = [f"{rel}: {error}"] if error else []
        if not shown or not all(w > 0 for w in shown):
            problems.append(f"{rel}: animation frame not displayed (naturalWidth {shown})")
        assert not problems, "\n".join(problems)


def test_the_book_has_a_simulations_page():
    """Not in the browser: the book has a simulations page, and each carries an animation."""
    if not PAGES:
        _unavailable(f"no pages found under {HTML}: run `make book` first")
    assert SIMULATION_PAGES, "the book has no simulations page (book/09-simulations)"
    missing = [rel for rel in SIMULATION_PAGES if not _has_animation_markup(_soup(rel))]
    assert not missing, f"no matplotlib to_jshtml animation (div.animation + img#_anim_img...) in {missing}"


def _page_classes() -> dict[str, type]:
    """One test class per page, holding every test of that page, so that ``--dist loadscope``
    (one class, one worker) opens the page once for all of them; the largest pages first, so
    that the longest to check start first and the workers finish together."""
    classes = {}
    for rel in sorted(PAGES, key=lambda p: -(HTML / p).stat().st_size) or [NO_BOOK]:
        bases = [_PageTest]
        if rel in CONTENT_PAGES:
            bases.append(_AccessibilityTest)
        if rel in SIMULATION_PAGES:
            bases.append(_AnimationTest)
        name = _class_name(rel)
        classes[name] = type(name, tuple(bases), {"rel": rel, "__doc__": f"The checks of {rel}."})
    return classes


globals().update(_page_classes())
