r"""Velocities and accelerations, eq. (11)-(18), checked by finite differences.

The expected values are central finite differences (step ``H``) of quantities
one level lower: the joint velocities of ``inverse_kinematics`` against its
positions (whose correctness test_geometry.py checks), the accelerations
against the velocities, and the body-frame recursions (13) and (18) against
points of the mechanism built here (A1 from the rail, A3 = G + R p_i from the
trajectory alone). The error of a central difference is O(H^2) ~ 1e-10 of the
signal here, far below the tolerance ``RTOL`` of 1e-7 of each signal's peak.
"""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, PoseTrajectory, QuinticTrajectory, Robot, inverse_kinematics
from prp3lib.accelerations import (angular_accelerations, eps21, gamma10, gamma32,
                                   joint_accelerations)
from prp3lib.frames import a10, a20, a30
from prp3lib.velocities import (angular_velocities, connectivity_residual, inverse_jacobian,
                                joint_velocities, omega21, v10, v32)
from _shared import hand_velocities_1

S3 = math.sqrt(3.0)
H = 1e-5
RTOL = 1e-7
ALPHA = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0])

CASES = {
    "paper_y": (Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0.0, 3.0, 61)),
    "paper_phi": (Robot(), CosineTrajectory(phi_amp=np.pi / 12), np.linspace(0.0, 3.0, 61)),
    "mixed": (Robot(l0=0.4), CosineTrajectory(x_amp=0.015, y_amp=-0.02, phi_amp=0.3, duration=1.3),
              np.linspace(0.0, 1.3, 53)),
    "quintic": (Robot(l0=0.25), QuinticTrajectory(x_amp=-0.02, y_amp=0.015, phi_amp=-0.25, duration=2.0),
                np.linspace(0.05, 1.95, 48)),
}


def _close(actual, expected, what):
    scale = max(np.abs(expected).max(), 1e-12)
    np.testing.assert_allclose(actual, expected, rtol=RTOL, atol=RTOL * scale, err_msg=what)


def _fd(f, t):
    return (f(t + H) - f(t - H)) / (2.0 * H)


def _kin(robot, traj):
    return lambda t: inverse_kinematics(robot, traj, t)


def _base(l0):
    A0 = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    e = np.stack([np.cos(ALPHA), np.sin(ALPHA)], axis=1)
    return A0, e


def _A1(robot, kin, j):
    """A1 = A0 + (l0/sqrt3 + lam10) e_i, (N, 3) with z = 0."""
    A0, e = _base(robot.l0)
    p = A0[j] + (robot.l0 / S3 + kin.lam10[:, j])[:, None] * e[j]
    return np.column_stack([p, np.zeros(len(p))])


def _A3(robot, traj, t, j):
    """A3 = G + R p_i from the trajectory alone: p_i = A0 + l0/sqrt3 e_i (central configuration)."""
    A0, e = _base(robot.l0)
    p = A0[j] + robot.l0 / S3 * e[j]
    q = traj.evaluate(t)[0]
    c, s = np.cos(q[2]), np.sin(q[2])
    return np.column_stack([q[0] + c * p[0] - s * p[1], q[1] + s * p[0] + c * p[1], np.zeros(len(t))])


@pytest.mark.parametrize("name", list(CASES))
def test_joint_velocities_are_derivatives_of_positions(name):
    robot, traj, t = CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    K = _kin(robot, traj)
    _close(kin.v10, _fd(lambda s: K(s).lam10, t), "v10")
    _close(kin.v32, _fd(lambda s: K(s).lam32, t), "v32")
    _close(kin.omega21, _fd(lambda s: K(s).phi21, t), "omega21")


@pytest.mark.parametrize("name", list(CASES))
def test_joint_accelerations_are_derivatives_of_velocities(name):
    robot, traj, t = CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    K = _kin(robot, traj)
    _close(kin.gamma10, _fd(lambda s: K(s).v10, t), "gamma10")
    _close(kin.gamma32, _fd(lambda s: K(s).v32, t), "gamma32")
    _close(kin.eps21, _fd(lambda s: K(s).omega21, t), "eps21")


