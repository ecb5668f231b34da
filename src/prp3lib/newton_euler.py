r"""Newton-Euler inverse dynamics: an independent check of the virtual-work model.

The library's inverse dynamics (:mod:`prp3lib.virtual_work`) follows the
paper: recursive matrix relations and the principle of virtual work, eq.
(19)-(25). Those relations are compact but easy to get subtly wrong (a
transposed rotation, a sign of a virtual velocity, the reference point of an
inertia). This module solves the *same* mechanical problem by a different
route, so that agreement of the two to round-off is strong evidence that both
are right:

* the leg coordinates :math:`\lambda_{10}, \lambda_{32}`, their rates and
  accelerations are computed here from the pose alone, by solving and
  differentiating the 2x2 loop closure of each leg by hand (no use of
  :mod:`prp3lib.velocities` or :mod:`prp3lib.accelerations`);
* the force and moment balance of all seven bodies (21 scalar equations) is
  written with *all* 21 joint reactions as unknowns and the linear system is
  solved at every time sample.

Nothing from :mod:`prp3lib.virtual_work` is imported. The motion is refused
where the main route refuses it, by the same checks and tolerances
(:func:`prp3lib.kinematics.motion_error`) applied to this module's own
measures: :math:`\sin(\phi - \pi/3)`, the determinant of the platform's
3x3 force system and the joint displacements computed here. The samples are
processed in blocks of ``BLOCK`` samples, so that memory grows with N only by the
results (about 0.6 kB a sample).

Model
-----
Leg *i* (columns A, B, C) has the rail direction
:math:`e_i = (\cos\alpha_i, \sin\alpha_i)` and its normal
:math:`y_{1,i} = (-\sin\alpha_i, \cos\alpha_i)` (:math:`e_i` turned by +90
degrees; the paper's :math:`z_1` and :math:`y_1`). The platform edge *i* has
the direction :math:`d_i = (\cos(\alpha_i+\phi-\pi/3), \sin(\alpha_i+\phi-\pi/3))`
and the normal :math:`n_i = k \times d_i`.

Joint reactions of leg *i* (seven unknowns), all *on* the second-named body:

========  ==============================================================
``f10``   actuator force of the base on the slider, along :math:`e_i`
``n10``   rail normal force of the base on the slider, along
          :math:`y_{1,i}`, referred to :math:`A_1`
``m10``   rail moment :math:`\mu_{10}` of the base on the slider about :math:`A_1`
``f21y``  revolute force of the slider on the collar at :math:`A_2`,
          component along :math:`y_{1,i}`
``f21z``  same force, component along :math:`z_{1,i} = e_i`
``f32``   prismatic normal force of the collar on the platform, along
          :math:`n_i`, referred to :math:`A_2`
``m32``   prismatic moment :math:`\mu_{32}` of the collar on the platform about
          :math:`A_2`
========  ==============================================================

Balance equations (per leg, then the platform; :math:`\hat y_0` is up):

.. math::

    \text{slider:}\quad & f_{10} e + n_{10} y_1 - (f_{21y} y_1 + f_{21z} e)
        - m_1 g \hat y_0 = m_1 \gamma_{10} e, \qquad \mu_{10} = 0 \\
    \text{collar:}\quad & f_{21y} y_1 + f_{21z} e - f_{32} n - m_2 g \hat y_0
        = m_2 \gamma_{10} e, \qquad -\mu_{32} = J_2 \ddot\phi \\
    \text{platform:}\quad & \textstyle\sum_i f_{32,i} n_i - m_3 g \hat y_0
        = m_3 \ddot r_G, \qquad
        \sum_i \big[(A_{2,i} - G)\times f_{32,i} n_i + \mu_{32,i}\big]
        = J_3 \ddot\phi

(the collar's moments are taken about :math:`A_2`, its mass centre; the
revolute joint carries no moment).

Past the paper, a real robot's forces enter this route on its own terms:
rail friction is a force :math:`-F_i e_i` of the rail on slider *i*,
:math:`F_i = F_{c,i}\tanh(v_{10,i}/v_\epsilon) + c_{v,i} v_{10,i}` (added to
the slider's balance); a payload of mass :math:`m_p` and inertia
:math:`J_p` at :math:`P = G + R(\phi)\rho^0` is welded to the platform (the
platform's balance is that of the two bodies: the force
:math:`m_3\ddot r_G + m_p\ddot r_P` and the moment about G
:math:`(J_3 + J_p)\ddot\phi + (P - G)\times m_p(\ddot r_P + g\hat y_0)`);
an applied wrench :math:`(F_e, M_e)` at G adds to the platform's
external forces.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import types

from .checks import checked as _checked, flag, finite_array, sorted_times, wrench_arg
from .checks import TOL_TYPE_I, type_i_error as _type_i_error
from .kinematics import Kinematics, check_finite as _check_finite, check_reused, motion_error
from .robot import LEGS, Robot
from .trajectory import evaluate_motion

__all__ = ["newton_euler", "leg_kinematics", "NewtonEulerResult", "LegKinematics"]

#: Order of the seven unknowns of a leg in the 21-vector of reactions.
UNKNOWNS = ("f10", "n10", "m10", "f21y", "f21z", "f32", "m32")

#: Samples per block of the 21 x 21 solves (their matrices take 3.5 kB a sample).
BLOCK = 4096

#: How far a given ``kin`` may be from this module's own leg kinematics, relative to the
#: largest magnitude of the quantity compared (the two routes agree to about 1e-14).
KIN_RTOL = 1e-9


def _cross(a, b):
    """z-component of the cross product of planar vectors (..., 2)."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _perp(a):
    """k x a for planar vectors (..., 2)."""
    return np.stack([-a[..., 1], a[..., 0]], axis=-1)


