"""A real robot's forces: force limits, rail friction, a payload and a wrench applied to the platform.

Each new term is checked by a route that does not share its code:

* Newton-Euler (its own 21-equation balance, with the friction on the sliders,
  the payload welded to the platform and the wrench at G) against the engine's
  virtual work, to 1e-10 relative;
* the energy balance of a simulated motion, written here by hand from the bodies'
  velocities: the change of kinetic plus potential energy equals the work of the
  actuators and of the wrench less the friction's dissipation;
* the kinetic energy of the payload, by hand, against the pose mass matrix;
* MuJoCo (a payload body, joint damping, a passive-force callback, ctrlrange)
  against simulate, under the same sampled controller;
* at the default parameters the engine's loaded drivers give the paper's drivers'
  numbers bit for bit, and the default robot runs the paper's drivers.
"""

import math

import mujoco
import numpy as np
import pytest

import prp3lib.mujoco as pm
from prp3lib import CosineTrajectory, PoseTrajectory, Robot, inverse_dynamics
from prp3lib.control import ComputedForce
from prp3lib.dynamics import (actuator_forces, bias_forces, forward_dynamics, mass_matrix,
                              pose_mass_matrix, simulate, slider_states)
from prp3lib.engine import block, one_state
from prp3lib.newton_euler import newton_euler

from _shared import random_case

S3 = math.sqrt(3.0)
E = np.array([[0.5, 0.5 * S3], [-1.0, 0.0], [0.5, -0.5 * S3]])          # the rails, by hand
TURN = CosineTrajectory(x_amp=0.01, y_amp=0.02, phi_amp=0.2)
LIFT = CosineTrajectory(y_amp=0.025)
LOADED = Robot(coulomb=(1.5, 1.0, 2.0), viscous=(3.0, 2.0, 1.0), friction_speed=0.01,
               payload_mass=0.8, payload_inertia=0.003, payload_offset=(0.04, -0.02))


def wrench(t):
    return (0.3 * math.sin(2.0 * t), -1.0 + 0.2 * t, 0.05 * math.cos(t))


def random_loaded(rng):
    robot, traj = random_case(rng)
    return robot.replace(coulomb=tuple(rng.uniform(0, 3, 3)), viscous=tuple(rng.uniform(0, 5, 3)),
                         friction_speed=rng.uniform(0.005, 0.1), payload_mass=rng.uniform(0.1, 2),
                         payload_inertia=rng.uniform(0, 0.01),
                         payload_offset=tuple(rng.uniform(-0.05, 0.05, 2))), traj


