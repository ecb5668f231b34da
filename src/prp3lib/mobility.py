r"""Mobility from the rank of the loop-closure constraints: what Grübler's count cannot see.

Grübler's formula (:func:`prp3lib.robot.mobility_planar`) counts links and
joints. The mobility of a mechanism is the number of its coordinates minus
the rank of the Jacobian of its closure constraints; the two agree unless
some constraints are redundant, which depends on the geometry.

Coordinates: the pose :math:`(x_0^G, y_0^G, \phi)`, the slider displacements
:math:`\lambda_{10}^i`, the collar positions :math:`\lambda_{32}^i` and, when
the revolute joints turn, the collar angles :math:`\varphi_{21}^i`. Each leg
closes its loop with two position equations, :math:`A_1` reached from the base
(:math:`i_0 + (l_0/\sqrt3 + \lambda_{10}^i)\,e_i`) and from the platform
(:math:`A_3 - \lambda_{32}^i d_i`), and one orientation equation: the collar's
angle is the platform's, :math:`\varphi_{21}^i = \phi` (eq. 7), or
:math:`\phi = 0` when the revolute joints are welded.

Beyond the paper: the rank test is the check of the first exercise of chapter 1.
"""

from __future__ import annotations

import math

import numpy as np

from .robot import E_RAIL, Robot

__all__ = ["loop_constraints", "constraint_jacobian", "mobility_from_rank"]


def loop_constraints(robot: Robot, x, *, welded=False):
    r"""Residuals of the nine loop-closure equations at the coordinates ``x``.

    Parameters
    ----------
    robot : Robot
    x : sequence of 9 floats (welded) or 12 floats
        :math:`(x_0^G, y_0^G, \phi, \lambda_{10}^{A,B,C}, \lambda_{32}^{A,B,C})`,
        then :math:`\varphi_{21}^{A,B,C}` when ``welded`` is false.
    welded : bool
        Revolute joints welded solid (:math:`\varphi_{21}^i = 0`).

    Returns
    -------
    (9,) ndarray
        Per leg: the two components of the position gap at :math:`A_1` (m) and
        the orientation gap (rad).

    Notes
    -----
    Eq. (7)-(10), written as residuals.

    Examples
    --------
    >>> loop_constraints(Robot(), np.zeros(12)).round(12).tolist() == [0.0] * 9
    True
    """
    x = np.asarray(x, dtype=float)
    n = 9 if welded else 12
    if x.shape != (n,):
        raise ValueError(f"x must have {n} coordinates ({'welded' if welded else 'free'} revolute joints), "
                         f"got shape {x.shape}")
    xg, yg, phi = x[:3]
    lam10, lam32 = x[3:6], x[6:9]
    phi21 = np.zeros(3) if welded else x[9:12]
    c, s = math.cos(phi), math.sin(phi)
    R = np.array([[c, -s], [s, c]])
    out = []
    for i in range(3):
        from_base = robot.r00[i] + (robot.l0 / math.sqrt(3.0) + lam10[i]) * E_RAIL[i]
        ang = robot.alpha[i] - math.pi / 3.0 + phi
        d = np.array([math.cos(ang), math.sin(ang)])
        from_platform = np.array([xg, yg]) + R @ robot.rG3[i] - lam32[i] * d
        out += [*(from_base - from_platform), phi21[i] - phi]
    return np.array(out)


def constraint_jacobian(robot: Robot, x=None, *, welded=False, h=1e-7):
    r"""Jacobian of :func:`loop_constraints` by central differences, (9, 9) or (9, 12).

    Parameters
    ----------
    robot : Robot
    x : array, optional
        Coordinates; default the central configuration (all zero).
    welded : bool
    h : float
        Difference step.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> constraint_jacobian(Robot(), welded=True).shape
    (9, 9)
    """
    n = 9 if welded else 12
    x = np.zeros(n) if x is None else np.asarray(x, dtype=float)
    cols = []
    for k in range(n):
        dx = np.zeros(n)
        dx[k] = h
        cols.append((loop_constraints(robot, x + dx, welded=welded)
                     - loop_constraints(robot, x - dx, welded=welded)) / (2 * h))
    return np.stack(cols, axis=1)


def mobility_from_rank(robot: Robot, x=None, *, welded=False):
    r"""Mobility = number of coordinates minus the rank of the constraint Jacobian; returns (mobility, rank).

    Notes
    -----
    Beyond the paper (compare :func:`prp3lib.robot.mobility_planar`).

    Examples
    --------
    >>> mobility_from_rank(Robot())                 # Grübler's 3 is right here
    (3, 9)
    >>> mobility_from_rank(Robot(), welded=True)    # Grübler says 0: three rows are redundant
    (2, 7)
    """
    Jc = constraint_jacobian(robot, x, welded=welded)
    rank = int(np.linalg.matrix_rank(Jc, tol=1e-6))
    return Jc.shape[1] - rank, rank
