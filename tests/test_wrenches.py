"""The wrenches of eq. (19)-(22) (prp3lib.wrenches) against Newton's law written by hand.

Each body's inertia wrench is -m a (and -J eps) with the accelerations of the
trajectory and of the rails (a slider moves along its rail at gamma10, the platform's
centre G at the trajectory's second derivative); the weights are -m g along y0; the
moments are taken about each body's first joint, the platform's about A3 = G + R p_A
(_shared.point_A3, from the trajectory alone).
"""

import numpy as np
import pytest

from prp3lib import CosineTrajectory, Robot, inverse_kinematics
from prp3lib.wrenches import body_wrenches_base
from _shared import ALPHA, point_A3

ROBOT = Robot(l0=0.35, m1=1.2, m2=0.8, m3=2.5, J3=0.07)
TRAJ = CosineTrajectory(x_amp=0.015, y_amp=-0.02, phi_amp=0.3, duration=1.3)
T = np.linspace(0.05, 1.25, 9)
KIN = inverse_kinematics(ROBOT, TRAJ, T)


def _cross_z(r, F):
    return r[:, 0] * F[:, 1] - r[:, 1] * F[:, 0]


@pytest.mark.parametrize("leg", [0, 1, 2])
def test_the_slider_inertia_is_minus_its_mass_times_its_rail_acceleration(leg):
    (F, M), _, _ = body_wrenches_base(ROBOT, KIN, leg, "inertia")
    e = np.array([np.cos(ALPHA[leg]), np.sin(ALPHA[leg])])
    np.testing.assert_allclose(F[:, :2], -ROBOT.m1 * KIN.gamma10[:, leg, None] * e, atol=1e-12)
    np.testing.assert_allclose(F[:, 2], 0.0, atol=1e-15)
    np.testing.assert_allclose(M, 0.0, atol=1e-12)


def test_the_platform_inertia_is_minus_m3_aG_and_its_moment_about_A3():
    (_, _, (F, M)) = body_wrenches_base(ROBOT, KIN, "A", "inertia")
    aG, eps = KIN.qdd[:2].T, KIN.qdd[2]
    np.testing.assert_allclose(F[:, :2], -ROBOT.m3 * aG, atol=1e-12)
    r = KIN.q[:2].T - point_A3(ROBOT, TRAJ, T, 0)[:, :2]           # from A3 to G
    np.testing.assert_allclose(M[:, 2], -ROBOT.J3 * eps + _cross_z(r, -ROBOT.m3 * aG), atol=1e-12)


@pytest.mark.parametrize("leg", ["A", "B", "C"])
def test_the_weights_are_minus_m_g_along_y0_and_the_required_wrench_balances_both(leg):
    weight = body_wrenches_base(ROBOT, KIN, leg, "weight")
    inertia = body_wrenches_base(ROBOT, KIN, leg, "inertia")
    required = body_wrenches_base(ROBOT, KIN, leg, "required")
    for (F, _), m in zip(weight, (ROBOT.m1, ROBOT.m2, ROBOT.m3)):
        np.testing.assert_allclose(F, np.tile([0.0, -m * ROBOT.g, 0.0], (T.size, 1)), atol=1e-12)
    for (Fw, Mw), (Fi, Mi), (Fr, Mr) in zip(weight, inertia, required):
        np.testing.assert_allclose(Fr, -Fi - Fw, atol=1e-12)
        np.testing.assert_allclose(Mr, -Mi - Mw, atol=1e-12)
