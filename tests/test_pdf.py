"""The PDF editions: _build/pdf/prp3-book.pdf (reader) and prp3-book-student.pdf (student).

Needs both PDFs (marked ``pdf``: ``make test-pdf`` builds them first with
``make pdf student-pdf``). What is expected is read from the sources, not from
the HTML that was printed: the chapters of each edition from its ``_toc.yml``
(the book's; the student site's in ``_build/student-src``), their titles and
sections from the MyST sources parsed with markdown-it, the solutions from the
``{solution-start}`` ... ``{solution-end}`` blocks of the chapters. The PDFs are
read with pypdf (page size and count, outline, link annotations and named
destinations) and their text with poppler's pdftotext, once per PDF for every test
(``-raw``: in the order the page draws it, as pypdf's extraction, in a tenth of its time).
"""
from __future__ import annotations

import re
import shutil
import subprocess
import unicodedata
from functools import lru_cache
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
PDF_DIR = ROOT / "_build" / "pdf"
EDITIONS = {
    "reader": (PDF_DIR / "prp3-book.pdf", ROOT),
    "student": (PDF_DIR / "prp3-book-student.pdf", ROOT / "_build" / "student-src"),
}
A4 = (595.3, 841.9)  # points
pytestmark = pytest.mark.pdf

# TeX that MathJax would have typeset: commands and delimiters that no prose of the book prints
RAW_TEX = re.compile(r"\\(?:frac|begin|end|left|right|mathbf|mathrm|mathcal|sqrt|dot|ddot|vec|phi|lambda"
                     r"|omega|gamma|alpha|theta|pi|cdot|times|sum|int|text|quad)\b|\\[()\[\]]|\$")


def norm(text):
    """Letters and digits only, lower case (NFKC: ligatures and quotes folded)."""
    return re.sub(r"[^0-9a-z]+", "", unicodedata.normalize("NFKC", text).lower())


# ---------------------------------------------------------------- the sources
def toc_pages(src_root):
    """The pages of an edition's _toc.yml, in order (root first), as source paths."""
    toc = yaml.safe_load((src_root / "_toc.yml").read_text())
    files = [toc["root"]] + [c["file"] for p in toc.get("parts", []) for c in p.get("chapters", [])]
    return [src_root / f"{f}.md" for f in files]


def _strip_front_matter(text):
    return re.sub(r"\A---\n.*?\n---\n", "", text, flags=re.S)


@lru_cache(maxsize=None)
def headings(path):
    """``[(level, [text pieces outside math])]`` of the ``#`` and ``##`` headings of a MyST page.

    markdown-it parses fences (code cells) as code, so a ``# comment`` in a cell is no heading.
    """
    from markdown_it import MarkdownIt
    tokens = MarkdownIt("commonmark").parse(_strip_front_matter(Path(path).read_text()))
    out = []
    for i, tok in enumerate(tokens):
        if tok.type == "heading_open" and tok.tag in ("h1", "h2"):
            text = tokens[i + 1].content
            pieces = [p for p in re.split(r"\$[^$]*\$", text) if norm(p)]
            out.append((int(tok.tag[1]), pieces))
    return out


def title_matches(pieces, title):
    """Every piece of a source heading (outside its math) is in an outline title, in order."""
    t = norm(title)
    pos = 0
    for piece in pieces:
        pos = t.find(norm(piece), pos)
        if pos < 0:
            return False
    return True


_SOLUTION = re.compile(r"^```\{solution-start\}.*?^```\{solution-end\}\s*\n```", re.M | re.S)
_CELL = re.compile(r"^```\{code-cell\}[^\n]*\n(.*?)^```", re.M | re.S)


def _printed_lines(block):
    """The lines of a solution that the PDF prints as text: prose and code-cell source."""
    lines = []
    for cell in _CELL.findall(block):
        body = re.sub(r"\A---\n.*?\n---\n", "", cell, flags=re.S)     # a cell's YAML options
        if re.search(r"^:tags:.*remove-(input|cell)", body, re.M):
            continue
        lines += [ln for ln in body.splitlines() if not ln.startswith(":")]
    prose = _CELL.sub("", block)
    lines += [ln for ln in prose.splitlines()
              if not re.search(r"[`$\\{}\[\]|<>]|^\s*(:|\+\+\+|#)", ln)]   # no math, roles, links, markup
    return lines


