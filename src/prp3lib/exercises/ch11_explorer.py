"""Checkers for the exercises of chapter 11 (the explorer)."""

import numpy as np

from ..errors import PRP3Error
from ..robot import Robot
from ..trajectory import CosineTrajectory
from . import Exercise, register

T_MOTION = 3.0
N = 301              # the explorer's time samples


def _feasible(y_amp, robot=None):
    from ..kinematics import inverse_kinematics
    try:
        inverse_kinematics(robot or Robot(), CosineTrajectory(y_amp=y_amp, duration=T_MOTION),
                           np.linspace(0.0, T_MOTION, N))
    except PRP3Error:
        return False
    return True


def lowest_feasible_y_amp(robot=None, *, start=-0.3, iterations=60):
    """The most negative amplitude y* of a vertical motion that stays in the workspace (m), by bisection."""
    lo, hi = start, 0.0               # lo infeasible, hi feasible
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if _feasible(mid, robot):
            hi = mid
        else:
            lo = mid
    return hi


def _f10_at(robot, t=1.5, y_amp=0.025):
    from ..virtual_work import inverse_dynamics
    return inverse_dynamics(robot, CosineTrajectory(y_amp=y_amp, duration=T_MOTION), [t]).f10[0]


register(Exercise(
    label="explorer-1",
    reference=lowest_feasible_y_amp,
    unit="m",
    rtol=0.0,
    atol=0.0026,          # one step of the explorer's y* slider (0.0025 m)
    hint=("Keep x* = 0, phi* = 0 and the cosine law; lower y* step by step until the message "
          "reports a workspace exit, and give the last value without a message. At the limit, slider "
          "A reaches the vertex A0 just as collar B reaches the end of its platform edge."),
    mistakes=[
        (lambda: -0.15, "That is where G ends up (2 y*): the law of eq. (4) ends at twice the "
                        "amplitude. Give the amplitude y*."),
        (lambda: 0.15, "That is the upward limit; the exercise asks for the downward one (y* < 0)."),
    ],
))

register(Exercise(
    label="explorer-2",
    reference=lambda: _f10_at(Robot(m3=6.0)),
    unit="N",
    rtol=1e-3,
    hint=("Set m3 = 6 kg (the other sliders at their defaults: y* = 0.025 m, 3 s), put the time "
          "cursor at t = 1.5 s and read f10 of legs A, B and C in the table; answer the three values."),
    mistakes=[
        (lambda: _f10_at(Robot()), "Those are the forces of the default robot (m3 = 3 kg): "
                                   "set the platform mass to 6 kg first."),
        (lambda: 2.0 * _f10_at(Robot()), "Doubling the platform does not double the forces: the "
                                         "sliders and collars keep their masses."),
    ],
))
