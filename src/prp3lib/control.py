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
"""

from __future__ import annotations

import math

import numpy as np

from .dynamics import actuator_forces, slider_states
from .robot import Robot
from .trajectory import evaluate_motion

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
    """
    for name, v in (("wn", wn), ("zeta", zeta), ("mass", mass)):
        if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
            raise TypeError(f"gains: {name} must be a real number, got {type(v).__name__}")
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"gains: {name} must be finite and > 0, got {v}")
    return float(mass * wn * wn), float(2.0 * zeta * mass * wn)


def _measured(name, v):
    """A measured pose or rate as 3 floats; ValueError if it is not 3 finite numbers."""
    arr = np.asarray(v, dtype=float)
    if arr.shape != (3,):
        raise ValueError(f"{name} must have shape (3,) (xG, yG, phi), got {arr.shape}")
    out = arr.tolist()
    if not math.isfinite(out[0] + out[1] + out[2]):
        raise ValueError(f"{name} is not finite: {out}")
    return out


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
        self.model, self.traj = model, traj
        self.kp, self.kd = gains(wn, zeta)

    def __call__(self, t, q, qd):
        qp, qdp, qddp = _plan(self.traj, t)
        q, qd = _measured("q", q), _measured("qd", qd)
        kp, kd = self.kp, self.kd
        v = [a + kd * (b - c) + kp * (d - e) for a, b, c, d, e in zip(qddp, qdp, qd, qp, q)]
        # eq. (23) at one state; simulate's events watch the strokes and singularities
        return actuator_forces(self.model, q, qd, v, check=False)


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
        self.robot, self.traj, self.kp, self.kd = robot, traj, float(kp), float(kd)
        self.feedforward = feedforward

    def pd_forces(self, t, q, qd):
        """The PD part of the forces alone, (3,)."""
        qp, qdp, _ = _plan(self.traj, t)
        lam_d, v_d = slider_states(self.robot, qp, qdp, check=False)     # eq. (10), (14)
        lam, v = slider_states(self.robot, _measured("q", q), _measured("qd", qd), check=False)
        return self.kp * (lam_d - lam) + self.kd * (v_d - v)

    def __call__(self, t, q, qd):
        f = self.pd_forces(t, q, qd)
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
        self.controller = controller
        self.force = np.asarray(force, dtype=float).reshape(3)

    def __call__(self, t, q, qd):
        return np.asarray(self.controller(t, q, qd), dtype=float) + self.force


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
    t = np.linspace(0.0, traj.duration, n)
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