@dataclass(frozen=True)
class LegKinematics:
    """Joint coordinates of the three legs, each (N, 3) (columns A, B, C).

    Attributes
    ----------
    lam10, v10, gamma10 : ndarray
        Slider displacement from its place at the central configuration, the point
        a third of the rail from its base vertex (m), its rate (m/s) and
        acceleration (m/s^2).
    lam32, v32, gamma32 : ndarray
        Position of A3 along the platform edge measured from A2 (m), its rate
        and acceleration.
    A1 : ndarray, shape (N, 3, 2)
        Position of A1 = A2 in the base frame (m).
    d : ndarray, shape (N, 3, 2)
        Unit directions of the platform edges.
    """

    lam10: np.ndarray
    v10: np.ndarray
    gamma10: np.ndarray
    lam32: np.ndarray
    v32: np.ndarray
    gamma32: np.ndarray
    A1: np.ndarray
    d: np.ndarray


@_checked
def leg_kinematics(robot, q, qd, qdd, t=None, *, check=True):
    r"""Leg coordinates, rates and accelerations from the platform motion.

    Solves, for each leg and sample, the loop closure
    :math:`s e_i + \lambda_{32} d_i = A_{3,i} - A_{0,i}` with
    :math:`s = l_0/\sqrt3 + \lambda_{10}`, and its first and second time
    derivatives (see Notes).

    Parameters
    ----------
    robot : Robot
    q, qd, qdd : ndarray, shape (3, N)
        Platform pose (xG, yG, phi) and its derivatives.
    t : ndarray, optional
        Times, used only in error messages.
    check : bool
        Refuse a type I pose (default); :func:`newton_euler` checks the whole
        motion afterwards instead, to report its earliest failure.

    Returns
    -------
    LegKinematics

    Raises
    ------
    SingularityError
        At a type I singularity (a rail parallel to its platform edge,
        :math:`|\sin(\phi - \pi/3)|` below ``prp3lib.checks.TOL_TYPE_I``).

    Notes
    -----
    With :math:`r = A_1 - G`, the platform point at :math:`A_1` has the
    velocity :math:`v_G + \omega k\times r`, hence

    .. math::

        v_{10} e + v_{32} d = v_G + \omega\,k\times r, \qquad
        \gamma_{10} e + \gamma_{32} d = a_G + \varepsilon\,k\times r
            - \omega^2 r - 2 v_{32}\,\omega\,k\times d .

    Each 2x2 system :math:`[e\ d]\,x = b` is solved by Cramer's rule,
    :math:`x_1 = (b\times d)/(e\times d)`, :math:`x_2 = (e\times b)/(e\times d)`,
    with :math:`e\times d = \sin(\phi - \pi/3)` for every leg.

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib.robot import Robot
    >>> z = np.zeros((3, 1))
    >>> kin = leg_kinematics(Robot(), z, z, z)
    >>> bool(np.abs(kin.lam10).max() < 1e-15), bool(np.abs(kin.lam32).max() < 1e-15)
    (True, True)
    """
    check = flag(check, "check", "leg_kinematics")
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    qdd = np.asarray(qdd, dtype=float)
    for name, v in (("q", q), ("qd", qd), ("qdd", qdd)):
        if v.ndim != 2 or v.shape[0] != 3 or v.shape != q.shape:
            raise ValueError(f"leg_kinematics: {name} must have shape (3, N) like q, got {v.shape}")
    n = q.shape[1]
    phi, om, eps = q[2][:, None], qd[2][:, None], qdd[2][:, None]          # (N, 1)
    G = q[:2].T[:, None, :]                                                 # (N, 1, 2)
    vG = qd[:2].T[:, None, :]
    aG = qdd[:2].T[:, None, :]
    alpha = robot.alpha[None, :]                                            # (1, 3)
    e = np.broadcast_to(np.stack([np.cos(alpha), np.sin(alpha)], axis=-1), (n, 3, 2))
    ang_d = alpha + phi - math.pi / 3.0                                     # (N, 3)
    d = np.stack([np.cos(ang_d), np.sin(ang_d)], axis=-1)                   # (N, 3, 2)
    c, s_ = np.cos(phi)[..., None], np.sin(phi)[..., None]                  # (N, 1, 1)
    rG3 = robot.rG3[None, :, :]                                             # (1, 3, 2)
    rot_rG3 = np.concatenate([c * rG3[..., :1] - s_ * rG3[..., 1:],
                              s_ * rG3[..., :1] + c * rG3[..., 1:]], axis=-1)
    A3 = G + rot_rG3
    A0 = robot.r00[None, :, :]

    det = _cross(e, d)                                                      # (N, 3)
    err = _type_i_error(t, det[:, 0], TOL_TYPE_I) if check else None   # the main route's test
    if err is not None:
        raise err

    def solve2(b):
        return _cross(b, d) / det, _cross(e, b) / det

    s, lam32 = solve2(A3 - A0)
    lam10 = s - robot.l0 / math.sqrt(3.0)
    A1 = A0 + s[..., None] * e
    r = A1 - G
    v10, v32 = solve2(vG + om[..., None] * _perp(r))
    b2 = (aG + eps[..., None] * _perp(r) - (om * om)[..., None] * r
          - 2.0 * (v32 * om)[..., None] * _perp(d))
    gamma10, gamma32 = solve2(b2)
    return LegKinematics(lam10=lam10, v10=v10, gamma10=gamma10, lam32=lam32, v32=v32,
                         gamma32=gamma32, A1=A1, d=d)


