"""Argument checks shared by the library's functions, by parameter name (the one input contract of the library).

:func:`checked` wraps a function so that its arguments named ``robot``,
``kin``, ``dyn``, ``geom``, ``leg``, ``q``, ``qd``, ``qdd`` (and the arrays named
in ``_CHECKS``) are checked before
it runs, with a :class:`TypeError` or :class:`ValueError` that names the
function, the argument and what was expected (instead of an AttributeError,
an IndexError or a "too many values to unpack" from inside). This module
imports only :mod:`prp3lib.robot` and :mod:`prp3lib.trajectory`.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers

import numpy as np

from .robot import Robot, leg_index
from .trajectory import _real_array, as_time


def _robot(v, fn, name):
    if not isinstance(v, Robot):
        raise TypeError(f"{fn}: {name} must be a prp3lib.Robot, got {type(v).__name__}")
    return v


def _has(attrs, what):
    def check(v, fn, name):
        if v is None or isinstance(v, (dict, list, tuple, str)) or not all(hasattr(v, a) for a in attrs):
            raise TypeError(f"{fn}: {name} must be {what}, got {type(v).__name__}")
        return v
    return check


def _leg(v, fn, name):
    try:
        return leg_index(v)
    except ValueError as exc:
        raise ValueError(f"{fn}: {exc}") from None


def _rows(v, fn, name):
    arr = _real_array(v, f"{fn}: {name}")
    if arr.ndim == 1 and arr.shape[0] == 3:
        arr = arr.reshape(3, 1)
    if arr.ndim != 2 or arr.shape[0] != 3:
        raise ValueError(f"{fn}: {name} must have shape (3, N), rows (xG, yG, phi) and their "
                         f"derivatives, one column a sample; got shape {arr.shape}")
    return arr


def _legcols(v, fn, name):
    arr = _real_array(v, f"{fn}: {name}")
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{fn}: {name} must have shape (N, 3), one column a leg (A, B, C); "
                         f"got shape {arr.shape}")
    return arr


def _real(v, fn, name):
    return _real_array(v, f"{fn}: {name}")


def _scalar(v, fn, name):
    arr = _real_array(v, f"{fn}: {name}")
    if arr.ndim != 0:
        raise TypeError(f"{fn}: {name} must be a real number, got an array of shape {arr.shape}")
    return float(arr)


def _vector(size):
    def check(v, fn, name):
        arr = _real_array(v, f"{fn}: {name}")
        if arr.size != size:
            raise ValueError(f"{fn}: {name} must have {size} components, got shape {arr.shape}")
        return arr.reshape(size)
    return check


_CHECKS = {
    **dict.fromkeys(("lam10", "lam32", "lam10_", "lam32_", "bx", "by", "v32_"), _legcols),
    **dict.fromkeys(("phi", "alpha", "residual", "lam10_i", "lam32_i", "steps", "measure"), _real),
    "floor": _scalar, "v": _vector(3), "delta": _vector(2), "direction": _vector(2),
    "robot": _robot,
    "kin": _has(("t", "q", "qd", "qdd", "geom", "lam10"),
                "a Kinematics (a result of prp3lib.inverse_kinematics)"),
    "dyn": _has(("t", "p10"),
                "a Dynamics (a result of prp3lib.inverse_dynamics)"),
    "geom": _has(("D", "dx", "dy", "rx", "ry", "lam10", "lam32"),
                 "a LegGeometry (a result of prp3lib.geometry.leg_geometry)"),
    "leg": _leg,
    "q": _rows, "qd": _rows, "qdd": _rows,
}


def checked(fn):
    """Check ``fn``'s arguments by name (see the module docstring); signature and docstring kept."""
    sig = inspect.signature(fn)
    params = list(sig.parameters.values())
    where = [(i, p.name, p.default is None) for i, p in enumerate(params)
             if p.name in _CHECKS and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD,
                                                  p.KEYWORD_ONLY)]
    name = fn.__name__

    @functools.wraps(fn)
    def wrapper(*args, **kw):
        if where:
            args = list(args)
            for i, n, none_ok in where:
                if i < len(args) and params[i].kind != params[i].KEYWORD_ONLY:
                    v = args[i]
                    if not (v is None and none_ok):
                        args[i] = _CHECKS[n](v, name, n)
                elif n in kw:
                    v = kw[n]
                    if not (v is None and none_ok):
                        kw[n] = _CHECKS[n](v, name, n)
        return fn(*args, **kw)
    return wrapper


