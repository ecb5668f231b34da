# Kept whole (over 600 lines): the residuals of chapter 10, every route against the model.
r"""Residuals that show why the library's numbers can be trusted (chapter 10).

Each function compares a result of ``prp3lib`` with a quantity obtained by
another route and returns the difference, so that a plot on a log scale
(:func:`prp3lib.plotting.plot_residual`) shows how close the two are:

* **energy**: with frictionless joints the actuators' total power equals the
  rate of change of the kinetic plus potential energy of the seven bodies,
  :math:`\sum_i p_{10}^i = \dot E` (:func:`power_balance_residual`,
  :func:`energy_fd_residual`); over a rest-to-rest motion the work done equals
  the change of potential energy (:func:`work_done`, :func:`heights`);
* **finite differences** of positions against velocities and of velocities
  against accelerations (:func:`fd_velocity_residual`,
  :func:`fd_acceleration_residual`, :func:`fd_step_study`);
* **another solver**: the Newton-Euler balance of all bodies
  (:func:`newton_euler_residual`) and the matrix route of eq. (19)-(25)
  (:func:`route_residual`).

The bodies and their motions (see :mod:`prp3lib.robot`): the slider and the
collar of leg *i* both translate with :math:`A_1`, velocity
:math:`v_{10}^i e_i`; the collar also turns with :math:`\dot\phi` (inertia
``J2`` about its mass centre :math:`A_2`); the platform moves with
:math:`\vec v_G` and turns with :math:`\dot\phi` (inertia ``J3`` about G).
Gravity acts along :math:`-y_0`.

Every residual is returned as an array of the same shape as the quantity it
checks, (N,) or (N, 3) with one column a leg.
"""

from __future__ import annotations

import numpy as np

from .checks import checked as _checked
from .kinematics import inverse_kinematics
from .robot import E_RAIL, SQRT3, Robot
from .checks import real_array as _real_array
from .trajectory import as_time, evaluate_motion
from .virtual_work import inverse_dynamics

__all__ = ["heights", "kinetic_energy", "potential_energy", "energy", "energy_rate",
           "power_balance_residual", "energy_fd_residual", "work_done",
           "fd_velocity_residual", "fd_acceleration_residual", "fd_step_study",
           "newton_euler_residual", "route_residual", "QuasiStatic", "peak_values", "max_abs",
           "with_floor"]

#: Quantities compared between solvers, in this order.
FORCES = ("f10", "p10", "f21y", "f21z")


def _check_robot(robot, result=None):
    """TypeError for a robot that is not a Robot; ValueError if ``result`` was computed for another."""
    if not isinstance(robot, Robot):
        raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")
    if result is None:
        return
    own = getattr(result, "robot", None)
    if own is None:
        own = getattr(getattr(result, "kin", None), "robot", None)
    if isinstance(own, Robot) and own is not robot and own != robot:
        raise ValueError(f"the {type(result).__name__} was computed for another robot ({own}), "
                         f"not {robot}: a residual needs the robot of the result")


def _paper_robot(robot):
    """ValueError for a robot with a payload or rail friction: the energy routes are the paper's robot's."""
    if robot.has_payload or robot.has_friction:
        raise ValueError(f"the energy routes are the paper's robot's (seven bodies, frictionless "
                         f"rails), not {robot}: a payload or rail friction is not in them")


def _check_step(h):
    if isinstance(h, bool) or not isinstance(h, (int, float, np.integer, np.floating)):
        raise TypeError(f"h must be a real number, got {type(h).__name__}")
    h = float(h)
    if not (np.isfinite(h) and h > 0.0):
        raise ValueError(f"h must be a finite step > 0 s, got {h}")
    return h


