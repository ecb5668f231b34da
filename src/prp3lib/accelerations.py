r"""Accelerations, eq. (17)-(18).

Differentiating the connectivity conditions (14) once more gives, leg by leg,

.. math::

   \gamma_{10}\, e_i + \gamma_{32}\, d_i = \ddot{\vec r}^G_0
   + \ddot\phi\,\vec k\times(A_1 - G) - \dot\phi^2 (A_1 - G)
   - 2 v_{32}\dot\phi\,\vec k\times d_i,
   \qquad \varepsilon_{21} = \ddot\phi,

with the same 2x2 matrix as eq. (10) and (14). The last term is the Coriolis
acceleration of the collar sliding along the turning platform edge.
"""

from __future__ import annotations

import numpy as np

from typing import TYPE_CHECKING

from . import engine
from .checks import checked as _checked
from .frames import a10, a20, a21, a30, a32, u3
from .geometry import inv_D, leg_geometry, r32
from .robot import Robot, leg_index
from .velocities import angular_velocities, leg_velocities, solve_leg

if TYPE_CHECKING:  # annotations only: kinematics sits above this module
    from .kinematics import Kinematics

__all__ = ["acceleration_rhs", "gamma10", "gamma32", "eps21",
           "angular_accelerations", "joint_accelerations", "ACCELERATION_TERMS", "acceleration_terms", "joint_accelerations_base", "platform_point_acceleration"]


@_checked
def acceleration_rhs(geom, qd, qdd, v32_):
    r"""Right side of eq. (17) as two (N, 3) component arrays (m/s^2).

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> g = leg_geometry(Robot(), np.zeros((3, 1)))
    >>> bx, by = acceleration_rhs(g, np.zeros((3, 1)), np.array([[1.0], [0.0], [0.0]]), np.zeros((1, 3)))
    >>> bx.tolist(), by.tolist()
    ([[1.0, 1.0, 1.0]], [[0.0, 0.0, 0.0]])
    """
    ax, ay, eps = np.asarray(qdd, dtype=float)
    w = np.asarray(qd, dtype=float)[2][:, None]
    eps = eps[:, None]
    w2 = w * w
    cor = 2.0 * w * v32_
    bx = ax[:, None] - eps * geom.ry - w2 * geom.rx + cor * geom.dy
    by = ay[:, None] + eps * geom.rx - w2 * geom.ry - cor * geom.dx
    return bx, by


def leg_accelerations(geom, qd, qdd, v32_):
    """gamma10 and gamma32 of eq. (17) as leg-major (3, N) arrays; ``v32_`` is (3, N)."""
    return engine.block.accelerations_of(geom.dx.T, geom.dy.T, geom.rx.T, geom.ry.T, inv_D(geom),
                                         np.asarray(qd, dtype=float), np.asarray(qdd, dtype=float),
                                         v32_)


def _accels(robot, q, qd, qdd):
    g = leg_geometry(robot, q)
    a, b = leg_accelerations(g, qd, qdd, leg_velocities(g, qd)[1])
    return a.T, b.T


@_checked
def gamma10(robot, q, qd, qdd):
    r"""Slider accelerations :math:`\gamma_{10}^i = \ddot\lambda_{10}^i` (m/s^2), eq. (17); (N, 3).

    Notes
    -----
    Eq. (17)-(18).

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> z = np.zeros((3, 1))
    >>> gamma10(Robot(), z, z, np.array([[0.0], [1.0], [0.0]])).round(5).tolist()
    [[1.1547, -0.57735, -0.57735]]
    """
    return _accels(robot, q, qd, qdd)[0]


@_checked
def gamma32(robot, q, qd, qdd):
    r"""Collar sliding accelerations :math:`\gamma_{32}^i = \ddot\lambda_{32}^i` (m/s^2), eq. (17); (N, 3).

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> z = np.zeros((3, 1))
    >>> gamma32(Robot(), z, z, np.array([[0.0], [1.0], [0.0]])).round(5).tolist()
    [[-0.57735, 1.1547, -0.57735]]
    """
    return _accels(robot, q, qd, qdd)[1]


@_checked
def eps21(qdd):
    r"""Collar angular accelerations :math:`\varepsilon_{21}^i = \ddot\phi`, eq. (18); (N, 3).

    Examples
    --------
    >>> eps21(np.array([[0.0], [0.0], [2.0]])).tolist()
    [[2.0, 2.0, 2.0]]
    """
    return engine.equal_columns(qdd[2])


