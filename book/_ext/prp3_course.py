"""Sphinx extension for the two sites of the book (reader and student editions).

* **Numbers of one's own**: ``myst_substitutions`` is filled from
  ``prp3lib.exercises.substitutions()`` for the seed in the environment variable
  ``PRP3_SEED`` (unset: the book's default numbers), so that a statement's
  ``{{ geometry_2__y_amp }}`` shows the seed's value.
* **Launch routes**: one setting, ``repository.url`` of _config.yml, drives the
  repository button and every launch button (tools/bookconfig.py). While it is
  empty there is no repository or launch button and the build says so once.
  When set (a GitHub URL), the Binder and JupyterHub buttons of the reader site
  open the chapter's MyST source on ``repository.branch`` (JupyterLab opens it as a
  notebook through jupytext, binder/ installs it), and Colab, which reads only
  .ipynb files, opens the reader notebook that the published site holds next to
  the page (branch ``prp3_pages_branch``, published from ``make pages``). The buttons of
  the student site open the student notebook of the published site,
  ``student/book/NN-x.ipynb`` on that branch; its first cell installs prp3lib. Binder builds
  the environment of ``repository.branch`` (the published branch has none) and nbgitpuller pulls
  the student notebooks into it; the JupyterHub links pull each edition into a folder of its own.
* **Download**: every chapter page links, at its top and in the download menu,
  to the notebook of its own edition (``prp3_edition``: "reader" or "student"),
  written by tools/editions.py next to the page (``book/NN-x.ipynb``).
"""
from __future__ import annotations

import importlib
import importlib.util
import os
import re
import sys
from pathlib import Path
from urllib.parse import urlencode

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.util import logging

logger = logging.getLogger(__name__)
_CHAPTER = re.compile(r"^book/\d\d-[\w-]+$")


def _root(app):
    return Path(app.config.prp3_root or app.confdir).resolve()


def _tools(app):
    """The project's ``tools`` package (of the book's root, wherever the build runs from)."""
    if "tools" not in sys.modules:
        init = _root(app) / "tools" / "__init__.py"
        spec = importlib.util.spec_from_file_location("tools", init, submodule_search_locations=[str(init.parent)])
        sys.modules["tools"] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(sys.modules["tools"])
    return importlib.import_module("tools.bookconfig"), importlib.import_module("tools.editions")


def _seed():
    text = os.environ.get("PRP3_SEED", "").strip()
    return int(text) if text else None


def _config_inited(app: Sphinx, config) -> None:
    from prp3lib.exercises import substitutions
    config.myst_substitutions = {**(config.myst_substitutions or {}), **substitutions(_seed())}
    bookconfig, _ = _tools(app)
    options = dict(config.html_theme_options or {})
    cfg = bookconfig.BookConfig(repository_url=str(options.get("repository_url") or "").strip(),
                                branch=str(options.get("repository_branch") or "main"),
                                site_url=str(config.html_baseurl or "").strip().rstrip("/"),
                                pages_branch=config.prp3_pages_branch)
    app.prp3_config = cfg  # read by the page handler and the notebook writer
    if not cfg.repository_url:
        options["use_repository_button"] = False
        options["launch_buttons"] = {}
        options.pop("repository_url", None)
        logger.info("prp3: repository.url is empty in _config.yml: no repository button and no launch "
                    "button (set it to the book's GitHub repository to show them)")
    else:
        options["use_repository_button"] = True
        options["repository_url"] = cfg.repository_url
        options["repository_branch"] = cfg.branch
        if cfg.github is None:
            options["launch_buttons"] = {}
            logger.info(f"prp3: {cfg.repository_url} is not a GitHub repository: no launch button")
    config.html_theme_options = options


def _use_executed(app: Sphinx, config) -> None:
    """With ``PRP3_EXECUTED`` (nbval's executed notebooks), show their outputs instead of executing again.

    The chapters' outputs go into a fresh jupyter-cache and myst-nb reads them from there
    (``execute_notebooks: cache``, for this build only); a chapter without its executed
    notebook, or whose code differs from it, is a warning (with -W, the build fails).
    """
    executed = os.environ.get("PRP3_EXECUTED", "").strip()
    if not executed:
        return
    _tools(app)
    execute = importlib.import_module("tools.execute")
    src = Path(app.srcdir)
    cache = src / "_build" / ".jupyter_cache_executed"
    chapters = sorted((src / "book").glob("[0-9][0-9]-*.md"))
    for problem in execute.prefill(cache, chapters, Path(executed).resolve(), config.myst_enable_extensions or ()):
        logger.warning(f"prp3: {problem}")
    config.nb_execution_mode = "cache"
    config.nb_execution_cache_path = str(cache)
    logger.info(f"prp3: {len(chapters)} chapters' outputs from {executed} (executed once by nbval)")


