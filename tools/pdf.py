#!/usr/bin/env python3
"""Print a built edition of the book to one PDF (A4, page numbers, outline, typeset math).

Usage::

    python -m tools.pdf --book . --out _build/pdf/prp3-book.pdf                          # make pdf
    python -m tools.pdf --book _build/student-src --out _build/pdf/prp3-book-student.pdf  # make student-pdf
    python -m tools.pdf --out x.pdf --no-build --png _build/pdf/png --pages 1,2,40         # pages as PNG

Two stages:

1. **single page**: ``jupyter-book build BOOK --builder custom --custom-builder
   singlehtml -W -n --keep-going`` writes ``BOOK/_build/singlehtml/index.html``. It
   shares the Sphinx environment (``BOOK/_build/.doctrees``) of the HTML build of
   the same book (``make book``, ``make student``), so that after one of those the
   chapters are not read nor executed again; without it, they are executed here.
2. **print**: the page is served on 127.0.0.1 and opened in Debian's Chromium
   (``/usr/bin/chromium`` or ``$CHROMIUM``) driven by Playwright. The script waits
   for MathJax to finish typesetting and for every image to load, fails if any
   math is left untypeset or an image is broken, unfolds every folded block
   (the exercises' solutions of the reader edition, folded code cells), adds a
   title page, and prints with Chromium's ``page.pdf``: A4, a page-number footer,
   an outline of the headings, tagged. The print CSS (``book/_ext/static/prp3_print.css``)
   hides the navigation, the buttons and the live widgets' outputs.

Nothing is fetched from the network: the page, MathJax and the fonts come from
the local server, and every other request is refused.
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import time
import unicodedata
from pathlib import Path

from .serve import serve

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
# how long the page may take to load, typeset and print (a 300-page book: tens of seconds)
TIMEOUT_MS = 600_000

FOOTER = ('<div style="width:100%;font-size:8pt;color:#444;text-align:center;'
          'font-family:sans-serif;"><span class="pageNumber"></span> / '
          '<span class="totalPages"></span></div>')
HEADER = '<div style="font-size:1pt;"></div>'   # an empty header (Chromium prints a default one otherwise)
NOTE = ("Printed from the HTML book. Each live widget is shown by the static figure before it; "
        "run the chapters in JupyterLab to move the sliders.")
MARGIN = {"top": "16mm", "bottom": "18mm", "left": "16mm", "right": "16mm"}


class PdfError(RuntimeError):
    """The book could not be printed (a build failed, math left untypeset, an image broken)."""


def single_page(book: Path, jupyter_book: Path | None = None) -> Path:
    """Build the single-page HTML of ``book`` (a Jupyter Book folder); returns its index.html.

    The Sphinx environment of ``book/_build`` is reused: chapters that the last
    build read (and executed) are not read again unless their source changed.
    """
    book = Path(book).resolve()
    jb = jupyter_book or Path(sys.executable).with_name("jupyter-book")
    cmd = [str(jb), "build", str(book), "--builder", "custom", "--custom-builder", "singlehtml",
           "-W", "-n", "--keep-going"]
    # a fresh output folder (Sphinx warns, -W fails, when a changed static file overwrites an
    # old copy); the environment in _build/.doctrees, with the executed chapters, is kept
    shutil.rmtree(book / "_build" / "singlehtml", ignore_errors=True)
    print("+", " ".join(cmd), flush=True)
    done = subprocess.run(cmd, cwd=book)
    index = book / "_build" / "singlehtml" / "index.html"
    if done.returncode != 0:
        raise PdfError(f"the single-page build of {book} failed (exit {done.returncode})")
    if not index.is_file():
        raise PdfError(f"the single-page build wrote no {index}")
    return index


# JavaScript run in the page before printing -------------------------------------------
_WAIT_MATHJAX = """async () => {
  if (!window.MathJax || !MathJax.startup) return {typeset: 0, errors: 0};
  await MathJax.startup.promise;
  await document.fonts.ready;
  return {typeset: document.querySelectorAll('mjx-container').length,
          errors: document.querySelectorAll('mjx-merror, mjx-container [data-mjx-error]').length};
}"""

# every image eager (lazy images out of the viewport would print blank); wait for all
_WAIT_IMAGES = """async () => {
  const imgs = Array.from(document.images);
  imgs.forEach(img => { img.loading = 'eager'; });
  await Promise.all(imgs.map(img => img.complete ? null :
      new Promise(done => { img.addEventListener('load', done); img.addEventListener('error', done); })));
  return {count: imgs.length,
          broken: imgs.filter(img => !img.naturalWidth).map(img => img.getAttribute('src'))};
}"""

# folded blocks: <details> (folded code cells, dropdowns) and sphinx-togglebutton's toggles
# (the exercises' solutions, class dropdown)
_UNFOLD = """() => {
  let n = 0;
  document.querySelectorAll('details').forEach(d => { if (!d.open) { d.open = true; n++; } });
  document.querySelectorAll('.toggle-hidden').forEach(el => { el.classList.remove('toggle-hidden'); n++; });
  document.querySelectorAll('.toggle-button-hidden').forEach(el => el.classList.remove('toggle-button-hidden'));
  return n;
}"""

# the text of math that MathJax did not typeset: TeX delimiters left in the page's text
_RAW_TEX = r"""() => {
  const walker = document.createTreeWalker(document.querySelector('main') || document.body,
                                           NodeFilter.SHOW_TEXT);
  const found = [];
  const tex = /\\\(|\\\[|\$\$|\\begin\{|\\frac\{/;
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const el = node.parentElement;
    if (el.closest('pre, code, script, style, mjx-container, .highlight')) continue;
    if (tex.test(node.textContent)) found.push(node.textContent.trim().slice(0, 80));
  }
  return found;
}"""

# the page on paper: .prp3-pdf on <html> (the print CSS's single-page rules); each inlined
# chapter a level up (its title an <h1>, its sections <h2>: the PDF outline has the chapters at
# its top level), starting on a new page; a title page; a contents page with links
_PREPARE = """([title, edition, meta, note]) => {
  document.documentElement.classList.add('prp3-pdf');
  const article = document.querySelector('article.bd-article') || document.querySelector('main');
  const relevel = (h, level) => {
    const n = document.createElement('h' + level);
    for (const a of h.attributes) n.setAttribute(a.name, a.value);
    while (h.firstChild) n.appendChild(h.firstChild);
    h.replaceWith(n);
    return n;
  };
  const docs = Array.from(article.querySelectorAll('span[id^="document-"] + section'));
  docs.forEach(sec => {
    sec.classList.add('prp3-chapter');
    sec.querySelectorAll('h2, h3, h4, h5, h6').forEach(h => relevel(h, Number(h.tagName[1]) - 1));
  });
  const root = article.querySelector('section');
  // unique anchors for the contents (sections such as "Summary" share their id across chapters)
  let n = 0;
  const entry = (sec, href) => {
    const h = sec.querySelector(':scope > h1, :scope > h2');
    if (!h) return null;
    if (!href) { h.id = h.id || 'prp3-toc-' + (n++); href = '#' + h.id; }
    const li = document.createElement('li');
    const a = document.createElement('a');
    a.href = href;
    const copy = h.cloneNode(true);
    copy.querySelectorAll('.headerlink').forEach(x => x.remove());
    a.append(...copy.childNodes);
    li.append(a);
    const subs = Array.from(sec.querySelectorAll(':scope > section')).map(s => entry(s)).filter(Boolean);
    if (subs.length) { const ol = document.createElement('ol'); ol.append(...subs); li.append(ol); }
    return li;
  };
  const contents = document.createElement('nav');
  contents.className = 'prp3-contents';
  contents.setAttribute('aria-label', 'Contents');
  const head = document.createElement('p');
  head.className = 'prp3-contents-title';
  head.textContent = 'Contents';
  head.style.cssText = 'font-size:1.8rem;font-weight:600;margin-bottom:1rem';
  contents.append(head);
  let list = document.createElement('ol');
  contents.append(list);
  const first = entry(root, '#' + root.id);
  if (first) { first.querySelector('ol')?.remove(); list.append(first); }
  const toc = document.querySelector('#jb-print-toc nav') || document.createElement('nav');
  for (const el of toc.children) {
    if (el.matches('p.caption')) {
      const p = document.createElement('li');
      p.className = 'prp3-part';
      p.textContent = el.textContent.trim();
      list.append(p);
    } else {
      el.querySelectorAll('a[href^="#document-"]').forEach(link => {
        const sec = document.getElementById(link.getAttribute('href').slice(1))?.nextElementSibling;
        const li = sec && entry(sec, link.getAttribute('href'));
        if (li) list.append(li);
      });
    }
  }
  const page = document.createElement('section');
  page.className = 'prp3-title-page';
  const texts = [['prp3-title', title], ['prp3-edition', edition], ['prp3-meta', meta], ['prp3-note', note]];
  for (const [cls, text] of texts) {
    const p = document.createElement('p');
    p.className = cls;
    p.textContent = text;
    page.append(p);
  }
  article.prepend(page, contents);
  return {chapters: docs.length, entries: contents.querySelectorAll('li').length};
}"""


# the headings as the outline should name them, in document order (the printed ones only: run
# under print media); a formula by its assistive MathML text (MathJax draws glyphs with CSS)
_HEADINGS = """() => Array.from(document.querySelectorAll('h1, h2, h3, h4, h5, h6'))
  .filter(h => h.getClientRects().length && getComputedStyle(h).visibility !== 'hidden')
  .map(h => {
    const copy = h.cloneNode(true);
    copy.querySelectorAll('.headerlink').forEach(x => x.remove());
    copy.querySelectorAll('mjx-container').forEach(m => {
      const mml = m.querySelector('mjx-assistive-mml');
      m.replaceWith(mml ? mml.textContent : '');
    });
    return copy.textContent.replace(/\\s+/g, ' ').trim();
  })"""


def _squash(text: str) -> str:
    return re.sub(r"\s+", "", unicodedata.normalize("NFKC", text))


def fix_outline(path: Path, headings: list[str]) -> int:
    """Set the outline's titles to the headings' text; returns how many titles changed.

    Chromium builds each title from the heading's printed lines: it drops the
    space where a heading wraps ("joint" + "forces" gives "jointforces") and
    repeats a heading that a page break pushed to the next page ("How to read
    itHow to read it", or in pieces: "2.4. 2.4. The platform's orientation (paper
    The platform's orientation (paper eq. 5-7)"). The outline items and
    ``headings`` run in document order; an item takes the first heading, from
    the last one matched on, whose text (without white space) it contains, or
    else the next heading if that one's characters all appear in it in order.
    The file is updated incrementally: only the outline's objects are read and
    the changed items appended (the pages are neither parsed nor written again).
    """
    from pypdf import PdfReader
    from pypdf.generic import IndirectObject, NameObject, TextStringObject

    path = Path(path)
    reader = PdfReader(path)         # reads objects when asked: the outline's, not the pages'
    outlines = reader.trailer["/Root"].get("/Outlines")
    items = []                       # [(reference, outline item)]

    def walk(ref):
        while ref is not None:
            if not isinstance(ref, IndirectObject):
                raise PdfError(f"{path}: an outline item is not an indirect object ({ref!r})")
            node = ref.get_object()
            items.append((ref, node))
            walk(node.raw_get("/First") if "/First" in node else None)
            ref = node.raw_get("/Next") if "/Next" in node else None

    if outlines is not None:
        top = outlines.get_object()
        walk(top.raw_get("/First") if "/First" in top else None)
    def within(want, got):            # want's characters appear in got, in order
        rest = iter(got)
        return all(c in rest for c in want)

    j = 0
    changed = []
    for ref, item in items:
        got = _squash(str(item.get("/Title", "")))
        k = next((k for k in range(j, len(headings)) if _squash(headings[k]) and _squash(headings[k]) in got),
                 None)
        if k is None and j < len(headings) and within(_squash(headings[j]), got):
            k = j                       # the next heading, its lines repeated in pieces
        if k is None:
            continue
        if str(item.get("/Title")) != headings[k]:
            item[NameObject("/Title")] = TextStringObject(headings[k])
            changed.append((ref, item))
        j = k + 1
    if changed:
        _append_update(path, reader, changed)
    return len(changed)


def _append_update(path: Path, reader, objects) -> None:
    """Append an incremental update to the PDF ``path``: the new version of ``objects``
    (``[(reference, object)]``), a cross-reference section for them and a trailer
    whose ``/Prev`` is the file's last cross-reference table (PDF 32000-1, 7.5.6).
    The file's bytes before the update stay as they are.
    """
    import io

    from pypdf.generic import DictionaryObject, NameObject, NumberObject

    data = path.read_bytes()
    last = re.search(rb"startxref\s+(\d+)\s+%%EOF\s*\Z", data[-1024:])
    if last is None or not data[int(last.group(1)):].startswith(b"xref"):
        raise PdfError(f"{path}: no cross-reference table at its end to update")
    out = io.BytesIO()
    out.write(b"\n")
    offsets = []
    for ref, obj in objects:
        offsets.append((ref.idnum, ref.generation, len(data) + out.tell()))
        out.write(f"{ref.idnum} {ref.generation} obj\n".encode())
        obj.write_to_stream(out)
        out.write(b"\nendobj\n")
    xref = len(data) + out.tell()
    out.write(b"xref\n")
    for idnum, gen, offset in sorted(offsets):
        out.write(f"{idnum} 1\n{offset:010d} {gen:05d} n \n".encode())
    trailer = DictionaryObject({NameObject(k): reader.trailer.raw_get(k)
                                for k in ("/Size", "/Root", "/Info", "/ID") if k in reader.trailer})
    trailer[NameObject("/Prev")] = NumberObject(int(last.group(1)))
    out.write(b"trailer\n")
    trailer.write_to_stream(out)
    out.write(f"\nstartxref\n{xref}\n%%EOF\n".encode())
    tmp = path.with_suffix(".tmp.pdf")
    tmp.write_bytes(data + out.getvalue())
    os.replace(tmp, path)


def print_pdf(index: Path, out: Path, *, title: str, edition: str, meta: str = "",
              chromium: str = CHROMIUM) -> dict:
    """Print the single page ``index`` to ``out``; returns what was found on the page.

    Raises
    ------
    PdfError
        If Chromium is missing, a formula is left untypeset (a MathJax error or
        TeX delimiters in the text), or an image does not load.
    """
    from playwright.sync_api import sync_playwright

    if not (os.path.isfile(chromium) and os.access(chromium, os.X_OK)):
        raise PdfError(f"Chromium not found at {chromium} (apt-get install chromium, or set $CHROMIUM)")
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    index = Path(index).resolve()
    steps = {}                           # seconds of each step, in order
    clock = [time.perf_counter()]

    def step(name):
        now = time.perf_counter()
        steps[name] = now - clock[0]
        clock[0] = now

    with serve(index.parent) as base, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=chromium, headless=True, args=CHROMIUM_ARGS)
        try:
            page = browser.new_page()
            page.set_default_timeout(TIMEOUT_MS)
            # offline: only the local server answers
            page.route("**/*", lambda route: route.continue_() if route.request.url.startswith(base)
                       else route.abort())
            step("start")
            page.goto(f"{base}/{index.name}", wait_until="load")
            step("load")
            math = page.evaluate(_WAIT_MATHJAX)
            step("typeset")
            if math["errors"]:
                raise PdfError(f"{math['errors']} formulas have a MathJax error")
            raw = page.evaluate(_RAW_TEX)
            if raw:
                raise PdfError(f"{len(raw)} text nodes hold untypeset TeX, e.g. {raw[:3]}")
            unfolded = page.evaluate(_UNFOLD)
            layout = page.evaluate(_PREPARE, [title, edition, meta, NOTE])
            images = page.evaluate(_WAIT_IMAGES)
            if images["broken"]:
                raise PdfError(f"{len(images['broken'])} images do not load: {images['broken'][:5]}")
            page.emulate_media(media="print")
            headings = page.evaluate(_HEADINGS)
            step("prepare")
            page.pdf(path=str(out), format="A4", outline=True, tagged=True, print_background=True,
                     display_header_footer=True, header_template=HEADER, footer_template=FOOTER,
                     margin=MARGIN)
            step("pdf")
        finally:
            browser.close()
    titles = fix_outline(out, headings)
    step("outline")
    return {"formulas": math["typeset"], "images": images["count"], "unfolded": unfolded,
            "titles": titles, "steps": steps, **layout}


def render_png(pdf: Path, folder: Path, pages: list[int], dpi: int = 80) -> list[Path]:
    """Render ``pages`` (1-based) of ``pdf`` to PNG with poppler's pdftoppm; returns the files."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    files = []
    for n in pages:
        stem = folder / f"{Path(pdf).stem}-p{n:03d}"
        subprocess.run(["pdftoppm", "-png", "-r", str(dpi), "-f", str(n), "-l", str(n), "-singlefile",
                        str(pdf), str(stem)], check=True)
        files.append(stem.with_suffix(".png"))
    return files


def title_page(book: Path) -> tuple[str, str, str]:
    """The title, edition and author line of the title page, from ``book/_config.yml``."""
    import yaml
    config = yaml.safe_load((Path(book) / "_config.yml").read_text())
    title = str(config.get("title") or "The book")
    student = "(student edition)" in title
    title = title.replace(" (student edition)", "")
    edition = "Student edition: the exercises without their solutions" if student else \
        "Reader's edition: the exercises with their worked solutions"
    meta = f"{config.get('author', '')}, {time.strftime('%Y-%m-%d')}".strip(", ")
    return title, edition, meta


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--book", type=Path, default=ROOT, help="the Jupyter Book folder (default: the repository)")
    ap.add_argument("--out", type=Path, required=True, help="the PDF to write")
    ap.add_argument("--no-build", action="store_true", help="print the existing single-page build")
    ap.add_argument("--png", type=Path, default=None, help="also render --pages of the PDF as PNG here")
    ap.add_argument("--pages", default="1", help="comma-separated page numbers for --png")
    args = ap.parse_args(argv)
    book = args.book.resolve()
    title, edition, meta = title_page(book)
    args.out.unlink(missing_ok=True)      # a failed run leaves no PDF of an earlier one
    try:
        t0 = time.perf_counter()
        index = book / "_build" / "singlehtml" / "index.html"
        if not args.no_build:
            index = single_page(book)
        t1 = time.perf_counter()
        if not index.is_file():
            raise PdfError(f"no single-page build at {index}: run without --no-build")
        found = print_pdf(index, args.out, title=title, edition=edition, meta=meta)
        t2 = time.perf_counter()
    except PdfError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    from pypdf import PdfReader
    pages = len(PdfReader(args.out).pages)
    size = args.out.stat().st_size / 1e6
    print(f"{args.out}: {pages} pages, {size:.1f} MB; {found['chapters']} chapters, "
          f"{found['formulas']} formulas, {found['images']} images, {found['unfolded']} folded blocks "
          f"opened, {found['titles']} outline titles mended; single page {t1 - t0:.0f} s, print {t2 - t1:.0f} s "
          f"({', '.join(f'{k} {v:.0f} s' for k, v in found['steps'].items())})")
    if args.png:
        for png in render_png(args.out, args.png, [int(p) for p in args.pages.split(",") if p.strip()]):
            print(png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
