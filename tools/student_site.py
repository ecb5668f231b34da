#!/usr/bin/env python3
"""Write the sources of the student site: a second Jupyter Book in ``_build/student-src``.

Usage::

    python -m tools.student_site [--out _build/student-src] [--seed N]
    jupyter-book build _build/student-src -W -n --keep-going --all     # (make student)

The folder gets

* the student edition of every chapter as MyST Markdown (tools/editions.py
  ``--format myst``): no solution, every check cell preceded by ``answer = ...``;
* the other pages of the book's _toc.yml except the instructors' page; the
  preface without its "For instructors" section (any ``##`` section whose title
  names instructors is dropped);
* a ``_toc.yml`` (the book's, without the instructors' page) and a ``_config.yml``
  (the book's, with ``prp3_edition: student``, absolute paths to the book's local
  extensions and vendored MathJax, and a title that says "student edition").
"""
from __future__ import annotations

import argparse
import re
import shutil
import sys
from pathlib import Path

import yaml

from . import editions

ROOT = editions.ROOT
DEFAULT_OUT = ROOT / "_build" / "student-src"
INSTRUCTOR_PAGES = {"book/instructors", "book/course-guide"}
_INSTRUCTOR_SECTION = re.compile(r"^## [^\n]*instructor[^\n]*\n.*?(?=^## |\Z)", re.M | re.S | re.I)


def without_instructors(text):
    """A page without its ``##`` sections about instructors."""
    return _INSTRUCTOR_SECTION.sub("", text).rstrip() + "\n"


def student_toc(toc):
    """The book's table of contents without the instructors' pages."""
    toc = yaml.safe_load(yaml.safe_dump(toc))
    for part in toc.get("parts", []):
        part["chapters"] = [c for c in part.get("chapters", []) if c.get("file") not in INSTRUCTOR_PAGES]
    toc["parts"] = [p for p in toc.get("parts", []) if p["chapters"]]
    return toc


def toc_files(toc):
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [c["file"] for c in part.get("chapters", [])]
    return files


def student_config(config, root):
    config = yaml.safe_load(yaml.safe_dump(config))
    config["title"] = f"{config.get('title', 'Book')} (student edition)"
    sphinx = config.setdefault("sphinx", {})
    sphinx["local_extensions"] = {name: str((root / path).resolve())
                                  for name, path in (sphinx.get("local_extensions") or {}).items()}
    cfg = sphinx.setdefault("config", {})
    cfg["prp3_edition"] = "student"
    cfg["prp3_root"] = str(root)
    cfg["html_static_path"] = [str((root / p).resolve()) for p in cfg.get("html_static_path", [])]
    return config


def write_site(out=DEFAULT_OUT, seed=None, root=ROOT):
    """Write the student site's sources into ``out`` (emptied first). Returns the problems found."""
    out, root = Path(out), Path(root)
    if out.exists():
        shutil.rmtree(out)
    (out / "book").mkdir(parents=True)
    book = root / "book"
    toc = student_toc(yaml.safe_load((root / "_toc.yml").read_text()))
    chapters = editions.book_chapters(book)
    _, problems = editions.write_edition(chapters, book, out / "book", "student", seed=seed, fmt="myst")
    chapter_files = {f"book/{p.stem}" for p in chapters}
    for page in toc_files(toc):
        if page in chapter_files:
            continue
        src = root / f"{page}.md"
        (out / src.relative_to(root)).write_text(without_instructors(src.read_text()))
    for item in book.iterdir():                       # the bibliography, images, data
        if item.suffix == ".md" or item.name in ("_ext", "__pycache__", ".ipynb_checkpoints"):
            continue
        dst = out / "book" / item.name
        shutil.copytree(item, dst) if item.is_dir() else shutil.copy2(item, dst)
    (out / "_toc.yml").write_text(yaml.safe_dump(toc, sort_keys=False))
    config = student_config(yaml.safe_load((root / "_config.yml").read_text()), root)
    (out / "_config.yml").write_text("# Written by tools/student_site.py from the book's _config.yml.\n"
                                     + yaml.safe_dump(config, sort_keys=False))
    return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--seed", default="", help="the seed of the exercises' own numbers (default: none)")
    args = ap.parse_args(argv)
    problems = write_site(args.out, int(args.seed) if args.seed.strip() else None)
    for problem in problems:
        print(f"error: {problem}", file=sys.stderr)
    print(f"student site sources in {args.out}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
