r"""Actuator forces, powers and internal joint forces by the principle of virtual work, eq. (23)-(25).

For each virtual motion of eq. (16), the virtual power of the required
wrenches of all bodies equals the virtual power of the one unknown force that
the motion exposes: the actuator force :math:`f_{10}` of a leg (set :math:`\mathcal A`), or a
component :math:`f_{21y}`, :math:`f_{21z}` of the force in a revolute joint
:math:`A_2` (sets :math:`\mathcal Y` and :math:`\mathcal Z`, in which the joint is given a fictitious
translation). With leg A's tree carrying the platform, and :math:`\mathcal S`
the set of the force (:math:`\mathcal A`, :math:`\mathcal Y` or :math:`\mathcal Z`),

.. math::

   f = (\text{direct term}) + \omega^v_{\mathcal S} \sum_i u_3^T\vec M^i_2
       + v^{Av}_{32,\mathcal S}\, u_3^T\vec F^A_3 ,

where the direct term is :math:`u_3^T\vec F_1` (eq. 23), :math:`u_2^T a_{21}^T\vec F_2`
(eq. 24) or :math:`u_3^T a_{21}^T\vec F_2` (eq. 25) of the leg concerned.

Outputs and their signs: ``f10`` is the actuator force on the slider along
:math:`e_i`; ``p10 = f10 * v10``; ``f21y``, ``f21z`` are the components of the
force of the slider on the collar along :math:`y_1 = \vec k\times e_i` and
:math:`z_1 = e_i`.
"""

from __future__ import annotations

import numpy as np

from . import engine
from .checks import checked as _checked
from .checks import robot_arg, wrench_arg
from .frames import u2, u3
from .kinematics import (Kinematics, check_finite, check_reused, from_engine, inverse_kinematics,
                         motion_rows)
from .robot import Robot
from .velocities import inverse_jacobian, virtual_velocities
from .wrenches import planar_wrenches, wrench_tree

__all__ = ["Dynamics", "inverse_dynamics", "f10", "f21y", "f21z", "p10", "virtual_work_terms", "printed_joint_forces", "static_actuator_forces"]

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


def _forces_planar(robot, kin, wrench=None):
    """Eq. (15)-(16) and (19)-(25) of the engine's block form for a given Kinematics; (4, 3, N)."""
    geom = kin.geom
    return engine.block.forces_of(robot, np.asarray(geom.c), np.asarray(geom.s), np.asarray(geom.D),
                             np.asarray(kin.qdd, dtype=float), geom.dx.T, geom.dy.T, geom.rx.T,
                             geom.ry.T, np.asarray(kin.gamma10).T, np.asarray(kin.v10).T,
                             np.ascontiguousarray(np.asarray(kin.qd, dtype=float)[2]), wrench)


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


