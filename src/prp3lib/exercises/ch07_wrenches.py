"""Answer checkers for chapter 7, Weight and inertia wrenches (eq. 19-22).

Labels ``wrenches-1`` ... ``wrenches-3``.
"""

from __future__ import annotations

import math

from ..robot import Robot
from . import Exercise, register


def _rest():
    from ..kinematics import inverse_kinematics
    from ..trajectory import PoseTrajectory
    return inverse_kinematics(Robot(), PoseTrajectory([0.0, 0.0, 0.0]), [0.0])


def _F1z_A():
    from ..wrenches import wrench_tree
    return float(wrench_tree(Robot(), _rest(), "A")[0][0][0, 2])


def _eps0():
    """phi''(0) of the rotation motion, phi* (pi/3)^2."""
    return (math.pi / 12.0) * (math.pi / 3.0) ** 2


def _M3in_z():
    from ..kinematics import inverse_kinematics
    from ..wrenches import body_wrenches_base
    from ..trajectory import CosineTrajectory
    kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=math.pi / 12.0), [0.0])
    return float(body_wrenches_base(Robot(), kin, "A", "inertia")[2][1][0, 2])


def _M2sum():
    from ..wrenches import wrench_tree
    from ..frames import u3
    kin = _rest()
    return float(sum(wrench_tree(Robot(), kin, j)[1][1] @ u3 for j in range(3))[0])


def _g_sin(m):
    r = Robot()
    return m * r.g * math.sin(math.pi / 3.0)


register(Exercise(
    label="wrenches-1",
    reference=_F1z_A,
    unit="N",
    rtol=1e-4,
    hint=("At rest every required force is the body's weight turned upwards, m g y0; leg A's tree "
          "carries slider A, collar A and the platform. Take the component along z1 = e_A."),
    mistakes=[
        (lambda: -_F1z_A(),
         "Sign of the weight: with y0 up the weight is -m g y0, so the required force is +m g y0 "
         "(the printed eq. 19 has the opposite sign; see the errata)."),
        (lambda: _g_sin(Robot().m1 + Robot().m2),
         "You left out the platform: in the paper's cut, the platform belongs to leg A's open tree."),
        (lambda: _g_sin(Robot().m1),
         "That is the slider alone; F1 accumulates the whole tree above A1 (eq. 21)."),
    ],
))

register(Exercise(
    label="wrenches-2",
    reference=_M3in_z,
    unit="N m",
    rtol=1e-3,
    hint=("In eq. (20) about A3: M = -(m3 rC x a_A3 + J_A3 eps). With G fixed, a_A3 = eps k x (A3 - G); "
          "the two terms combine into the moment about G."),
    mistakes=[
        (lambda: -Robot().J3_A3 * _eps0(),
         "You dropped the term -m3 rC x gamma of eq. (20): A3 accelerates even though G does not."),
        (lambda: (Robot().m3 * Robot().l0 ** 2 / 3.0 - Robot().J3) * _eps0(),
         "You used J3 about G where eq. (20) needs the inertia about A3, J3 + m3 l0^2 / 3 "
         "(robot.J3_A3)."),
        (lambda: -Robot().m3 * Robot().J3 * _eps0(),
         "m3 multiplies only the rC x gamma term of the moment, not J eps (an erratum of the printed "
         "eq. 20)."),
    ],
))

register(Exercise(
    label="wrenches-3",
    reference=_M2sum,
    unit="N m",
    rtol=1e-4,
    hint=("At rest only the platform's weight has a moment about a joint A2, and only in leg A's "
          "tree: the moment about A2 of leg A of m3 g y0 applied at G."),
    mistakes=[
        (lambda: 3.0 * _M2sum(),
         "The platform is counted once, in leg A's tree; legs B and C end at their collars."),
    ],
))
