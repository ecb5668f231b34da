# Kept whole (over 600 lines): the mass matrix, the bias forces and ``simulate`` are one model.
r"""Forward dynamics from the virtual-work model (beyond the paper).

The paper stops at inverse dynamics: given the platform's motion, eq. (23)
gives the actuator forces. Those forces are affine in the platform's
accelerations :math:`\ddot q = (\ddot x^G, \ddot y^G, \ddot\phi)`:

.. math::

   f_{10} = M(q)\,\ddot q + b(q, \dot q),

where :math:`b` (the *bias forces*) holds the velocity terms and gravity.
Column *k* of :math:`M` is the change of :math:`f_{10}` for a unit
acceleration along coordinate *k* at the same pose and velocity, so both come
out of :func:`~prp3lib.virtual_work.inverse_dynamics` itself, evaluated at
four accelerations per state. Solving :math:`M\ddot q = f_{10} - b` gives the
forward dynamics, and :func:`simulate` integrates it with
``scipy.integrate.solve_ivp``.

:math:`M` maps accelerations to *actuator* forces, so it mixes units (N per
m/s^2 and N per rad/s^2) and is not symmetric. The symmetric, positive
definite inertia matrix of the pose coordinates is
:math:`M_q = J^{-T} M` (:func:`pose_mass_matrix`), where
:math:`J^{-1}` is the inverse Jacobian of eq. (14) (:math:`v_{10} = J^{-1}\dot q`):
the actuators' power :math:`f_{10}\cdot v_{10}` equals
:math:`(J^{-T} f_{10})\cdot\dot q`.

States are given as (N, 3) arrays: rows are samples, columns
:math:`x^G, y^G, \phi` (m, m, rad) for ``q`` and their rates for ``qd``; forces
``f10`` have columns legs A, B, C (N). One state may be given as three
numbers (shape (3,)): :func:`actuator_forces`, :func:`mass_matrix`,
:func:`bias_forces` and :func:`forward_dynamics` then return (3,) (or
(3, 3)) and run the engine's single-state form (``prp3lib.engine.state``),
checks included, in a few microseconds.

Past the paper, a real robot's forces (parameters of :class:`~prp3lib.robot.Robot`,
all off by default):

* a **payload** on the platform is part of the rigid bodies: it enters
  :math:`M(q)` and :math:`b(q, \dot q)` (the engine's stage
  ``platform_load``);
* **rail friction** depends on the slider rates only, like the velocity
  terms: it enters :math:`b(q, \dot q)` as the force
  :math:`F_c\tanh(v_{10}/v_\epsilon) + c_v v_{10}` the actuators must add
  (stage ``rail_friction``), never :math:`M`;
* a **wrench applied to the platform** :math:`w_e = (F_{ex}, F_{ey}, M_e)`
  is an argument, ``wrench=``: values at the states for the state functions
  (:func:`actuator_forces`, :func:`bias_forces`, :func:`forward_dynamics`),
  a function of time for :func:`simulate` (and
  :func:`~prp3lib.virtual_work.inverse_dynamics`); it enters :math:`b`,
  so :math:`f_{10} = M\ddot q + b(q, \dot q; w_e)`;
* a **force limit** acts on the forces the actuators deliver:
  :func:`forward_dynamics` and :func:`simulate` apply
  :math:`\mathrm{clip}(f_{10}, -\bar f, \bar f)` (:meth:`Robot.saturate
  <prp3lib.robot.Robot.saturate>`), and :func:`simulate` reports the time
  each actuator spent saturated. The inverse dynamics gives the force the
  motion *needs*, which may exceed the limit.
"""

from __future__ import annotations

import bisect
import math

import numpy as np

from . import engine
from .checks import (flag, MAX_SAMPLES, TOL_TYPE_I, TOL_TYPE_II, margins_pass, positive, robot_arg,
                     state_errors, states, triple, wrench_arg, wrench_values)
from .errors import PRP3Error, SingularityError, WorkspaceError
from .kinematics import from_engine
from .robot import LEGS, Robot
from .trajectory import as_time
from .velocities import inverse_jacobian, type_ii_measure

__all__ = ["actuator_forces", "slider_states", "mass_matrix", "bias_forces", "pose_mass_matrix",
           "forward_dynamics", "mass_matrix_derivatives", "bias_derivatives", "state_matrix",
           "open_loop_eigenvalues", "Simulation",
           "simulate", "sample_times"]

_COORDS = ("xG", "yG", "phi")



def _one(robot, q, check):
    """The single-state engine of a robot, with the checks of a pose (type I, type II, strokes)."""
    one = engine.one_state(robot)
    if check and not one.passes(q, margins_pass):
        _kinematics(robot, np.array(q)[None, :], np.zeros((1, 3)), np.zeros((1, 3)), True)
    return one


def _kinematics(robot, q, qd, qdd, check, forces=False, wrench=None):
    """The engine's block form at (N, 3) states: (kin, forces (4, 3, N) or None), checked.

    ``wrench``: None or (3, N) rows applied to the platform (with ``forces``).
    """
    buf, out, total = engine.solve(robot, q.T, qd.T, qdd.T, forces, wrench)
    kin = from_engine(robot, None, np.zeros(q.shape[0]), q.T, qd.T, qdd.T, buf, total, False,
                      forces=out)
    if check:
        state_errors(robot, kin.geom, kin.type_ii)
    return kin, out


def _forces(robot, q, qd, qdd, check, wrench=None):
    """f10 of eq. (23) at (N, 3) states; (N, 3)."""
    return _kinematics(robot, q, qd, qdd, check, forces=True, wrench=wrench)[1][0].T


def _one_wrench(wrench, who):
    """One state's wrench as three floats, or None."""
    return None if wrench is None else tuple(wrench_values(wrench, 1, who)[:, 0].tolist())


