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

from .errors import SingularityError, WorkspaceError
from .frames import a10, a20, a30, u3
from .robot import LEGS, SQRT3, Robot

__all__ = ["TOL_TYPE_I", "LegGeometry", "leg_geometry", "phi21", "lam10", "lam32",
           "r10", "r32", "r3G", "loop_closure_residual", "check_strokes", "sin_type_i"]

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
    """

    __slots__ = ("lam10", "lam32", "dx", "dy", "rx", "ry", "D", "c", "s")


def sin_type_i(phi):
    r"""The type I measure :math:`\sin(\phi - \pi/3)`: zero when every rail is parallel to its edge.

    Examples
    --------
    >>> float(sin_type_i(np.pi / 3))
    0.0
    """
    return np.sin(np.asarray(phi, dtype=float) - math.pi / 3.0)


def _raise_type_i(t, D, tol):
    bad = np.abs(D) < tol
    if bad.any():
        k = int(np.argmax(bad))
        when = f" at t = {t[k]:.6g} s (sample {k})" if t is not None else f" at sample {k}"
        raise SingularityError(
            f"type I singularity{when}: |sin(phi - pi/3)| = {abs(D[k]):.3g} < {tol:g}; "
            "every slider rail is parallel to its platform edge, so the legs' "
            "inverse geometry of eq. (10) has no unique solution",
            kind="type I", time=None if t is None else float(t[k]), index=k,
            value=float(D[k]), limit=tol)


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
        :class:`WorkspaceError` outside the strokes (default True).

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
    x, y, phi = np.asarray(q, dtype=float)
    c = np.cos(phi)
    s = np.sin(phi)
    D = 0.5 * s - (0.5 * SQRT3) * c                 # sin(phi - pi/3)
    if check:
        _raise_type_i(t, D, TOL_TYPE_I)
    alpha = robot.alpha
    beta = alpha - math.pi / 3.0
    cb, sb = np.cos(beta), np.sin(beta)
    e = robot.e
    A0 = robot.r00
    p = robot.rG3
    c_ = c[:, None]
    s_ = s[:, None]
    g = LegGeometry()
    g.c, g.s, g.D = c, s, D
    g.dx = c_ * cb - s_ * sb
    g.dy = s_ * cb + c_ * sb
    # w = A3 - A0 = G + R p - A0
    wx = (c_ * p[:, 0] - s_ * p[:, 1]) + (x[:, None] - A0[:, 0])
    wy = (s_ * p[:, 0] + c_ * p[:, 1]) + (y[:, None] - A0[:, 1])
    invD = (1.0 / D)[:, None]
    sl = (wx * g.dy - wy * g.dx) * invD            # l0/sqrt3 + lam10
    g.lam32 = (e[:, 0] * wy - e[:, 1] * wx) * invD
    # r = A1 - G = A0 + sl e - G
    g.rx = sl * e[:, 0] + (A0[:, 0] - x[:, None])
    g.ry = sl * e[:, 1] + (A0[:, 1] - y[:, None])
    sl -= robot.l0 / SQRT3
    g.lam10 = sl
    if check:
        check_strokes(robot, g.lam10, g.lam32, t)
    return g


def check_strokes(robot: Robot, lam10, lam32, t=None):
    """Raise :class:`WorkspaceError` if a slider leaves its base edge or a collar its platform edge.

    Both strokes are ``[-l0/sqrt(3), 2 l0/sqrt(3)]`` (the triangles' edges).

    Examples
    --------
    >>> check_strokes(Robot(), np.array([[0.0, 0.4, 0.0]]), np.zeros((1, 3)), np.array([0.5]))
    Traceback (most recent call last):
    ...
    prp3lib.errors.WorkspaceError: leg B: slider leaves its base edge at t = 0.5 s (sample 0): lam10 = 0.4 m, stroke [-0.1732, 0.3464] m
    """
    lo, hi = robot.lam_min, robot.lam_max
    for name, arr, what in (("lam10", lam10, "slider leaves its base edge"),
                            ("lam32", lam32, "collar leaves its platform edge")):
        bad = (arr < lo) | (arr > hi)
        if bad.any():
            k, j = np.argwhere(bad)[0]
            when = f" at t = {t[k]:.6g} s (sample {k})" if t is not None else f" at sample {k}"
            raise WorkspaceError(
                f"leg {LEGS[j]}: {what}{when}: {name} = {arr[k, j]:.4g} m, "
                f"stroke [{lo:.4f}, {hi:.4f}] m",
                leg=LEGS[j], time=None if t is None else float(t[k]), index=int(k),
                value=float(arr[k, j]), limit=(lo, hi))


def phi21(q):
    r"""Collar angles :math:`\varphi_{21}^i = \phi`, eq. (7); (N, 3), equal columns.

    Examples
    --------
    >>> phi21(np.array([[0.0], [0.0], [0.2]])).tolist()
    [[0.2, 0.2, 0.2]]
    """
    phi = np.asarray(q, dtype=float)[2]
    return np.broadcast_to(phi[:, None], (phi.shape[0], 3))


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


def lam32(robot: Robot, q):
    r"""Collar displacements along the platform edges :math:`\lambda_{32}^i` (m), eq. (10); (N, 3).

    Examples
    --------
    >>> lam32(Robot(), np.array([[0.0], [0.025], [0.0]])).round(5).tolist()
    [[-0.01443, 0.02887, -0.01443]]
    """
    return leg_geometry(robot, q).lam32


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


def r32(lam32_i):
    r""":math:`\vec r_{32} = \lambda_{32}\, a_{32}^T u_3`, eq. (9), in the collar frame.

    Examples
    --------
    >>> r32(0.1).round(3).tolist()   # the edge is turned -pi/3 from the collar's x2
    [0.05, -0.087, 0.0]
    """
    from .frames import a32
    return np.asarray(lam32_i, dtype=float)[..., None] * (a32().T @ u3)


def r3G(robot: Robot):
    r""":math:`\vec r_3^{G} = \tfrac12 l_0 [0, 1, -1/\sqrt3]^T`, the vector A3 -> G in the platform frame, eq. (9).

    Examples
    --------
    >>> r3G(Robot()).round(4).tolist()
    [0.0, 0.15, -0.0866]
    """
    return 0.5 * robot.l0 * np.array([0.0, 1.0, -1.0 / SQRT3])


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
