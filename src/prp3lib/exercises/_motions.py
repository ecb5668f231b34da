"""Motions and states shared by the checkers of several chapters (no exercise here)."""

import math

from ..robot import Robot
from ..trajectory import CosineTrajectory, PoseTrajectory

#: The paper's 3 s on 301 samples, the sampling of the chapters' studies.
N_SAMPLES = 301
DURATION = 3.0


def vertical(y_amp=0.025, duration=DURATION):
    """The paper's vertical translation (eq. 4) with amplitude ``y_amp`` (m)."""
    return CosineTrajectory(y_amp=y_amp, duration=duration)


def rotation(phi_amp=math.pi / 12, duration=DURATION):
    """The paper's rotation about G = O (eq. 4) with amplitude ``phi_amp`` (rad)."""
    return CosineTrajectory(phi_amp=phi_amp, duration=duration)


def samples(duration=DURATION):
    """The study's time samples on [0, duration] (s)."""
    import numpy as np
    return np.linspace(0.0, duration, N_SAMPLES)


def kin(traj, t, robot=None):
    """Kinematics of ``traj`` at the times ``t`` (list or array)."""
    from ..kinematics import inverse_kinematics
    return inverse_kinematics(robot or Robot(), traj, t)


def at_rest(pose=(0.0, 0.0, 0.0), robot=None):
    """Kinematics at rest at ``pose`` (one sample)."""
    return kin(PoseTrajectory(pose), [0.0], robot)
