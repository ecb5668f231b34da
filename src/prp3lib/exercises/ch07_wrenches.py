"""Answer checkers for chapter 7, Weight and inertia wrenches (eq. 19-22).

Labels ``wrenches-1`` ... ``wrenches-5``.
"""

from __future__ import annotations

import math

from ..robot import Robot
from . import Exercise, Param, register
from ._motions import at_rest, kin, samples, vertical


def _rest(robot=None):
    return at_rest(robot=robot)


def _F1z_A(m3=None):
    """Component along rail A (z1) of leg A's accumulated force F1 at rest (N)."""
    from ..wrenches import wrench_tree
    robot = Robot() if m3 is None else Robot(m3=m3)
    return float(wrench_tree(robot, _rest(robot), "A")[0][0][0, 2])


def _F1z_A_motion(duration, y_amp=0.025, m3=3.0):
    """F1 . z1 of leg A along the vertical motion of amplitude ``y_amp`` and ``duration`` (N), (N,),
    the platform of mass ``m3``."""
    from ..wrenches import wrench_tree
    robot = Robot(m3=m3)
    k = kin(vertical(y_amp, duration), samples(duration), robot)
    return wrench_tree(robot, k, "A")[0][0][:, 2]


def _eps0(phi_amp_deg=15.0):
    """phi''(0) of the rotation motion, phi* (pi/3)^2."""
    return math.radians(phi_amp_deg) * (math.pi / 3.0) ** 2


def _M3in_z(phi_amp_deg=15.0):
    from ..kinematics import inverse_kinematics
    from ..wrenches import body_wrenches_base
    from ..trajectory import CosineTrajectory
    kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=math.radians(phi_amp_deg)), [0.0])
    return float(body_wrenches_base(Robot(), kin, "A", "inertia")[2][1][0, 2])


def _M2sum(m3=3.0):
    from ..wrenches import wrench_tree
    from ..frames import u3
    robot = Robot(m3=m3)
    kin = _rest(robot)
    return float(sum(wrench_tree(robot, kin, j)[1][1] @ u3 for j in range(3))[0])


def _g_sin(m):
    r = Robot()
    return m * r.g * math.sin(math.pi / 3.0)


register(Exercise(
    label="wrenches-1",
    reference=_F1z_A,
    unit="N",
    params={"m3": Param(3.5, 6.5, 4.0, 0.002, "the platform's mass m3 (kg)")},
    hint=("At rest every required force is the body's weight turned upwards, m g y0; leg A's tree "
          "carries slider A, collar A and the platform. Take the component along z1 = e_A."),
    mistakes=[
        (lambda m3: -_F1z_A(m3),
         "Sign of the weight: with y0 up the weight is -m g y0, so the required force is +m g y0."),
        (lambda m3: _g_sin(Robot().m1 + Robot().m2),
         "You left out the platform: in the paper's cut, the platform belongs to leg A's open tree."),
        (lambda m3: _g_sin(Robot().m1 + Robot().m2 + m3) / math.sin(math.pi / 3) * math.cos(math.pi / 3),
         "Rail A makes pi/3 with x0: the component of y0 along it is sin(pi/3), not cos(pi/3)."),
        (lambda m3: _F1z_A(),
         "That is the paper's 3 kg platform; use the mass of the statement."),
    ],
))

register(Exercise(
    label="wrenches-2",
    reference=_M3in_z,
    unit="N m",
    params={"phi_amp_deg": Param(5.0, 25.0, 15.0, 0.01, "the rotation's amplitude phi* (deg)")},
    hint=("In eq. (20) the moment about A3 has two parts, the transfer term of the mass centre and "
          "the inertia about A3; with G fixed, A3 accelerates, and the two parts combine."),
    mistakes=[
        (lambda phi_amp_deg: -Robot().J3_A3 * _eps0(phi_amp_deg),
         "You dropped the term -m3 rC x gamma of eq. (20): A3 accelerates even though G does not."),
        (lambda phi_amp_deg: (Robot().m3 * Robot().l0 ** 2 / 3.0 - Robot().J3) * _eps0(phi_amp_deg),
         "You used J3 about G where eq. (20) needs the inertia about A3, J3 + m3 l0^2 / 3."),
        (lambda phi_amp_deg: -Robot().m3 * Robot().J3 * _eps0(phi_amp_deg),
         "m3 multiplies only the rC x gamma term of the moment, not J eps (an erratum of the printed "
         "eq. 20)."),
    ],
))

register(Exercise(
    label="wrenches-3",
    reference=_M2sum,
    unit="N m",
    params={"m3": Param(3.5, 6.5, 5.0, 0.002, "the platform's mass m3 (kg)")},
    hint=("At rest only the platform's weight has a moment about a joint A2, and only in leg A's "
          "tree: the moment about A2 of leg A of m3 g y0 applied at G."),
    mistakes=[
        (lambda m3: 3.0 * _M2sum(m3),
         "The platform is counted once, in leg A's tree; legs B and C end at their collars."),
        (lambda m3: _M2sum(),
         "That is the paper's 3 kg platform; use the mass of the statement."),
    ],
))

register(Exercise(
    label="wrenches-4",
    reference=lambda duration, y_amp, m3: float(_F1z_A_motion(duration, y_amp, m3).max()),
    unit="N",
    params={"duration": Param(0.5, 1.5, 1.5, 0.001, "the duration of the lift (s)"),
            "y_amp": Param(0.010, 0.050, 0.025, 0.0001, "the amplitude y* of the lift (m)"),
            "m3": Param(2.0, 6.0, 3.0, 0.01, "the platform's mass m3 (kg)")},
    hint=("Accumulate the required wrenches of leg A's tree at every sample of the faster lift and "
          "plot the component of F1 along the rail; compare it with its value at rest."),
    mistakes=[
        (lambda duration, y_amp, m3: _F1z_A(m3),
         "That is the value at rest (the weights alone); the lift adds the inertia forces, "
         "largest when the acceleration is."),
        (lambda duration, y_amp, m3: float(_F1z_A_motion(duration, y_amp, m3).min()),
         "That is the smallest value, at the end of the motion (the deceleration)."),
        (lambda duration, y_amp, m3: float(_F1z_A_motion(duration, y_amp, m3).max()) - _F1z_A(m3),
         "That is the inertial part only; the question asks for the whole component."),
    ],
))

register(Exercise(label="wrenches-5", kind="written"))
