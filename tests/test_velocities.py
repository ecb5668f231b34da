r"""Velocities, eq. (11)-(16): prp3lib.velocities checked by finite differences.

The expected values are central finite differences (step ``FD_H`` of _shared.py) of
quantities one level lower: the joint velocities of ``inverse_kinematics`` against its
positions (whose correctness test_geometry.py checks), and the body-frame recursion (13)
against points of the mechanism built in _shared.py (A1 from the rail, A3 = G + R p_i from
the trajectory alone). The error of a central difference is O(FD_H^2) ~ 1e-10 of the
signal here, far below the tolerance ``FD_RTOL`` of 1e-7 of each signal's peak.
"""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, PoseTrajectory, Robot, inverse_kinematics
from prp3lib.frames import a10, a20, a30
from prp3lib.velocities import connectivity_residual, inverse_jacobian, joint_velocities, v10
from _shared import (ALPHA, FD_CASES, FD_H, assert_rates_are_derivatives, central_difference, fd_close,
                     hand_velocities_1, point_A1, point_A3)


@pytest.mark.parametrize("name", list(FD_CASES))
def test_joint_velocities_are_derivatives_of_positions(name):
    assert_rates_are_derivatives(name, (("v10", "lam10"), ("v32", "lam32"), ("omega21", "phi21")))


@pytest.mark.parametrize("name", list(FD_CASES))
def test_connectivity_residual_eq14(name):
    robot, traj, t = FD_CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    res = connectivity_residual(robot, kin)
    assert res.shape == (t.size, 3, 2)
    scale = max(np.abs(kin.v10).max(), np.abs(kin.qd).max())
    assert np.abs(res).max() <= 1e-13 * scale + 1e-16


def test_connectivity_residual_can_fail():
    robot, traj, t = FD_CASES["mixed"]
    kin = inverse_kinematics(robot, traj, t)
    kin.v32 = kin.v32 + 1e-3
    assert np.abs(connectivity_residual(robot, kin)).max() > 1e-4


@pytest.mark.parametrize("name", list(FD_CASES))
@pytest.mark.parametrize("j", range(3))
def test_matrix_recursion_eq13_velocities_of_points(name, j):
    r"""eq. (13) in the body frames, turned back with a_k0^T, equals d/dt of A1, A2 = A1, A3."""
    robot, traj, t = FD_CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    V = joint_velocities(robot, kin, j)
    al, phi = ALPHA[j], kin.q[2]
    v1 = np.einsum("ji,nj->ni", a10(al), V[0])                # a10^T v10
    v2 = np.einsum("nji,nj->ni", a20(al, phi), V[1])          # a20^T v20
    v3 = np.einsum("nji,nj->ni", a30(al, phi), V[2])          # a30^T v30
    fdA1 = central_difference(lambda s: point_A1(robot, inverse_kinematics(robot, traj, s), j), t)
    fdA3 = central_difference(lambda s: point_A3(robot, traj, s, j), t)
    fd_close(v1, fdA1, "A1")
    fd_close(v2, fdA1, "A2 = A1")
    fd_close(v3, fdA3, "A3")
    # the rigid-body formula for the platform point A3: vG + phi' k x (A3 - G)
    A3 = point_A3(robot, traj, t, j)
    r = A3[:, :2] - kin.q[:2].T
    w = kin.qd[2]
    fd_close(v3[:, :2], kin.qd[:2].T + w[:, None] * np.column_stack([-r[:, 1], r[:, 0]]), "A3 rigid")
    np.testing.assert_allclose(v3[:, 2], 0.0, atol=1e-15)


@pytest.mark.parametrize("name", list(FD_CASES))
def test_inverse_jacobian_times_twist_is_v10(name):
    robot, traj, t = FD_CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    Jinv = inverse_jacobian(robot, kin.q)
    assert Jinv.shape == (t.size, 3, 3)
    fd_close(np.einsum("nij,jn->ni", Jinv, kin.qd), kin.v10, "Jinv twist")


def test_inverse_jacobian_random_twists():
    """Jinv maps any twist to the slider rates: d/ds lam10(q + s qd) at s = 0."""
    rng = np.random.default_rng(17)
    robot = Robot(l0=0.3)
    for _ in range(10):
        q = np.array([rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), rng.uniform(-0.4, 0.4)])
        qd = rng.normal(size=3)
        lam = lambda s: inverse_kinematics(robot, PoseTrajectory(q + s * qd), [0.0]).lam10[0]
        fd = (lam(FD_H) - lam(-FD_H)) / (2 * FD_H)
        Jinv = inverse_jacobian(robot, q.reshape(3, 1))[0]
        fd_close(Jinv @ qd, fd, "random twist")
        kin = inverse_kinematics(robot, PoseTrajectory(q, qd), [0.0])
        fd_close(kin.v10[0], fd, "kin.v10")


def test_v10_reference_is_a_derivative():
    traj = CosineTrajectory(phi_amp=math.pi / 12)
    kin = inverse_kinematics(Robot(), traj, [1.5])
    q, qd, _ = traj.evaluate([1.5])
    np.testing.assert_allclose(v10(Robot(), q, qd)[0], kin.v10[0])
    np.testing.assert_allclose(kin.v10[0], hand_velocities_1(), rtol=1e-6)
