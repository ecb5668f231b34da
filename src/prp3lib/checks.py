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

from .robot import Robot, leg_index
from .trajectory import _real_array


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


# ---------------------------------------------------------------- direct kinematics
def robot_argument(v, fn, name="robot"):
    """``v`` if it is a :class:`~prp3lib.robot.Robot`, else a TypeError naming ``fn`` and ``name``.

    Examples
    --------
    >>> robot_argument(None, "f")
    Traceback (most recent call last):
    ...
    TypeError: f: robot must be a prp3lib.Robot, got NoneType
    """
    return _robot(v, fn, name)


def leg_states(v, fn, name):
    """One state ``(3,)`` or N states ``(N, 3)`` of leg values as an (N, 3) float64 array, and whether it was one.

    Examples
    --------
    >>> arr, one = leg_states([0.0, 0.1, 0.2], "f", "lam10")
    >>> arr.shape, one
    ((1, 3), True)
    >>> leg_states("0.1", "f", "lam10")
    Traceback (most recent call last):
    ...
    TypeError: f: lam10 must be an array of real numbers, got a string '0.1'
    """
    arr = _real_array(v, f"{fn}: {name}")
    one = arr.ndim == 1 and arr.shape[0] == 3
    return _legcols(arr.reshape(1, 3) if one else arr, fn, name), one