@_checked
def heights(robot: Robot, kin):
    r"""Heights (m) of the joints :math:`A_1, B_1, C_1` and of the platform centre G.

    The slider and the collar of a leg have their mass centres at :math:`A_1`
    (:math:`= A_2`), so column *i* is the height of both; the last column is
    :math:`y_0^G`.

    Parameters
    ----------
    robot : Robot
    kin : Kinematics
        From :func:`~prp3lib.kinematics.inverse_kinematics`.

    Returns
    -------
    ndarray, shape (N, 4)
        :math:`y` of :math:`A_1, B_1, C_1` and of G.

    Notes
    -----
    :math:`A_1 = A_0 + (l_0/\sqrt3 + \lambda_{10}) e_i`, the first term of the
    loop of eq. (8)-(9).

    Examples
    --------
    A vertical translation by 5 cm lifts slider A by the full 5 cm, leaves
    slider B (on the horizontal rail) where it is and lifts slider C by half:

    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [0.0, 3.0])
    >>> h = heights(Robot(), kin)
    >>> (h[-1] - h[0]).round(6).tolist()
    [0.05, 0.0, 0.025, 0.05]
    """
    _check_robot(robot, kin)
    s = robot.l0 / SQRT3 + np.asarray(kin.lam10, dtype=float)
    y = robot.r00[:, 1] + s * E_RAIL[:, 1]
    return np.column_stack([y, kin.q[1]])


@_checked
def kinetic_energy(robot: Robot, kin):
    r"""Kinetic energy of the seven moving bodies (J) along the motion, (N,).

    .. math::

       T = \tfrac12 (m_1 + m_2) \sum_i (v_{10}^i)^2 + \tfrac12 (3 J_2 + J_3)\dot\phi^2
           + \tfrac12 m_3 |\vec v_G|^2 .

    Notes
    -----
    Body velocities from eq. (12)-(14): the sliders and collars translate with
    :math:`v_{10} e_i`, collars and platform turn with :math:`\omega_{21} = \dot\phi`.

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0], qd=[0.0, 0.1, 0.0]), [0.0])
    >>> round(float(kinetic_energy(Robot(), kin)[0]), 6)   # 1.75 (0.02) / 2 + 3 (0.01) / 2, by hand
    0.0325
    """
    _check_robot(robot, kin)
    _paper_robot(robot)
    mleg = robot.m1 + robot.m2
    w = kin.qd[2]
    return (0.5 * mleg * (np.asarray(kin.v10) ** 2).sum(axis=1)
            + 0.5 * (3.0 * robot.J2 + robot.J3) * w * w
            + 0.5 * robot.m3 * (kin.qd[0] ** 2 + kin.qd[1] ** 2))


@_checked
def potential_energy(robot: Robot, kin):
    r"""Potential energy of the seven bodies in the weight field (J), (N,).

    :math:`V = g\,[(m_1 + m_2)\sum_i y_{A_1^i} + m_3\, y_0^G]`, zero at the
    central configuration (the heights of :math:`A_1, B_1, C_1` there are
    :math:`-l_0/2, l_0/2, 0`).

    Notes
    -----
    Heights from :func:`heights` (eq. 8-9); gravity along :math:`-y_0` as in
    the weight wrenches of eq. (19).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> abs(float(potential_energy(Robot(), kin)[0])) < 1e-12
    True
    """
    _paper_robot(robot)
    h = heights(robot, kin)
    return robot.g * ((robot.m1 + robot.m2) * h[:, :3].sum(axis=1) + robot.m3 * h[:, 3])


@_checked
def energy(robot: Robot, kin):
    r"""Total mechanical energy :math:`E = T + V` of the robot (J), (N,).

    Notes
    -----
    :func:`kinetic_energy` plus :func:`potential_energy`; velocities of eq. (12)-(14).

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [0.0, 3.0])
    >>> energy(Robot(), kin).round(4).tolist()   # at rest at both ends: only V changes
    [0.0, 2.759]
    """
    return kinetic_energy(robot, kin) + potential_energy(robot, kin)


