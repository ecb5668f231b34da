"""Tiny Sphinx extension: keep the built book free of duplicate and CDN scripts.

* jupyter-book 1.0.4 + Sphinx 7.4 emit some inline scripts twice (e.g. the
  sphinx-thebe ``const THEBE_JS_URL = ...`` line), which throws
  "Identifier 'THEBE_JS_URL' has already been declared" in the browser.
  Scripts with the same file name and attributes are kept once.
* matplotlib's ``Animation.to_jshtml()`` output links Font Awesome 4 from a
  CDN (``<link rel="stylesheet" href="https://maxcdn.bootstrapcdn.com/...">``).
  That tag is removed from raw HTML cell outputs; the theme's local Font
  Awesome draws the animation's ``<i class="fa fa-...">`` buttons instead.
* When thebe is off (``launch_buttons.thebe`` is not true, the default here),
  sphinx-thebe's loader and its CDN URL are dropped from every page: the book
  never refers to a CDN script.

Enabled from _config.yml (``sphinx.local_extensions``).
"""
from __future__ import annotations

import re
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx

# <link ... href="https://.../font-awesome....css" ...> (as written by matplotlib)
_CDN_FONT_AWESOME = re.compile(
    r"<link\b[^>]*\bhref=[\"'](?:https?:)?//[^\"']*font-?awesome[^\"']*[\"'][^>]*>\s*",
    re.IGNORECASE,
)


def _strip_cdn_links(app: Sphinx, doctree: nodes.document, docname: str) -> None:
    for node in list(doctree.findall(nodes.raw)):
        if "html" not in node.get("format", "").split():
            continue
        text = node.astext()
        cleaned = _CDN_FONT_AWESOME.sub("", text)
        if cleaned != text:
            node.replace_self(nodes.raw(cleaned, cleaned, **{
                k: v for k, v in node.attributes.items() if k in ("format", "classes")
            }))


def _thebe_enabled(app: Sphinx) -> bool:
    options = getattr(app.config, "html_theme_options", {}) or {}
    return (options.get("launch_buttons") or {}).get("thebe") is True


def _clean_scripts(app: Sphinx, pagename: str, templatename: str,
                   context: dict[str, Any], doctree: Any) -> None:
    files = context.get("script_files")
    if not files:
        return
    drop_thebe = not _thebe_enabled(app)
    seen: set[tuple] = set()
    kept = []
    for js in files:
        filename = str(getattr(js, "filename", js) or "")
        attributes = dict(getattr(js, "attributes", {}) or {})
        key = (filename, tuple(sorted((k, str(v)) for k, v in attributes.items())))
        if key in seen:
            continue
        seen.add(key)
        body = str(attributes.get("body", ""))
        if drop_thebe and (filename.endswith("sphinx-thebe.js") or "THEBE_JS_URL" in body):
            continue
        kept.append(js)
    files[:] = kept


def setup(app: Sphinx) -> dict[str, Any]:
    # the accessibility patches of the theme's markup (book/_ext/prp3_a11y.py)
    app.setup_extension("prp3_a11y")
    # late priority: after the themes and extensions have added their scripts
    app.connect("doctree-resolved", _strip_cdn_links)
    app.connect("html-page-context", _clean_scripts, priority=900)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
