# Kept whole (over 600 lines): the registry and the one checking contract of every exercise.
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

Personal numbers: in a course every student has numbers of their own, drawn
for each exercise and parameter from ``HMAC-SHA256(secret, student | label |
name)``, where ``secret`` is the course's secret (the file ``prp3-secret.txt``
of the course directory, :func:`read_secret`) and ``student`` the student's id
(the JupyterHub user name, the nbgrader student id). A student's draw never
takes a parameter's default: the book's numbers belong to nobody. The
instructor's side is :func:`student_values`, :func:`answer_key` and
:func:`grade`; the student's kernel has no secret, it reads its own values from
the course's parameter table (:func:`params_table`, the file
``prp3-params.json`` released with every assignment), found by
:func:`personal_values` for the user named by ``PRP3_STUDENT`` or
``JUPYTERHUB_USER``. Parameters are not secret; answers and the secret are.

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
>>> fb = check("geometry-2", reference("geometry-2"))     # how far down G can go, chapter 3
>>> fb.ok
True
>>> check("geometry-2", -0.5).ok
False
>>> check("geometry-2", "-0.5").message[:33]
"The answer '-0.5' is text (a str)"
>>> check("GEOMETRY-2", -0.5).message
"No exercise 'GEOMETRY-2'. Did you mean 'geometry-2'?"
>>> values("robot-2"), values("robot-2", seed=3) == values("robot-2", seed=3)
({'m3': 4.0}, True)
"""

from __future__ import annotations

import difflib
import functools
import hashlib
import hmac
import html
import json
import importlib
import math
import numbers
import os
import pkgutil
import warnings
import zlib
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

__all__ = ["Param", "Exercise", "Feedback", "register", "check", "exercises", "get", "reference",
           "values", "substitutions", "set_seed", "get_seed", "student_values", "course_values", "answer_key", "grade",
           "MOST_SHARING",
           "read_secret", "params_table", "personal_values", "table_values", "current_student", "numbers_table",
           "STUDENT_ENV", "SECRET_FILE", "PARAMS_FILE", "BOOK"]

_REGISTRY: dict[str, "Exercise"] = {}
_LOADED = False
_UNSET = object()
_SEED = _UNSET
KINDS = ("numeric", "written")
#: The student id of the book's own numbers (they belong to nobody).
BOOK = "book"
#: The environment variable naming the student at autograde (the nbgrader student id).
STUDENT_ENV = "PRP3_STUDENT"
#: The course secret's file, in the course directory (never released to students).
SECRET_FILE = "prp3-secret.txt"
#: The parameter table of a course (student id -> label -> values), released with every assignment.
PARAMS_FILE = "prp3-params.json"
#: The unit slips tried on a wrong answer, per unit of the answer: (factor, what it looks like).
#: A unit not listed gets only the degree/radian slip when it is an angle.
_SLIPS_BY_UNIT = {
    "m": ((1e3, "millimetres instead of metres"), (1e-3, "kilometres instead of metres")),
    "m/s": ((1e3, "mm/s instead of m/s"),),
    "m/s^2": ((1e3, "mm/s^2 instead of m/s^2"),),
    "N": ((1e-3, "kN instead of N"), (1e3, "mN instead of N")),
    "N m": ((1e-3, "kN m instead of N m"), (1e3, "N mm instead of N m")),
    "N/m": ((1e-3, "kN/m instead of N/m"), (1e-6, "N/mm... or kN/mm instead of N/m")),
    "W": ((1e-3, "kW instead of W"),),
    "J": ((1e-3, "kJ instead of J"),),
    "s": ((1e3, "milliseconds instead of seconds"),),
    "kg m^2": ((1e6, "kg mm^2 instead of kg m^2"),),
    "rad": ((180.0 / math.pi, "degrees instead of radians"),),
    "rad/s": ((180.0 / math.pi, "degrees per second instead of radians per second"),),
    "rad/s^2": ((180.0 / math.pi, "degrees per s^2 instead of radians per s^2"),),
    "deg": ((math.pi / 180.0, "radians instead of degrees"),),
}


def unit_slips(unit):
    """The unit slips tried on a wrong answer in ``unit``: pairs (factor, what it looks like).

    Examples
    --------
    >>> [name for _, name in unit_slips("m")]
    ['millimetres instead of metres', 'kilometres instead of metres']
    >>> unit_slips("degrees of freedom")
    ()
    """
    return _SLIPS_BY_UNIT.get(str(unit).strip(), ())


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
    text : str
        What the value is, with its unit, as the student's table of numbers
        shows it ("the platform's mass m3 (kg)").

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
    text: str = ""

    def __post_init__(self):
        if not isinstance(self.text, str):
            raise TypeError(f"Param.text must be a string, got {self.text!r}")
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

    # the grids are computed once per parameter (a class's table draws from them thousands of
    # times); the dataclass is frozen, so they never go stale
    @functools.cached_property
    def decimals(self) -> int:
        """Decimals of ``step`` (0 for an integer step)."""
        text = f"{self.step:.12f}".rstrip("0")
        return len(text.split(".")[1])

    @functools.cached_property
    def _grid(self) -> tuple:
        n = int(round((self.high - self.low) / self.step))
        digits = self.decimals + 3
        return tuple(round(self.low + k * self.step, digits) for k in range(n + 1))

    @functools.cached_property
    def _personal_grid(self) -> tuple:
        return tuple(v for v in self._grid if abs(v - self.default) > 1e-9 * max(1.0, abs(self.step)))

    def grid(self) -> list:
        """Every value the parameter can take."""
        return list(self._grid)

    def format(self, value) -> str:
        """The value as a statement shows it (with the decimals of ``step``)."""
        return f"{value:.{self.decimals}f}"

    def personal_grid(self) -> list:
        """The values a student can draw: the grid without the default (the book's value)."""
        return list(self._personal_grid)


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
        "numeric" answers are checked; "written" ones are graded by the instructor
        against the model answer of the instructor's edition.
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
        for name, p in self.params.items():
            if len(p.personal_grid()) < 1:
                raise ValueError(f"exercise {self.label!r}: parameter {name!r} has no value but its default")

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
def parse_seed(seed, where="seed"):
    """A seed as an ``int`` >= 0, or None for the book's numbers (also ``""``, ``"none"``, ``"default"``).

    A string of digits is read as an integer; anything else raises ValueError naming ``where``.

    Examples
    --------
    >>> parse_seed(" 7 "), parse_seed("default")
    (7, None)
    >>> parse_seed(-1, "PRP3_SEED")
    Traceback (most recent call last):
    ...
    ValueError: PRP3_SEED must be a non-negative integer or None, got -1
    """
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
    _SEED = parse_seed(seed)


def get_seed():
    """The global seed; at first use it is read from the environment variable ``PRP3_SEED``."""
    global _SEED
    if _SEED is _UNSET:
        _SEED = parse_seed(os.environ.get("PRP3_SEED"), "PRP3_SEED")
    return _SEED


def values(label, seed=None) -> dict:
    """The parameter values of exercise ``label`` for a seed.

    ``seed=None`` uses the global seed (:func:`get_seed`); when that is None too,
    the kernel's student's own values if the course gave them
    (:func:`personal_values`), else every parameter's default (the book's). A
    seed draws each parameter uniformly on its grid, independently of the other
    exercises and parameters.

    Examples
    --------
    >>> values("geometry-2")
    {'phi_deg': 0.0, 'x0': 0.0}
    >>> values("geometry-1")
    {'y_amp': 0.02, 't': 2.0}
    """
    if seed is None and get_seed() is None:
        mine = personal_values(label)
        if mine is not None:
            return mine
    return _seed_values(label, seed)


def _seed_values(label, seed=None) -> dict:
    """The values of a seed (None: the global seed, else the book's), never a student's."""
    ex = get(label)
    seed = parse_seed(seed) if seed is not None else get_seed()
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
        for name, v in _seed_values(label, seed).items():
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


# ------------------------------------------------------------------ personal numbers
def _student_id(student, where="student"):
    if not isinstance(student, str) or not student.strip() or student != student.strip():
        raise ValueError(f"{where} must be a non-empty student id without surrounding spaces, got {student!r}")
    return student


def _secret_bytes(secret):
    if isinstance(secret, str):
        secret = secret.strip().encode()
    if not isinstance(secret, (bytes, bytearray)) or len(secret) < 8:
        raise ValueError("secret must be the course secret, a string or bytes of at least 8 characters "
                         f"(got {type(secret).__name__} of length {len(secret) if hasattr(secret, '__len__') else '?'})")
    return bytes(secret)


def read_secret(course_dir=".") -> str:
    """The course secret from ``course_dir/prp3-secret.txt`` (FileNotFoundError naming the file if missing)."""
    path = os.path.join(os.fspath(course_dir), SECRET_FILE)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"no course secret {path!r}: tools/course.py writes one, or pass the secret")
    text = open(path, encoding="utf-8").read().strip()
    _secret_bytes(text)
    return text


