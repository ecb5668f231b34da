"""Answer checkers for the book's exercises.

A student calls :func:`check` with the exercise's label and an answer; it says
right or wrong, with a hint (the idea to use, units, the usual mistake). The
reference answers are computed by prp3lib when asked, so that they follow the
robot's defaults and the student's own numbers.

Each chapter's exercises live in a module of this package named after the
chapter (``ch03_geometry.py`` holds the checkers of ``book/03-geometry.md``),
which calls :func:`register` at import time. Every registered label is an
exercise of the book (``tests/test_chapter_structure.py``).

Numbers of one's own: an exercise may declare parameters (:class:`Param`),
drawn on a grid from a seed. The seed is global (:func:`set_seed`, or the
environment variable ``PRP3_SEED`` read at first use); ``None``, the default,
gives every parameter its default value, the numbers of the reader edition.
A statement shows the values with MyST substitutions named by
:func:`substitutions` and a worked solution reads them with :func:`values`.

The acceptance rule (:meth:`Exercise.accepts`): unless an exercise sets its
own ``rtol``/``atol``, every element of the answer may differ from the
reference by one unit in the reference element's third significant figure,
and by no less than one unit in the fourth significant figure of the largest
element (the floor that lets a near-zero component of an array pass when the
student rounds it). An answer rounded to three significant figures is thus
accepted and one 3 % off is refused. An exercise whose answer is quantised (a
slider step, a sample spacing) gives ``resolution``: the tolerance then stays
below half of it, so that the neighbouring value is refused.

Examples
--------
>>> fb = check("geometry-2", -0.15)     # how far down G can go, chapter 3
>>> fb.ok
True
>>> check("geometry-2", -0.14).ok
False
>>> check("geometry-2", "-0.15").message[:34]
"The answer '-0.15' is text (a str)"
>>> check("GEOMETRY-2", -0.15).message
"No exercise 'GEOMETRY-2'. Did you mean 'geometry-2'?"
>>> values("robot-1"), values("robot-1", seed=3) == values("robot-1", seed=3)
({'locked': 2}, True)
"""

from __future__ import annotations

import difflib
import html
import importlib
import math
import numbers
import os
import pkgutil
import zlib
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

__all__ = ["Param", "Exercise", "Feedback", "register", "check", "exercises", "get", "reference",
           "values", "substitutions", "set_seed", "get_seed"]

_REGISTRY: dict[str, "Exercise"] = {}
_LOADED = False
_UNSET = object()
_SEED = _UNSET
KINDS = ("numeric", "written")
#: The slips tried on a wrong scalar or array answer: (factor, what it looks like).
_UNIT_SLIPS = ((1e3, "millimetres instead of metres, or N instead of kN"),
               (1e-3, "kilometres or kN instead of metres or N"),
               (180.0 / math.pi, "degrees instead of radians"),
               (math.pi / 180.0, "radians instead of degrees"))


