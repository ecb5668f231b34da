"""Checkers for the exercises of chapter 12 (forward dynamics and control)."""

import functools

import numpy as np

from ..robot import Robot
from . import Exercise, Param, register

WN = 20.0


def _growth_at_top(y_top=0.05):
    """Largest open-loop eigenvalue (1/s) at rest at the end pose of the vertical lift."""
    from ..dynamics import open_loop_eigenvalues
    return float(open_loop_eigenvalues(Robot(), [0.0, y_top, 0.0])[0, 0].real)


def _growth_at_centre():
    from ..dynamics import open_loop_eigenvalues
    return float(open_loop_eigenvalues(Robot(), [0.0, 0.0, 0.0])[0, 0].real)


def _sag(wn, model_mass):
    """Steady sag of G (m) at the centre when the model's platform is 20 % light: M_q^-1 dQ / wn^2."""
    from ..dynamics import pose_mass_matrix
    r = Robot()
    model = r.replace(m3=0.8 * r.m3)
    Mq = pose_mass_matrix(model if model_mass else r, [0.0, 0.0, 0.0])[0]
    dQ = np.array([0.0, 0.2 * r.m3 * r.g, 0.0])
    return float(np.linalg.solve(Mq, dQ)[1] / wn ** 2)


def _kp_for(error_mm=1.0):
    """Slider stiffness (N/m) that keeps slider A within ``error_mm`` of its plan at rest, PD alone."""
    from ..dynamics import bias_forces
    return float(bias_forces(Robot(), [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])[0] / (1e-3 * error_mm))


register(Exercise(
    label="control-1",
    reference=_growth_at_top,
    unit="1/s",
    params={"y_top": Param(0.010, 0.100, 0.050, 0.00002, "the height y of the end pose (m)")},
    hint=("Linearise the motion with the static forces held at the end pose of the lift, at rest: "
          "the growth rate is the largest real part among the eigenvalues of the state matrix."),
    mistakes=[
        (lambda y_top: _growth_at_centre(),
         "That is the value at the central configuration; the exercise asks at the end pose of "
         "the lift, at the height of the statement."),
    ],
))

register(Exercise(
    label="control-2",
    reference=lambda wn: _sag(wn, True),
    params={"wn": Param(10.0, 40.0, WN, 0.02, "the bandwidth omega_n (rad/s)")},
    unit="m",
    hint=("At rest the feedback must make up the weight that the model misses, 0.2 m3 g, through "
          "the model's mass along y_G times wn squared."),
    mistakes=[
        (lambda wn: _sag(wn, False),
         "You used the true masses; the controller multiplies by its model's matrix, "
         "whose platform is 20 % light."),
        (lambda wn: 0.2 * Robot().m3 * Robot().g / (0.8 * Robot().m3 * wn ** 2),
         "That counts the platform's mass only; two sliders and two collars also move with y_G "
         "at the centre."),
    ],
))

register(Exercise(
    label="control-3",
    reference=_kp_for,
    unit="N/m",
    params={"error_mm": Param(0.5, 2.0, 1.5, 0.001, "the allowed error of slider A (mm)")},
    hint=("Without a model the PD loop alone carries the static force of slider A: its stiffness "
          "times the error equals that force at rest."),
    mistakes=[
        (lambda error_mm: Robot().mass * Robot().g / 3 / (1e-3 * error_mm),
         "A third of the total weight is not slider A's share: its rail is inclined and the "
         "legs share the weight unequally (compute the static forces)."),
    ],
))

register(Exercise(label="control-4", kind="written"))


def _t_max(wn, zeta):
    """Largest stable sampling period (s) of a unit mass under a held PD law of bandwidth wn, damping zeta."""
    from ..control import gains, largest_stable_period
    return largest_stable_period(*gains(wn, zeta))


register(Exercise(
    label="control-5",
    reference=_t_max,
    unit="s",
    params={"wn": Param(10.0, 60.0, 20.0, 0.5), "zeta": Param(0.30, 1.50, 1.00, 0.01)},
    hint="Write Phi = A - B K for one period of the held force, then Jury's conditions on "
         "z^2 + a1 z + a0: P(1) > 0, P(-1) > 0 and |a0| < 1; the smallest bound on T is the answer.",
    mistakes=[
        (lambda wn, zeta: 1.0 / _t_max(wn, zeta),
         "That is a sampling rate (1/s), the inverse of the period asked for."),
        (lambda wn, zeta: 2.0 * np.pi / wn,
         "That is the period of the undamped oscillation, 2 pi / wn; the limit comes from Jury's "
         "conditions on the characteristic polynomial of Phi."),
    ],
))


