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
``TOL_TYPE_I`` (from :mod:`prp3lib.checks`).

All functions here work on component arrays: the pose ``q`` has shape
``(3, N)`` and the joint values come back as ``(N, 3)``, one column a leg.
"""

from __future__ import annotations

import math

import numpy as np

from . import engine
from .checks import (flag, PHI_TYPE_I, TOL_TYPE_I, check_strokes, crossing_error,  # noqa: F401
                     first_failure, geometry_errors, orientation_crossing_error, raise_non_finite,
                     step_bounds)
from .checks import checked as _checked
from .frames import a10, a20, a30, u3
from .robot import E_RAIL, LEGS, SQRT3, Robot

__all__ = ["TOL_TYPE_I", "LegGeometry", "leg_geometry", "phi21", "lam10", "lam32",
           "r10", "r32", "r3G", "loop_closure_residual", "check_strokes", "sin_type_i", "raise_crossing", "orientation_crossing_error", "translation_shift", "lam32_sum"]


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

    @property
    def invD(self):
        """``1 / D``, (N,), computed on first use and kept."""
        inv = getattr(self, "_invD", None)
        if inv is None:
            inv = self._invD = 1.0 / self.D
        return inv


def inv_D(geom):
    """1 / D of a geometry (a LegGeometry or any object with ``D``), (N,)."""
    return geom.invD if isinstance(geom, LegGeometry) else 1.0 / np.asarray(geom.D)


def new_geometry(c, s, D, bufs):
    """A LegGeometry over the (N,) rows ``c, s, D`` and the six leg-major (3, N) buffers
    ``dx, dy, rx, ry, lam10, lam32`` (its (N, 3) arrays are their transposed views)."""
    g = LegGeometry()
    g.c, g.s, g.D, g._invD = c, s, D, None
    g.dx, g.dy, g.rx, g.ry, g.lam10, g.lam32 = (b.T for b in bufs)
    return g


@_checked
def sin_type_i(phi):
    r"""The type I measure :math:`\sin(\phi - \pi/3)`: zero when every rail is parallel to its edge.

    Examples
    --------
    >>> float(sin_type_i(np.pi / 3))
    0.0
    """
    return np.sin(np.asarray(phi, dtype=float) - math.pi / 3.0)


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
    err = crossing_error(t, measure, kind, name)
    if err is not None:
        raise err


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
    check = flag(check, "check", "leg_geometry")
    q = np.asarray(q, dtype=float)
    n = q.shape[1]
    if check and n and not math.isfinite(np.add.reduce(q, axis=None)):
        raise_non_finite(q, t)
    c, s, D, *bufs = engine.block.geometry_of(robot, q)
    g = new_geometry(c, s, D, bufs)
    if check:
        err = first_failure(geometry_errors(robot, g, t, None if t is None or n < 2 else step_bounds(q[2])))
        if err is not None:
            raise err
    return g


@_checked
def phi21(q):
    r"""Collar angles :math:`\varphi_{21}^i = \phi`, eq. (7); (N, 3), equal columns.

    Examples
    --------
    >>> phi21(np.array([[0.0], [0.0], [0.2]])).tolist()
    [[0.2, 0.2, 0.2]]
    """
    return engine.equal_columns(q[2])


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
def cross2(a, b):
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
    dlam10 = cross2(np.broadcast_to(delta, (3, 2)), d) / D
    dlam32 = cross2(E_RAIL, np.broadcast_to(delta, (3, 2))) / D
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
