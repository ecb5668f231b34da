r"""Tracking controllers for :func:`prp3lib.dynamics.simulate` (beyond the paper).

Each controller is a callable ``f10(t, q, qd) -> (3,)`` that returns the
actuator forces of legs A, B, C (N) for the measured pose ``q`` and rates
``qd`` (columns xG, yG, phi) at time ``t``; it tracks a planned motion given by
any trajectory of :mod:`prp3lib.trajectory`.

* :class:`ComputedForce` (computed-torque or inverse-dynamics control): the
  forces that the *model* says produce the acceleration
  :math:`v = \ddot q_d + K_d(\dot q_d - \dot q) + K_p(q_d - q)`, that is
  :math:`f_{10} = \hat M(q) v + \hat b(q, \dot q)` (eq. 23 at the measured
  state). With an exact model the pose error obeys
  :math:`\ddot e + K_d\dot e + K_p e = 0` in every coordinate, so
  :math:`K_p = \omega_n^2`, :math:`K_d = 2\zeta\omega_n` (in 1/s^2 and 1/s)
  set its bandwidth and damping.
* :class:`JointPD`: a PD loop on each slider's position
  :math:`\lambda_{10}` alone, with no model, optionally added to a
  feedforward force law; its gains :math:`k_p = m\,\omega_n^2`,
  :math:`k_d = 2\zeta m\,\omega_n` (N/m, N s/m) scale the same bandwidth by a
  nominal mass *m* per actuator.
* :class:`Disturbed`: a controller's forces plus a constant disturbance, which
  is what acts on the sliders.

Called directly, a controller checks its arguments (real, finite, of shape
(3,)) and refuses a measured pose out of the strokes or at a type I or type II
singularity (:class:`~prp3lib.errors.WorkspaceError`,
:class:`~prp3lib.errors.SingularityError`), where the model's forces grow
without bound; its ``unchecked`` method is the same law without the checks,
which :func:`~prp3lib.dynamics.simulate` calls (its events watch the same
limits, and the integrator's trial stages may step just past them).
"""

from __future__ import annotations

import math

import numpy as np

from .checks import count, finite_array, positive, real_number
from .dynamics import _one_state
from .errors import PRP3Error, SingularityError, WorkspaceError
from .geometry import TOL_TYPE_I
from .robot import Robot
from .trajectory import PoseTrajectory, evaluate_motion
from .velocities import TOL_TYPE_II

__all__ = ["gains", "ComputedForce", "JointPD", "Disturbed", "tracking_error", "compare_controllers"]


def gains(wn, zeta=1.0, mass=1.0):
    r"""Proportional and derivative gains of a bandwidth: :math:`(m\omega_n^2,\ 2\zeta m\omega_n)`.

    Parameters
    ----------
    wn : float
        Natural frequency of the error dynamics (rad/s), > 0.
    zeta : float
        Damping ratio, > 0 (1: critical damping, no overshoot).
    mass : float
        Nominal mass (kg); 1 gives gains in acceleration units (1/s^2, 1/s).

    Notes
    -----
    Beyond the paper: the error dynamics :math:`m\ddot e + k_d\dot e + k_p e = 0`.

    Examples
    --------
    >>> gains(20.0)
    (400.0, 40.0)
    >>> gains(1e300)
    Traceback (most recent call last):
    ...
    ValueError: gains: wn = 1e+300, zeta = 1, mass = 1 give kp = inf, kd = 2e+300, beyond the range of float64
    """
    wn, zeta, mass = (positive(v, name, "gains") for name, v in
                      (("wn", wn), ("zeta", zeta), ("mass", mass)))
    kp, kd = mass * wn * wn, 2.0 * zeta * mass * wn
    if not (math.isfinite(kp) and math.isfinite(kd)):
        raise ValueError(f"gains: wn = {wn:g}, zeta = {zeta:g}, mass = {mass:g} give kp = {kp:g}, "
                         f"kd = {kd:g}, beyond the range of float64")
    return float(kp), float(kd)


def _measured(who, t, q, qd):
    """The checked arguments of a controller's call: t a finite float, q and qd 3 finite floats each."""
    return (real_number(t, "t", who), finite_array(q, "q", who, shape=(3,)).tolist(),
            finite_array(qd, "qd", who, shape=(3,)).tolist())