def actuator_forces(robot: Robot, q, qd, qdd, *, wrench=None, check=True):
    r"""Actuator forces :math:`f_{10}` (N) at given states and accelerations; (N, 3).

    The inverse dynamics of :func:`~prp3lib.virtual_work.inverse_dynamics` at
    states that need not form a motion (no crossing check between samples).

    Parameters
    ----------
    robot : Robot
    q, qd, qdd : array_like, shape (N, 3) or (3,)
        Poses, rates and accelerations, columns (xG, yG, phi); for one state
        of shape (3,) the result has shape (3,).
    wrench : array_like, shape (3,) or (N, 3), optional
        A wrench applied to the platform at each state, columns
        :math:`(F_{ex}, F_{ey}, M_e)` (N, N, N m; the force at G).
    check : bool
        Raise :class:`~prp3lib.errors.SingularityError` near type I or II
        singularities and :class:`~prp3lib.errors.WorkspaceError` outside the
        strokes (default).

    Notes
    -----
    Eq. (23), beyond the paper in its input (states instead of a motion) and,
    for a robot with a payload or rail friction or for a ``wrench``, in the
    terms of :mod:`prp3lib.dynamics`' note.

    Examples
    --------
    >>> actuator_forces(Robot(), [0, 0, 0], [0, 0, 0], [0, 0, 0]).round(3).tolist()   # statics
    [31.859, -8.496, -23.363]

    Pushing the platform up with its own weight, 3 kg x 9.81 m/s^2, leaves the
    sliders and collars to carry:

    >>> actuator_forces(Robot(), [0, 0, 0], [0, 0, 0], [0, 0, 0],
    ...                 wrench=[0.0, 29.43, 0.0]).round(3).tolist()
    [14.868, 0.0, -14.868]
    """
    check = flag(check, "check", "actuator_forces")
    robot_arg(robot)
    a, b, c = triple(q), triple(qd), triple(qdd)
    if a is not None and b is not None and c is not None:
        return np.array(_one(robot, a, check).forces(a, b, c, _one_wrench(wrench,
                                                                          "actuator_forces")))
    q, one = states("q", q), np.ndim(q) == 1
    n = q.shape[0]
    f = _forces(robot, q, states("qd", qd, n), states("qdd", qdd, n), check,
                wrench_values(wrench, n, "actuator_forces"))
    return f[0] if one else f




def slider_states(robot: Robot, q, qd, *, check=True):
    r"""Slider positions :math:`\lambda_{10}` (m) and rates :math:`v_{10}` (m/s) at given states; two (N, 3), or (3,) for one state.

    The joint values a controller on the sliders compares with its plan, at
    states that need not form a motion.

    Parameters
    ----------
    robot : Robot
    q, qd : array_like, shape (N, 3) or (3,)
        Poses and their rates, columns (xG, yG, phi).
    check : bool
        Raise near type I or II singularities and outside the strokes (default).

    Notes
    -----
    Eq. (10) and (14).

    Examples
    --------
    >>> lam, v = slider_states(Robot(), [0, 0.025, 0], [0, 0.1, 0])
    >>> lam.round(5).tolist(), v.round(5).tolist()
    ([0.02887, -0.01443, -0.01443], [0.11547, -0.05774, -0.05774])
    """
    check = flag(check, "check", "slider_states")
    robot_arg(robot)
    a, b = triple(q), triple(qd)
    if a is not None and b is not None:
        lam, v = _one(robot, a, check).joints(a, b)
        return np.array(lam), np.array(v)
    q, one = states("q", q), np.ndim(q) == 1
    z = np.zeros_like(q)
    kin = _kinematics(robot, q, states("qd", qd, q.shape[0]), z, check)[0]
    lam, v = np.array(kin.lam10), np.array(kin.v10)
    return (lam[0], v[0]) if one else (lam, v)

def _model(robot, q, qd, check, wrench=None):
    """M (N, 3, 3) and b (N, 3) from one block call of the engine on 4N (moving: 5N) states.

    M does not depend on the rates: its columns are differenced at rest, where the
    velocity terms (at huge rates far larger than the inertial forces) cannot swamp them.
    ``wrench`` (3, N) rows or None: applied in b's block only (it is constant in qdd).
    """
    n = q.shape[0]
    blocks = 5 if qd.any() or wrench is not None else 4
    Q = np.tile(q, (blocks, 1))
    Qd = np.zeros((blocks * n, 3))
    Qd[(blocks - 1) * n:] = qd                   # the last block: b at the given rates
    Qdd = np.zeros((blocks * n, 3))
    for k in range(3):
        Qdd[k * n:(k + 1) * n, k] = 1.0
    W = None
    if wrench is not None:
        W = np.zeros((3, blocks * n))
        W[:, (blocks - 1) * n:] = wrench
    f = _forces(robot, Q, Qd, Qdd, check, W).reshape(blocks, n, 3)
    b = f[-1]
    M = np.transpose(f[:3] - f[3], (1, 2, 0))    # M[:, i, k] = f10_i(e_k) - f10_i(0), at rest
    return M, b


def mass_matrix(robot: Robot, q):
    r"""The matrix :math:`M(q)` that maps platform accelerations to actuator forces; (N, 3, 3), or (3, 3) for one pose.

    ``M[n] @ qdd`` is the part of :math:`f_{10}` that the accelerations
    :math:`(\ddot x^G, \ddot y^G, \ddot\phi)` need; row *i* is leg *i*.

    Parameters
    ----------
    robot : Robot
    q : array_like, shape (N, 3) or (3,)
        Poses (xG, yG, phi).

    Notes
    -----
    Beyond the paper: column *k* is eq. (23) for a unit acceleration along
    coordinate *k*, less eq. (23) at zero acceleration (the forces are affine
    in the accelerations).

    Examples
    --------
    At the central configuration slider A, on the rail at 60 degrees, does not
    feel a horizontal acceleration of the platform:

    >>> mass_matrix(Robot(), [0, 0, 0]).round(4).tolist()
    [[0.0, 3.7528, 0.4062], [-3.25, -1.8764, 0.4062], [3.25, -1.8764, 0.4062]]
    """
    robot_arg(robot)
    a = triple(q)
    if a is not None:
        return np.array(_one(robot, a, True).mass_matrix(a)).reshape(3, 3)
    q, one = states("q", q), np.ndim(q) == 1
    M = _model(robot, q, np.zeros_like(q), True)[0]
    return M[0] if one else M


