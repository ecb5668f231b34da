"""Checkers for the exercises of chapter 4, velocities and the Jacobian (book/04-velocities.md).

Examples
--------
>>> from prp3lib.exercises import check
>>> check("velocities-2", 1.0).ok
False
"""

import math

import numpy as np

from ..robot import Robot
from ..singularities import condition_number
from ..velocities import inverse_jacobian, type_ii_matrix, type_ii_measure, v10
from . import Exercise, Param, register
from ._motions import rotation, samples, vertical

S3 = math.sqrt(3.0)
SHARES = np.array([2.0, -1.0, -1.0]) / S3      # lambda10 per m of y at x = 0, phi = 0


def _v10_vertical(y_amp, t):
    q, qd, _ = vertical(y_amp).evaluate([t])
    return v10(Robot(), q, qd)[0]


def _pose(phi_deg):
    return np.array([[0.05], [-0.03], [math.radians(phi_deg)]])


def _kappas(length=None, phi_amp_deg=15.0):
    q = rotation(math.radians(phi_amp_deg)).evaluate(samples())[0]
    return condition_number(Robot(), q, length)


register(Exercise(
    label="velocities-1",
    reference=_v10_vertical,
    unit="m/s",
    params={"y_amp": Param(0.010, 0.040, 0.020, 0.0001, "the amplitude y* (m)"),
            "t": Param(0.5, 2.5, 1.0, 0.01, "the time t (s)")},
    hint="Differentiate the slider displacements of the vertical translation (chapter 3: linear "
         "in y) with respect to time, and the cosine law of eq. (4) with the chain rule.",
    mistakes=[
        (lambda y_amp, t: y_amp * math.sin(math.pi * t / 3) * SHARES,
         "You forgot the factor pi/3 of the chain rule: d/dt cos(pi t / 3) = -(pi/3) sin(pi t / 3)."),
        (lambda y_amp, t: y_amp * (1 - math.cos(math.pi * t / 3)) * SHARES,
         "Those are the displacements lambda10 (from y); the question asks for their rates."),
        (lambda y_amp, t: y_amp * math.pi / 3 * math.sin(math.pi * t / 3) * np.array([1.0, -2.0, -2.0]) / S3,
         "Leg A's rail is the steep one (alpha_A = pi/3): it takes the larger share, 2 / sqrt(3)."),
    ],
))

register(Exercise(
    label="velocities-2",
    reference=lambda phi_deg: float(type_ii_measure(Robot(), _pose(phi_deg))[0]),
    unit="(dimensionless)",
    params={"phi_deg": Param(-40, -5, -20, 0.02, "the platform's orientation phi (deg)")},
    hint="The text's closed form at G = O holds at every position of G: the type II measure "
         "depends on phi only. Mind the half angle and the radians.",
    mistakes=[
        (lambda phi_deg: math.sin(math.radians(phi_deg) - math.pi / 3),
         "That is the type I measure sin(phi - pi/3); the question asks for the type II one."),
        (lambda phi_deg: -S3 * math.tan(math.radians(phi_deg) - math.pi / 3),
         "The closed form takes the tangent of the half angle (phi - pi/3) / 2."),
        (lambda phi_deg: float(np.linalg.det(type_ii_matrix(Robot(), _pose(phi_deg))[0])),
         "That is det K itself (in m); normalise by its central value."),
        (lambda phi_deg: 1.0,
         "1 is the value at phi = 0 only."),
    ],
))

register(Exercise(
    label="velocities-3",
    reference=lambda phi_amp_deg: float(_kappas(None, phi_amp_deg).max()),
    unit="(dimensionless)",
    params={"phi_amp_deg": Param(5.0, 25.0, 15.0, 0.01, "the rotation's amplitude phi* (deg)")},
    hint="Compute the condition number of the inverse Jacobian at every sample of the rotation, "
         "with its rotation column divided by l0 so that the columns share units; plot it.",
    mistakes=[
        (lambda phi_amp_deg: float(max(np.linalg.cond(inverse_jacobian(
            Robot(), rotation(math.radians(phi_amp_deg)).evaluate([t])[0])[0])
                           for t in (0.0, 3.0))),
         "Divide the rotation column by l0 first, so that the three columns share units."),
        (lambda phi_amp_deg: math.sqrt(6.0),
         "sqrt(6) is the value at the central configuration, the smallest of the motion."),
        (lambda phi_amp_deg: float(_kappas(1.0 / Robot().l0, phi_amp_deg).max()),
         "Divide the rotation column by l0 (multiply by 1/l0), not multiply by l0."),
    ],
))

register(Exercise(label="velocities-4", kind="written"))