def _check_pose(robot, one, q, t, who, what="measured pose"):
    """Refuse a pose out of the strokes or at a singularity, as the library's motion checks do.

    The fast measures of ``one`` (a ``_OneState``) decide; the error itself, naming
    the leg, value and limit, is that of :func:`~prp3lib.kinematics.inverse_kinematics`
    at this pose, with the controller, the time and the pose in front.
    """
    margin, D, mu = one.margins(q)
    if margin >= 0.0 and abs(D) >= TOL_TYPE_I and abs(mu) >= TOL_TYPE_II:
        return
    from .kinematics import inverse_kinematics
    head = f"{who}: {what} (xG, yG, phi) = ({q[0]:.6g}, {q[1]:.6g}, {q[2]:.6g}) at t = {t:.6g} s"
    try:
        inverse_kinematics(robot, PoseTrajectory(q), [t])
    except PRP3Error as err:
        extra = {"kind": err.kind} if isinstance(err, SingularityError) else {}
        raise type(err)(f"{head}: {err}", leg=err.leg, time=t, value=err.value,
                        limit=err.limit, **extra) from None
    if margin < 0.0:                  # (at the rounding edge of a limit)
        raise WorkspaceError(f"{head}: a joint is {-margin:.3g} m out of its stroke", time=t,
                             value=margin, limit=(robot.lam_min, robot.lam_max))
    kind = "type I" if abs(D) < TOL_TYPE_I else "type II"
    raise SingularityError(f"{head}: {kind} singularity", kind=kind, time=t,
                           value=D if kind == "type I" else mu)


def _finite_forces(who, t, f, why):
    """The forces as an array, or ValueError if one is not finite."""
    if not math.isfinite(f[0] + f[1] + f[2]):
        raise ValueError(f"{who}: the forces at t = {t:.6g} s are not finite ({list(f)}); {why}")
    return np.array(f)


def _plan(traj, t):
    """Planned pose, rate and acceleration at one time, three lists of 3 floats.

    The library's trajectories evaluate one time in floats; any other goes
    through the checked protocol of :func:`~prp3lib.trajectory.evaluate_motion`.
    """
    one = getattr(traj, "_evaluate_one", None)
    if one is not None:
        return one(t)
    _, q, qd, qdd = evaluate_motion(traj, [t])
    return q[:, 0].tolist(), qd[:, 0].tolist(), qdd[:, 0].tolist()


class ComputedForce:
    r"""Computed-force control with PD feedback on the pose error.

    Parameters
    ----------
    model : Robot
        The robot the controller believes in (its masses may be wrong).
    traj : trajectory
        The planned motion.
    wn, zeta : float
        Bandwidth (rad/s) and damping of the error dynamics; see :func:`gains`.

    Notes
    -----
    Beyond the paper: eq. (23) at the measured state with the commanded
    acceleration :math:`v`.

    Examples
    --------
    On the plan, the controller gives the planned forces of eq. (23):

    >>> from prp3lib import Robot, CosineTrajectory
    >>> ctl = ComputedForce(Robot(), CosineTrajectory(y_amp=0.025), wn=20.0)
    >>> ctl(0.0, [0, 0, 0], [0, 0, 0]).round(3).tolist()
    [31.962, -8.547, -23.415]
    """

    def __init__(self, model: Robot, traj, wn, zeta=1.0):
        if not isinstance(model, Robot):
            raise TypeError(f"model must be a prp3lib.Robot, got {type(model).__name__}")
        _check_traj("ComputedForce", traj)
        self.model, self.traj = model, traj
        self.kp, self.kd = gains(wn, zeta)
        self._one = _one_state(model)          # eq. (23) at one state, as actuator_forces

    def __call__(self, t, q, qd):
        """The forces (3,) at time ``t`` for the measured ``q``, ``qd``, checked (see the module)."""
        t, q, qd = _measured("ComputedForce", t, q, qd)
        _check_pose(self.model, self._one, q, t, "ComputedForce")
        return _finite_forces("ComputedForce", t, self._law(t, q, qd),
                              f"the gains kp = {self.kp:g}, kd = {self.kd:g} are too large")

    def unchecked(self, t, q, qd):
        """:meth:`__call__` without the checks (``q``, ``qd`` arrays of 3 finite floats)."""
        return np.array(self._law(t, q.tolist(), qd.tolist()))

    def _law(self, t, q, qd):
        qp, qdp, qddp = _plan(self.traj, t)
        kp, kd = self.kp, self.kd
        v = [a + kd * (b - c) + kp * (d - e) for a, b, c, d, e in zip(qddp, qdp, qd, qp, q)]
        return self._one.forces(q, qd, v)


