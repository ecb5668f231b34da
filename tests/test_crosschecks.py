"""prp3lib.crosschecks: the residuals are small where they should be, and large when a term is wrong.

A residual that is always ~0 proves nothing; each check here is paired with a
deliberately broken input to show that the residual detects it.
"""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, PoseTrajectory, QuinticTrajectory, Robot
from prp3lib import inverse_dynamics, inverse_kinematics
from prp3lib import crosschecks as V

T = np.linspace(0.0, 3.0, 301)
MOTIONS = {
    "vertical": CosineTrajectory(y_amp=0.025),
    "rotation": CosineTrajectory(phi_amp=math.pi / 12),
    "combined": CosineTrajectory(x_amp=0.02, y_amp=-0.015, phi_amp=-0.2, duration=3.0),
    "quintic": QuinticTrajectory(x_amp=-0.02, y_amp=0.02, phi_amp=0.15, duration=3.0),
}
ROBOTS = [Robot(), Robot(l0=0.4, m1=2.0, m2=0.3, m3=6.0, J2=0.004, J3=0.2, g=3.7)]


def test_heights_and_potential_energy_by_hand():
    r = Robot()
    kin = inverse_kinematics(r, PoseTrajectory([0.0, 0.0, 0.0]), [0.0])
    np.testing.assert_allclose(V.heights(r, kin)[0], [-r.l0 / 2, r.l0 / 2, 0.0, 0.0], atol=1e-15)
    kin = inverse_kinematics(r, PoseTrajectory([0.0, 0.01, 0.0]), [0.0])
    # slider A rises with G, B stays, C rises by half
    expected = r.g * ((r.m1 + r.m2) * (0.01 + 0.0 + 0.005) + r.m3 * 0.01)
    assert V.potential_energy(r, kin)[0] == pytest.approx(expected, rel=1e-12)


def test_kinetic_energy_pure_rotation_by_hand():
    r = Robot()
    kin = inverse_kinematics(r, PoseTrajectory([0.0, 0.0, 0.0], qd=[0.0, 0.0, 1.0]), [0.0])
    # at the central configuration A1 lies on the rail at mid-edge, and the
    # slider speed for phi' = 1 is |v10| = |(A1 - G) . d| / |sin(-pi/3)| for every leg
    v = kin.v10[0]
    np.testing.assert_allclose(v, v[0], rtol=1e-12)
    hand = 0.5 * (r.m1 + r.m2) * 3 * v[0] ** 2 + 0.5 * (3 * r.J2 + r.J3)
    assert V.kinetic_energy(r, kin)[0] == pytest.approx(hand, rel=1e-12)


@pytest.mark.parametrize("robot", ROBOTS, ids=["paper", "other"])
@pytest.mark.parametrize("name", list(MOTIONS))
def test_power_balance(robot, name):
    dyn = inverse_dynamics(robot, MOTIONS[name], T)
    res = V.power_balance_residual(robot, dyn)
    scale = np.abs(V.energy_rate(robot, dyn.kin)).max()
    assert scale > 1e-3
    assert np.abs(res).max() <= 1e-12 * max(1.0, scale)


def test_power_balance_detects_a_wrong_force():
    r = Robot()
    dyn = inverse_dynamics(r, MOTIONS["combined"], T)
    dyn.f10 = dyn.f10 * np.array([1.0, 1.0, 1.001])     # 0.1 % error on leg C
    dyn.p10 = dyn.f10 * dyn.kin.v10
    assert np.abs(V.power_balance_residual(r, dyn)).max() > 1e-5


@pytest.mark.parametrize("name", ["vertical", "rotation", "combined"])
def test_energy_fd(name):
    t = np.linspace(0.05, 2.95, 59)
    res = V.energy_fd_residual(Robot(), MOTIONS[name], t, h=1e-4)
    p = inverse_dynamics(Robot(), MOTIONS[name], t).p10.sum(axis=1)
    assert np.abs(res).max() <= 1e-6 * np.abs(p).max()


def test_work_equals_potential_energy_change():
    r = Robot()
    for name in ("vertical", "rotation", "combined", "quintic"):
        dyn = inverse_dynamics(r, MOTIONS[name], T)
        v = V.potential_energy(r, dyn.kin)
        assert V.work_done(dyn) == pytest.approx(v[-1] - v[0], rel=1e-6, abs=1e-7), name


def test_work_rules():
    class D:          # a minimal Dynamics-like object: p = 3 t^2 split over three legs
        def __init__(self, t):
            self.t = t
            self.p10 = np.repeat((t ** 2)[:, None], 3, axis=1)
    assert V.work_done(D(np.linspace(0, 1, 11))) == pytest.approx(1.0, rel=1e-14)   # Simpson: exact
    assert V.work_done(D(np.linspace(0, 1, 10))) == pytest.approx(1.0, rel=1e-2)    # trapezoid
    assert V.work_done(D(np.array([0.0]))) == 0.0


