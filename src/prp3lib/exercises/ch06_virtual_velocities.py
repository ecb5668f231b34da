"""Answer checkers for chapter 6, Virtual velocities (eq. 15-16).

Labels ``virtual-velocities-1`` ... ``virtual-velocities-3``.
"""

from __future__ import annotations

import math

import numpy as np

from ..robot import Robot
from . import Exercise, register

#: The pose used in exercises 2 and 3: (xG, yG, phi) in m, m, rad.
POSE = (0.01, 0.02, 0.1)


def _vv(q):
    from ..kinematics import inverse_kinematics
    from ..trajectory import PoseTrajectory
    from ..velocities import virtual_velocities
    kin = inverse_kinematics(Robot(), PoseTrajectory(q), [0.0])
    return virtual_velocities(kin.geom, cof=kin.cof)


def _vG(key, leg, q=POSE):
    vv = _vv(q)
    return np.array([vv.vG[key][0][0, leg], vv.vG[key][1][0, leg]])


def _ratio(leg, q=POSE):
    vv = _vv(q)
    return float(vv.omega["y"][0, leg] / vv.omega["a"][0, leg])


register(Exercise(
    label="virtual-velocities-1",
    reference=lambda: float(_vv((0.0, 0.0, 0.0)).omega["a"][0, 0]),
    unit="rad/s per m/s",
    rtol=1e-4,
    hint=("Add the three rows of K [vG; omega] = [n_i . u_i]: the normals n_i always add up to "
          "zero, and at the central configuration every (A1 - G) . d_i has the same value."),
    mistakes=[
        (lambda: 1.0 / Robot().l,
         "That is 1 / l (and also set y's omega at this pose): the lever arm (A1 - G) . d_i is "
         "l0 / (2 sqrt3), and the right side n_A . e_A is sqrt3 / 2."),
    ],
))

register(Exercise(
    label="virtual-velocities-2",
    reference=lambda: _vG("y", 1),
    unit="m/s",
    rtol=1e-3,
    hint=("vv = virtual_velocities(kin.geom); the components of G's virtual velocity for set y are "
          "vv.vG['y'][0] and vv.vG['y'][1], column 1 for leg B."),
    mistakes=[
        (lambda: _vG("a", 1),
         "These are set a's velocities (a unit slider speed). Set y translates A2 across the rail; "
         "the printed eq. (24) makes the same slip (see the errata)."),
        (lambda: _vG("y", 0),
         "That is leg A (column 0); leg B is column 1."),
        (lambda: _vG("y", 1, (POSE[0], POSE[1], math.radians(POSE[2]))),
         "phi = 0.1 is already in radians; do not convert it."),
    ],
))

register(Exercise(
    label="virtual-velocities-3",
    reference=lambda: _ratio(2),
    unit="",
    rtol=1e-4,
    hint=("Both twists solve K x = (n_j . u_j) e_j with the same K; only the right side differs: "
          "n_j . y1 = cos(phi - pi/3), n_j . e_j = -sin(phi - pi/3)."),
    mistakes=[
        (lambda: 1.0 / _ratio(2),
         "That is omega_a / omega_y, the inverse ratio."),
    ],
))
