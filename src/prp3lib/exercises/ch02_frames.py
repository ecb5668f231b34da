"""Checkers for the exercises of chapter 2, frames and rotation matrices (book/02-frames.md).

Examples
--------
>>> from prp3lib.exercises import check
>>> check("frames-2", [0.0, 0.0, -1.0]).ok, check("frames-2", [0.0, 0.0, 1.0]).ok
(True, False)
"""

import math


from ..frames import a10, a20, a30, u1, u3
from ..robot import ALPHA
from . import Exercise, register

PHI_1 = math.pi / 12        # frames-1
PHI_3 = 0.2                 # frames-3

register(Exercise(
    label="frames-1",
    reference=lambda: a30(ALPHA[2], PHI_1).T @ u3,
    unit="(dimensionless)",
    rtol=1e-4, atol=1e-9,
    hint="The axes of T3 are the rows of a30 in base coordinates; z3 in the base is a30^T u3 "
         "(alpha_C = -pi/3, phi = pi/12 in radians).",
    mistakes=[
        (lambda: a30(ALPHA[2], PHI_1) @ u3,
         "a30 @ u3 is the third column: the base's z0 written in T3 coordinates. Use the transpose."),
        (lambda: a30(ALPHA[2], 15.0).T @ u3,
         "phi must be in radians: pi/12, not 15."),
        (lambda: a20(ALPHA[2], PHI_1).T @ u1,
         "That is x2 of the collar; the edge is turned a further -pi/3 by theta_2 (a32)."),
        (lambda: a10(ALPHA[2]).T @ u3,
         "That is the rail direction z1 of leg C; the question asks for the platform edge z3."),
    ],
))

register(Exercise(
    label="frames-2",
    reference=lambda: a10(ALPHA[0]).T @ u1,
    unit="(dimensionless)",
    rtol=1e-6, atol=1e-9,
    hint="x1 in the base is the first row of a10 = theta_1 theta_alpha, that is a10^T u1.",
    mistakes=[
        (lambda: -(a10(ALPHA[0]).T @ u1),
         "Check the sign: the first row of theta_1 is (0, 0, -1), so the first row of a10 is "
         "minus the third row of theta_alpha, (0, 0, -1)."),
        (lambda: a10(ALPHA[0]) @ u1,
         "a10 @ u1 is a column: the base's x0 written in T1 coordinates. Use the transpose."),
        (lambda: a10(ALPHA[0]).T @ u3,
         "That is z1, the rail direction; the question asks for x1."),
    ],
))

register(Exercise(
    label="frames-3",
    reference=lambda: float((a10(ALPHA[1]).T @ u3) @ (a30(ALPHA[1], PHI_3).T @ u3)),
    unit="(dimensionless)",
    rtol=1e-4,
    hint="Dot the rail direction a10^T u3 with the edge direction a30^T u3 (leg B, alpha_B = pi, phi = 0.2 rad).",
    mistakes=[
        (lambda: math.sin(PHI_3 - math.pi / 3),
         "That is the sine of the angle (the 2-D cross product, the determinant of chapter 3), not the cosine."),
        (lambda: math.cos(PHI_3),
         "The edge is turned by phi - pi/3 from the rail, not by phi: theta_2 adds -pi/3."),
        (lambda: math.cos(math.radians(PHI_3) - math.pi / 3),
         "phi = 0.2 is in radians, not degrees."),
        (lambda: 0.5,
         "cos(pi/3) is the value at phi = 0 only; use phi = 0.2 rad."),
    ],
))
