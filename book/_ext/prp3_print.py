"""Tiny Sphinx extension: the book on paper (print CSS, the single-page build of the PDF).

* **Print CSS** (``static/prp3_print.css``, ``media="print"``): the theme's
  navigation, sidebars, header buttons and footer-navigation are not printed,
  code and figures do not break across pages, chapters start on a new page
  in the single-page build, and a live widget's output (an empty box in a
  static page) is not printed: the static figure before it stands on paper.
  It applies to a browser's "Print" of any page of the HTML book as well.
* **Single-page build** (``jupyter-book build --builder custom
  --custom-builder singlehtml``, used by tools/pdf.py): Sphinx gives a
  translator the node visitors registered for its builder's *name* and falls
  back to those of its *format* (``html``) only when the name has none.
  sphinx-exercise registers its nodes for ``singlehtml`` by name, so myst-nb's
  and the other extensions' visitors, registered for ``html`` only, would be
  lost ("unknown node"). At ``builder-inited`` the ``html`` visitors are merged
  under the ``singlehtml`` ones.
* The single page is written as ``<root_doc>.html`` (``book/intro.html``) while
  its links to ``_static/`` and ``_images/`` and its cross-references
  (``book/intro.html#label``) are written relative to the output folder. At
  ``build-finished`` the page is copied to the output folder's ``index.html``
  (in place of the redirect that sphinx-external-toc writes there), its links to
  itself made in-page anchors (``#label``).

Enabled from _config.yml (``sphinx.local_extensions``).
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from sphinx.application import Sphinx

STATIC = Path(__file__).resolve().parent / "static"
SINGLE_PAGE_BUILDERS = ("singlehtml",)


def merge_visitors(handlers: dict[str, dict], builder: str, fmt: str = "html") -> dict:
    """The visitors of ``builder``: those of ``fmt`` overridden by the builder's own.

    Parameters
    ----------
    handlers : dict
        ``{builder or format name: {node class name: (visit, depart)}}``, as
        Sphinx's ``registry.translation_handlers``.
    builder, fmt : str
        The builder's name and its format.

    Returns
    -------
    dict
        One mapping of node class name to ``(visit, depart)``.

    Examples
    --------
    >>> merge_visitors({"html": {"a": 1, "b": 2}, "singlehtml": {"b": 3}}, "singlehtml")
    {'a': 1, 'b': 3}
    """
    return {**handlers.get(fmt, {}), **handlers.get(builder, {})}


def _merge_single_page_visitors(app: Sphinx) -> None:
    name = app.builder.name
    if name in SINGLE_PAGE_BUILDERS:
        handlers = app.registry.translation_handlers
        handlers[name] = merge_visitors(handlers, name, app.builder.format)


def single_page_index(text: str, root_doc: str, suffix: str = ".html") -> str:
    """The single page's HTML with its links to itself (``root_doc.html#x``) made ``#x``.

    Examples
    --------
    >>> single_page_index('<a href="book/intro.html#fig-leg">', "book/intro")
    '<a href="#fig-leg">'
    """
    return re.sub(r'(href=["\'])' + re.escape(root_doc + suffix) + "#", r"\1#", text)


def _write_single_page_index(app: Sphinx, exception: Exception | None) -> None:
    if exception is not None or app.builder.name not in SINGLE_PAGE_BUILDERS:
        return
    root_doc, suffix = app.config.root_doc, app.builder.out_suffix
    page = Path(app.outdir) / f"{root_doc}{suffix}"
    index = Path(app.outdir) / f"index{suffix}"
    if page != index and page.is_file():
        index.write_text(single_page_index(page.read_text(encoding="utf-8"), root_doc, suffix),
                         encoding="utf-8")


def _add_static(app: Sphinx, config: Any) -> None:
    if str(STATIC) not in [str(p) for p in config.html_static_path]:
        config.html_static_path.append(str(STATIC))


def setup(app: Sphinx) -> dict[str, Any]:
    app.connect("config-inited", _add_static)
    app.connect("builder-inited", _merge_single_page_visitors)
    # after sphinx-external-toc's redirect (priority 500) and prp3_a11y's patches
    app.connect("build-finished", _write_single_page_index, priority=900)
    app.add_css_file("prp3_print.css", media="print")
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