@lru_cache(maxsize=None)
def solution_snippets():
    """``{exercise label: [normalised lines]}``: lines of each folded solution of the chapters
    that appear in no other solution, nowhere else in the book's pages and nowhere in the
    library (the API appendix prints its docstrings), so that finding one proves that this
    solution is printed."""
    sources = sorted((ROOT / "book").glob("*.md"))
    texts = {p: p.read_text() for p in sources}
    # the pages outside the solutions, and the library whose docstrings the API appendix prints
    outside = norm("".join(_SOLUTION.sub("", t) for t in texts.values())
                   + "".join(p.read_text() for p in sorted((ROOT / "src" / "prp3lib").rglob("*.py"))))
    lines = {}
    for text in texts.values():
        for block in _SOLUTION.findall(text):
            label = re.match(r"```\{solution-start\}\s*(\S+)", block).group(1)
            lines[label] = {norm(ln) for ln in _printed_lines(block)}
    shared = {s for a in lines for b in lines if a != b for s in lines[a] & lines[b]}
    return {label: sorted(s for s in own if len(s) >= 30 and s not in outside and s not in shared)
            for label, own in lines.items()}


@lru_cache(maxsize=None)
def code_text():
    """The normalised text of every code cell and code block of the book's sources."""
    parts = []
    for path in sorted((ROOT / "book").glob("*.md")):
        parts += re.findall(r"^```[^\n]*\n(.*?)^```", path.read_text(), re.M | re.S)
    parts += [p.read_text() for p in (ROOT / "src" / "prp3lib").rglob("*.py")]   # the API's docstrings
    return re.sub(r"\s+", "", "".join(parts))


# ---------------------------------------------------------------- the PDFs
def page_texts(path):
    """The text of every page of the PDF ``path``, in order (poppler's pdftotext)."""
    if shutil.which("pdftotext") is None:
        pytest.fail("pdftotext not found: install poppler-utils (apt-get install poppler-utils)")
    done = subprocess.run(["pdftotext", "-raw", "-enc", "UTF-8", str(path), "-"],
                          capture_output=True, text=True)
    if done.returncode != 0:
        pytest.fail(f"pdftotext could not read {path} (exit {done.returncode}): {done.stderr.strip()}")
    return done.stdout.split("\f")[:-1]     # each page ends with a form feed


class Pdf:
    def __init__(self, path):
        from pypdf import PdfReader
        if not path.is_file():
            pytest.fail(f"{path} is not built: run `make pdf student-pdf` (or `make test-pdf`)")
        self.path = path
        self.reader = PdfReader(path)
        self.pages = self.reader.pages
        self.text = page_texts(path)
        if len(self.text) != len(self.pages):
            pytest.fail(f"{path}: pdftotext read {len(self.text)} pages, pypdf {len(self.pages)}")
        self.page_of = {page.indirect_reference.idnum: i for i, page in enumerate(self.pages)}
        self.outline = []          # [(depth, title, page index)]
        self._walk(self.reader.outline, 0)

    def _walk(self, items, depth):
        for item in items:
            if isinstance(item, list):
                self._walk(item, depth + 1)
            else:
                self.outline.append((depth, item.title, self.reader.get_destination_page_number(item)))

    def chapters(self):
        """``[(title, first page, [(section title, page)])]`` of the outline's top level."""
        out = []
        for depth, title, page in self.outline:
            if depth == 0:
                out.append((title, page, []))
            elif depth == 1 and out:
                out[-1][2].append((title, page))
        return out

    def links(self):
        """``[(page index, annotation)]`` of every link annotation."""
        out = []
        for i, page in enumerate(self.pages):
            for ref in page.get("/Annots") or []:
                annot = ref.get_object()
                if annot.get("/Subtype") == "/Link":
                    out.append((i, annot))
        return out


@lru_cache(maxsize=None)
def load(edition):
    return Pdf(EDITIONS[edition][0])


@pytest.fixture(scope="module", params=sorted(EDITIONS))
def edition(request):
    return request.param


@pytest.fixture(scope="module")
def pdf(edition):
    return load(edition)


@pytest.fixture(scope="module")
def pages(edition):
    """The source of every page of the edition's table of contents."""
    return toc_pages(EDITIONS[edition][1])


# ---------------------------------------------------------------- the tests
def test_a4_and_a_sane_page_count(pdf, edition):
    n = len(pdf.pages)
    assert 150 <= n <= 700, f"{edition}: {n} pages"
    for i, page in enumerate(pdf.pages):
        w, h = float(page.mediabox.width), float(page.mediabox.height)
        assert abs(w - A4[0]) < 2 and abs(h - A4[1]) < 2, f"{edition} page {i + 1}: {w} x {h} pt, not A4"


def test_student_edition_is_shorter():
    assert len(load("student").pages) < len(load("reader").pages)


