r"""The closed loop linearised, continuous and sampled (beyond the paper).

About the plan of a controller at a time *t* (pose :math:`q`, rates :math:`\dot q`,
accelerations :math:`\ddot q`), a small error :math:`\delta = (\delta q, \delta\dot q)` of
the robot under forces :math:`f_{10} + \delta f` obeys

.. math:: \dot\delta = H\delta + B\,\delta f, \qquad
   B = \begin{pmatrix}0\\ M^{-1}\end{pmatrix},

with :math:`H` the open loop's state matrix (:func:`prp3lib.dynamics.state_matrix`,
exact). A controller answers the error with :math:`\delta f = F\delta`
(:func:`feedback_matrix`):

* :class:`~prp3lib.control.ComputedForce` with model :math:`\hat M, \hat b`:
  :math:`F = \big[\partial\hat f/\partial q - \hat M K_p,\ \partial\hat f/\partial\dot q - \hat M K_d\big]`,
  where :math:`\hat f = \hat M\ddot q + \hat b` is the model's inverse dynamics;
* :class:`~prp3lib.control.JointPD`:
  :math:`F = \big[-k_p J^{-1} - k_d\,\partial v_{10}/\partial q,\ -k_d J^{-1}\big]`,
  with :math:`J^{-1} = \partial\lambda_{10}/\partial q` (eq. 14); its feedforward, if
  any, is taken to hold the plan.

The continuous closed loop is :math:`\dot\delta = (H + BF)\delta`
(:func:`closed_loop_matrix`). Sampled with period :math:`T` and a zero-order hold,
:math:`\delta f` is :math:`F\delta_k` over :math:`[t_k, t_k + T)`, and the exact solution
of the linear plant over one period gives :math:`\delta_{k+1} = \Phi\delta_k`,

.. math:: \Phi = e^{HT} + \Gamma F, \qquad \Gamma = \int_0^T e^{Hs}\,ds\,B

(:func:`zoh`, :func:`sampled_loop_matrix`). The loop is stable when the spectral radius
of :math:`\Phi` is below 1 (:func:`spectral_radius`); :func:`stable_period_limit`
bisects the first period where it reaches 1.
"""

from __future__ import annotations

import numpy as np

from .checks import count, positive, real_number, robot_arg
from .control import ComputedForce, JointPD, gains, sampling_study
from .dynamics import actuator_forces, forward_dynamics, mass_matrix, state_matrix
from .engine.derivatives import tangents
from .errors import PRP3Error
from .robot import Robot
from .trajectory import evaluate_motion

__all__ = ["state_matrix_residual", "zoh", "feedback_matrix", "closed_loop_matrix", "sampled_loop_matrix",
           "spectral_radius", "stable_period_limit", "SamplingStability", "sampling_stability"]


def state_matrix_residual(robot: Robot, q, qd=(0.0, 0.0, 0.0), qdd=(0.0, 0.0, 0.0), *, step=1e-6):
    r"""The exact state matrix against central differences of the forward dynamics; (N,) relative differences.

    An independent check of :func:`prp3lib.dynamics.state_matrix`: with the forces
    :math:`f_{10}` that give ``qdd`` at each state held, the accelerations of
    :func:`~prp3lib.dynamics.forward_dynamics` are differenced by ``step`` along
    each of the six state coordinates; the result is the largest difference over
    the largest entry of each sample's matrix.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> bool(state_matrix_residual(Robot(), [0.0, 0.0, 0.0])[0] < 1e-8)
    True
    """
    H = state_matrix(robot, q, qd, qdd)
    step = positive(step, "step", "state_matrix_residual")
    q, qd, qdd = (np.atleast_2d(np.asarray(a, dtype=float)) for a in (q, qd, qdd))
    n = q.shape[0]
    f10 = np.tile(actuator_forces(robot, q, qd, qdd), (12, 1))
    Q, Qd = np.tile(q, (12, 1)), np.tile(qd, (12, 1))
    for k in range(6):
        for s, sign in enumerate((1.0, -1.0)):
            (Q if k < 3 else Qd)[(2 * k + s) * n:(2 * k + s + 1) * n, k % 3] += sign * step
    a = forward_dynamics(robot, Q, Qd, f10).reshape(6, 2, n, 3)
    fd = np.zeros_like(H)
    fd[:, :3, 3:] = np.eye(3)
    fd[:, 3:, :] = np.transpose((a[:, 0] - a[:, 1]) / (2.0 * step), (1, 2, 0))
    return np.abs(H - fd).max(axis=(1, 2)) / np.abs(H).max(axis=(1, 2))


