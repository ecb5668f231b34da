r"""Inverse geometry, eq. (7)-(10), and the stroke checks.

Given the platform pose :math:`(x_0^G, y_0^G, \phi)` the collars turn with
the platform, :math:`\varphi_{21} = \phi` (eq. 7), and each leg's loop
closure (eq. 8) reduces in the plane to two scalar equations (eq. 10):

.. math::

   (l_0/\sqrt3 + \lambda_{10}) e_i + \lambda_{32} d_i = A_3 - A_0,
   \qquad d_i = (\cos(\alpha_i + \phi - \pi/3), \sin(\alpha_i + \phi - \pi/3)).

The 2x2 system has determinant :math:`e_i \times d_i = \sin(\phi - \pi/3)`,
the same for all three legs; it vanishes when a rail is parallel to its
platform edge (the type I singularity), which the solver refuses within
:data:`TOL_TYPE_I`.

All functions here work on component arrays: the pose ``q`` has shape
``(3, N)`` and the joint values come back as ``(N, 3)``, one column a leg.
"""

from __future__ import annotations

import math

import numpy as np

from .checks import checked as _checked
from . import _kernel
from .errors import PRP3Error, SingularityError, WorkspaceError
from .frames import a10, a20, a30, u3
from .robot import E_RAIL, LEGS, SQRT3, Robot

__all__ = ["TOL_TYPE_I", "LegGeometry", "leg_geometry", "phi21", "lam10", "lam32",
           "r10", "r32", "r3G", "loop_closure_residual", "check_strokes", "sin_type_i", "raise_crossing", "orientation_crossing_error", "translation_shift", "lam32_sum"]

#: A pose with ``|sin(phi - pi/3)|`` below this is refused as type I singular.
TOL_TYPE_I = 1e-3


class LegGeometry:
    """Positions along a motion in component form; every array is (N, 3).

    Attributes
    ----------
    lam10, lam32 : ndarray
        Joint displacements (m), eq. (10).
    dx, dy : ndarray
        Platform edge directions d_i (the platform's z3 axes in the base).
    rx, ry : ndarray
        Vectors G -> A1 (= G -> A2) in the base frame (m).
    D : ndarray, shape (N,)
        ``sin(phi - pi/3)``, the determinant of every leg's 2x2 system.

    Notes
    -----
    The (N, 3) arrays made by :func:`leg_geometry` are transposed views of
    leg-major (3, N) buffers, so that a leg's column ``[:, j]`` is contiguous.
    """

    __slots__ = ("lam10", "lam32", "dx", "dy", "rx", "ry", "D", "c", "s", "_invD")


def _inv_D(geom):
    """1 / D of a geometry, (N,), kept on the geometry after the first call."""
    inv = getattr(geom, "_invD", None)
    if inv is None:
        inv = 1.0 / geom.D
        try:
            geom._invD = inv
        except AttributeError:   # pragma: no cover - a foreign geometry object
            pass
    return inv


@_checked
def sin_type_i(phi):
    r"""The type I measure :math:`\sin(\phi - \pi/3)`: zero when every rail is parallel to its edge.

    Examples
    --------
    >>> float(sin_type_i(np.pi / 3))
    0.0
    """
    return np.sin(np.asarray(phi, dtype=float) - math.pi / 3.0)


def _when(t, k):
    return f" at t = {t[k]:.6g} s (sample {k})" if t is not None else f" at sample {k}"


def _raise_non_finite(q, t):
    """Raise ValueError naming the first non-finite pose component, if there is one."""
    bad = ~np.isfinite(q)
    if bad.any():
        k = int(np.argmax(bad.any(axis=0)))
        r = int(np.argmax(bad[:, k]))
        raise ValueError(f"pose is not finite: {('xG', 'yG', 'phi')[r]} = {q[r, k]}{_when(t, k)}")


def _crossing_error(t, measure, kind, name):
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


@_checked
def raise_crossing(t, measure, kind, name):
    """Raise :class:`SingularityError` if ``measure`` changes sign between two samples of a motion.

    A motion can step over a singularity without any sample falling within the
    tolerance; the measure is continuous in time, so a change of sign between
    consecutive samples means that it vanished in between (an even number of
    zeros between two samples leaves no change of sign: the motions of the
    library are checked by their orientation instead, see
    :func:`orientation_crossing_error`). The error's ``index`` and ``time`` are
    those of the first sample past the crossing. Nothing is checked without
    times (a grid of poses is not a motion).

    Examples
    --------
    >>> raise_crossing(np.array([0.0, 1.0, 2.0]), np.array([-0.2, -0.1, 0.3]), "type I", "sin(phi - pi/3)")
    Traceback (most recent call last):
    ...
    prp3lib.errors.SingularityError: type I singularity crossed between t = 1 s and t = 2 s (samples 1 and 2): sin(phi - pi/3) changes sign from -0.1 to 0.3; no sample is within the tolerance, so sample the motion more finely to see where
    """
    err = _crossing_error(t, measure, kind, name)
    if err is not None:
        raise err