@dataclass(frozen=True)
class NewtonEulerResult:
    """Joint reactions from the Newton-Euler solution; every array is (N, 3).

    Attributes
    ----------
    t : ndarray, shape (N,)
    f10 : ndarray
        Actuator force on the slider along :math:`e_i` (N).
    p10 : ndarray
        Actuator power ``f10 * v10`` (W).
    f21y, f21z : ndarray
        Force of the slider on the collar at A2 along :math:`y_1` and
        :math:`z_1 = e_i` (N).
    n10, m10 : ndarray
        Rail normal force (along :math:`y_1`, N) and rail moment about A1
        (N m) of the base on the slider.
    f32, m32 : ndarray
        Normal force (along :math:`k\\times d_i`, N) and moment about A2 (N m)
        of the collar on the platform in the prismatic joint.
    kin : LegKinematics
        The leg kinematics used.
    residual : ndarray, shape (N,)
        Largest absolute residual of the 21 balance equations per sample.
    """

    t: np.ndarray
    f10: np.ndarray
    p10: np.ndarray
    f21y: np.ndarray
    f21z: np.ndarray
    n10: np.ndarray
    m10: np.ndarray
    f32: np.ndarray
    m32: np.ndarray
    kin: LegKinematics
    residual: np.ndarray


def newton_euler(robot, traj, t, kin=None, wrench=None):
    r"""Inverse dynamics of the 3-PRP robot by the Newton-Euler equations.

    Parameters
    ----------
    robot : Robot
        Geometry, masses, inertias and gravity.
    traj : trajectory
        Any object of the trajectory protocol (:mod:`prp3lib.trajectory`).
    t : array_like, shape (N,)
        Times (s).
    kin : object, optional
        Leg kinematics with attributes ``v10``, ``gamma10`` of shape
        (N, 3) (real, finite) to use instead of this module's own
        (:func:`leg_kinematics`): they must be those of this motion, equal to
        this module's own to ``KIN_RTOL`` relative (``lam10`` too, if ``kin``
        has it); a :class:`~prp3lib.kinematics.Kinematics` is also checked
        against the robot, times and motion as
        :func:`~prp3lib.virtual_work.inverse_dynamics` checks it. The geometry
        (A1, the edge directions) is always computed here.
    wrench : callable, optional
        A wrench applied to the platform, ``wrench(t) -> (Fex, Fey, Me)``
        (N, N, N m; the force at G), as
        :func:`~prp3lib.virtual_work.inverse_dynamics` takes it.

    Returns
    -------
    NewtonEulerResult
        ``f10, p10, f21y, f21z, n10, m10, f32, m32``, each (N, 3), columns
        legs A, B, C.

    Raises
    ------
    SingularityError, WorkspaceError
        Where :func:`prp3lib.virtual_work.inverse_dynamics` raises them: the
        same checks and tolerances (:func:`prp3lib.kinematics.motion_error`)
        on this route's own measures, the earliest failing sample reported.
    ValueError
        For times out of order, a result that is not finite, or a ``kin`` of other
        times, robot or motion.
    TypeError
        For a robot that is not a Robot, a trajectory without ``evaluate``,
        times that are not real numbers (``None`` included), or a ``kin``
        without ``v10`` and ``gamma10``.

    Notes
    -----
    Unknowns, per leg, in the order of ``UNKNOWNS``:
    :math:`(f_{10}, n_{10}, \mu_{10}, f_{21y}, f_{21z}, f_{32}, \mu_{32})`;
    equations: force x, force y and moment of the slider (about :math:`A_1`),
    of the collar (about :math:`A_2`) for each leg, then of the platform
    (about G): 21 equations in 21 unknowns, solved for all samples at once
    with a batched ``numpy.linalg.solve``. The bodies' accelerations:
    slider and collar :math:`\gamma_{10} e_i` (both translate with
    :math:`A_1`; the collar also turns with :math:`\ddot\phi`), platform
    :math:`a_G` and :math:`\ddot\phi`. The joints are frictionless. The
    solves run in blocks of ``BLOCK`` samples.

    Examples
    --------
    At rest in the central configuration the platform's weight is carried by
    the three collars with the normal forces :math:`2m_3g/3` (leg A, whose
    edge is horizontal) and :math:`-m_3g/3` (legs B, C), so, by hand,
    :math:`f_{10}^A = \tfrac{\sqrt3}{2} g (m_1 + m_2 + 2m_3/3)`,
    :math:`f_{10}^B = -\tfrac{\sqrt3}{6} m_3 g` and
    :math:`f_{10}^C = -\tfrac{\sqrt3}{2} g (m_1 + m_2 + m_3/3)`:

    >>> import numpy as np
    >>> from prp3lib.robot import Robot
    >>> from prp3lib.trajectory import PoseTrajectory
    >>> res = newton_euler(Robot(), PoseTrajectory([0.0, 0.0, 0.0]), [0.0])
    >>> res.f10.round(4).tolist()
    [[31.8589, -8.4957, -23.3632]]
    >>> g, s3 = 9.81, 3 ** 0.5
    >>> [round(s3 / 2 * g * 3.75, 4), round(-s3 / 6 * 3 * g, 4), round(-s3 / 2 * g * 2.75, 4)]
    [31.8589, -8.4957, -23.3632]
    >>> float(np.abs(res.p10).max())   # at rest no power
    0.0
    """
    if not isinstance(robot, Robot):
        raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")
    wrench = wrench_arg(wrench, "newton_euler")
    t, q, qd, qdd = evaluate_motion(traj, sorted_times(t, "newton_euler"))
    n = t.shape[0]
    if isinstance(kin, Kinematics):
        check_reused(robot, traj, t, kin)
    elif kin is not None and not all(hasattr(kin, k) for k in ("v10", "gamma10")):
        raise TypeError("kin must be a Kinematics, a LegKinematics or an object with arrays "
                        f"v10 and gamma10 of shape (N, 3), got {type(kin).__name__}")
    own = _blockwise_leg_kinematics(robot, q, qd, qdd, t)
    if kin is None:
        kin = own
        gamma10 = own.gamma10
        v10 = own.v10
    else:
        names = ("lam10", "v10", "gamma10") if hasattr(kin, "lam10") else ("v10", "gamma10")
        given = {k: finite_array(getattr(kin, k), f"kin.{k}", "newton_euler", shape=(n, 3))
                 for k in names}
        _check_same_motion(given, own, t)
        gamma10, v10 = given["gamma10"], given["v10"]

    # the main route's checks on this route's own measures: the first failing sample
    G = q[:2].T                                                             # (N, 2)
    mu = np.empty(n)
    for b in _blocks(n):                               # (a rate beyond float64: checked below)
        nd = _perp(own.d[b])
        P = np.stack([nd[..., 0], nd[..., 1], _cross(own.A1[b] - G[b, None, :], nd)], axis=1)
        with np.errstate(invalid="ignore"):             # a singular pose: checked just below
            mu[b] = np.linalg.det(P) / (0.75 * robot.l0)    # det K / det K at the centre
    D = _cross(np.stack([np.cos(robot.alpha), np.sin(robot.alpha)], axis=-1)[0], own.d[:, 0])
    geom = types.SimpleNamespace(D=D, lam10=own.lam10, lam32=own.lam32)
    err = motion_error(robot, t, q, qd, qdd, geom, mu, traj)
    if err is not None:
        raise err

    out = {name: np.empty((n, 3)) for name in UNKNOWNS}
    residual = np.empty(n)
    template = _template(robot)
    we = np.zeros((3, n)) if wrench is None else wrench.rows(t)
    for b in _blocks(n):
        with np.errstate(over="ignore", invalid="ignore"):          # finiteness checked below
            x, residual[b] = _solve_block(robot, template, q[:, b], qdd[:, b], own.d[b],
                                          own.A1[b], gamma10[b], qd[2, b], v10[b], we[:, b])
        X = x.reshape(-1, 3, 7)
        for k, name in enumerate(UNKNOWNS):
            out[name][b] = X[:, :, k]
    res = NewtonEulerResult(t=t, p10=out["f10"] * v10, kin=kin, residual=residual, **out)
    _check_result_finite(res, q, qd, qdd, robot)
    return res