def bias_forces(robot: Robot, q, qd, *, wrench=None):
    r"""The actuator forces at zero platform acceleration, :math:`b(q, \dot q)` (N); (N, 3), or (3,) for one state.

    They hold the velocity (centripetal and Coriolis) terms and gravity:
    :math:`f_{10} = M(q)\ddot q + b(q, \dot q)`; for a real robot also its
    payload's, its rail friction and a ``wrench`` applied to the platform
    ((3,) or (N, 3), columns :math:`F_{ex}, F_{ey}, M_e`), as the module's
    note says.

    Notes
    -----
    Beyond the paper: eq. (23) with :math:`\ddot q = 0`.

    Examples
    --------
    At rest, the static forces:

    >>> bias_forces(Robot(), [0, 0, 0], [0, 0, 0]).round(3).tolist()
    [31.859, -8.496, -23.363]

    Sliding up at 0.1 m/s along y, the rails' Coulomb force of 2 N (smoothed
    over 1 mm/s: all of it at these speeds) adds to each slider its 2 N
    against the slider's rate:

    >>> r = Robot(coulomb=2.0)
    >>> (bias_forces(r, [0, 0, 0], [0, 0.1, 0]) - bias_forces(Robot(), [0, 0, 0], [0, 0.1, 0])).round(6).tolist()
    [2.0, -2.0, -2.0]
    """
    robot_arg(robot)
    a, b = triple(q), triple(qd)
    if a is not None and b is not None:
        return np.array(_one(robot, a, True).forces(a, b, (0.0, 0.0, 0.0),
                                                    _one_wrench(wrench, "bias_forces")))
    q, one = states("q", q), np.ndim(q) == 1
    n = q.shape[0]
    b = _forces(robot, q, states("qd", qd, n), np.zeros_like(q), True,
                wrench_values(wrench, n, "bias_forces"))
    return b[0] if one else b


def pose_mass_matrix(robot: Robot, q):
    r"""The inertia matrix of the pose coordinates, :math:`M_q = J^{-T} M`; (N, 3, 3).

    Symmetric and positive definite away from singularities; the kinetic
    energy is :math:`\tfrac12\dot q^T M_q\dot q`.

    Notes
    -----
    Beyond the paper: :math:`J^{-1}` of eq. (14) (``inverse_jacobian``) and
    :func:`mass_matrix`.

    Examples
    --------
    At the centre a translation of the platform at unit speed drives the three
    sliders, with their collars, at speeds whose squares add up to 2 (each
    translation column of :math:`J^{-1}` has squared norm 2), so the
    translations carry :math:`m_3 + 2(m_1 + m_2)` = 6.5 kg, not the whole
    moving mass :math:`m_3 + 3(m_1 + m_2)` = 8.25 kg:

    >>> pose_mass_matrix(Robot(), [0, 0, 0])[0].round(4).tolist()
    [[6.5, 0.0, 0.0], [0.0, 6.5, 0.0], [0.0, 0.0, 0.1219]]
    """
    robot_arg(robot)
    q = states("q", q)
    M = _model(robot, q, np.zeros_like(q), True)[0]
    Jinv = inverse_jacobian(robot, q.T)                      # eq. (14), rows legs
    return np.einsum("nik,nij->nkj", Jinv, M)


def forward_dynamics(robot: Robot, q, qd, f10, *, wrench=None, check=True):
    r"""Platform accelerations produced by actuator forces: solve :math:`M\ddot q = f_{10} - b`; (N, 3), or (3,) for one state.

    Parameters
    ----------
    robot : Robot
    q, qd : array_like, shape (N, 3) or (3,)
        Poses (xG, yG, phi) and their rates.
    f10 : array_like, shape (N, 3) or (3,)
        Actuator forces of legs A, B, C (N), as commanded: the robot's force
        limit clips them (:meth:`Robot.saturate <prp3lib.robot.Robot.saturate>`).
    wrench : array_like, shape (3,) or (N, 3), optional
        A wrench applied to the platform, columns :math:`(F_{ex}, F_{ey}, M_e)`.
    check : bool
        Raise :class:`~prp3lib.errors.SingularityError` near a type I or a type
        II singularity (where :math:`M` grows without bound and
        :math:`M^{-1}` loses rank) and :class:`~prp3lib.errors.WorkspaceError`
        outside the strokes (default).

    Returns
    -------
    ndarray, shape (N, 3), or (3,) for one state
        :math:`(\ddot x^G, \ddot y^G, \ddot\phi)`.

    Notes
    -----
    Beyond the paper: the inverse of eq. (23) at a given state.

    Examples
    --------
    The static forces hold the platform at rest:

    >>> f = bias_forces(Robot(), [0, 0, 0], [0, 0, 0])
    >>> bool(abs(forward_dynamics(Robot(), [0, 0, 0], [0, 0, 0], f)).max() < 1e-12)
    True
    """
    check = flag(check, "check", "forward_dynamics")
    robot_arg(robot)
    a, b, c = triple(q), triple(qd), triple(f10)
    if a is not None and b is not None and c is not None:
        if robot.has_limit:
            c = tuple(robot.saturate(c).tolist())
        try:
            return np.array(_one(robot, a, check).accelerations(
                a, b, c, _one_wrench(wrench, "forward_dynamics")))
        except ZeroDivisionError:       # only at a singular pose, with check=False
            raise SingularityError(f"forward_dynamics: the mass matrix is singular (pose {list(a)}): "
                                   "no unique accelerations", index=0) from None
    q, one = states("q", q), np.ndim(q) == 1
    n = q.shape[0]
    qd = states("qd", qd, n)
    f10 = robot.saturate(states("f10", f10, n))
    M, b = _model(robot, q, qd, check, wrench_values(wrench, n, "forward_dynamics"))
    try:
        qdd = np.linalg.solve(M, (f10 - b)[:, :, None])[:, :, 0]
        return qdd[0] if one else qdd
    except np.linalg.LinAlgError:       # only at a singular pose, with check=False
        k = int(np.argmin(np.abs(np.linalg.det(M))))
        raise SingularityError(f"forward_dynamics: the mass matrix is singular at sample {k} "
                               f"(pose {q[k].tolist()}): no unique accelerations",
                               index=k) from None


