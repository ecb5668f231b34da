"""Checkers for the exercises of chapter 1, the 3-PRP robot (book/01-robot.md).

Examples
--------
>>> from prp3lib.exercises import check
>>> check("robot-1", [0.0, -0.3, 0.26, 0.15]).ok      # the base vertices A0 and B0
False
"""

import math

import numpy as np

from ..robot import Robot
from . import Exercise, Param, register



def _collar_side(phi):
    """Side |A1 B1| of the triangle of the collars (joints A2) at G = O, orientation phi (m)."""
    from ..plotting import robot_points
    J = robot_points(Robot(), (0.0, 0.0, phi))["joints"]
    return float(np.linalg.norm(J[0] - J[1]))


def _plate(m3, edge):
    """Inertia of a uniform equilateral plate of mass m3 and edge ``edge`` about its centre."""
    return m3 * edge ** 2 / 12.0


def pins(l0, lam_a, lam_b, *, offset=None, e=None):
    """Base coordinates of the pins A1 and B1 when sliders A and B have moved by ``lam_a``, ``lam_b`` (m).

    A pin stands on its rail at ``offset + lambda10`` from the rail's start ``i0``;
    ``offset`` is l0/sqrt(3), the central place, unless given (a mistake's value).
    Returns ``[xA, yA, xB, yB]``.
    """
    robot = Robot(l0=l0)
    offset = l0 / math.sqrt(3) if offset is None else offset
    e = robot.e if e is None else np.asarray(e, dtype=float)
    A = robot.r00[0] + (offset + lam_a) * e[0]
    B = robot.r00[1] + (offset + lam_b) * e[1]
    return np.concatenate([A, B])


register(Exercise(
    label="robot-1",
    reference=lambda l0, lam_a, lam_b: pins(l0, lam_a, lam_b),
    unit="m",
    params={"l0": Param(0.24, 0.36, 0.30, 0.0002, "the robot's size l0 (m)"),
            "lam_a": Param(-0.060, 0.060, 0.020, 0.0002, "slider A's displacement lambda10^A (m)"),
            "lam_b": Param(-0.060, 0.050, -0.030, 0.0002, "slider B's displacement lambda10^B (m)")},
    hint="A pin stands on its rail: start at the base vertex i0, go l0/sqrt(3) along the rail's "
         "unit vector e_i = (cos alpha_i, sin alpha_i) to the central place, then lambda10 further.",
    mistakes=[
        (lambda l0, lam_a, lam_b: pins(l0, lam_a, lam_b, offset=0.0),
         "lambda10 is counted from the slider's central place, a third of the rail from i0, "
         "not from the base vertex: add l0/sqrt(3) first."),
        (lambda l0, lam_a, lam_b: pins(l0, lam_a, lam_b, offset=2 * l0 / math.sqrt(3)),
         "The central place is a third of the rail from i0 (l0/sqrt(3)), not two thirds."),
        (lambda l0, lam_a, lam_b: pins(l0, lam_a, lam_b, e=[Robot().e[0], (1.0, 0.0)]),
         "Rail B runs from B0 towards C0, alpha_B = pi: its unit vector is (-1, 0)."),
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