#: The type I orientations are phi = PHI_TYPE_I + k pi (k integer).
PHI_TYPE_I = math.pi / 3.0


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


def _type_i_error(t, D, tol):
    """The :class:`SingularityError` of the first sample with ``|D| < tol`` (or a NaN), or None."""
    if D.size == 0 or np.abs(D).min() >= tol:          # one pass when nothing is wrong
        return None
    k = int(np.argmax(~(np.abs(D) >= tol)))
    return SingularityError(
        f"type I singularity{_when(t, k)}: |sin(phi - pi/3)| = {abs(D[k]):.3g} < {tol:g}; "
        "every slider rail is parallel to its platform edge, so the legs' "
        "inverse geometry of eq. (10) has no unique solution",
        kind="type I", time=None if t is None else float(t[k]), index=k,
        value=float(D[k]), limit=tol)


def _indexed_value_error(message, index, time):
    err = ValueError(message)
    err.index, err.time = index, time
    return err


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


def _raise_type_i(t, D, tol):
    err = first_failure([_type_i_error(t, D, tol), _crossing_error(t, D, "type I", "sin(phi - pi/3)")])
    if err is not None:
        raise err


def _leg_constants(robot):
    """The per-leg constants of eq. (10) for a robot (see :func:`prp3lib._kernel.constants`)."""
    return _kernel.constants(robot.l0)


def _pose_trig(robot, q, t, check, out=None):
    """Pose rows (checked finite) and cos, sin, D = sin(phi - pi/3) of the whole motion.

    ``out``, if given, is a (3, N) array to hold (c, s, D).
    """
    q = np.asarray(q, dtype=float)
    x, y, phi = q
    n = phi.shape[0]
    if check and n and not math.isfinite(np.add.reduce(q, axis=None)):
        _raise_non_finite(q, t)
    c, s, D = np.empty((3, n)) if out is None else out
    _kernel.trig(phi, c, s, D, np.empty(_kernel.block_len(n)))
    return q, x, y, c, s, D


def _new_geometry(c, s, D, n, bufs=None):
    """A LegGeometry with empty leg-major buffers; returns it and the six (3, N) buffers."""
    bufs = list(np.empty((6, 3, n))) if bufs is None else bufs
    g = LegGeometry()
    g.c, g.s, g.D, g._invD = c, s, D, None
    g.dx, g.dy, g.rx, g.ry, g.lam10, g.lam32 = (b.T for b in bufs)
    return g, bufs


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
        stroke = _stroke_error(robot, g.lam10, g.lam32, t)
    return _type_i_error(t, D, TOL_TYPE_I), cross, stroke


@_checked
def leg_geometry(robot: Robot, q, t=None, *, check=True):
    r"""Solve eq. (10) for all legs and samples; returns a :class:`LegGeometry`.

    Parameters
    ----------
    robot : Robot
    q : array_like, shape (3, N)
        Platform pose rows (xG, yG, phi).
    t : ndarray, optional
        Times, used only in error messages.
    check : bool
        Raise :class:`SingularityError` near a type I singularity and
        :class:`WorkspaceError` outside the strokes (default True), and
        :class:`ValueError` for a pose that is not finite.

    Notes
    -----
    Eq. (7)-(10), solved by Cramer's rule with determinant
    :math:`\sin(\phi - \pi/3)`.

    Examples
    --------
    >>> g = leg_geometry(Robot(), np.zeros((3, 1)))
    >>> bool(np.allclose(g.lam10, 0.0) and np.allclose(g.lam32, 0.0))
    True
    """
    q, x, y, c, s, D = _pose_trig(robot, q, t, check)
    n = D.shape[0]
    g, (dx, dy, rx, ry, l10, l32) = _new_geometry(c, s, D, n)
    K, l0 = _leg_constants(robot), robot.l0
    m = _kernel.block_len(n)
    invD = np.empty(m)
    wx, wy, X, Y, T = np.empty((5, 3, m))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):   # checked below
        for b in _kernel.blocks(n):
            k = b.stop - b.start
            iD = np.divide(1.0, D[b], out=invD[:k])
            _kernel.positions(K, l0, x[b], y[b], c[b], s[b], iD, dx[:, b], dy[:, b], rx[:, b],
                              ry[:, b], l10[:, b], l32[:, b], wx[:, :k], wy[:, :k], X[:, :k],
                              Y[:, :k], T[:, :k])
    if check:
        err = first_failure(geometry_errors(robot, g, t, None if t is None or n < 2 else step_bounds(q[2])))
        if err is not None:
            raise err
    return g


