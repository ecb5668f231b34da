"""Controllers (prp3lib.control) in closed loop with simulate: errors against hand reasoning."""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, PoseTrajectory, Robot, inverse_dynamics
from prp3lib.control import ComputedForce, Disturbed, JointPD, gains
from prp3lib.dynamics import pose_mass_matrix, simulate
from prp3lib.geometry import lam10
from prp3lib.velocities import inverse_jacobian

ROBOT = Robot()
WN = 20.0
VERTICAL = CosineTrajectory(y_amp=0.025)
CENTRE = PoseTrajectory([0.0, 0.0, 0.0])


def test_gains():
    assert gains(10.0, 0.5, 2.0) == (200.0, 20.0)
    with pytest.raises(ValueError, match="wn"):
        gains(-1.0)
    with pytest.raises(TypeError, match="zeta"):
        gains(1.0, "1")


def test_exact_model_error_decays_as_the_critically_damped_law():
    # e'' + 2 wn e' + wn^2 e = 0 with e(0) = e0, e'(0) = 0: e = e0 (1 + wn t) exp(-wn t)
    t = np.linspace(0.0, 1.0, 101)
    q0, qd0, _ = VERTICAL.evaluate([0.0])
    e0 = np.array([1e-3, -2e-3, 5e-3])
    sim = simulate(ROBOT, ComputedForce(ROBOT, VERTICAL, WN), t, q0[:, 0] - e0, qd0[:, 0])
    e = VERTICAL.evaluate(t)[0].T - sim.q
    law = np.outer((1.0 + WN * t) * np.exp(-WN * t), e0)
    assert np.abs(e - law).max() < 1e-6 * np.abs(e0).max()


def test_exact_model_tracks_the_paper_motion():
    t = np.linspace(0.0, 3.0, 61)
    sim = simulate(ROBOT, ComputedForce(ROBOT, VERTICAL, WN), t, [0, 0, 0], [0, 0, 0])
    assert np.abs(sim.q - VERTICAL.evaluate(t)[0].T).max() < 1e-7


def test_platform_mass_20_percent_low_sags_by_the_hand_value():
    # at rest the model's forces miss the weight 0.2 m3 g of the platform; the PD term makes it
    # up: M_q e wn^2 = (0, 0.2 m3 g, 0), M_q = m3' + 2 (m1 + m2) along y at the centre (by hand)
    model = ROBOT.replace(m3=0.8 * ROBOT.m3)
    t = np.linspace(0.0, 1.5, 16)
    sim = simulate(ROBOT, ComputedForce(model, CENTRE, WN), t, [0, 0, 0], [0, 0, 0])
    sag = 0.2 * ROBOT.m3 * ROBOT.g / ((model.m3 + 2 * (ROBOT.m1 + ROBOT.m2)) * WN ** 2)
    assert -sim.q[-1, 1] == pytest.approx(sag, rel=0.02)
    assert np.abs(sim.q[-1, [0, 2]]).max() < 0.05 * sag


def test_constant_disturbance_gives_the_static_offset():
    # steady state: the PD term balances the disturbance d, M e wn^2 = -d, that is
    # M_q e wn^2 = -J^-T d in pose coordinates
    d = np.array([2.0, -1.0, 0.5])
    t = np.linspace(0.0, 1.5, 16)
    sim = simulate(ROBOT, Disturbed(ComputedForce(ROBOT, CENTRE, WN), d), t, [0, 0, 0], [0, 0, 0])
    Jinv = inverse_jacobian(ROBOT, np.zeros((3, 1)))[0]
    e = np.linalg.solve(pose_mass_matrix(ROBOT, [0, 0, 0])[0], -Jinv.T @ d) / WN ** 2
    assert -sim.q[-1] == pytest.approx(e, rel=0.02, abs=1e-3 * np.abs(e).max())


def test_pd_alone_sags_by_force_over_stiffness_and_is_much_worse():
    # without a model each slider's error settles where kp e balances the force it must carry
    kp, kd = gains(WN, mass=ROBOT.mass / 3)
    t = np.linspace(0.0, 3.0, 31)
    sim = simulate(ROBOT, JointPD(ROBOT, VERTICAL, kp, kd), t, [0, 0, 0], [0, 0, 0])
    err = lam10(ROBOT, VERTICAL.evaluate(t)[0]) - lam10(ROBOT, sim.q.T)
    f_end = inverse_dynamics(ROBOT, VERTICAL, [3.0]).f10[0]
    assert err[-1] == pytest.approx(f_end / kp, rel=0.2)
    cf = simulate(ROBOT, ComputedForce(ROBOT.replace(m3=0.8 * ROBOT.m3), VERTICAL, WN), t,
                  [0, 0, 0], [0, 0, 0])
    plan = VERTICAL.evaluate(t)[0].T
    assert np.abs(sim.q - plan).max() > 5 * np.abs(cf.q - plan).max()


