"""Checkers for the exercises of chapter 3, inverse geometry (book/03-geometry.md).

Examples
--------
>>> from prp3lib.exercises import check
>>> check("geometry-2", 0.5).ok
False
"""

import math

import numpy as np

from ..geometry import leg_geometry
from ..robot import Robot
from ..singularities import reach
from . import Exercise, Param, register
from ._motions import vertical

S3 = math.sqrt(3.0)
PHI_3 = math.pi / 12            # geometry-3: the pose (x, 0, pi/12)


def _height(y_amp, t):
    """y of G at time t of the vertical motion, eq. (4)."""
    return float(vertical(y_amp).evaluate([t])[0][1, 0])


def _joints(q, which):
    g = leg_geometry(Robot(), np.reshape(np.asarray(q, dtype=float), (3, 1)), check=False)
    return getattr(g, which)[0]


register(Exercise(
    label="geometry-1",
    reference=lambda y_amp, t: _joints((0.0, _height(y_amp, t), 0.0), "lam10"),
    unit="m",
    params={"y_amp": Param(0.010, 0.040, 0.020, 0.0001, "the amplitude y* (m)"),
            "t": Param(2.0, 3.0, 2.0, 0.01, "the time t (s)")},
    hint="First the height of G from the cosine law of eq. (4) at that time; then, with phi = 0 and "
         "x = 0, each rail equation of eq. (10) gives lambda10 from the rail angle alone.",
    mistakes=[
        (lambda y_amp, t: _joints((0.0, y_amp, 0.0), "lam10"),
         "You used the amplitude y* as the height of G: the law is y = y* (1 - cos(pi t / 3))."),
        (lambda y_amp, t: _joints((0.0, _height(y_amp, t), 0.0), "lam10") + Robot().l0 / S3,
         "You added l0/sqrt(3): lambda10 is counted from the slider's central position, a third "
         "of the way along the rail."),
        (lambda y_amp, t: _joints((0.0, _height(y_amp, t), 0.0), "lam32"),
         "Those are the collar displacements lambda32; the question asks for the sliders, lambda10."),
        (lambda y_amp, t: _height(y_amp, t) / S3 * np.array([1.0, -2.0, -2.0]) / 2 * 2,
         "Leg A's rail is the steep one (alpha_A = pi/3): it takes the larger share, 2 y / sqrt(3)."),
    ],
))

register(Exercise(
    label="geometry-2",
    reference=lambda phi_deg, x0: -reach(Robot(), (0.0, -1.0), math.radians(phi_deg), start=(x0, 0.0)),
    unit="m",
    params={"phi_deg": Param(0.0, 45.0, 0.0, 0.01, "the platform's fixed orientation phi (deg)"),
            "x0": Param(-0.05, 0.05, 0.0, 0.0001, "the vertical line x = x0 along which G moves (m)")},
    hint="At a fixed phi every joint value is linear in the position of G (eq. 10): plot the six "
         "joint values against y along x = x0 with the stroke limits and find the first crossing "
         "on the way down.",
    mistakes=[
        (lambda phi_deg, x0: -Robot().l0,
         "y = -l0 is the base vertex A0; a joint reaches its stroke end well before that."),
        (lambda phi_deg, x0: -Robot().l0 / S3,
         "-l0/sqrt(3) is a stroke limit of lambda, not a position of G."),
        (lambda phi_deg, x0: reach(Robot(), (0.0, 1.0), math.radians(phi_deg), start=(x0, 0.0)),
         "That is the highest point (moving up); the question asks how far down G can go."),
    ],
))