def test_page_numbers_in_the_footer(pdf):
    for i in (0, len(pdf.pages) // 2, len(pdf.pages) - 1):
        assert f"{i + 1} / {len(pdf.pages)}" in pdf.text[i], f"page {i + 1} has no page number"


def test_outline_lists_every_chapter_and_its_sections(pdf, pages, edition):
    chapters = pdf.chapters()
    assert len(chapters) == len(pages), \
        f"{edition}: {len(chapters)} top-level outline entries for {len(pages)} pages: {[c[0] for c in chapters]}"
    for src, (title, first, sections) in zip(pages, chapters):
        heads = headings(src)
        (level, pieces), *rest = heads
        assert level == 1 and title_matches(pieces, title), f"{src.name}: outline entry {title!r}"
        wanted = [p for lvl, p in rest if lvl == 2]
        assert len(sections) == len(wanted), f"{src.name}: outline {[s for s, _ in sections]}"
        for want, (got, page) in zip(wanted, sections):
            assert title_matches(want, got), f"{src.name}: section {got!r} for {want!r}"
            assert page >= first
        # the outline entries go down the book
    starts = [first for _, first, _ in chapters]
    assert starts == sorted(starts) and len(set(starts)) == len(starts), starts


def test_outline_titles_are_not_repeated(pdf):
    """An outline title holds its heading once (not "2. Frames ... matricesFrames ... matrices")."""
    for _, title, _ in pdf.outline:
        t = norm(title)
        half = len(t) // 2
        assert not (len(t) > 8 and t[:half] == t[half:]), title
        assert not re.match(r"^(\d+(\.\d+)*\.)\s+\1\s", title), title


def test_every_chapter_title_is_on_its_first_page(pdf, pages):
    for src, (title, first, _) in zip(pages, pdf.chapters()):
        (_, pieces), *_ = headings(src)
        assert title_matches(pieces, pdf.text[first]), f"{src.name}: title not on page {first + 1}"


def test_no_raw_tex_left(pdf, edition):
    """Math is typeset: no TeX command or delimiter in the text, except inside printed code."""
    code = code_text()
    left = []
    for i, text in enumerate(pdf.text):
        for line in text.splitlines():
            if RAW_TEX.search(line) and re.sub(r"\s+", "", line) not in code:
                left.append(f"page {i + 1}: {line.strip()[:100]}")
    assert not left, f"{edition}: {len(left)} lines with raw TeX, e.g. {left[:5]}"


def test_internal_links_resolve(pdf, edition):
    named = pdf.reader.named_destinations
    internal, broken, local_uris = 0, [], []
    cross_chapter = 0
    starts = [first for _, first, _ in pdf.chapters()]

    def chapter(page):
        return sum(1 for s in starts if s <= page)

    for page, annot in pdf.links():
        action = annot.get("/A")
        dest = annot.get("/Dest")
        if action is not None and action.get("/S") == "/URI":
            uri = str(action["/URI"])
            if not re.match(r"^(https?|mailto):", uri) or re.match(r"^https?://(127\.0\.0\.1|localhost)", uri):
                local_uris.append(uri)
            continue
        if action is not None and action.get("/S") == "/GoTo":
            dest = action["/D"]
        if dest is None:
            continue
        internal += 1
        if isinstance(dest, str) or hasattr(dest, "original_bytes"):
            target = named.get(str(dest))
            if target is None:
                broken.append(str(dest))
                continue
            to = pdf.reader.get_destination_page_number(target)
        else:
            to = pdf.page_of.get(dest[0].idnum)
            if to is None:
                broken.append(repr(dest))
                continue
        cross_chapter += chapter(to) != chapter(page)
    assert not broken, f"{edition}: {len(broken)} links to no destination, e.g. {broken[:5]}"
    assert not local_uris, f"{edition}: links that point out of the PDF to a local file: {local_uris[:5]}"
    assert internal >= 300, f"{edition}: only {internal} internal links"
    assert cross_chapter >= 50, f"{edition}: only {cross_chapter} links into another chapter"


def test_reader_prints_every_solution_open_and_student_none():
    snippets = solution_snippets()
    assert len(snippets) >= 40 and all(snippets.values()), \
        [label for label, s in snippets.items() if not s]
    reader = norm("".join(load("reader").text))
    student = norm("".join(load("student").text))
    missing = [label for label, s in snippets.items() if not any(x in reader for x in s)]
    assert not missing, f"the reader PDF lacks the solutions of {missing}"
    leaked = sorted({label for label, s in snippets.items() for x in s if x in student})
    assert not leaked, f"the student PDF holds the solutions of {leaked}"