def test_feedforward_with_joint_pd_tracks_the_rotation():
    rot = CosineTrajectory(phi_amp=math.pi / 12)
    ff = lambda tk: inverse_dynamics(ROBOT, rot, [tk]).f10[0]       # noqa: E731
    t = np.linspace(0.0, 3.0, 31)
    sim = simulate(ROBOT, JointPD(ROBOT, rot, *gains(WN, mass=ROBOT.mass / 3), feedforward=ff),
                   t, [0, 0, 0], [0, 0, 0])
    assert np.abs(sim.q - rot.evaluate(t)[0].T).max() < 1e-7


# ---------------------------------------------------------------------------
# the controllers' single-state path against the vectorised library
# ---------------------------------------------------------------------------
def test_plans_at_one_time_equal_the_vectorised_evaluation():
    from prp3lib.control import _plan
    from prp3lib.trajectory import QuinticTrajectory
    trajs = [VERTICAL, CosineTrajectory(x_amp=0.01, y_amp=-0.02, phi_amp=0.3, duration=2.0),
             QuinticTrajectory(x_amp=0.01, phi_amp=-0.2), PoseTrajectory([0.01, 0.02, 0.1], [1, 2, 3])]
    for traj in trajs:
        for tk in (0.0, 0.37, 1.5, 2.99, 3.0, 3.5):
            got = np.array(_plan(traj, tk))
            ref = np.array([a[:, 0] for a in traj.evaluate([tk])])
            assert np.abs(got - ref).max() <= 1e-15 * max(1.0, np.abs(ref).max())


def test_controllers_equal_the_vectorised_forces_at_random_states():
    from prp3lib.dynamics import actuator_forces
    from prp3lib.velocities import v10
    rng = np.random.default_rng(7)
    model = ROBOT.replace(m3=2.4, J2=1e-3)
    cf, pd = ComputedForce(model, VERTICAL, WN), JointPD(ROBOT, VERTICAL, 300.0, 20.0)
    for _ in range(50):
        tk = rng.uniform(0.0, 3.0)
        q = np.array([*rng.uniform(-0.03, 0.03, 2), rng.uniform(-0.3, 0.3)])
        qd = rng.uniform(-0.3, 0.3, 3)
        qp, qdp, qddp = (a[:, 0] for a in VERTICAL.evaluate([tk]))
        v = qddp + cf.kd * (qdp - qd) + cf.kp * (qp - q)
        ref = actuator_forces(model, q, qd, v)
        assert np.abs(cf(tk, q, qd) - ref).max() < 1e-12 * np.abs(ref).max()
        ref = (300.0 * (lam10(ROBOT, qp[:, None]) - lam10(ROBOT, q[:, None]))
               + 20.0 * (v10(ROBOT, qp[:, None], qdp[:, None]) - v10(ROBOT, q[:, None], qd[:, None])))[0]
        assert np.abs(pd(tk, q, qd) - ref).max() < 1e-12 * np.abs(ref).max()
    with pytest.raises(ValueError, match="q must have shape"):
        cf(0.0, [0.0, 0.0], [0, 0, 0])
    with pytest.raises(ValueError, match="qd must be finite"):
        pd(0.0, [0, 0, 0], [0, math.nan, 0])


@pytest.mark.parametrize("traj", [VERTICAL, CosineTrajectory(phi_amp=math.pi / 12)],
                         ids=["vertical", "rotation"])
def test_benchmark_tolerance_still_tracks_the_paper_motions(traj):
    # benchmarks/bench_dynamics.py reports the speed at DOP853, rtol 1e-6, atol 1e-9; there the
    # exact model still follows both motions as closely as the tests above ask
    t = np.linspace(0.0, 3.0, 31)
    sim = simulate(ROBOT, ComputedForce(ROBOT, traj, WN), t, [0, 0, 0], [0, 0, 0],
                   method="DOP853", rtol=1e-6, atol=1e-9)
    assert np.abs(sim.q - traj.evaluate(t)[0].T).max() < 1e-7
