r"""Singularities and workspace maps (Sect. 2 of the paper, after eq. 14).

Collecting eq. (14) over the legs gives :math:`J_q\,\dot\lambda_{10} = J_x\,\dot{\vec x}`
with :math:`\dot{\vec x} = (\dot x^G, \dot y^G, \dot\phi)`. For this robot

* :math:`J_q = \sin(\phi - \pi/3)\, I`: it vanishes when every rail is parallel
  to its platform edge. This is the **type I** (serial) singularity: a leg's
  2x2 system of eq. (10) and (14) degenerates, so the joint values and rates
  are no longer determined by the pose (a collar and its slider can move
  together along the common direction while the platform stays still). It
  depends on :math:`\phi` alone.
* :math:`J_x = -K` (up to the same factor), where row *i* of :math:`K` is
  :math:`[n_i^T, (A_1-G)\cdot d_i]`. When :math:`\det K = 0` the lines through
  the collars normal to the platform edges meet in one point; the platform can
  then turn about it with the sliders locked. This is the **type II**
  (parallel) singularity. Here :math:`\det K` is proportional to
  :math:`\sqrt3 l_0/2 - \sum_i \lambda_{32}^i`.

The maps below sample these measures over a grid of platform positions at a
fixed orientation and mark the points that lie inside the strokes.
"""

from __future__ import annotations

import math

import numpy as np

from .checks import checked as _checked
from .checks import raise_type_i
from .geometry import cross2, leg_geometry, sin_type_i
from .robot import SQRT3, Robot
from .velocities import type_ii_measure

__all__ = ["type_i_measure", "type_ii_measure", "WorkspaceMap", "workspace_map",
           "type_ii_locus_sum", "type_ii_measure_phi", "workspace_polygon", "workspace_area", "reach", "condition_number"]


@_checked
def type_i_measure(phi):
    r"""Type I measure :math:`\sin(\phi - \pi/3)`; zero at :math:`\phi = \pi/3 + k\pi`.

    Examples
    --------
    >>> round(float(type_i_measure(0.0)), 4)
    -0.866
    """
    return sin_type_i(phi)


@_checked
def type_ii_locus_sum(robot: Robot):
    r"""The value of :math:`\sum_i\lambda_{32}^i` on the type II locus, :math:`\sqrt3\,l_0/2` (m).

    Examples
    --------
    >>> round(type_ii_locus_sum(Robot()), 4)
    0.2598
    """
    return math.sqrt(3.0) * robot.l0 / 2.0


class WorkspaceMap:
    """Samples of a constant-orientation map.

    Attributes
    ----------
    x, y : ndarray (ny, nx)
        Grid of platform centre positions (m).
    phi : float
        Orientation (rad).
    inside : ndarray of bool (ny, nx)
        True where every slider and collar is inside its stroke.
    type_ii : ndarray (ny, nx)
        Normalised type II measure (1 at the central configuration).
    type_i : float
        Type I measure at this orientation.
    margin : ndarray (ny, nx)
        Smallest distance of any joint to a stroke end (m), negative outside.
    """

    __slots__ = ("x", "y", "phi", "inside", "type_ii", "type_i", "margin")


@_checked
def workspace_map(robot: Robot, phi=0.0, *, half_width=None, n=121):
    r"""Workspace and type II measure over a square grid at a fixed orientation.

    Parameters
    ----------
    robot : Robot
    phi : float
        Platform orientation (rad). At a type I orientation
        (:math:`|\sin(\phi-\pi/3)| < 10^{-3}`) a :class:`~prp3lib.errors.SingularityError`
        is raised, since no point is reachable in a determined way.
    half_width : float, optional
        Half the side of the square (m); default ``l0``.
    n : int
        Samples per side.

    Notes
    -----
    Uses eq. (10) for the joint values and the stroke limits of
    :class:`~prp3lib.robot.Robot`; the measure is that of eq. (14)-(16).

    Examples
    --------
    >>> m = workspace_map(Robot(), 0.0, n=41)
    >>> bool(m.inside[20, 20]), m.inside.shape   # the centre is inside
    (True, (41, 41))
    """
    if not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    phi = float(phi)
    if not math.isfinite(phi):
        raise ValueError(f"phi must be finite, got {phi}")
    hw = robot.l0 if half_width is None else float(half_width)
    if not (hw > 0 and math.isfinite(hw)):
        raise ValueError(f"half_width must be a positive length, got {half_width!r}")
    with np.errstate(over="ignore", invalid="ignore"):         # checked below
        xs = np.linspace(-hw, hw, n)
    X, Y = np.meshgrid(xs, xs)
    q = np.stack([X.ravel(), Y.ravel(), np.full(X.size, phi)])
    raise_type_i(None, np.array([sin_type_i(phi)]), 1e-3)
    g = leg_geometry(robot, q, check=False)
    lo, hi = robot.lam_min, robot.lam_max
    margin = np.minimum(np.minimum(g.lam10 - lo, hi - g.lam10),
                        np.minimum(g.lam32 - lo, hi - g.lam32)).min(axis=1)
    m = WorkspaceMap()
    m.x, m.y, m.phi = X, Y, phi
    m.margin = margin.reshape(X.shape)
    m.inside = m.margin >= 0.0
    m.type_ii = type_ii_measure(robot, geom=g).reshape(X.shape)
    m.type_i = float(sin_type_i(phi))
    for name, arr in (("grid", xs), ("stroke margin", m.margin), ("type II measure", m.type_ii)):
        if not np.isfinite(arr).all():
            raise ValueError(f"workspace_map: half_width = {hw:g} m gives a {name} that is not "
                             "finite (beyond the range of float64); choose a smaller half_width")
    return m