def zoh(H, B, period):
    r"""Exact discretisation of :math:`\dot x = Hx + Bu` with :math:`u` held over one period.

    Returns :math:`(e^{HT},\ \int_0^T e^{Hs}ds\,B)`, both from one matrix
    exponential of the block matrix :math:`\begin{pmatrix}H & B\\ 0 & 0\end{pmatrix}T`
    (``scipy.linalg.expm``).

    Parameters
    ----------
    H : (n, n) array
    B : (n, m) array
    period : float
        T (s), > 0.

    Notes
    -----
    Beyond the paper: the zero-order hold of a linear plant.

    Examples
    --------
    A unit mass: :math:`e^{HT} = [[1, T], [0, 1]]`, :math:`\Gamma = [T^2/2, T]`:

    >>> Ad, G = zoh([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], 0.1)
    >>> Ad.round(12).tolist(), G.round(12).ravel().tolist()
    ([[1.0, 0.1], [0.0, 1.0]], [0.005, 0.1])
    """
    from scipy.linalg import expm
    T = positive(period, "period", "zoh")
    H = np.asarray(H, dtype=float)
    B = np.asarray(B, dtype=float)
    n = H.shape[0]
    if H.shape != (n, n) or B.ndim != 2 or B.shape[0] != n:
        raise ValueError(f"zoh: H must be square (n, n) and B (n, m), got {H.shape} and {B.shape}")
    if not (np.isfinite(H).all() and np.isfinite(B).all()):
        raise ValueError("zoh: H and B must be finite")
    m = B.shape[1]
    big = np.zeros((n + m, n + m))
    big[:n, :n], big[:n, n:] = H * T, B * T
    E = expm(big)
    return E[:n, :n], E[:n, n:]


def _periods(periods, who):
    """Sampling periods as a (K,) float array, each checked finite and > 0 by name."""
    Ts = np.atleast_1d(np.asarray(periods, dtype=object)).ravel().tolist()
    if not Ts:
        raise ValueError(f"{who}: periods is empty; give at least one sampling period (s)")
    return np.array([positive(T, f"periods[{k}]", who) for k, T in enumerate(Ts)], dtype=float)


def _plan(controller, t, who="feedback_matrix"):
    """The checked time and the plan (q, qd, qdd), three (1, 3) arrays, of a controller at t."""
    if not isinstance(controller, (ComputedForce, JointPD)):
        raise TypeError(f"{who}: controller must be a prp3lib.control.ComputedForce or JointPD, "
                        f"got {type(controller).__name__}")
    t = real_number(t, "t", who)
    _, q, qd, qdd = evaluate_motion(controller.traj, [t])
    return t, q.T, qd.T, qdd.T


def _loop(robot, controller, t, who):
    """H (6, 6), B (6, 3) of the robot and F (3, 6) of the controller about its plan at t."""
    robot_arg(robot)
    _, q, qd, qdd = _plan(controller, t, who)
    return (*_plant(robot, q, qd, qdd), _feedback(controller, q, qd, qdd))


def _plant(robot, q, qd, qdd):
    """H (6, 6) and B (6, 3) of the robot about one state."""
    H = state_matrix(robot, q, qd, qdd)[0]
    B = np.zeros((6, 3))
    B[3:] = np.linalg.inv(mass_matrix(robot, q[0]))
    return H, B


def feedback_matrix(controller, t=0.0):
    r"""The controller's answer to a small state error at its plan at time ``t``: :math:`F` (3, 6), :math:`\delta f = F\delta`.

    Parameters
    ----------
    controller : ComputedForce or JointPD
    t : float
        Time of the plan (s).

    Notes
    -----
    Beyond the paper: eq. (23) of the model (computed force) or eq. (10) and (14)
    (joint PD) differentiated along the state.

    Examples
    --------
    A joint PD loop at rest pushes slider A back with ``kp`` times its error, which is
    :math:`J^{-1}` times the pose error:

    >>> from prp3lib import Robot, PoseTrajectory
    >>> pd = JointPD(Robot(), PoseTrajectory([0, 0, 0]), 100.0, 10.0)
    >>> feedback_matrix(pd)[0].round(3).tolist()
    [0.0, -115.47, -10.0, 0.0, -11.547, -1.0]
    """
    return _feedback(controller, *_plan(controller, t, "feedback_matrix")[1:])


