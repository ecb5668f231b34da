"""Checkers for the exercises of chapter 9 (simulations of the paper's two motions)."""

import math

import numpy as np

from ..robot import Robot
from ..trajectory import CosineTrajectory
from . import Exercise, Param, register
from ._motions import kin, vertical

T_PAPER = 3.0
N = 301


def _dyn(robot, traj, duration=T_PAPER):
    from ..virtual_work import inverse_dynamics
    return inverse_dynamics(robot, traj, np.linspace(0.0, duration, N))


def _delta_v_vertical(y_amp):
    """Change of potential energy over the vertical motion of amplitude y_amp, from the kinematics (J)."""
    from ..crosschecks import potential_energy
    r = Robot()
    v = potential_energy(r, kin(vertical(y_amp), [0.0, T_PAPER], r))
    return float(v[-1] - v[0])


def _peak_pA(duration):
    traj = CosineTrajectory(y_amp=0.025, duration=duration)
    return float(np.abs(_dyn(Robot(), traj, duration).p10[:, 0]).max())


def _peak_f10_rotation(g, phi_amp_deg=15.0):
    return np.abs(_dyn(Robot(g=g), CosineTrajectory(phi_amp=math.radians(phi_amp_deg))).f10).max(axis=0)


register(Exercise(
    label="simulations-1",
    reference=_delta_v_vertical,
    unit="J",
    params={"y_amp": Param(0.010, 0.040, 0.020, 0.00002, "the amplitude y* (m)")},
    hint=("The motion starts and ends at rest and the joints do no work: the actuators' work is "
          "the change of potential energy. Find how high each body rises (G by 2 y*, each slider "
          "by its displacement times the sine of its rail angle)."),
    mistakes=[
        (lambda y_amp: Robot().mass * Robot().g * 2 * y_amp,
         "That assumes that all seven bodies rise by 2 y*. Slider B runs on a horizontal rail and "
         "does not rise at all; slider C rises by half as much as A."),
        (lambda y_amp: Robot().m3 * Robot().g * 2 * y_amp,
         "That is the platform's share only; sliders A and C and their collars rise too."),
        (lambda y_amp: _delta_v_vertical(y_amp) / 2,
         "G rises by 2 y* (the cosine law ends at twice its amplitude), not by y*."),
    ],
))

register(Exercise(
    label="simulations-2",
    reference=lambda duration: _peak_pA(duration),
    unit="W",
    params={"duration": Param(0.35, 0.8, 0.5, 0.0005, "the duration of the fast lift (s)")},
    hint=("Simulate the faster motion itself on its own time span: the speeds scale as 1/dt, "
          "the inertia forces as 1/dt^2, the weights not at all."),
    mistakes=[
        (lambda duration: 3.0 / duration * _peak_pA(3.0),
         "Scaling the 3 s peak by 3 s / duration counts the faster velocities (1/dt) but not the inertial "
         "forces, which grow as 1/dt^2: simulate the faster motion."),
        (lambda duration: _peak_pA(3.0),
         "That is the peak of the 3 s motion; the exercise asks for dt = 0.5 s."),
    ],
))

register(Exercise(
    label="simulations-3",
    reference=lambda phi_amp_deg: _peak_f10_rotation(0.0, phi_amp_deg),
    unit="N",
    params={"phi_amp_deg": Param(5.0, 25.0, 15.0, 0.01, "the rotation's amplitude phi* (deg)")},
    hint=("Run the rotation with gravity switched off and take, for each leg, the largest size of "
          "its actuator force over the motion (A, B, C)."),
    mistakes=[
        (lambda phi_amp_deg: _peak_f10_rotation(Robot().g, phi_amp_deg),
         "Those are the peaks with gravity: switch it off."),
    ],
))

register(Exercise(label="simulations-4", kind="written"))
