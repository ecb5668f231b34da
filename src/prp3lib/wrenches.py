r"""Weight and inertia wrenches and their recursive accumulation, eq. (19)-(22).

For every body :math:`T_k` the paper forms the wrench that the rest of the
mechanism must supply to it, :math:`\vec F_{k0} = -\vec F^{in}_k - \vec F^*_k`
and :math:`\vec M_{k0} = -\vec M^{in}_k - \vec M^*_k` (eq. 22), about its first
joint and in its own frame, from its inertia wrench (eq. 20) and the wrench of
its weight (eq. 19). Going down each open chain, eq. (21) accumulates

.. math::

   \vec F_k = \vec F_{k0} + a^T_{k+1,k}\vec F_{k+1},\qquad
   \vec M_k = \vec M_{k0} + a^T_{k+1,k}\vec M_{k+1} + \tilde r_{k+1,k}\, a^T_{k+1,k}\vec F_{k+1}.

As in the paper, the platform belongs to leg A's open tree; legs B and C end
at their collars.

Two implementations are given. :func:`wrench_tree` follows eq. (19)-(22) with
the 3x3 matrices of :mod:`prp3lib.frames` (the teaching route). The
``*_planar`` functions give the same quantities as component arrays in the base
frame (the terms that the fast route of :func:`prp3lib.virtual_work.inverse_dynamics`
evaluates block by block); the tests check that both agree.

Sign convention (see the errata, eq. 19): here :math:`\vec F^*_k` is the
weight itself, :math:`-m_k g\, a_{k0}\vec u_2` with :math:`y_0` up, so that
:math:`\vec F_{k0}` is the force *required* to produce the motion.
"""

from __future__ import annotations

import numpy as np

from .checks import checked as _checked
from .accelerations import angular_accelerations, joint_accelerations
from .frames import a10, a20, a21, a30, a32, skew, u2, u3
from .geometry import r32 as _r32, r3G as _r3G
from .kinematics import Kinematics
from .robot import E_RAIL, Robot, leg_index as _leg
from .velocities import angular_velocities

__all__ = ["weight_wrench", "inertia_wrench", "wrench_tree", "PlanarWrenches", "planar_wrenches", "body_wrenches_base", "TreeComponents", "tree_components"]


def _frames(robot, kin, j):
    phi = kin.q[2]
    n = phi.shape[0]
    al = robot.alpha[j]
    return [np.broadcast_to(a10(al), (n, 3, 3)), a20(al, phi), a30(al, phi)]


def _mass_centres(robot, kin, j):
    """Vectors from each body's first joint to its mass centre, in its own frame."""
    n = kin.t.shape[0]
    z = np.zeros((n, 3))
    return [z, z, np.broadcast_to(_r3G(robot), (n, 3))]


def _inertia_tensors(robot):
    """Inertia tensors about each body's first joint, in its own frame (planar part only).

    The plane normal is -x1 for the slider (its tensor is zero: a slider does
    not turn), z2 for the collar and -x3 for the platform, whose z3 lies along
    its edge.
    """
    n2 = u3
    n3 = a32() @ u3                      # the plane normal in T3, (-1, 0, 0)
    return [np.zeros((3, 3)), robot.J2 * np.outer(n2, n2), robot.J3_A3 * np.outer(n3, n3)]


@_checked
def weight_wrench(robot: Robot, kin, leg):
    r"""Wrench of the weights :math:`(\vec F^*_k, \vec M^*_k)` of a leg's bodies, eq. (19).

    :math:`\vec F^*_k = -m_k g\, a_{k0}\vec u_2`, :math:`\vec M^*_k = \tilde r^C_k \vec F^*_k`,
    in frame :math:`T_k`, about the joint :math:`A_k`. Bodies 1, 2, 3 (the
    platform is included for every leg; the virtual-work formulas use it in
    leg A only).

    Notes
    -----
    Eq. (19), with the sign of the book's convention, :math:`y_0` up (a convention, not an
    erratum: see "Conventions that differ" in the errata).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> F, M = weight_wrench(Robot(), kin, "A")[0]
    >>> (F[0].round(3) + 0.0).tolist()   # slider A's weight on its axes x1, y1, z1
    [0.0, -4.905, -8.496]
    """
    j = _leg(leg)
    A = _frames(robot, kin, j)
    rc = _mass_centres(robot, kin, j)
    out = []
    for a, m, r in zip(A, (robot.m1, robot.m2, robot.m3), rc):
        F = -m * robot.g * (a @ u2)
        M = np.cross(r, F)
        out.append((F, M))
    return out


