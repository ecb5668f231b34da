"""Launch routes: one setting, repository.url, drives the repository button and every launch button.

Builds a one-chapter book (book/01-robot.md, not executed) with the book's _config.yml and
extensions, three times: with a test repository URL (reader and student editions) and with
none. Marked ``coursework`` (three small Sphinx builds, about a minute).
"""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

import pytest
import yaml
from bs4 import BeautifulSoup

ROOT = Path(__file__).resolve().parent.parent
JB = Path(sys.executable).with_name("jupyter-book")
REPO = "https://github.com/test-org/test-book"
HUB = "https://hub.test.org"
PAGE = "book/01-robot"
pytestmark = pytest.mark.coursework


def build(tmp, url, edition="reader"):
    src = tmp / f"{edition}-{'url' if url else 'none'}"
    (src / "book").mkdir(parents=True)
    shutil.copy2(ROOT / f"{PAGE}.md", src / f"{PAGE}.md")
    shutil.copy2(ROOT / "book" / "references.bib", src / "book" / "references.bib")
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    config["repository"]["url"] = url
    config["launch_buttons"]["jupyterhub_url"] = HUB
    config["execute"]["execute_notebooks"] = "off"
    sphinx = config["sphinx"]
    sphinx["local_extensions"] = {k: str(ROOT / v) for k, v in sphinx["local_extensions"].items()}
    sphinx["config"].update(prp3_edition=edition, prp3_root=str(ROOT), html_static_path=[])
    (src / "_config.yml").write_text(yaml.safe_dump(config))
    (src / "_toc.yml").write_text(yaml.safe_dump({"format": "jb-book", "root": PAGE}))
    res = subprocess.run([str(JB), "build", str(src)], capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    html = src / "_build" / "html"
    soup = BeautifulSoup((html / f"{PAGE}.html").read_text(), "html.parser")
    links = {a.get("title", "").removeprefix("Launch on ").strip(): a["href"]
             for a in soup.find_all("a", href=True) if (a.get("title") or "").startswith("Launch on")}
    repo = [a["href"] for a in soup.find_all("a", href=True) if a.get("title") == "Source repository"]
    return res.stdout + res.stderr, html, links, repo


def test_unset_url_no_button_one_notice(tmp_path):
    log, html, links, repo = build(tmp_path, "")
    assert links == {} and repo == []
    assert "launch-buttons" not in (html / f"{PAGE}.html").read_text()
    assert log.count("repository.url is empty") == 1
    nb = (html / "book" / "01-robot.ipynb").read_text()
    assert "ModuleNotFoundError" in nb              # the install cell says what to do instead


def test_reader_site_links(tmp_path):
    log, html, links, repo = build(tmp_path, REPO)
    assert "repository.url is empty" not in log
    assert repo == [REPO]
    assert sorted(links) == ["Binder", "Colab", "JupyterHub"]
    assert links["Binder"] == f"https://mybinder.org/v2/gh/test-org/test-book/main?urlpath=lab/tree/{PAGE}.md"
    assert links["Colab"] == f"https://colab.research.google.com/github/test-org/test-book/blob/gh-pages/{PAGE}.ipynb"
    hub = urlsplit(links["JupyterHub"])
    assert f"{hub.scheme}://{hub.netloc}{hub.path}" == f"{HUB}/hub/user-redirect/git-pull"
    assert parse_qs(hub.query) == {"repo": [REPO], "branch": ["main"], "targetpath": ["test-book"],
                                   "urlpath": [f"lab/tree/test-book/{PAGE}.md"]}
    # the paths they name: the chapter's source in the repository, the notebook the site publishes
    assert (ROOT / f"{PAGE}.md").is_file()
    assert (html / f"{PAGE}.ipynb").is_file()
    nb = (html / f"{PAGE}.ipynb").read_text()
    assert "git+https://github.com/test-org/test-book.git@main" in nb     # the install cell's source


def test_student_site_links(tmp_path):
    _, html, links, repo = build(tmp_path, REPO, edition="student")
    assert repo == [REPO]
    path = f"student/{PAGE}.ipynb"                   # the student notebook on the published site
    pull = {"repo": [REPO], "branch": ["gh-pages"], "targetpath": ["test-book-student"],
            "urlpath": [f"lab/tree/test-book-student/{path}"]}
    # Binder builds the branch that has binder/ (main), nbgitpuller pulls the published notebooks
    binder = urlsplit(links["Binder"])
    assert f"{binder.scheme}://{binder.netloc}{binder.path}" == "https://mybinder.org/v2/gh/test-org/test-book/main"
    urlpath = parse_qs(binder.query)["urlpath"][0]
    assert urlpath.startswith("git-pull?") and parse_qs(urlpath.removeprefix("git-pull?")) == pull
    assert links["Colab"] == f"https://colab.research.google.com/github/test-org/test-book/blob/gh-pages/{path}"
    assert parse_qs(urlsplit(links["JupyterHub"]).query) == pull
    # the student notebook's first cell installs the student kit's wheel of the release, not main
    nb = json.loads((html / f"{PAGE}.ipynb").read_text())
    install = "".join(nb["cells"][0]["source"])
    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert (f"https://github.com/test-org/test-book/releases/download/v{version}/"
            f"prp3lib-{version}-py3-none-any.whl") in install
    assert "git+" not in install and "@main" not in install
    # make pages copies the student site under student/: the notebook is there
    assert (html / path.removeprefix("student/")).is_file()
    assert '"prp3_edition": "student"' in (html / f"{PAGE}.ipynb").read_text()


def _launch_module():
    import importlib.util
    spec = importlib.util.spec_from_file_location("prp3_course", ROOT / "book" / "_ext" / "prp3_course.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_hub_link_is_distinct_and_names_its_chapter():
    """Every chapter's JupyterHub link, in both editions: no two alike, each edition in a folder of its own.

    (A real hub follows them in tests/test_hub.py.)
    """
    from tools import bookconfig
    cfg = bookconfig.BookConfig(repository_url=REPO)
    launch_url = _launch_module().launch_url
    chapters = sorted(p.stem for p in (ROOT / "book").glob("[0-9][0-9]-*.md"))
    links, folders = {}, {}
    for edition, branch in (("reader", "main"), ("student", "gh-pages")):
        for stem in chapters:
            link = launch_url(cfg, edition, "jupyterhub", HUB, f"book/{stem}")
            query = parse_qs(urlsplit(link).query)
            assert query["branch"] == [branch] and query["repo"] == [REPO]
            folder = query["targetpath"][0]
            folders.setdefault(branch, set()).add(folder)
            opened = query["urlpath"][0]
            assert opened.startswith(f"lab/tree/{folder}/") and opened.rsplit("/", 1)[1].startswith(stem + ".")
            links[(edition, stem)] = link
    assert len(set(links.values())) == len(links) == 2 * len(chapters)
    # one folder per branch: nbgitpuller cannot pull two branches into one clone
    assert all(len(f) == 1 for f in folders.values()) and folders["main"] != folders["gh-pages"]
