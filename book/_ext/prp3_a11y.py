"""Tiny Sphinx extension: make the theme's markup pass axe-core (WCAG 2.1 AA) on every page.

After the HTML is written (``build-finished``), every page of the output is
patched where the theme or an extension writes markup that axe-core reports as
a serious or critical violation:

* the search field's ``aria-label="Search"`` hides its visible text "Search
  Ctrl+K" from the accessible name (label-content-name-mismatch, WCAG 2.5.3):
  the label is dropped, the name then comes from the visible text;
* the colour-mode button's icons carry ``title`` texts ("Light", "Dark", ...)
  that differ from its label "Color mode": the label becomes a visually
  hidden text inside the button and the icons are marked ``aria-hidden="true"``;
* the summary of a folded cell (``hide-input``, ``hide-cell``) is labelled
  "Toggle hidden content" while it shows "Show code cell source": the label is
  dropped, the visible text names it;
* links inside admonitions (an exercise's tinted box) fall below the 4.5:1
  colour contrast: ``static/prp3_a11y.css`` darkens them (light theme);
* sphinxcontrib-bibtex's ``<div role="list" class="citation-list">`` holds
  ``doc-biblioentry`` children, not list items (aria-required-children, WCAG
  1.3.1): the role is dropped.

Loaded by ``prp3_offline`` (``app.setup_extension``), so _config.yml needs no
entry of its own. tests/test_browser.py runs axe-core on every page.
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from sphinx.application import Sphinx

_PATCHES = (
    # search field: drop the aria-label that differs from the visible text
    (re.compile(r'(<button class="btn search-button-field search-button__button[^"]*"[^>]*?)\s+aria-label="Search"'),
     r"\1"),
    # colour-mode button: its name becomes visible-to-screen-readers text, the icons decoration
    (re.compile(r'(<button class="btn btn-sm nav-link pst-navbar-icon theme-switch-button[^"]*"[^>]*?)'
                r'\s+aria-label="Color mode"([^>]*>)'),
     r'\1\2<span class="visually-hidden">Color mode</span>'),
    (re.compile(r'<i class="theme-switch ([^"]*)"(?![^>]*aria-hidden)'), r'<i aria-hidden="true" class="theme-switch \1"'),
    # folded cells: the summary's visible text is its name
    (re.compile(r'<summary aria-label="Toggle hidden content">'), "<summary>"),
    # bibliography: a list role whose children are not list items
    (re.compile(r'<div role="list" class="citation-list">'), '<div class="citation-list">'),
)


def patch_html(text: str) -> str:
    """Apply the accessibility patches to one page's HTML; returns the new text."""
    for pattern, repl in _PATCHES:
        text = pattern.sub(repl, text)
    return text


def _patch_outdir(app: Sphinx, exception: Exception | None) -> None:
    if exception is not None or app.builder.format != "html":
        return
    for path in Path(app.outdir).rglob("*.html"):
        if "_static" in path.parts:
            continue
        text = path.read_text(encoding="utf-8")
        new = patch_html(text)
        if new != text:
            path.write_text(new, encoding="utf-8")


def _add_static(app: Sphinx, config: Any) -> None:
    static = str(Path(__file__).resolve().parent / "static")
    if static not in config.html_static_path:
        config.html_static_path.append(static)


def setup(app: Sphinx) -> dict[str, Any]:
    app.connect("config-inited", _add_static)
    app.add_css_file("prp3_a11y.css")
    app.connect("build-finished", _patch_outdir)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
