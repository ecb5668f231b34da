"""Answer checkers for chapter 5, Accelerations (eq. 17-18), book/05-accelerations.md.

Examples
--------
>>> from prp3lib.exercises import check
>>> check("accelerations-2", 1.5).ok
False
"""

from __future__ import annotations

import math

import numpy as np

from ..robot import Robot
from . import Exercise, Param, register
from ._motions import kin, rotation, samples, vertical

S3 = math.sqrt(3.0)
#: s, the tolerance of the peak time: above the 0.005 s of an answer rounded to three significant
#: figures, below the sample spacing (duration / 300 >= 0.0067 s), so a neighbouring sample is refused.
PEAK_ATOL = 0.0055


def _gamma10_A(traj, t):
    return float(kin(traj, [t]).gamma10[0, 0])


def _peak_time(phi_amp_deg, duration=3.0, series="coriolis"):
    """The sample time at which |a share of gamma10^A| (or gamma10^A itself) is largest."""
    from ..accelerations import acceleration_terms
    t = samples(duration)
    k = kin(rotation(math.radians(phi_amp_deg), duration), t)
    values = k.gamma10[:, 0] if series == "total" else acceleration_terms(k)[series][0][:, 0]
    return float(t[int(np.argmax(np.abs(values)))])


def _ydd0(y_amp):
    """Vertical acceleration of G at t = 0 of the vertical motion, y* (pi/3)^2."""
    return y_amp * (math.pi / 3.0) ** 2


register(Exercise(
    label="accelerations-1",
    reference=lambda y_amp: _gamma10_A(vertical(y_amp), 0.0),
    unit="m/s^2",
    params={"y_amp": Param(0.010, 0.040, 0.030, 0.00002, "the amplitude y* (m)")},
    hint=("At t = 0 the robot is at rest in the central configuration, where edge A is "
          "horizontal: write gamma10 e_A + gamma32 d_A = a_G and keep the component that "
          "d_A does not have."),
    mistakes=[
        (lambda y_amp: _ydd0(y_amp) * math.sin(math.pi / 3.0),
         "You projected a_G on the rail (a_G . e_A). The collar can also slide along the platform "
         "edge, so solve the 2x2 system of eq. (17) instead of projecting."),
        (lambda y_amp: y_amp * 2.0 / S3,
         "That uses the amplitude y* instead of the acceleration of G: differentiate eq. (4) twice."),
        (lambda y_amp: _ydd0(y_amp),
         "That is the acceleration of G; the slider moves along its rail, at 60 degrees to y0."),
    ],
))

register(Exercise(
    label="accelerations-2",
    reference=_peak_time,
    unit="s",
    atol=PEAK_ATOL,
    params={"phi_amp_deg": Param(10, 20, 15, 0.5, "the rotation's amplitude phi* (deg)"),
            "duration": Param(2.0, 4.0, 3.0, 0.002, "the duration of the rotation (s), on 301 samples")},
    hint=("Split gamma10 of leg A into the four terms of eq. (17) over the whole motion, plot "
          "them, and read when the Coriolis share is largest in size: it needs both the "
          "collar's slip and the edge's turning rate."),
    mistakes=[
        (lambda phi_amp_deg, duration: duration / 2,
         "At half the duration the platform turns fastest, but the collar's slip v32 is still growing: "
         "the product v32 phi' peaks later."),
        (lambda phi_amp_deg, duration: _peak_time(phi_amp_deg, duration, "centripetal"),
         "That is when the centripetal share is largest; the question asks for the Coriolis one."),
        (lambda phi_amp_deg, duration: _peak_time(phi_amp_deg, duration, "total"),
         "That is when the whole gamma10^A is largest; the question asks for its Coriolis share."),
    ],
))

register(Exercise(
    label="accelerations-3",
    reference=lambda phi_amp_deg: _gamma10_A(rotation(math.radians(phi_amp_deg)), 0.0),
    unit="m/s^2",
    params={"phi_amp_deg": Param(5.0, 25.0, 15.0, 0.01, "the rotation's amplitude phi* (deg)")},
    hint=("At t = 0 the robot is at rest, so only the tangential term phi'' k x (A1 - G) is left "
          "on the right of eq. (17); solve the 2x2 system as in the first exercise."),
    mistakes=[
        (lambda phi_amp_deg: phi_amp_deg * (math.pi / 3.0) ** 2 * Robot().l0 / 3.0,
         "phi* must be entered in radians, not degrees."),
        (lambda phi_amp_deg: math.radians(phi_amp_deg) * Robot().l0 / 3.0,
         "That uses phi* instead of phi''(0) = phi* (pi/3)^2."),
    ],
))

register(Exercise(label="accelerations-4", kind="written"))