def _derivatives(robot, q, qd, qdd=None):
    r"""M, b, dM/dq, db/dq, db/dqd (and the tangents at qdd) from one tangent pass of the engine.

    The pass runs at 4 states at rest per pose (unit accelerations and none: M and dM/dq, as
    :func:`_model` differences them) and at the given rates (b and its derivatives), and, with
    ``qdd``, at the state itself. Inputs checked by the caller.
    """
    from .engine.derivatives import tangents
    n = q.shape[0]
    blocks = 5 if qdd is None else 6
    Q = np.tile(q, (blocks, 1))
    Qd = np.zeros((blocks * n, 3))
    Qd[4 * n:] = np.tile(qd, (blocks - 4, 1))
    Qdd = np.zeros((blocks * n, 3))
    for k in range(3):
        Qdd[k * n:(k + 1) * n, k] = 1.0
    if qdd is not None:
        Qdd[5 * n:] = qdd
    tg = tangents(robot, Q, Qd, Qdd)
    f, fq = tg.f10.reshape(blocks, n, 3), tg.df10_dq.reshape(blocks, n, 3, 3)
    M = np.transpose(f[:3] - f[3], (1, 2, 0))                     # M[:, i, j]
    dM = np.transpose(fq[:3] - fq[3], (1, 2, 0, 3))               # dM[:, i, j, k] = dM_ij / dq_k
    b, db_dq, db_dqd = f[4], fq[4], tg.df10_dqd.reshape(blocks, n, 3, 3)[4]
    return M, b, dM, db_dq, db_dqd, tg


def mass_matrix_derivatives(robot: Robot, q):
    r"""The derivatives of the mass matrix along the pose, :math:`\partial\mathbf M_{ij}/\partial q_k`; (N, 3, 3, 3), or (3, 3, 3) for one pose.

    ``dM[n, i, j, k]`` is the rate of change of :func:`mass_matrix` entry
    ``(i, j)`` (leg *i*, acceleration *j*) with coordinate *k* of the pose
    (xG, yG, phi). Exact: the chain rule through every stage of the engine
    (:mod:`prp3lib.engine.derivatives`), no finite step.

    Notes
    -----
    Beyond the paper: eq. (10), (17) and (19)-(25) differentiated along the pose.

    Examples
    --------
    At the centre slider A does not feel a horizontal acceleration (entry (A, xG) is 0), but
    a small turn of the platform makes it feel one, at the rate of minus entry (A, yG):

    >>> dM = mass_matrix_derivatives(Robot(), [0, 0, 0])
    >>> dM.shape, round(float(dM[0, 0, 2]), 4), round(float(mass_matrix(Robot(), [0, 0, 0])[0, 1]), 4)
    ((3, 3, 3), -3.7528, 3.7528)
    """
    robot_arg(robot)
    q, one = states("q", q), np.ndim(q) == 1
    _model(robot, q, np.zeros_like(q), True)                       # the checks of a pose
    dM = _derivatives(robot, q, np.zeros_like(q))[2]
    return dM[0] if one else dM


def bias_derivatives(robot: Robot, q, qd):
    r"""The derivatives of the bias forces, :math:`\partial f_{\rm bias}/\partial q` and :math:`\partial f_{\rm bias}/\partial\dot q`; two (N, 3, 3), or (3, 3) for one state.

    Row *i* is leg *i*, column *k* the coordinate (xG, yG, phi) or its rate.
    Exact: the chain rule through every stage of the engine.

    Notes
    -----
    Beyond the paper: eq. (23) at :math:`\ddot q = 0` differentiated.

    Examples
    --------
    At rest the bias forces are the static forces: they change with the pose, not with the rates.

    >>> dq, dqd = bias_derivatives(Robot(), [0, 0, 0], [0, 0, 0])
    >>> float(abs(dqd).max()), bool(abs(dq).max() > 1)
    (0.0, True)
    """
    robot_arg(robot)
    q, one = states("q", q), np.ndim(q) == 1
    qd = states("qd", qd, q.shape[0])
    _model(robot, q, qd, True)                                     # the checks of a state
    _, _, _, db_dq, db_dqd, _ = _derivatives(robot, q, qd)
    return (db_dq[0], db_dqd[0]) if one else (db_dq, db_dqd)