def rel(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return float(np.abs(a - b).max() / max(1.0, np.abs(b).max()))


# ---------------------------------------------------------------------------
# Newton-Euler = the engine, with payload, friction and wrench
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("traj", [LIFT, TURN], ids=["lift", "turn"])
def test_newton_euler_equals_the_engine_with_payload_friction_and_wrench(traj):
    t = np.linspace(0.0, 3.0, 61)
    d = inverse_dynamics(LOADED, traj, t, wrench=wrench)
    ne = newton_euler(LOADED, traj, t, wrench=wrench)
    for name in ("f10", "p10", "f21y", "f21z"):
        assert rel(getattr(d, name), getattr(ne, name)) < 1e-10, name
    # and the terms matter: the paper's robot without the wrench needs other forces
    assert np.abs(d.f10 - inverse_dynamics(Robot(), traj, t).f10).max() > 1.0


def test_newton_euler_equals_the_engine_over_random_robots_and_states():
    rng = np.random.default_rng(11)
    for _ in range(20):
        robot, traj = random_loaded(rng)
        w = tuple(rng.uniform(-5, 5, 3))
        d = inverse_dynamics(robot, traj, [0.0], wrench=lambda t: w)
        ne = newton_euler(robot, traj, [0.0], wrench=lambda t: w)
        for name in ("f10", "f21y", "f21z"):
            assert rel(getattr(d, name), getattr(ne, name)) < 1e-10, (name, robot)


def test_each_term_alone_matches_newton_euler():
    t = np.linspace(0.0, 3.0, 31)
    for robot, w in ((Robot(coulomb=2.0), None), (Robot(viscous=4.0), None),
                     (Robot(payload_mass=1.0, payload_offset=(0.0, 0.05)), None),
                     (Robot(), wrench)):
        d = inverse_dynamics(robot, TURN, t, wrench=w)
        ne = newton_euler(robot, TURN, t, wrench=w)
        assert rel(d.f10, ne.f10) < 1e-10, robot


# ---------------------------------------------------------------------------
# the engine's forms agree; the model splits as documented
# ---------------------------------------------------------------------------
def test_the_single_state_form_equals_the_block_form_for_a_loaded_robot():
    rng = np.random.default_rng(5)
    for _ in range(10):
        robot, traj = random_loaded(rng)
        q, qd, qdd = (np.asarray(v)[:, 0] for v in traj.evaluate(np.zeros(1)))
        w = rng.uniform(-5, 5, 3)
        one = np.array(one_state(robot).forces(q.tolist(), qd.tolist(), qdd.tolist(), tuple(w)))
        blk = actuator_forces(robot, q[None], qd[None], qdd[None], wrench=w[None])[0]
        assert rel(one, blk) < 1e-12
        M = mass_matrix(robot, q)
        b = bias_forces(robot, q, qd, wrench=w)
        assert rel(M @ qdd + b, blk) < 1e-12          # f = M qdd + b, b with friction and wrench
        Mb = mass_matrix(robot, q[None])[0]
        assert rel(M, Mb) < 1e-12


def test_friction_is_in_the_bias_forces_only_and_is_the_smooth_law():
    q, qd = np.array([0.01, -0.01, 0.1]), np.array([0.05, -0.1, 0.4])
    r = Robot(coulomb=(1.0, 2.0, 3.0), viscous=(0.5, 1.0, 1.5), friction_speed=0.02)
    np.testing.assert_array_equal(mass_matrix(r, q), mass_matrix(Robot(), q))
    _, v = slider_states(Robot(), q, qd)
    by_hand = np.array([1.0, 2.0, 3.0]) * np.tanh(v / 0.02) + np.array([0.5, 1.0, 1.5]) * v
    assert rel(bias_forces(r, q, qd) - bias_forces(Robot(), q, qd), by_hand) < 1e-13


def test_the_payload_kinetic_energy_by_hand_is_in_the_mass_matrix():
    # T = 1/2 qd^T Mq qd; the payload adds 1/2 mp |vG + w k x rho|^2 + 1/2 Jp w^2
    mp, Jp, o = 0.8, 0.003, np.array([0.04, -0.02])
    r = Robot(payload_mass=mp, payload_inertia=Jp, payload_offset=tuple(o))
    q, qd = np.array([0.01, 0.02, 0.3]), np.array([0.1, -0.2, 0.7])
    c, s = math.cos(q[2]), math.sin(q[2])
    rho = np.array([c * o[0] - s * o[1], s * o[0] + c * o[1]])
    vP = qd[:2] + qd[2] * np.array([-rho[1], rho[0]])
    extra = 0.5 * mp * vP @ vP + 0.5 * Jp * qd[2] ** 2
    T = lambda robot: 0.5 * qd @ pose_mass_matrix(robot, q)[0] @ qd            # noqa: E731
    assert abs(T(r) - T(Robot()) - extra) < 1e-13 * T(r)
    # the payload's weight: the static forces carry mp g more (the wrench that lifts it by hand)
    lift = actuator_forces(r, q, [0, 0, 0], [0, 0, 0],
                           wrench=[0.0, mp * 9.81, rho[0] * mp * 9.81])
    assert rel(lift, actuator_forces(Robot(), q, [0, 0, 0], [0, 0, 0])) < 1e-12


def test_a_wrench_that_balances_an_acceleration_leaves_the_static_forces():
    # pushing the platform with m3 a at G gives it the acceleration a for free (at rest,
    # sliders and collars translate with it): the actuators see only their own share
    r = Robot()
    q, a = np.array([0.0, 0.0, 0.0]), np.array([1.0, -2.0, 0.0])
    f = actuator_forces(r, q, [0, 0, 0], a, wrench=[r.m3 * a[0], r.m3 * a[1], 0.0])
    legs_only = actuator_forces(r.replace(m3=1e-300), q, [0, 0, 0], a)
    gravity_on_platform = actuator_forces(r, q, [0, 0, 0], [0, 0, 0]) - actuator_forces(
        r.replace(m3=1e-300), q, [0, 0, 0], [0, 0, 0])
    assert rel(f, legs_only + gravity_on_platform) < 1e-12


# ---------------------------------------------------------------------------
# default parameters: the paper's robot, bit for bit
# ---------------------------------------------------------------------------
def test_default_parameters_are_the_papers_robot_bit_for_bit():
    explicit = Robot(force_limit=None, coulomb=0.0, viscous=0.0, friction_speed=1e-3,
                     payload_mass=0.0, payload_inertia=0.0, payload_offset=(0.0, 0.0))
    assert explicit == Robot() and hash(explicit) == hash(Robot()) and repr(explicit) == repr(Robot())
    assert not block.loaded(Robot(), None) and block.loaded(Robot(), np.zeros((3, 1)))
    t = np.linspace(0.0, 3.0, 301)
    q, qd, qdd = TURN.evaluate(t)
    plain = block.solve(Robot(), q, qd, qdd, True)
    zero = block.solve(Robot(), q, qd, qdd, True, np.zeros((3, t.shape[0])))   # the loaded drivers
    np.testing.assert_array_equal(plain[0], zero[0])
    np.testing.assert_array_equal(plain[1], zero[1])
    one = one_state(Robot())
    for k in (0, 100, 250):
        a, b, c = q[:, k].tolist(), qd[:, k].tolist(), qdd[:, k].tolist()
        assert one.forces(a, b, c) == one.forces(a, b, c, (0.0, 0.0, 0.0))
        assert one.model(a, b) == one.model(a, b, (0.0, 0.0, 0.0))
    # no limit: the commanded forces act unchanged
    f = np.array([1e300, -3.0, 2.5])
    assert Robot().saturate(f) is not None and np.array_equal(Robot().saturate(f), f)
    sim = simulate(Robot(), ComputedForce(Robot(), LIFT, wn=20.0), np.linspace(0, 0.2, 11),
                   [0, 0, 0], [0, 0, 0])
    assert sim.saturated_time.tolist() == [0.0, 0.0, 0.0]


# ---------------------------------------------------------------------------
# the energy balance of a simulated motion
# ---------------------------------------------------------------------------
def energy(robot, q, qd, lam, v):
    """Kinetic plus potential energy of the seven bodies and the payload, by hand; (N,)."""
    m12, w = robot.m1 + robot.m2, qd[:, 2]
    T = (0.5 * m12 * (v ** 2).sum(axis=1) + 0.5 * (3 * robot.J2 + robot.J3) * w ** 2
         + 0.5 * robot.m3 * (qd[:, 0] ** 2 + qd[:, 1] ** 2))
    yA1 = robot.r00[:, 1] + (robot.l0 / S3 + lam) * E[:, 1]
    V = robot.g * (m12 * yA1.sum(axis=1) + robot.m3 * q[:, 1])
    mp = robot.payload_mass
    if mp:
        ox, oy = robot.payload_offset
        c, s = np.cos(q[:, 2]), np.sin(q[:, 2])
        rho = np.stack([c * ox - s * oy, s * ox + c * oy], axis=1)
        vP = qd[:, :2] + w[:, None] * np.stack([-rho[:, 1], rho[:, 0]], axis=1)
        T = T + 0.5 * mp * (vP ** 2).sum(axis=1) + 0.5 * robot.payload_inertia * w ** 2
        V = V + robot.g * mp * (q[:, 1] + rho[:, 1])
    return T + V


@pytest.mark.slow
def test_energy_balance_with_friction_payload_and_wrench():
    # a known actuator law (the paper's robot's static forces plus a slow push) on a robot
    # with friction, a payload and a wrench: E(t) - E(0) = int (f.v10 + w.qd - friction.v10) dt
    robot = LOADED
    f0 = bias_forces(robot, [0, 0, 0], [0, 0, 0], wrench=wrench(0.0))

    def law(t, q, qd):
        return f0 + np.array([4.0, -2.0, 1.0]) * math.sin(5.0 * t)

    t = np.linspace(0.0, 0.5, 5001)
    sim = simulate(robot, law, t, [0, 0, 0], [0, 0, 0], rtol=1e-11, atol=1e-13, wrench=wrench)
    lam, v = slider_states(robot, sim.q, sim.qd)
    f = np.array([law(tk, None, None) for tk in t])
    we = np.array([wrench(tk) for tk in t])
    fr = (np.array(robot.coulomb) * np.tanh(v / robot.friction_speed)
          + np.array(robot.viscous) * v)
    power = (f * v).sum(axis=1) + (we * sim.qd).sum(axis=1) - (fr * v).sum(axis=1)
    dissipated = (fr * v).sum(axis=1)
    assert (dissipated >= 0).all() and dissipated.max() > 0.05
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])
    E = energy(robot, sim.q, sim.qd, lam, v)
    residual = np.abs(E - E[0] - work).max()
    scale = np.abs(work).max()
    assert scale > 0.01
    assert residual < 1e-6 * scale, (residual, scale)
    # without friction in the balance it fails: the check can see the dissipation
    work_nofr = work + np.concatenate([[0.0], np.cumsum(0.5 * (dissipated[1:] + dissipated[:-1])
                                                        * np.diff(t))])
    assert np.abs(E - E[0] - work_nofr).max() > 100 * residual


