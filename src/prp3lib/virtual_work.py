r"""Actuator forces, powers and internal joint forces by the principle of virtual work, eq. (23)-(25).

For each virtual motion of eq. (16), the virtual power of the required
wrenches of all bodies equals the virtual power of the one unknown force that
the motion exposes: the actuator force :math:`f_{10}` of a leg (set a), or a
component :math:`f_{21y}`, :math:`f_{21z}` of the force in a revolute joint
:math:`A_2` (sets y and z, in which the joint is given a fictitious
translation). With leg A's tree carrying the platform,

.. math::

   f = (\text{direct term}) + \omega^v_{21} \sum_i u_3^T\vec M^i_2
       + v^{Av}_{32}\, u_3^T\vec F^A_3 ,

where the direct term is :math:`u_3^T\vec F_1` (eq. 23), :math:`u_2^T a_{21}^T\vec F_2`
(eq. 24) or :math:`u_3^T a_{21}^T\vec F_2` (eq. 25) of the leg concerned.

Outputs and their signs: ``f10`` is the actuator force on the slider along
:math:`e_i`; ``p10 = f10 * v10``; ``f21y``, ``f21z`` are the components of the
force of the slider on the collar along :math:`y_1 = \vec k\times e_i` and
:math:`z_1 = e_i`.
"""

from __future__ import annotations

import numpy as np

from .frames import u2, u3
from .kinematics import Kinematics, inverse_kinematics
from .robot import Robot
from .velocities import virtual_velocities
from .wrenches import planar_wrenches, wrench_tree

__all__ = ["Dynamics", "inverse_dynamics", "f10", "f21y", "f21z", "p10"]


class Dynamics:
    """Result of :func:`inverse_dynamics`; every array is (N, 3), columns legs A, B, C.

    Attributes
    ----------
    f10 : actuator forces (N)
    p10 : actuator powers (W)
    f21y, f21z : joint forces at A2 (N)
    kin : Kinematics
    """

    __slots__ = ("f10", "p10", "f21y", "f21z", "kin")

    @property
    def t(self):
        return self.kin.t

    def __repr__(self):
        return f"Dynamics(N={self.kin.t.shape[0]}, legs=A,B,C)"


def _forces_planar(robot, kin):
    """f10, f21y, f21z by eq. (23)-(25) with component arrays."""
    w = planar_wrenches(robot, kin)
    vv = virtual_velocities(kin.geom, cof=kin.cof, v32_legs=(0,))
    common_a = vv.omega["a"] * w.M2sum[:, None] + vv.v32["a"][:, :, 0] * w.F3z[:, None]
    common_y = vv.omega["y"] * w.M2sum[:, None] + vv.v32["y"][:, :, 0] * w.F3z[:, None]
    f21z_ = w.F2z + common_a
    f10_ = f21z_ + w.F10z
    f21y_ = w.F2y + common_y
    return f10_, f21y_, f21z_


def _forces_matrix(robot, kin):
    """f10, f21y, f21z by eq. (19)-(25) with the 3x3 matrices (slow, for teaching and checks)."""
    trees = [wrench_tree(robot, kin, j) for j in range(3)]
    vv = virtual_velocities(kin.geom, cof=kin.cof, v32_legs=(0,))
    from .frames import a21
    A21T = np.swapaxes(a21(kin.q[2]), -1, -2)
    M2sum = sum(tr[1][1] @ u3 for tr in trees)              # u3^T M2 of every leg, frame T2
    F3z = trees[0][2][0] @ u3                                # u3^T F3 of leg A, frame T3
    out = []
    for key, direct in (("a", lambda tr: tr[0][0] @ u3),
                        ("y", lambda tr: np.einsum("nij,nj->ni", A21T, tr[1][0]) @ u2),
                        ("z", lambda tr: np.einsum("nij,nj->ni", A21T, tr[1][0]) @ u3)):
        d = np.stack([direct(tr) for tr in trees], axis=1)
        out.append(d + vv.omega[key] * M2sum[:, None] + vv.v32[key][:, :, 0] * F3z[:, None])
    return tuple(out)


def inverse_dynamics(robot: Robot, traj, t, *, kin: Kinematics | None = None, method="planar") -> Dynamics:
    r"""Actuator forces and powers and the joint forces at :math:`A_2` along a platform motion.

    Parameters
    ----------
    robot : Robot
    traj : trajectory
        Any object following the protocol of :mod:`prp3lib.trajectory`.
    t : array_like, 1-D
        Times (s).
    kin : Kinematics, optional
        A result of :func:`~prp3lib.kinematics.inverse_kinematics` for the
        same robot, motion and times, to avoid solving it again.
    method : {"planar", "matrix"}
        ``"planar"`` (default, fast) evaluates eq. (19)-(25) with component
        arrays; ``"matrix"`` with the paper's 3x3 matrix recursions. They agree
        to rounding.

    Returns
    -------
    Dynamics

    Notes
    -----
    Eq. (23) for ``f10``, (24) for ``f21y``, (25) for ``f21z``, with the
    virtual velocities of eq. (15)-(16) and the wrenches of eq. (19)-(22).

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory
    >>> dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), [0.0, 1.5])
    >>> dyn.f10.round(3).tolist()
    [[31.962, -8.547, -23.415], [30.443, -9.912, -24.779]]
    """
    if kin is None:
        kin = inverse_kinematics(robot, traj, t)
    elif kin.robot is not robot and kin.robot != robot:
        raise ValueError("kin was computed for another robot")
    if method == "planar":
        f10_, f21y_, f21z_ = _forces_planar(robot, kin)
    elif method == "matrix":
        f10_, f21y_, f21z_ = _forces_matrix(robot, kin)
    else:
        raise ValueError(f"method must be 'planar' or 'matrix', got {method!r}")
    d = Dynamics()
    d.f10, d.f21y, d.f21z, d.kin = f10_, f21y_, f21z_, kin
    d.p10 = f10_ * kin.v10
    return d


def f10(robot: Robot, traj, t):
    r"""Actuator forces :math:`f_{10}^i` (N), eq. (23); (N, 3).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> f10(Robot(), PoseTrajectory([0, 0, 0]), [0.0]).round(3).tolist()
    [[31.859, -8.496, -23.363]]
    """
    return inverse_dynamics(robot, traj, t).f10


def p10(robot: Robot, traj, t):
    r"""Actuator powers :math:`p_{10}^i = f_{10}^i v_{10}^i` (W); (N, 3).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> p10(Robot(), PoseTrajectory([0, 0, 0]), [0.0]).tolist()   # at rest no power
    [[0.0, 0.0, 0.0]]
    """
    return inverse_dynamics(robot, traj, t).p10


def f21y(robot: Robot, traj, t):
    r"""Joint forces :math:`f_{21y}^i` at :math:`A_2` across the rail (N), eq. (24); (N, 3).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> f21y(Robot(), PoseTrajectory([0, 0, 0]), [0.0]).shape
    (1, 3)
    """
    return inverse_dynamics(robot, traj, t).f21y


def f21z(robot: Robot, traj, t):
    r"""Joint forces :math:`f_{21z}^i` at :math:`A_2` along the rail (N), eq. (25); (N, 3).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> f21z(Robot(), PoseTrajectory([0, 0, 0]), [0.0]).shape
    (1, 3)
    """
    return inverse_dynamics(robot, traj, t).f21z