@_checked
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
    err = _stroke_error(robot, lam10, lam32, t)
    if err is not None:
        raise err


def _stroke_error(robot, lam10, lam32, t=None):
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
    first = None
    found = []
    for name, arr, what, bad in bads:
        for j in np.flatnonzero(bad[k]):
            v = arr[k, j]
            if not math.isfinite(v):
                err = _indexed_value_error(f"leg {LEGS[j]}: {name} is not finite{_when(t, k)}: {v}",
                                           k, None if t is None else float(t[k]))
            else:
                err = WorkspaceError(
                    f"leg {LEGS[j]}: {what}{_when(t, k)}: {name} = {v:.4g} m, "
                    f"stroke [{lo:.4g}, {hi:.4g}] m",
                    leg=LEGS[j], time=None if t is None else float(t[k]), index=int(k),
                    value=float(v), limit=(lo, hi))
            found.append(err)
    first = first_failure(found)
    return first


@_checked
def phi21(q):
    r"""Collar angles :math:`\varphi_{21}^i = \phi`, eq. (7); (N, 3), equal columns.

    Examples
    --------
    >>> phi21(np.array([[0.0], [0.0], [0.2]])).tolist()
    [[0.2, 0.2, 0.2]]
    """
    phi = np.asarray(q, dtype=float)[2]
    return np.broadcast_to(phi[:, None], (phi.shape[0], 3))


@_checked
def lam10(robot: Robot, q):
    r"""Slider displacements :math:`\lambda_{10}^i` (m), eq. (10); (N, 3).

    Notes
    -----
    Eq. (10), the planar form of the loop closure eq. (8).

    Examples
    --------
    >>> lam10(Robot(), np.array([[0.0], [0.025], [0.0]])).round(5).tolist()
    [[0.02887, -0.01443, -0.01443]]
    """
    return leg_geometry(robot, q).lam10


@_checked
def lam32(robot: Robot, q):
    r"""Positions :math:`\lambda_{32}^i = (A_3 - A_2)\cdot d_i` (m) of the platform in the collars, eq. (10); (N, 3).

    The signed distance from collar *i* (:math:`A_2`) to the platform point
    :math:`A_3` along the edge direction :math:`d_i`; its rate :math:`v_{32}`
    is the platform's slip relative to the collar, not the collar's.

    Examples
    --------
    >>> lam32(Robot(), np.array([[0.0], [0.025], [0.0]])).round(5).tolist()
    [[-0.01443, 0.02887, -0.01443]]
    """
    return leg_geometry(robot, q).lam32


@_checked
def r10(robot: Robot, lam10_i, leg):
    r"""Position of :math:`A_1` in the base, :math:`\vec r_{00} + (l_0/\sqrt3 + \lambda_{10}) a_{10}^T u_3`, eq. (9).

    Examples
    --------
    >>> r10(Robot(), 0.0, 0).round(4).tolist()
    [0.0866, -0.15, 0.0]
    """
    j = LEGS.index(leg) if isinstance(leg, str) else leg
    A0 = np.array([*robot.r00[j], 0.0])
    lam = np.asarray(lam10_i, dtype=float)[..., None]
    return A0 + (robot.l0 / SQRT3 + lam) * (a10(robot.alpha[j]).T @ u3)


@_checked
def r32(lam32_i):
    r""":math:`\vec r_{32} = \lambda_{32}\, a_{32}^T u_3`, eq. (9), in the collar frame.

    Examples
    --------
    >>> r32(0.1).round(3).tolist()   # the edge is turned -pi/3 from the collar's x2
    [0.05, -0.087, 0.0]
    """
    from .frames import a32
    return np.asarray(lam32_i, dtype=float)[..., None] * (a32().T @ u3)


@_checked
def r3G(robot: Robot):
    r""":math:`\vec r_3^{G} = \tfrac12 l_0 [0, 1, -1/\sqrt3]^T`, the vector A3 -> G in the platform frame, eq. (9).

    Examples
    --------
    >>> r3G(Robot()).round(4).tolist()
    [0.0, 0.15, -0.0866]
    """
    return 0.5 * robot.l0 * np.array([0.0, 1.0, -1.0 / SQRT3])


