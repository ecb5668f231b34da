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
``f10`` have columns legs A, B, C (N).
"""

from __future__ import annotations

import bisect
import functools
import math

import numpy as np

from .checks import MAX_SAMPLES, positive, real_array
from .errors import PRP3Error, SingularityError, WorkspaceError
from .geometry import TOL_TYPE_I, _leg_constants, _raise_type_i, check_strokes
from .kinematics import _solve
from .robot import LEGS, SQRT3, Robot
from .trajectory import as_time
from .velocities import (TOL_TYPE_II, _det_scale, check_type_ii, inverse_jacobian,
                         type_ii_measure)

__all__ = ["actuator_forces", "mass_matrix", "bias_forces", "pose_mass_matrix",
           "forward_dynamics", "state_matrix", "open_loop_eigenvalues", "Simulation",
           "simulate"]

_COORDS = ("xG", "yG", "phi")


class _States:
    """The trajectory protocol over given (3, N) rows of poses, rates and accelerations."""

    def __init__(self, q, qd, qdd):
        self.rows = (q, qd, qdd)

    def evaluate(self, t):
        return self.rows


def _as_states(name, a, n=None):
    """A float (N, 3) array of states; a (3,) vector is one sample. ValueError names what is wrong.

    Strings, booleans and complex numbers are refused (TypeError), not converted.
    """
    arr = real_array(a, name) if not (type(a) is np.ndarray and a.dtype == np.float64) else a
    if arr.ndim == 1 and arr.shape[0] == 3:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{name} must have shape (N, 3) (columns {', '.join(_COORDS)} or legs "
                         f"A, B, C), got {arr.shape}")
    if n is not None and arr.shape[0] != n:
        raise ValueError(f"{name} must have {n} rows like q, got {arr.shape[0]}")
    if not np.isfinite(arr).all():
        k, j = np.argwhere(~np.isfinite(arr))[0]
        raise ValueError(f"{name} is not finite at sample {k}, column {j}: {arr[k, j]}")
    return arr


def _check_robot(robot):
    if not isinstance(robot, Robot):
        raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")


def _check_kin(robot, kin):
    """The library's checks on states that are not a motion: type I, type II, then strokes.

    The singularities come first: there the model itself fails, in or out of the strokes.
    """
    g = kin.geom
    _raise_type_i(None, np.asarray(g.D), TOL_TYPE_I)
    check_type_ii(robot, g, measure=kin.type_ii)
    check_strokes(robot, g.lam10, g.lam32)


def _forces(robot, q, qd, qdd, check):
    """f10 of eq. (23) at (N, 3) states, with the kinematics; (N, 3)."""
    kin, out = _solve(robot, _States(q.T, qd.T, qdd.T), np.zeros(q.shape[0]), False,
                      with_forces=True)
    if check:
        _check_kin(robot, kin)
    return out.f10.T, kin


def actuator_forces(robot: Robot, q, qd, qdd, *, check=True):
    r"""Actuator forces :math:`f_{10}` (N) at given states and accelerations; (N, 3).

    The inverse dynamics of :func:`~prp3lib.virtual_work.inverse_dynamics` at
    states that need not form a motion (no crossing check between samples).

    Parameters
    ----------
    robot : Robot
    q, qd, qdd : array_like, shape (N, 3) or (3,)
        Poses, rates and accelerations, columns (xG, yG, phi).
    check : bool
        Raise :class:`~prp3lib.errors.SingularityError` near type I or II
        singularities and :class:`~prp3lib.errors.WorkspaceError` outside the
        strokes (default).

    Notes
    -----
    Eq. (23), beyond the paper only in its input (states instead of a motion).

    Examples
    --------
    >>> actuator_forces(Robot(), [0, 0, 0], [0, 0, 0], [0, 0, 0]).round(3).tolist()   # statics
    [[31.859, -8.496, -23.363]]
    """
    _check_robot(robot)
    q = _as_states("q", q)
    n = q.shape[0]
    return _forces(robot, q, _as_states("qd", qd, n), _as_states("qdd", qdd, n), check)[0]


def _model(robot, q, qd, check):
    """M (N, 3, 3) and b (N, 3) from one inverse-dynamics call on 4N (moving: 5N) states, and the kinematics.

    M does not depend on the rates: its columns are differenced at rest, where the
    velocity terms (at huge rates far larger than the inertial forces) cannot swamp them.
    """
    n = q.shape[0]
    blocks = 5 if qd.any() else 4
    Q = np.tile(q, (blocks, 1))
    Qd = np.zeros((blocks * n, 3))
    Qd[(blocks - 1) * n:] = qd                   # the last block: b at the given rates
    Qdd = np.zeros((blocks * n, 3))
    for k in range(3):
        Qdd[k * n:(k + 1) * n, k] = 1.0
    f, kin = _forces(robot, Q, Qd, Qdd, check)
    f = f.reshape(blocks, n, 3)
    b = f[-1]
    M = np.transpose(f[:3] - f[3], (1, 2, 0))    # M[:, i, k] = f10_i(e_k) - f10_i(0), at rest
    return M, b, kin


@functools.lru_cache(maxsize=16)
def _pose_of(l0):
    """The :class:`_Pose` of the robots of edge parameter ``l0`` (shared, as it keeps the last pose)."""
    return _Pose(Robot(l0=l0))


class _Pose:
    """Eq. (7)-(10) and det K at one pose in floats, for one edge parameter ``l0``.

    Called with ``(x, y, phi)``, it returns ``(D, invD, legs, det, cof)``:
    ``legs`` holds per leg ``(dx, dy, rx, ry, m, lam10, lam32)``, ``cof`` per
    leg the cofactors ``(cx, cy, cm)`` of K. The last pose and its result are
    kept: the controller, the right-hand side and the events of
    :func:`simulate` ask for the same pose in turn.
    """

    __slots__ = ("legs", "l0s3", "key", "value")

    def __init__(self, robot):
        K = _leg_constants(robot)
        cols = (K.cb, K.sb, K.e0, K.e1, K.A0x, K.A0y, K.px, K.py)
        self.legs = tuple(tuple(float(c[j, 0]) for c in cols) for j in range(3))
        self.l0s3 = robot.l0 / SQRT3
        self.key = self.value = None

    def __call__(self, x, y, phi):
        key = (x, y, phi)
        if key == self.key:
            return self.value
        c, s = math.cos(phi), math.sin(phi)
        D = s * 0.5 - c * (0.5 * SQRT3)
        if D == 0.0:          # exactly singular: the events stop simulate well before this
            raise SingularityError(f"type I singularity at phi = {phi!r}: every slider rail is "
                                   "parallel to its platform edge", kind="type I", value=phi)
        invD = 1.0 / D
        l0s3 = self.l0s3
        out = []
        for cb, sb, e0, e1, A0x, A0y, px, py in self.legs:
            dx = c * cb - s * sb
            dy = s * cb + c * sb
            X, Y = x - A0x, y - A0y
            wx = c * px - s * py + X
            wy = s * px + c * py + Y
            L = (wx * dy - wy * dx) * invD
            rx, ry = L * e0 - X, L * e1 - Y
            out.append((dx, dy, rx, ry, rx * dx + ry * dy, L - l0s3, (wy * e0 - wx * e1) * invD))
        cof = []
        for j in range(3):
            dx1, dy1, _, _, m1, _, _ = out[(j + 1) % 3]
            dx2, dy2, _, _, m2, _, _ = out[(j + 2) % 3]
            cof.append((dx1 * m2 - m1 * dx2, dy1 * m2 - m1 * dy2, dx1 * dy2 - dy1 * dx2))
        dx0, dy0, _, _, m0, _, _ = out[0]
        cx0, cy0, cm0 = cof[0]
        det = dx0 * cy0 - dy0 * cx0 + m0 * cm0
        self.key, self.value = key, (D, invD, out, det, cof)
        return self.value


@functools.lru_cache(maxsize=16)
def _one_state(robot):
    """The :class:`_OneState` of a robot (shared, as it keeps the last state)."""
    return _OneState(robot)


class _OneState:
    r"""The model of :func:`_model` at one state, in plain floats: the fast path of :func:`simulate`.

    The vectorised kernels cost a fixed few hundred microseconds per call, whatever
    the number of samples; :func:`simulate` and the controllers evaluate one state
    at a time, thousands of times. This class evaluates the same equations, in the
    same order of operations, for one state with Python floats (a few tens of
    microseconds). Nothing here is checked: the callers check the start and
    watch :meth:`margins` (``solve_ivp`` events).

    Per leg *i* (the constants of ``_kernel.constants``), as the blocks of
    ``prp3lib._kernel`` compute them:

    * eq. (7)-(10) (``_kernel.trig`` and ``_kernel.positions``): the edge direction
      :math:`d_i = R(\phi) d_i^0`, :math:`w = A_3 - A_0`, and by Cramer's rule
      with :math:`D = \sin(\phi - \pi/3)`:
      :math:`l_0/\sqrt3 + \lambda_{10} = (w\times d_i)/D`,
      :math:`\lambda_{32} = (e_i\times w)/D`, the lever :math:`r = A_1 - G`;
    * the type II matrix :math:`K` (rows :math:`(-d_{iy}, d_{ix}, m_i)`,
      :math:`m_i = r\cdot d_i`), its cofactors and determinant
      (``_kernel.cofactors``);
    * eq. (14) for :math:`v_{32}` and eq. (17) for :math:`\gamma_{10}`, whose
      acceleration part is the inverse-Jacobian row
      :math:`(d_{iy}, -d_{ix}, -m_i)/D` (``_kernel.velocities``,
      ``_kernel.accelerations``, ``velocities.inverse_jacobian``);
    * eq. (23) as ``_kernel.Forces`` evaluates it:
      :math:`f_{10}^i = (m_1 + m_2)(\gamma_{10}^i + g e_{iy})
      + g_a Q_i + [i = A]\,(e_A\cdot\vec F_3 - (d_A\cdot\vec F_3)(d_A\cdot e_A))`,
      with :math:`\vec F_3 = m_3(\ddot{\vec r}^G + g\vec y_0)`, the moment about
      :math:`A_2` of leg A :math:`M_2 = (3J_2 + J_3)\ddot\phi - (A_1^A - G)\times\vec F_3`,
      :math:`F_{3z} = d_A\cdot\vec F_3`, the gain :math:`g_a = -D/\det K` of the
      virtual set :math:`\mathcal A` (eq. 16) and
      :math:`Q_i = c_{m,i} M_2 + (c_{x,i} d_{Ax} + c_{y,i} d_{Ay} + c_{m,i} (A_1^A - G)\times d_A) F_{3z}`.

    :math:`f_{10}` is affine in :math:`\ddot q`; :meth:`model` writes out its
    coefficients (row *i* of :math:`M`) and its value at :math:`\ddot q = 0`
    (:math:`b_i`) instead of differencing four evaluations as :func:`_model`
    does. ``tests/test_dynamics.py`` checks both routes against each other.
    """

    __slots__ = ("pose", "legs", "m12", "m3", "g", "Jsum", "ge1", "lo", "hi", "scale",
                 "e00", "e01", "key", "value")

    def __init__(self, robot):
        self.pose = _pose_of(robot.l0)        # eq. (7)-(10) and det K: (D, invD, legs, det, cof)
        self.legs = self.pose.legs
        self.m12, self.m3, self.g = robot.m1 + robot.m2, robot.m3, robot.g
        self.Jsum = 3.0 * robot.J2 + robot.J3
        self.ge1 = tuple(robot.g * leg[3] for leg in self.legs)
        self.lo, self.hi = robot.lam_min, robot.lam_max
        self.scale = _det_scale(robot)
        self.e00, self.e01 = self.legs[0][2], self.legs[0][3]
        self.key = self.value = None

    def margins(self, q):
        """Stroke margin (m, negative outside), type I and type II measures at a pose, as :func:`_margins`."""
        D, _, legs, det, _ = self.pose(*q)
        lo, hi = self.lo, self.hi
        lam = [leg[5] for leg in legs] + [leg[6] for leg in legs]
        return min(min(lam) - lo, hi - max(lam)), D, det / self.scale

    def model(self, q, qd):
        """M (three rows of three floats) and b (three floats) at one state, as :func:`_model`.

        The last state and its result are kept (an exact-model controller and
        :func:`simulate` ask for the same state in turn); do not modify them.
        """
        key = (*q, *qd)
        if key == self.key:
            return self.value
        D, invD, legs, det, cof = self.pose(*q)
        vx, vy, w = qd
        w2, w_2 = w * w, w * 2.0
        m12, m3, g, Jsum = self.m12, self.m3, self.g, self.Jsum
        dx0, dy0, rx0, ry0 = legs[0][:4]
        if det == 0.0:        # exactly singular: the events stop simulate well before this
            raise SingularityError(f"type II singularity at q = {tuple(q)!r}: det K = 0",
                                   kind="type II", value=0.0)
        gA = -D / det
        mom = rx0 * dy0 - ry0 * dx0
        m3g = m3 * g
        # d/d(ax, ay, eps) of F3z and M2, and their values at zero acceleration
        dz = (m3 * dx0, m3 * dy0)
        dM = (m3 * ry0, -(m3 * rx0), Jsum)
        F3z0, M20 = dy0 * m3g, -(rx0 * m3g)
        M, b = [], []
        for j in range(3):
            dx, dy, rx, ry, m, _, _ = legs[j]
            e0, e1 = self.legs[j][2:4]
            cx, cy, cm = cof[j]
            # eq. (14) and (17) at zero acceleration
            bxv, byv = vx - w * ry, vy + w * rx
            cor = w_2 * ((byv * e0 - bxv * e1) * invD)
            bx = -(w2 * rx) + cor * dy
            by = -(w2 * ry) - cor * dx
            gam0 = (bx * dy - by * dx) * invD
            P = cx * dx0 + cy * dy0 + cm * mom
            gP, gc, mi = gA * P, gA * cm, m12 * invD
            M.append([mi * dy + gP * dz[0] + gc * dM[0], gP * dz[1] - mi * dx + gc * dM[1],
                      gc * dM[2] - mi * m])
            b.append(m12 * (gam0 + self.ge1[j]) + gA * (P * F3z0 + cm * M20))
        # leg A's collar carries the platform less its force along edge A
        de = self.e00 * dx0 + self.e01 * dy0
        M[0][0] += m3 * (self.e00 - de * dx0)
        M[0][1] += m3 * (self.e01 - de * dy0)
        b[0] += m3g * (self.e01 - de * dy0)
        self.key, self.value = key, (M, b)
        return M, b

    def joints(self, q, qd):
        """lam10 (eq. 10) and v10 (eq. 14) of legs A, B, C at one state, two lists of 3 floats."""
        _, invD, legs, _, _ = self.pose(*q)
        vx, vy, w = qd
        v10 = [((vx - w * ry) * dy - (vy + w * rx) * dx) * invD for dx, dy, rx, ry, _, _, _ in legs]
        return [leg[5] for leg in legs], v10

    def forces(self, q, qd, qdd):
        """f10 = M qdd + b at one state (three floats), as :func:`actuator_forces` with ``check=False``."""
        M, b = self.model(q, qd)
        a0, a1, a2 = qdd
        return [r[0] * a0 + r[1] * a1 + r[2] * a2 + bi for r, bi in zip(M, b)]

    def accelerations(self, q, qd, f10):
        """Solve M qdd = f10 - b at one state (three floats), as :func:`forward_dynamics` unchecked."""
        M, b = self.model(q, qd)
        return _solve3(M, [f - bi for f, bi in zip(f10, b)])


def _solve3(A, r):
    """x with A x = r for a 3x3 list of rows A and a 3-list r: Gaussian elimination, partial pivoting."""
    (a, b, c), (d, e, f), (g, h, k) = A
    r0, r1, r2 = r
    if abs(d) > abs(a):                     # pivot of column 0
        a, b, c, r0, d, e, f, r1 = d, e, f, r1, a, b, c, r0
    if abs(g) > abs(a):
        a, b, c, r0, g, h, k, r2 = g, h, k, r2, a, b, c, r0
    l1, l2 = d / a, g / a
    e, f, r1 = e - l1 * b, f - l1 * c, r1 - l1 * r0
    h, k, r2 = h - l2 * b, k - l2 * c, r2 - l2 * r0
    if abs(h) > abs(e):                     # pivot of column 1
        e, f, r1, h, k, r2 = h, k, r2, e, f, r1
    l2 = h / e
    k, r2 = k - l2 * f, r2 - l2 * r1
    x2 = r2 / k
    x1 = (r1 - f * x2) / e
    return [(r0 - b * x1 - c * x2) / a, x1, x2]


def mass_matrix(robot: Robot, q):
    r"""The matrix :math:`M(q)` that maps platform accelerations to actuator forces; (N, 3, 3).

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

    >>> mass_matrix(Robot(), [0, 0, 0])[0].round(4).tolist()
    [[0.0, 3.7528, 0.4062], [-3.25, -1.8764, 0.4062], [3.25, -1.8764, 0.4062]]
    """
    _check_robot(robot)
    q = _as_states("q", q)
    return _model(robot, q, np.zeros_like(q), True)[0]


def bias_forces(robot: Robot, q, qd):
    r"""The actuator forces at zero platform acceleration, :math:`b(q, \dot q)` (N); (N, 3).

    They hold the velocity (centripetal and Coriolis) terms and gravity:
    :math:`f_{10} = M(q)\ddot q + b(q, \dot q)`.

    Notes
    -----
    Beyond the paper: eq. (23) with :math:`\ddot q = 0`.

    Examples
    --------
    At rest, the static forces:

    >>> bias_forces(Robot(), [0, 0, 0], [0, 0, 0]).round(3).tolist()
    [[31.859, -8.496, -23.363]]
    """
    _check_robot(robot)
    q = _as_states("q", q)
    return _forces(robot, q, _as_states("qd", qd, q.shape[0]), np.zeros_like(q), True)[0]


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
    At the centre the platform's translations carry the whole moving mass, 6.5 kg:

    >>> pose_mass_matrix(Robot(), [0, 0, 0])[0].round(4).tolist()
    [[6.5, 0.0, 0.0], [0.0, 6.5, 0.0], [0.0, 0.0, 0.1219]]
    """
    _check_robot(robot)
    q = _as_states("q", q)
    M = _model(robot, q, np.zeros_like(q), True)[0]
    Jinv = inverse_jacobian(robot, q.T)                      # eq. (14), rows legs
    return np.einsum("nik,nij->nkj", Jinv, M)