# ---------------------------------------------------------------------------
# closed forms: the type II measure as a function of phi, the exact workspace
# polygon at constant orientation, and the conditioning of the Jacobian
# ---------------------------------------------------------------------------
@_checked
def type_ii_measure_phi(phi):
    r"""Closed form of the normalised type II measure, :math:`-\sqrt3\tan\frac{\phi - \pi/3}{2}`.

    It equals :func:`prp3lib.velocities.type_ii_measure` at every position of G:
    1 at :math:`\phi = 0`, zero at :math:`\phi = \pi/3`, a pole at
    :math:`\phi = -2\pi/3`. It does not depend on :math:`l_0`.

    Notes
    -----
    :math:`\det K` is proportional to :math:`\sqrt3 l_0/2 - \sum_i\lambda_{32}^i`
    (see :mod:`prp3lib.singularities`), with the sum of :func:`~prp3lib.geometry.lam32_sum`.

    Examples
    --------
    >>> round(float(type_ii_measure_phi(0.0)), 12)
    1.0
    >>> round(float(type_ii_measure_phi(-np.pi / 6)), 4)    # sqrt(3)
    1.7321
    """
    phi = np.asarray(phi, dtype=float)
    return -SQRT3 * np.tan(0.5 * (phi - math.pi / 3.0))


def _affine_joints(robot, phi):
    """Joint values as affine functions of G at fixed phi: lam = A @ (x, y) + b, 6 rows."""
    q = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [phi, phi, phi]])
    g = leg_geometry(robot, q, check=False)
    lam = np.concatenate([g.lam10, g.lam32], axis=1)        # (3 samples, 6 joints)
    b = lam[0]
    A = np.stack([lam[1] - b, lam[2] - b], axis=1)          # (6, 2)
    return A, b


def _clip(poly, a, c):
    """Keep the part of a convex polygon where a . p <= c (Sutherland-Hodgman, one edge)."""
    out = []
    n = len(poly)
    for k in range(n):
        P, Q = poly[k], poly[(k + 1) % n]
        fp, fq = a @ P - c, a @ Q - c
        if fp <= 0.0:
            out.append(P)
        if fp * fq < 0.0:
            out.append(P + (fp / (fp - fq)) * (Q - P))
    return out


@_checked
def workspace_polygon(robot: Robot, phi=0.0):
    r"""The constant-orientation workspace of G as an exact convex polygon.

    Parameters
    ----------
    robot : Robot
    phi : float
        Platform orientation (rad), not a type I orientation.

    Returns
    -------
    ndarray, shape (M, 2)
        Vertices (m), counter-clockwise; empty (0, 2) when nothing is reachable.

    Notes
    -----
    At fixed :math:`\phi` every joint value of eq. (10) is an affine function of
    :math:`(x_0^G, y_0^G)`, so each stroke limit of
    :class:`~prp3lib.robot.Robot` is a half-plane and the workspace is the
    intersection of twelve half-planes. :func:`prp3lib.singularities.workspace_map`
    samples the same set on a grid.

    The workspace is empty for :math:`-\pi < \phi \le -\pi/3`; it shrinks to
    a point at :math:`\phi = -\pi/3, \pi/3, \pi`, and at
    :math:`\phi = 2\pi/3` it is the same triangle as at :math:`\phi = 0`,
    on the other side of the singularity at :math:`\pi/3`.

    Examples
    --------
    >>> P = workspace_polygon(Robot(), 0.0)       # at phi = 0: the platform's own triangle
    >>> len(P), bool(np.allclose(np.sort(P[:, 1]), [-0.15, -0.15, 0.3]))
    (3, True)
    >>> len(workspace_polygon(Robot(), 2 * np.pi / 3)), len(workspace_polygon(Robot(), -1.2))
    (3, 0)
    """
    phi = float(phi)
    if abs(math.sin(phi - math.pi / 3.0)) < 1e-3:
        raise ValueError(f"phi = {phi:.6g} rad is (near) a type I orientation: the workspace is degenerate")
    A, b = _affine_joints(robot, phi)
    big = 10.0 * robot.l0
    poly = [np.array(p, dtype=float) for p in ((-big, -big), (big, -big), (big, big), (-big, big))]
    lo, hi = robot.lam_min, robot.lam_max
    for k in range(6):
        for a, c in ((A[k], hi - b[k]), (-A[k], b[k] - lo)):
            poly = _clip(poly, a, c)
            if not poly:
                return np.zeros((0, 2))
    P = np.array(poly)
    # drop repeated vertices (a clip through an existing vertex) and collinear ones
    tol = 1e-12 * robot.l0
    keep = [0] + [k for k in range(1, len(P)) if np.linalg.norm(P[k] - P[k - 1]) > tol]
    P = P[keep]
    if len(P) > 1 and np.linalg.norm(P[-1] - P[0]) <= tol:
        P = P[:-1]
    if len(P) > 3:
        prev, nxt = np.roll(P, 1, axis=0), np.roll(P, -1, axis=0)
        turn = cross2(P - prev, nxt - P)
        P = P[np.abs(turn) > 1e-12 * robot.l0 ** 2]
    return P