def _check_same_motion(given, own, t):
    """Refuse leg kinematics that are not this motion's (ValueError naming the leg, time and values)."""
    for name, v in given.items():
        mine = getattr(own, name)
        scale = float(np.abs(mine).max()) if mine.size else 0.0
        diff = np.abs(v - mine)
        if diff.size and not diff.max() <= KIN_RTOL * scale:
            k, j = np.unravel_index(int(np.argmax(diff > KIN_RTOL * scale)), diff.shape)
            raise ValueError(
                f"newton_euler: kin.{name} of leg {LEGS[j]} at t = {t[k]:.6g} s (sample {k}) is "
                f"{v[k, j]:.9g}, this motion gives {mine[k, j]:.9g} (largest |{name}| "
                f"{scale:.3g}, tolerance {KIN_RTOL:g} relative): kin belongs to another motion")


def _blocks(n):
    return [slice(k0, min(n, k0 + BLOCK)) for k0 in range(0, n, BLOCK)]


def _blockwise_leg_kinematics(robot, q, qd, qdd, t):
    """:func:`leg_kinematics` block by block into whole-motion arrays (bounded temporaries)."""
    n = q.shape[1]
    if n <= BLOCK:
        with np.errstate(all="ignore"):                             # checked afterwards
            return leg_kinematics(robot, q, qd, qdd, t, check=False)
    names = ("lam10", "v10", "gamma10", "lam32", "v32", "gamma32")
    arrs = {k: np.empty((n, 3)) for k in names}
    arrs["A1"], arrs["d"] = np.empty((n, 3, 2)), np.empty((n, 3, 2))
    for b in _blocks(n):
        with np.errstate(all="ignore"):                             # checked afterwards
            part = leg_kinematics(robot, q[:, b], qd[:, b], qdd[:, b], t[b], check=False)
        for k, v in arrs.items():
            v[b] = getattr(part, k)
    return LegKinematics(**arrs)