def student_values(label, student, secret) -> dict:
    """The parameter values of exercise ``label`` for a student of the course with ``secret``.

    Each value is drawn on the parameter's grid without its default, from
    ``HMAC-SHA256(secret, student | label | name | k)``; ``student="book"`` gives the
    book's numbers (the defaults) and ignores the secret. The draw ``k = 0`` is
    kept unless the reference answer of the values drawn would be accepted for
    the book's (or the book's for it): then ``k = 1, 2, ...`` are drawn in turn, so
    that the answer printed by the book is never a student's.

    Examples
    --------
    >>> student_values("robot-2", "book", None)
    {'m3': 4.0}
    >>> a = student_values("robot-2", "jdoe", "course secret")
    >>> a == student_values("robot-2", "jdoe", "course secret") != student_values("robot-2", "book", None)
    True
    """
    ex = get(label)
    student = _student_id(student)
    if student == BOOK:
        return {name: p.default for name, p in ex.params.items()}
    key = _secret_bytes(secret)
    if not ex.params:
        return {}
    for k in range(_MAX_DRAWS):
        out = _draw(ex, student, key, k)
        if ex.kind != "numeric" or not _like_book(ex, out):
            return out
    raise RuntimeError(f"exercise {label!r}: {_MAX_DRAWS} draws for {student!r} all give the book's "
                       "answer; its parameters do not change the answer enough")


