r"""Inverse kinematics along a motion: positions, velocities and accelerations of every joint.

:func:`inverse_kinematics` chains eq. (7)-(10), (14) and (17) for all legs and
time samples at once. The result keeps the intermediate geometry so that
:func:`prp3lib.virtual_work.inverse_dynamics` can reuse it instead of solving
the kinematics again.
"""

from __future__ import annotations

import numpy as np

from . import _kernel
from .accelerations import eps21 as _eps21
from .geometry import _check_geometry, _new_geometry, _pose_trig, phi21 as _phi21
from .robot import Robot
from .trajectory import evaluate_motion
from .velocities import _cofactors, _det_scale, check_type_ii, omega21 as _omega21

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

    Notes
    -----
    The (N, 3) arrays are transposed views of leg-major (3, N) buffers (a
    leg's column is contiguous); ``phi21``, ``omega21`` and ``eps21`` are
    read-only broadcasts of one (N,) row.
    """

    __slots__ = ("robot", "t", "q", "qd", "qdd", "lam10", "phi21", "lam32", "v10", "omega21",
                 "v32", "gamma10", "eps21", "gamma32", "geom", "_cof", "type_ii")

    @property
    def cof(self):
        """Cofactor columns (cx, cy, cm) of the type II matrix K, (N, 3) each, and det K, (N,).

        Computed from :attr:`geom` on first use and kept.
        """
        cof = getattr(self, "_cof", None)
        if cof is None:
            cof = self._cof = _cofactors(self.geom)
        return cof

    @cof.setter
    def cof(self, value):
        self._cof = value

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
    return _solve(robot, traj, t, check)[0]


def _solve(robot, traj, t, check, with_forces=False):
    """Inverse kinematics (and, ``with_forces``, the forces) in one pass; returns ``(kin, forces)``.

    The arithmetic is :func:`prp3lib._kernel.solve`, which goes through eq.
    (10), (14), (17), (15)-(16) and (19)-(25) once per block of samples.
    """
    if not isinstance(robot, Robot):
        raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")
    t, q, qd, qdd = evaluate_motion(traj, t)
    n = q.shape[1]
    # one allocation for every result: fewer, larger pages to fault in
    block = np.empty((34, n))
    q, x, y, c, s, D = _pose_trig(robot, q, t, check, out=block[:3])
    forces = _kernel.solve(robot, q, qd, qdd, block, with_forces)
    det = block[3]
    g, (dx, dy, rx, ry, l10, l32) = _new_geometry(c, s, D, n, list(block[4:22].reshape(6, 3, n)))
    v10_, v32_, g10_, g32_ = block[22:].reshape(4, 3, n)
    mu = np.divide(det, _det_scale(robot), out=det)
    if check:
        _check_geometry(robot, g, t)
        check_type_ii(robot, g, t, measure=mu)
    kin = Kinematics()
    kin.robot, kin.t, kin.q, kin.qd, kin.qdd, kin.geom, kin._cof, kin.type_ii = \
        robot, t, q, qd, qdd, g, None, mu
    kin.lam10, kin.lam32, kin.phi21 = g.lam10, g.lam32, _phi21(q)
    kin.v10, kin.v32, kin.omega21 = v10_.T, v32_.T, _omega21(qd)
    kin.gamma10, kin.gamma32, kin.eps21 = g10_.T, g32_.T, _eps21(qdd)
    return kin, forces
