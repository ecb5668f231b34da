# Kept whole (over 600 lines): every controller of the chapter, one protocol ``f10(t, q, qd)``.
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
from .dynamics import actuator_forces, slider_states
from .engine import one_state
from .errors import PRP3Error, SingularityError, WorkspaceError
from .geometry import TOL_TYPE_I
from .robot import Robot
from .trajectory import PoseTrajectory, evaluate_motion
from .velocities import TOL_TYPE_II

__all__ = ["gains", "ComputedForce", "JointPD", "Disturbed", "tracking_error", "compare_controllers",
           "SliderFeedback", "sampled_pd_matrix", "largest_stable_period", "SamplingStudy",
           "sampling_study", "model_study", "PayloadStudy", "payload_study"]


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

    The fast measures of ``one`` (a :class:`prp3lib.engine.State`) decide; the error itself, naming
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
    one = getattr(traj, "evaluate_one", None)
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
        self._one = one_state(model)           # the margins of a pose, for _check_pose

    def __call__(self, t, q, qd):
        """The forces (3,) at time ``t`` for the measured ``q``, ``qd``, checked (see the module)."""
        t, q, qd = _measured("ComputedForce", t, q, qd)
        _check_pose(self.model, self._one, q, t, "ComputedForce")
        return _finite_forces("ComputedForce", t, self._law(t, q, qd),
                              f"the gains kp = {self.kp:g}, kd = {self.kd:g} are too large")

    def unchecked(self, t, q, qd):
        """The call of the controller without the checks (``q``, ``qd`` arrays of 3 finite floats)."""
        return np.array(self._law(t, q.tolist(), qd.tolist()))

    def _law(self, t, q, qd):
        qp, qdp, qddp = _plan(self.traj, t)
        kp, kd = self.kp, self.kd
        v = [a + kd * (b - c) + kp * (d - e) for a, b, c, d, e in zip(qddp, qdp, qd, qp, q)]
        # eq. (23) at one state (the pose is checked by the caller, or watched by simulate)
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
        _check_traj("JointPD", traj)
        if feedforward is not None and not callable(feedforward):
            raise TypeError("JointPD: feedforward must be a callable feedforward(t) -> (3,) or None, "
                            f"got {type(feedforward).__name__}")
        self.robot, self.traj = robot, traj
        self.kp = real_number(kp, "kp", "JointPD", minimum=0.0)
        self.kd = real_number(kd, "kd", "JointPD", minimum=0.0)
        self.feedforward = feedforward
        self._one = one_state(robot)           # the margins of a pose, for _check_pose

    def _checked(self, t, q, qd):
        t, q, qd = _measured("JointPD", t, q, qd)
        _check_pose(self.robot, self._one, q, t, "JointPD")
        return t, q, qd

    def pd_forces(self, t, q, qd):
        """The PD part of the forces alone, (3,), checked as a call of the controller."""
        t, q, qd = self._checked(t, q, qd)
        return _finite_forces("JointPD", t, self._pd(t, q, qd),
                              f"the gains kp = {self.kp:g}, kd = {self.kd:g} are too large")

    def _pd(self, t, q, qd):
        qp, qdp, _ = _plan(self.traj, t)
        lam_d, v_d = (a.tolist() for a in slider_states(self.robot, qp, qdp, check=False))
        lam, v = (a.tolist() for a in slider_states(self.robot, q, qd, check=False))   # eq. (10), (14)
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
        """The call of the controller without the checks (``q``, ``qd`` arrays of 3 finite floats)."""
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
        """The call with the controller's ``unchecked`` law if it has one, and no checks."""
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