class JointPD:
    r"""A PD loop on the slider positions, with an optional feedforward force law.

    :math:`f_{10} = f_{ff}(t) + k_p(\lambda_{10,d} - \lambda_{10}) + k_d(v_{10,d} - v_{10})`,
    with the planned slider positions and rates from eq. (10) and (14).

    Parameters
    ----------
    robot : Robot
        For the geometry (the masses are not used).
    traj : trajectory
        The planned motion.
    kp, kd : float
        Gains (N/m, N s/m); see :func:`gains`.
    feedforward : callable, optional
        ``feedforward(t) -> (3,)`` forces added to the PD forces.

    Notes
    -----
    Beyond the paper; eq. (10) and (14) give the joint values.

    Examples
    --------
    Each slider is pushed back towards its planned position with ``kp`` times its error:

    >>> from prp3lib import Robot, PoseTrajectory
    >>> pd = JointPD(Robot(), PoseTrajectory([0, 0, 0]), *gains(20.0, mass=2.75))
    >>> pd(0.0, [0, -0.001, 0], [0, 0, 0]).round(4).tolist()   # 1 mm low: A up its rail, B and C back
    [1.2702, -0.6351, -0.6351]
    """

    def __init__(self, robot: Robot, traj, kp, kd, feedforward=None):
        if not isinstance(robot, Robot):
            raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")
        _check_traj("JointPD", traj)
        if feedforward is not None and not callable(feedforward):
            raise TypeError("JointPD: feedforward must be a callable feedforward(t) -> (3,) or None, "
                            f"got {type(feedforward).__name__}")
        self.robot, self.traj = robot, traj
        self.kp = real_number(kp, "kp", "JointPD", minimum=0.0)
        self.kd = real_number(kd, "kd", "JointPD", minimum=0.0)
        self.feedforward = feedforward
        self._one = _one_state(robot)          # eq. (10) and (14) at one state, as lam10 and v10

    def _checked(self, t, q, qd):
        t, q, qd = _measured("JointPD", t, q, qd)
        _check_pose(self.robot, self._one, q, t, "JointPD")
        return t, q, qd

    def pd_forces(self, t, q, qd):
        """The PD part of the forces alone, (3,), checked as :meth:`__call__`."""
        t, q, qd = self._checked(t, q, qd)
        return _finite_forces("JointPD", t, self._pd(t, q, qd),
                              f"the gains kp = {self.kp:g}, kd = {self.kd:g} are too large")

    def _pd(self, t, q, qd):
        qp, qdp, _ = _plan(self.traj, t)
        lam_d, v_d = self._one.joints(qp, qdp)
        lam, v = self._one.joints(q, qd)
        kp, kd = self.kp, self.kd
        return [kp * (a - b) + kd * (c - d) for a, b, c, d in zip(lam_d, lam, v_d, v)]

    def __call__(self, t, q, qd):
        """The forces (3,) at time ``t`` for the measured ``q``, ``qd``, checked (see the module)."""
        t, q, qd = self._checked(t, q, qd)
        f = _finite_forces("JointPD", t, self._pd(t, q, qd),
                           f"the gains kp = {self.kp:g}, kd = {self.kd:g} are too large")
        if self.feedforward is not None:
            f = f + finite_array(self.feedforward(t), "feedforward(t)", "JointPD", shape=(3,))
        return f

    def unchecked(self, t, q, qd):
        """:meth:`__call__` without the checks (``q``, ``qd`` arrays of 3 finite floats)."""
        f = np.array(self._pd(t, q.tolist(), qd.tolist()))
        if self.feedforward is not None:
            f = f + np.asarray(self.feedforward(t), dtype=float)
        return f