@_checked
def inertia_wrench(robot: Robot, kin, leg):
    r"""Inertia force and moment :math:`(\vec F^{in}_k, \vec M^{in}_k)` of a leg's bodies, eq. (20).

    :math:`\vec F^{in}_k = -m_k\{\vec\gamma_{k0} + (\tilde\omega^2_{k0}+\tilde\varepsilon_{k0})\vec r^C_k\}`,
    :math:`\vec M^{in}_k = -\{m_k\tilde r^C_k\vec\gamma_{k0} + \hat J_k\vec\varepsilon_{k0}
    + \tilde\omega_{k0}\hat J_k\vec\omega_{k0}\}`, about :math:`A_k`, with
    :math:`\hat J_3` about :math:`A_3` (the parallel-axis transfer of ``robot.J3``).

    Notes
    -----
    Eq. (20); the factor :math:`m_k` multiplies only the first term of the
    moment (see the errata).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0], qdd=[0, 1.0, 0]), [0.0])
    >>> F, M = inertia_wrench(Robot(), kin, "A")[2]
    >>> bool(np.allclose(a30(np.pi / 3, 0.0).T @ F[0], [0, -3.0, 0]))  # -m3 a_G
    True
    """
    j = _leg(leg)
    W = angular_velocities(robot, kin, j)
    E = angular_accelerations(robot, kin, j)
    G = joint_accelerations(robot, kin, j)
    rc = _mass_centres(robot, kin, j)
    Js = _inertia_tensors(robot)
    out = []
    for k, m in enumerate((robot.m1, robot.m2, robot.m3)):
        Wk, Ek, r = W[k], E[k], rc[k]
        w = np.stack([Wk[:, 2, 1], Wk[:, 0, 2], Wk[:, 1, 0]], axis=1)
        F = -m * (G[k] + np.einsum("nij,nj->ni", Wk @ Wk + skew(Ek), r))
        Jw = w @ Js[k].T
        M = -(m * np.cross(r, G[k]) + Ek @ Js[k].T + np.cross(w, Jw))
        out.append((F, M))
    return out


@_checked
def wrench_tree(robot: Robot, kin, leg, *, with_platform=None):
    r"""Accumulated wrenches :math:`(\vec F_k, \vec M_k)`, k = 1, 2, 3, of a leg's open tree, eq. (21)-(22).

    Each is expressed in frame :math:`T_k` and taken about :math:`A_k`.
    ``with_platform`` (default: True for leg A only, as in the paper)
    decides whether the platform closes the tree; otherwise
    :math:`\vec F_3 = \vec M_3 = 0`.

    Notes
    -----
    Eq. (21)-(22), with eq. (19)-(20) for the body wrenches.

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> (F1, M1), (F2, M2), (F3, M3) = wrench_tree(Robot(), kin, "B")
    >>> float(F3.sum()), float(np.linalg.norm(F2).round(4))   # collar B's weight
    (0.0, 7.3575)
    """
    j = _leg(leg)
    if with_platform is None:
        with_platform = j == 0
    Fin = inertia_wrench(robot, kin, j)
    Fst = weight_wrench(robot, kin, j)
    body = [(-fi - fs, -mi - ms) for (fi, mi), (fs, ms) in zip(Fin, Fst)]   # eq. (22)
    if not with_platform:
        body[2] = (np.zeros_like(body[2][0]), np.zeros_like(body[2][1]))
    phi = kin.q[2]
    n = phi.shape[0]
    A_rel = [None, a21(phi), np.broadcast_to(a32(), (n, 3, 3))]      # a_{k+1,k}, k = 1, 2
    r_rel = [np.zeros((n, 3)), _r32(kin.lam32[:, j])]                # r_{21}, r_{32}
    F, M = body[2]
    out = [(F, M)]
    for k in (1, 0):                                                 # bodies 2 then 1
        aT = np.swapaxes(A_rel[k + 1], -1, -2)
        Fp = np.einsum("nij,nj->ni", aT, F)
        Mp = np.einsum("nij,nj->ni", aT, M)
        F = body[k][0] + Fp
        M = body[k][1] + Mp + np.cross(r_rel[k], Fp)
        out.insert(0, (F, M))
    return out