# ---------------------------------------------------------------- slider encoders only
class SliderFeedback:
    r"""A sampled controller that measures only the three slider positions and rebuilds the state.

    At each control instant :math:`t_k` it

    1. reads the sliders: :math:`\tilde\lambda_{10} = Q(\lambda_{10}(q) + n_k)`, the true
       positions (eq. 10) plus Gaussian noise :math:`n_k` of standard deviation ``noise``,
       rounded to a multiple of ``quantum`` by :math:`Q` (an encoder's step);
    2. rebuilds the pose with :func:`prp3lib.direct_kinematics.forward_kinematics`,
       :math:`\hat q_k = \mathrm{FK}(\tilde\lambda_{10})`;
    3. estimates the rates by a backward difference passed through a first-order
       low-pass filter of time constant :math:`\tau` (``tau``), discretised by the
       backward Euler rule:
       :math:`\hat{\dot q}_k = \hat{\dot q}_{k-1} + \alpha\big((\hat q_k - \hat q_{k-1})/\Delta t
       - \hat{\dot q}_{k-1}\big)`, :math:`\alpha = \Delta t/(\tau + \Delta t)`,
       :math:`\Delta t = t_k - t_{k-1}` (``tau = 0``: the plain difference);
    4. returns ``controller(t_k, q_hat, qd_hat)``.

    It keeps state from call to call, so it must be called once per instant, at
    increasing times: use it with ``simulate(..., control_period=T)`` or
    :func:`prp3lib.mujoco.run`. A fresh one (or :meth:`reset`) per run.

    Parameters
    ----------
    robot : Robot
        The geometry of the sensors and of the reconstruction.
    controller : callable
        ``controller(t, q, qd) -> (3,)``, e.g. :class:`ComputedForce`.
    noise : float
        Standard deviation of the slider noise (m), >= 0.
    quantum : float
        Encoder step (m), >= 0 (0: no quantisation).
    tau : float
        Time constant of the velocity filter (s), >= 0.
    seed : int, optional
        Seed of the noise generator.
    qd0 : sequence of 3 floats
        The rate estimate before the first instant (default: at rest).

    Attributes
    ----------
    log : dict of lists
        ``t``, ``lam10`` (the readings), ``q`` and ``qd`` (the estimates) at every instant.

    Notes
    -----
    Beyond the paper: eq. (10) as the sensor model, its closed-form inverse as the
    reconstruction.

    Examples
    --------
    >>> from prp3lib import Robot
    >>> fb = SliderFeedback(Robot(), lambda t, q, qd: np.asarray(q), quantum=1e-4)
    >>> fb(0.0, [0.0, 0.02, 0.0], [0.0, 0.0, 0.0]).round(4).tolist()   # the pose rebuilt from 0.1 mm steps
    [-0.0, 0.0199, 0.0]
    >>> fb.log["lam10"][0].round(4).tolist()
    [0.0231, -0.0115, -0.0115]
    """

    def __init__(self, robot: Robot, controller, *, noise=0.0, quantum=0.0, tau=0.0, seed=None,
                 qd0=(0.0, 0.0, 0.0)):
        if not isinstance(robot, Robot):
            raise TypeError(f"SliderFeedback: robot must be a prp3lib.Robot, got {type(robot).__name__}")
        if not callable(controller):
            raise TypeError("SliderFeedback: controller must be a callable controller(t, q, qd) -> (3,), "
                            f"got {type(controller).__name__}")
        who = "SliderFeedback"
        noise, quantum, tau = (real_number(v, name, who, minimum=0.0) for name, v in
                               (("noise", noise), ("quantum", quantum), ("tau", tau)))
        self.robot, self.controller = robot, controller
        self.noise, self.quantum, self.tau = float(noise), float(quantum), float(tau)
        self.seed, self.qd0 = seed, finite_array(qd0, "qd0", who, shape=(3,))
        self.reset()

    def reset(self):
        """Forget the previous instants (and restart the noise from its seed)."""
        self._rng = np.random.default_rng(self.seed)
        self._last = None
        self.log = {"t": [], "lam10": [], "q": [], "qd": []}

    def measure(self, q):
        """The slider readings (3,) at the true pose ``q``: eq. (10), noise, then the encoder step."""
        from .geometry import leg_geometry
        q = finite_array(q, "q", "SliderFeedback", shape=(3,))
        lam = leg_geometry(self.robot, q.reshape(3, 1)).lam10[0]
        if self.noise > 0.0:
            lam = lam + self._rng.normal(0.0, self.noise, 3)
        if self.quantum > 0.0:
            lam = self.quantum * np.round(lam / self.quantum)
        return lam

    def __call__(self, t, q, qd=None):
        from .direct_kinematics import forward_kinematics
        t = real_number(t, "t", "SliderFeedback")
        if self._last is not None and not t > self._last[0]:
            raise ValueError(f"SliderFeedback is a sampled controller: called at t = {t:.9g} s after "
                             f"t = {self._last[0]:.9g} s; call it once per instant at increasing times "
                             "(simulate(..., control_period=T) or prp3lib.mujoco.run), or reset() it")
        lam = self.measure(q)
        q_hat = forward_kinematics(self.robot, lam).q
        if self._last is None:
            qd_hat = self.qd0.copy()
        else:
            t0, q0, qd0 = self._last
            dt = t - t0
            raw = (q_hat - q0) / dt
            qd_hat = qd0 + dt / (self.tau + dt) * (raw - qd0)
        self._last = (t, q_hat, qd_hat)
        for key, v in zip(("t", "lam10", "q", "qd"), (t, lam, q_hat, qd_hat)):
            self.log[key].append(v)
        return np.asarray(self.controller(t, q_hat, qd_hat), dtype=float)


