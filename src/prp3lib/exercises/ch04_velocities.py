"""Checkers for the exercises of chapter 4, velocities and the Jacobian (book/04-velocities.md).

Examples
--------
>>> from prp3lib.exercises import check
>>> check("velocities-2", 3 ** 0.5).ok, check("velocities-2", 1.0).ok
(True, False)
"""

import math

import numpy as np

from ..robot import Robot
from ..singularities import condition_number
from ..trajectory import CosineTrajectory
from ..velocities import inverse_jacobian, type_ii_matrix, type_ii_measure, v10
from . import Exercise, register

ROTATION = CosineTrajectory(phi_amp=math.pi / 12)
POSE_2 = np.array([[0.05], [-0.03], [-math.pi / 6]])


def _state(t):
    q, qd, _ = ROTATION.evaluate([t])
    return q, qd


def _v10_rot(t=1.5, scale_qd=1.0):
    q, qd = _state(t)
    return v10(Robot(), q, scale_qd * qd)[0]


register(Exercise(
    label="velocities-1",
    reference=lambda: _v10_rot(),
    unit="m/s",
    rtol=1e-4, atol=1e-12,
    hint="At t = 1.5 s: phi = phi* (1 - cos(pi/2)) = pi/12 and phi-dot = phi* (pi/3) sin(pi/2); "
         "G stays at O. Use prp3lib.velocities.v10(robot, q, qd) with (3, 1) arrays.",
    mistakes=[
        (lambda: _v10_rot(scale_qd=3.0 / math.pi),
         "phi-dot is phi* (pi/3) sin(pi t / 3): you forgot the factor pi/3 of the chain rule."),
        (lambda: _v10_rot(scale_qd=180.0 / math.pi),
         "Angular velocity in rad/s, not deg/s."),
        (lambda: -_v10_rot(),
         "Check the sign: v10 is positive when the slider moves along its rail direction e_i."),
        (lambda: np.zeros(3),
         "At t = 1.5 s the platform turns at its fastest; the velocities are zero only at t = 0 and 3 s."),
    ],
))

register(Exercise(
    label="velocities-2",
    reference=lambda: float(type_ii_measure(Robot(), POSE_2)[0]),
    unit="(dimensionless)",
    rtol=1e-4,
    hint="Use prp3lib.velocities.type_ii_measure(robot, q) with q = [[0.05], [-0.03], [-pi/6]]; "
         "then compare with the same phi at G = O.",
    mistakes=[
        (lambda: math.sin(-math.pi / 6 - math.pi / 3),
         "That is the type I measure sin(phi - pi/3); the question asks for the type II one."),
        (lambda: float(np.linalg.det(type_ii_matrix(Robot(), POSE_2)[0])),
         "That is det K itself (in m); normalise by its central value 3 l0 / 4."),
        (lambda: 1.0,
         "1 is the value at phi = 0; here phi = -pi/6."),
    ],
))

register(Exercise(
    label="velocities-3",
    reference=lambda: float(condition_number(Robot(), np.zeros((3, 1)))[0]),
    unit="(dimensionless)",
    rtol=1e-4,
    hint="Build J^-1 at q = 0 with prp3lib.velocities.inverse_jacobian, divide its third (rotation) "
         "column by l0 and take np.linalg.cond.",
    mistakes=[
        (lambda: float(np.linalg.cond(inverse_jacobian(Robot(), np.zeros((3, 1)))[0])),
         "Scale the rotation column by 1/l0 first, so that the three columns share units."),
        (lambda: float(condition_number(Robot(), np.zeros((3, 1)), length=1.0 / Robot().l0)[0]),
         "Divide the rotation column by l0 (= multiply by 1/l0), not multiply by l0."),
        (lambda: math.log10(math.sqrt(6.0)),
         "That is log10 of kappa, the quantity of the colour map; give kappa itself."),
    ],
))
