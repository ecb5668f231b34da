"""Checkers for the exercises of chapter 3, inverse geometry (book/03-geometry.md).

Examples
--------
>>> from prp3lib.exercises import check
>>> check("geometry-2", -0.15).ok, check("geometry-2", 0.15).ok
(True, False)
"""

import math

import numpy as np

from ..geometry import leg_geometry
from ..robot import Robot
from ..singularities import reach
from ..trajectory import CosineTrajectory
from . import Exercise, register

VERTICAL = CosineTrajectory(y_amp=0.025)
ROTATION = CosineTrajectory(phi_amp=math.pi / 12)


def _joints(traj, t, which):
    q = traj.evaluate([t])[0]
    g = leg_geometry(Robot(), q, check=False)
    return getattr(g, which)[0]


def _pose(x, y, phi, which):
    g = leg_geometry(Robot(), np.array([[x], [y], [phi]]), check=False)
    return getattr(g, which)[0]


register(Exercise(
    label="geometry-1",
    reference=lambda: _joints(VERTICAL, 3.0, "lam10"),
    unit="m",
    rtol=1e-4, atol=1e-9,
    hint="At t = 3 s the vertical motion ends at y = 2 y* = 0.05 m (G on the y0 axis, phi = 0); "
         "solve eq. (10), e.g. with prp3lib.geometry.lam10(robot, q), q of shape (3, 1).",
    mistakes=[
        (lambda: _joints(VERTICAL, 1.5, "lam10"),
         "That is t = 1.5 s (y = y*). The law 1 - cos(pi t / 3) reaches 2 y* at t = 3 s."),
        (lambda: _joints(VERTICAL, 3.0, "lam10") + Robot().l0 / math.sqrt(3),
         "You added l0/sqrt(3): lam10 is counted from the central position, a third of the way along the rail."),
        (lambda: _joints(VERTICAL, 3.0, "lam32"),
         "Those are the collar displacements lam32; the question asks for the sliders, lam10."),
        (lambda: 1e3 * _joints(VERTICAL, 3.0, "lam10"),
         "Answer in metres, not millimetres."),
    ],
))

register(Exercise(
    label="geometry-2",
    reference=lambda: -reach(Robot(), (0.0, -1.0), 0.0),
    unit="m",
    rtol=1e-4,
    hint="Along x = 0, phi = 0 every joint value is linear in y (eq. 10); find where the first one "
         "reaches a stroke end -l0/sqrt(3) or 2 l0/sqrt(3). prp3lib.geometry.check_strokes tells you "
         "when you are outside.",
    mistakes=[
        (lambda: -Robot().l0,
         "y = -l0 is the base vertex A0; a joint reaches its stroke end well before that."),
        (lambda: -Robot().l0 / math.sqrt(3),
         "-l0/sqrt(3) is a stroke limit of lam, not a position of G: lam10_A = 2 y / sqrt(3) there."),
        (lambda: Robot().l0,
         "That is the highest point (moving up); the question asks how far down G can go."),
    ],
))

register(Exercise(
    label="geometry-3",
    reference=lambda: _joints(ROTATION, 3.0, "lam32"),
    unit="m",
    rtol=1e-4, atol=1e-9,
    hint="At t = 3 s the rotation motion ends at phi = 2 phi* = pi/6 with G = O; "
         "use prp3lib.geometry.lam32 (angles in radians).",
    mistakes=[
        (lambda: _joints(ROTATION, 1.5, "lam32"),
         "That is t = 1.5 s (phi = pi/12). The motion reaches 2 phi* = pi/6 at t = 3 s."),
        (lambda: _pose(0.0, 0.0, 30.0, "lam32"),
         "phi must be in radians (pi/6), not degrees."),
        (lambda: -_joints(ROTATION, 3.0, "lam32"),
         "Check the sign: lam32 is positive along the platform edge direction d_i."),
        (lambda: _joints(ROTATION, 3.0, "lam32") + Robot().l0 / math.sqrt(3),
         "You added l0/sqrt(3): lam32 is counted from A3, the collar's place at the central configuration."),
    ],
))