@_checked
def angular_accelerations(robot, kin, leg):
    r"""Angular accelerations :math:`\vec\varepsilon_{k0}` of a leg's bodies, recursion (18).

    :math:`\vec\varepsilon_{k0} = a_{k,k-1}\vec\varepsilon_{k-1,0} + \varepsilon_{k,k-1}\vec u_3
    + \omega_{k,k-1}\, a_{k,k-1}\tilde\omega_{k-1,0}a_{k,k-1}^T\vec u_3`.

    Returns
    -------
    list of three (N, 3) vectors, each in its body's frame.

    Notes
    -----
    Eq. (18), with :math:`\varepsilon_{21} = \ddot\phi` (see the errata).

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.2), [1.0])
    >>> E = angular_accelerations(Robot(), kin, "B")
    >>> bool(np.isclose(E[1][0, 2], kin.qdd[2, 0]))   # about z2 = z0
    True
    """
    j = "ABC".index(leg) if isinstance(leg, str) else leg
    phi = kin.q[2]
    n = phi.shape[0]
    A = [np.broadcast_to(a10(robot.alpha[j]), (n, 3, 3)), a21(phi), np.broadcast_to(a32(), (n, 3, 3))]
    wrel = [np.zeros(n), kin.qd[2], np.zeros(n)]
    erel = [np.zeros(n), kin.qdd[2], np.zeros(n)]
    W = angular_velocities(robot, kin, j)
    out, eps, Wprev = [], np.zeros((n, 3)), np.zeros((n, 3, 3))
    for k in range(3):
        a = A[k]
        aWa = a @ Wprev @ np.swapaxes(a, -1, -2)
        eps = np.einsum("nij,nj->ni", a, eps) + erel[k][:, None] * u3 + wrel[k][:, None] * (aWa @ u3)
        out.append(eps)
        Wprev = W[k]
    return out


@_checked
def joint_accelerations(robot, kin, leg):
    r"""Accelerations :math:`\vec\gamma_{k0}` of the joints :math:`A_1, A_2, A_3`, recursion (18).

    :math:`\vec\gamma_{k0} = a_{k,k-1}\vec\gamma_{k-1,0} + a_{k,k-1}(\tilde\omega_{k-1,0}^2
    + \tilde\varepsilon_{k-1,0})\vec r_{k,k-1} + 2 v_{k,k-1} a_{k,k-1}\tilde\omega_{k-1,0}a^T_{k,k-1}\vec u_3
    + \gamma_{k,k-1}\vec u_3`, each in its body's frame.

    Notes
    -----
    Eq. (18).

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [1.0])
    >>> G = joint_accelerations(Robot(), kin, "C")
    >>> bool(np.isclose(G[0][0, 2], kin.gamma10[0, 2]))
    True
    """
    from .frames import skew
    j = "ABC".index(leg) if isinstance(leg, str) else leg
    phi = kin.q[2]
    n = phi.shape[0]
    A = [np.broadcast_to(a10(robot.alpha[j]), (n, 3, 3)), a21(phi), np.broadcast_to(a32(), (n, 3, 3))]
    rvec = [np.zeros((n, 3)), np.zeros((n, 3)), r32(kin.lam32[:, j])]
    vrel = [kin.v10[:, j], np.zeros(n), kin.v32[:, j]]
    grel = [kin.gamma10[:, j], np.zeros(n), kin.gamma32[:, j]]
    W = angular_velocities(robot, kin, j)
    E = angular_accelerations(robot, kin, j)
    out, gam = [], np.zeros((n, 3))
    Wprev, Eprev = np.zeros((n, 3, 3)), np.zeros((n, 3, 3))
    for k in range(3):
        a = A[k]
        aT = np.swapaxes(a, -1, -2)
        gam = (np.einsum("nij,nj->ni", a, gam + np.einsum("nij,nj->ni", Wprev @ Wprev + Eprev, rvec[k]))
               + 2.0 * vrel[k][:, None] * ((a @ Wprev @ aT) @ u3) + grel[k][:, None] * u3)
        out.append(gam)
        Wprev, Eprev = W[k], skew(E[k])
    return out


# ---------------------------------------------------------------------------
# the terms of eq. (17), and accelerations in the base frame (second routes)
# ---------------------------------------------------------------------------
#: Names of the four right-hand terms of eq. (17), in the order of :func:`acceleration_terms`.
ACCELERATION_TERMS = ("translation", "tangential", "centripetal", "coriolis")