class Disturbed:
    """A controller's forces plus a constant disturbance force on each slider.

    Parameters
    ----------
    controller : callable
        ``controller(t, q, qd) -> (3,)``.
    force : sequence of 3 floats
        The disturbance on sliders A, B, C (N).

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> Disturbed(lambda t, q, qd: np.zeros(3), [1.0, 0.0, 0.0])(0.0, None, None).tolist()
    [1.0, 0.0, 0.0]
    """

    def __init__(self, controller, force):
        if not callable(controller):
            raise TypeError("Disturbed: controller must be a callable controller(t, q, qd) -> (3,), "
                            f"got {type(controller).__name__}")
        self.controller = controller
        self.force = finite_array(force, "force", "Disturbed", shape=(3,))

    def __call__(self, t, q, qd):
        """The controller's forces (checked: 3 finite real numbers) plus the disturbance."""
        return finite_array(self.controller(t, q, qd), "the controller's forces", "Disturbed",
                            shape=(3,)) + self.force

    def unchecked(self, t, q, qd):
        """:meth:`__call__` with the controller's ``unchecked`` law if it has one, and no checks."""
        law = getattr(self.controller, "unchecked", self.controller)
        return np.asarray(law(t, q, qd), dtype=float) + self.force


def _check_traj(who, traj):
    if not callable(getattr(traj, "evaluate", None)):
        raise TypeError(f"{who}: traj must be a trajectory with an evaluate(t) method "
                        f"(see prp3lib.trajectory), got {type(traj).__name__}")


def tracking_error(sim, traj):
    r"""Planned pose less simulated pose, :math:`q_d - q`, at the simulation's times; (N, 3).

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> from prp3lib import PoseTrajectory
    >>> sim = SimpleNamespace(t=np.array([0.0]), q=np.array([[0.0, -0.001, 0.0]]))
    >>> tracking_error(sim, PoseTrajectory([0, 0, 0])).tolist()
    [[0.0, 0.001, 0.0]]
    """
    _, q, _, _ = evaluate_motion(traj, sim.t)
    return q.T - sim.q


def compare_controllers(robot: Robot, traj, wn=20.0, *, mass_error=0.2, disturbance=2.0, n=61,
                        rtol=1e-7, atol=1e-10):
    r"""Simulate the planned motion under four controllers from the planned initial state.

    The cases: computed force with the exact model; with the platform's mass
    ``mass_error`` too low in the model (``m3 (1 - mass_error)``); exact model
    with a constant ``disturbance`` (N) against every slider; and
    :class:`JointPD` alone with gains of the same bandwidth and the nominal
    mass ``robot.mass / 3`` per actuator.

    Returns
    -------
    dict
        label -> :class:`~prp3lib.dynamics.Simulation`.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory
    >>> sims = compare_controllers(Robot(), CosineTrajectory(y_amp=0.025, duration=0.2), n=3)
    >>> list(sims)
    ['computed force, exact model', 'computed force, m3 20 % low', 'computed force, 2 N disturbance', 'PD alone']
    """
    from .dynamics import simulate
    n = count(n, "n", "compare_controllers", minimum=2)
    mass_error = real_number(mass_error, "mass_error", "compare_controllers", minimum=0.0)
    if mass_error >= 1.0:
        raise ValueError(f"compare_controllers: mass_error must be < 1 (the model's m3 > 0), "
                         f"got {mass_error}")
    disturbance = real_number(disturbance, "disturbance", "compare_controllers")
    duration = positive(getattr(traj, "duration", None), "traj.duration", "compare_controllers")
    t = np.linspace(0.0, duration, n)
    _, q, qd, _ = evaluate_motion(traj, t[:1])
    model = robot.replace(m3=robot.m3 * (1.0 - mass_error))
    cases = {
        "computed force, exact model": ComputedForce(robot, traj, wn),
        f"computed force, m3 {100 * mass_error:.3g} % low": ComputedForce(model, traj, wn),
        f"computed force, {disturbance:.3g} N disturbance":
            Disturbed(ComputedForce(robot, traj, wn), [-disturbance] * 3),
        "PD alone": JointPD(robot, traj, *gains(wn, mass=robot.mass / 3)),
    }
    return {label: simulate(robot, ctl, t, q[:, 0], qd[:, 0], rtol=rtol, atol=atol)
            for label, ctl in cases.items()}
