"""Checkers for the exercises of chapter 1, the 3-PRP robot (book/01-robot.md).

Examples
--------
>>> from prp3lib.exercises import check
>>> check("robot-1", 3).ok, check("robot-1", 0).ok
(True, False)
>>> check("robot-3", 0.3).ok
True
"""

import math

import numpy as np

from ..robot import Robot
from ..robot import mobility_planar
from . import Exercise, register


def _collar_side():
    from ..plotting import robot_points
    J = robot_points(Robot(), (0.0, 0.0, 0.0))["joints"]
    return float(np.linalg.norm(J[0] - J[1]))


register(Exercise(
    label="robot-1",
    reference=lambda: mobility_planar(8, [1] * 9),
    unit="degrees of freedom",
    rtol=1e-9,
    hint="Gruebler for a planar linkage: M = 3(n - 1) - 2 j, where n counts every link, "
         "the fixed base included, and j the one-freedom joints (revolute and prismatic).",
    mistakes=[
        (lambda: mobility_planar(7, [1] * 9),
         "You left the fixed base out of n: the base is a link too, n = 7 moving bodies + 1."),
        (lambda: 3 * 7 - 2 * 6,
         "Count all nine joints: three revolute AND six prismatic (two per leg)."),
        (lambda: 3 * 7 - 2 * 3,
         "Prismatic joints remove two freedoms as well: count all nine joints."),
        (lambda: 6 * 7 - 5 * 9,
         "That is the spatial (Kutzbach) formula; the robot is planar: 3 freedoms per body."),
    ],
))

register(Exercise(
    label="robot-2",
    reference=lambda: Robot().J3_A3,
    unit="kg m^2",
    rtol=1e-4,
    hint="Parallel-axis theorem: J_A3 = J_G + m3 |GA3|^2, with |GA3| = l0 / sqrt(3) "
         "and J_G = m3 l^2 / 12 for the uniform plate of edge l = sqrt(3) l0.",
    mistakes=[
        (lambda: Robot().J3,
         "That is the inertia about G. The paper takes J3 about A3: add m3 |GA3|^2."),
        (lambda: Robot().J3 + Robot().m3 * Robot().l0 ** 2,
         "|GA3| is l0 / sqrt(3), not l0 (l0 is the distance from O to a base vertex)."),
        (lambda: Robot().m3 * Robot().l0 ** 2 / 12 + Robot().m3 * Robot().l0 ** 2 / 3,
         "The plate formula m l^2 / 12 uses the edge l = sqrt(3) l0, not l0."),
    ],
))

register(Exercise(
    label="robot-3",
    reference=_collar_side,
    unit="m",
    rtol=1e-4,
    hint="At the central configuration each collar A1 sits l0/sqrt(3) from its base vertex "
         "along the rail; use robot_points(robot, (0, 0, 0))['joints'] and np.linalg.norm.",
    mistakes=[
        (lambda: Robot().l / 2,
         "The collars are not at the midpoints of the base edges: they are a third of the way along."),
        (lambda: Robot().l0 / math.sqrt(3),
         "That is the distance of a collar from O (the circumradius of the collar triangle), not the side."),
        (lambda: Robot().l,
         "That is the edge of the base (and platform) triangle."),
    ],
))