def _template(robot):
    """The constant entries of the 21 x 21 balance matrix (rails, unit moments)."""
    alpha = robot.alpha
    e = np.stack([np.cos(alpha), np.sin(alpha)], axis=-1)                   # (3, 2)
    y1 = _perp(e)
    A = np.zeros((21, 21))
    for i in range(3):
        c, rs = 7 * i, 6 * i          # first unknown of the leg; slider rows, collar rows rs+3..
        rc = rs + 3
        for j in range(2):
            A[rs + j, c + 0] = e[i, j]
            A[rs + j, c + 1] = y1[i, j]
            A[rs + j, c + 3] = -y1[i, j]
            A[rs + j, c + 4] = -e[i, j]
            A[rc + j, c + 3] = y1[i, j]
            A[rc + j, c + 4] = e[i, j]
        A[rs + 2, c + 2] = 1.0             # slider moment about A1: m10 = 0
        A[rc + 2, c + 6] = -1.0            # collar moment about A2: -m32 = J2 eps
        A[20, c + 6] = 1.0
    return A, e


def _solve_block(robot, template, q, qdd, d, A1, gamma10, w=None, v10=None, wrench=None):
    """The 21 balance equations of one block of samples, solved; returns (x (n, 21), residual (n,)).

    ``w`` (n,), ``v10`` (n, 3) and ``wrench`` (3, n): the platform's rate, the sliders' rates
    and the applied wrench, for the payload, the rail friction and the wrench (past the paper).
    """
    A0, e = template
    n = q.shape[1]
    m1, m2, m3, J2, J3, g = robot.m1, robot.m2, robot.m3, robot.J2, robot.J3, robot.g
    nd = _perp(d)                                                           # (n, 3, 2)
    rA = A1 - q[:2].T[:, None, :]                                           # (n, 3, 2)
    eps = qdd[2]
    A = np.repeat(A0[None], n, axis=0)
    b = np.zeros((n, 21))
    for i in range(3):
        c, rs = 7 * i, 6 * i
        rc = rs + 3
        # slider: f10 e + n10 y1 - (f21y y1 + f21z e) - m1 g y0 = m1 gamma10 e
        # collar: f21y y1 + f21z e - f32 n - m2 g y0 = m2 gamma10 e
        # rail friction: the rail pushes the slider with -F e, F against the slider's rate
        F = (robot.coulomb[i] * np.tanh(v10[:, i] / robot.friction_speed)
             + robot.viscous[i] * v10[:, i]) if v10 is not None else 0.0
        for j in range(2):
            b[:, rs + j] = m1 * gamma10[:, i] * e[i, j] + F * e[i, j]
            A[:, rc + j, c + 5] = -nd[:, i, j]
            b[:, rc + j] = m2 * gamma10[:, i] * e[i, j]
        b[:, rs + 1] += m1 * g
        b[:, rc + 1] += m2 * g
        b[:, rc + 2] = J2 * eps
        # platform: sum f32 n - m3 g y0 = m3 aG ; sum (rA x f32 n + m32) = J3 eps
        A[:, 18, c + 5] = nd[:, i, 0]
        A[:, 19, c + 5] = nd[:, i, 1]
        A[:, 20, c + 5] = _cross(rA[:, i], nd[:, i])
    b[:, 18] = m3 * qdd[0]
    b[:, 19] = m3 * qdd[1] + m3 * g
    b[:, 20] = J3 * eps
    if robot.payload_mass > 0.0:
        # the payload welded to the platform at P = G + rho: its momentum and its moment about G
        mp, ox, oy = robot.payload_mass, *robot.payload_offset
        cphi, sphi = np.cos(q[2]), np.sin(q[2])
        rho = np.stack([cphi * ox - sphi * oy, sphi * ox + cphi * oy])            # (2, n)
        aP = qdd[:2] + eps * np.stack([-rho[1], rho[0]]) - w ** 2 * rho
        Fp = mp * (aP + np.array([[0.0], [g]]))
        b[:, 18] += Fp[0]
        b[:, 19] += Fp[1]
        b[:, 20] += robot.payload_inertia * eps + rho[0] * Fp[1] - rho[1] * Fp[0]
    if wrench is not None:                  # applied at G: it takes its share off the reactions
        b[:, 18] -= wrench[0]
        b[:, 19] -= wrench[1]
        b[:, 20] -= wrench[2]
    x = np.linalg.solve(A, b[..., None])[..., 0]                            # (n, 21)
    residual = np.abs(np.einsum("nij,nj->ni", A, x) - b).max(axis=1)
    return x, residual


def _check_result_finite(res, q, qd, qdd, robot):
    """The main route's finiteness check, on the reactions of this one."""
    kin = types.SimpleNamespace(t=res.t, q=q, qd=qd, qdd=qdd, robot=robot)
    buf = np.stack([getattr(res, k).T for k in ("f10", "p10", "f21y", "f21z")])
    _check_finite(kin, [("forces", buf)])
    for name in ("n10", "m10", "f32", "m32"):
        v = getattr(res, name)
        if not np.isfinite(v).all():
            k, j = np.argwhere(~np.isfinite(v))[0]
            raise ValueError(f"newton_euler: {name} of leg {'ABC'[j]} is not finite at "
                             f"t = {res.t[k]:.6g} s (sample {k}); the robot or the motion is "
                             "beyond the range of float64 arithmetic")