def _feedback(controller, q, qd, qdd):
    """F (3, 6) of a controller about the plan state (q, qd, qdd), (1, 3) arrays each."""
    if isinstance(controller, ComputedForce):
        model = controller.model
        tg = tangents(model, q, qd, qdd)
        M = mass_matrix(model, q[0])
        return np.hstack([tg.df10_dq[0] - controller.kp * M, tg.df10_dqd[0] - controller.kd * M])
    tg = tangents(controller.robot, q, qd, qdd)
    kp, kd = controller.kp, controller.kd
    return np.hstack([-kp * tg.dlam10_dq[0] - kd * tg.dv10_dq[0], -kd * tg.dv10_dqd[0]])


def closed_loop_matrix(robot: Robot, controller, t=0.0):
    r"""The continuous closed loop's state matrix :math:`H + BF` (6, 6) about the plan at ``t``.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    Computed force with the exact model cancels the robot's own dynamics: the error of
    each coordinate obeys :math:`\ddot e = -K_p e - K_d\dot e`, whatever the pose:

    >>> from prp3lib import Robot, CosineTrajectory
    >>> ctl = ComputedForce(Robot(), CosineTrajectory(y_amp=0.025), wn=20.0)
    >>> A = closed_loop_matrix(Robot(), ctl, t=1.0)
    >>> A[3:].round(9).tolist()[1]
    [0.0, -400.0, 0.0, 0.0, -40.0, 0.0]
    """
    H, B, F = _loop(robot, controller, t, "closed_loop_matrix")
    return H + B @ F


def sampled_loop_matrix(robot: Robot, controller, period, t=0.0):
    r"""The one-step matrix :math:`\Phi = e^{HT} + \Gamma F` (6, 6) of the sampled closed loop about the plan at ``t``.

    Parameters
    ----------
    robot : Robot
        The robot the controller drives.
    controller : ComputedForce or JointPD
    period : float
        Sampling period T (s), > 0 (the zero-order hold of ``simulate(..., control_period=T)``).
    t : float
        Time of the plan (s).

    Notes
    -----
    Beyond the paper: the linearised robot (eq. 23 differentiated) discretised exactly.

    Examples
    --------
    Without gravity at rest, computed force makes each coordinate the unit mass of
    :func:`prp3lib.control.sampled_pd_matrix`:

    >>> from prp3lib import Robot, PoseTrajectory
    >>> r = Robot(g=0.0)
    >>> Phi = sampled_loop_matrix(r, ComputedForce(r, PoseTrajectory([0, 0, 0]), 20.0), 0.01)
    >>> Phi[np.ix_([1, 4], [1, 4])].round(9).tolist()
    [[0.98, 0.008], [-4.0, 0.6]]
    """
    T = positive(period, "period", "sampled_loop_matrix")
    H, B, F = _loop(robot, controller, t, "sampled_loop_matrix")
    Ad, G = zoh(H, B, T)
    return Ad + G @ F


def spectral_radius(robot: Robot, controller, periods, t=0.0):
    r"""The largest modulus of the eigenvalues of :math:`\Phi` for each period; float or (K,) array.

    Below 1 a small error shrinks from sample to sample; above 1 it grows.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> ctl = ComputedForce(Robot(), PoseTrajectory([0, 0, 0]), 20.0)
    >>> [round(float(r), 3) for r in spectral_radius(Robot(), ctl, [0.01, 0.06])]
    [0.856, 1.572]
    """
    scalar = np.ndim(periods) == 0
    Ts = _periods(periods, "spectral_radius")
    H, B, F = _loop(robot, controller, t, "spectral_radius")
    rho = np.array([_radius(H, B, F, T) for T in Ts.tolist()])
    return float(rho[0]) if scalar else rho


def _radius(H, B, F, T):
    """The spectral radius of Phi = e^(HT) + Gamma F."""
    Ad, G = zoh(H, B, T)
    return float(np.abs(np.linalg.eigvals(Ad + G @ F)).max())