class PlanarWrenches:
    r"""The accumulated wrenches of eq. (21) that eq. (23)-(25) need, as base-frame components.

    Arrays are (N, 3), one column a leg, unless noted.

    Attributes
    ----------
    F10z : ndarray
        The slider's own required force along its rail, :math:`u_3^T \vec F_{10}`
        (the accumulated :math:`u_3^T\vec F_1` is ``F10z + F2z``).
    F2y, F2z : ndarray
        :math:`u_2^T a_{21}^T\vec F_2` and :math:`u_3^T a_{21}^T\vec F_2`, the
        tree's force at :math:`A_2` across and along the rail.
    M2sum : ndarray, shape (N,)
        :math:`\sum_i u_3^T\vec M_2^i`, moments about the joints :math:`A_2`.
    F3z : ndarray, shape (N,)
        :math:`u_3^T \vec F^A_3`, the platform's required force along edge A.
    """

    __slots__ = ("F10z", "F2y", "F2z", "M2sum", "F3z")


@_checked
def planar_wrenches(robot: Robot, kin) -> PlanarWrenches:
    r"""The wrenches of eq. (19)-(22) accumulated by eq. (21), in component form.

    Slider and collar translate with :math:`\gamma_{10} e_i` and the collar turns
    with :math:`\ddot\phi`; the platform's required force is
    :math:`m_3(\ddot{\vec r}^G + g\,\vec y_0)` and its moment about G
    :math:`J_3\ddot\phi`. Moving them to :math:`A_2` of leg A gives
    :math:`M^A_2 = J_2\ddot\phi + J_3\ddot\phi + (G - A_2)\times \vec F_{30}`.

    Notes
    -----
    Eq. (19)-(22) reduced to the plane.

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> w = planar_wrenches(Robot(), inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0]))
    >>> w.F2y.round(4).tolist()   # collar weights across the rails; leg A adds the platform's
    [[18.3938, -7.3575, 3.6788]]
    """
    g = robot.g
    eps = kin.qdd[2]
    e = E_RAIL
    geom = kin.geom
    gam = kin.gamma10
    F3x = robot.m3 * kin.qdd[0]
    F3y = robot.m3 * (kin.qdd[1] + g)
    w = PlanarWrenches()
    # slider and collar: required force m (gamma10 e + g y0); along e and across (y1 = k x e)
    w.F10z = robot.m1 * (gam + g * e[:, 1])
    w.F2z = robot.m2 * (gam + g * e[:, 1])
    w.F2y = np.broadcast_to(robot.m2 * g * e[:, 0], gam.shape).copy()
    w.F2z[:, 0] += e[0, 0] * F3x + e[0, 1] * F3y
    w.F2y[:, 0] += -e[0, 1] * F3x + e[0, 0] * F3y
    w.M2sum = (3.0 * robot.J2 + robot.J3) * eps - (geom.rx[:, 0] * F3y - geom.ry[:, 0] * F3x)
    w.F3z = geom.dx[:, 0] * F3x + geom.dy[:, 0] * F3y
    return w