def forward_dynamics(robot: Robot, q, qd, f10, *, check=True):
    r"""Platform accelerations produced by actuator forces: solve :math:`M\ddot q = f_{10} - b`; (N, 3).

    Parameters
    ----------
    robot : Robot
    q, qd : array_like, shape (N, 3) or (3,)
        Poses (xG, yG, phi) and their rates.
    f10 : array_like, shape (N, 3) or (3,)
        Actuator forces of legs A, B, C (N).
    check : bool
        Raise :class:`~prp3lib.errors.SingularityError` near a type I or a type
        II singularity (where :math:`M` grows without bound and
        :math:`M^{-1}` loses rank) and :class:`~prp3lib.errors.WorkspaceError`
        outside the strokes (default).

    Returns
    -------
    ndarray, shape (N, 3)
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
    _check_robot(robot)
    q = _as_states("q", q)
    n = q.shape[0]
    qd = _as_states("qd", qd, n)
    f10 = _as_states("f10", f10, n)
    M, b, _ = _model(robot, q, qd, check)
    try:
        return np.linalg.solve(M, (f10 - b)[:, :, None])[:, :, 0]
    except np.linalg.LinAlgError:       # only at a singular pose, with check=False
        k = int(np.argmin(np.abs(np.linalg.det(M))))
        raise SingularityError(f"forward_dynamics: the mass matrix is singular at sample {k} "
                               f"(pose {q[k].tolist()}): no unique accelerations",
                               index=k) from None


def state_matrix(robot: Robot, q, qd=(0.0, 0.0, 0.0), qdd=(0.0, 0.0, 0.0), *, h=1e-6):
    r"""Linearisation of the forward dynamics with the actuator forces held; (N, 6, 6).

    With :math:`f_{10}` held at the value that produces ``qdd`` at the state
    ``(q, qd)``, a small state error :math:`\delta = (\delta q, \delta\dot q)`
    obeys :math:`\dot\delta = A\,\delta` with

    .. math::

       A = \begin{pmatrix} 0 & I \\ -M^{-1}\,\partial f/\partial q &
           -M^{-1}\,\partial f/\partial\dot q \end{pmatrix},

    where :math:`f(q, \dot q, \ddot q)` is the inverse dynamics at fixed
    :math:`\ddot q`. The derivatives are central finite differences of step
    ``h`` (a finite float > 0; ValueError if the differences are not finite).

    Notes
    -----
    Beyond the paper: eq. (23) differentiated numerically.

    Examples
    --------
    >>> A = state_matrix(Robot(), [0, 0, 0])
    >>> A.shape, A[0, :3, 3:].tolist()[0]
    ((1, 6, 6), [1.0, 0.0, 0.0])
    """
    _check_robot(robot)
    h = positive(h, "h", "state_matrix")
    q = _as_states("q", q)
    n = q.shape[0]
    qd = _as_states("qd", qd, n)
    qdd = _as_states("qdd", qdd, n)
    M = _model(robot, q, qd, True)[0]
    # 12 perturbed copies of every state: +-h along each of the 6 state coordinates
    Q, Qd = np.tile(q, (12, 1)), np.tile(qd, (12, 1))
    for k in range(6):
        for s, sign in enumerate((1.0, -1.0)):
            rows = slice((2 * k + s) * n, (2 * k + s + 1) * n)
            (Q if k < 3 else Qd)[rows, k % 3] += sign * h
    f = _forces(robot, Q, Qd, np.tile(qdd, (12, 1)), True)[0].reshape(6, 2, n, 3)
    dfdx = np.transpose((f[:, 0] - f[:, 1]) / (2.0 * h), (1, 2, 0))      # (n, 3 legs, 6 coords)
    A = np.zeros((n, 6, 6))
    A[:, :3, 3:] = np.eye(3)
    A[:, 3:, :] = -np.linalg.solve(M, dfdx)
    if not np.isfinite(A).all() or not (np.abs(dfdx) > 0).any():
        raise ValueError(f"state_matrix: the finite differences of step h = {h!r} are not finite "
                         "or all zero (a step beyond the precision of the states); use h ~ 1e-6")
    return A


def open_loop_eigenvalues(robot: Robot, q, qd=(0.0, 0.0, 0.0), qdd=(0.0, 0.0, 0.0), *, h=1e-6):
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
    A = state_matrix(robot, q, qd, qdd, h=h)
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
        Actuator forces applied at ``t`` (N), legs A, B, C.
    stats : dict
        ``solve_ivp``'s statistics: ``nfev``, ``njev``, ``nlu``, ``status``,
        ``message``, ``method``.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> f = bias_forces(Robot(), [0, 0, 0], [0, 0, 0])[0]
    >>> simulate(Robot(), lambda t, q, qd: f, [0.0, 0.1], [0, 0, 0], [0, 0, 0])
    Simulation(N=2, t=0..0.1 s)
    """

    __slots__ = ("t", "q", "qd", "f10", "stats")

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
    arr = _as_states("f10", f10, t.shape[0])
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
    kin = _solve(robot, _States(q[:, None], np.zeros((3, 1)), np.zeros((3, 1))),
                 np.zeros(1), False)[0]
    g = kin.geom
    lo, hi = robot.lam_min, robot.lam_max
    lam = np.concatenate([g.lam10[0], g.lam32[0]])
    return min((lam - lo).min(), (hi - lam).min()), float(g.D[0]), float(kin.type_ii[0])