def test_finite_difference_check_can_fail():
    """A wrong velocity (v10 of another motion) is rejected by the same comparison."""
    robot, traj, t = CASES["mixed"]
    other = CosineTrajectory(x_amp=0.015, y_amp=-0.02, phi_amp=0.31, duration=1.3)
    wrong = inverse_kinematics(robot, other, t).v10
    with pytest.raises(AssertionError):
        _close(wrong, _fd(lambda s: inverse_kinematics(robot, traj, s).lam10, t), "v10")


@pytest.mark.parametrize("name", list(CASES))
def test_module_functions_agree_with_inverse_kinematics(name):
    robot, traj, t = CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    q, qd, qdd = kin.q, kin.qd, kin.qdd
    _close(v10(robot, q, qd), _fd(lambda s: inverse_kinematics(robot, traj, s).lam10, t), "v10()")
    _close(v32(robot, q, qd), kin.v32, "v32()")
    _close(gamma10(robot, q, qd, qdd), kin.gamma10, "gamma10()")
    _close(gamma32(robot, q, qd, qdd), kin.gamma32, "gamma32()")
    np.testing.assert_array_equal(omega21(qd), kin.omega21)
    np.testing.assert_array_equal(eps21(qdd), kin.eps21)


@pytest.mark.parametrize("name", list(CASES))
def test_connectivity_residual_eq14(name):
    robot, traj, t = CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    res = connectivity_residual(robot, kin)
    assert res.shape == (t.size, 3, 2)
    scale = max(np.abs(kin.v10).max(), np.abs(kin.qd).max())
    assert np.abs(res).max() <= 1e-13 * scale + 1e-16


def test_connectivity_residual_can_fail():
    robot, traj, t = CASES["mixed"]
    kin = inverse_kinematics(robot, traj, t)
    kin.v32 = kin.v32 + 1e-3
    assert np.abs(connectivity_residual(robot, kin)).max() > 1e-4


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("j", range(3))
def test_matrix_recursion_eq13_velocities_of_points(name, j):
    r"""eq. (13) in the body frames, turned back with a_k0^T, equals d/dt of A1, A2 = A1, A3."""
    robot, traj, t = CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    V = joint_velocities(robot, kin, j)
    al, phi = ALPHA[j], kin.q[2]
    v1 = np.einsum("ji,nj->ni", a10(al), V[0])                # a10^T v10
    v2 = np.einsum("nji,nj->ni", a20(al, phi), V[1])          # a20^T v20
    v3 = np.einsum("nji,nj->ni", a30(al, phi), V[2])          # a30^T v30
    fdA1 = _fd(lambda s: _A1(robot, inverse_kinematics(robot, traj, s), j), t)
    fdA3 = _fd(lambda s: _A3(robot, traj, s, j), t)
    _close(v1, fdA1, "A1")
    _close(v2, fdA1, "A2 = A1")
    _close(v3, fdA3, "A3")
    # the rigid-body formula for the platform point A3: vG + phi' k x (A3 - G)
    A3 = _A3(robot, traj, t, j)
    r = A3[:, :2] - kin.q[:2].T
    w = kin.qd[2]
    _close(v3[:, :2], kin.qd[:2].T + w[:, None] * np.column_stack([-r[:, 1], r[:, 0]]), "A3 rigid")
    np.testing.assert_allclose(v3[:, 2], 0.0, atol=1e-15)


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("j", range(3))
def test_matrix_recursion_eq18_accelerations_of_points(name, j):
    r"""eq. (18), turned back to the base, equals d/dt of the base-frame velocities of eq. (13)."""
    robot, traj, t = CASES[name]
    al = ALPHA[j]

    def base_velocities(s):
        k = inverse_kinematics(robot, traj, s)
        V = joint_velocities(robot, k, j)
        phi = k.q[2]
        return np.stack([np.einsum("ji,nj->ni", a10(al), V[0]),
                         np.einsum("nji,nj->ni", a20(al, phi), V[1]),
                         np.einsum("nji,nj->ni", a30(al, phi), V[2])])

    kin = inverse_kinematics(robot, traj, t)
    G = joint_accelerations(robot, kin, j)
    phi = kin.q[2]
    acc = np.stack([np.einsum("ji,nj->ni", a10(al), G[0]),
                    np.einsum("nji,nj->ni", a20(al, phi), G[1]),
                    np.einsum("nji,nj->ni", a30(al, phi), G[2])])
    fd = _fd(base_velocities, t)
    for k, what in enumerate(("A1", "A2", "A3")):
        _close(acc[k], fd[k], what)
    # second difference of A3 = G + R p from the trajectory alone
    h2 = 1e-4
    A3 = lambda s: _A3(robot, traj, s, j)
    dd = (A3(t + h2) - 2.0 * A3(t) + A3(t - h2)) / h2 ** 2
    scale = np.abs(dd).max()
    np.testing.assert_allclose(acc[2], dd, atol=1e-5 * scale)


