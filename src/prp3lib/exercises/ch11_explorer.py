"""Checkers for the exercises of chapter 11 (the explorer), book/11-explorer.md.

Examples
--------
>>> from prp3lib.exercises import check
>>> check("explorer-1", 0.05).ok      # upwards: the exercise asks how far down
False
"""

import math

import numpy as np

from ..errors import PRP3Error
from ..robot import Robot
from ..singularities import reach
from . import Exercise, Param, register
from ._motions import N_SAMPLES, vertical

T_MOTION = 3.0
#: The step of the explorer's y* and x* sliders (m), prp3lib.explorer.SLIDERS.
SLIDER_STEP = 0.0025


def _feasible(y_amp, robot=None):
    from ..kinematics import inverse_kinematics
    try:
        inverse_kinematics(robot or Robot(), vertical(y_amp, T_MOTION), np.linspace(0.0, T_MOTION, N_SAMPLES))
    except PRP3Error:
        return False
    return True


def lowest_feasible_y_amp(robot=None, *, step=SLIDER_STEP, limit=-0.1):
    """The most negative slider value y* (a multiple of ``step``) whose vertical motion stays feasible (m)."""
    k = 0
    while -(k + 1) * step >= limit - 1e-12 and _feasible(round(-(k + 1) * step, 10), robot):
        k += 1
    return round(-k * step, 10)


def _f10_at(robot, t=1.5, y_amp=0.025):
    from ..virtual_work import inverse_dynamics
    return inverse_dynamics(robot, vertical(y_amp, T_MOTION), [t]).f10[0]


def _slider_below(exact):
    """The last slider value below ``exact``; NaN when it is within 1.1 % of it (the answer would pass)."""
    below = math.floor(exact / SLIDER_STEP) * SLIDER_STEP
    return below if exact - below > 0.011 * abs(exact) else float("nan")


register(Exercise(
    label="explorer-1",
    reference=lambda l0: lowest_feasible_y_amp(Robot(l0=l0)),
    unit="m",
    resolution=SLIDER_STEP,
    params={"l0": Param(0.20, 0.36, 0.30, 0.0002, "the robot's size l0 (m)")},
    hint=("Keep x* = 0, phi* = 0 and the cosine law; lower y* step by step until the message "
          "reports a workspace exit, and give the last value without a message."),
    mistakes=[
        (lambda l0: lowest_feasible_y_amp(Robot(l0=l0)) - SLIDER_STEP,
         "At that value the explorer reports a workspace exit: give the last value without a message."),
        (lambda l0: 2 * lowest_feasible_y_amp(Robot(l0=l0)),
         "That is where G ends up (2 y*): the law of eq. (4) ends at twice the amplitude. "
         "Give the amplitude y*."),
        (lambda l0: -lowest_feasible_y_amp(Robot(l0=l0)),
         "That is upwards; the exercise asks how far down (y* < 0)."),
    ],
))

register(Exercise(
    label="explorer-2",
    reference=lambda m3: _f10_at(Robot(m3=m3)),
    unit="N",
    params={"m3": Param(4.0, 8.0, 6.0, 0.002, "the platform's mass m3 (kg)")},
    hint=("Set the platform mass of the statement (the other sliders at their defaults: "
          "y* = 0.025 m, 3 s), put the time cursor at t = 1.5 s and read f10 of legs A, B and C."),
    mistakes=[
        (lambda m3: _f10_at(Robot()), "Those are the forces of the default robot (m3 = 3 kg): "
                                      "set the platform mass first."),
        (lambda m3: m3 / 3.0 * _f10_at(Robot()), "Scaling the default forces by the mass ratio "
                                                 "scales the sliders' and collars' shares too; they "
                                                 "keep their masses."),
    ],
))

register(Exercise(
    label="explorer-3",
    reference=lambda l0: reach(Robot(l0=l0), (1.0, 0.0), 0.0) / 2,
    unit="m",
    params={"l0": Param(0.20, 0.40, 0.30, 0.0002, "the robot's size l0 (m)")},
    hint=("At phi = 0 the workspace of G is the platform's own triangle (chapter 3); the motion "
          "ends at twice its amplitude. Find where the line y = 0 leaves the triangle."),
    mistakes=[
        (lambda l0: reach(Robot(l0=l0), (1.0, 0.0), 0.0),
         "That is where G ends up (2 x*), on the edge of the workspace; give the amplitude x*."),
        (lambda l0: _slider_below(reach(Robot(l0=l0), (1.0, 0.0), 0.0) / 2),
         "That is the last feasible value of the slider (steps of 0.0025 m); the exact limit lies "
         "between two steps."),
        (lambda l0: l0 / 4,
         "You used the perpendicular distance l0/2 from O to an edge of the triangle; along x0 "
         "the edge is farther."),
    ],
))

register(Exercise(label="explorer-4", kind="written"))