@pytest.mark.parametrize("name", ["combined", "quintic"])
def test_fd_velocities_and_accelerations(name):
    t = np.linspace(0.2, 2.8, 27)
    rv = V.fd_velocity_residual(Robot(), MOTIONS[name], t, h=1e-5)
    ra = V.fd_acceleration_residual(Robot(), MOTIONS[name], t, h=1e-5)
    assert set(rv) == {"v10", "v32", "omega21"} and set(ra) == {"gamma10", "gamma32", "eps21"}
    assert max(V.max_abs(rv).values()) < 1e-9
    assert max(V.max_abs(ra).values()) < 1e-8
    assert rv["v10"].shape == (27, 3)


def test_fd_step_study_second_order_and_detects_a_wrong_rate():
    traj = MOTIONS["combined"]
    t = np.linspace(0.2, 2.8, 14)
    e = V.fd_step_study(Robot(), traj, t, [4e-3, 2e-3, 1e-3], quantity="v32")
    np.testing.assert_allclose(e[:-1] / e[1:], 4.0, rtol=2e-2)
    e = V.fd_step_study(Robot(), traj, t, [4e-3, 2e-3], quantity="gamma10")
    np.testing.assert_allclose(e[0] / e[1], 4.0, rtol=2e-2)
    # a wrong velocity (2 % too large) leaves a floor that no step removes
    kin = inverse_kinematics(Robot(), traj, t)
    fd = V.fd_velocity_residual(Robot(), traj, t, h=1e-5)["v10"] + kin.v10 - 1.02 * kin.v10
    assert np.abs(fd).max() > 1e-4
    with pytest.raises(ValueError, match="quantity"):
        V.fd_step_study(Robot(), traj, t, [1e-3], quantity="f10")


@pytest.mark.parametrize("h", [0.0, -1e-3, float("nan")])
def test_bad_steps(h):
    with pytest.raises(ValueError, match="h must be"):
        V.fd_velocity_residual(Robot(), MOTIONS["vertical"], [1.0], h=h)


def test_bad_robot():
    with pytest.raises(TypeError, match="robot"):
        V.heights("robot", None)


@pytest.mark.parametrize("name", list(MOTIONS))
def test_newton_euler_and_routes(name):
    r = ROBOTS[1]
    ne = V.newton_euler_residual(r, MOTIONS[name], T)
    ro = V.route_residual(r, MOTIONS[name], T)
    dyn = inverse_dynamics(r, MOTIONS[name], T)
    for key in V.FORCES:
        scale = max(1.0, np.abs(getattr(dyn, key)).max())
        assert np.abs(ne[key]).max() <= 1e-10 * scale, key
        assert np.abs(ro[key]).max() <= 1e-10 * scale, key


def test_quasi_static_isolates_inertia():
    r = Robot()
    traj = MOTIONS["vertical"]
    dyn = inverse_dynamics(r, traj, T)
    st = inverse_dynamics(r, V.QuasiStatic(traj), T)
    assert np.abs(st.p10).max() == 0.0
    # the inertial part is bounded by the total moving mass times the largest acceleration
    a_max = 0.025 * (math.pi / 3) ** 2
    d = np.abs(dyn.f10 - st.f10).max()
    assert 0.0 < d < 3 * r.mass * a_max
    assert "QuasiStatic" in repr(V.QuasiStatic(traj))


def test_peak_values():
    dyn = inverse_dynamics(Robot(), MOTIONS["rotation"], T)
    pk = V.peak_values(dyn)
    assert set(pk) == {"p10", "f21y", "f21z", "f10"}
    np.testing.assert_array_equal(pk["f21z"], np.abs(dyn.f21z).max(axis=0))


def test_with_floor():
    r = V.with_floor(np.array([[0.0, -2e-15, 5.0]]), 1e-17)
    np.testing.assert_array_equal(r, [[1e-17, 2e-15, 5.0]])
    for bad in (0.0, -1.0, float("inf")):
        with pytest.raises(ValueError, match="floor"):
            V.with_floor([1.0], bad)


def test_the_energy_routes_refuse_a_payload_or_friction_they_do_not_model():
    import pytest
    from prp3lib import CosineTrajectory, Robot, inverse_dynamics, inverse_kinematics
    from prp3lib import crosschecks as cc
    traj = CosineTrajectory(y_amp=0.025)
    for robot in (Robot(payload_mass=0.5), Robot(coulomb=1.0)):
        kin = inverse_kinematics(robot, traj, [0.0, 1.0])
        for fn in (cc.kinetic_energy, cc.potential_energy, cc.energy, cc.energy_rate):
            with pytest.raises(ValueError, match="payload or rail friction is not in them"):
                fn(robot, kin)
        with pytest.raises(ValueError, match="the energy routes are the paper's robot's"):
            cc.power_balance_residual(robot, inverse_dynamics(robot, traj, [0.0, 1.0]))
