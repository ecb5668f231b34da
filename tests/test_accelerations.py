r"""Accelerations, eq. (17)-(18): prp3lib.accelerations checked by finite differences.

The expected values are central finite differences (step ``FD_H`` of _shared.py) of the
velocities: the joint accelerations of ``inverse_kinematics``, the body-frame recursion
(18) turned back to the base, and the angular recursions; the platform point A3 also by a
second difference of the trajectory alone. Tolerance ``FD_RTOL`` of each signal's peak.
"""

import numpy as np
import pytest

from prp3lib import inverse_kinematics
from prp3lib.accelerations import angular_accelerations, joint_accelerations
from prp3lib.frames import a10, a20, a30
from prp3lib.velocities import angular_velocities, joint_velocities
from _shared import ALPHA, FD_CASES, assert_rates_are_derivatives, central_difference, fd_close, point_A3


@pytest.mark.parametrize("name", list(FD_CASES))
def test_joint_accelerations_are_derivatives_of_velocities(name):
    assert_rates_are_derivatives(name, (("gamma10", "v10"), ("gamma32", "v32"), ("eps21", "omega21")))


@pytest.mark.parametrize("name", list(FD_CASES))
@pytest.mark.parametrize("j", range(3))
def test_matrix_recursion_eq18_accelerations_of_points(name, j):
    r"""eq. (18), turned back to the base, equals d/dt of the base-frame velocities of eq. (13)."""
    robot, traj, t = FD_CASES[name]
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
    fd = central_difference(base_velocities, t)
    for k, what in enumerate(("A1", "A2", "A3")):
        fd_close(acc[k], fd[k], what)
    # second difference of A3 = G + R p from the trajectory alone
    h2 = 1e-4
    A3 = lambda s: point_A3(robot, traj, s, j)
    dd = (A3(t + h2) - 2.0 * A3(t) + A3(t - h2)) / h2 ** 2
    scale = np.abs(dd).max()
    np.testing.assert_allclose(acc[2], dd, atol=1e-5 * scale)


@pytest.mark.parametrize("j", range(3))
def test_angular_recursions_eq11_eq18(j):
    """omega_k0, eps_k0 turned back to the base: 0 for the slider, phi', phi'' about z0 otherwise."""
    robot, traj, t = FD_CASES["mixed"]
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
    fdw = central_difference(lambda s: inverse_kinematics(robot, traj, s).qd[2], t)
    fd_close(kin.qdd[2], fdw, "phi''")
