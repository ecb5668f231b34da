"""Checkers for the exercises of chapter 10 (validation: energy, finite differences, other routes)."""

import math

import numpy as np

from ..robot import Robot
from ..trajectory import CosineTrajectory
from . import Exercise, Param, register
from ._motions import kin, vertical

#: The general motion of the exercises: a translation and a rotation together.
COMBINED = dict(x_amp=0.02, y_amp=0.025, phi_amp=math.pi / 12, duration=3.0)


def _total_power(t=1.0):
    from ..virtual_work import inverse_dynamics
    return float(inverse_dynamics(Robot(), CosineTrajectory(**COMBINED), [t]).p10.sum())


def _difference(kind, t=1.0, h=1e-3):
    """A finite difference of the energy at t: "forward" (E(t+h) - E(t)) / h or "central" (W)."""
    from ..crosschecks import energy
    r = Robot()
    times = [t, t + h] if kind == "forward" else [t - h, t + h]
    e = energy(r, kin(CosineTrajectory(**COMBINED), times, r))
    return float((e[1] - e[0]) / (times[1] - times[0]))


def _kinetic_vertical(y_amp, t):
    from ..crosschecks import kinetic_energy
    r = Robot()
    return float(kinetic_energy(r, kin(vertical(y_amp), [t], r))[0])


def _ydot(y_amp, t):
    return y_amp * math.pi / 3 * math.sin(math.pi * t / 3)


def _step_ratio(r=2.0, h=1e-2):
    from ..crosschecks import fd_step_study
    err = fd_step_study(Robot(), CosineTrajectory(phi_amp=math.pi / 12), np.linspace(0.1, 2.9, 29),
                        [h, h / r], quantity="v10")
    return float(err[0, 0] / err[1, 0])


def _missing_j2_residual(collars=3, phi_amp_deg=15.0):
    from ..crosschecks import power_balance_residual
    from ..virtual_work import inverse_dynamics
    r = Robot()
    dyn = inverse_dynamics(r, CosineTrajectory(phi_amp=math.radians(phi_amp_deg)), np.linspace(0.0, 3.0, 301))
    k = dyn.kin
    return float(np.abs(power_balance_residual(r, dyn) + collars * r.J2 * k.qd[2] * k.qdd[2]).max())


register(Exercise(
    label="validation-1",
    reference=lambda t: _difference("forward", t) - _total_power(t),
    unit="W",
    params={"t": Param(0.5, 2.5, 1.0, 0.002, "the time t of the differences (s)")},
    hint=("Form both differences of the energy with the same step and subtract from each the "
          "actuators' power from virtual work at the same instant; the forward one is first order."),
    mistakes=[
        (lambda t: _difference("central", t) - _total_power(t),
         "That is the error of the central difference; the question asks for the forward one."),
        (lambda t: _difference("forward", t),
         "That is the forward difference itself; give its error, the difference minus the power."),
        (lambda t: _total_power(t) - _difference("forward", t),
         "Check the order of the subtraction: forward difference minus power."),
    ],
))

register(Exercise(
    label="validation-2",
    reference=_step_ratio,
    unit="(dimensionless)",
    params={"r": Param(1.5, 4.0, 2.0, 0.001, "the factor r by which the step h = 0.01 s is divided")},
    hint="Run the step study for the two steps and divide leg A's larger error by its smaller one.",
    mistakes=[
        (lambda r: r,
         "A ratio of r is the behaviour of a first-order (one-sided) difference; the central "
         "difference is second order."),
        (lambda r: 1.0 / r ** 2, "You divided the small error by the large one: give error(h) / error(h/r)."),
    ],
))

register(Exercise(
    label="validation-3",
    reference=lambda phi_amp_deg: _missing_j2_residual(3, phi_amp_deg),
    unit="W",
    params={"phi_amp_deg": Param(5.0, 25.0, 15.0, 0.01, "the rotation's amplitude phi* (deg)")},
    hint="Leaving a term out of E leaves its rate out of dE/dt: the residual grows by that rate.",
    mistakes=[
        (lambda phi_amp_deg: _missing_j2_residual(1, phi_amp_deg),
         "That is one collar's term; the robot has three collars, all turning with the platform."),
    ],
))

register(Exercise(
    label="validation-4",
    reference=_kinetic_vertical,
    unit="J",
    params={"y_amp": Param(0.010, 0.040, 0.020, 0.0001, "the amplitude y* (m)"),
            "t": Param(0.5, 2.5, 1.5, 0.01, "the time t (s)")},
    hint=("In a translation nothing turns: add (1/2) m v^2 of the seven bodies, with the slider "
          "speeds of chapter 4 (each collar moves with its slider)."),
    mistakes=[
        (lambda y_amp, t: 0.5 * Robot().m3 * _ydot(y_amp, t) ** 2,
         "That is the platform alone; the sliders and collars move too."),
        (lambda y_amp, t: 0.5 * Robot().mass * _ydot(y_amp, t) ** 2,
         "Not every body moves at the speed of G: the sliders run along their rails at "
         "(2, -1, -1) ydot / sqrt(3)."),
        (lambda y_amp, t: _kinetic_vertical(y_amp, t) * (3 / math.pi) ** 2,
         "You forgot the factor pi/3 of the chain rule in ydot."),
    ],
))

register(Exercise(label="validation-5", kind="written"))
