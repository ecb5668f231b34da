"""Checkers for the exercises of chapter 2, frames and rotations (book/02-frames.md).

Examples
--------
>>> from prp3lib.exercises import check
>>> check("frames-2", [0, 0, 1]).ok
False
"""

import math

import numpy as np

from ..frames import a10, a20, a30, theta_alpha, u1, u2, u3
from ..robot import ALPHA
from . import Exercise, Param, register


def _edge(phi_deg, leg=2):
    """The platform edge z3 of a leg (default C) in base coordinates at phi (degrees)."""
    return a30(ALPHA[leg], math.radians(phi_deg)).T @ u3


def _direction(angle):
    return np.array([math.cos(angle), math.sin(angle), 0.0])


register(Exercise(
    label="frames-1",
    reference=_edge,
    unit="(unit vector)",
    params={"phi_deg": Param(5, 40, 15, 0.02, "the platform's orientation phi (deg)")},      # not 0: there phi plays no part
    hint="The edge of a leg is turned from its rail by phi - pi/3 (theta_phi, then theta_2), and "
         "the rail of leg C makes alpha_C = -pi/3 with x0: add the angles, take cos and sin.",
    mistakes=[
        (lambda phi_deg: a30(ALPHA[2], math.radians(phi_deg)) @ u3,
         "That is a column of a30: the base's z0 seen from T3, not z3 seen from the base."),
        (lambda phi_deg: _direction(ALPHA[2] + math.radians(phi_deg) + math.pi / 3),
         "theta_2 turns the edge by -pi/3 from the rail, not +pi/3."),
        (lambda phi_deg: _direction(ALPHA[2] - math.pi / 3),
         "You left out the platform's rotation phi: the edge turns with the platform."),
        (lambda phi_deg: a20(ALPHA[2], math.radians(phi_deg)).T @ u1,
         "That is x2 of the collar; the edge is turned a further -pi/3 by theta_2."),
        (lambda phi_deg: a10(ALPHA[2]).T @ u3,
         "That is the rail direction z1 of leg C; the question asks for the platform edge z3."),
    ],
))

register(Exercise(
    label="frames-2",
    reference=lambda alpha_deg: a10(math.radians(alpha_deg)) @ u2,
    unit="(unit vector)",
    params={"alpha_deg": Param(20, 80, 60, 0.05, "the rail angle alpha_A of leg A (deg)")},
    hint="Components in T1 of a base vector: multiply by a10 = theta_1 theta_alpha (base to T1); "
         "do it in two steps, theta_alpha first, with alpha_A = pi/3.",
    mistakes=[
        (lambda alpha_deg: a10(math.radians(alpha_deg)).T @ u2,
         "That is y1 written in the base (a10 transposed): the question asks for y0 written in T1."),
        (lambda alpha_deg: a10(ALPHA[1]) @ u2,
         "That is leg B (alpha_B = pi); the question is about leg A."),
        (lambda alpha_deg: a10(math.radians(alpha_deg)) @ u1,
         "That is x0 in T1; the question asks for y0."),
        (lambda alpha_deg: theta_alpha(math.radians(alpha_deg)) @ u2,
         "You applied theta_alpha only; theta_1 then exchanges the axes (x -> z, z -> -x)."),
    ],
))

register(Exercise(
    label="frames-3",
    reference=lambda delta_deg: math.pi / 3 + math.radians(delta_deg),
    unit="rad",
    params={"delta_deg": Param(0, 60, 0, 0.05, "the angle from the rail to the edge asked for, "
                                                "0 for parallel (deg)")},
    hint="Plot the dot product of rail and edge (and their 2-D cross product) against phi for the "
         "three legs; parallel means a cross product of zero with the dot product at +1.",
    mistakes=[
        (lambda delta_deg: -2 * math.pi / 3 + math.radians(delta_deg),
         "At -2 pi/3 the rail and the edge are antiparallel (dot product -1), and the angle is "
         "outside (0, pi)."),
        (lambda delta_deg: math.pi / 6 + math.radians(delta_deg),
         "At pi/6 the rail and the edge still make an angle of pi/6: read where the cross "
         "product vanishes."),
        (lambda delta_deg: 5 * math.pi / 6 + math.radians(delta_deg),
         "At 5 pi/6 the rail and the edge are perpendicular (dot product 0)."),
    ],
))

register(Exercise(label="frames-4", kind="written"))
