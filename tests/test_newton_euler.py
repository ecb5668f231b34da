"""The Newton-Euler solver (prp3lib.newton_euler) and its comparison with the lead's
virtual-work inverse dynamics (prp3lib.inverse_dynamics).

The two solvers share nothing but Robot and the trajectory classes: the
Newton-Euler side computes its own leg kinematics and solves the 21x21 balance
of the seven bodies. Agreement to 1e-9 (relative to max(1, |b|_max)) on the
paper's motions and on random states and robots is the check.

Statics and symmetry (below): none of the expected values is produced by the code
under test: they are hand-derived formulas (central configuration), a virtual-work
statement built from a loop closure solved here with ``np.linalg.solve`` and
differentiated by finite differences, or the same solver evaluated at a *different*
(rotated) state. Then newton_euler is held to the main route's contract: the same
refusals, the same error types, blockwise.
"""

import math

import numpy as np
import pytest

import prp3lib.newton_euler as ne_mod
from prp3lib import inverse_dynamics, inverse_kinematics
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


# ---------------------------------------------------------------------------
# statics and symmetry
# ---------------------------------------------------------------------------
T1 = np.array([0.0])

ROBOTS = [
    Robot(),
    Robot(l0=0.45, m1=2.0, m2=0.3, m3=7.0, J2=0.004, J3=0.2, g=3.7),
    Robot(l0=0.2, m1=0.5, m2=1.5, m3=1.0, J2=0.0, J3=0.0, g=9.81),
]


def _all_forces(res):
    return np.stack([res.f10, res.n10, res.m10, res.f21y, res.f21z, res.f32, res.m32])


# ---------------------------------------------------------------------------
# Central configuration, by hand
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("robot", ROBOTS)
def test_central_configuration_by_hand(robot):
    r"""At rest at G = O, phi = 0 (then lam10 = lam32 = 0, A2_i = A3_i).

    Platform: the collar normals n_i = k x d_i are, for A, B, C,
    (0, 1), (-sqrt3/2, -1/2), (sqrt3/2, -1/2), and r_i x n_i = l0/(2 sqrt3)
    for all three legs (120-degree symmetry); the P-joint moments vanish at
    rest (m32 = -J2 * phi'' = 0). Moment balance: Q_A + Q_B + Q_C = 0;
    x: Q_B = Q_C; y: Q_A - (Q_B + Q_C)/2 = m3 g. Hence
    Q = (2/3, -1/3, -1/3) m3 g.

    Collar: R = Q n + m2 g y0 (force of the slider on the collar). With
    y1 . n = 1/2, e . n = sqrt3/2 for every leg, y1 . y0 = cos a, e . y0 = sin a:
    f21y = Q/2 + m2 g cos a, f21z = sqrt3/2 Q + m2 g sin a.
    Slider: f10 e + n10 y1 = R + m1 g y0, so f10 = f21z + m1 g sin a,
    n10 = f21y + m1 g cos a, m10 = 0.
    """
    m1, m2, m3, g = robot.m1, robot.m2, robot.m3, robot.g
    Q = np.array([2.0, -1.0, -1.0]) * m3 * g / 3.0
    f21y = Q / 2 + m2 * g * np.cos(ALPHA)
    f21z = S3 / 2 * Q + m2 * g * np.sin(ALPHA)
    f10 = f21z + m1 * g * np.sin(ALPHA)
    n10 = f21y + m1 * g * np.cos(ALPHA)

    res = newton_euler(robot, PoseTrajectory([0.0, 0.0, 0.0]), T1)
    tol = 1e-12 * robot.mass * max(g, 1.0)
    for name, ref in (("f10", f10), ("f21y", f21y), ("f21z", f21z), ("n10", n10), ("f32", Q),
                      ("m10", np.zeros(3)), ("m32", np.zeros(3)), ("p10", np.zeros(3))):
        got = getattr(res, name)[0]
        np.testing.assert_allclose(got, ref, rtol=0, atol=tol, err_msg=name)
    np.testing.assert_allclose(res.kin.lam10[0], 0.0, atol=1e-15)
    np.testing.assert_allclose(res.kin.lam32[0], 0.0, atol=1e-15)