@_checked
def workspace_area(robot: Robot, phi=0.0):
    r"""Area (m^2) of the constant-orientation workspace of G, from :func:`workspace_polygon`.

    Notes
    -----
    Eq. (10) and the stroke limits; shoelace formula on the exact polygon. At
    :math:`\phi = 0` the workspace is the platform's triangle, of area
    :math:`\tfrac{\sqrt3}{4}l^2 = \tfrac{3\sqrt3}{4}l_0^2`.

    Examples
    --------
    >>> round(workspace_area(Robot(), 0.0), 5), round(3 * math.sqrt(3) / 4 * 0.3**2, 5)
    (0.11691, 0.11691)
    """
    P = workspace_polygon(robot, phi)
    if len(P) < 3:
        return 0.0
    x, y = P[:, 0], P[:, 1]
    return float(0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


@_checked
def reach(robot: Robot, direction, phi=0.0, start=(0.0, 0.0)):
    r"""How far G can travel from ``start`` along ``direction`` at fixed :math:`\phi` before a joint hits a stroke end.

    Parameters
    ----------
    robot : Robot
    direction : sequence of 2 floats
        Direction of travel (normalised here).
    phi : float
        Platform orientation (rad).
    start : sequence of 2 floats
        Starting position of G (m), inside the strokes.

    Returns
    -------
    float
        Distance (m).

    Notes
    -----
    Eq. (10) is affine in the position of G, so each of the six joint values
    varies linearly along the ray and the first stroke end is found exactly.

    Examples
    --------
    >>> round(reach(Robot(), (0.0, -1.0)), 6)   # straight down from O: l0 / 2
    0.15
    >>> round(reach(Robot(), (0.0, 1.0)), 6)    # straight up: l0
    0.3
    """
    u = np.asarray(direction, dtype=float).reshape(2)
    nu = float(np.linalg.norm(u))
    if not (nu > 0.0 and math.isfinite(nu)):
        raise ValueError(f"direction must be a non-zero finite 2-vector, got {direction!r}")
    u = u / nu
    A, b = _affine_joints(robot, float(phi))
    p0 = np.asarray(start, dtype=float).reshape(2)
    lam0 = A @ p0 + b
    slope = A @ u
    lo, hi = robot.lam_min, robot.lam_max
    tol = 1e-12
    if np.any(lam0 < lo - tol) or np.any(lam0 > hi + tol):
        raise ValueError(f"start {tuple(p0)} is outside the strokes at phi = {phi}")
    s = np.inf
    for l, k in zip(lam0, slope):
        if k > tol:
            s = min(s, (hi - l) / k)
        elif k < -tol:
            s = min(s, (lo - l) / k)
    return float(max(s, 0.0))


@_checked
def condition_number(robot: Robot, q, length=None):
    r"""Condition number of the inverse Jacobian, the rotation column divided by a length, (N,).

    Parameters
    ----------
    robot : Robot
    q : array_like, shape (3, N)
        Platform poses.
    length : float, optional
        Characteristic length L (m) that makes the columns of
        :math:`J^{-1}` share units (:math:`L\dot\phi` is a speed); default ``l0``.

    Notes
    -----
    Eq. (14) collected over the legs gives :math:`J^{-1}`
    (:func:`prp3lib.velocities.inverse_jacobian`); this is the quantity
    mapped by :func:`prp3lib.plotting.plot_condition_map`. At the central
    configuration the singular values are :math:`\sqrt2, \sqrt2, 1/\sqrt3`,
    so :math:`\kappa = \sqrt6`.

    Examples
    --------
    >>> round(float(condition_number(Robot(), np.zeros((3, 1)))[0]), 4), round(math.sqrt(6), 4)
    (2.4495, 2.4495)
    """
    from .velocities import inverse_jacobian
    L = robot.l0 if length is None else float(length)
    if not (L > 0.0 and math.isfinite(L)):
        raise ValueError(f"length must be a positive length, got {length!r}")
    Jinv = inverse_jacobian(robot, np.asarray(q, dtype=float).reshape(3, -1)).copy()
    Jinv[:, :, 2] /= L
    return np.linalg.cond(Jinv)