_MAX_DRAWS = 64
#: The draws a class's table tries per student and exercise before it takes the least shared one.
_CLASS_DRAWS = 128
#: The most students of one course whose reference answers of an exercise accept each other.
MOST_SHARING = 3


def _draw(ex, student, key, k):
    """Draw ``k`` of ``student``'s values of ``ex``: each on its personal grid, from HMAC(key, ...)."""
    out = {}
    for name, p in ex.params.items():
        message = "\x1f".join((student, ex.label, name, str(k))).encode()
        digest = hmac.new(key, message, hashlib.sha256).digest()
        grid = p._personal_grid
        out[name] = grid[int.from_bytes(digest[:8], "big") % len(grid)]
    return out
_BOOK_REFS: dict = {}
_REF_MEMO: dict = {}


def _reference_at(ex, params):
    """The reference of ``ex`` at ``params`` as a float array, memoised (a draw and its key share it)."""
    key = (ex.label, tuple(sorted(params.items())))
    if key not in _REF_MEMO:
        if len(_REF_MEMO) > 200000:
            _REF_MEMO.clear()
        _REF_MEMO[key] = np.asarray(ex.reference(**params), dtype=float)
    return _REF_MEMO[key]


def _like_book(ex, params):
    """True if the reference of ``params`` and the book's accept each other (or the draw fails)."""
    if ex.label not in _BOOK_REFS:
        _BOOK_REFS[ex.label] = np.asarray(ex.reference(**{n: p.default for n, p in ex.params.items()}), float)
    book = _BOOK_REFS[ex.label]
    try:
        mine = _reference_at(ex, params)
    except Exception:                       # a draw outside what the exercise can compute: draw again
        return True
    return mine.shape != book.shape or ex.accepts(mine, book) or ex.accepts(book, mine)


