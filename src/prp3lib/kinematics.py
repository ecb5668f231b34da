r"""Inverse kinematics along a motion: positions, velocities and accelerations of every joint.

:func:`inverse_kinematics` chains eq. (7)-(10), (14) and (17) for all legs and
time samples at once. The result keeps the intermediate geometry so that
:func:`prp3lib.virtual_work.inverse_dynamics` can reuse it instead of solving
the kinematics again.
"""

from __future__ import annotations

import numpy as np

from .accelerations import acceleration_rhs
from .geometry import leg_geometry, phi21 as _phi21
from .robot import Robot
from .trajectory import evaluate_motion
from .velocities import (check_type_ii, _cofactors, _det_scale, omega21 as _omega21,
                         solve_leg, velocity_rhs)
from .accelerations import eps21 as _eps21

__all__ = ["Kinematics", "inverse_kinematics"]


class Kinematics:
    r"""Joint positions, velocities and accelerations along a motion.

    Every joint array has shape ``(len(t), 3)``, columns legs A, B, C.

    Attributes
    ----------
    t : ndarray (N,)
    q, qd, qdd : ndarray (3, N)
        Platform pose (xG, yG, phi), its velocity and acceleration.
    lam10, phi21, lam32 : ndarray (N, 3)
        Joint positions (m, rad, m), eq. (7)-(10).
    v10, omega21, v32 : ndarray (N, 3)
        Relative velocities (m/s, rad/s, m/s), eq. (12)-(14).
    gamma10, eps21, gamma32 : ndarray (N, 3)
        Relative accelerations (m/s^2, rad/s^2, m/s^2), eq. (17)-(18).
    type_ii : ndarray (N,)
        Normalised type II measure (1 at the central configuration).
    geom : LegGeometry
        Edge directions and lever arms, reused by the dynamics.
    """

    __slots__ = ("robot", "t", "q", "qd", "qdd", "lam10", "phi21", "lam32", "v10", "omega21",
                 "v32", "gamma10", "eps21", "gamma32", "geom", "cof", "type_ii")

    def __repr__(self):
        return f"Kinematics(N={self.t.shape[0]}, legs=A,B,C)"


def inverse_kinematics(robot: Robot, traj, t, *, check=True) -> Kinematics:
    r"""Solve the inverse kinematics of the 3-PRP robot along a platform motion.

    Parameters
    ----------
    robot : Robot
    traj : trajectory
        Any object following the protocol of :mod:`prp3lib.trajectory`.
    t : array_like, 1-D
        Times (s).
    check : bool
        Raise :class:`~prp3lib.errors.SingularityError` near type I or type II
        singularities and :class:`~prp3lib.errors.WorkspaceError` outside the
        strokes (default). ``False`` skips the checks, for maps that probe them.

    Returns
    -------
    Kinematics

    Notes
    -----
    Eq. (7)-(10) for positions, (14) for velocities, (17) for accelerations.

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [0.0, 1.5, 3.0])
    >>> kin.lam10[:, 0].round(5).tolist()
    [0.0, 0.02887, 0.05774]
    """
    if not isinstance(robot, Robot):
        raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")
    t, q, qd, qdd = evaluate_motion(traj, t)
    g = leg_geometry(robot, q, t, check=check)
    cof = _cofactors(g)
    mu = cof[3] / _det_scale(robot)
    if check:
        check_type_ii(robot, g, t, measure=mu)
    k = Kinematics()
    k.robot, k.t, k.q, k.qd, k.qdd, k.geom, k.cof, k.type_ii = robot, t, q, qd, qdd, g, cof, mu
    k.lam10, k.lam32, k.phi21 = g.lam10, g.lam32, _phi21(q)
    k.v10, k.v32 = solve_leg(g, *velocity_rhs(g, qd))
    k.omega21 = _omega21(qd)
    k.gamma10, k.gamma32 = solve_leg(g, *acceleration_rhs(g, qd, qdd, k.v32))
    k.eps21 = _eps21(qdd)
    return k