# ---------------------------------------------------------------------------
# saturation
# ---------------------------------------------------------------------------
def test_saturation_clips_the_forces_and_reports_the_time_at_the_limit():
    limit = 33.0
    r = Robot(force_limit=(limit, math.inf, math.inf))
    f0 = bias_forces(Robot(), [0, 0, 0], [0, 0, 0])           # leg A needs 31.86 N at rest

    def law(t, q, qd):                                          # 3 N more than A's limit for 0.05 s
        return f0 + np.array([4.0, 0.0, 0.0]) * (t < 0.05)

    t = np.linspace(0.0, 0.1, 11)
    held = simulate(r, law, t, [0, 0, 0], [0, 0, 0], control_period=0.01)
    assert held.saturated_time[0] == pytest.approx(0.05, abs=1e-12)
    assert held.saturated_time[1:].tolist() == [0.0, 0.0]
    assert held.f10[:5, 0].tolist() == [limit] * 5
    # the same as the paper's robot driven by the clipped law written by hand
    by_hand = simulate(Robot(), lambda t, q, qd: f0 + np.array([limit - f0[0], 0, 0]) * (t < 0.05),
                       t, [0, 0, 0], [0, 0, 0], control_period=0.01)
    np.testing.assert_allclose(held.q, by_hand.q, rtol=0, atol=1e-14)
    cont = simulate(r, law, t, [0, 0, 0], [0, 0, 0], max_step=1e-3)
    assert cont.saturated_time[0] == pytest.approx(0.05, abs=1e-3)
    # forward_dynamics clips the commanded forces the same way
    acc = forward_dynamics(r, [0, 0, 0], [0, 0, 0], f0 + [4.0, 0, 0])
    assert rel(acc, forward_dynamics(Robot(), [0, 0, 0], [0, 0, 0], [limit, f0[1], f0[2]])) < 1e-14


