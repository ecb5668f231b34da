"""The few settings of _config.yml that the build tools share (one place to read them).

* ``repository.url`` (empty by default) drives the repository button, every launch
  button and the install cell of the notebook editions; ``repository.branch``
  (default ``main``) is the branch they name.
* ``html.baseurl`` (empty by default) is the address of the published reader site;
  the notebook editions link the appendices there, or show them as plain text.
* ``sphinx.config.prp3_pages_branch`` (default ``gh-pages``) is the branch the sites are published on
  (``make pages``); Colab and the student site's launch buttons open the published
  notebooks from there.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "_config.yml"
_GITHUB = re.compile(r"^https://github\.com/(?P<org>[\w.-]+)/(?P<repo>[\w.-]+?)(?:\.git)?/?$")


@dataclass(frozen=True)
class BookConfig:
    repository_url: str = ""
    branch: str = "main"
    site_url: str = ""
    pages_branch: str = "gh-pages"

    @property
    def github(self):
        """``(org, repo)`` of a GitHub repository URL, else None."""
        m = _GITHUB.match(self.repository_url)
        return (m.group("org"), m.group("repo")) if m else None

    def pip_source(self):
        """The pip requirement that installs prp3lib from the repository ('' when unset)."""
        if not self.repository_url:
            return ""
        url = self.repository_url.rstrip("/")
        return f"prp3lib[plot] @ git+{url}{'' if url.endswith('.git') else '.git'}@{self.branch}"

    def release_source(self, version):
        """The pip requirement of prp3lib at release ``version`` ('' when the repository is unset).

        For a GitHub repository, the student kit's wheel (no reference answers) attached to the
        release ``v{version}`` (``make release`` writes it); else the library at the tag.
        """
        if not self.repository_url:
            return ""
        extras = "prp3lib[plot,dynamics]"
        if self.github:
            org, repo = self.github
            wheel = f"prp3lib-{version}-py3-none-any.whl"
            return f"{extras} @ https://github.com/{org}/{repo}/releases/download/v{version}/{wheel}"
        url = self.repository_url.rstrip("/")
        return f"{extras} @ git+{url}{'' if url.endswith('.git') else '.git'}@v{version}"


def version(root=ROOT):
    """The version of the book and of prp3lib: ``project.version`` of pyproject.toml."""
    import tomllib
    return tomllib.loads((Path(root) / "pyproject.toml").read_text())["project"]["version"]


def load(path=CONFIG) -> BookConfig:
    """Read the shared settings from a _config.yml (missing keys take their defaults)."""
    data = yaml.safe_load(Path(path).read_text()) or {}
    repo = data.get("repository") or {}
    html = data.get("html") or {}
    prp3 = ((data.get("sphinx") or {}).get("config") or {})
    url = str(repo.get("url") or "").strip()
    if url and not re.match(r"^https?://", url):
        raise ValueError(f"{path}: repository.url must be an http(s) URL or empty, got {url!r}")
    return BookConfig(repository_url=url, branch=str(repo.get("branch") or "main"),
                      site_url=str(html.get("baseurl") or "").strip().rstrip("/"),
                      pages_branch=str(prp3.get("prp3_pages_branch") or "gh-pages"))