# ---------------------------------------------------------------- sampling period
def sampled_pd_matrix(kp, kd, period, mass=1.0):
    r"""The one-step matrix :math:`\Phi` of a mass under a PD law sampled with a zero-order hold.

    For :math:`m\ddot e = u`, :math:`u_k = -k_p e_k - k_d \dot e_k` held over
    :math:`[t_k, t_k + T)`, the state :math:`x = (e, \dot e)` obeys
    :math:`x_{k+1} = \Phi x_k`, :math:`\Phi = A - B K` with
    :math:`A = \begin{bmatrix}1 & T\\ 0 & 1\end{bmatrix}`,
    :math:`B = \tfrac1m[T^2/2,\ T]^T`, :math:`K = [k_p,\ k_d]`.

    Parameters
    ----------
    kp, kd : float
        Gains (N/m, N s/m), or (1/s^2, 1/s) with ``mass=1``, as :func:`gains` gives.
    period : float
        Sampling period T (s), > 0.
    mass : float
        The mass m (kg), > 0.

    Returns
    -------
    ndarray (2, 2)

    Notes
    -----
    Beyond the paper: under computed-force control with an exact model each pose
    coordinate's error is such a unit mass (:class:`ComputedForce`), up to terms of
    higher order in T.

    Examples
    --------
    >>> sampled_pd_matrix(400.0, 40.0, 0.01).round(6).tolist()
    [[0.98, 0.008], [-4.0, 0.6]]
    """
    who = "sampled_pd_matrix"
    kp, kd = real_number(kp, "kp", who, minimum=0.0), real_number(kd, "kd", who, minimum=0.0)
    T, m = positive(period, "period", who), positive(mass, "mass", who)
    return np.array([[1.0 - kp * T * T / (2 * m), T - kd * T * T / (2 * m)],
                     [-kp * T / m, 1.0 - kd * T / m]])


def largest_stable_period(kp, kd, mass=1.0):
    r"""The largest sampling period for which the sampled PD loop of :func:`sampled_pd_matrix` is stable (s).

    The characteristic polynomial of :math:`\Phi` is :math:`z^2 + a_1 z + a_0` with
    :math:`a_1 = k_pT^2/(2m) + k_dT/m - 2` and :math:`a_0 = 1 - k_dT/m + k_pT^2/(2m)`.
    Jury's conditions: :math:`P(1) = k_pT^2/m > 0` always; :math:`P(-1) = 4 - 2k_dT/m > 0`,
    so :math:`T < 2m/k_d`; and :math:`a_0 < 1`, so :math:`T < 2k_d/k_p` (the third,
    :math:`a_0 > -1`, fails only beyond the first). Hence

    .. math:: T_{\max} = \min\left(\frac{2m}{k_d},\ \frac{2k_d}{k_p}\right),

    :math:`1/\omega_n` for critical damping (:math:`k_p = m\omega_n^2`, :math:`k_d = 2m\omega_n`).

    Parameters
    ----------
    kp, kd : float
        Gains, > 0.
    mass : float
        The mass m (kg), > 0.

    Notes
    -----
    Beyond the paper: the discrete-time stability of one axis.

    Examples
    --------
    >>> largest_stable_period(*gains(20.0))        # 1 / wn
    0.05
    """
    kp, kd, m = (positive(v, name, "largest_stable_period") for name, v in
                 (("kp", kp), ("kd", kd), ("mass", mass)))
    return min(2.0 * m / kd, 2.0 * kd / kp)


