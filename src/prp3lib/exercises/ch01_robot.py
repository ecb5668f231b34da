"""Checkers for the exercises of chapter 1, the 3-PRP robot (book/01-robot.md).

Examples
--------
>>> from prp3lib.exercises import check
>>> check("robot-1", 3).ok      # the count of the robot with no slider welded
False
"""

import math

import numpy as np

from ..robot import Robot, mobility_planar
from . import Exercise, Param, register



def _collar_side(phi):
    """Side |A1 B1| of the triangle of the collars (joints A2) at G = O, orientation phi (m)."""
    from ..plotting import robot_points
    J = robot_points(Robot(), (0.0, 0.0, phi))["joints"]
    return float(np.linalg.norm(J[0] - J[1]))


def _plate(m3, edge):
    """Inertia of a uniform equilateral plate of mass m3 and edge ``edge`` about its centre."""
    return m3 * edge ** 2 / 12.0


register(Exercise(
    label="robot-1",
    reference=lambda locked: mobility_planar(8 - locked, [1] * (9 - locked)),
    unit="degrees of freedom",
    params={"locked": Param(1, 3, 2, 1, "the number of legs whose slider is welded")},
    hint="Gruebler for a planar linkage: dof = 3(N_L - 1) - 2 N_J, where N_L counts every link, "
         "the fixed base included, and N_J the one-freedom joints. A slider welded to the base "
         "becomes part of the base: one link and one joint fewer.",
    mistakes=[
        (lambda locked: 3,
         "That is the count of the robot with every actuator free; welding a slider to the base "
         "removes a link and a joint."),
        (lambda locked: 3 * (6 - locked) - 2 * (9 - locked),
         "You left the fixed base out of N_L: the base is a link too."),
        (lambda locked: 3 * (7 - locked) - 2 * 9,
         "A welded slider is no longer joined to the base by a prismatic joint: remove that joint too."),
        (lambda locked: 3 * 7 - 2 * (9 - locked),
         "A slider welded to the base is no longer a moving link: remove it from N_L as well."),
    ],
))

register(Exercise(
    label="robot-2",
    reference=lambda m3: Robot(m3=m3).J3_A3,
    unit="kg m^2",
    params={"m3": Param(3.5, 6.5, 4.0, 0.002, "the platform's mass m3 (kg)")},
    hint="Parallel-axis theorem: the inertia about A3 is the inertia about G plus m3 times the "
         "squared distance |GA3|; the plate's edge is sqrt(3) l0 and G is its centre.",
    mistakes=[
        (lambda m3: _plate(m3, math.sqrt(3) * Robot().l0),
         "That is the inertia about G. The question asks for it about A3: add m3 |GA3|^2."),
        (lambda m3: _plate(m3, math.sqrt(3) * Robot().l0) + m3 * Robot().l0 ** 2,
         "|GA3| is l0 / sqrt(3), not l0 (l0 is the distance from O to a base vertex)."),
        (lambda m3: _plate(m3, Robot().l0) + m3 * Robot().l0 ** 2 / 3,
         "The plate formula m l^2 / 12 uses the edge l = sqrt(3) l0, not l0."),
        (lambda m3: Robot().J3_A3,
         "That is the paper's 3 kg platform; use the mass of the statement."),
    ],
))

register(Exercise(
    label="robot-3",
    reference=lambda phi_max_deg: max(_collar_side(-math.radians(phi_max_deg)),
                                      _collar_side(math.radians(phi_max_deg))),
    unit="m",
    params={"phi_max_deg": Param(10.0, 45.0, 30.0, 0.02, "the half range of the orientation phi (deg)")},
    hint="Draw the robot at several orientations with G = O and measure the distance between "
         "two collars each time; look where in the range the side is largest.",
    mistakes=[
        (lambda phi_max_deg: _collar_side(0.0),
         "That is the side at the central configuration; the side changes with phi."),
        (lambda phi_max_deg: min(_collar_side(-math.radians(phi_max_deg)),
                                 _collar_side(math.radians(phi_max_deg))),
         "That is the smallest side of the range; the question asks for the largest."),
    ],
))

register(Exercise(label="robot-4", kind="written"))