@_checked
def energy_rate(robot: Robot, kin):
    r"""Time derivative :math:`\dot E` of the total energy (W), from velocities and accelerations, (N,).

    .. math::

       \dot E = (m_1 + m_2)\sum_i v_{10}^i(\gamma_{10}^i + g \sin\alpha_i)
          + (3J_2 + J_3)\dot\phi\ddot\phi + m_3(\vec v_G\cdot\vec a_G + g\,\dot y_0^G).

    Notes
    -----
    Velocities of eq. (14) and accelerations of eq. (17)-(18).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0], qd=[0.0, 0.1, 0.0]), [0.0])
    >>> round(float(energy_rate(Robot(), kin)[0]), 5)   # g (1.75 (0.1 + 0.05) + 3 (0.1)), by hand
    5.51813
    """
    _check_robot(robot, kin)
    _paper_robot(robot)
    mleg = robot.m1 + robot.m2
    v, gam = np.asarray(kin.v10), np.asarray(kin.gamma10)
    w, eps = kin.qd[2], kin.qdd[2]
    legs = mleg * (v * (gam + robot.g * E_RAIL[:, 1])).sum(axis=1)
    plat = robot.m3 * (kin.qd[0] * kin.qdd[0] + kin.qd[1] * (kin.qdd[1] + robot.g))
    return legs + (3.0 * robot.J2 + robot.J3) * w * eps + plat


@_checked
def power_balance_residual(robot: Robot, dyn):
    r"""Power balance :math:`\sum_i p_{10}^i - \dot E` (W), (N,).

    The joints are frictionless and no external force acts but the weights,
    so the power delivered by the three actuators must equal the rate of
    change of the robot's energy (:func:`energy_rate`). The balance is an
    independent check of the forces: it uses only the bodies' motions.

    Parameters
    ----------
    robot : Robot
    dyn : Dynamics
        From :func:`~prp3lib.virtual_work.inverse_dynamics` (its ``kin`` is used).

    Notes
    -----
    Powers :math:`p_{10} = f_{10} v_{10}` with the forces of eq. (23).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory, inverse_dynamics
    >>> dyn = inverse_dynamics(Robot(), CosineTrajectory(x_amp=0.02, phi_amp=0.2), np.linspace(0, 3, 31))
    >>> float(np.abs(power_balance_residual(Robot(), dyn)).max()) < 1e-12
    True
    """
    _check_robot(robot, dyn)
    _paper_robot(robot)
    if not hasattr(dyn, "kin"):
        raise TypeError("power_balance_residual: dyn must be a Dynamics (a result of "
                        f"prp3lib.inverse_dynamics), got {type(dyn).__name__}")
    return np.asarray(dyn.p10).sum(axis=1) - energy_rate(robot, dyn.kin)


@_checked
def energy_fd_residual(robot: Robot, traj, t, h=1e-4):
    r"""Power balance with :math:`\dot E` by a central difference of :math:`E(t)` (W), (N,).

    :math:`\sum_i p_{10}^i(t) - [E(t+h) - E(t-h)]/(2h)`; the difference has a
    truncation error :math:`O(h^2)` and a rounding error :math:`O(\epsilon E/h)`.

    Parameters
    ----------
    robot : Robot
    traj : trajectory
    t : array_like, 1-D
        Times (s); ``t - h`` and ``t + h`` must stay in the workspace.
    h : float
        Time step (s), > 0.

    Notes
    -----
    Energy from the velocities of eq. (14); powers from eq. (23).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory
    >>> r = energy_fd_residual(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0.5, 2.5, 5))
    >>> float(np.abs(r).max()) < 1e-8
    True
    """
    _check_robot(robot)
    h = _check_step(h)
    t = as_time(t)
    p = inverse_dynamics(robot, traj, t).p10.sum(axis=1)
    e_plus = energy(robot, inverse_kinematics(robot, traj, t + h))
    e_minus = energy(robot, inverse_kinematics(robot, traj, t - h))
    return p - (e_plus - e_minus) / (2.0 * h)


@_checked
def work_done(dyn):
    r"""Work delivered by the three actuators, :math:`W = \int \sum_i p_{10}^i\,dt` (J).

    Composite Simpson rule on uniform samples with an odd count (error
    :math:`O(h^4)`), otherwise the trapezoidal rule (:math:`O(h^2)`).

    Parameters
    ----------
    dyn : Dynamics

    Returns
    -------
    float

    Notes
    -----
    Powers of eq. (23). Over a motion that starts and ends at rest,
    :math:`W = \Delta V` (see :func:`potential_energy`).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory, inverse_dynamics
    >>> dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 301))
    >>> round(work_done(dyn), 5)   # = Delta V = g (1.75 (0.05 + 0 + 0.025) + 3 (0.05))
    2.75906
    """
    t = np.asarray(dyn.t, dtype=float)
    p = np.asarray(dyn.p10, dtype=float).sum(axis=1)
    if t.shape[0] < 2:
        return 0.0
    dt = np.diff(t)
    if t.shape[0] % 2 == 1 and t.shape[0] >= 3 and np.allclose(dt, dt[0], rtol=1e-9, atol=0.0):
        h = dt[0]
        return float(h / 3.0 * (p[0] + p[-1] + 4.0 * p[1:-1:2].sum() + 2.0 * p[2:-1:2].sum()))
    return float(np.sum(0.5 * (p[1:] + p[:-1]) * dt))