class SamplingStudy:
    """Result of :func:`sampling_study`.

    Attributes
    ----------
    periods : ndarray (K,)
        Sampling periods (s).
    error_G, error_phi : ndarray (K,)
        Largest tracking error of G (m) and of phi (rad) over the motion; ``inf``
        where the simulation stopped (see ``failure``).
    failure : list of str or None
        The error message of a run that left the workspace or met a singularity.
    continuous : tuple of float
        The same two errors under the continuous law.
    t_max : float
        :func:`largest_stable_period` of one axis for the gains.
    """

    __slots__ = ("periods", "error_G", "error_phi", "failure", "continuous", "t_max")


def sampling_study(robot: Robot, traj, periods, wn=20.0, zeta=1.0, *, n=61, law=None):
    r"""Tracking error of computed-force control (or of another law) against its sampling period.

    Parameters
    ----------
    robot : Robot
        The robot, and the controller's (exact) model.
    traj : trajectory
        The planned motion, from its planned initial state, over its duration.
    periods : sequence of float
        Sampling periods (s), each > 0.
    wn, zeta : float
        Bandwidth and damping (:func:`gains`).
    n : int
        Output samples of each simulation.
    law : callable, optional
        ``law()`` returns a fresh controller for each run (default:
        ``ComputedForce(robot, traj, wn, zeta)``); ``t_max`` stays that of one
        axis under the gains of ``wn`` and ``zeta``.

    Returns
    -------
    SamplingStudy

    Notes
    -----
    Beyond the paper: ``simulate(..., control_period=T)`` under :class:`ComputedForce`.

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory
    >>> st = sampling_study(Robot(), CosineTrajectory(y_amp=0.025, duration=0.2), [0.01], n=3)
    >>> bool(st.error_G[0] > st.continuous[0]), st.t_max
    (True, 0.05)
    """
    from .dynamics import simulate
    from .errors import PRP3Error
    if not isinstance(robot, Robot):
        raise TypeError(f"sampling_study: robot must be a prp3lib.Robot, got {type(robot).__name__}")
    periods = np.asarray(periods, dtype=float).reshape(-1)
    t = np.linspace(0.0, traj.duration, n)
    _, q, qd, _ = evaluate_motion(traj, t[:1])
    if law is None:
        def law():
            return ComputedForce(robot, traj, wn, zeta)
    elif not callable(law):
        raise TypeError(f"sampling_study: law must be a callable law() -> controller or None, "
                        f"got {type(law).__name__}")

    def errors(period):
        sim = simulate(robot, law(), t, q[:, 0], qd[:, 0], control_period=period)
        e = np.abs(tracking_error(sim, traj))
        return float(e[:, :2].max()), float(e[:, 2].max())

    out = SamplingStudy()
    out.periods, out.continuous = periods, errors(None)
    out.error_G, out.error_phi = np.empty((2, periods.shape[0]))
    out.failure = []
    for k, T in enumerate(periods.tolist()):
        try:
            out.error_G[k], out.error_phi[k] = errors(T)
            out.failure.append(None)
        except PRP3Error as exc:
            out.error_G[k] = out.error_phi[k] = math.inf
            out.failure.append(str(exc))
    out.t_max = largest_stable_period(*gains(wn, zeta))
    return out