def state_matrix(robot: Robot, q, qd=(0.0, 0.0, 0.0), qdd=(0.0, 0.0, 0.0)):
    r"""Linearisation of the forward dynamics with the actuator forces held; (N, 6, 6).

    With :math:`f_{10}` held at the value that produces ``qdd`` at the state
    ``(q, qd)``, a small state error :math:`\delta = (\delta q, \delta\dot q)`
    obeys :math:`\dot\delta = H\,\delta` with

    .. math::

       H = \begin{pmatrix} 0 & I \\
           -M^{-1}\big(\tfrac{\partial M}{\partial q}\ddot q + \tfrac{\partial b}{\partial q}\big) &
           -M^{-1}\,\tfrac{\partial b}{\partial\dot q} \end{pmatrix},

    where :math:`(\tfrac{\partial M}{\partial q}\ddot q)_{ik} = \sum_j
    \tfrac{\partial M_{ij}}{\partial q_k}\ddot q_j`: differentiate
    :math:`M(q)\ddot q + b(q, \dot q) = f_{10}` at fixed :math:`f_{10}`. The
    derivatives are exact (:func:`mass_matrix_derivatives`,
    :func:`bias_derivatives`), with no finite step.

    Notes
    -----
    Beyond the paper: eq. (23) differentiated along the state, stage by stage.

    Examples
    --------
    >>> A = state_matrix(Robot(), [0, 0, 0])
    >>> A.shape, A[0, :3, 3:].tolist()[0]
    ((1, 6, 6), [1.0, 0.0, 0.0])
    """
    robot_arg(robot)
    q = states("q", q)
    n = q.shape[0]
    qd = states("qd", qd, n)
    qdd = states("qdd", qdd, n)
    _model(robot, q, qd, True)                                     # the checks of a state
    M, _, dM, db_dq, db_dqd, _ = _derivatives(robot, q, qd)
    A = np.zeros((n, 6, 6))
    A[:, :3, 3:] = np.eye(3)
    A[:, 3:, :3] = -np.linalg.solve(M, np.einsum("nijk,nj->nik", dM, qdd) + db_dq)
    A[:, 3:, 3:] = -np.linalg.solve(M, db_dqd)
    return A


def open_loop_eigenvalues(robot: Robot, q, qd=(0.0, 0.0, 0.0), qdd=(0.0, 0.0, 0.0)):
    r"""Eigenvalues (1/s) of :func:`state_matrix`, sorted by decreasing real part; (N, 6) complex.

    A positive real part is an error mode that grows like :math:`e^{\lambda t}`
    when the actuator forces are held.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    The central configuration is a saddle: one mode grows at about 6.2 1/s.

    >>> lam = open_loop_eigenvalues(Robot(), [0, 0, 0])[0]
    >>> round(float(lam[0].real), 2)
    6.18
    """
    A = state_matrix(robot, q, qd, qdd)
    lam = np.linalg.eigvals(A)
    order = np.argsort(-lam.real, axis=1, kind="stable")
    return np.take_along_axis(lam, order, axis=1)


class Simulation:
    """Result of :func:`simulate`.

    Attributes
    ----------
    t : ndarray (N,)
        Output times (s).
    q, qd : ndarray (N, 3)
        Pose (xG, yG, phi) and its rates at ``t``.
    f10 : ndarray (N, 3)
        Actuator forces applied at ``t`` (N), legs A, B, C: for a robot with
        a force limit, the forces the actuators delivered (saturated).
    saturated_time : ndarray (3,)
        The time (s) each actuator spent at its limit (zeros without one):
        exact under a sampled law (the held intervals whose force exceeds the
        limit), otherwise measured on the integrator's steps (the trapezoidal
        rule on the indicator "commanded force beyond the limit").
    stats : dict
        ``solve_ivp``'s statistics: ``nfev``, ``njev``, ``nlu``, ``status``,
        ``message``, ``method``; also attributes of the result (``sim.nfev``...).
        The force law is called once per evaluation of the right-hand side
        (``nfev`` times, plus 6 per finite-difference Jacobian of an implicit
        method, ``njev``), never after the integration.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> f = bias_forces(Robot(), [0, 0, 0], [0, 0, 0])
    >>> sim = simulate(Robot(), lambda t, q, qd: f, [0.0, 0.1], [0, 0, 0], [0, 0, 0])
    >>> sim, sim.status, sim.nfev == sim.stats["nfev"]
    (Simulation(N=2, t=0..0.1 s), 0, True)
    """

    __slots__ = ("t", "q", "qd", "f10", "saturated_time", "stats")

    nfev = property(lambda self: self.stats["nfev"], doc="Evaluations of the right-hand side.")
    njev = property(lambda self: self.stats["njev"], doc="Evaluations of the Jacobian.")
    nlu = property(lambda self: self.stats["nlu"], doc="LU decompositions.")
    status = property(lambda self: self.stats["status"], doc="solve_ivp's status (0 done, 1 event).")
    message = property(lambda self: self.stats["message"], doc="solve_ivp's message.")

    def __repr__(self):
        return f"Simulation(N={self.t.shape[0]}, t={self.t[0]:.4g}..{self.t[-1]:.4g} s)"


def _force_law(f10, t):
    """A callable (t, q, qd) -> 3 floats from an (N, 3) array sampled at t (cubic spline) or a callable."""
    if callable(f10):
        def law(tk, q, qd):
            f = np.asarray(f10(tk, q, qd))
            if f.dtype != np.float64:
                if f.dtype.kind not in "iuf":     # complex, strings, booleans, objects: refused
                    raise TypeError(f"the force law f10(t, q, qd) must return 3 real forces, got "
                                    f"{f.tolist()!r} (dtype {f.dtype}) at t = {tk:.6g} s")
                f = f.astype(np.float64)
            if f.shape != (3,):
                raise ValueError(f"the force law f10(t, q, qd) must return 3 forces, got shape "
                                 f"{f.shape} at t = {tk:.6g} s")
            out = f.tolist()
            if not math.isfinite(out[0] + out[1] + out[2]):
                raise ValueError(f"the force law f10(t, q, qd) returned {out} at t = {tk:.6g} s")
            return out
        return law
    from scipy.interpolate import CubicSpline
    arr = states("f10", f10, t.shape[0])
    if t.shape[0] < 2:
        raise ValueError("f10 sampled at t needs at least 2 samples")
    return _SplineLaw(CubicSpline(t, arr, axis=0))


class _SplineLaw:
    """A cubic spline of the forces evaluated at one time in floats (the spline's own
    coefficients, Horner's rule; extrapolated from the end pieces, as the spline does)."""

    def __init__(self, spline):
        self.x = spline.x.tolist()
        self.c = np.ascontiguousarray(np.transpose(spline.c, (1, 2, 0))).tolist()  # piece, leg, power
        self.last = len(self.x) - 2

    def __call__(self, tk, q=None, qd=None):
        i = min(max(bisect.bisect_right(self.x, tk) - 1, 0), self.last)
        h = tk - self.x[i]
        return [((c3 * h + c2) * h + c1) * h + c0 for c3, c2, c1, c0 in self.c[i]]