# ---------------------------------------------------------------------------
# MuJoCo against simulate
# ---------------------------------------------------------------------------
@pytest.mark.slow
@pytest.mark.parametrize("case", ["payload", "friction", "saturation"])
def test_mujoco_and_simulate_agree_with_a_payload_friction_or_a_limit(case):
    robot = {"payload": Robot(payload_mass=0.8, payload_inertia=0.003, payload_offset=(0.04, -0.02)),
             "friction": Robot(coulomb=(1.5, 1.0, 2.0), viscous=(3.0, 2.0, 1.0), friction_speed=0.01),
             "saturation": Robot(force_limit=(31.9, 9.0, 30.0))}[case]
    t = np.linspace(0.0, 1.0, 101)
    w = wrench if case != "saturation" else None
    sim = simulate(robot, ComputedForce(robot, TURN, wn=20.0), t, [0, 0, 0], [0, 0, 0],
                   control_period=0.002, wrench=w)
    mj = pm.run(robot, ComputedForce(robot, TURN, wn=20.0), t, [0, 0, 0], [0, 0, 0],
                control_period=0.002, timestep=1e-4, wrench=w)
    diff = np.abs(sim.q - mj.q).max(axis=0)
    assert diff.max() < 1e-8, diff
    # the term is there: the paper's robot moves otherwise
    ideal = simulate(Robot(), ComputedForce(robot, TURN, wn=20.0), t, [0, 0, 0], [0, 0, 0],
                     control_period=0.002)
    assert np.abs(ideal.q - sim.q).max() > 1e-6
    if case == "saturation":
        assert sim.saturated_time.max() > 0.01
        np.testing.assert_allclose(mj.saturated_time, sim.saturated_time, rtol=0, atol=1e-9)


