"""The linearisation from the model: exact derivatives of M and of the bias forces, the open-
and closed-loop state matrices, and the sampled closed loop (prp3lib.linearisation).

The exact derivatives (the chain rule through the engine's stages) are compared with
central finite differences of the forces, over random robots and states, to 1e-7
relative (the largest difference over the largest entry of the matrix).
"""

import math

import numpy as np
import pytest
from _shared import random_case

from prp3lib import Robot
from prp3lib.dynamics import (actuator_forces, bias_derivatives, bias_forces, mass_matrix,
                              mass_matrix_derivatives, state_matrix)
from prp3lib.engine.derivatives import Dual, tangents
from prp3lib.velocities import inverse_jacobian

ROBOT = Robot()
CASES = 20
RTOL = 1e-7


def rel(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def random_state(seed):
    robot, traj = random_case(np.random.default_rng(seed))
    q, qd, qdd = (a[:, 0] for a in traj.evaluate([0.0]))
    return robot, q, qd, qdd


def central(fun, x, h):
    """Central differences of fun (returning an array) along each entry of x; last axis = entry."""
    cols = []
    for k in range(x.shape[0]):
        up, dn = x.copy(), x.copy()
        up[k] += h
        dn[k] -= h
        cols.append((fun(up) - fun(dn)) / (2 * h))
    return np.stack(cols, axis=-1)


@pytest.mark.parametrize("seed", range(CASES))
def test_force_derivatives_equal_central_differences(seed):
    robot, q, qd, qdd = random_state(seed)
    tg = tangents(robot, q[None], qd[None], qdd[None])
    fq = central(lambda x: actuator_forces(robot, x, qd, qdd), q, 1e-6)
    fqd = central(lambda x: actuator_forces(robot, q, x, qdd), qd, 1e-6)
    assert rel(tg.df10_dq[0], fq) < RTOL
    assert rel(tg.df10_dqd[0], fqd) < RTOL


@pytest.mark.parametrize("seed", range(CASES))
def test_mass_matrix_and_bias_derivatives_equal_central_differences(seed):
    robot, q, qd, _ = random_state(seed)
    dM = mass_matrix_derivatives(robot, q)
    assert rel(dM, central(lambda x: mass_matrix(robot, x), q, 1e-6)) < RTOL
    db_dq, db_dqd = bias_derivatives(robot, q, qd)
    assert rel(db_dq, central(lambda x: bias_forces(robot, x, qd), q, 1e-6)) < RTOL
    assert rel(db_dqd, central(lambda x: bias_forces(robot, q, x), qd, 1e-6)) < RTOL


@pytest.mark.parametrize("seed", range(CASES))
def test_state_matrix_equals_the_finite_difference_linearisation(seed):
    robot, q, qd, qdd = random_state(seed)
    H = state_matrix(robot, q, qd, qdd)[0]
    # by hand: hold f10 = f(q, qd, qdd); the forward dynamics M^-1 (f10 - b) differenced
    f10 = actuator_forces(robot, q, qd, qdd)

    def accel(x):
        M = mass_matrix(robot, x[:3])
        return np.linalg.solve(M, f10 - bias_forces(robot, x[:3], x[3:]))

    x = np.concatenate([q, qd])
    fd = np.zeros((6, 6))
    fd[:3, 3:] = np.eye(3)
    fd[3:] = central(accel, x, 1e-6)
    assert rel(H, fd) < RTOL


@pytest.mark.parametrize("seed", range(5))
def test_the_derivatives_are_affine_in_the_accelerations(seed):
    # df/dq at qdd = dM/dq . qdd + db/dq (the forces are affine in qdd), and the values
    # of the tangent pass are the engine's forces to the last bit
    robot, q, qd, qdd = random_state(seed)
    tg = tangents(robot, q[None], qd[None], qdd[None])
    assert np.array_equal(tg.f10[0], actuator_forces(robot, q[None], qd[None], qdd[None])[0])
    db_dq, db_dqd = bias_derivatives(robot, q, qd)
    dM = mass_matrix_derivatives(robot, q)
    assert rel(tg.df10_dq[0], np.einsum("ijk,j->ik", dM, qdd) + db_dq) < 1e-12
    assert rel(tg.df10_dqd[0], db_dqd) < 1e-12


def test_slider_derivatives_are_the_inverse_jacobian():
    robot, q, qd, qdd = random_state(3)
    tg = tangents(robot, q[None], qd[None], qdd[None])
    Jinv = inverse_jacobian(robot, q[:, None])[0]
    assert rel(tg.dlam10_dq[0], Jinv) < 1e-12
    assert rel(tg.dv10_dqd[0], Jinv) < 1e-12
    dv = central(lambda x: tangents(robot, x[None], qd[None], qdd[None]).v10[0], q, 1e-6)
    assert rel(tg.dv10_dq[0], dv) < RTOL


def test_without_gravity_at_rest_the_open_loop_is_a_double_integrator():
    # b = velocity terms only, quadratic in qd: at rest it and its derivatives vanish
    H = state_matrix(ROBOT.replace(g=0.0), [0.01, 0.02, 0.1])[0]
    assert np.abs(H[3:]).max() < 1e-12
    assert np.array_equal(H[:3, 3:], np.eye(3))


def test_the_centre_is_a_saddle_at_the_same_rate_as_before():
    # the finite-difference linearisation this replaces gave 6.18 1/s (book, chapter 12)
    w = np.linalg.eigvals(state_matrix(ROBOT, [0.0, 0.0, 0.0])[0])
    top = w[np.argmax(w.real)]
    assert round(float(top.real), 2) == 6.18 and top.imag == 0.0


def test_dual_numbers_by_hand():
    x = Dual(np.array([0.5, 2.0]), np.array([1.0, 1.0]))
    y = x * np.sin(x) + 1.0 / x - np.cos(x) / 2.0
    v = np.array([0.5, 2.0])
    assert np.allclose(y.d, np.sin(v) + v * np.cos(v) - 1 / v ** 2 + np.sin(v) / 2, rtol=1e-15)
    z = np.array([[3.0], [4.0]]) * x - 1.0          # a constant column on the left broadcasts
    assert z.v.shape == z.d.shape == (2, 2) and z.d.tolist() == [[3.0, 3.0], [4.0, 4.0]]
    z[0] = x                                         # item assignment carries the derivative
    assert z.d[0].tolist() == [1.0, 1.0]
    assert np.allclose(np.tanh(x).d, 1 / np.cosh(v) ** 2)
    assert np.allclose(np.sqrt(x).d, 0.5 / np.sqrt(v)) and np.allclose(np.exp(x).d, np.exp(v))
    assert math.isclose(float((2.0 - x / 4.0).d[0]), -0.25)
