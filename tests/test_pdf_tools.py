"""The pieces of the PDF editions that need no browser: book/_ext/prp3_print.py and the
outline mending of tools/pdf.py (tests/test_pdf.py checks the printed PDFs themselves)."""

import sys
from pathlib import Path

from pypdf import PdfReader, PdfWriter

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "book" / "_ext"))

from prp3_print import merge_visitors, single_page_index  # noqa: E402

from tools import pdf as pdf_tool  # noqa: E402


def test_single_page_visitors_keep_the_html_ones_and_their_own():
    handlers = {"html": {"HideCodeCellNode": "html-visit", "solution_node": "html-solution"},
                "singlehtml": {"solution_node": "single-solution"}}
    merged = merge_visitors(handlers, "singlehtml")
    assert merged == {"HideCodeCellNode": "html-visit", "solution_node": "single-solution"}
    assert merge_visitors({"html": {"a": 1}}, "singlehtml") == {"a": 1}


def test_links_to_the_single_page_itself_become_anchors():
    page = ('<a href="book/intro.html#fig-leg">x</a> <a href="#document-book/02-frames">y</a> '
            '<a href="https://example.org/book/intro.html#z">z</a> <img src="_images/a.png">')
    out = single_page_index(page, "book/intro")
    assert '<a href="#fig-leg">' in out and '<a href="#document-book/02-frames">' in out
    assert 'href="https://example.org/book/intro.html#z"' in out and 'src="_images/a.png"' in out


def test_outline_titles_are_mended_from_the_headings(tmp_path):
    # titles as Chromium writes them: a space lost at a wrap, a heading repeated after a page break
    chromium = ["8. Virtual work: actuator and jointforces", "8.1. 8.1. The principleThe principle",
                "8.2. One unknown per virtual motion",
                "8.3. 8.3. From body powers (paper From body powers (paper eq. 23)"]
    headings = ["Preface", "8. Virtual work: actuator and joint forces", "8.1. The principle",
                "8.2. One unknown per virtual motion", "8.3. From body powers (paper eq. 23)"]
    writer = PdfWriter()
    writer.add_blank_page(595, 842)
    top = writer.add_outline_item(title=chromium[0], page_number=0)
    for title in chromium[1:]:
        writer.add_outline_item(title=title, page_number=0, parent=top)
    path = tmp_path / "book.pdf"
    writer.write(path)
    assert pdf_tool.fix_outline(path, headings) == 3
    outline = PdfReader(path).outline
    assert outline[0].title == headings[1]
    assert [item.title for item in outline[1]] == headings[2:]
    assert len(PdfReader(path).pages) == 1
    assert pdf_tool.fix_outline(path, headings) == 0          # nothing left to mend