def inverse_dynamics(robot: Robot, traj, t, *, kin: Kinematics | None = None, method="planar",
                     wrench=None) -> Dynamics:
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
        same robot, motion and times, to avoid solving it again. It is
        checked: against the robot, against ``t`` (if given) and against
        ``traj`` (if given: the motion is evaluated at ``kin.t`` and must give
        the poses, rates and accelerations ``kin`` was computed from); a
        result of ``check=False`` is checked as :func:`~prp3lib.kinematics.inverse_kinematics`
        checks.
    method : {"planar", "matrix"}
        ``"planar"`` (default, fast) evaluates eq. (19)-(25) with component
        arrays; ``"matrix"`` with the paper's 3x3 matrix recursions. They agree
        to rounding. The matrix route is the paper's robot only (ValueError
        for a payload, rail friction or a ``wrench``).
    wrench : callable, optional
        A wrench applied to the platform, ``wrench(t) -> (Fex, Fey, Me)``
        (N, N, N m; the force at G), checked at each time
        (:class:`prp3lib.checks.Wrench`). Past the paper, as the robot's
        payload and rail friction (:mod:`prp3lib.dynamics`' note); the
        robot's force limit does not act here: ``f10`` is the force the
        motion needs.

    Returns
    -------
    Dynamics

    Raises
    ------
    SingularityError, WorkspaceError
        As :func:`~prp3lib.kinematics.inverse_kinematics`, for the earliest failing sample.
    ValueError
        For a ``kin`` of another robot, times or motion, and for a result
        that is not finite (naming the force, leg and time).
    TypeError
        For a ``kin`` that is not a Kinematics, or a robot that is not a Robot.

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
    if method not in ("planar", "matrix"):
        raise ValueError(f"method must be 'planar' or 'matrix', got {method!r}")
    robot_arg(robot)
    wrench = wrench_arg(wrench, "inverse_dynamics")
    if method == "matrix" and (wrench is not None or robot.has_payload or robot.has_friction):
        raise ValueError("inverse_dynamics: method='matrix' is the paper's robot: no payload, "
                         "rail friction or wrench (use method='planar')")
    if kin is not None:
        check_reused(robot, traj, t, kin)
    d = Dynamics()
    kin_given = kin is not None
    if method == "planar":
        if kin is None:               # kinematics and dynamics in one pass over the samples
            t, q, qd, qdd = motion_rows(traj, t)
            we = None if wrench is None else wrench.rows(t)
            buf, out, total = engine.solve(robot, q, qd, qdd, True, we)
            kin = from_engine(robot, traj, t, q, qd, qdd, buf, total, True, forces=out)
        else:
            out = _forces_planar(robot, kin, None if wrench is None else wrench.rows(kin.t))
        d.f10, d.p10, d.f21y, d.f21z = (o.T for o in out)
    else:
        if kin is None:
            kin = inverse_kinematics(robot, traj, t)
        d.f10, d.f21y, d.f21z = _forces_matrix(robot, kin)
        d.p10 = d.f10 * kin.v10
    if method == "matrix":
        check_finite(kin, [("forces", np.stack([d.f10.T, d.p10.T, d.f21y.T, d.f21z.T]))])
    elif kin_given:               # (the one-pass route has checked its forces)
        check_finite(kin, [("forces", out)])
    d.kin = kin
    return d


@_checked
def f10(robot: Robot, traj, t):
    r"""Actuator forces :math:`f_{10}^i` (N), eq. (23); (N, 3).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> f10(Robot(), PoseTrajectory([0, 0, 0]), [0.0]).round(3).tolist()
    [[31.859, -8.496, -23.363]]
    """
    return inverse_dynamics(robot, traj, t).f10


@_checked
def p10(robot: Robot, traj, t):
    r"""Actuator powers :math:`p_{10}^i = f_{10}^i v_{10}^i` (W); (N, 3).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> p10(Robot(), PoseTrajectory([0, 0, 0]), [0.0]).tolist()   # at rest no power
    [[0.0, 0.0, 0.0]]
    """
    return inverse_dynamics(robot, traj, t).p10


@_checked
def f21y(robot: Robot, traj, t):
    r"""Joint forces :math:`f_{21y}^i` at :math:`A_2` across the rail (N), eq. (24); (N, 3).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> f21y(Robot(), PoseTrajectory([0, 0, 0]), [0.0]).round(3).tolist()   # statics, by hand too
    [[13.489, -12.263, -1.226]]
    """
    return inverse_dynamics(robot, traj, t).f21y


@_checked
def f21z(robot: Robot, traj, t):
    r"""Joint forces :math:`f_{21z}^i` at :math:`A_2` along the rail (N), eq. (25); (N, 3).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> rest = PoseTrajectory([0, 0, 0])
    >>> (f10(Robot(), rest, [0.0]) - f21z(Robot(), rest, [0.0])).round(4).tolist()  # m1 g sin(alpha_i)
    [[8.4957, 0.0, -8.4957]]
    """
    return inverse_dynamics(robot, traj, t).f21z


# ---------------------------------------------------------------------------
# the three terms of eq. (23)-(25), the printed forms, and statics by a second route
# ---------------------------------------------------------------------------
@_checked
def virtual_work_terms(robot: Robot, kin: Kinematics):
    r"""The three terms of eq. (23)-(25) for each unknown force, (N, 3) each.

    For the set of virtual velocities that exposes the force (``"a"`` for
    :math:`f_{10}`, ``"y"`` for :math:`f_{21y}`, ``"z"`` for :math:`f_{21z}`),

    ``direct``
        the accumulated force of the leg along the virtual translation:
        :math:`u_3^T\vec F_1`, :math:`u_2^T a_{21}^T\vec F_2` or :math:`u_3^T a_{21}^T\vec F_2`;
    ``rotation``
        :math:`\omega^v_{\mathcal S}\sum_i u_3^T\vec M_2^i` (all collars turn with the platform);
    ``sliding``
        :math:`v^{Av}_{32,\mathcal S}\,u_3^T\vec F^A_3` (the platform slides along edge A).

    Their sum is ``inverse_dynamics(...).f10``, ``.f21y``, ``.f21z``.

    Returns
    -------
    dict
        ``{"f10": {...}, "f21y": {...}, "f21z": {...}}``, inner keys
        ``direct``, ``rotation``, ``sliding`` (N).

    Notes
    -----
    Eq. (23)-(25), each with its own set of virtual velocities of eq. (16)
    (the printed eq. 24-25 reuse set :math:`\mathcal A`; see the errata).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> T = virtual_work_terms(Robot(), kin)
    >>> sum(T["f10"].values()).round(3).tolist()
    [[31.859, -8.496, -23.363]]
    """
    w = planar_wrenches(robot, kin)
    vv = virtual_velocities(kin.geom, cof=kin.cof, v32_legs=(0,))
    direct = {"f10": w.F10z + w.F2z, "f21y": w.F2y, "f21z": w.F2z}
    sets = {"f10": "a", "f21y": "y", "f21z": "z"}
    out = {}
    for name, key in sets.items():
        out[name] = {
            "direct": direct[name],
            "rotation": vv.omega[key] * w.M2sum[:, None],
            "sliding": vv.v32[key][:, :, 0] * w.F3z[:, None],
        }
    return out


@_checked
def printed_joint_forces(robot: Robot, kin: Kinematics):
    r"""The joint forces as eq. (24)-(25) are printed, with set :math:`\mathcal A`'s virtual velocities, (N, 3) x 2.

    Only to show the size of the erratum: the correct forces use sets :math:`\mathcal Y` and :math:`\mathcal Z`
    (:func:`prp3lib.virtual_work.inverse_dynamics`). Set :math:`\mathcal Z` moves the platform
    exactly as set :math:`\mathcal A`, so only :math:`f_{21y}` changes.

    Returns
    -------
    f21y_printed, f21z_printed : ndarray (N, 3)

    Notes
    -----
    Eq. (24)-(25) as printed (see the errata).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics, inverse_dynamics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> fy, fz = printed_joint_forces(Robot(), kin)
    >>> dyn = inverse_dynamics(Robot(), None, [0.0], kin=kin)
    >>> bool(np.allclose(fz, dyn.f21z)), bool(np.allclose(fy, dyn.f21y))
    (True, False)
    """
    T = virtual_work_terms(robot, kin)
    a = T["f10"]
    common_a = a["rotation"] + a["sliding"]
    return T["f21y"]["direct"] + common_a, T["f21z"]["direct"] + common_a


@_checked
def static_actuator_forces(robot: Robot, q):
    r"""Actuator forces that hold the robot at rest at a pose, from the potential energy, (3,) in N.

    The potential energy is :math:`V = m_3 g\, y^G + (m_1+m_2) g \sum_i y_{A_1,i}`
    (the collars sit on the sliders; their rotation does no work against
    gravity). With :math:`\delta y_{A_1,i} = \sin\alpha_i\,\delta\lambda_{10}^i`
    and :math:`\delta\vec q = J\,\delta\vec\lambda_{10}`,
    :math:`J = (J^{-1})^{-1}`, virtual work at rest gives

    .. math::

       f_{10}^i = \frac{\partial V}{\partial\lambda_{10}^i}
       = m_3 g\, J_{2i} + (m_1 + m_2)\, g \sin\alpha_i .

    It uses only :func:`prp3lib.velocities.inverse_jacobian`, none of the
    wrenches of eq. (19)-(22): an independent check of eq. (23) at rest.

    Parameters
    ----------
    robot : Robot
    q : sequence of 3 floats
        Pose (xG, yG, phi) in m, m, rad.

    Notes
    -----
    Principle of virtual work at rest; compare with eq. (23) for zero
    velocities and accelerations.

    Examples
    --------
    >>> static_actuator_forces(Robot(), (0.0, 0.0, 0.0)).round(3).tolist()
    [31.859, -8.496, -23.363]
    """
    q = np.asarray(q, dtype=float).reshape(3, 1)
    J = np.linalg.inv(inverse_jacobian(robot, q)[0])
    return robot.m3 * robot.g * J[1] + (robot.m1 + robot.m2) * robot.g * np.sin(robot.alpha)
