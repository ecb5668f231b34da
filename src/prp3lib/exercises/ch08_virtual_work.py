"""Answer checkers for chapter 8, Virtual work (eq. 23-25).

Labels ``virtual-work-1`` ... ``virtual-work-3``.
"""

from __future__ import annotations

import math

import numpy as np

from ..robot import Robot
from . import Exercise, register

#: The pose of exercise 3: xG, yG in m, phi in degrees (as stated in the book).
POSE3_DEG = (0.01, 0.02, 6.0)


def _dyn(traj, t, check=True):
    from ..kinematics import inverse_kinematics
    from ..virtual_work import inverse_dynamics
    r = Robot()
    kin = inverse_kinematics(r, traj, [t], check=check)
    return inverse_dynamics(r, traj, [t], kin=kin)


def _rest_f10(q):
    from ..trajectory import PoseTrajectory
    return _dyn(PoseTrajectory(q), 0.0, check=False).f10[0]


def _central_parts():
    """(platform part, slider+collar part) of f10 at the central configuration."""
    r = Robot()
    from ..velocities import inverse_jacobian
    J = np.linalg.inv(inverse_jacobian(r, np.zeros((3, 1)))[0])
    return r.m3 * r.g * J[1], (r.m1 + r.m2) * r.g * np.sin(r.alpha)


def _vertical_kin(t):
    from ..kinematics import inverse_kinematics
    from ..trajectory import CosineTrajectory
    return inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [t])


def _f21y_B():
    from ..virtual_work import inverse_dynamics
    kin = _vertical_kin(0.5)
    return float(inverse_dynamics(Robot(), None, [0.5], kin=kin).f21y[0, 1])


def _f21y_B_printed():
    from ..virtual_work import printed_joint_forces
    return float(printed_joint_forces(Robot(), _vertical_kin(0.5))[0][0, 1])


def _f21z_B():
    from ..virtual_work import inverse_dynamics
    kin = _vertical_kin(0.5)
    return float(inverse_dynamics(Robot(), None, [0.5], kin=kin).f21z[0, 1])


def _pose3(rad=True):
    x, y, phi = POSE3_DEG
    return (x, y, math.radians(phi) if rad else phi)


def _static_parts(q):
    r = Robot()
    from ..velocities import inverse_jacobian
    J = np.linalg.inv(inverse_jacobian(r, np.asarray(q, float).reshape(3, 1))[0])
    return J, r.m3 * r.g, (r.m1 + r.m2) * r.g * np.sin(r.alpha)


register(Exercise(
    label="virtual-work-1",
    reference=lambda: _rest_f10((0.0, 0.0, 0.0)),
    unit="N",
    rtol=1e-4,
    hint=("Three numbers, legs A, B, C. At rest f10 = m3 g J[1, i] + (m1 + m2) g sin(alpha_i); at "
          "the central configuration J[1] = (1, -1/2, -1/2) / sqrt3."),
    mistakes=[
        (lambda: -_rest_f10((0.0, 0.0, 0.0)),
         "All signs are reversed: the weight is -m g y0 with y0 up, and f10 is the force of the "
         "actuator on the slider along e_i."),
        (lambda: _central_parts()[0],
         "Only the platform's weight: the sliders and collars are lifted too, (m1 + m2) g sin(alpha_i)."),
        (lambda: _central_parts()[1],
         "Only the sliders and collars: the platform's weight reaches the actuators through the "
         "collars (the term m3 g J[1, i])."),
    ],
))

register(Exercise(
    label="virtual-work-2",
    reference=_f21y_B,
    unit="N",
    rtol=1e-3,
    hint=("inverse_dynamics(robot, CosineTrajectory(y_amp=0.025), [0.5]).f21y[0, 1]; it is the "
          "force of slider B on collar B along y1 = k x e_B."),
    mistakes=[
        (_f21y_B_printed,
         "This is eq. (24) as printed, with set a's virtual velocities. f21y needs set y's "
         "(a fictitious translation of A2 across the rail); see the errata."),
        (_f21z_B,
         "That is f21z, the component along the rail; f21y is across it."),
    ],
))

register(Exercise(
    label="virtual-work-3",
    reference=lambda: _rest_f10(_pose3()),
    unit="N",
    rtol=1e-4,
    hint=("J = np.linalg.inv(inverse_jacobian(robot, q)[0]) with q a (3, 1) array in m, m, rad; "
          "then f = m3 g J[1] + (m1 + m2) g sin(alpha)."),
    mistakes=[
        (lambda: _rest_f10(_pose3(rad=False)),
         "phi = 6 degrees was used as 6 rad: convert with np.radians(6)."),
        (lambda: (lambda J, a, b: a * J[:, 1] + b)(*_static_parts(_pose3())),
         "You used the column J[:, 1]; the virtual work f . dlam = m3 g dyG needs the row J[1] "
         "(dyG = J[1] . dlam)."),
        (lambda: (lambda J, a, b: a * J[1])(*_static_parts(_pose3())),
         "Only the platform's weight: add (m1 + m2) g sin(alpha_i) for the slider and collar of each leg."),
    ],
))