# ---------------------------------------------------------------------------
# wrenches in the base frame, and the parts of the tree accumulation
# ---------------------------------------------------------------------------
@_checked
def body_wrenches_base(robot: Robot, kin: Kinematics, leg, kind="required"):
    r"""Wrenches of a leg's three bodies about their first joints, in base-frame components.

    Parameters
    ----------
    robot : Robot
    kin : Kinematics
    leg : str or int
    kind : {"inertia", "weight", "required"}
        :math:`(\vec F^{in}_k, \vec M^{in}_k)` of eq. (20), :math:`(\vec F^*_k, \vec M^*_k)`
        of eq. (19) (the weight, :math:`y_0` up), or the required wrench
        :math:`(\vec F_{k0}, \vec M_{k0}) = -(\text{inertia}) - (\text{weight})` of eq. (22).

    Returns
    -------
    list of three (F, M) pairs, each (N, 3): :math:`a_{k0}^T` times the
    body-frame vectors of :mod:`prp3lib.wrenches`. In the plane F has no z
    component and M only a z component (counter-clockwise positive).

    Notes
    -----
    Eq. (19), (20), (22), mapped to the base by :math:`a_{k0}^T` (eq. 3).

    Examples
    --------
    >>> from prp3lib import PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> F, M = body_wrenches_base(Robot(), kin, "B", "weight")[0]
    >>> (F[0].round(3) + 0.0).tolist()   # slider B's weight, y0 up
    [0.0, -9.81, 0.0]
    """
    if kind not in ("inertia", "weight", "required"):
        raise ValueError(f"kind must be 'inertia', 'weight' or 'required', got {kind!r}")
    j = _leg(leg)
    phi = kin.q[2]
    al = robot.alpha[j]
    n = phi.shape[0]
    A = [np.broadcast_to(a10(al), (n, 3, 3)), a20(al, phi), a30(al, phi)]
    if kind == "inertia":
        body = inertia_wrench(robot, kin, j)
    elif kind == "weight":
        body = weight_wrench(robot, kin, j)
    else:
        body = [(-fi - fs, -mi - ms) for (fi, mi), (fs, ms)
                in zip(inertia_wrench(robot, kin, j), weight_wrench(robot, kin, j))]
    to0 = lambda a, v: np.einsum("nki,nk->ni", a, v)     # a_k0^T v
    return [(to0(a, F), to0(a, M)) for a, (F, M) in zip(A, body)]


class TreeComponents:
    r"""Scalar components of the accumulated wrenches of eq. (21), taken from :func:`prp3lib.wrenches.wrench_tree`.

    Attributes
    ----------
    F1z : ndarray (N, 3)
        :math:`u_3^T\vec F_1`, the accumulated force at :math:`A_1` along the rail
        (slider, collar and, in leg A, platform); one column a leg.
    F2y, F2z : ndarray (N, 3)
        :math:`u_2^T a_{21}^T\vec F_2` and :math:`u_3^T a_{21}^T\vec F_2`.
    M2sum : ndarray (N,)
        :math:`\sum_i u_3^T\vec M_2^i`.
    F3z : ndarray (N,)
        :math:`u_3^T\vec F_3^A`.
    """

    __slots__ = ("F1z", "F2y", "F2z", "M2sum", "F3z")


@_checked
def tree_components(robot: Robot, kin: Kinematics) -> TreeComponents:
    r"""The components of eq. (21) that eq. (23)-(25) use, computed with the 3x3 matrices.

    Compare with :func:`prp3lib.wrenches.planar_wrenches`: there ``F10z`` is
    the slider's own term :math:`u_3^T\vec F_{10}` (eq. 22), so
    ``F1z == F10z + F2z``, while ``F2y``, ``F2z``, ``M2sum`` and ``F3z`` are
    the same quantities.

    Notes
    -----
    Eq. (21)-(22), with the open trees of :func:`prp3lib.wrenches.wrench_tree`
    (the platform in leg A's tree).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> tree_components(Robot(), kin).F1z.round(4).tolist()   # rest: weights along the rails
    [[40.3546, 0.0, -14.8675]]
    """
    trees = [wrench_tree(robot, kin, j) for j in range(3)]
    A21T = np.swapaxes(a21(kin.q[2]), -1, -2)
    out = TreeComponents()
    out.F1z = np.stack([tr[0][0] @ u3 for tr in trees], axis=1)
    F2_in_1 = [np.einsum("nij,nj->ni", A21T, tr[1][0]) for tr in trees]
    out.F2y = np.stack([f @ u2 for f in F2_in_1], axis=1)
    out.F2z = np.stack([f @ u3 for f in F2_in_1], axis=1)
    out.M2sum = sum(tr[1][1] @ u3 for tr in trees)
    out.F3z = trees[0][2][0] @ u3
    return out
