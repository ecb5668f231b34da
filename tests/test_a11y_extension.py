"""The accessibility patches of book/_ext/prp3_a11y.py, on the theme's markup as written."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "book" / "_ext"))

from prp3_a11y import patch_html  # noqa: E402

SEARCH = ('<button class="btn search-button-field search-button__button pst-js-only" title="Search" '
          'aria-label="Search" data-bs-placement="bottom" data-bs-toggle="tooltip">')
THEME = ('<button class="btn btn-sm nav-link pst-navbar-icon theme-switch-button pst-js-only" '
         'aria-label="Color mode" data-bs-title="Color mode">'
         '<i class="theme-switch fa-solid fa-sun fa-lg" data-mode="light" title="Light"></i>')


def test_patches_apply_and_are_idempotent():
    page = "\n".join([SEARCH, THEME, '<summary aria-label="Toggle hidden content">',
                      '<div role="list" class="citation-list">'])
    out = patch_html(page)
    assert 'aria-label="Search"' not in out and 'title="Search"' in out
    assert '<i aria-hidden="true" class="theme-switch fa-solid' in out
    assert 'aria-label="Color mode"' not in out and '<span class="visually-hidden">Color mode</span>' in out
    assert "<summary>" in out and 'role="list"' not in out
    assert patch_html(out) == out


def test_other_markup_is_left_alone():
    other = '<button class="btn btn-sm search-button" aria-label="Search"><i class="fa"></i></button>'
    assert patch_html(other) == other