def test_central_configuration_default_numbers():
    """The paper's data: f10 = sqrt3/2 g (m1+m2+2m3/3), -sqrt3/6 m3 g, -sqrt3/2 g (m1+m2+m3/3)."""
    res = newton_euler(Robot(), PoseTrajectory([0.0, 0.0, 0.0]), T1)
    np.testing.assert_allclose(res.f10[0], [31.8589095, -8.4957092, -23.3632003], atol=1e-6)


# ---------------------------------------------------------------------------
# Statics at general poses: virtual work with a finite-difference Jacobian
# ---------------------------------------------------------------------------
def _lam10_closure(robot, pose):
    """lam10 of the three legs at one pose, by np.linalg.solve of the loop closure."""
    x, y, phi = pose
    out = np.empty(3)
    for i, a in enumerate(ALPHA):
        e = np.array([math.cos(a), math.sin(a)])
        d = np.array([math.cos(a + phi - math.pi / 3), math.sin(a + phi - math.pi / 3)])
        c, s = math.cos(phi), math.sin(phi)
        A3 = np.array([x, y]) + np.array([[c, -s], [s, c]]) @ robot.rG3[i]
        sol = np.linalg.solve(np.column_stack([e, d]), A3 - robot.r00[i])
        out[i] = sol[0] - robot.l0 / S3
    return out


POSES = [
    (0.0, 0.0, 0.0),
    (0.03, -0.02, 0.1),
    (-0.04, 0.035, -0.3),
    (0.01, 0.045, 0.35),
    (-0.02, -0.04, 0.2),
]


@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("pose", POSES)
def test_statics_virtual_work(robot, pose):
    r"""At rest the actuators balance the potential energy: J^T f10 = grad V.

    V(q) = g [(m1 + m2) sum_i y_A1_i + m3 yG], y_A1_i = y_A0_i + (l0/sqrt3 +
    lam10_i) sin a_i, and J = d lam10 / d q is taken by central differences
    of a loop closure solved in this test, so
    sum_i f10_i dlam_i/dq_k = g (m1+m2) sum_i sin a_i dlam_i/dq_k + m3 g [k = y].
    """
    h = 1e-6
    J = np.empty((3, 3))  # J[i, k] = d lam10_i / d q_k
    for k in range(3):
        dq = np.zeros(3)
        dq[k] = h
        J[:, k] = (_lam10_closure(robot, np.add(pose, dq)) - _lam10_closure(robot, np.subtract(pose, dq))) / (2 * h)
    gradV = robot.g * (robot.m1 + robot.m2) * (np.sin(ALPHA) @ J) + np.array([0.0, robot.m3 * robot.g, 0.0])

    res = newton_euler(robot, PoseTrajectory(pose), T1)
    lhs = res.f10[0] @ J
    np.testing.assert_allclose(lhs, gradV, rtol=0, atol=1e-7 * max(1.0, np.abs(gradV).max()))


@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("pose", POSES)
def test_statics_base_wrench_equals_weight(robot, pose):
    """At rest, the base's total wrench on the mechanism cancels the total weight.

    Force: sum_i (f10 e_i + n10 y1_i) = (3 m1 + 3 m2 + m3) g y0.
    Moment about O: sum_i [A1_i x (f10 e_i + n10 y1_i) + m10_i]
    = g [(m1 + m2) sum_i x_A1_i + m3 xG], A1_i rebuilt here from lam10.
    """
    res = newton_euler(robot, PoseTrajectory(pose), T1)
    e = np.stack([np.cos(ALPHA), np.sin(ALPHA)], axis=1)
    y1 = np.stack([-np.sin(ALPHA), np.cos(ALPHA)], axis=1)
    F = res.f10[0][:, None] * e + res.n10[0][:, None] * y1          # (3, 2)
    lam = _lam10_closure(robot, pose)
    A1 = robot.r00 + (robot.l0 / S3 + lam)[:, None] * e
    W = robot.mass * robot.g
    tol = 1e-11 * max(1.0, W)
    np.testing.assert_allclose(F.sum(axis=0), [0.0, W], rtol=0, atol=tol)
    moment = np.sum(A1[:, 0] * F[:, 1] - A1[:, 1] * F[:, 0] + res.m10[0])
    expected = robot.g * ((robot.m1 + robot.m2) * A1[:, 0].sum() + robot.m3 * pose[0])
    assert abs(moment - expected) <= tol * robot.l0