@pytest.mark.parametrize("j", range(3))
def test_angular_recursions_eq11_eq18(j):
    """omega_k0, eps_k0 turned back to the base: 0 for the slider, phi', phi'' about z0 otherwise."""
    robot, traj, t = CASES["mixed"]
    kin = inverse_kinematics(robot, traj, t)
    al, phi = ALPHA[j], kin.q[2]
    W = angular_velocities(robot, kin, j)
    E = angular_accelerations(robot, kin, j)
    A = [np.broadcast_to(a10(al), (t.size, 3, 3)), a20(al, phi), a30(al, phi)]
    for k in range(3):
        Wb = np.swapaxes(A[k], 1, 2) @ W[k] @ A[k]        # skew matrix in the base
        wb = np.stack([Wb[:, 2, 1], Wb[:, 0, 2], Wb[:, 1, 0]], axis=1)
        eb = np.einsum("nji,nj->ni", A[k], E[k])
        expect_w = np.zeros((t.size, 3))
        expect_e = np.zeros((t.size, 3))
        if k > 0:
            expect_w[:, 2] = kin.qd[2]
            expect_e[:, 2] = kin.qdd[2]
        np.testing.assert_allclose(wb, expect_w, atol=1e-14)
        np.testing.assert_allclose(eb, expect_e, atol=1e-14)
    # and eps is the derivative of omega (fd in the base)
    fdw = _fd(lambda s: inverse_kinematics(robot, traj, s).qd[2], t)
    _close(kin.qdd[2], fdw, "phi''")


@pytest.mark.parametrize("name", list(CASES))
def test_inverse_jacobian_times_twist_is_v10(name):
    robot, traj, t = CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    Jinv = inverse_jacobian(robot, kin.q)
    assert Jinv.shape == (t.size, 3, 3)
    _close(np.einsum("nij,jn->ni", Jinv, kin.qd), kin.v10, "Jinv twist")


def test_inverse_jacobian_random_twists():
    """Jinv maps any twist to the slider rates: d/ds lam10(q + s qd) at s = 0."""
    rng = np.random.default_rng(17)
    robot = Robot(l0=0.3)
    for _ in range(10):
        q = np.array([rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), rng.uniform(-0.4, 0.4)])
        qd = rng.normal(size=3)
        lam = lambda s: inverse_kinematics(robot, PoseTrajectory(q + s * qd), [0.0]).lam10[0]
        fd = (lam(H) - lam(-H)) / (2 * H)
        Jinv = inverse_jacobian(robot, q.reshape(3, 1))[0]
        _close(Jinv @ qd, fd, "random twist")
        kin = inverse_kinematics(robot, PoseTrajectory(q, qd), [0.0])
        _close(kin.v10[0], fd, "kin.v10")


def test_v10_reference_is_a_derivative():
    traj = CosineTrajectory(phi_amp=math.pi / 12)
    kin = inverse_kinematics(Robot(), traj, [1.5])
    q, qd, _ = traj.evaluate([1.5])
    np.testing.assert_allclose(v10(Robot(), q, qd)[0], kin.v10[0])
    np.testing.assert_allclose(kin.v10[0], hand_velocities_1(), rtol=1e-6)
