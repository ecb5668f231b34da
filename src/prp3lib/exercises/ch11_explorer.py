"""Checkers for the exercises of chapter 11 (the explorer), book/11-explorer.md.

Examples
--------
>>> from prp3lib.exercises import check
>>> check("explorer-1", [0.05, -0.05]).ok      # the two limits swapped
False
"""

import math

import numpy as np

from ..errors import PRP3Error
from ..robot import Robot
from ..singularities import reach
from . import Exercise, Param, register
from ..trajectory import CosineTrajectory
from ._motions import N_SAMPLES, vertical

T_MOTION = 3.0
#: The step of the explorer's y* and x* sliders (m), prp3lib.explorer.SLIDERS.
SLIDER_STEP = 0.0025


def _feasible(y_amp, phi_amp, robot):
    from ..kinematics import inverse_kinematics
    traj = CosineTrajectory(y_amp=y_amp, phi_amp=phi_amp, duration=T_MOTION)
    try:
        inverse_kinematics(robot, traj, np.linspace(0.0, T_MOTION, N_SAMPLES))
    except PRP3Error:
        return False
    return True


def feasible_y_range(robot=None, phi_amp=0.0, *, span=0.5, xtol=1e-9):
    """The most negative and the most positive y* (m) whose cosine motion with ``phi_amp`` stays feasible.

    Bisection, from y* = 0 (feasible) towards -``span`` and +``span``, on the
    feasibility of the motion sampled as the explorer samples it (301 samples of 3 s),
    to ``xtol``. Returns ``[y_min, y_max]``.
    """
    robot = robot or Robot()
    if not _feasible(0.0, phi_amp, robot):
        raise ValueError(f"the rotation phi_amp = {phi_amp!r} rad alone is not feasible")
    out = []
    for sign in (-1.0, 1.0):
        lo, hi = 0.0, sign * span
        while abs(hi - lo) > xtol:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if _feasible(mid, phi_amp, robot) else (lo, mid)
        out.append(lo)
    return out


def _limits(l0, phi_deg):
    return feasible_y_range(Robot(l0=l0), math.radians(phi_deg))


def _f10_at(robot, t=1.5, y_amp=0.025):
    from ..virtual_work import inverse_dynamics
    return inverse_dynamics(robot, vertical(y_amp, T_MOTION), [t]).f10[0]


def _slider_below(exact):
    """The last slider value below ``exact``; NaN when it is within 1.1 % of it (the answer would pass)."""
    below = math.floor(exact / SLIDER_STEP) * SLIDER_STEP
    return below if exact - below > 0.011 * abs(exact) else float("nan")


register(Exercise(
    label="explorer-1",
    reference=_limits,
    unit="m",
    params={"l0": Param(0.22, 0.38, 0.30, 0.0002, "the robot's size l0 (m)"),
            "phi_deg": Param(4.0, 16.0, 10.0, 0.02, "the amplitude phi* of the rotation (deg)")},
    hint=("Keep x* = 0, the cosine law and 3 s; build Explorer(Robot(l0=...)) and give phi_amp in rad. "
          "Bisect on y*: a value whose update(...) has no message is feasible; go down from 0, then up."),
    mistakes=[
        (lambda l0, phi_deg: [2 * y for y in _limits(l0, phi_deg)],
         "That is where G ends up (2 y*): the law of eq. (4) ends at twice the amplitude. "
         "Give the amplitudes y*."),
        (lambda l0, phi_deg: [-l0 / 4, l0 / 2],
         "Those are the limits of the pure translation (phi* = 0); the rotation of the statement "
         "moves them."),
        (lambda l0, phi_deg: [math.copysign(math.floor(abs(y) / SLIDER_STEP) * SLIDER_STEP, y)
                              for y in _limits(l0, phi_deg)],
         "Those are slider values (steps of 0.0025 m); the limits lie between two steps: bisect "
         "with Explorer.update."),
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
