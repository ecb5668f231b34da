"""Power balance: the actuators' power equals the rate of change of the total energy.

With frictionless joints, sum_i p10_i = dE/dt, E = kinetic + potential energy of
the seven bodies:

    E = sum_i [ (m1 + m2) v10_i^2 / 2 + J2 w^2 / 2 + (m1 + m2) g y_A1_i ]
        + m3 |v_G|^2 / 2 + J3 w^2 / 2 + m3 g y_G

(slider and collar of a leg both move with A1 = A0 + (l0/sqrt3 + lam10) e_i,
the collar and the platform turn with w = phi'). The leg kinematics (lam10,
v10, gamma10) are taken from ``prp3lib.newton_euler.leg_kinematics`` (this
module's own, hand-derived loop closure; it is checked against finite
differences in test_newton_euler.py), not from the lead's
``inverse_kinematics``. The balance is checked

* analytically, dE/dt = sum m v.a + J w eps + m g v_y, to 1e-9 W;
* by a central finite difference of E(t) along the cosine motions;
* for the lead's ``prp3lib.inverse_dynamics`` p10 as well.
"""

import numpy as np
import pytest

from prp3lib.newton_euler import leg_kinematics, newton_euler
from prp3lib.robot import Robot
from prp3lib.trajectory import CosineTrajectory, QuinticTrajectory, evaluate_motion

from _shared import ALPHA, S3, T, random_case

MOTIONS = {
    "paper_y": CosineTrajectory(y_amp=0.025, duration=3.0),
    "paper_phi": CosineTrajectory(phi_amp=np.pi / 12, duration=3.0),
    "combined": CosineTrajectory(x_amp=0.02, y_amp=-0.015, phi_amp=-0.2, duration=1.5),
    "quintic": QuinticTrajectory(x_amp=-0.02, y_amp=0.02, phi_amp=0.15, duration=2.0),
}


def energy(robot, q, qd, kin):
    """Total energy E(t), shape (N,)."""
    mleg = robot.m1 + robot.m2
    yA1 = robot.r00[:, 1] + (robot.l0 / S3 + kin.lam10) * np.sin(ALPHA)      # (N, 3)
    w = qd[2]
    kinetic = (0.5 * mleg * (kin.v10 ** 2).sum(axis=1) + 1.5 * robot.J2 * w ** 2
               + 0.5 * robot.m3 * (qd[0] ** 2 + qd[1] ** 2) + 0.5 * robot.J3 * w ** 2)
    potential = robot.g * (mleg * yA1.sum(axis=1) + robot.m3 * q[1])
    return kinetic + potential


def energy_rate(robot, qd, qdd, kin):
    """dE/dt from the bodies' velocities and accelerations, shape (N,)."""
    mleg = robot.m1 + robot.m2
    w, eps = qd[2], qdd[2]
    legs = mleg * (kin.v10 * kin.gamma10).sum(axis=1) + mleg * robot.g * (kin.v10 @ np.sin(ALPHA))
    return (legs + 3.0 * robot.J2 * w * eps + robot.m3 * (qd[0] * qdd[0] + qd[1] * qdd[1])
            + robot.J3 * w * eps + robot.m3 * robot.g * qd[1])


@pytest.mark.parametrize("name", list(MOTIONS))
def test_power_balance_analytic(name):
    robot = Robot()
    traj = MOTIONS[name]
    t, q, qd, qdd = evaluate_motion(traj, T)
    res = newton_euler(robot, traj, t)
    dE = energy_rate(robot, qd, qdd, res.kin)
    err = np.abs(res.p10.sum(axis=1) - dE).max()
    print(f"{name}: max |sum p10 - dE/dt| = {err:.3e} W (max |dE/dt| = {np.abs(dE).max():.3e} W)")
    assert err <= 1e-9
    assert np.abs(dE).max() > 1e-3  # not vacuous


def test_power_balance_random_states():
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(100):
        robot, traj = random_case(rng)
        t, q_, qd_, qdd_ = evaluate_motion(traj, [0.0])
        res = newton_euler(robot, traj, t)
        dE = energy_rate(robot, qd_, qdd_, res.kin)
        err = abs(res.p10.sum() - dE[0])
        worst = max(worst, err / max(1.0, abs(dE[0])))
    print(f"random states: max |sum p10 - dE/dt| / max(1, |dE/dt|) = {worst:.3e}")
    assert worst <= 1e-9


@pytest.mark.parametrize("name", ["paper_y", "paper_phi", "combined"])
def test_power_balance_finite_difference(name):
    """Central difference of E(t) with h = 1e-4 s against sum p10 (O(h^2) error)."""
    robot = Robot()
    traj = MOTIONS[name]
    h = 1e-4
    t = np.linspace(0.05, traj.duration - 0.05, 101)   # stay inside the law's interval

    def E(tt):
        _, q, qd, qdd = evaluate_motion(traj, tt)
        return energy(robot, q, qd, leg_kinematics(robot, q, qd, qdd))

    fd = (E(t + h) - E(t - h)) / (2 * h)
    p = newton_euler(robot, traj, t).p10.sum(axis=1)
    err = np.abs(fd - p).max()
    print(f"{name}: max |FD dE/dt - sum p10| = {err:.3e} W, relative {err / np.abs(p).max():.3e}")
    assert err <= 1e-6 * np.abs(p).max()


@pytest.mark.parametrize("name", ["paper_y", "paper_phi", "combined"])
def test_lead_inverse_dynamics_power_balance(name):
    """The lead's virtual-work p10 satisfies the same power balance (independent of NE)."""
    from prp3lib import inverse_dynamics

    robot = Robot()
    traj = MOTIONS[name]
    t, q, qd, qdd = evaluate_motion(traj, T)
    dyn = inverse_dynamics(robot, traj, t)
    dE = energy_rate(robot, qd, qdd, leg_kinematics(robot, q, qd, qdd))
    err = np.abs(np.asarray(dyn.p10).sum(axis=1) - dE).max()
    print(f"{name}: lead's max |sum p10 - dE/dt| = {err:.3e} W")
    assert err <= 1e-9