def launch_url(cfg, edition, kind, service, pagename):
    """The launch URL of ``pagename`` (``book/NN-x``) on ``service`` ("binder", "jupyterhub", "colab")."""
    org, repo = cfg.github
    if edition == "student":
        branch, path = cfg.pages_branch, f"student/{pagename}.ipynb"
    else:
        branch, path = cfg.branch, f"{pagename}.md"
    if kind == "colab":
        path = path if edition == "student" else f"{pagename}.ipynb"
        return f"{service}/github/{org}/{repo}/blob/{cfg.pages_branch}/{path}"
    # nbgitpuller pulls each edition's branch into a folder of its own (two branches in one clone fail)
    folder = f"{repo}-student" if edition == "student" else repo
    pull = urlencode({"repo": cfg.repository_url, "branch": branch, "targetpath": folder,
                      "urlpath": f"lab/tree/{folder}/{path}"}, safe="/")
    if kind == "binder" and edition == "student":
        # the published branch has no environment: Binder builds binder/ of repository.branch and
        # nbgitpuller (binder/requirements.txt) pulls the student notebooks into it
        return f"{service}/v2/gh/{org}/{repo}/{cfg.branch}?" + urlencode({"urlpath": f"git-pull?{pull}"})
    if kind == "binder":
        return f"{service}/v2/gh/{org}/{repo}/{branch}?urlpath=lab/tree/{path}"
    return f"{service}/hub/user-redirect/git-pull?{pull}"


def _walk(buttons):
    for b in buttons:
        yield b
        yield from _walk(b.get("buttons", []))


def _page_context(app, pagename, templatename, context, doctree) -> None:
    if not _CHAPTER.match(pagename) or "header_buttons" not in context:
        return
    edition = app.config.prp3_edition
    notebook = f"{pagename.rsplit('/', 1)[-1]}.ipynb"
    cfg = app.prp3_config
    launch = (app.config.html_theme_options or {}).get("launch_buttons") or {}
    services = {"Binder": ("binder", launch.get("binderhub_url", "")),
                "JupyterHub": ("jupyterhub", launch.get("jupyterhub_url", "")),
                "Colab": ("colab", launch.get("colab_url", ""))}
    for b in _walk(context["header_buttons"]):
        if b.get("label") == "download-buttons":
            b["buttons"] = [x for x in b["buttons"] if x.get("label") != "download-notebook-button"]
            b["buttons"].insert(0, {"type": "link", "url": notebook, "text": ".ipynb", "icon": "fas fa-code",
                                    "tooltip": f"Download the notebook ({edition} edition)",
                                    "label": "download-notebook-button"})
        if b.get("type") == "link" and b.get("text") in services and cfg.github:
            kind, service = services[b["text"]]
            b["url"] = launch_url(cfg, edition, kind, service.strip("/"), pagename)


def _download_link(app, doctree, docname) -> None:
    if not _CHAPTER.match(docname):
        return
    notebook = f"{docname.rsplit('/', 1)[-1]}.ipynb"
    html = (f'<p class="prp3-download"><a href="{notebook}" download>Download this chapter as a notebook</a> '
            f'({app.config.prp3_edition} edition, runs in JupyterLab, Colab or a JupyterHub).</p>')
    section = next(iter(doctree.findall(nodes.section)), None)
    raw = nodes.raw("", html, format="html")
    if section is not None:
        title = next(iter(section.findall(nodes.title)), None)
        section.insert(section.index(title) + 1 if title is not None else 0, raw)
    else:
        doctree.insert(0, raw)


def _write_notebooks(app, exception) -> None:
    if exception is not None or app.builder.format != "html":
        return
    _, editions = _tools(app)
    root = _root(app)
    chapters = editions.book_chapters(root / "book")
    written, problems = editions.write_edition(chapters, root / "book", Path(app.outdir) / "book",
                                               app.config.prp3_edition, seed=_seed(), config=app.prp3_config)
    for problem in problems:
        logger.warning(f"prp3: {problem}")
    logger.info(f"prp3: {len(written)} {app.config.prp3_edition} notebooks written next to the chapter pages")


def setup(app: Sphinx):
    app.add_config_value("prp3_edition", "reader", "html")
    app.add_config_value("prp3_root", "", "html")
    app.add_config_value("prp3_pages_branch", "gh-pages", "html")
    app.connect("config-inited", _config_inited)
    app.connect("config-inited", _use_executed)
    app.connect("doctree-resolved", _download_link)
    app.connect("html-page-context", _page_context, priority=510)
    app.connect("build-finished", _write_notebooks)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
