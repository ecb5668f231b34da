"""Answer checkers for chapter 6, Virtual velocities (eq. 15-16).

Labels ``virtual-velocities-1`` ... ``virtual-velocities-5``.
"""

from __future__ import annotations

import math

import numpy as np

from ..robot import Robot
from . import Exercise, Param, register

#: The pose of the chapter used in exercise 3: (xG, yG, phi) in m, m, rad.
POSE = (0.01, 0.02, 0.1)


def _pose(phi_deg):
    return (0.0, 0.0, math.radians(phi_deg))


def _vv(q, robot=None):
    from ..kinematics import inverse_kinematics
    from ..trajectory import PoseTrajectory
    from ..velocities import virtual_velocities
    kin = inverse_kinematics(robot or Robot(), PoseTrajectory(q), [0.0])
    return virtual_velocities(kin.geom, cof=kin.cof)


def _vG(key, leg, q=POSE):
    vv = _vv(q)
    return np.array([vv.vG[key][0][0, leg], vv.vG[key][1][0, leg]])


def _ratio(leg, q=POSE):
    vv = _vv(q)
    return float(vv.omega["y"][0, leg] / vv.omega["a"][0, leg])


register(Exercise(
    label="virtual-velocities-1",
    reference=lambda l0: float(_vv((0.0, 0.0, 0.0), Robot(l0=l0)).omega["a"][0, 0]),
    unit="rad/s per m/s",
    params={"l0": Param(0.20, 0.40, 0.25, 0.0002, "the robot's size l0 (m)")},
    hint=("Add the three rows of K [vG; omega] = [n_i . u_i]: the normals n_i always add up to "
          "zero, and at the central configuration every (A1 - G) . d_i has the same value."),
    mistakes=[
        (lambda l0: 1.0 / (math.sqrt(3) * l0),
         "That is 1 / l (l the platform's edge): the lever arm (A1 - G) . d_i is l0 / (2 sqrt3), "
         "and the right side n_A . e_A is sqrt3 / 2."),
        (lambda l0: l0,
         "omega is the inverse of a length here: a unit slider speed over a lever arm."),
        (lambda l0: 1.0 / (3 * l0),
         "You kept only one row of K, or divided by 3 twice: the sum of the three rows gives "
         "3 (r . d) omega = sqrt3 / 2."),
    ],
))

register(Exercise(
    label="virtual-velocities-2",
    reference=lambda phi_deg: _vG("y", 1, _pose(phi_deg)),
    unit="m/s",
    params={"phi_deg": Param(-20, 12, 10, 0.02, "the platform's orientation phi (deg)")},      # not 15: there sets Y and A coincide
    hint=("Compute the virtual twists of the three sets for an input at leg B, draw G's virtual "
          "velocities as arrows, and compare the directions: set Y pushes the joint B2 across "
          "its rail."),
    mistakes=[
        (lambda phi_deg: _vG("a", 1, _pose(phi_deg)),
         "These are the actuator set's velocities (a unit slider speed); it and set Z give the same twist. "
         "Set Y translates B2 across the rail."),
        (lambda phi_deg: _vG("y", 0, _pose(phi_deg)),
         "That is leg A; the input is at leg B."),
    ],
))

register(Exercise(
    label="virtual-velocities-3",
    reference=lambda phi: _ratio(2, POSE[:2] + (phi,)),
    unit="(dimensionless)",
    params={"phi": Param(0.05, 0.20, 0.1, 0.0001, "the orientation phi of the chapter's pose (rad)")},
    hint=("Both twists solve K x = (right side) with the same K; only the right side differs, "
          "and it is the component of the input direction along the edge normal."),
    mistakes=[
        (lambda phi: 1.0 / _ratio(2, POSE[:2] + (phi,)),
         "That is omega_a / omega_y, the inverse ratio."),
    ],
))

register(Exercise(label="virtual-velocities-4", kind="written"))


def _row(key, leg, l0):
    """(vGx, vGy, omega, v32 A, v32 B, v32 C) of one set and input leg at the centre, (6,)."""
    vv = _vv((0.0, 0.0, 0.0), Robot(l0=l0))
    return np.array([vv.vG[key][0][0, leg], vv.vG[key][1][0, leg], vv.omega[key][0, leg],
                     *vv.v32[key][0, leg]])


register(Exercise(
    label="virtual-velocities-5",
    reference=lambda l0: _row("a", 0, l0),
    unit="m/s, m/s, rad/s, m/s, m/s, m/s (per m/s of slider A)",
    rtol=2e-3, atol=2e-3,
    params={"l0": Param(0.15, 0.60, 0.30, 0.01)},
    hint=("Six numbers in the order of the table. Solve the three rows of K [vG; omega] = "
          "(n_A . e_A) e_A by hand: add them for omega, then rows B and C give n_B . vG and "
          "n_C . vG. Each slip is v32_i = d_i . (vG + omega k x r_i - eta_i), with eta_A = e_A "
          "and eta_B = eta_C = 0."),
    mistakes=[
        (lambda l0: _row("y", 0, l0),
         "That is set Y's row (the collar pushed across the rail); set A moves slider A along it."),
        (lambda l0: _row("a", 1, l0),
         "That is the row of an input at leg B; the input is slider A."),
        (lambda l0: _row("a", 0, l0) + np.array([0.0, 0.0, 0.0, 0.5, 0.0, 0.0]),
         "The slip of collar A forgets the input: subtract eta_A = e_A in v32_A = d_A . (vG + "
         "omega k x r_A - eta_A)."),
    ],
))