# ---------------------------------------------------------------- a real robot's forces
def _friction_power(vy, Fc, cv):
    """Power (W) the three rails' friction dissipates as the platform rises at vy through the centre."""
    from ..dynamics import slider_states
    _, v = slider_states(Robot(), [0.0, 0.0, 0.0], [0.0, vy, 0.0])
    return float(Robot(coulomb=Fc, viscous=cv).friction(v) @ v)


register(Exercise(
    label="control-7",
    reference=_friction_power,
    unit="W",
    params={"vy": Param(0.05, 0.20, 0.10, 0.01, "the platform's rate up y0 (m/s)"),
            "Fc": Param(0.5, 5.0, 3.0, 0.1, "the Coulomb force of each rail (N)"),
            "cv": Param(8.0, 20.0, 10.0, 0.5, "the viscous coefficient of each rail (N s/m)")},
    hint=("Find each slider's rate from the platform's by eq. (14) at the central configuration; "
          "each rail dissipates its friction force times its slider's speed."),
    mistakes=[
        (lambda vy, Fc, cv: 3.0 * (Fc * vy + cv * vy * vy),
         "You gave every slider the platform's rate; the sliders move along inclined or "
         "horizontal rails, at other rates (eq. 14)."),
        (lambda vy, Fc, cv: _friction_power(vy, Fc, 0.0),
         "That is the Coulomb part alone; the viscous force adds c_v v10^2 on every rail."),
    ],
))


@functools.lru_cache(maxsize=512)
def _payload_error(mp):
    """Largest error of G (m) along the vertical lift under computed force blind to a payload mp at G."""
    from ..control import payload_study
    from ..trajectory import CosineTrajectory
    return float(payload_study(Robot(), CosineTrajectory(y_amp=0.025), [mp], WN).error_G[0])


register(Exercise(
    label="control-8",
    reference=_payload_error,
    unit="m",
    params={"mp": Param(0.2, 2.0, 0.6, 0.005, "the payload's mass m_p (kg)")},
    hint=("Simulate the robot that carries the payload under computed force with the nominal "
          "model; the error settles where the feedback makes up the payload's weight."),
    mistakes=[
        (lambda mp: mp * Robot().g / (Robot().m3 * WN ** 2),
         "That divides by the platform's mass alone; sliders and collars also move with G "
         "(the pose mass matrix)."),
        (lambda mp: 1e3 * _payload_error(mp),
         "That is in millimetres; the answer is asked in metres."),
    ],
))


def _pd_limit(wn, y):
    """Largest stable sampling period (s) of the chapter's joint PD loop holding (0, y, 0) at rest."""
    from ..control import JointPD, gains
    from ..linearisation import stable_period_limit
    from ..trajectory import PoseTrajectory
    r = Robot()
    return stable_period_limit(r, JointPD(r, PoseTrajectory([0.0, y, 0.0]), *gains(wn, mass=r.mass / 3)))


register(Exercise(
    label="control-6",
    reference=_pd_limit,
    unit="s",
    params={"wn": Param(10.0, 40.0, 25.0, 0.5, "the bandwidth omega_n (rad/s)"),
            "y": Param(-0.020, 0.050, 0.030, 0.001, "the height y of the held pose (m)")},
    hint=("Linearise the robot with its PD loop about the held pose, hold the forces over a "
          "period (the one-step matrix Phi), and find the first period at which the spectral "
          "radius of Phi reaches 1."),
    mistakes=[
        (lambda wn, y: 1.0 / wn,
         "That is the limit of one axis with the nominal mass m_tot / 3, 1 / wn; the robot's "
         "slowest axis carries more than that mass per unit of slider gain."),
        (lambda wn, y: 1.0 / _pd_limit(wn, y),
         "That is a sampling rate (1/s), the inverse of the period asked for."),
    ],
))