def _as_key_list(value):
    return [float(x) for x in np.asarray(value, dtype=float).ravel()]


def _table_rows(table):
    """The ``{id: {label: {name: value}}}`` rows of ``table``.

    ``table``: a parameter table (:func:`params_table`'s dict, or its ``"students"``
    mapping), a path to a ``prp3-params.json``, or None for the course's own
    (``_find_table``: ``PRP3_PARAMS``, else here or a parent folder; None if none).
    """
    if table is None:
        return _find_table()
    if isinstance(table, (str, os.PathLike)):
        path = os.fspath(table)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"no parameter table {path!r}")
        with open(path, encoding="utf-8") as fh:
            table = json.load(fh)
    if not isinstance(table, dict):
        raise ValueError(f"table must be a prp3 parameter table, a path or None, got {type(table).__name__}")
    rows = table.get("students", table) if "format" in table or "students" in table else table
    if not isinstance(rows, dict):
        raise ValueError("table: not a prp3 parameter table (no 'students' mapping)")
    return rows


def course_values(label, student, secret, table=None) -> dict:
    """The values of ``label`` the course gave ``student``: its table's row, else :func:`student_values`.

    The course's table (:func:`params_table`) decides the class's numbers; a
    student not in it (or ``"book"``) gets the independent draw of
    :func:`student_values`. ``table`` as for :func:`answer_key`.

    Examples
    --------
    >>> t = params_table(["s001"], "course secret")
    >>> course_values("robot-2", "s001", "course secret", t) == t["students"]["s001"]["robot-2"]
    True
    >>> course_values("robot-2", "book", None, t)
    {'m3': 4.0}
    """
    ex = get(label)
    student = _student_id(student)
    if student != BOOK:
        _secret_bytes(secret)       # a student's numbers and answers are the instructor's: the secret, table or not
    if student != BOOK and ex.params:
        rows = _table_rows(table)
        if rows is not None and student in rows and label in rows[student]:
            row = rows[student][label]
            missing = set(ex.params) - set(row)
            if missing:
                raise ValueError(f"the parameter table has no {sorted(missing)} of {label!r} for {student!r}")
            return {name: row[name] for name in ex.params}
    return student_values(label, student, secret)


def answer_key(student, secret, table=None) -> dict:
    """The reference answer of every numeric exercise for one student: ``{label: [numbers]}``.

    ``student="book"`` gives the answers of the book's numbers (the secret is ignored).
    The student's values are the course table's (``table``: :func:`params_table`'s
    dict or a path to it; None looks for the course's ``prp3-params.json`` here or in a
    parent folder), else :func:`student_values`'s (:func:`course_values`).
    The same numbers as :func:`grade` judges against and ``make answers`` prints.

    Examples
    --------
    >>> key = answer_key("book", None)
    >>> key["geometry-1"] == [float(x) for x in reference("geometry-1")]
    True
    """
    _load_all()
    rows = _table_rows(table)
    out = {}
    for label in sorted(_REGISTRY):
        ex = _REGISTRY[label]
        if ex.kind == "numeric":
            out[label] = _as_key_list(_reference_at(ex, course_values(label, student, secret, rows or {})))
    return out