@_checked
def acceleration_terms(kin: Kinematics):
    r"""The slider and collar accelerations split into the four terms of eq. (17).

    The right side of eq. (17) is the acceleration of the platform point that
    coincides with :math:`A_2`, plus the Coriolis term of the collar sliding on
    the turning edge. Since the 2x2 system is linear, each term gives its own
    share of :math:`(\gamma_{10}, \gamma_{32})`:

    ``translation``
        :math:`\ddot{\vec r}^G_0`
    ``tangential``
        :math:`\ddot\phi\,\vec k\times(A_1-G)`
    ``centripetal``
        :math:`-\dot\phi^2 (A_1-G)`
    ``coriolis``
        :math:`-2 v_{32}\dot\phi\,\vec k\times d_i`

    Parameters
    ----------
    kin : Kinematics

    Returns
    -------
    dict
        ``{name: (gamma10_part, gamma32_part)}``, each part (N, 3) in m/s^2;
        the four parts add up to ``kin.gamma10`` and ``kin.gamma32``.

    Notes
    -----
    Eq. (17), right-hand side term by term.

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=np.pi / 12), [1.5])
    >>> parts = acceleration_terms(kin)
    >>> total = sum(parts[k][0] for k in ACCELERATION_TERMS)
    >>> bool(np.allclose(total, kin.gamma10))
    True
    >>> round(float(parts["coriolis"][0][0, 0]), 5)   # leg A, m/s^2
    -0.01868
    """
    g = kin.geom
    ax, ay, eps = kin.qdd
    w = kin.qd[2][:, None]
    eps = eps[:, None]
    zero = np.zeros_like(g.rx)
    rhs = {
        "translation": (ax[:, None] + zero, ay[:, None] + zero),
        "tangential": (-eps * g.ry, eps * g.rx),
        "centripetal": (-w * w * g.rx, -w * w * g.ry),
        "coriolis": (2.0 * w * kin.v32 * g.dy, -2.0 * w * kin.v32 * g.dx),
    }
    return {k: solve_leg(g, *rhs[k]) for k in ACCELERATION_TERMS}


@_checked
def joint_accelerations_base(robot: Robot, kin: Kinematics, leg):
    r"""Accelerations of the joints :math:`A_1, A_2, A_3` of a leg from the recursion (18), in the base frame.

    :func:`prp3lib.accelerations.joint_accelerations` returns each vector in
    its own body's frame; this maps them back with :math:`a_{k0}^T`.

    Returns
    -------
    list of three (N, 3) arrays (m/s^2), base-frame components.

    Notes
    -----
    Eq. (18) followed by :math:`a_{k0}^T` of eq. (3).

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [0.0])
    >>> G1, G2, G3 = joint_accelerations_base(Robot(), kin, "A")
    >>> G3[0].round(6).tolist()   # A3 moves with the (non-turning) platform
    [0.0, 0.027416, 0.0]
    """
    j = leg_index(leg)
    phi = kin.q[2]
    al = robot.alpha[j]
    n = phi.shape[0]
    A = [np.broadcast_to(a10(al), (n, 3, 3)), a20(al, phi), a30(al, phi)]
    return [np.einsum("nki,nk->ni", a, g) for a, g in zip(A, joint_accelerations(robot, kin, j))]


@_checked
def platform_point_acceleration(robot: Robot, kin: Kinematics, leg):
    r"""Acceleration of the platform point :math:`A_3` of a leg as a point of a rigid body, (N, 2).

    :math:`\vec a_{A_3} = \ddot{\vec r}^G + \ddot\phi\,\vec k\times\vec\rho
    - \dot\phi^2\vec\rho`, with :math:`\vec\rho = A_3 - G = R(\phi)\,\vec\rho_0`
    fixed in the platform. Nothing from eq. (17)-(18) is used: it is an
    independent check of the recursion (18) carried to the platform.

    Notes
    -----
    Rigid-body kinematics (not an equation of the paper); compare with
    eq. (18) for k = 3.

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.2), [0.0])
    >>> platform_point_acceleration(Robot(), kin, "A").round(5).tolist()   # eps k x rho, at rest
    [[0.0329, 0.01899]]
    """
    j = leg_index(leg)
    phi, w, eps = kin.q[2], kin.qd[2], kin.qdd[2]
    c, s = np.cos(phi), np.sin(phi)
    p = robot.rG3[j]
    rho_x = c * p[0] - s * p[1]
    rho_y = s * p[0] + c * p[1]
    ax = kin.qdd[0] - eps * rho_y - w * w * rho_x
    ay = kin.qdd[1] + eps * rho_x - w * w * rho_y
    return np.stack([ax, ay], axis=1)
