"""Answer checkers for the book's exercises.

A student calls :func:`check` with the exercise's label and an answer; it
says right or wrong, with a hint (tolerance, units, the usual mistake). The
reference answers are computed by prp3lib when asked, so that they follow the
robot's defaults.

Each chapter's exercises live in a module of this package named after the
chapter (``ch03_geometry.py`` holds the checkers of ``book/03-geometry.md``),
which calls :func:`register` at import time. Every registered label is an
exercise of the book (``tests/test_chapter_structure.py``).

Examples
--------
>>> fb = check("robot-1", 3)        # Gruebler's count of chapter 1
>>> fb.ok
True
>>> check("robot-1", 0).ok
False
"""

from __future__ import annotations

import importlib
import math
import pkgutil
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

__all__ = ["Exercise", "Feedback", "register", "check", "exercises", "reference"]

_REGISTRY: dict[str, "Exercise"] = {}
_LOADED = False


@dataclass
class Exercise:
    """An exercise with a numeric (scalar or array) answer.

    Parameters
    ----------
    label : str
        The label used in the book (``ex-geometry-1`` -> ``"geometry-1"``).
    reference : callable
        ``reference() -> float or ndarray``, the right answer, computed with prp3lib.
    unit : str
        Unit of the answer, shown in every message.
    rtol, atol : float
        Tolerances: ``|answer - ref| <= atol + rtol |ref|`` elementwise.
    hint : str
        Shown when the answer is wrong.
    mistakes : list of (callable, str)
        Known wrong answers ``f() -> value`` with a targeted hint each.
    """

    label: str
    reference: Callable[[], object]
    unit: str = ""
    rtol: float = 1e-3
    atol: float = 0.0
    hint: str = ""
    mistakes: list = field(default_factory=list)


@dataclass
class Feedback:
    """The verdict of :func:`check`; ``ok`` is True for a right answer."""

    ok: bool
    message: str

    def __bool__(self):
        return self.ok

    def __repr__(self):
        return ("Correct. " if self.ok else "Not yet. ") + self.message

    def _repr_html_(self):
        colour = "#1b7a1b" if self.ok else "#b00020"
        mark = "&#10004; Correct." if self.ok else "&#10008; Not yet."
        import html
        return f'<p style="color:{colour}"><b>{mark}</b> {html.escape(self.message)}</p>'


def register(ex: Exercise) -> Exercise:
    """Add an exercise to the registry (labels must be unique)."""
    if ex.label in _REGISTRY:
        raise ValueError(f"exercise {ex.label!r} registered twice")
    _REGISTRY[ex.label] = ex
    return ex


def _load_all():
    global _LOADED
    if not _LOADED:
        for mod in pkgutil.iter_modules(__path__):
            importlib.import_module(f"{__name__}.{mod.name}")
        _LOADED = True


def exercises():
    """All registered exercise labels, sorted.

    Examples
    --------
    >>> "geometry-1" in exercises()
    True
    """
    _load_all()
    return sorted(_REGISTRY)


def reference(label):
    """The reference answer of an exercise (for instructors and tests)."""
    _load_all()
    return np.asarray(_REGISTRY[label].reference(), dtype=float)


def _close(a, b, ex):
    return bool(np.all(np.abs(a - b) <= ex.atol + ex.rtol * np.abs(b)))


def check(label, answer) -> Feedback:
    """Check an answer; never raises for a malformed answer, it says what is wrong instead.

    Parameters
    ----------
    label : str
        Exercise label, e.g. ``"geometry-1"``.
    answer : float or array_like

    Returns
    -------
    Feedback
    """
    _load_all()
    if label not in _REGISTRY:
        import difflib
        key = str(label).strip().lower()
        near = [k for k in _REGISTRY if k.lower() == key] or \
            difflib.get_close_matches(key, list(_REGISTRY), n=3)
        hint = f"did you mean {' or '.join(repr(k) for k in near)}? " if near else ""
        raise KeyError(f"no exercise {label!r}; {hint}known: {', '.join(sorted(_REGISTRY))}")
    ex = _REGISTRY[label]
    unit = f" {ex.unit}" if ex.unit else ""
    if answer is None or answer is Ellipsis:
        return Feedback(False, "No answer yet: replace ... with your result.")
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return Feedback(False, f"The answer must be a number or an array of numbers, got {type(answer).__name__}.")
    ref = np.asarray(ex.reference(), dtype=float)
    if a.shape != ref.shape:
        if a.size == ref.size:
            a = a.reshape(ref.shape)
        else:
            return Feedback(False, f"Expected shape {ref.shape}, got {a.shape}.")
    if not np.all(np.isfinite(a)):
        return Feedback(False, "The answer contains NaN or infinity.")
    tol = f"relative tolerance {ex.rtol:g}" + (f", absolute {ex.atol:g}{unit}" if ex.atol else "")
    if _close(a, ref, ex):
        return Feedback(True, f"Within {tol}.")
    for wrong, why in ex.mistakes:
        if _close(a, np.asarray(wrong(), dtype=float), ex):
            return Feedback(False, why)
    if ref.ndim == 0 and ref != 0 and math.isclose(abs(float(a)), abs(float(ref)), rel_tol=ex.rtol):
        return Feedback(False, "Check the sign (direction convention). " + ex.hint)
    if ref.ndim == 0 and ref != 0:
        for factor, name in ((1e3, "mm"), (1e-3, "km or kN"), (180 / math.pi, "degrees")):
            if math.isclose(float(a), float(ref) * factor, rel_tol=ex.rtol):
                return Feedback(False, f"Looks like a unit slip ({name}?): answer in{unit}. " + ex.hint)
    return Feedback(False, f"Not within {tol}; answer in{unit}. {ex.hint}".strip())