def grade(label, answer, *, student, secret, table=None) -> Feedback:
    """Judge ``answer`` to exercise ``label`` against the reference of ``student``'s own numbers.

    The acceptance rule and the hints of :func:`check`; never raises for a bad
    answer (it says what is wrong), but an unknown student id or a bad secret is
    a ValueError: that is the grader's mistake, not the student's. The student's
    numbers are the course table's, as for :func:`answer_key`.

    Examples
    --------
    >>> key = answer_key("s001", "course secret")
    >>> grade("robot-2", key["robot-2"][0], student="s001", secret="course secret").ok
    True
    >>> grade("robot-2", key["robot-2"][0], student="s002", secret="course secret").ok
    False
    """
    _load_all()
    if not isinstance(label, str) or label not in _REGISTRY:
        return Feedback(False, _unknown(label))
    return _judge(_REGISTRY[label], answer, course_values(label, student, secret, _table_rows(table) or {}))


def _order(students, key):
    """``students`` in the course's canonical order: by HMAC(secret, id), fixed and not guessable."""
    return sorted(students, key=lambda s: hmac.new(key, b"order\x1f" + s.encode(), hashlib.sha256).digest())


class _Pool:
    """The reference answers of one exercise over a class so far, with how many others share each.

    Sharing is the checker's rule either way round (:meth:`Exercise.accepts`),
    computed for the whole class at once.
    """

    def __init__(self, ex):
        self.ex, self.refs, self.tols, self.near = ex, [], [], []
        self._stack = None

    def shares(self, ref):
        """The indices of the class's answers that and ``ref`` accept each other, either way."""
        same = [j for j, r in enumerate(self.refs) if r.shape == ref.shape]
        if not same or not np.all(np.isfinite(ref)):
            return []
        if self._stack is None or len(self._stack[0]) != len(same):
            self._stack = (same, np.array([self.refs[j].ravel() for j in same]),
                           np.array([self.tols[j].ravel() for j in same]))
        idx, R, T = self._stack
        gap = np.abs(R - ref.ravel())
        hit = np.all(gap <= T, axis=1) | np.all(gap <= self.ex.tolerance(ref).ravel(), axis=1)
        return [idx[i] for i in np.flatnonzero(hit)]

    def add(self, ref, hits):
        for j in hits:
            self.near[j] += 1
        self.refs.append(ref)
        self.tols.append(self.ex.tolerance(ref))
        self.near.append(len(hits))
        self._stack = None


def _class_draw(ex, student, key, pool):
    """``student``'s values of numeric ``ex`` given the class so far: ``(values, ref, neighbours, share)``.

    The first draw ``k`` (as :func:`student_values`) whose reference is not like the
    book's and whose sharing keeps every answer of the class within
    :data:`MOST_SHARING` students; else the least shared of ``_CLASS_DRAWS`` draws.
    ``pool``: the class's references so far (``_Pool``).
    """
    best = None
    for k in range(_CLASS_DRAWS):
        vals = _draw(ex, student, key, k)
        if _like_book(ex, vals):
            continue
        ref = _reference_at(ex, vals)
        hits = pool.shares(ref)
        share = max([len(hits) + 1] + [pool.near[j] + 2 for j in hits])
        if best is None or share < best[3]:
            best = (vals, ref, hits, share)
        if share <= MOST_SHARING:
            break
    if best is None:
        raise RuntimeError(f"exercise {ex.label!r}: {_CLASS_DRAWS} draws for {student!r} all give the "
                           "book's answer; its parameters do not change the answer enough")
    return best


