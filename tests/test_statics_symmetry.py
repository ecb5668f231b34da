"""Statics and symmetry checks of the Newton-Euler solver (prp3lib.newton_euler).

None of the expected values below is produced by the code under test: they are
hand-derived formulas (central configuration), a virtual-work statement built
from a loop closure solved here with ``np.linalg.solve`` and differentiated by
finite differences, or the same solver evaluated at a *different* (rotated)
state.
"""

import math

import numpy as np
import pytest

from prp3lib.newton_euler import newton_euler
from prp3lib.robot import Robot
from prp3lib.trajectory import PoseTrajectory

S3 = math.sqrt(3.0)
ALPHA = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0])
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