def _margins(robot, q):
    """Stroke margin (m, negative outside), type I and type II measures (signed) at one pose."""
    z = np.zeros((1, 3))
    kin = _kinematics(robot, q[None, :], z, z, False)[0]
    g = kin.geom
    lo, hi = robot.lam_min, robot.lam_max
    lam = np.concatenate([g.lam10[0], g.lam32[0]])
    return min((lam - lo).min(), (hi - lam).min()), float(g.D[0]), float(kin.type_ii[0])


def simulate(robot: Robot, f10, t, q0, qd0, *, method="RK45", rtol=1e-8, atol=1e-10,
             max_step=math.inf, rhs="fast", control_period=None, wrench=None):
    r"""Integrate the forward dynamics under given actuator forces.

    Parameters
    ----------
    robot : Robot
    f10 : array_like (N, 3) or callable
        Actuator forces of legs A, B, C (N): samples at the times ``t``
        (interpolated by a cubic spline), or a force law (a controller)
        ``f10(t, q, qd) -> (3,)`` with ``q``, ``qd`` of shape (3,). A law
        with an ``unchecked`` method (the controllers of
        :mod:`prp3lib.control`) is called through it: the events below watch
        the strokes and singularities that the checked call refuses.
    t : array_like (N,)
        Increasing output times (s); the integration runs from ``t[0]`` to ``t[-1]``.
    q0, qd0 : sequence of 3 floats
        Initial pose (xG, yG, phi) and its rates.
    method, rtol, atol, max_step
        Passed to ``scipy.integrate.solve_ivp``; ``rtol`` and ``atol`` finite
        and > 0, ``max_step`` > 0 (``inf`` allowed) and at most
        ``prp3lib.checks.MAX_SAMPLES`` steps over ``t`` (ValueError otherwise:
        a zero or NaN tolerance would never let the integrator end).
    rhs : {"fast", "vectorised"}
        How the right-hand side evaluates the model at each state: ``"fast"``
        (default) with the engine's single-state form
        (``prp3lib.engine.state``), ten to fifty times cheaper per call;
        ``"vectorised"`` with its block form on one sample (the cross-check).
        They agree to rounding.
    control_period : float, optional
        A sampled-data controller (s): the law is called once at each instant
        :math:`t_k = t_0 + kT` with the state it measures there, and its forces
        are held (zero-order hold) until :math:`t_{k+1}`; the integration restarts
        at every instant. ``None`` (the default): the law is evaluated at every
        stage of the integrator, a continuous controller. ``stats`` then also
        holds ``law_calls`` and ``control_period``. See :func:`sample_times`.
    wrench : callable, optional
        A wrench applied to the platform, ``wrench(t) -> (Fex, Fey, Me)``
        (N, N, N m; the force at G, base frame), evaluated at every stage
        of the integrator (it is physical, never held); checked at each call
        (:class:`prp3lib.checks.Wrench`).

    Returns
    -------
    Simulation
        Its ``f10`` holds, for samples ``f10``, the spline at the output
        times; for a force law, the forces the law returned at the
        integrator's steps (the last evaluation at each step's time, which
        for the explicit Runge-Kutta methods is at the step's state),
        interpolated at the output times by a cubic spline: the law is called only
        by the integrator, once per evaluation, so that a law that keeps a
        state (an integral term, a log) sees each evaluation once.

    Raises
    ------
    WorkspaceError, SingularityError
        When the platform reaches a stroke end or comes within the tolerance of a
        type I or type II singularity (a terminal ``solve_ivp`` event); the
        error's ``time`` is the event's and its ``result`` the
        :class:`Simulation` up to the last output time before it.
    PRP3Error
        When the integrator fails.

    Notes
    -----
    The robot's force limit clips the forces of ``f10`` (the law's, or the
    samples') before they act (:meth:`Robot.saturate <prp3lib.robot.Robot.saturate>`);
    its friction and payload are in the model (the module's note).

    Beyond the paper: :func:`forward_dynamics` integrated with ``solve_ivp``;
    the default right-hand side evaluates eq. (10), (14), (17) and (23) at one
    state with Python floats, from the same stages as the vectorised route. The
    default tolerance is tight; ``method="DOP853", rtol=1e-6, atol=1e-9`` still follows the paper's motions under computed-force control
    to 1e-8 m, more than a hundred times faster than real time
    (``benchmarks/bench_dynamics.py``).

    Examples
    --------
    The static forces held: the platform stays at rest (it is an equilibrium,
    though an unstable one).

    >>> f = bias_forces(Robot(), [0, 0, 0], [0, 0, 0])
    >>> sim = simulate(Robot(), lambda t, q, qd: f, [0.0, 0.5], [0, 0, 0], [0, 0, 0])
    >>> bool(abs(sim.q).max() < 1e-9), sim.q.shape
    (True, (2, 3))
    """
    from scipy.integrate import solve_ivp
    wrench = wrench_arg(wrench, "simulate")
    if control_period is not None:
        return _simulate_sampled(robot, f10, t, q0, qd0, control_period,
                                 dict(method=method, rtol=rtol, atol=atol, max_step=max_step, rhs=rhs,
                                      wrench=wrench))
    robot_arg(robot)
    if rhs not in ("fast", "vectorised"):
        raise ValueError(f"rhs must be 'fast' or 'vectorised', got {rhs!r}")
    # tolerances positive and finite: atol = 0 or NaN would make solve_ivp's error norm NaN
    # and its step search never end
    rtol, atol = positive(rtol, "rtol", "simulate"), positive(atol, "atol", "simulate")
    max_step = positive(max_step, "max_step", "simulate", allow_inf=True)
    t = as_time(t)
    if t.shape[0] < 2 or not (np.diff(t) > 0).all():
        raise ValueError("simulate: t must hold at least 2 increasing times")
    if (t[-1] - t[0]) / max_step > MAX_SAMPLES:
        raise ValueError(f"simulate: max_step = {max_step!r} s asks for more than {MAX_SAMPLES} "
                         f"steps over t = {t[0]:.6g}..{t[-1]:.6g} s")
    # a controller that checks its poses itself has an unchecked form: the events below
    # watch the same limits, and the integrator's trial stages may step just past them
    f10 = getattr(f10, "unchecked", f10)
    y0 = np.concatenate([states("q0", q0)[0], states("qd0", qd0)[0]])
    sampled = not callable(f10)
    law = _force_law(f10, t)
    z = np.zeros((1, 3))
    _kinematics(robot, y0[None, :3], y0[None, 3:], z, True)
    log_t, log_f, log_c = [], [], []
    limit = robot.force_limit if robot.has_limit else None
    if limit is not None:
        law = _saturated(law, limit, log_c)
    wrench_at = wrench if wrench is not None else (lambda tk: None)

    if rhs == "fast":
        one = engine.one_state(robot)

        def deriv(tk, y):
            q, qd = y[:3], y[3:]
            f = law(tk, q, qd)
            log_t.append(tk)
            log_f.append(f)
            qdl = qd.tolist()
            return np.array([*qdl, *one.accelerations(q.tolist(), qdl, f, wrench_at(tk))])

        def measures(q):
            return one.margins(q.tolist())
    else:
        def deriv(tk, y):
            q, qd = y[:3], y[3:]
            f = law(tk, q, qd)
            log_t.append(tk)
            log_f.append(f)
            we = wrench_at(tk)
            M, b = _model(robot, q[None], qd[None], False,
                          None if we is None else np.array(we)[:, None])
            return np.concatenate([qd, np.linalg.solve(M[0], f - b[0])])

        def measures(q):
            return _margins(robot, q)

    last = {}

    def margins(y):
        """The three event measures at y, computed once for the three events of a step."""
        key = y[:3].tobytes()
        if key not in last:
            last.clear()
            last[key] = measures(y[:3])
        return last[key]

    # the singularity measures with the sign they start with, less the tolerance: a step
    # that jumps over the singularity still changes the event's sign
    _, s1, s2 = measures(y0[:3])
    sign = (1.0, math.copysign(1.0, s1), math.copysign(1.0, s2))
    tol = (0.0, TOL_TYPE_I, TOL_TYPE_II)
    events = [lambda tk, y, k=k: sign[k] * margins(y)[k] - tol[k] for k in range(3)]
    for ev in events:
        ev.terminal = True
        ev.direction = -1
    sol = solve_ivp(deriv, (t[0], t[-1]), y0, method=method, t_eval=t, events=events,
                    rtol=rtol, atol=atol, max_step=max_step, dense_output=not sampled)
    res = Simulation()
    res.t, res.q, res.qd = sol.t, sol.y[:3].T.copy(), sol.y[3:].T.copy()
    if sampled:
        res.f10 = np.array([law(tk) for tk in res.t]) if res.t.size else np.zeros((0, 3))
    else:
        res.f10 = _logged_forces(log_t, log_f, sol, res.t)
    res.saturated_time = (np.zeros(3) if limit is None
                          else _saturated_time(log_t, log_c, sol, limit))
    res.stats = dict(nfev=sol.nfev, njev=sol.njev, nlu=sol.nlu, status=sol.status,
                     message=sol.message, method=method)
    if sol.status == -1:
        raise PRP3Error(f"simulate: the integrator failed: {sol.message}")
    if sol.status == 1:
        k = next(k for k in range(3) if sol.t_events[k].size)
        te, ye = float(sol.t_events[k][0]), sol.y_events[k][0]
        err = _event_error(robot, k, te, ye)
        err.result = res
        raise err
    return res