def params_table(students, secret, existing=None) -> dict:
    """The parameter table of a course: ``{"students": {id: {label: {name: value}}}}``.

    Written to ``prp3-params.json`` in the course directory and next to every
    released assignment: the student's kernel reads its own numbers there (no
    secret, no answers), and the grader and the answer sheets judge with them.

    The class is drawn together: students are taken in an order fixed by the
    secret (HMAC of the id), and each exercise of each student takes the first of
    the draws of :func:`student_values` whose reference answer is not the book's
    and is shared (accepted either way round) by at most :data:`MOST_SHARING`
    students of the class, counting those already drawn; if none of
    ``_CLASS_DRAWS`` draws is, the least shared one, with a warning. The rows of
    ``existing`` (an earlier table of the same secret) are kept unchanged, so a
    student added later never changes an earlier student's numbers.

    Examples
    --------
    >>> t = params_table(["s001", "s002"], "course secret")
    >>> params_table(["s001", "s002", "s003"], "course secret", existing=t)["students"]["s002"] == t["students"]["s002"]
    True
    """
    _load_all()
    key = _secret_bytes(secret)
    students = list(students)
    for student in students:
        _student_id(student, "a roster id")
        if student == BOOK:
            raise ValueError(f"the student id {BOOK!r} is reserved for the book's numbers")
    dup = sorted({s for s in students if students.count(s) > 1})
    if dup:
        raise ValueError(f"student ids listed twice: {dup}")
    old = {} if existing is None else _table_rows(existing)
    table = {s: {label: dict(row) for label, row in rows.items()} for s, rows in old.items()}
    new = _order([s for s in students if s not in table], key)
    for s in new:
        table[s] = {}
    for label in sorted(_REGISTRY):
        ex = _REGISTRY[label]
        if not ex.params:
            continue
        if ex.kind != "numeric":
            for s in new:
                table[s][label] = student_values(label, s, key)
            continue
        pool = _Pool(ex)
        for s in old:
            if label in table[s]:
                ref = _reference_at(ex, course_values(label, s, key, table))
                pool.add(ref, pool.shares(ref))
        for s in new:
            vals, ref, hits, share = _class_draw(ex, s, key, pool)
            if share > MOST_SHARING:
                warnings.warn(f"exercise {label!r}: {s!r} shares an answer with {share - 1} other "
                              f"student(s) (no draw of {_CLASS_DRAWS} shares less)", stacklevel=2)
            pool.add(ref, hits)
            table[s][label] = vals
    return {"format": "prp3-params 1", "students": {s: table[s] for s in sorted(table)}}


def current_student():
    """The student of this kernel: ``PRP3_STUDENT`` (autograde), else ``JUPYTERHUB_USER``, else None."""
    for name in (STUDENT_ENV, "JUPYTERHUB_USER"):
        text = os.environ.get(name, "").strip()
        if text:
            return text
    return None


_TABLE_CACHE: dict = {}


def _find_table():
    """The course's parameter table: ``PRP3_PARAMS``, else prp3-params.json here or in a parent folder."""
    path = os.environ.get("PRP3_PARAMS", "").strip()
    if not path:
        here = os.path.abspath(os.getcwd())
        for _ in range(4):
            candidate = os.path.join(here, PARAMS_FILE)
            if os.path.isfile(candidate):
                path = candidate
                break
            here = os.path.dirname(here)
    if not path or not os.path.isfile(path):
        return None
    stamp = (path, os.path.getmtime(path))
    if stamp not in _TABLE_CACHE:
        with open(path, encoding="utf-8") as fh:
            data = json.load(fh)
        if not isinstance(data, dict) or not isinstance(data.get("students"), dict):
            raise ValueError(f"{path}: not a prp3 parameter table (no 'students' mapping)")
        _TABLE_CACHE.clear()
        _TABLE_CACHE[stamp] = data["students"]
    return _TABLE_CACHE[stamp]


def personal_values(label, student=None):
    """This kernel's values of ``label``: the student's row of the course table, else None.

    ``student`` defaults to :func:`current_student`. With a course secret in
    ``PRP3_SECRET`` (the instructor's kernel at autograde) the values are
    computed as the grader's are (:func:`course_values`: the table's row, else drawn).
    """
    ex = get(label)
    student = student or current_student()
    if not student or student == BOOK:
        return None
    secret = os.environ.get("PRP3_SECRET", "").strip()
    if secret:
        return course_values(label, student, secret)
    return table_values(label, ex.params, student)