def simulate(robot: Robot, f10, t, q0, qd0, *, method="RK45", rtol=1e-8, atol=1e-10,
             max_step=math.inf, rhs="fast"):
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
        (default) with plain floats at one state (the private ``_OneState``),
        ten to fifty times cheaper per call; ``"vectorised"`` with the vectorised
        kernels of :func:`mass_matrix` and :func:`bias_forces` on one sample
        (the cross-check). They agree to rounding.

    Returns
    -------
    Simulation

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
    Beyond the paper: :func:`forward_dynamics` integrated with ``solve_ivp``;
    the default right-hand side evaluates eq. (10), (14), (17) and (23) at one
    state with Python floats, in the order of operations of the vectorised
    kernels. The default tolerance is tight; ``method="DOP853", rtol=1e-6,
    atol=1e-9`` still follows the paper's motions under computed-force control
    to 1e-8 m, more than a hundred times faster than real time
    (``benchmarks/bench_dynamics.py``).

    Examples
    --------
    The static forces held: the platform stays at rest (it is an equilibrium,
    though an unstable one).

    >>> f = bias_forces(Robot(), [0, 0, 0], [0, 0, 0])[0]
    >>> sim = simulate(Robot(), lambda t, q, qd: f, [0.0, 0.5], [0, 0, 0], [0, 0, 0])
    >>> bool(abs(sim.q).max() < 1e-9), sim.q.shape
    (True, (2, 3))
    """
    from scipy.integrate import solve_ivp
    _check_robot(robot)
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
    y0 = np.concatenate([_as_states("q0", q0)[0], _as_states("qd0", qd0)[0]])
    law = _force_law(f10, t)
    _check_kin(robot, _solve(robot, _States(y0[:3, None], y0[3:, None], np.zeros((3, 1))),
                             t[:1], False)[0])

    if rhs == "fast":
        one = _one_state(robot)

        def deriv(tk, y):
            q, qd = y[:3], y[3:]
            f = law(tk, q, qd)
            qdl = qd.tolist()
            return np.array([*qdl, *one.accelerations(q.tolist(), qdl, f)])

        def measures(q):
            return one.margins(q.tolist())
    else:
        def deriv(tk, y):
            q, qd = y[:3], y[3:]
            f = law(tk, q, qd)
            M, b, _ = _model(robot, q[None], qd[None], False)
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
                    rtol=rtol, atol=atol, max_step=max_step)
    res = Simulation()
    res.t, res.q, res.qd = sol.t, sol.y[:3].T.copy(), sol.y[3:].T.copy()
    res.f10 = (np.array([law(tk, q, qd) for tk, q, qd in zip(res.t, res.q, res.qd)])
               if res.t.size else np.zeros((0, 3)))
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


def _event_error(robot, k, te, ye):
    """The PRP3Error for the event ``k`` (0 strokes, 1 type I, 2 type II) at time te, state ye."""
    pose = ", ".join(f"{n} = {v:.4g}" for n, v in zip(_COORDS, ye[:3]))
    if k == 0:
        kin = _solve(robot, _States(ye[:3, None], np.zeros((3, 1)), np.zeros((3, 1))),
                     np.zeros(1), False)[0]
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
