"""Checkers for the exercises of chapter 10 (validation: energy, finite differences, other routes)."""

import math

import numpy as np

from ..robot import Robot
from ..trajectory import CosineTrajectory
from . import Exercise, register

#: The general motion of the exercises: a translation and a rotation together.
COMBINED = dict(x_amp=0.02, y_amp=0.025, phi_amp=math.pi / 12, duration=3.0)


def _total_power(t=1.0):
    from ..virtual_work import inverse_dynamics
    return float(inverse_dynamics(Robot(), CosineTrajectory(**COMBINED), [t]).p10.sum())


def _forward_difference(t=1.0, h=1e-3):
    from ..kinematics import inverse_kinematics
    from ..crosschecks import energy
    r, traj = Robot(), CosineTrajectory(**COMBINED)
    e = energy(r, inverse_kinematics(r, traj, [t, t + h]))
    return float((e[1] - e[0]) / h)


def _step_ratio():
    from ..crosschecks import fd_step_study
    err = fd_step_study(Robot(), CosineTrajectory(phi_amp=math.pi / 12), np.linspace(0.1, 2.9, 29),
                        [1e-2, 5e-3], quantity="v10")
    return float(err[0, 0] / err[1, 0])


def _missing_j2_residual(collars=3):
    from ..crosschecks import power_balance_residual
    from ..virtual_work import inverse_dynamics
    r = Robot()
    dyn = inverse_dynamics(r, CosineTrajectory(phi_amp=math.pi / 12), np.linspace(0.0, 3.0, 301))
    k = dyn.kin
    return float(np.abs(power_balance_residual(r, dyn) + collars * r.J2 * k.qd[2] * k.qdd[2]).max())


register(Exercise(
    label="validation-1",
    reference=_total_power,
    unit="W",
    rtol=1e-5,
    hint="Use (E(t + h) - E(t - h)) / (2 h) with E = crosschecks.energy(robot, kin) at t = 1 s +- 1e-3 s.",
    mistakes=[
        (_forward_difference,
         "That is a forward difference (E(t + h) - E(t)) / h: its error is O(h), "
         "too large here. Use the central difference."),
    ],
))

register(Exercise(
    label="validation-2",
    reference=_step_ratio,
    unit="",
    rtol=1e-2,
    hint="Compute crosschecks.fd_step_study(...) for h = 1e-2 and 5e-3 s and divide leg A's two errors.",
    mistakes=[
        (lambda: 2.0,
         "A ratio of 2 is the behaviour of a first-order (one-sided) difference; the central "
         "difference is second order."),
        (lambda: 0.25, "You divided the small error by the large one: give error(h) / error(h/2)."),
    ],
))

register(Exercise(
    label="validation-3",
    reference=_missing_j2_residual,
    unit="W",
    rtol=1e-3,
    hint="The residual of the balance without the term is max |3 J2 phi' phi''| over the motion.",
    mistakes=[
        (lambda: _missing_j2_residual(collars=1),
         "That is one collar's term; the robot has three collars, all turning with the platform."),
    ],
))