def _saturated(law, limit, log_c):
    """The law with its forces clipped at the limits (the commanded forces logged in ``log_c``)."""
    lo = [-x for x in limit]

    def clipped(tk, q=None, qd=None):
        f = law(tk, q, qd)
        log_c.append(f)
        return [min(max(x, a), b) for x, a, b in zip(f, lo, limit)]
    return clipped


def _saturated_time(log_t, log_c, sol, limit):
    """The time (s) each actuator's commanded force is beyond its limit, on the integrator's steps; (3,).

    The indicator at each step's time (its last evaluation) integrated by the trapezoidal rule.
    """
    if not log_t:
        return np.zeros(3)
    at = dict(zip(log_t, log_c))
    steps = [tk for tk in (sol.sol.ts.tolist() if sol.sol is not None else sorted(at)) if tk in at]
    if len(steps) < 2:
        return np.zeros(3)
    ts = np.array(steps)
    over = (np.abs(np.array([at[tk] for tk in steps])) > np.asarray(limit)).astype(float)
    return (0.5 * (over[1:] + over[:-1]) * np.diff(ts)[:, None]).sum(axis=0)


def _logged_forces(log_t, log_f, sol, t):
    """The law's forces at the integrator's steps, interpolated at the times ``t`` (a cubic spline); (len(t), 3).

    At each step's time the last evaluation is taken (an explicit Runge-Kutta
    method evaluates its step's state last there).
    """
    if not t.size:
        return np.zeros((0, 3))
    at = dict(zip(log_t, log_f))              # the last evaluation at each time
    steps = [tk for tk in (sol.sol.ts.tolist() if sol.sol is not None else []) if tk in at]
    if not steps:
        steps = sorted(at)
    ts = np.array(steps)
    fs = np.array([at[tk] for tk in steps])
    if ts.shape[0] < 4:
        return np.stack([np.interp(t, ts, fs[:, j]) for j in range(3)], axis=1)
    from scipy.interpolate import CubicSpline
    return CubicSpline(ts, fs, axis=0)(np.clip(t, ts[0], ts[-1]))