# --- the dynamics, control and MuJoCo layers
#
# Checks of the scalar options and arrays of ``dynamics``, ``control``, ``mujoco``,
# ``newton_euler`` and the explorer, each called with the name of the function
# (``who``) and of the argument, so that every message names both and the value.

#: The most samples (or steps) a sized argument may ask for: beyond it a call would run
#: for minutes or exhaust memory, which is refused instead (``count``).
MAX_SAMPLES = 10_000_000

#: The most time samples of an interactive figure (the explorer, the chapter widgets),
#: each redrawn on every change of a slider.
MAX_PLOT_SAMPLES = 100_000


def _prefix(who):
    return f"{who}: " if who else ""


def real_number(v, name, who=None, *, minimum=None, strict=False, allow_inf=False):
    """``v`` as a finite float, refusing what is not a real number.

    Booleans, strings (even ``"1e4"``), complex numbers, arrays and ``None``
    raise :class:`TypeError`; NaN, an infinity (unless ``allow_inf``; NaN
    always), an integer beyond the float range and a value below
    ``minimum`` (or equal to it, ``strict``) raise :class:`ValueError`. Any
    numpy real scalar (``float32`` too) is accepted.

    Examples
    --------
    >>> real_number(np.float32(0.5), "impedance")
    0.5
    >>> real_number("1e4", "kp", "JointPD")
    Traceback (most recent call last):
    ...
    TypeError: JointPD: kp must be a real number, got the string '1e4'
    >>> real_number(0.0, "atol", "simulate", minimum=0.0, strict=True)
    Traceback (most recent call last):
    ...
    ValueError: simulate: atol must be > 0, got 0.0
    """
    p = _prefix(who)
    if isinstance(v, (str, bytes)):
        raise TypeError(f"{p}{name} must be a real number, got the string {v!r}")
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (numbers.Real, np.integer, np.floating)):
        raise TypeError(f"{p}{name} must be a real number, got {v!r} ({type(v).__name__})")
    try:
        x = float(v)
    except OverflowError:
        raise ValueError(f"{p}{name} is too large for a float (above 1.8e308)") from None
    if math.isnan(x) or (math.isinf(x) and not allow_inf):
        raise ValueError(f"{p}{name} must be finite, got {x}")
    if minimum is not None and (x < minimum or (strict and x == minimum)):
        raise ValueError(f"{p}{name} must be {'>' if strict else '>='} {minimum:g}, got {x!r}")
    return x


def positive(v, name, who=None, *, allow_inf=False):
    """A tolerance, a step, a duration or a gain: a finite float > 0 (see :func:`real_number`).

    Examples
    --------
    >>> positive(1e-9, "atol")
    1e-09
    >>> positive(float("nan"), "rtol", "simulate")
    Traceback (most recent call last):
    ...
    ValueError: simulate: rtol must be finite, got nan
    """
    return real_number(v, name, who, minimum=0.0, strict=True, allow_inf=allow_inf)


def count(v, name, who=None, *, minimum=1, maximum=MAX_SAMPLES):
    """A number of samples or steps: an ``int`` in ``[minimum, maximum]``.

    A float, even an integral one like ``1e7``, a boolean or a string raises
    :class:`TypeError`; a value out of range :class:`ValueError`, naming the bounds.

    Examples
    --------
    >>> count(5, "every")
    5
    >>> count(0, "every", "track")
    Traceback (most recent call last):
    ...
    ValueError: track: every must be >= 1, got 0
    """
    p = _prefix(who)
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
        raise TypeError(f"{p}{name} must be an integer, got {v!r} ({type(v).__name__})")
    if v < minimum:
        raise ValueError(f"{p}{name} must be >= {minimum}, got {v}")
    if v > maximum:
        raise ValueError(f"{p}{name} must be <= {maximum} (a bound of the library, against runs "
                         f"of hours or an exhausted memory), got {v}")
    return int(v)