def _central(f, t, h):
    """Central difference of the attributes of f(t) (a dict of arrays)."""
    plus, minus = f(t + h), f(t - h)
    return {k: (plus[k] - minus[k]) / (2.0 * h) for k in plus}


def _fd_residual(robot, traj, t, h, rates):
    """Central differences (step ``h``) of the kinematics' ``rates[name]`` minus its ``name``.

    ``rates`` maps a rate (``"v10"``) to the quantity it is the derivative of
    (``"lam10"``); returns ``{rate: residual}``, (N, 3) each.
    """
    _check_robot(robot)
    h = _check_step(h)
    t = as_time(t)

    def values(tt):
        k = inverse_kinematics(robot, traj, tt)
        return {name: np.array(getattr(k, of)) for name, of in rates.items()}

    fd = _central(values, t, h)
    k = inverse_kinematics(robot, traj, t)
    return {name: fd[name] - getattr(k, name) for name in rates}


@_checked
def fd_velocity_residual(robot: Robot, traj, t, h=1e-5):
    r"""Central differences of the joint positions minus the joint velocities, (N, 3) each.

    Returns a dict with ``"v10"`` (m/s): :math:`[\lambda_{10}(t+h) - \lambda_{10}(t-h)]/2h - v_{10}(t)`;
    ``"v32"`` likewise for :math:`\lambda_{32}`; ``"omega21"`` (rad/s) for
    :math:`\varphi_{21}`.

    Parameters
    ----------
    robot : Robot
    traj : trajectory
    t : array_like, 1-D
        Times (s).
    h : float
        Step (s), > 0. The residual falls as :math:`h^2` until rounding,
        :math:`\epsilon\lambda/h`, takes over (see :func:`fd_step_study`).

    Notes
    -----
    Checks the velocities of eq. (14) (and eq. 12) against the positions of eq. (10).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory
    >>> r = fd_velocity_residual(Robot(), CosineTrajectory(x_amp=0.02, phi_amp=0.2), [0.4, 1.7])
    >>> sorted(r), bool(max(np.abs(v).max() for v in r.values()) < 1e-9)
    (['omega21', 'v10', 'v32'], True)
    """
    return _fd_residual(robot, traj, t, h, {"v10": "lam10", "v32": "lam32", "omega21": "phi21"})


@_checked
def fd_acceleration_residual(robot: Robot, traj, t, h=1e-5):
    r"""Central differences of the joint velocities minus the joint accelerations, (N, 3) each.

    Returns a dict with ``"gamma10"``, ``"gamma32"`` (m/s^2) and ``"eps21"`` (rad/s^2).

    Parameters
    ----------
    robot : Robot
    traj : trajectory
    t : array_like, 1-D
    h : float
        Step (s), > 0.

    Notes
    -----
    Checks the accelerations of eq. (17)-(18) against the velocities of eq. (14).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory
    >>> r = fd_acceleration_residual(Robot(), CosineTrajectory(y_amp=0.02, phi_amp=-0.2), [0.4, 1.7])
    >>> bool(max(np.abs(v).max() for v in r.values()) < 1e-8)
    True
    """
    return _fd_residual(robot, traj, t, h, {"gamma10": "v10", "gamma32": "v32", "eps21": "omega21"})


