"""The virtual-work model against MuJoCo (prp3lib.mujoco): rigid inverse dynamics, tracking, pin forces."""

import math

import mujoco  # a pinned requirement
import numpy as np
import pytest

from prp3lib import CosineTrajectory, Robot, inverse_dynamics
from prp3lib import mujoco as pm
from prp3lib.control import JointPD, gains
from prp3lib.dynamics import simulate

ROBOT = Robot()
VERTICAL = CosineTrajectory(y_amp=0.025)
ROTATION = CosineTrajectory(phi_amp=math.pi / 12)
STIFF = dict(kp=1e4, kd=200.0)             # N/m, N s/m on each slider
STEP = 1e-4                                # s; with the mid-step feedforward and the PD loop


def test_model_bodies_masses_and_frames():
    m, d = pm.load(ROBOT)
    names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b) for b in range(1, m.nbody)]
    assert sorted(names) == sorted(["slider_A", "slider_B", "slider_C", "collar_A", "collar_B",
                                    "collar_C", "platform"])
    mass = {n: m.body_mass[b + 1] for b, n in enumerate(names)}
    assert mass["platform"] == ROBOT.m3 and mass["collar_B"] == ROBOT.m2 and mass["slider_C"] == ROBOT.m1
    p = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "platform")
    assert m.body_inertia[p].tolist() == pytest.approx([ROBOT.J3 / 2, ROBOT.J3 / 2, ROBOT.J3])
    assert m.opt.gravity.tolist() == [0.0, -ROBOT.g, 0.0]
    mujoco.mj_forward(m, d)
    assert np.abs(d.xpos[p]).max() < 1e-15 and np.abs(d.xmat[p] - np.eye(3).ravel()).max() < 1e-15
    assert [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in range(3)] == \
        ["slider_A", "slider_B", "slider_C"]
    # the actuator of leg B pushes its slider along e_B = (-1, 0)
    d.ctrl[:] = [0.0, 1.0, 0.0]
    mujoco.mj_forward(m, d)
    sid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "slider_B")
    jac = np.zeros((3, m.nv))
    mujoco.mj_jacBody(m, d, jac, None, sid)
    assert (jac @ d.qfrc_actuator).tolist()[:2] == pytest.approx([-1.0, 0.0])


@pytest.mark.parametrize("traj", [VERTICAL, ROTATION,
                                  CosineTrajectory(x_amp=0.02, y_amp=-0.015, phi_amp=0.2, duration=1.0)],
                         ids=["vertical", "rotation", "mixed"])
def test_rigid_inverse_dynamics_reproduces_the_forces(traj):
    t = np.linspace(0.0, traj.duration, 31)
    dyn = inverse_dynamics(ROBOT, traj, t)
    for mj, ref in zip(pm.rigid_forces(ROBOT, dyn.kin), (dyn.f10, dyn.f21y, dyn.f21z)):
        assert np.abs(mj - ref).max() < 1e-9 * np.abs(ref).max()


@pytest.fixture(scope="module", params=["vertical", "rotation"])
def tracked(request):
    traj = {"vertical": VERTICAL, "rotation": ROTATION}[request.param]
    return traj, pm.track(ROBOT, traj, 3.0, timestep=STEP, every=100, **STIFF)


@pytest.mark.slow
def test_feedforward_and_stiff_pd_follow_the_paper_motion(tracked):
    traj, tr = tracked
    err = np.abs(tr.q - traj.evaluate(tr.t)[0].T).max(axis=0)
    assert err[:2].max() < 1e-4 and err[2] < 1e-3
    assert np.abs(tr.pd).max() < 0.005 * np.abs(tr.f10).max()


@pytest.mark.slow
def test_pin_forces_of_the_constraint_solver_match_f21(tracked):
    # after the first 10 ms: at the start a soft constraint carries its load only once it
    # has yielded a little (by about 2e-4 of the force there)
    traj, tr = tracked
    dyn = inverse_dynamics(ROBOT, traj, tr.t)
    late = tr.t >= 0.01
    for col, ref in ((0, dyn.f21y[:, 1:]), (1, dyn.f21z[:, 1:])):
        err = np.abs(tr.pins[late, :, col] - ref[late]).max(axis=0)
        assert (err < 1e-3 * np.ptp(ref, axis=0)).all()


def test_a_two_percent_model_error_shows_in_the_pd_effort():
    tr = pm.track(ROBOT, VERTICAL, 1.0, timestep=STEP, every=100,
                  model=ROBOT.replace(m3=0.98 * ROBOT.m3), **STIFF)
    # the missing weight 0.02 m3 g = 0.59 N is 1.8 % of the peak force
    assert np.abs(tr.pd).max() > 0.005 * np.abs(tr.f10).max()


def test_simulate_and_mujoco_agree_under_the_same_controller():
    # PD alone (no model): a motion far from the plan, the same in both simulators
    kp, kd = gains(20.0, mass=ROBOT.mass / 3)
    tr = pm.track(ROBOT, VERTICAL, 1.0, kp=kp, kd=kd, feedforward=False, timestep=STEP, every=100)
    sim = simulate(ROBOT, JointPD(ROBOT, VERTICAL, kp, kd), tr.t, [0, 0, 0], [0, 0, 0])
    far = np.abs(sim.q - VERTICAL.evaluate(tr.t)[0].T).max(axis=0)
    diff = np.abs(sim.q - tr.q).max(axis=0)
    assert far[1] > 0.01                                   # 2.6 cm below the plan
    assert (diff < 1e-3 * far).all()


def test_model_xml_rejects_bad_options():
    with pytest.raises(TypeError, match="robot"):
        pm.model_xml("robot")
    with pytest.raises(ValueError, match="timestep"):
        pm.model_xml(ROBOT, timestep=0.0)
    with pytest.raises(ValueError, match="0.9999"):
        pm.model_xml(ROBOT, impedance=1.0)


def test_set_pose_puts_site_g_at_the_pose():
    m, d = pm.load(ROBOT)
    pm.set_pose(ROBOT, m, d, [0.01, -0.02, 0.1], [0.05, 0.0, 0.2])
    q, qd = pm.platform_pose(m, d)
    assert q.tolist() == pytest.approx([0.01, -0.02, 0.1], abs=1e-15)
    assert qd.tolist() == pytest.approx([0.05, 0.0, 0.2], abs=1e-14)
    # the pins are closed there: the collars' joints sit on the sliders
    for leg in "BC":
        c = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"collar_{leg}")
        s = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"slider_{leg}")
        assert np.abs(d.xpos[c] - d.xpos[s]).max() < 1e-15