# ---------------------------------------------------------------- sampled-data control
def sample_times(t0, t1, period):
    r"""The control instants :math:`t_k = t_0 + kT` of a sampled controller on :math:`[t_0, t_1)`.

    Parameters
    ----------
    t0, t1 : float
        Start and end of the simulation (s), ``t1 > t0``.
    period : float
        Sampling period :math:`T` (s), finite and > 0.

    Returns
    -------
    ndarray (K,)
        :math:`K = \lceil (t_1 - t_0)/T \rceil` instants (an instant within
        :math:`10^{-9} T` of :math:`t_1` is not one: its force would act on no time).

    Notes
    -----
    Beyond the paper: a zero-order hold of the law's output between two instants.

    Examples
    --------
    >>> sample_times(0.0, 0.01, 0.002).round(12).tolist()
    [0.0, 0.002, 0.004, 0.006, 0.008]
    >>> sample_times(0.0, 0.005, 0.002).tolist()     # the last interval is shorter
    [0.0, 0.002, 0.004]
    """
    T = positive(period, "control_period", "simulate")
    n = max(1, math.ceil((t1 - t0) / T - 1e-9))
    if n > MAX_SAMPLES:
        raise ValueError(f"simulate: control_period = {T:g} s gives {n} control instants over "
                         f"[{t0:g}, {t1:g}] s (more than {MAX_SAMPLES}); choose a longer period")
    return t0 + T * np.arange(n)


def _simulate_sampled(robot, f10, t, q0, qd0, period, options):
    """:func:`simulate` under a zero-order hold: one continuous integration per sample interval."""
    robot_arg(robot)
    t = as_time(t)
    if t.shape[0] < 2 or not (np.diff(t) > 0).all():
        raise ValueError("t must hold at least 2 increasing times")
    law = _force_law(f10, t)
    tk = sample_times(float(t[0]), float(t[-1]), period)
    ends = np.append(tk[1:], t[-1])
    q = states("q0", q0)[0]
    qd = states("qd0", qd0)[0]
    out_q, out_qd, out_f = [], [], []
    nfev = 0
    saturated = np.zeros(3)
    lim = np.asarray(robot.force_limit)
    j = 0                                           # next output time to record
    for k in range(tk.shape[0]):
        a, b = float(tk[k]), float(ends[k])
        u = np.array(law(a, q, qd))                 # the one call of instant k
        saturated += (b - a) * (np.abs(u) > lim)
        u = robot.saturate(u)                       # the force the actuators deliver
        last = k == tk.shape[0] - 1
        stop = np.searchsorted(t, b, side="right" if last else "left")
        outs = t[j:stop]
        ts = np.unique(np.concatenate([[a], outs, [b]]))
        try:
            part = simulate(robot, lambda s, x, xd: u, ts, q, qd, **options)
        except PRP3Error as err:
            part = getattr(err, "result", None)
            if part is not None:
                keep = np.isin(part.t, outs)
                out_q += list(part.q[keep])
                out_qd += list(part.qd[keep])
                out_f += [u] * int(keep.sum())
            err.result = _sampled_result(t[:len(out_q)], out_q, out_qd, out_f, nfev, k + 1, period,
                                         saturated=saturated)
            raise
        nfev += part.stats["nfev"]
        keep = np.isin(ts, outs)
        out_q += list(part.q[keep])
        out_qd += list(part.qd[keep])
        out_f += [u] * int(keep.sum())
        j = stop
        q, qd = part.q[-1].copy(), part.qd[-1].copy()
    return _sampled_result(t, out_q, out_qd, out_f, nfev, tk.shape[0], period, options["method"],
                           saturated)


def _sampled_result(t, q, qd, f, nfev, calls, period, method=None, saturated=None):
    res = Simulation()
    res.t = np.asarray(t, dtype=float).copy()
    res.q, res.qd, res.f10 = (np.array(v, dtype=float).reshape(-1, 3) for v in (q, qd, f))
    res.saturated_time = np.zeros(3) if saturated is None else saturated
    res.stats = dict(nfev=nfev, njev=0, nlu=0, status=0, message="sampled-data control",
                     method=method, law_calls=calls, control_period=float(period))
    return res


def _event_error(robot, k, te, ye):
    """The PRP3Error for the event ``k`` (0 strokes, 1 type I, 2 type II) at time te, state ye."""
    pose = ", ".join(f"{n} = {v:.4g}" for n, v in zip(_COORDS, ye[:3]))
    if k == 0:
        z = np.zeros((1, 3))
        kin = _kinematics(robot, ye[None, :3], z, z, False)[0]
        lam = np.stack([kin.geom.lam10[0], kin.geom.lam32[0]])
        lo, hi = robot.lam_min, robot.lam_max
        dist = np.minimum(lam - lo, hi - lam)
        r, j = np.unravel_index(np.argmin(dist), dist.shape)
        name, what = (("lam10", "slider reaches the end of its base edge"),
                      ("lam32", "collar reaches the end of its platform edge"))[r]
        return WorkspaceError(
            f"simulate: leg {LEGS[j]}: {what} at t = {te:.6g} s: {name} = {lam[r, j]:.4g} m, "
            f"stroke [{lo:.4g}, {hi:.4g}] m (pose {pose})",
            leg=LEGS[j], time=te, value=float(lam[r, j]), limit=(lo, hi))
    kind = "type I" if k == 1 else "type II"
    tol = TOL_TYPE_I if k == 1 else TOL_TYPE_II
    value = (math.sin(ye[2] - math.pi / 3.0) if k == 1
             else float(type_ii_measure(robot, ye[:3, None])[0]))
    return SingularityError(
        f"simulate: {kind} singularity reached at t = {te:.6g} s: measure {value:.3g}, "
        f"|.| < {tol:g} (pose {pose})", kind=kind, time=te, value=value, limit=tol)