@_checked
def fd_step_study(robot: Robot, traj, t, steps, quantity="v10"):
    r"""Largest finite-difference residual per leg for each step ``h``, (len(steps), 3).

    Parameters
    ----------
    robot : Robot
    traj : trajectory
    t : array_like, 1-D
    steps : sequence of float
        The steps h (s).
    quantity : str
        A key of :func:`fd_velocity_residual` (``"v10"``, ``"v32"``,
        ``"omega21"``) or of :func:`fd_acceleration_residual` (``"gamma10"``,
        ``"gamma32"``, ``"eps21"``).

    Returns
    -------
    ndarray
        ``max_t |residual|`` per leg (columns A, B, C) for each step.

    Notes
    -----
    For a correct derivative the residual of a central difference falls as
    :math:`h^2` (a slope 2 on a log-log plot); a wrong derivative leaves a
    floor that no step removes. Eq. (14) and (17).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory
    >>> e = fd_step_study(Robot(), CosineTrajectory(phi_amp=0.2), [0.5, 1.0], [1e-2, 5e-3])
    >>> round(float(e[0, 0] / e[1, 0]), 1)   # halving h divides the error by 4
    4.0
    """
    vel_keys = ("v10", "v32", "omega21")
    acc_keys = ("gamma10", "gamma32", "eps21")
    if quantity not in vel_keys + acc_keys:
        raise ValueError(f"quantity must be one of {vel_keys + acc_keys}, got {quantity!r}")
    fn = fd_velocity_residual if quantity in vel_keys else fd_acceleration_residual
    return np.array([np.abs(fn(robot, traj, t, h)[quantity]).max(axis=0) for h in steps])


@_checked
def newton_euler_residual(robot: Robot, traj, t, *, dyn=None):
    r"""Virtual work minus Newton-Euler: differences of ``f10, p10, f21y, f21z``, (N, 3) each.

    :func:`prp3lib.newton_euler.newton_euler` writes the force and moment
    balance of all seven bodies with all 21 joint reactions as unknowns and
    computes its own leg kinematics; it shares nothing with
    :func:`~prp3lib.virtual_work.inverse_dynamics` but the robot and the motion.

    Parameters
    ----------
    robot : Robot
    traj : trajectory
    t : array_like, 1-D
    dyn : Dynamics, optional
        A virtual-work result for the same robot, motion and times.

    Returns
    -------
    dict of str to ndarray
        Keys ``"f10"`` (N), ``"p10"`` (W), ``"f21y"``, ``"f21z"`` (N).

    Notes
    -----
    Eq. (23)-(25) against the Newton-Euler equations of the bodies.

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory
    >>> r = newton_euler_residual(Robot(), CosineTrajectory(y_amp=0.025, phi_amp=0.2), np.linspace(0, 3, 7))
    >>> bool(max(np.abs(v).max() for v in r.values()) < 1e-12)
    True
    """
    from .newton_euler import newton_euler
    _check_robot(robot, dyn)
    t = as_time(t)
    if dyn is None:
        dyn = inverse_dynamics(robot, traj, t)
    elif not (hasattr(dyn, "kin") and all(hasattr(dyn, k) for k in FORCES)):
        raise TypeError("newton_euler_residual: dyn must be a Dynamics (a result of "
                        f"prp3lib.inverse_dynamics), got {type(dyn).__name__}")
    elif np.shape(dyn.t) != t.shape or not np.array_equal(dyn.t, t):
        raise ValueError("newton_euler_residual: dyn was computed at other times than t")
    ne = newton_euler(robot, traj, t)
    return {k: np.asarray(getattr(dyn, k)) - np.asarray(getattr(ne, k)) for k in FORCES}


@_checked
def route_residual(robot: Robot, traj, t):
    r"""Planar route minus matrix route of :func:`~prp3lib.virtual_work.inverse_dynamics`, (N, 3) each.

    The default ``method="planar"`` evaluates eq. (19)-(25) with component
    arrays; ``method="matrix"`` with the paper's 3x3 matrix recursions.

    Returns
    -------
    dict of str to ndarray
        Keys ``"f10"``, ``"p10"``, ``"f21y"``, ``"f21z"``.

    Notes
    -----
    Eq. (19)-(25), two implementations.

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory
    >>> r = route_residual(Robot(), CosineTrajectory(x_amp=-0.01, phi_amp=0.3), [0.5, 2.0])
    >>> bool(max(np.abs(v).max() for v in r.values()) < 1e-12)
    True
    """
    _check_robot(robot)
    t = as_time(t)
    kin = inverse_kinematics(robot, traj, t)
    a = inverse_dynamics(robot, traj, t, kin=kin, method="planar")
    b = inverse_dynamics(robot, traj, t, kin=kin, method="matrix")
    return {k: np.asarray(getattr(a, k)) - np.asarray(getattr(b, k)) for k in FORCES}


