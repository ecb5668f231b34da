# Kept whole (over 600 lines): the one input contract of the library, in one place.
"""Argument checks shared by the library's functions, by parameter name (the one input contract of the library).

:func:`checked` wraps a function so that its arguments named ``robot``,
``kin``, ``dyn``, ``geom``, ``leg``, ``q``, ``qd``, ``qdd`` (and the arrays named
in ``_CHECKS``) are checked before
it runs, with a :class:`TypeError` or :class:`ValueError` that names the
function, the argument and what was expected (instead of an AttributeError,
an IndexError or a "too many values to unpack" from inside).

The checks of values follow: finiteness, the singularity margins (type I
and type II) and the strokes, along a motion or at states, with the errors
that name the sample, time, leg, value and limit. This module imports only
:mod:`prp3lib.robot` and :mod:`prp3lib.errors`; it owns the checks of real
arrays and times (:func:`real_array`, :func:`all_finite`, :func:`as_time`),
which :mod:`prp3lib.trajectory` imports from it.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers

import numpy as np

from .errors import PRP3Error, SingularityError, WorkspaceError
from .robot import LEGS, Robot, leg_index


def all_finite(arr):
    """True if every element of a float array is finite (one pass in the usual case).

    A sum is finite only if every term is; a non-finite sum (a NaN, an infinity or
    an overflow of huge finite values) falls back to the element-wise test.
    """
    if arr.size < 4096:
        return bool(np.isfinite(arr).all())
    with np.errstate(all="ignore"):
        total = np.add.reduce(arr, axis=None)
    return math.isfinite(total) or bool(np.isfinite(arr).all())


def _is_real_scalar(v):
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def real_array(v, name, who=None):
    """``v`` as a float64 array, refusing what is not a real number (TypeError) or masked (ValueError).

    Booleans, strings, bytes, complex numbers, dates and objects are refused,
    not converted; a masked array is refused if a value is masked (its mask
    would be lost); an integer too large for a float raises ValueError. The
    values are not yet checked finite (see :func:`finite_array`). The messages
    name ``who`` (the function, if given) and the argument ``name``.

    Examples
    --------
    >>> real_array([1, 2], "q").tolist()
    [1.0, 2.0]
    >>> real_array([1j, 0], "q", "bias_forces")
    Traceback (most recent call last):
    ...
    TypeError: bias_forces: q must be an array of real numbers, got dtype complex128
    """
    what = f"{_prefix(who)}{name}"
    if isinstance(v, np.ma.MaskedArray):
        if np.ma.getmaskarray(v).any():
            k = int(np.argmax(np.ma.getmaskarray(v).ravel()))
            raise ValueError(f"{what} has masked values (the first at flat index {k}); "
                             "fill or drop them first")
        v = np.ma.getdata(v)
    if isinstance(v, (str, bytes)):
        raise TypeError(f"{what} must be an array of real numbers, got a string {v!r}")
    if isinstance(v, (list, tuple)):
        for e in v:
            if isinstance(e, (bool, np.bool_)):
                raise TypeError(f"{what} must be an array of real numbers, got a boolean {e!r}")
    try:
        raw = np.asarray(v)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{what} must be an array of real numbers: {exc}") from None
    kind = raw.dtype.kind
    if kind == "O":
        for e in raw.flat:
            if not _is_real_scalar(e):
                raise TypeError(f"{what} must be an array of real numbers, got an element {e!r}")
    elif kind not in "iuf":
        raise TypeError(f"{what} must be an array of real numbers, got dtype {raw.dtype}")
    try:
        return raw.astype(np.float64, copy=False)
    except OverflowError:
        raise ValueError(f"{what} has a value too large for a float (above 1.8e308)") from None


def as_time(t):
    """Check a time array: 1-D, finite, real; returns a float64 array.

    A single number (a Python or numpy scalar, or a 0-d array) is one time.
    Strings (even ``"1.5"``), booleans (also inside a list), dates, ``None``
    and complex numbers are refused with :class:`TypeError`; a masked array
    with masked values and a value beyond the float range with
    :class:`ValueError`.

    Examples
    --------
    >>> as_time([0.0, 1.0]).dtype
    dtype('float64')
    >>> as_time(np.array(1.5)).tolist()
    [1.5]
    >>> as_time([[0.0]])
    Traceback (most recent call last):
    ...
    ValueError: t must be a 1-D array of times, got shape (1, 1)
    """
    if isinstance(t, (int, float, np.integer, np.floating)) and not isinstance(t, (bool, np.bool_)):
        t = [t]
    if type(t) is np.ndarray and t.dtype == np.float64:
        arr = t
    else:
        arr = real_array(t, "t")
    if arr.ndim == 0:
        arr = arr.reshape(1)
    if arr.ndim != 1:
        raise ValueError(f"t must be a 1-D array of times, got shape {arr.shape}")
    if not all_finite(arr):
        i = int(np.argmax(~np.isfinite(arr)))
        raise ValueError(f"t must be finite: t[{i}] = {arr[i]}")
    return arr


def _robot(v, fn, name):
    return robot_arg(v, name, fn)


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
    arr = real_array(v, name, fn)
    if arr.ndim == 1 and arr.shape[0] == 3:
        arr = arr.reshape(3, 1)
    if arr.ndim != 2 or arr.shape[0] != 3:
        raise ValueError(f"{fn}: {name} must have shape (3, N), rows (xG, yG, phi) and their "
                         f"derivatives, one column a sample; got shape {arr.shape}")
    return arr


def _legcols(v, fn, name):
    return states(name, v, who=fn, finite=False, one=False)


def _real(v, fn, name):
    return real_array(v, name, fn)


def _scalar(v, fn, name):
    arr = real_array(v, name, fn)
    if arr.ndim != 0:
        raise TypeError(f"{fn}: {name} must be a real number, got an array of shape {arr.shape}")
    return float(arr)


def _vector(size):
    def check(v, fn, name):
        arr = real_array(v, name, fn)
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


# ---------------------------------------------------------------------------
# the library's checks of values: finiteness, singularity margins, strokes
# (moved here from geometry, velocities, kinematics and dynamics)
# ---------------------------------------------------------------------------
#: A pose with ``|sin(phi - pi/3)|`` below this is refused as type I singular.
TOL_TYPE_I = 1e-3

#: A pose whose normalised type II measure is below this in magnitude is refused.
TOL_TYPE_II = 1e-3

#: The type I orientations are phi = PHI_TYPE_I + k pi (k integer).
PHI_TYPE_I = math.pi / 3.0

_COORDS = ("xG", "yG", "phi")
_REALS = (float, int)


def robot_arg(robot, name="robot", who=None):
    """``robot`` if it is a :class:`~prp3lib.robot.Robot`, else a TypeError naming ``who`` (the function) and ``name``.

    Examples
    --------
    >>> robot_arg(None, who="f")
    Traceback (most recent call last):
    ...
    TypeError: f: robot must be a prp3lib.Robot, got NoneType
    """
    if not isinstance(robot, Robot):
        raise TypeError(f"{_prefix(who)}{name} must be a prp3lib.Robot, got {type(robot).__name__}")
    return robot


def triple(v):
    """The three floats of one finite state given as a float (3,) array or a list or tuple of 3 reals, else None.

    The fast path of the single-state functions: None sends the caller to
    :func:`states`, which raises the error that names what is wrong (or
    accepts an (N, 3) array).
    """
    t = type(v)
    if t is np.ndarray:
        if v.shape != (3,) or v.dtype != np.float64:
            return None
        a, b, c = v.tolist()
    elif t is list or t is tuple:
        if len(v) != 3:
            return None
        a, b, c = v
        if type(a) not in _REALS or type(b) not in _REALS or type(c) not in _REALS:
            return None
        a, b, c = float(a), float(b), float(c)
    else:
        return None
    if (a - a) + (b - b) + (c - c) == 0.0:     # NaN for an infinity or a NaN
        return a, b, c
    return None


def states(name, a, n=None, who=None, *, finite=True, one=True):
    """A float (N, 3) array of states (poses or leg values); with ``one``, a (3,) vector is one sample.

    ``n``: the number of rows required. TypeError for what is not real,
    ValueError for a wrong shape or (with ``finite``) a value that is not
    finite, naming ``who`` (the function, if given), ``name`` and the sample.

    Examples
    --------
    >>> states("q", [0.0, 0.1, 0.2]).shape
    (1, 3)
    >>> states("lam10", np.zeros((2, 2)), who="f", one=False)
    Traceback (most recent call last):
    ...
    ValueError: f: lam10 must have shape (N, 3) (columns xG, yG, phi or legs A, B, C), got shape (2, 2)
    """
    arr = real_array(a, name, who) if not (type(a) is np.ndarray and a.dtype == np.float64) else a
    if one and arr.ndim == 1 and arr.shape[0] == 3:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{_prefix(who)}{name} must have shape (N, 3) (columns {', '.join(_COORDS)} "
                         f"or legs A, B, C), got shape {arr.shape}")
    if n is not None and arr.shape[0] != n:
        raise ValueError(f"{_prefix(who)}{name} must have {n} rows like q, got {arr.shape[0]}")
    if finite and not np.isfinite(arr).all():
        k, j = np.argwhere(~np.isfinite(arr))[0]
        raise ValueError(f"{_prefix(who)}{name} is not finite at sample {k}, column {j}: {arr[k, j]}")
    return arr


def when(t, k):
    """`` at t = ... s (sample k)`` or `` at sample k``."""
    return f" at t = {t[k]:.6g} s (sample {k})" if t is not None else f" at sample {k}"


def raise_non_finite(q, t):
    """Raise ValueError naming the first non-finite pose component, if there is one."""
    bad = ~np.isfinite(q)
    if bad.any():
        k = int(np.argmax(bad.any(axis=0)))
        r = int(np.argmax(bad[:, k]))
        raise ValueError(f"pose is not finite: {_COORDS[r]} = {q[r, k]}{when(t, k)}")


def crossing_error(t, measure, kind, name):
    """The :class:`SingularityError` of the first change of sign of ``measure`` between samples, or None."""
    if t is None or measure.shape[0] < 2:
        return None
    neg = np.signbit(measure)
    flips = neg[1:] != neg[:-1]
    if not flips.any():
        return None
    k = int(np.argmax(flips))
    return SingularityError(
        f"{kind} singularity crossed between t = {t[k]:.6g} s and t = {t[k + 1]:.6g} s "
        f"(samples {k} and {k + 1}): {name} changes sign from {measure[k]:.3g} to "
        f"{measure[k + 1]:.3g}; no sample is within the tolerance, so sample the motion "
        "more finely to see where",
        kind=kind, time=float(t[k + 1]), index=k + 1, value=float(measure[k + 1]), limit=0.0)


def orientation_crossing_error(t, lo, hi, D, tol=TOL_TYPE_I):
    r"""The :class:`SingularityError` of the first step whose orientation range contains a type I orientation.

    Parameters
    ----------
    t : ndarray (N,)
        Times.
    lo, hi : ndarray (N - 1,)
        Lower and upper bounds of the orientation :math:`\phi` over each step
        ``[t[k], t[k+1]]``.
    D : ndarray (N,)
        :math:`\sin(\phi - \pi/3)` at the samples; a step with an end within
        ``tol`` is left to the tolerance test of that sample.

    Returns
    -------
    SingularityError or None
        Indexed at the sample ``k + 1`` that ends the first such step.

    Notes
    -----
    The type I orientations of Sect. 2, :math:`\phi = \pi/3 + k\pi`: an
    interval ``[lo, hi]`` contains one if the largest of them not above
    ``hi`` is at least ``lo``. Whatever the number of passages within a
    step, it is found if the bounds hold.

    Examples
    --------
    >>> err = orientation_crossing_error(np.array([0.0, 3.0]), np.array([0.0]), np.array([2 * np.pi]),
    ...                                  np.sin(np.array([0.0, 2 * np.pi]) - np.pi / 3))
    >>> err.kind, err.index, bool(np.isclose(np.sin(err.value - np.pi / 3), 0.0))
    ('type I', 1, True)
    """
    if t is None or lo.shape[0] == 0:
        return None
    with np.errstate(invalid="ignore"):
        kk = np.floor((hi - PHI_TYPE_I) / math.pi)
        crossed = PHI_TYPE_I + kk * math.pi >= lo
    if not crossed.any():
        return None
    near = np.abs(D) < tol
    crossed &= ~(near[1:] | near[:-1])
    if not crossed.any():
        return None
    k = int(np.argmax(crossed))
    k_lo, k_hi = int(math.ceil((lo[k] - PHI_TYPE_I) / math.pi)), int(kk[k])
    phi_s = PHI_TYPE_I + k_lo * math.pi
    which = (f"phi = pi/3 + {k_lo} pi = {phi_s:.6g} rad" if k_lo == k_hi else
             f"{k_hi - k_lo + 1} of them, phi = pi/3 + k pi for k = {k_lo} to {k_hi}")
    return SingularityError(
        f"type I singularity crossed between t = {t[k]:.6g} s and t = {t[k + 1]:.6g} s "
        f"(samples {k} and {k + 1}): the orientation ranges over [{lo[k]:.6g}, {hi[k]:.6g}] rad "
        f"there and so passes a type I orientation ({which}), where every rail is parallel "
        "to its platform edge; no sample is within the tolerance, so sample the motion more "
        "finely to see where",
        kind="type I", time=float(t[k + 1]), index=k + 1, value=phi_s, limit=tol)


def type_i_error(t, D, tol=TOL_TYPE_I):
    """The :class:`SingularityError` of the first sample with ``|D| < tol`` (or a NaN), or None."""
    if D.size == 0 or np.abs(D).min() >= tol:          # one pass when nothing is wrong
        return None
    k = int(np.argmax(~(np.abs(D) >= tol)))
    return SingularityError(
        f"type I singularity{when(t, k)}: |sin(phi - pi/3)| = {abs(D[k]):.3g} < {tol:g}; "
        "every slider rail is parallel to its platform edge, so the legs' "
        "inverse geometry of eq. (10) has no unique solution",
        kind="type I", time=None if t is None else float(t[k]), index=k,
        value=float(D[k]), limit=tol)


def first_failure(errors):
    """The error of the earliest sample among ``errors`` (None entries ignored), naming the others there.

    The error returned is the first in the order given of those at the
    earliest sample; the others at that sample are kept in its ``also``
    attribute and their messages appended to its own; the first failures of
    the other checks, later along the motion, in its ``later`` attribute
    (sorted by sample).

    Examples
    --------
    >>> from prp3lib.errors import PRP3Error
    >>> e = first_failure([PRP3Error("late", index=5), None, PRP3Error("early", index=2)])
    >>> str(e), e.index
    ('early', 2)
    """
    errors = [e for e in errors if e is not None]
    if not errors:
        return None
    k = min(e.index for e in errors)
    at = [e for e in errors if e.index == k]
    first = at[0]
    first.later = tuple(sorted((e for e in errors if e.index != k), key=lambda e: e.index))
    if len(at) > 1:
        first.args = (first.args[0] + "; at the same sample also: "
                      + "; ".join(str(e) for e in at[1:]),)
        if isinstance(first, PRP3Error):
            first.also = tuple(at[1:])
    return first


def raise_type_i(t, D, tol=TOL_TYPE_I):
    """Raise the type I error (a sample within ``tol``, or a change of sign) of a motion, if any."""
    err = first_failure([type_i_error(t, D, tol), crossing_error(t, D, "type I", "sin(phi - pi/3)")])
    if err is not None:
        raise err


def stroke_error(robot, lam10, lam32, t=None):
    """The error of the first sample at which a stroke is left (naming every leg out there), or None.

    A :class:`WorkspaceError`, or a :class:`ValueError` for a value that is not finite.
    """
    lo, hi = robot.lam_min, robot.lam_max
    arrs = (("lam10", np.asarray(lam10), "slider leaves its base edge"),
            ("lam32", np.asarray(lam32), "collar leaves its platform edge"))
    bads = []
    for name, arr, what in arrs:
        if arr.size == 0 or (lo <= arr.min() and arr.max() <= hi):
            continue
        bads.append((name, arr, what, ~((arr >= lo) & (arr <= hi))))
    if not bads:
        return None
    k = min(int(np.argmax(bad.any(axis=1))) for *_, bad in bads if bad.any())
    found = []
    for name, arr, what, bad in bads:
        for j in np.flatnonzero(bad[k]):
            v = arr[k, j]
            if not math.isfinite(v):
                err = ValueError(f"leg {LEGS[j]}: {name} is not finite{when(t, k)}: {v}")
                err.index, err.time = k, None if t is None else float(t[k])
            else:
                err = WorkspaceError(
                    f"leg {LEGS[j]}: {what}{when(t, k)}: {name} = {v:.4g} m, "
                    f"stroke [{lo:.4g}, {hi:.4g}] m",
                    leg=LEGS[j], time=None if t is None else float(t[k]), index=int(k),
                    value=float(v), limit=(lo, hi))
            found.append(err)
    return first_failure(found)


@checked
def check_strokes(robot: Robot, lam10, lam32, t=None):
    """Raise :class:`WorkspaceError` if a slider leaves its base edge or a collar its platform edge.

    Both strokes are ``[-l0/sqrt(3), 2 l0/sqrt(3)]`` (the triangles' edges). A
    value that is not finite raises :class:`ValueError`.

    Examples
    --------
    >>> check_strokes(Robot(), np.array([[0.0, 0.4, 0.0]]), np.zeros((1, 3)), np.array([0.5]))
    Traceback (most recent call last):
    ...
    prp3lib.errors.WorkspaceError: leg B: slider leaves its base edge at t = 0.5 s (sample 0): lam10 = 0.4 m, stroke [-0.1732, 0.3464] m
    """
    err = stroke_error(robot, lam10, lam32, t)
    if err is not None:
        raise err


def step_bounds(phi):
    """Bounds (lo, hi) of the orientation over each step between samples, from its ends: (N - 1,) each."""
    return np.minimum(phi[:-1], phi[1:]), np.maximum(phi[:-1], phi[1:])


def geometry_errors(robot, g, t, bounds):
    """The first failure of each check of a geometry: (type I, type I crossing, strokes).

    ``bounds`` are the orientation bounds (lo, hi) over each step between
    samples (:func:`step_bounds` of the samples' orientations, or a law's
    own); no crossing is looked for without times or bounds. Each entry is an
    error or None; see :func:`first_failure`.
    """
    D = g.D
    cross = None
    if t is not None and bounds is not None:
        cross = orientation_crossing_error(t, bounds[0], bounds[1], D)
    stroke = None
    lo, hi = robot.lam_min, robot.lam_max
    l10, l32 = g.lam10.T, g.lam32.T
    if l10.size and not (lo <= l10.min() and l10.max() <= hi and lo <= l32.min() and l32.max() <= hi):
        stroke = stroke_error(robot, g.lam10, g.lam32, t)
    return type_i_error(t, D, TOL_TYPE_I), cross, stroke


def type_ii_errors(mu, t=None, tol=TOL_TYPE_II):
    """The first failure of the type II checks: ``|mu| < tol`` at a sample, a change of sign between two.

    Returns a list of two errors or None (see :func:`first_failure`).
    A change of sign is also where det K passes through a pole, at a type I
    orientation; the type I test names it at the same sample.
    """
    if mu.size == 0 or np.abs(mu).min() >= tol:      # one pass when nothing is wrong
        return [None, crossing_error(t, mu, "type II", "the normalised det K")]
    k = int(np.argmax(~(np.abs(mu) >= tol)))
    return [SingularityError(
        f"type II singularity{when(t, k)}: normalised det K = {mu[k]:.3g}, |.| < {tol:g}; "
        "the lines through the three collars normal to the platform edges are "
        "(nearly) concurrent, so the platform's force system cannot be solved (for this "
        "robot det K vanishes only at a type I singularity, phi = pi/3 + 2k pi, which the "
        "motion approaches here)",
        kind="type II", time=None if t is None else float(t[k]), index=k,
        value=float(mu[k]), limit=tol),
        crossing_error(t[:k + 1] if t is not None else None, mu[:k + 1], "type II",
                       "the normalised det K")]


def state_errors(robot, geom, type_ii):
    """The library's checks of states that are not a motion: type I, type II, then strokes.

    The singularities come first: there the model itself fails, in or out of
    the strokes. Raises the first failure.
    """
    raise_type_i(None, np.asarray(geom.D), TOL_TYPE_I)
    err = first_failure(type_ii_errors(type_ii))
    if err is not None:
        raise err
    check_strokes(robot, geom.lam10, geom.lam32)


def margins_pass(margin, D, mu):
    """True if one state is inside the strokes and clear of both singularities (the single-state checks)."""
    return margin >= 0.0 and abs(D) >= TOL_TYPE_I and abs(mu) >= TOL_TYPE_II


def non_finite_error(kin, buffers, rows):
    """ValueError naming the first output that is not finite (a robot or motion beyond float64).

    ``buffers``: ``(what, array)`` pairs, ``rows[what]`` the names of the
    rows of the array (``(name, leg or None)``).
    """
    for what, buf in buffers:
        if buf.size == 0 or all_finite(buf):
            continue
        flat = buf.reshape(-1, buf.shape[-1])
        bad = ~np.isfinite(flat)
        k = int(np.argmax(bad.any(axis=0)))
        r = int(np.argmax(bad[:, k]))
        name, j = rows[what][r]
        leg = f" of leg {LEGS[j]}" if j is not None else ""
        raise ValueError(
            f"{name}{leg} is not finite at t = {kin.t[k]:.6g} s (sample {k}): {flat[r, k]}; "
            f"the robot ({kin.robot}) or the motion (max |q| = {np.abs(kin.q).max():.3g}, "
            f"|qd| = {np.abs(kin.qd).max():.3g}, |qdd| = {np.abs(kin.qdd).max():.3g}) is beyond "
            "the range of float64 arithmetic")


# ---------------------------------------------------------------- direct kinematics
def leg_states(v, fn, name, *, finite=False):
    """One state ``(3,)`` or N states ``(N, 3)`` of leg values as an (N, 3) float64 array, and whether it was one.

    ``finite``: refuse a value that is not finite here (else the caller names the leg).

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
    arr = real_array(v, name, fn)
    return states(name, arr, who=fn, finite=finite), arr.ndim == 1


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


def flag(v, name, who=None):
    """``v`` if it is a bool (Python's or numpy's), else a TypeError naming ``name`` and the value.

    Examples
    --------
    >>> flag(False, "check")
    False
    >>> flag("no", "check", "forward_dynamics")
    Traceback (most recent call last):
    ...
    TypeError: forward_dynamics: check must be True or False, got 'no'
    """
    if v is True or v is False:
        return v
    if isinstance(v, np.bool_):
        return bool(v)
    raise TypeError(f"{_prefix(who)}{name} must be True or False, got {v!r}")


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
    """A time array checked by :func:`as_time` and non-decreasing.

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


# ---------------------------------------------------------------------------
# past the paper: a wrench applied to the platform, as a function of time
# ---------------------------------------------------------------------------
class Wrench:
    r"""A wrench applied to the platform as a function of time, checked at every call.

    ``wrench(t)`` of the user's function must return 3 finite real numbers
    :math:`(F_{ex}, F_{ey}, M_e)`: the force at G (N, base frame) and the
    moment (N m) applied *to* the platform by its surroundings (a tool, a
    contact, a spring). A ``Wrench`` called at ``t`` returns them as a tuple
    of floats; :meth:`rows` gives them at the times of an array, (3, N).

    Raises
    ------
    TypeError
        At construction for a wrench that is not callable; at a call for a
        value that is not 3 real numbers (naming the time and the value).
    ValueError
        At a call for a value of another length, or NaN or infinite, naming
        the time and the value.

    Examples
    --------
    >>> w = Wrench(lambda t: (0.0, -5.0 * t, 0.0), "simulate")
    >>> w(0.5)
    (0.0, -2.5, 0.0)
    >>> Wrench(lambda t: (0.0, float("nan"), 0.0), "simulate")(0.25)
    Traceback (most recent call last):
    ...
    ValueError: simulate: the wrench at t = 0.25 s is (0.0, nan, 0.0); it must be 3 finite numbers (Fx, Fy, Mz)
    >>> Wrench((0.0, 1.0, 0.0), "simulate")
    Traceback (most recent call last):
    ...
    TypeError: simulate: wrench must be a function of time t -> (Fx, Fy, Mz) (N, N, N m), got tuple
    """

    __slots__ = ("fn", "who")

    def __init__(self, fn, who=None):
        if isinstance(fn, Wrench):
            fn = fn.fn
        if not callable(fn):
            raise TypeError(f"{_prefix(who)}wrench must be a function of time t -> (Fx, Fy, Mz) "
                            f"(N, N, N m), got {type(fn).__name__}")
        self.fn, self.who = fn, who

    def __call__(self, t):
        v = self.fn(t)
        p = _prefix(self.who)
        try:
            values = tuple(v)
        except TypeError:
            raise TypeError(f"{p}the wrench at t = {t:.6g} s is {v!r}; it must be 3 finite "
                            "numbers (Fx, Fy, Mz)") from None
        if len(values) != 3:
            raise ValueError(f"{p}the wrench at t = {t:.6g} s is {v!r}; it must be 3 finite "
                             "numbers (Fx, Fy, Mz)")
        if not all(isinstance(x, (numbers.Real, np.integer, np.floating))
                   and not isinstance(x, (bool, np.bool_)) for x in values):
            raise TypeError(f"{p}the wrench at t = {t:.6g} s is {v!r}; it must be 3 finite "
                            "real numbers (Fx, Fy, Mz)")
        out = tuple(float(x) for x in values)
        if not all(math.isfinite(x) for x in out):
            raise ValueError(f"{p}the wrench at t = {t:.6g} s is {out!r}; it must be 3 finite "
                             "numbers (Fx, Fy, Mz)")
        return out

    def rows(self, t):
        """The wrench at the times ``t`` (N,), as (3, N) rows ``Fex, Fey, Me``."""
        t = np.asarray(t, dtype=float).reshape(-1)
        return np.array([self(float(tk)) for tk in t], dtype=float).reshape(-1, 3).T.copy()


def wrench_arg(wrench, who=None):
    """``None``, or a :class:`Wrench` checking ``wrench`` (a callable of time) at every call."""
    return None if wrench is None else Wrench(wrench, who)


def wrench_values(wrench, n, who=None):
    """A wrench given as values at N states (past the paper): None or a finite (3, N) array of rows.

    ``wrench`` is (3,) (one state, or the same at every state) or (N, 3),
    columns (Fx, Fy, Mz).

    Examples
    --------
    >>> wrench_values([1.0, 2.0, 0.5], 2).tolist()
    [[1.0, 1.0], [2.0, 2.0], [0.5, 0.5]]
    >>> wrench_values([1.0, float("inf"), 0.5], 1, "bias_forces")
    Traceback (most recent call last):
    ...
    ValueError: bias_forces: wrench must be finite, got inf at index (1,)
    """
    if wrench is None:
        return None
    arr = finite_array(wrench, "wrench", who)
    if arr.shape == (3,):
        return np.repeat(arr[:, None], n, axis=1)
    if arr.shape != (n, 3):
        raise ValueError(f"{_prefix(who)}wrench must have shape (3,) or ({n}, 3) (columns Fx, Fy, "
                         f"Mz), got shape {arr.shape}")
    return arr.T.copy()
