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


# ---------------------------------------------------------------------------
# the closed loop, continuous and sampled
# ---------------------------------------------------------------------------
from prp3lib import PoseTrajectory  # noqa: E402
from prp3lib.control import (ComputedForce, JointPD, gains, largest_stable_period,  # noqa: E402
                             sampled_pd_matrix)
from prp3lib.dynamics import pose_mass_matrix, simulate  # noqa: E402
from prp3lib.linearisation import (closed_loop_matrix, feedback_matrix,  # noqa: E402
                                   sampled_loop_matrix, spectral_radius, stable_period_limit, zoh)

CENTRE = PoseTrajectory([0.0, 0.0, 0.0])
WN = 20.0
KP, KD = WN * WN, 2.0 * WN


def test_zoh_of_a_saddle_by_its_closed_form():
    # x'' = s^2 x + u: e^{HT} = [[ch, sh/s], [s sh, ch]], Gamma = [(ch - 1)/s^2, sh/s]
    s, T = 6.0, 0.07
    ch, sh = math.cosh(s * T), math.sinh(s * T)
    Ad, G = zoh([[0.0, 1.0], [s * s, 0.0]], [[0.0], [1.0]], T)
    assert rel(Ad, [[ch, sh / s], [s * sh, ch]]) < 1e-14
    assert rel(G[:, 0], [(ch - 1) / s ** 2, sh / s]) < 1e-14


@pytest.mark.parametrize("seed", range(6))
def test_computed_force_with_the_exact_model_cancels_the_dynamics(seed):
    # about any planned state, moving or not: the error obeys e'' = -Kp e - Kd e'
    robot, q, qd, qdd = random_state(seed)
    ctl = ComputedForce(robot, PoseTrajectory(q, qd, qdd), WN)
    A = closed_loop_matrix(robot, ctl)
    expect = np.block([[np.zeros((3, 3)), np.eye(3)], [-KP * np.eye(3), -KD * np.eye(3)]])
    assert rel(A, expect) < 1e-10
    # a model whose platform is 20 % light does not cancel them
    wrong = ComputedForce(robot.replace(m3=0.8 * robot.m3), PoseTrajectory(q, qd, qdd), WN)
    assert rel(closed_loop_matrix(robot, wrong), expect) > 1e-3


def test_without_gravity_computed_force_is_three_sampled_unit_masses():
    r = ROBOT.replace(g=0.0)
    ctl = ComputedForce(r, CENTRE, WN)
    for T in (0.005, 0.03, 0.05):
        Phi = sampled_loop_matrix(r, ctl, T)
        for k in range(3):
            idx = np.ix_([k, k + 3], [k, k + 3])
            assert rel(Phi[idx], sampled_pd_matrix(KP, KD, T)) < 1e-12
        mask = np.ones((6, 6), bool)
        for k in range(3):
            mask[np.ix_([k, k + 3], [k, k + 3])] = False
        assert np.abs(Phi[mask]).max() < 1e-12                      # no coupling
    assert stable_period_limit(r, ctl) == pytest.approx(largest_stable_period(KP, KD), rel=1e-9)


def mode_masses(robot, q):
    """Masses of the modes of a joint PD loop at rest without gravity, by hand.

    The loop is M_q e'' = -J^-T (kp J^-1 e + kd J^-1 e'); with W = J^-T J^-1 each generalised
    eigenvector u of W u = mu M_q u is one axis of mass 1/mu under the slider gains.
    """
    Mq = pose_mass_matrix(robot, q)[0]
    Jinv = inverse_jacobian(robot, np.asarray(q, float)[:, None])[0]
    W = Jinv.T @ Jinv
    mu = np.linalg.eigvals(np.linalg.solve(Mq, W)).real
    return 1.0 / mu


@pytest.mark.parametrize("q", [[0.0, 0.0, 0.0], [0.02, -0.01, 0.2]])
def test_without_gravity_joint_pd_is_three_sampled_masses(q):
    r = ROBOT.replace(g=0.0)
    kp, kd = gains(WN, mass=ROBOT.mass / 3)
    pd = JointPD(r, PoseTrajectory(q), kp, kd)
    masses = mode_masses(r, q)
    by_hand = min(largest_stable_period(kp, kd, m) for m in masses)
    assert stable_period_limit(r, pd) == pytest.approx(by_hand, rel=1e-8)
    for T in (0.01, 0.04, 1.02 * by_hand):
        rho = max(np.abs(np.linalg.eigvals(sampled_pd_matrix(kp, kd, T, m))).max() for m in masses)
        assert spectral_radius(r, pd, T) == pytest.approx(rho, rel=1e-9)


def test_joint_pd_feedback_is_the_slider_gains_times_the_inverse_jacobian():
    pd = JointPD(ROBOT, CENTRE, 100.0, 10.0)
    F = feedback_matrix(pd)
    Jinv = inverse_jacobian(ROBOT, np.zeros((3, 1)))[0]
    assert rel(F, np.hstack([-100.0 * Jinv, -10.0 * Jinv])) < 1e-12     # at rest


def test_gravity_moves_the_limit_of_computed_force_a_little():
    # the open loop's saddle (6.2 1/s) is not cancelled between two samples: the limit is
    # a little below the one-axis 1 / wn, and the radius crosses 1 there
    T_max = stable_period_limit(ROBOT, ComputedForce(ROBOT, CENTRE, WN))
    assert 0.049 < T_max < 0.05
    ctl = ComputedForce(ROBOT, CENTRE, WN)
    lo, hi = spectral_radius(ROBOT, ctl, [0.999 * T_max, 1.001 * T_max])
    assert lo < 1.0 < hi


def _settles(robot, make, T, periods=80):
    """Largest pose error over the last 20 periods of a sampled run from a small error."""
    t = np.arange(periods + 1) * T
    sim = simulate(robot, make(), t, [1e-4, 1e-4, 1e-3], [0.0, 0.0, 0.0], control_period=T)
    return float(np.abs(sim.q - np.zeros(3)).max(axis=1)[-20:].max())


@pytest.mark.slow
@pytest.mark.parametrize("law", ["computed force", "joint PD"])
def test_the_nonlinear_sampled_simulation_is_stable_just_below_the_limit_only(law):
    kp, kd = gains(WN, mass=ROBOT.mass / 3)
    f0 = bias_forces(ROBOT, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    make = {"computed force": lambda: ComputedForce(ROBOT, CENTRE, WN),
            "joint PD": lambda: JointPD(ROBOT, CENTRE, kp, kd, feedforward=lambda t: f0)}[law]
    T_max = stable_period_limit(ROBOT, make())
    assert _settles(ROBOT, make, 0.97 * T_max) < 1e-6              # from 1e-3: shrinks
    assert _settles(ROBOT, make, 1.03 * T_max) > 3e-3              # grows


def test_the_residual_against_central_differences_is_small_and_can_fail():
    from prp3lib.linearisation import state_matrix_residual
    robot, q, qd, qdd = random_state(7)
    assert state_matrix_residual(robot, q, qd, qdd)[0] < RTOL
    # a coarse step leaves the truncation error of the differences visible
    assert state_matrix_residual(robot, q, qd, qdd, step=3e-2)[0] > 1e-5