class QuasiStatic:
    r"""The poses of a motion with zero velocity and acceleration (a trajectory).

    ``inverse_dynamics(robot, QuasiStatic(traj), t)`` gives the forces that
    hold the robot still at each pose of ``traj``; subtracting them from the
    dynamic forces isolates the effect of inertia.

    Parameters
    ----------
    traj : trajectory

    Notes
    -----
    With :math:`\dot q = \ddot q = 0`, eq. (20) vanishes and eq. (23)-(25)
    reduce to the statics of the weights, eq. (19).

    Examples
    --------
    >>> from prp3lib import CosineTrajectory
    >>> q, qd, qdd = QuasiStatic(CosineTrajectory(y_amp=0.025)).evaluate([1.5])
    >>> q[:, 0].round(4).tolist(), float(abs(qd).max() + abs(qdd).max())
    ([0.0, 0.025, 0.0], 0.0)
    """

    def __init__(self, traj):
        self.traj = traj
        self.duration = getattr(traj, "duration", None)

    def evaluate(self, t):
        """Pose of the wrapped motion at ``t``, with zero rates; (q, qd, qdd), each (3, len(t))."""
        _, q, _, _ = evaluate_motion(self.traj, t)
        z = np.zeros_like(q)
        return q, z, z.copy()

    def __repr__(self):
        return f"QuasiStatic({self.traj!r})"


@_checked
def peak_values(dyn):
    r"""Largest magnitudes over the motion, per leg: ``{"p10": (3,), "f21y": (3,), "f21z": (3,), "f10": (3,)}``.

    Notes
    -----
    Of the outputs of eq. (23)-(25).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory, inverse_dynamics
    >>> dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 301))
    >>> peak_values(dyn)["p10"].round(3).tolist()
    [0.921, 0.151, 0.375]
    """
    return {k: np.abs(np.asarray(getattr(dyn, k))).max(axis=0) for k in ("p10", "f21y", "f21z", "f10")}


def max_abs(residuals):
    r"""Largest magnitude of each residual in a dict (or of one array), as floats.

    Examples
    --------
    >>> import numpy as np
    >>> max_abs({"a": np.array([1e-15, -3e-15]), "b": np.zeros(2)})
    {'a': 3e-15, 'b': 0.0}
    >>> max_abs(np.array([-2.0, 1.0]))
    2.0
    """
    if isinstance(residuals, dict):
        return {k: _max_abs(v, f"residual {k!r}") for k, v in residuals.items()}
    return _max_abs(residuals, "residual")


def _max_abs(v, what):
    arr = _real_array(v, f"max_abs: {what}")
    if arr.size == 0:
        raise ValueError(f"max_abs: {what} is empty, it has no largest magnitude")
    return float(np.abs(arr).max())


@_checked
def with_floor(residual, floor):
    r"""Magnitudes of a residual raised to at least ``floor``, for a readable log plot.

    Two exact routes often agree to the last bit, so many samples of a residual
    are exactly 0, which a log axis cannot show. Drawn at ``floor`` (say a
    thousandth of the round-off of the quantity checked), they form a visible
    baseline instead of stretching the axis down to the smallest float.

    Parameters
    ----------
    residual : array_like
    floor : float
        > 0, in the unit of the residual.

    Returns
    -------
    ndarray
        ``max(|residual|, floor)``, same shape.

    Notes
    -----
    A display helper for the residuals of this module (eq. 14-25).

    Examples
    --------
    >>> import numpy as np
    >>> with_floor(np.array([0.0, -3e-15, 1e-20]), 1e-17).tolist()
    [1e-17, 3e-15, 1e-17]
    """
    floor = float(floor)
    if not (np.isfinite(floor) and floor > 0.0):
        raise ValueError(f"floor must be a finite number > 0, got {floor}")
    return np.maximum(np.abs(np.asarray(residual, dtype=float)), floor)