def sorted_times(t, who=None):
    """A time array checked by :func:`~prp3lib.trajectory.as_time` and non-decreasing.

    The library reports the *earliest* failure of a motion, which only means
    something if the samples run forward in time: times out of order raise
    :class:`ValueError` naming the first sample that goes back.

    Examples
    --------
    >>> sorted_times([0.0, 0.5, 0.5, 1.0]).tolist()
    [0.0, 0.5, 0.5, 1.0]
    >>> sorted_times([0.0, 2.0, 1.0], "newton_euler")
    Traceback (most recent call last):
    ...
    ValueError: newton_euler: t must be sorted (non-decreasing): t[2] = 1.0 s comes after t[1] = 2.0 s
    """
    arr = as_time(t)
    if arr.shape[0] > 1:
        back = arr[1:] < arr[:-1]
        if back.any():
            k = int(np.argmax(back)) + 1
            raise ValueError(f"{_prefix(who)}t must be sorted (non-decreasing): t[{k}] = "
                             f"{float(arr[k])!r} s comes after t[{k - 1}] = {float(arr[k - 1])!r} s")
    return arr


def real_array(v, name, who=None):
    """``v`` as a float64 array of real numbers, not yet checked finite (see :func:`finite_array`).

    Examples
    --------
    >>> real_array([1, 2], "q").tolist()
    [1.0, 2.0]
    >>> real_array([1j, 0], "q", "bias_forces")
    Traceback (most recent call last):
    ...
    TypeError: bias_forces: q must be an array of real numbers, got dtype complex128
    """
    return _real_array(v, f"{_prefix(who)}{name}")


def finite_array(v, name, who=None, *, shape=None):
    """A real, finite float64 array (of ``shape`` if given; ``-1`` any size along an axis).

    Strings, booleans and complex numbers raise :class:`TypeError`, a wrong
    shape or a value that is not finite :class:`ValueError` naming the first
    bad element.

    Examples
    --------
    >>> finite_array([1, 2, 3], "force", shape=(3,)).tolist()
    [1.0, 2.0, 3.0]
    >>> finite_array([1.0, 2.0], "force", "Disturbed", shape=(3,))
    Traceback (most recent call last):
    ...
    ValueError: Disturbed: force must have shape (3,), got shape (2,): [1.0, 2.0]
    """
    p = _prefix(who)
    arr = real_array(v, name, who)
    if shape is not None and (arr.ndim != len(shape) or any(s not in (-1, a) for s, a in
                                                            zip(shape, arr.shape))):
        want = "(" + ", ".join("N" if s == -1 else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
        got = f": {arr.tolist()}" if arr.size <= 6 else ""
        raise ValueError(f"{p}{name} must have shape {want}, got shape {arr.shape}{got}")
    if arr.size and not np.isfinite(arr).all():
        k = np.unravel_index(int(np.argmax(~np.isfinite(arr))), arr.shape)
        raise ValueError(f"{p}{name} must be finite, got {arr[k]} at index {tuple(map(int, k))}")
    return arr


def first_mismatch(mine, theirs, rtol):
    """Index of the first element where two arrays differ by more than ``rtol`` relative, or None.

    Relative to the larger magnitude of the pair, element by element: the
    decision does not depend on the size of the other elements, nor on the
    unit (scaling both arrays by any factor keeps it). Equal values (zeros
    included) always agree.

    Examples
    --------
    >>> first_mismatch(np.array([1e6, 1e-9]), np.array([1e6, 1.1e-9]), 1e-12)
    (1,)
    >>> first_mismatch(np.array([0.0, 3.0]), np.array([0.0, 3.0]), 0.0) is None
    True
    """
    mine, theirs = np.asarray(mine), np.asarray(theirs)
    with np.errstate(invalid="ignore", over="ignore"):
        bad = ~(np.abs(mine - theirs) <= rtol * np.maximum(np.abs(mine), np.abs(theirs)))
    bad &= ~(mine == theirs)
    if not bad.any():
        return None
    return tuple(int(i) for i in np.unravel_index(int(np.argmax(bad)), bad.shape))
