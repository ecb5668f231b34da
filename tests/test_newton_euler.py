"""The Newton-Euler solver (prp3lib.newton_euler) and its comparison with the lead's
virtual-work inverse dynamics (prp3lib.inverse_dynamics).

The two solvers share nothing but Robot and the trajectory classes: the
Newton-Euler side computes its own leg kinematics and solves the 21x21 balance
of the seven bodies. Agreement to 1e-9 (relative to max(1, |b|_max)) on the
paper's motions and on random states and robots is the check.
"""

import math

import numpy as np
import pytest

from prp3lib.errors import PRP3Error, SingularityError
from prp3lib.newton_euler import leg_kinematics, newton_euler
from prp3lib.robot import Robot
from prp3lib.trajectory import CosineTrajectory, PoseTrajectory, evaluate_motion

from _shared import ALPHA, S3, T, random_case

PAPER = {
    "y_amp=0.025": CosineTrajectory(y_amp=0.025, duration=3.0),
    "phi_amp=pi/12": CosineTrajectory(phi_amp=np.pi / 12, duration=3.0),
}
COMPARED = ("f10", "p10", "f21y", "f21z")


def close(a, b, rel=1e-9):
    """Norm-based relative closeness: max|a - b| <= rel * max(1, max|b|); returns the ratio."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape, (a.shape, b.shape)
    return np.abs(a - b).max() / (rel * max(1.0, np.abs(b).max()))


# ---------------------------------------------------------------------------
# The Newton-Euler side on its own
# ---------------------------------------------------------------------------
def test_own_kinematics_closes_the_loops():
    """A1 + lam32 d_i = A3_i = G + rot(phi) rG3_i, A1 = A0 + (l0/sqrt3 + lam10) e_i."""
    robot = Robot(l0=0.37)
    traj = CosineTrajectory(x_amp=0.02, y_amp=-0.02, phi_amp=0.3)
    t, q, qd, qdd = evaluate_motion(traj, T)
    kin = leg_kinematics(robot, q, qd, qdd)
    e = np.stack([np.cos(ALPHA), np.sin(ALPHA)], axis=1)
    A1 = robot.r00 + (robot.l0 / S3 + kin.lam10)[..., None] * e
    c, s = np.cos(q[2])[:, None], np.sin(q[2])[:, None]
    A3 = q[:2].T[:, None, :] + np.stack([c * robot.rG3[:, 0] - s * robot.rG3[:, 1],
                                         s * robot.rG3[:, 0] + c * robot.rG3[:, 1]], axis=-1)
    ang = ALPHA + q[2][:, None] - math.pi / 3
    d = np.stack([np.cos(ang), np.sin(ang)], axis=-1)
    np.testing.assert_allclose(A1 + kin.lam32[..., None] * d, A3, rtol=0, atol=1e-15)


@pytest.mark.parametrize("which", ["10", "32"])
def test_own_kinematics_finite_differences(which):
    """v = d lam/dt and gamma = d v/dt by central differences in time (h = 1e-5 s)."""
    robot = Robot()
    traj = CosineTrajectory(x_amp=0.02, y_amp=-0.015, phi_amp=-0.25)
    h = 1e-5
    t = np.linspace(0.1, 2.9, 57)

    def kin(tt):
        _, q, qd, qdd = evaluate_motion(traj, tt)
        return leg_kinematics(robot, q, qd, qdd)

    k0, kp, km = kin(t), kin(t + h), kin(t - h)
    lam, v, gam = (f"lam{which}", f"v{which}", f"gamma{which}")
    fd_v = (getattr(kp, lam) - getattr(km, lam)) / (2 * h)
    fd_a = (getattr(kp, v) - getattr(km, v)) / (2 * h)
    assert close(fd_v, getattr(k0, v), rel=1e-7) <= 1
    assert close(fd_a, getattr(k0, gam), rel=1e-6) <= 1


def test_slider_balance_along_the_rail():
    r"""Slider along e_i: f10 - f21z - m1 g sin a_i = m1 gamma10.

    The slider feels f10 e + n10 y1 from the base, -(f21y y1 + f21z e) from the
    collar (action-reaction: f21 is the slider's force ON the collar) and
    -m1 g y0; dotted with e (e.y1 = 0, e.y0 = sin a):
    f21z = f10 - m1 (gamma10 + g sin a).
    Collar, both directions: f21y y1 + f21z e = m2 gamma10 e + m2 g y0 + f32 n.
    """
    rng = np.random.default_rng(3)
    for _ in range(20):
        robot, traj = random_case(rng)
        res = newton_euler(robot, traj, [0.0])
        g10 = res.kin.gamma10
        ref = res.f10 - robot.m1 * (g10 + robot.g * np.sin(ALPHA))
        assert close(res.f21z, ref, rel=1e-12) <= 1
        # collar, both components: R = m2 gamma10 e + m2 g y0 + f32 n
        ang = ALPHA + traj.q[2, 0] - math.pi / 3
        n = np.stack([-np.sin(ang), np.cos(ang)], axis=-1)
        y1 = np.stack([-np.sin(ALPHA), np.cos(ALPHA)], axis=-1)
        e = np.stack([np.cos(ALPHA), np.sin(ALPHA)], axis=-1)
        R = res.f21y[0][:, None] * y1 + res.f21z[0][:, None] * e
        Rref = (robot.m2 * g10[0][:, None] * e + robot.m2 * robot.g * np.array([0.0, 1.0])
                + res.f32[0][:, None] * n)
        assert close(R, Rref, rel=1e-12) <= 1
        # the trivial reactions: no rail moment, P-joint moment = -J2 phi''
        assert np.abs(res.m10).max() < 1e-12
        assert close(res.m32, np.full((1, 3), -robot.J2 * traj.qdd[2, 0]), rel=1e-12) <= 1


def test_linear_system_residual_is_tiny():
    res = newton_euler(Robot(), PAPER["y_amp=0.025"], T)
    assert res.residual.max() < 1e-12
    assert res.f10.shape == res.f21y.shape == res.f32.shape == res.m32.shape == (T.size, 3)


def test_kin_argument():
    robot, traj = Robot(), PAPER["phi_amp=pi/12"]
    a = newton_euler(robot, traj, T)
    b = newton_euler(robot, traj, T, kin=a.kin)
    np.testing.assert_array_equal(a.f10, b.f10)

    class Fake:
        lam10 = a.kin.lam10
        v10 = 2 * a.kin.v10
        gamma10 = a.kin.gamma10

    with pytest.raises(ValueError, match="kin.v10 of leg A .* another motion"):
        newton_euler(robot, traj, T, kin=Fake())       # rates twice this motion's: refused

    class Bad:
        lam10 = v10 = gamma10 = np.zeros((2, 3))

    with pytest.raises(ValueError, match="shape"):
        newton_euler(robot, traj, T, kin=Bad())


def test_type_one_singularity_raises():
    with pytest.raises(SingularityError) as info:
        newton_euler(Robot(), PoseTrajectory([0.0, 0.0, math.pi / 3]), [0.0])
    assert info.value.kind == "type I"


# ---------------------------------------------------------------------------
# Comparison with the lead's virtual-work inverse dynamics
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("name", list(PAPER))
def test_matches_inverse_dynamics_on_paper_motions(name):
    from prp3lib import inverse_dynamics

    robot, traj = Robot(), PAPER[name]
    ne = newton_euler(robot, traj, T)
    dyn = inverse_dynamics(robot, traj, T)
    ratios = {k: close(getattr(dyn, k), getattr(ne, k)) for k in COMPARED}
    print(f"{name}: max|VW - NE| / (1e-9 max(1,|NE|)) = "
          + ", ".join(f"{k} {v:.2e}" for k, v in ratios.items()))
    for k, v in ratios.items():
        assert v <= 1, f"{k}: {v * 1e-9:.3e} relative"


def test_matches_inverse_dynamics_on_random_states():
    from prp3lib import inverse_dynamics

    rng = np.random.default_rng(20120901)
    ndraw, skipped, worst = 250, 0, dict.fromkeys(COMPARED, 0.0)
    for _ in range(ndraw):
        robot, traj = random_case(rng)
        try:
            ne = newton_euler(robot, traj, [0.0, 0.5])
            dyn = inverse_dynamics(robot, traj, np.array([0.0, 0.5]))
        except PRP3Error:
            skipped += 1
            continue
        for k in COMPARED:
            worst[k] = max(worst[k], close(getattr(dyn, k), getattr(ne, k)))
    print(f"random: {ndraw} draws, {skipped} skipped; worst ratio (1 = 1e-9 relative): "
          + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
    assert skipped < 0.05 * ndraw
    for k, v in worst.items():
        assert v <= 1, f"{k}: {v * 1e-9:.3e} relative"


def test_inverse_dynamics_slider_balance():
    """The lead's f21z = f10 - m1 (gamma10 + g sin a) with gamma10 from leg_kinematics."""
    from prp3lib import inverse_dynamics

    rng = np.random.default_rng(5)
    for _ in range(30):
        robot, traj = random_case(rng)
        dyn = inverse_dynamics(robot, traj, np.array([0.0]))
        t, q, qd, qdd = evaluate_motion(traj, [0.0])
        g10 = leg_kinematics(robot, q, qd, qdd).gamma10
        ref = np.asarray(dyn.f10) - robot.m1 * (g10 + robot.g * np.sin(ALPHA))
        assert close(dyn.f21z, ref) <= 1


def test_inverse_kinematics_matches_own_kinematics():
    from prp3lib import inverse_kinematics

    robot = Robot(l0=0.33)
    traj = CosineTrajectory(x_amp=0.02, y_amp=0.01, phi_amp=-0.3)
    t, q, qd, qdd = evaluate_motion(traj, T)
    mine = leg_kinematics(robot, q, qd, qdd)
    lead = inverse_kinematics(robot, traj, T)
    for k in ("lam10", "v10", "gamma10"):
        assert close(getattr(lead, k), getattr(mine, k), rel=1e-12) <= 1, k
    # and the NE with the lead's kinematics gives the same forces
    a = newton_euler(robot, traj, T)
    b = newton_euler(robot, traj, T, kin=lead)
    assert close(b.f10, a.f10, rel=1e-12) <= 1
