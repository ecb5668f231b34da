"""Checkers for the exercises of chapter 9 (simulations of the paper's two motions)."""

import math

import numpy as np

from ..robot import Robot
from ..trajectory import CosineTrajectory
from . import Exercise, register

T_PAPER = 3.0
N = 301


def _dyn(robot, traj, duration=T_PAPER):
    from ..virtual_work import inverse_dynamics
    return inverse_dynamics(robot, traj, np.linspace(0.0, duration, N))


def _delta_v_vertical():
    """Change of potential energy over the vertical motion, from the kinematics (J)."""
    from ..kinematics import inverse_kinematics
    from ..crosschecks import potential_energy
    r = Robot()
    kin = inverse_kinematics(r, CosineTrajectory(y_amp=0.025, duration=T_PAPER), [0.0, T_PAPER])
    v = potential_energy(r, kin)
    return float(v[-1] - v[0])


def _peak_pA(duration):
    traj = CosineTrajectory(y_amp=0.025, duration=duration)
    return float(np.abs(_dyn(Robot(), traj, duration).p10[:, 0]).max())


def _peak_f10_rotation(g):
    return np.abs(_dyn(Robot(g=g), CosineTrajectory(phi_amp=math.pi / 12)).f10).max(axis=0)


register(Exercise(
    label="simulations-1",
    reference=_delta_v_vertical,
    unit="J",
    rtol=1e-4,
    hint=("Integrate the sum of the three powers over [0, 3] s (np.trapezoid), or add up "
          "m g dy for each body: the sliders and collars do not all rise by 5 cm."),
    mistakes=[
        (lambda: Robot().mass * Robot().g * 0.05,
         "That is m_total g (5 cm): it assumes that all seven bodies rise by 5 cm. Slider B runs on "
         "a horizontal rail and does not rise at all; slider C rises by half as much."),
        (lambda: Robot().m3 * Robot().g * 0.05,
         "That is the platform's share only; sliders A and C and their collars rise too."),
    ],
))

register(Exercise(
    label="simulations-2",
    reference=lambda: _peak_pA(0.5),
    unit="W",
    rtol=1e-3,
    hint="Simulate again with CosineTrajectory(y_amp=0.025, duration=0.5) on [0, 0.5] s.",
    mistakes=[
        (lambda: 6.0 * _peak_pA(3.0),
         "Scaling the 3 s peak by 6 counts the faster velocities (1/dt) but not the inertial "
         "forces, which grow as 1/dt^2: simulate the faster motion."),
        (lambda: _peak_pA(3.0),
         "That is the peak of the 3 s motion; the exercise asks for dt = 0.5 s."),
    ],
))

register(Exercise(
    label="simulations-3",
    reference=lambda: _peak_f10_rotation(0.0),
    unit="N",
    rtol=1e-3,
    hint="Use Robot(g=0.0) and the rotation CosineTrajectory(phi_amp=np.pi/12); give max |f10| per leg (A, B, C).",
    mistakes=[
        (lambda: _peak_f10_rotation(Robot().g),
         "Those are the peaks with gravity: switch it off with Robot(g=0.0)."),
    ],
))