# ---------------------------------------------------------------------------
# No gravity, no motion: nothing to carry
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("pose", POSES)
def test_no_gravity_at_rest_all_forces_vanish(pose):
    robot = Robot(g=0.0, J2=0.003, J3=0.1)
    res = newton_euler(robot, PoseTrajectory(pose), np.array([0.0, 1.0]))
    assert np.abs(_all_forces(res)).max() < 1e-12
    assert np.abs(res.p10).max() < 1e-12


# ---------------------------------------------------------------------------
# 120-degree symmetry
# ---------------------------------------------------------------------------
def _rot(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


@pytest.mark.parametrize("seed", range(8))
def test_rotation_by_120_degrees_permutes_the_legs(seed):
    r"""Turning the whole state by +120 degrees about O relabels the legs A->B->C->A.

    Reasoning. The rotation R = rot(2 pi/3) maps the base onto itself:
    R A0 = (l0 sqrt3/2, l0/2) = B0, R B0 = C0, R C0 = A0, and it maps the rail
    directions onto each other, a_A + 2pi/3 = a_B, a_B + 2pi/3 = a_C (mod 2pi),
    a_C + 2pi/3 = a_A. The platform triangle is also 120-degree symmetric:
    the rotated platform with orientation phi is the platform with
    orientation phi + 2pi/3, whose edge A (direction a_A + phi + 2pi/3 - pi/3)
    is the edge B of the platform with orientation phi (a_B + phi - pi/3), and
    R rG3_A = rG3_B (angles a_i - 2pi/3). So the rotated robot is the *same*
    robot at pose (R G, phi) -- phi unchanged, only G and its derivatives are
    rotated (v_G -> R v_G, a_G -> R a_G, phi', phi'' unchanged) -- with leg B
    playing leg A's former part, C playing B's, A playing C's. (Taking
    phi + 2pi/3 instead would be a different pose: it would cross the type I
    singularity at phi = pi/3 and leave the workspace.)

    All scalar forces are resolved in frames turning with the legs (e_i, y1_i,
    k x d_i) or are moments, so they carry over unchanged:
    f_new[:, B] = f_old[:, A], i.e. f_new = np.roll(f_old, 1, axis=1).
    Gravity points along -y0 and is not rotated, so the check needs g = 0.
    """
    rng = np.random.default_rng(1000 + seed)
    robot = Robot(l0=rng.uniform(0.25, 0.4), m1=rng.uniform(0.3, 2), m2=rng.uniform(0.3, 2),
                  m3=rng.uniform(1, 6), J2=rng.uniform(0, 0.01), J3=rng.uniform(0.01, 0.2), g=0.0)
    q = np.array([*rng.uniform(-0.04, 0.04, 2), rng.uniform(-0.35, 0.35)])
    qd = np.array([*rng.uniform(-0.3, 0.3, 2), rng.uniform(-1.5, 1.5)])
    qdd = np.array([*rng.uniform(-3, 3, 2), rng.uniform(-10, 10)])
    R = _rot(2 * math.pi / 3)
    rq = np.array([*(R @ q[:2]), q[2]])
    rqd = np.array([*(R @ qd[:2]), qd[2]])
    rqdd = np.array([*(R @ qdd[:2]), qdd[2]])

    old = newton_euler(robot, PoseTrajectory(q, qd, qdd), T1)
    new = newton_euler(robot, PoseTrajectory(rq, rqd, rqdd), T1)
    for name in ("f10", "p10", "f21y", "f21z", "n10", "m10", "f32", "m32"):
        a, b = getattr(old, name), getattr(new, name)
        scale = max(1.0, np.abs(a).max())
        np.testing.assert_allclose(b, np.roll(a, 1, axis=1), rtol=0, atol=1e-10 * scale, err_msg=name)
    np.testing.assert_allclose(new.kin.lam10, np.roll(old.kin.lam10, 1, axis=1), atol=1e-14)
    # and the check is not vacuous: the legs do differ
    assert np.ptp(old.f10) > 1e-3


def test_symmetry_needs_zero_gravity():
    """With gravity the rotated state is *not* a relabelling (guards the test above)."""
    robot = Robot()
    q = np.array([0.02, -0.01, 0.1])
    rq = np.array([*(_rot(2 * math.pi / 3) @ q[:2]), q[2]])
    old = newton_euler(robot, PoseTrajectory(q), T1)
    new = newton_euler(robot, PoseTrajectory(rq), T1)
    assert np.abs(new.f10 - np.roll(old.f10, 1, axis=1)).max() > 1.0


# ---------------------------------------------------------------------------
# the main route's contract: same refusals, same error types, blockwise
# ---------------------------------------------------------------------------
R = Robot()
TYPE_II_PHI = math.pi / 3 - 1.1e-3     # |sin| = 1.1e-3 passes type I, |det K| = 0.95e-3 does not

REFUSED = {
    "workspace": (CosineTrajectory(x_amp=0.1), T),
    "type I at a sample": (PoseTrajectory([0.0, 0.0, math.pi / 3 + 5e-4]), [0.0, 1.0]),
    "type II only": (PoseTrajectory([0.0, 0.0, TYPE_II_PHI]), [0.0, 1.0]),
    "type I crossed": (CosineTrajectory(phi_amp=0.6), T),
    "two crossings in a step": (CosineTrajectory(phi_amp=np.pi), [0.0, 3.0]),
    "stroke then singularity": (CosineTrajectory(x_amp=0.1, phi_amp=np.pi / 6), T),
}


@pytest.mark.parametrize("name", list(REFUSED))
def test_refuses_what_inverse_dynamics_refuses(name):
    traj, t = REFUSED[name]
    with pytest.raises(PRP3Error) as a:
        inverse_dynamics(R, traj, t)
    with pytest.raises(PRP3Error) as b:
        newton_euler(R, traj, t)
    ea, eb = a.value, b.value
    assert type(ea) is type(eb) and getattr(ea, "kind", None) == getattr(eb, "kind", None)
    assert ea.index == eb.index and ea.leg == eb.leg
    assert ea.value == pytest.approx(eb.value, rel=1e-6, abs=1e-12)


@pytest.mark.parametrize("args, what", [((None, CosineTrajectory(), T), "robot must be a prp3lib.Robot"),
                                        ((R, None, T), "has no evaluate"),
                                        ((R, CosineTrajectory(), None), "t must be"),
                                        ((R, CosineTrajectory(), "abc"), "t must be")])
def test_none_and_malformed_inputs(args, what):
    with pytest.raises(TypeError, match=what):
        newton_euler(*args)


@pytest.mark.parametrize("kin", [object(), {}, [1, 2, 3]])
def test_kin_that_is_no_kinematics(kin):
    with pytest.raises(TypeError, match="kin must be a Kinematics, a LegKinematics"):
        newton_euler(R, CosineTrajectory(), T, kin=kin)


def test_a_kinematics_is_checked_against_the_motion():
    kin = inverse_kinematics(R, CosineTrajectory(y_amp=0.02), T)
    with pytest.raises(ValueError, match="another motion"):
        newton_euler(R, CosineTrajectory(y_amp=0.025), T, kin=kin)


@pytest.mark.parametrize("block", [1, 7, 64])
def test_blocks_change_nothing(block, monkeypatch):
    traj = CosineTrajectory(x_amp=0.01, y_amp=0.025, phi_amp=0.2)
    ref = newton_euler(R, traj, T)
    monkeypatch.setattr(ne_mod, "BLOCK", block)
    res = newton_euler(R, traj, T)
    for name in ("f10", "p10", "f21y", "f21z", "n10", "m10", "f32", "m32", "residual"):
        np.testing.assert_array_equal(getattr(res, name), getattr(ref, name), err_msg=name)
    for name in ("lam10", "v10", "gamma10", "lam32", "v32", "gamma32", "A1", "d"):
        np.testing.assert_array_equal(getattr(res.kin, name), getattr(ref.kin, name), err_msg=name)
