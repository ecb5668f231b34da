"""Answer checkers for chapter 5, Accelerations (eq. 17-18).

Labels ``accelerations-1`` ... ``accelerations-3`` (book labels ``ex-accelerations-N``).
The references are computed by prp3lib with the default :class:`~prp3lib.robot.Robot`.
"""

from __future__ import annotations

import math

from ..robot import Robot
from ..trajectory import CosineTrajectory
from . import Exercise, register

#: The paper's two motions (eq. 4 with the data after Fig. 4-5).
VERTICAL = dict(y_amp=0.025)
ROTATION = dict(phi_amp=math.pi / 12.0)


def _kin(t, **amp):
    from ..kinematics import inverse_kinematics
    return inverse_kinematics(Robot(), CosineTrajectory(**amp), [t])


def _gamma10_A(t, *, coriolis=1.0, **amp):
    """gamma10 of leg A at time t, with the Coriolis term of eq. (17) scaled by ``coriolis``."""
    from ..accelerations import acceleration_terms
    kin = _kin(t, **amp)
    parts = acceleration_terms(kin)
    return float(kin.gamma10[0, 0] - (1.0 - coriolis) * parts["coriolis"][0][0, 0])


def _ay0():
    """Vertical acceleration of G at t = 0 of the vertical motion, y* (pi/3)^2."""
    return VERTICAL["y_amp"] * (math.pi / 3.0) ** 2


register(Exercise(
    label="accelerations-1",
    reference=lambda: _gamma10_A(0.0, **VERTICAL),
    unit="m/s^2",
    rtol=1e-3,
    hint=("At t = 0 the robot is at rest in the central configuration, where edge A is "
          "horizontal (d_A = x0). Write gamma10 e_A + gamma32 d_A = a_G and keep the y component."),
    mistakes=[
        (lambda: _ay0() * math.sin(math.pi / 3.0),
         "You projected a_G on the rail (a_G . e_A). The collar can also slide along the platform "
         "edge, so solve the 2x2 system of eq. (17) instead of projecting."),
        (lambda: VERTICAL["y_amp"] * 2.0 / math.sqrt(3.0),
         "That uses the amplitude y* instead of the acceleration of G: differentiate eq. (4) twice, "
         "y''(0) = y* (pi/3)^2."),
    ],
))

register(Exercise(
    label="accelerations-2",
    reference=lambda: _gamma10_A(1.5, **ROTATION),
    unit="m/s^2",
    rtol=1e-3,
    hint=("Use inverse_kinematics with CosineTrajectory(phi_amp=np.pi / 12) at t = 1.5 s and read "
          "gamma10[0, 0] (leg A is column 0)."),
    mistakes=[
        (lambda: _gamma10_A(1.5, coriolis=0.0, **ROTATION),
         "This is gamma10 without the Coriolis term -2 v32 phi' k x d of eq. (17): at t = 1.5 s the "
         "collar slides fastest along the turning edge, and the term even changes the sign."),
        (lambda: _gamma10_A(1.5, coriolis=0.5, **ROTATION),
         "You kept only half of the Coriolis term: the edge turns while the collar slides along it "
         "(one v32 phi' k x d), and the slide itself is carried round (a second one): factor 2."),
    ],
))

register(Exercise(
    label="accelerations-3",
    reference=lambda: _gamma10_A(0.0, **ROTATION),
    unit="m/s^2",
    rtol=1e-3,
    hint=("At t = 0 phi' = 0 and v32 = 0, so only the tangential term phi'' k x (A1 - G) is left; "
          "at the central configuration A1 - G of leg A is (l0 / (2 sqrt3), -l0 / 2)."),
    mistakes=[
        (lambda: 15.0 * (math.pi / 3.0) ** 2 * Robot().l0 / 3.0,
         "phi* = 15 degrees must be entered in radians, pi/12."),
        (lambda: ROTATION["phi_amp"] * Robot().l0 / 3.0,
         "That uses phi* instead of phi''(0) = phi* (pi/3)^2."),
    ],
))