register(Exercise(
    label="geometry-3",
    reference=lambda x: _joints((x, 0.0, PHI_3), "lam32"),
    unit="m",
    params={"x": Param(0.025, 0.045, 0.035, 0.00002, "the position x of G (m)")},
    hint="Eq. (10) for each leg is a 2x2 linear system in (lambda10, lambda32): the platform "
         "point on the edge must coincide with the point on the rail.",
    mistakes=[
        (lambda x: _joints((x, 0.0, PHI_3), "lam10"),
         "Those are the slider displacements lambda10; the question asks for the collars, lambda32."),
        (lambda x: _joints((0.0, 0.0, PHI_3), "lam32"),
         "That is the pose with G = O; the platform is shifted along x0 here."),
        (lambda x: _joints((x, 0.0, 15.0), "lam32"),
         "phi must be in radians (pi/12), not degrees."),
        (lambda x: _joints((x, 0.0, PHI_3), "lam32") + Robot().l0 / S3,
         "You added l0/sqrt(3): lambda32 is counted from A3, the collar's place at the central "
         "configuration."),
    ],
))

register(Exercise(label="geometry-4", kind="written"))


# ---------------------------------------------------------------- the direct problem
def _pose_of_sliders(a, b, c):
    """The robot's pose (xG, yG, phi) for the slider positions (a, b, c), by forward_kinematics."""
    from ..direct_kinematics import forward_kinematics
    return forward_kinematics(Robot(), [a, b, c]).q


def _pose_with_g_at_o(a, b, c):
    q = _pose_of_sliders(a, b, c).copy()
    q[:2] = 0.0
    return q


register(Exercise(
    label="geometry-5",
    reference=_pose_of_sliders,
    unit="m, m, rad",
    params={"a": Param(0.040, 0.080, 0.060, 0.005), "b": Param(-0.010, 0.030, 0.010, 0.005),
            "c": Param(-0.010, 0.030, -0.005, 0.005)},
    hint="The sum of the three closures, each crossed with its edge, gives one equation in phi "
         "alone, whose useful root is tan((phi - pi/3)/2) = (2 sum lambda10 - sqrt3 l0) / (3 l0); "
         "then the closures of legs A and B crossed with their edges are two linear equations in G.",
    mistakes=[
        (lambda a, b, c: np.array([0.0, 0.0, math.pi / 3]),
         "That is the other root, phi = pi/3: the platform lying on the base, a singular assembly "
         "that every slider position has. The robot's own root is the other one."),
        (_pose_with_g_at_o,
         "phi is right, but G is not at O: the sliders are not equal, so solve the closures of two "
         "legs, crossed with their edges, for the position of G."),
    ],
))


def _slider_a_limit(b, c):
    """The largest lambda10 of slider A, B and C held at b and c, for which every collar is on its
    edge, and the orientation phi there: (m, rad)."""
    from scipy.optimize import brentq
    from ..direct_kinematics import assembly_modes
    robot = Robot()
    lo, hi = robot.lam_min, robot.lam_max

    def margin(la):
        lam32 = assembly_modes(robot, [la, b, c]).lam32[0, 0]
        return float(min((lam32 - lo).min(), (hi - lam32).min()))

    la = brentq(margin, 0.5 * (b + c), hi, xtol=1e-14)   # near equal sliders: G near O, inside
    return np.array([la, assembly_modes(robot, [la, b, c]).phi[0, 0]])


register(Exercise(
    label="geometry-6",
    reference=_slider_a_limit,
    unit="m, rad",
    params={"b": Param(-0.120, -0.060, -0.100, 0.001), "c": Param(-0.120, -0.060, -0.100, 0.001)},
    hint="Sweep lambda10 of slider A over its stroke with assembly_modes (or forward_kinematics, "
         "catching WorkspaceError), plot the three collar positions lambda32 of the robot's root with "
         "the stroke limits, and find where the first collar leaves its edge.",
    mistakes=[
        (lambda b, c: np.array([Robot().lam_max, _slider_a_limit(b, c)[1]]),
         "That is the end of slider A's own stroke; a collar leaves its platform edge before it."),
        (lambda b, c: np.array([Robot().lam_min, _slider_a_limit(b, c)[1]]),
         "That is the lower end of slider A's stroke, where the sweep starts; the question asks "
         "where the poses stop on the way up."),
    ],
))