def table_values(label, names, student=None):
    """The values ``names`` of ``label`` in the course table's row of ``student``, else None.

    The table is ``PRP3_PARAMS``, else ``prp3-params.json`` in the working folder or
    one of its parents (released with every assignment); ``student`` defaults to
    :func:`current_student`. The student kit reads its students' numbers this way.

    Examples
    --------
    >>> table_values("geometry-1", ["y_amp", "t"], student=BOOK) is None
    True
    """
    student = student or current_student()
    if not student or student == BOOK:
        return None
    table = _find_table()
    if table is None or student not in table:
        return None
    row = table[student].get(label, {})
    missing = set(names) - set(row)
    if missing:
        raise ValueError(f"the parameter table has no {sorted(missing)} of {label!r} for {student!r}: "
                         "ask your instructor for the course's current prp3-params.json")
    return {name: row[name] for name in names}


def _live_values(label):
    return values(label)


def numbers_table(labels=None, student=None):
    """The statement values of this kernel's student, as Markdown (a notebook's set-up cell shows it).

    One line per exercise of ``labels`` that has parameters: the label, then
    every parameter's text and value. Without personal numbers (no student, or
    none in the table) it says that the statements' numbers are the book's.
    """
    _load_all()
    labels = sorted(_REGISTRY) if labels is None else list(labels)
    student = student or current_student()
    rows, mine = [], False
    for label in labels:
        ex = get(label)
        if not ex.params:
            continue
        own = personal_values(label, student)
        mine = mine or own is not None
        vals = own if own is not None else _seed_values(label)
        items = "; ".join(f"{p.text or name} = {p.format(vals[name])}" for name, p in ex.params.items())
        rows.append(f"* **{label}**: {items}")
    if not rows:
        return ""
    head = (f"**Your own numbers** ({student}): they replace the numbers of the statements below."
            if mine else "**The numbers of the exercises** (the book's; a course gives you your own):")
    return head + "\n\n" + "\n".join(rows)


# ------------------------------------------------------------------ checking
def as_numbers(answer):
    """``(array, None)`` for a real finite numeric answer, else ``(None, why)``: why, in words for a student.

    Examples
    --------
    >>> as_numbers([1, 2.5])[0].tolist()
    [1.0, 2.5]
    >>> as_numbers("0.1")[1]
    "The answer '0.1' is text (a str), not a number: write the number without quotes."
    """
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
    return Feedback(None, f"Written answer ({ex.label}): there is nothing to check automatically; "
                          "your instructor grades it.")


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
    >>> ref = float(reference("geometry-2"))
    >>> check("geometry-2", ref).ok, check("geometry-2", ref + 0j).ok, check("geometry-2", 10**400).ok
    (True, False, False)
    """
    _load_all()
    if not isinstance(label, str) or label not in _REGISTRY:
        return Feedback(False, _unknown(label))
    ex = _REGISTRY[label]
    try:
        params = _live_values(label)
    except Exception as err:                # a bad parameter table: say so, do not raise
        return Feedback(False, f"Your numbers of {label!r} could not be read ({err}).")
    return _judge(ex, answer, params)


def _judge(ex, answer, params) -> Feedback:
    """The verdict on ``answer`` to ``ex`` with parameter values ``params`` (the one rule of check and grade)."""
    label = ex.label
    if ex.kind == "written":
        return _written(ex)
    unit = f" {ex.unit}" if ex.unit else ""
    a, why = as_numbers(answer)
    if why:
        return Feedback(False, why)
    try:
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
        for factor, name in unit_slips(ex.unit):
            if ex.accepts(a, ref * factor):
                return Feedback(False, f"Looks like a unit slip ({name}): answer in{unit or ' SI units'}." + tail)
    return Feedback(False, f"Not within {ex.describe_tolerance()}; answer in{unit or ' SI units'}.{tail}")