# ---------------------------------------------------------------- a real robot's forces
def model_study(robot: Robot, traj, models, wn=20.0, *, n=61, control_period=None, wrench=None):
    r"""Track a motion on a real robot under computed force with several models of it.

    Parameters
    ----------
    robot : Robot
        The robot simulated, with its force limit, rail friction and payload.
    traj : trajectory
        The planned motion, from its planned initial state, over its duration.
    models : dict
        label -> Robot, the model each :class:`ComputedForce` believes in (the
        nominal :class:`~prp3lib.robot.Robot` () ignores the friction and the
        payload; ``robot`` itself compensates them).
    wn : float
        Bandwidth (rad/s) of :func:`gains`, critically damped.
    n : int
        Output samples.
    control_period, wrench
        As :func:`~prp3lib.dynamics.simulate` takes them.

    Returns
    -------
    dict
        label -> :class:`~prp3lib.dynamics.Simulation` (its ``saturated_time``
        the time each actuator spent at the robot's limit).

    Notes
    -----
    Beyond the paper: eq. (23) of the model in the loop, a real robot's forces
    in the simulated plant.

    Examples
    --------
    >>> from prp3lib import CosineTrajectory
    >>> real = Robot(coulomb=3.0)
    >>> sims = model_study(real, CosineTrajectory(y_amp=0.025, duration=0.3),
    ...                    {"nominal": Robot(), "compensated": real}, n=4)
    >>> e = {k: np.abs(tracking_error(s, CosineTrajectory(y_amp=0.025, duration=0.3))).max()
    ...      for k, s in sims.items()}
    >>> bool(e["compensated"] < 1e-8 < e["nominal"])
    True
    """
    from .dynamics import simulate
    if not isinstance(robot, Robot):
        raise TypeError(f"model_study: robot must be a prp3lib.Robot, got {type(robot).__name__}")
    if not isinstance(models, dict) or not all(isinstance(m, Robot) for m in models.values()):
        raise TypeError("model_study: models must be a dict of label -> prp3lib.Robot")
    n = count(n, "n", "model_study", minimum=2)
    duration = positive(getattr(traj, "duration", None), "traj.duration", "model_study")
    t = np.linspace(0.0, duration, n)
    _, q, qd, _ = evaluate_motion(traj, t[:1])
    return {label: simulate(robot, ComputedForce(model, traj, wn), t, q[:, 0], qd[:, 0],
                            control_period=control_period, wrench=wrench)
            for label, model in models.items()}


class PayloadStudy:
    r"""Result of :func:`payload_study`.

    Attributes
    ----------
    masses : ndarray (K,)
        Payload masses (kg).
    error_G, error_phi : ndarray (K,)
        Largest tracking error of G (m) and of phi (rad) over the motion.
    estimate_G : ndarray (K,)
        The steady error of G at rest at the central configuration that the
        linear estimate gives, :math:`|M_q^{-1}\Delta Q|/\omega_n^2` (m), with
        :math:`\Delta Q` the payload's weight at G (its force and moment).
    """

    __slots__ = ("masses", "error_G", "error_phi", "estimate_G")


def payload_study(robot: Robot, traj, masses, wn=20.0, *, offset=(0.0, 0.0), n=61):
    r"""Tracking error of computed force whose model does not know a payload, against its mass.

    The payload (a point mass at ``offset`` from G in the platform frame) is
    on the simulated robot; the controller's model is ``robot`` without it.

    Parameters
    ----------
    robot : Robot
        The robot without payload (and the model).
    traj : trajectory
        The planned motion.
    masses : sequence of float
        Payload masses (kg), each > 0.
    wn : float
        Bandwidth (rad/s), critically damped.
    offset : 2 floats
        The payload's offset from G in the platform frame (m).
    n : int
        Output samples of each simulation.

    Returns
    -------
    PayloadStudy

    Notes
    -----
    Beyond the paper: the payload enters the true robot's eq. (23) through the
    platform's load; the model misses :math:`m_p(\ddot r_P + g\hat y_0)`.

    Examples
    --------
    >>> from prp3lib import CosineTrajectory
    >>> st = payload_study(Robot(), CosineTrajectory(y_amp=0.025, duration=0.5), [0.5, 1.0], n=6)
    >>> bool(st.error_G[1] > st.error_G[0] > 0)
    True
    """
    from .dynamics import pose_mass_matrix
    masses = np.asarray(masses, dtype=float).reshape(-1)
    if not (np.isfinite(masses).all() and (masses > 0).all()):
        raise ValueError(f"payload_study: masses must be finite and > 0 (kg), got {masses.tolist()}")
    out = PayloadStudy()
    out.masses = masses
    out.error_G, out.error_phi, out.estimate_G = np.empty((3, masses.shape[0]))
    ox = float(offset[0])
    Mq = pose_mass_matrix(robot, [0.0, 0.0, 0.0])[0]
    for k, mp in enumerate(masses.tolist()):
        real = robot.replace(payload_mass=mp, payload_offset=tuple(offset))
        sim = model_study(real, traj, {"nominal": robot}, wn, n=n)["nominal"]
        e = np.abs(tracking_error(sim, traj))
        out.error_G[k] = float(np.hypot(e[:, 0], e[:, 1]).max())
        out.error_phi[k] = float(e[:, 2].max())
        dQ = np.array([0.0, mp * robot.g, mp * robot.g * ox])
        x = np.linalg.solve(Mq, dQ) / wn ** 2
        out.estimate_G[k] = float(np.hypot(x[0], x[1]))
    return out