@_checked
def loop_closure_residual(robot: Robot, q, lam10_, lam32_):
    r"""Residual of the vector loop of eq. (8) written with the 3x3 matrices, (N, 3 legs, 3) in m.

    :math:`\vec r_{10} + a_{10}^T\vec r_{21} + a_{20}^T \vec r_{32} + a_{30}^T \vec r_3^G - \vec r_0^G`
    with :math:`\vec r_{21} = 0`.

    Notes
    -----
    Eq. (8)-(9). An independent check of the closed form of eq. (10).

    Examples
    --------
    >>> q = np.array([[0.01], [0.02], [0.1]])
    >>> g = leg_geometry(Robot(), q)
    >>> float(np.abs(loop_closure_residual(Robot(), q, g.lam10, g.lam32)).max()) < 1e-15
    True
    """
    q = np.asarray(q, dtype=float)
    phi = q[2][:, None]                              # (N, 1)
    rG = np.stack([q[0], q[1], np.zeros_like(q[0])], axis=1)[:, None, :]
    out = np.empty(lam10_.shape + (3,))
    rg3 = r3G(robot)
    for j in range(3):
        al = robot.alpha[j]
        A20 = a20(al, phi[:, 0])                     # (N, 3, 3)
        A30 = a30(al, phi[:, 0])
        term1 = r10(robot, lam10_[:, j], j)
        term3 = np.einsum("nki,nk->ni", A20, r32(lam32_[:, j]))
        term4 = np.einsum("nki,k->ni", A30, rg3)
        out[:, j, :] = term1 + term3 + term4 - rG[:, 0, :]
    return out


# ---------------------------------------------------------------------------
# closed forms derived by hand in the book (chapters 3-4)
# ---------------------------------------------------------------------------
def _cross(a, b):
    """2-D cross product a_x b_y - a_y b_x along the last axis."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


@_checked
def translation_shift(phi, delta):
    r"""Change of the joint values when the platform is translated by :math:`\Delta` at fixed :math:`\phi`.

    Parameters
    ----------
    phi : float
        Platform orientation (rad), away from the type I orientations.
    delta : sequence of 2 floats
        Translation :math:`\Delta = (\Delta x, \Delta y)` of G (m).

    Returns
    -------
    dlam10, dlam32 : ndarray, shape (3,)
        :math:`\Delta\lambda_{10}^i = (\Delta\times d_i)/\sin(\phi-\pi/3)` and
        :math:`\Delta\lambda_{32}^i = (e_i\times\Delta)/\sin(\phi-\pi/3)` (m),
        legs A, B, C.

    Notes
    -----
    Eq. (10) is linear in :math:`(x_0^G, y_0^G)` at fixed :math:`\phi`, and a
    translation adds :math:`\Delta` to every right-hand side; Cramer's rule with
    the determinant :math:`e_i\times d_i = \sin(\phi-\pi/3)` gives the shifts.
    Since :math:`\sum_i e_i = 0`, the shifts of :math:`\lambda_{32}` add up to zero.

    Examples
    --------
    >>> d10, d32 = translation_shift(0.0, (0.0, 0.05))
    >>> d10.round(5).tolist()       # vertical: (y / sqrt3) (2, -1, -1)
    [0.05774, -0.02887, -0.02887]
    >>> abs(float(d32.sum())) < 1e-15
    True
    """
    phi = float(phi)
    delta = np.asarray(delta, dtype=float).reshape(2)
    D = math.sin(phi - math.pi / 3.0)
    if abs(D) < 1e-12:
        raise ValueError(f"phi = {phi} is a type I orientation: sin(phi - pi/3) = 0")
    ang = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0]) + phi - math.pi / 3.0
    d = np.stack([np.cos(ang), np.sin(ang)], axis=1)
    dlam10 = _cross(np.broadcast_to(delta, (3, 2)), d) / D
    dlam32 = _cross(E_RAIL, np.broadcast_to(delta, (3, 2))) / D
    return dlam10, dlam32


@_checked
def lam32_sum(robot: Robot, phi):
    r"""Closed form of :math:`\sum_i \lambda_{32}^i` (m), the same at every position of G.

    Notes
    -----
    From eq. (10) at G = O, :math:`\lambda_{32}^i\sin(\phi-\pi/3) =
    l_0/2 + (l_0/\sqrt3)\sin(\phi - 2\pi/3)` for every leg, and a translation
    does not change the sum (:func:`translation_shift`); hence
    :math:`\sum_i\lambda_{32}^i = \tfrac{\sqrt3}{2}l_0 + \tfrac32 l_0\tan\tfrac{\phi-\pi/3}{2}`.

    Examples
    --------
    >>> round(float(lam32_sum(Robot(), 0.0)), 12)
    0.0
    >>> round(float(lam32_sum(Robot(), np.pi / 6)), 5)     # 3 x 0.04641 m
    0.13923
    """
    phi = np.asarray(phi, dtype=float)
    return 0.5 * SQRT3 * robot.l0 + 1.5 * robot.l0 * np.tan(0.5 * (phi - math.pi / 3.0))