# ------------------------------------------------------------------ parameters
@dataclass(frozen=True)
class Param:
    """A parameter of an exercise, drawn on the grid ``low, low + step, ..., high``.

    Parameters
    ----------
    low, high : float
        The range (both on the grid).
    default : float
        The value of the reader edition (seed None), on the grid.
    step : float
        The grid spacing; it also sets how the value is written in a statement
        (as many decimals as ``step`` has).

    Examples
    --------
    >>> p = Param(0.010, 0.040, 0.025, 0.005)
    >>> p.grid()
    [0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04]
    >>> p.format(0.025)
    '0.025'
    """

    low: float
    high: float
    default: float
    step: float

    def __post_init__(self):
        for name in ("low", "high", "default", "step"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
                raise TypeError(f"Param.{name} must be a finite real number, got {v!r}")
        if self.step <= 0:
            raise ValueError(f"Param.step must be positive, got {self.step!r}")
        if not self.low <= self.default <= self.high:
            raise ValueError(f"Param.default {self.default!r} is outside [{self.low!r}, {self.high!r}]")
        for name in ("high", "default"):
            k = (getattr(self, name) - self.low) / self.step
            if abs(k - round(k)) > 1e-9:
                raise ValueError(f"Param.{name} {getattr(self, name)!r} is not on the grid "
                                 f"{self.low!r} + k * {self.step!r}")

    @property
    def decimals(self) -> int:
        """Decimals of ``step`` (0 for an integer step)."""
        text = f"{self.step:.12f}".rstrip("0")
        return len(text.split(".")[1])

    def grid(self) -> list:
        """Every value the parameter can take."""
        n = int(round((self.high - self.low) / self.step))
        return [round(self.low + k * self.step, self.decimals + 3) for k in range(n + 1)]

    def format(self, value) -> str:
        """The value as a statement shows it (with the decimals of ``step``)."""
        return f"{value:.{self.decimals}f}"


# ------------------------------------------------------------------ exercises
@dataclass
class Exercise:
    """An exercise of the book and what its checker needs.

    Parameters
    ----------
    label : str
        The label used in the book (``ex-geometry-1`` -> ``"geometry-1"``).
    reference : callable
        ``reference(**params) -> float or ndarray``, the right answer computed with
        prp3lib, taking the exercise's parameter values as keyword arguments (none
        when ``params`` is None). For a written exercise it may be None.
    unit : str
        Unit of the answer, shown in every message.
    rtol, atol : float or None
        Tolerances ``|answer - ref| <= atol + rtol |ref|`` elementwise. None (both):
        the three-significant-figure rule of the module docstring. If only one is
        given the other is 0.
    hint : str
        Shown when the answer is wrong: the idea to use, never the solution's code.
    mistakes : sequence of (callable, str)
        Known wrong answers ``f(**params) -> value`` with a targeted hint each.
    params : dict of str to Param, optional
        The exercise's own numbers.
    kind : {"numeric", "written"}
        "numeric" answers are checked; "written" ones are compared with the model
        answer of the folded solution and graded by the instructor.
    resolution : float, optional
        The spacing of the values the answer can take (a slider step, a sample
        spacing); the tolerance is kept below half of it.
    """

    label: str
    reference: Callable | None = None
    unit: str = ""
    rtol: float | None = None
    atol: float | None = None
    hint: str = ""
    mistakes: tuple = ()
    params: dict | None = None
    kind: str = "numeric"
    resolution: float | None = None

    def __post_init__(self):
        if not isinstance(self.label, str) or not self.label or self.label != self.label.strip().lower():
            raise ValueError(f"exercise label must be a lower-case string like 'geometry-1', got {self.label!r}")
        if self.kind not in KINDS:
            raise ValueError(f"exercise {self.label!r}: kind must be one of {KINDS}, got {self.kind!r}")
        if self.kind == "numeric" and not callable(self.reference):
            raise TypeError(f"exercise {self.label!r}: a numeric exercise needs a callable reference")
        self.mistakes = tuple(self.mistakes)
        for m in self.mistakes:
            if len(m) != 2 or not callable(m[0]) or not isinstance(m[1], str):
                raise TypeError(f"exercise {self.label!r}: a mistake is a pair (callable, hint), got {m!r}")
        self.params = dict(self.params or {})
        for name, p in self.params.items():
            if not isinstance(p, Param) or not name.isidentifier():
                raise TypeError(f"exercise {self.label!r}: parameter {name!r} must be a Param "
                                f"with an identifier as name")
        for name in ("rtol", "atol", "resolution"):
            v = getattr(self, name)
            if v is not None and not (isinstance(v, numbers.Real) and math.isfinite(v) and v >= 0):
                raise ValueError(f"exercise {self.label!r}: {name} must be a non-negative number, got {v!r}")
        if self.rtol is not None and self.rtol >= 0.03:
            raise ValueError(f"exercise {self.label!r}: rtol {self.rtol} would accept an answer 3 % off")

    # -- the rule
    def tolerance(self, ref) -> np.ndarray:
        """The allowed deviation of each element of an answer from ``ref`` (same shape)."""
        ref = np.asarray(ref, dtype=float)
        mag = np.abs(ref)
        if self.rtol is None and self.atol is None:
            scale = float(mag.max()) if mag.size else 0.0
            with np.errstate(divide="ignore"):
                unit3 = np.where(mag > 0, 10.0 ** (np.floor(np.log10(np.where(mag > 0, mag, 1.0))) - 2), 0.0)
            floor = 10.0 ** (math.floor(math.log10(scale)) - 3) if scale > 0 else 1e-12
            tol = np.maximum(unit3, floor)
        else:
            tol = (self.atol or 0.0) + (self.rtol or 0.0) * mag
        if self.resolution:
            tol = np.minimum(tol, 0.45 * self.resolution)
        return np.broadcast_to(tol, ref.shape).astype(float)

    def accepts(self, answer, ref) -> bool:
        """True if ``answer`` (float array, ``ref``'s shape) is within the tolerance of ``ref``."""
        a, r = np.asarray(answer, dtype=float), np.asarray(ref, dtype=float)
        if a.shape != r.shape or not np.all(np.isfinite(a)):
            return False
        return bool(np.all(np.abs(a - r) <= self.tolerance(r)))

    def describe_tolerance(self) -> str:
        """The rule in words, for messages."""
        if self.rtol is None and self.atol is None:
            text = "three significant figures"
        else:
            parts = [f"relative {self.rtol:g}" if self.rtol else "", f"absolute {self.atol:g}" if self.atol else ""]
            text = "tolerance " + ", ".join(p for p in parts if p)
        if self.resolution:
            text += f", less than half of the step {self.resolution:g}"
        return text


@dataclass
class Feedback:
    """The verdict of :func:`check`.

    ``ok`` is True for a right answer, False for a wrong or malformed one, and
    None for a written answer (graded by the instructor).
    """

    ok: bool | None
    message: str

    def __bool__(self):
        return self.ok is True

    def __repr__(self):
        head = {True: "Correct. ", False: "Not yet. ", None: ""}[self.ok]
        return head + self.message

    def _repr_html_(self):
        colour, mark = {True: ("#1b7a1b", "&#10004; Correct."), False: ("#b00020", "&#10008; Not yet."),
                        None: ("#1a4f8b", "&#9998; Written answer.")}[self.ok]
        return f'<p style="color:{colour}"><b>{mark}</b> {html.escape(self.message)}</p>'


# ------------------------------------------------------------------ registry
def register(ex: Exercise) -> Exercise:
    """Add an exercise to the registry (labels must be unique)."""
    if not isinstance(ex, Exercise):
        raise TypeError(f"register takes an Exercise, got {type(ex).__name__}")
    if ex.label in _REGISTRY:
        raise ValueError(f"exercise {ex.label!r} registered twice")
    _REGISTRY[ex.label] = ex
    return ex


def _load_all():
    global _LOADED
    if not _LOADED:
        _LOADED = True
        for mod in pkgutil.iter_modules(__path__):
            importlib.import_module(f"{__name__}.{mod.name}")


def exercises():
    """All registered exercise labels, sorted.

    Examples
    --------
    >>> "geometry-1" in exercises()
    True
    """
    _load_all()
    return sorted(_REGISTRY)


def _closest(label):
    key = str(label).strip().lower()
    key = key[3:] if key.startswith("ex-") else key
    if key in _REGISTRY:
        return key
    close = difflib.get_close_matches(key, list(_REGISTRY), n=1, cutoff=0.6)
    return close[0] if close else None


def _unknown(label):
    near = _closest(label)
    return f"No exercise {label!r}." + (f" Did you mean {near!r}?" if near else
                                         " The labels are the ex-... names of the statements.")


def get(label) -> Exercise:
    """The registered exercise ``label`` (KeyError naming the closest label if unknown)."""
    _load_all()
    if not isinstance(label, str) or label not in _REGISTRY:
        raise KeyError(_unknown(label))
    return _REGISTRY[label]


# ------------------------------------------------------------------ seeds
def _parse_seed(seed, where="seed"):
    if seed is None:
        return None
    if isinstance(seed, str):
        text = seed.strip()
        if text.lower() in ("", "none", "default"):
            return None
        try:
            seed = int(text)
        except ValueError:
            raise ValueError(f"{where} must be a non-negative integer or empty, got {seed!r}") from None
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
        raise ValueError(f"{where} must be a non-negative integer or None, got {seed!r}")
    return int(seed)


def set_seed(seed):
    """Set the global seed of the exercises' own numbers (None: the book's default numbers).

    Examples
    --------
    >>> set_seed(7); get_seed()
    7
    >>> set_seed(None)
    """
    global _SEED
    _SEED = _parse_seed(seed)


def get_seed():
    """The global seed; at first use it is read from the environment variable ``PRP3_SEED``."""
    global _SEED
    if _SEED is _UNSET:
        _SEED = _parse_seed(os.environ.get("PRP3_SEED"), "PRP3_SEED")
    return _SEED


def values(label, seed=None) -> dict:
    """The parameter values of exercise ``label`` for a seed.

    ``seed=None`` uses the global seed (:func:`get_seed`); when that is None too,
    every parameter takes its default. A seed draws each parameter uniformly on
    its grid, independently of the other exercises and parameters.

    Examples
    --------
    >>> values("geometry-2")
    {}
    >>> values("geometry-1")
    {'y_amp': 0.02, 't': 2.0}
    """
    ex = get(label)
    seed = _parse_seed(seed) if seed is not None else get_seed()
    out = {}
    for name, p in ex.params.items():
        if seed is None:
            out[name] = p.default
        else:
            rng = np.random.default_rng([seed, zlib.crc32(label.encode()), zlib.crc32(name.encode())])
            grid = p.grid()
            out[name] = grid[int(rng.integers(len(grid)))]
    return out


def substitutions(seed=None) -> dict:
    """The MyST substitutions of every parameter: ``{"geometry_2__y_amp": "0.025", ...}``.

    The key is the label with '-' -> '_', then '__', then the parameter's name;
    the value is formatted as a statement shows it.
    """
    _load_all()
    out = {}
    for label in sorted(_REGISTRY):
        ex = _REGISTRY[label]
        for name, v in values(label, seed).items():
            out[f"{label.replace('-', '_')}__{name}"] = ex.params[name].format(v)
    return out


def reference(label, seed=None):
    """The reference answer of an exercise (instructors, tests and build tools only).

    A float array for a numeric exercise; for a written one, whatever its
    reference gives (None if it has none): its model answer is in the book.
    """
    ex = get(label)
    if ex.reference is None:
        return None
    value = ex.reference(**values(label, seed))
    return value if ex.kind == "written" else np.asarray(value, dtype=float)


# ------------------------------------------------------------------ checking
def _as_numbers(answer):
    """``(array, None)`` for a real finite numeric answer, else ``(None, why)``."""
    if answer is None or answer is Ellipsis:
        return None, "No answer yet: replace ... with your result."
    if isinstance(answer, (str, bytes)):
        return None, (f"The answer {answer!r} is text (a {type(answer).__name__}), not a number: "
                      "write the number without quotes.")
    try:
        arr = np.asarray(answer, dtype=object)
    except Exception:                       # ragged nesting and exotic objects
        return None, "The answer must be a number or a list/array of numbers of one shape."
    if arr.dtype == object and arr.ndim and any(isinstance(x, (list, tuple, np.ndarray)) for x in arr.flat):
        return None, "The answer must be a number or a list/array of numbers of one shape."
    out = np.empty(arr.shape, dtype=float)
    for idx, x in np.ndenumerate(arr):
        if isinstance(x, (bool, np.bool_)):
            return None, "True/False is not a number: give the numerical value."
        if isinstance(x, (str, bytes)):
            return None, f"{x!r} is text, not a number: write the number without quotes."
        if isinstance(x, (complex, np.complexfloating)):
            return None, ("The answer is complex; the answer is real (a complex value usually "
                          "means a square root of a negative number: the pose is out of reach).")
        if not isinstance(x, (numbers.Real, np.number)):
            return None, f"The answer must be a number or an array of numbers, got {type(x).__name__}."
        try:
            out[idx] = float(x)
        except (OverflowError, ValueError, TypeError):
            return None, "The answer is too large to be a float: it is not finite."
    if not np.all(np.isfinite(out)):
        return None, "The answer contains NaN or infinity: it must be finite."
    return out, None


def _written(ex):
    return Feedback(None, f"Written answer ({ex.label}): compare yours with the model answer in the "
                          "folded solution; it is graded by your instructor.")


def check(label, answer) -> Feedback:
    """Check an answer with the global seed's numbers; never raises, it says what is wrong instead.

    Parameters
    ----------
    label : str
        Exercise label, e.g. ``"geometry-1"``.
    answer : float or array_like

    Returns
    -------
    Feedback
        ``ok`` True, False, or None for a written exercise.

    Examples
    --------
    >>> check("geometry-2", -0.15).ok, check("geometry-2", -0.15 + 0j).ok, check("geometry-2", 10**400).ok
    (True, False, False)
    """
    _load_all()
    if not isinstance(label, str) or label not in _REGISTRY:
        return Feedback(False, _unknown(label))
    ex = _REGISTRY[label]
    if ex.kind == "written":
        return _written(ex)
    unit = f" {ex.unit}" if ex.unit else ""
    a, why = _as_numbers(answer)
    if why:
        return Feedback(False, why)
    try:
        params = values(label)
        ref = np.asarray(ex.reference(**params), dtype=float)
    except Exception as err:                # a bug of the book, not of the student
        return Feedback(False, f"The checker of {label!r} failed ({type(err).__name__}: {err}); "
                               "please report it.")
    if a.shape != ref.shape:
        if a.size != ref.size:
            want = "one number" if ref.size == 1 else f"{ref.size} numbers (shape {ref.shape})"
            return Feedback(False, f"Expected {want}, got {a.size}.")
        a = a.reshape(ref.shape)
    if ex.accepts(a, ref):
        return Feedback(True, f"Within {ex.describe_tolerance()}.")
    for wrong, hint in ex.mistakes:
        try:
            w = np.asarray(wrong(**params), dtype=float)
        except Exception:
            continue
        if w.size == ref.size and ex.accepts(a, w.reshape(ref.shape)):
            return Feedback(False, hint)
    tail = f" {ex.hint}" if ex.hint else ""
    if np.any(ref != 0) and ex.accepts(-a, ref):
        return Feedback(False, "Check the sign (the direction convention)." + tail)
    if ref.size > 1 and np.any(ref != 0) and ex.accepts(np.abs(a), np.abs(ref)):
        return Feedback(False, "The sizes are right but some signs are not (the direction convention)." + tail)
    if np.any(ref != 0):
        for factor, name in _UNIT_SLIPS:
            if ex.accepts(a, ref * factor):
                return Feedback(False, f"Looks like a unit slip ({name}): answer in{unit or ' SI units'}." + tail)
    return Feedback(False, f"Not within {ex.describe_tolerance()}; answer in{unit or ' SI units'}.{tail}")