def stable_period_limit(robot: Robot, controller, t=0.0, *, rtol=1e-10):
    r"""The largest sampling period (s) below which the linearised sampled loop is stable.

    The first period at which the spectral radius of :math:`\Phi`
    (:func:`spectral_radius`) reaches 1: periods grow by 5 % from a hundredth of
    the closed loop's fastest time constant until the radius reaches 1, then the
    last step is bisected to ``rtol``.

    Raises
    ------
    PRP3Error
        If the continuous closed loop is itself unstable (no period is stable), or if
        no period up to a thousand time constants is unstable.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    Without gravity at rest, computed force gives the one-axis limit of
    :func:`prp3lib.control.largest_stable_period`, :math:`1/\omega_n`:

    >>> from prp3lib import Robot, PoseTrajectory
    >>> r = Robot(g=0.0)
    >>> round(stable_period_limit(r, ComputedForce(r, PoseTrajectory([0, 0, 0]), 20.0)), 9)
    0.05
    """
    rtol = real_number(rtol, "rtol", "stable_period_limit", minimum=1e-15)
    if rtol >= 0.1:
        raise ValueError(f"stable_period_limit: rtol must be below 0.1, got {rtol}")
    H, B, F = _loop(robot, controller, t, "stable_period_limit")
    w = np.linalg.eigvals(H + B @ F)
    if w.real.max() >= 0.0:
        raise PRP3Error(f"stable_period_limit: the continuous closed loop is not stable (an "
                        f"eigenvalue {w[np.argmax(w.real)]:.4g} 1/s): no sampling period is")

    def rho(T):
        return _radius(H, B, F, T)

    tau = 1.0 / np.abs(w).max()
    lo = 0.01 * tau
    while True:
        hi = lo * 1.05
        if rho(hi) >= 1.0:
            break
        if hi > 1e3 * tau:
            raise PRP3Error(f"stable_period_limit: stable up to {hi:.4g} s, a thousand time "
                            "constants: no limit found")
        lo = hi
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if rho(mid) < 1.0 else (lo, mid)
    return float(0.5 * (lo + hi))


class SamplingStability:
    r"""Result of :func:`sampling_stability`, per law (``"computed force"``, ``"joint PD"``).

    Attributes
    ----------
    periods : ndarray (K,)
        Sampling periods (s) of the simulations.
    grid : ndarray (G,)
        A finer, geometric grid of periods (s) for the spectral radius.
    radius : dict of ndarray (G,)
        Spectral radius of :math:`\Phi` at the start of the plan, on ``grid``.
    t_max : dict of float
        :func:`stable_period_limit` at the start of the plan (s).
    study : dict of :class:`~prp3lib.control.SamplingStudy`
        The tracking errors of the nonlinear sampled simulations.
    """

    __slots__ = ("periods", "grid", "radius", "t_max", "study")


def sampling_stability(robot: Robot, traj, periods, wn=20.0, zeta=1.0, *, n=61, grid=121):
    r"""Spectral radius, stability limit and tracking error against the sampling period, for two laws.

    Computed force with the exact model (:class:`~prp3lib.control.ComputedForce`), and
    :class:`~prp3lib.control.JointPD` with the gains of the same bandwidth for the
    nominal mass ``robot.mass / 3`` per actuator and the planned forces (eq. 23) as
    feedforward. The matrices are those of the plan's start; the errors come from
    ``simulate(..., control_period=T)`` along the whole plan
    (:func:`~prp3lib.control.sampling_study`).

    Parameters
    ----------
    robot : Robot
    traj : trajectory
        The planned motion (its ``duration`` is simulated).
    periods : sequence of float
        Sampling periods (s), each > 0.
    wn, zeta : float
        Bandwidth (rad/s) and damping.
    n : int
        Output samples of each simulation.
    grid : int
        Number of periods of the radius's grid, from half the shortest period to
        twice the longest.

    Returns
    -------
    SamplingStability

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory
    >>> st = sampling_stability(Robot(), CosineTrajectory(y_amp=0.025, duration=0.1), [0.01], n=3)
    >>> sorted(st.t_max), bool(st.radius["joint PD"][0] < 1), st.grid.shape
    (['computed force', 'joint PD'], True, (121,))
    """
    from .virtual_work import inverse_dynamics
    robot_arg(robot)
    periods = _periods(periods, "sampling_stability")
    kp, kd = gains(wn, zeta, mass=robot.mass / 3.0)

    def planned(tk):
        return inverse_dynamics(robot, traj, [tk]).f10[0]

    laws = {"computed force": lambda: ComputedForce(robot, traj, wn, zeta),
            "joint PD": lambda: JointPD(robot, traj, kp, kd, feedforward=planned)}
    out = SamplingStability()
    grid = count(grid, "grid", "sampling_stability", minimum=2)
    out.periods, out.radius, out.t_max, out.study = periods, {}, {}, {}
    out.grid = np.geomspace(0.5 * periods.min(), 2.0 * periods.max(), grid)
    for label, law in laws.items():
        ctl = law()
        out.radius[label] = spectral_radius(robot, ctl, out.grid)
        out.t_max[label] = stable_period_limit(robot, ctl)
        out.study[label] = sampling_study(robot, traj, periods, wn, zeta, n=n, law=law)
    return out
