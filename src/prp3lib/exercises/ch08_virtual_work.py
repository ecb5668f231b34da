"""Answer checkers for chapter 8, Virtual work (eq. 23-25).

Labels ``virtual-work-1`` ... ``virtual-work-5``.
"""

from __future__ import annotations

import math

import numpy as np

from ..robot import Robot
from . import Exercise, Param, register
from ._motions import at_rest, samples, vertical

#: The pose of exercise 3: xG, yG in m, phi in degrees (as stated in the book).
POSE3_DEG = (0.01, 0.02, 6.0)


def _rest_f10(q, robot=None):
    from ..virtual_work import inverse_dynamics
    return inverse_dynamics(robot or Robot(), None, [0.0], kin=at_rest(q, robot)).f10[0]


def _central_parts(m3=3.0):
    """(platform part, slider+collar part) of f10 at the central configuration."""
    r = Robot(m3=m3)
    from ..velocities import inverse_jacobian
    J = np.linalg.inv(inverse_jacobian(r, np.zeros((3, 1)))[0])
    return r.m3 * r.g * J[1], (r.m1 + r.m2) * r.g * np.sin(r.alpha)


def _inertial_part(leg=0, y_amp=0.025):
    """f10 minus its static value, at every sample of the vertical motion (N), (N,)."""
    from ..virtual_work import inverse_dynamics, static_actuator_forces
    r, t = Robot(), samples()
    dyn = inverse_dynamics(r, vertical(y_amp), t)
    static = np.array([static_actuator_forces(r, q) for q in dyn.kin.q.T])
    return dyn.f10[:, leg] - static[:, leg]


def _pose3(phi_deg=POSE3_DEG[2], rad=True):
    x, y, _ = POSE3_DEG
    return (x, y, math.radians(phi_deg) if rad else phi_deg)


def _static_parts(q):
    r = Robot()
    from ..velocities import inverse_jacobian
    J = np.linalg.inv(inverse_jacobian(r, np.asarray(q, float).reshape(3, 1))[0])
    return J, r.m3 * r.g, (r.m1 + r.m2) * r.g * np.sin(r.alpha)


register(Exercise(
    label="virtual-work-1",
    reference=lambda m3: _rest_f10((0.0, 0.0, 0.0), Robot(m3=m3)),
    unit="N",
    params={"m3": Param(4.0, 6.5, 5.0, 0.002, "the platform's mass m3 (kg)")},
    hint=("Three numbers, legs A, B, C. At rest the virtual work of the actuators balances that "
          "of the weights: the platform's share goes through the y_G row of the Jacobian, and "
          "each slider and collar hangs on its own rail."),
    mistakes=[
        (lambda m3: -_rest_f10((0.0, 0.0, 0.0), Robot(m3=m3)),
         "All signs are reversed: the weight is -m g y0 with y0 up, and f10 is the force of the "
         "actuator on the slider along e_i."),
        (lambda m3: _central_parts(m3)[0],
         "Only the platform's weight: the sliders and collars are lifted too, (m1 + m2) g sin(alpha_i)."),
        (lambda m3: _central_parts(m3)[1],
         "Only the sliders and collars: the platform's weight reaches the actuators through the "
         "collars (the term m3 g J[1, i])."),
        (lambda m3: _rest_f10((0.0, 0.0, 0.0)),
         "Those are the forces for the paper's 3 kg platform; use the mass of the statement."),
    ],
))

register(Exercise(
    label="virtual-work-2",
    reference=lambda y_amp: float(np.abs(_inertial_part(0, y_amp)).max()),
    unit="N",
    params={"y_amp": Param(0.010, 0.040, 0.025, 0.00002, "the amplitude y* of the lift (m)")},
    hint=("Along the motion, subtract from each actuator force the static force that would hold "
          "the robot at rest at the same pose; plot what is left and find its largest size."),
    mistakes=[
        (lambda y_amp: float(abs(_inertial_part(0, y_amp)[-1])),
         "That is the value at the end of the motion; look over the whole motion."),
        (lambda y_amp: float(np.abs(_inertial_part(1, y_amp)).max()),
         "That is leg B; the question is about leg A."),
    ],
))

register(Exercise(
    label="virtual-work-3",
    reference=lambda phi_deg: _rest_f10(_pose3(phi_deg)),
    unit="N",
    params={"phi_deg": Param(2.0, 10.0, 6.0, 0.005, "the orientation phi of the pose (deg)")},
    hint=("The statics formula needs the y_G row of the Jacobian J, the inverse of J^-1 at the "
          "pose (angles in radians)."),
    mistakes=[
        (lambda phi_deg: _rest_f10(_pose3(phi_deg, rad=False)),
         "phi = 6 degrees was used as 6 rad: convert it to radians."),
        (lambda phi_deg: (lambda J, a, b: a * J[:, 1] + b)(*_static_parts(_pose3(phi_deg))),
         "You used the column J[:, 1]; the virtual work f . dlam = m3 g dyG needs the row J[1] "
         "(dyG = J[1] . dlam)."),
        (lambda phi_deg: (lambda J, a, b: a * J[1])(*_static_parts(_pose3(phi_deg))),
         "Only the platform's weight: add (m1 + m2) g sin(alpha_i) for the slider and collar of each leg."),
    ],
))

register(Exercise(label="virtual-work-4", kind="written"))


def _push(m_v, psi_deg, route="vw"):
    from ..trammel import trammel_newton, trammel_virtual_work
    f = trammel_virtual_work if route == "vw" else trammel_newton
    return f(1.0, m_v, 0.5, math.radians(psi_deg))[0]


register(Exercise(
    label="virtual-work-5",
    reference=lambda m_v, psi_deg: _push(m_v, psi_deg),
    unit="N",
    params={"m_v": Param(0.5, 8.0, 2.0, 0.25), "psi_deg": Param(50, 80, 60, 1)},   # not 45: there tan = cot
    hint=("One virtual motion with the rod intact, d psi: write dx_H and dy_V from x_H = L cos psi "
          "and y_V = L sin psi, and the virtual work of Q (along -x) and of the weight m_V g "
          "(along -y). The rails' and the rod's forces do no work in total."),
    mistakes=[
        (lambda m_v, psi_deg: m_v * 9.81 * math.tan(math.radians(psi_deg)),
         "tan instead of cot: the ratio dy_V / dx_H is -cos psi / sin psi."),
        (lambda m_v, psi_deg: m_v * 9.81 / math.sin(math.radians(psi_deg)),
         "That is the force in the rod (the motion with the rod cut); Q is the push on block H."),
        (lambda m_v, psi_deg: -_push(m_v, psi_deg),
         "The sign: Q is counted positive towards the corner, along -x, where it holds block V up."),
    ],
))