def test_the_mujoco_model_carries_the_payload_damping_and_limits():
    r = Robot(payload_mass=0.8, payload_inertia=0.003, payload_offset=(0.04, -0.02),
              viscous=(3.0, 2.0, 1.0), force_limit=(60.0, 50.0, 40.0))
    m, d = pm.load(r)
    bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "payload")
    assert m.body_mass[bid] == 0.8 and m.body_inertia[bid][2] == pytest.approx(0.003)
    assert m.body_pos[bid][:2].tolist() == [0.04, -0.02]
    assert sorted(m.dof_damping.tolist())[-3:] == [1.0, 2.0, 3.0]
    assert m.actuator_ctrlrange[:, 1].tolist() == [60.0, 50.0, 40.0]
    # the static forces of the loaded robot hold MuJoCo's platform still (the payload's weight)
    f = bias_forces(r, [0, 0, 0], [0, 0, 0])
    res = pm.run(r, lambda t, q, qd: f, [0.0, 0.01], [0, 0, 0], [0, 0, 0], timestep=1e-4)
    assert np.abs(res.q).max() < 1e-9
    res = pm.run(Robot(), lambda t, q, qd: f, [0.0, 0.01], [0, 0, 0], [0, 0, 0], timestep=1e-4)
    assert np.abs(res.q).max() > 1e-6


def test_the_exact_linearisation_has_the_payload_and_the_friction():
    # the state matrix of the tangent pass against central differences of forward_dynamics
    # with the forces held (an independent route through the checked public function)
    from prp3lib.dynamics import state_matrix
    r = LOADED.replace(friction_speed=0.05)
    q, qd = np.array([0.01, 0.02, 0.1]), np.array([0.05, -0.03, 0.2])
    A = state_matrix(r, q, qd)[0]
    f, h, x = bias_forces(r, q, qd), 1e-6, np.concatenate([q, qd])
    N = np.zeros((6, 6))
    N[:3, 3:] = np.eye(3)
    for k in range(6):
        up, dn = x.copy(), x.copy()
        up[k] += h
        dn[k] -= h
        N[3:, k] = (forward_dynamics(r, up[:3], up[3:], f) - forward_dynamics(r, dn[:3], dn[3:], f)) / (2 * h)
    assert np.abs(A - N).max() < 1e-7 * np.abs(N).max()
    assert np.abs(A - state_matrix(Robot(), q, qd)[0]).max() > 1.0      # the terms are in it
