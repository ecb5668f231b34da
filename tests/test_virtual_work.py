r"""The two routes of the inverse dynamics and the virtual velocities, eq. (15)-(25).

* ``method="planar"`` (component arrays) against ``method="matrix"`` (the 3x3
  recursions of the paper): two implementations of eq. (19)-(25) that share
  only the kinematics and the virtual velocities.
* The virtual velocities of eq. (16) checked by what they must do (compatibility
  with the constraints), with the points of the mechanism rebuilt here.
* The actuator forces at rest against a virtual-power statement built here from
  the potential energy and a finite-difference Jacobian.
"""

import math

import numpy as np
import pytest

from prp3lib import (CosineTrajectory, PoseTrajectory, QuinticTrajectory, Robot, inverse_dynamics,
                     inverse_kinematics)
from prp3lib.geometry import leg_geometry
from prp3lib.velocities import inverse_jacobian, virtual_velocities
from prp3lib.virtual_work import f10, f21y, f21z, p10

S3 = math.sqrt(3.0)
ALPHA = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0])
T = np.linspace(0.0, 3.0, 301)
FIELDS = ("f10", "p10", "f21y", "f21z")


def _random_robot(rng):
    return Robot(l0=rng.uniform(0.15, 0.6), m1=rng.uniform(0.2, 3.0), m2=rng.uniform(0.1, 2.0),
                 m3=rng.uniform(0.5, 8.0), J2=rng.uniform(0.0, 0.02), J3=rng.uniform(0.0, 0.3),
                 g=rng.uniform(0.0, 12.0))


def _random_state(rng, robot):
    s = robot.l0 / 0.3
    q = [rng.uniform(-0.04, 0.04) * s, rng.uniform(-0.04, 0.04) * s, rng.uniform(-0.5, 0.5)]
    qd = [rng.normal() * 0.3 * s, rng.normal() * 0.3 * s, rng.normal() * 1.5]
    qdd = [rng.normal() * 2.0 * s, rng.normal() * 2.0 * s, rng.normal() * 5.0]
    return q, qd, qdd


def _assert_routes_agree(dp, dm):
    for name in FIELDS:
        a, b = getattr(dp, name), getattr(dm, name)
        scale = max(np.abs(b).max(), 1e-300)
        np.testing.assert_allclose(a, b, rtol=1e-10, atol=1e-10 * scale, err_msg=name)


MOTIONS = {
    "paper_y": CosineTrajectory(y_amp=0.025),
    "paper_phi": CosineTrajectory(phi_amp=np.pi / 12),
    "mixed": CosineTrajectory(x_amp=0.01, y_amp=0.025, phi_amp=np.pi / 12),
    "quintic": QuinticTrajectory(x_amp=-0.02, y_amp=0.02, phi_amp=0.3),
}


# ---------------------------------------------------------------------------
# planar == matrix
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("name", list(MOTIONS))
def test_planar_equals_matrix_on_motions(name):
    robot = Robot()
    kin = inverse_kinematics(robot, MOTIONS[name], T)
    dp = inverse_dynamics(robot, MOTIONS[name], T, kin=kin, method="planar")
    dm = inverse_dynamics(robot, MOTIONS[name], T, kin=kin, method="matrix")
    _assert_routes_agree(dp, dm)
    assert np.abs(dp.f10).max() > 1.0          # not trivially zero


@pytest.mark.parametrize("seed", range(50))
def test_planar_equals_matrix_random_states(seed):
    rng = np.random.default_rng(1000 + seed)
    robot = _random_robot(rng)
    traj = PoseTrajectory(*_random_state(rng, robot))
    dp = inverse_dynamics(robot, traj, [0.0], method="planar")
    dm = inverse_dynamics(robot, traj, [0.0], method="matrix")
    _assert_routes_agree(dp, dm)


def test_planar_equals_matrix_zero_inertias_and_gravity():
    robot = Robot(J2=0.0, J3=0.0, g=0.0)
    traj = PoseTrajectory([0.01, -0.02, 0.2], [0.1, 0.2, -0.5], [1.0, -2.0, 3.0])
    _assert_routes_agree(inverse_dynamics(robot, traj, [0.0]),
                         inverse_dynamics(robot, traj, [0.0], method="matrix"))


def test_route_comparison_can_fail():
    """A different inertia changes f10 well beyond the tolerance."""
    traj = PoseTrajectory([0.01, -0.02, 0.2], [0.1, 0.2, -0.5], [1.0, -2.0, 3.0])
    dp = inverse_dynamics(Robot(), traj, [0.0])
    dm = inverse_dynamics(Robot(J3=0.07), traj, [0.0], method="matrix")
    with pytest.raises(AssertionError):
        _assert_routes_agree(dp, dm)


def test_vectorised_equals_per_sample():
    robot = Robot(l0=0.35, m3=4.0)
    traj = MOTIONS["mixed"]
    t = np.linspace(0.0, 3.0, 37)
    dyn = inverse_dynamics(robot, traj, t)
    for k in range(t.size):
        d1 = inverse_dynamics(robot, traj, t[k:k + 1])
        for name in FIELDS:
            np.testing.assert_allclose(getattr(d1, name)[0], getattr(dyn, name)[k], rtol=1e-13,
                                       atol=1e-12, err_msg=name)


def test_kin_reuse_and_module_functions():
    robot, traj = Robot(), MOTIONS["mixed"]
    kin = inverse_kinematics(robot, traj, T)
    a = inverse_dynamics(robot, traj, T)
    b = inverse_dynamics(robot, traj, T, kin=kin)
    assert b.kin is kin
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
        assert getattr(a, name).shape == (T.size, 3)
    np.testing.assert_array_equal(f10(robot, traj, T), a.f10)
    np.testing.assert_array_equal(p10(robot, traj, T), a.p10)
    np.testing.assert_array_equal(f21y(robot, traj, T), a.f21y)
    np.testing.assert_array_equal(f21z(robot, traj, T), a.f21z)
    np.testing.assert_allclose(a.p10, a.f10 * kin.v10, rtol=1e-15)
    np.testing.assert_array_equal(a.t, T)


def test_results_do_not_share_memory():
    """Two calls return independent arrays (no scratch buffer is handed out twice)."""
    robot, traj = Robot(), MOTIONS["mixed"]
    a = inverse_dynamics(robot, traj, T)
    saved = {n: getattr(a, n).copy() for n in FIELDS}
    b = inverse_dynamics(robot, MOTIONS["paper_y"], T)
    for n in FIELDS:
        np.testing.assert_array_equal(getattr(a, n), saved[n])
        assert not np.shares_memory(getattr(a, n), getattr(b, n))


def test_bad_method_and_foreign_kin():
    robot, traj = Robot(), MOTIONS["mixed"]
    kin = inverse_kinematics(robot, traj, T[:3])
    with pytest.raises(ValueError, match="method must be 'planar' or 'matrix', got 'fast'"):
        inverse_dynamics(robot, traj, T[:3], kin=kin, method="fast")
    with pytest.raises(ValueError, match="another robot"):
        inverse_dynamics(Robot(m3=2.0), traj, T[:3], kin=kin)
    # an equal robot is accepted
    inverse_dynamics(Robot(), traj, T[:3], kin=kin)


# ---------------------------------------------------------------------------
# virtual velocities, eq. (15)-(16)
# ---------------------------------------------------------------------------
def _points(robot, q):
    """A1 - G, rail e_i and edge d_i built from the base triangle and the library's lam10."""
    l0 = robot.l0
    A0 = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    e = np.stack([np.cos(ALPHA), np.sin(ALPHA)], axis=1)
    ang = ALPHA - math.pi / 3.0 + q[2]
    d = np.stack([np.cos(ang), np.sin(ang)], axis=1)
    return A0, e, d


POSES = [(0.0, 0.0, 0.0), (0.02, -0.01, 0.3), (-0.03, 0.02, -0.4), (0.01, 0.03, 0.7)]


@pytest.mark.parametrize("pose", POSES)
def test_virtual_velocities_are_compatible(pose):
    r"""Each virtual twist keeps the other legs' joints A2 on their platform edges.

    For an input u at joint A2 of leg j, the platform point at A2_i moves with
    b_i = vG + w k x (A1_i - G). Compatibility: for i != j the collar's joint is held,
    so b_i slides along the edge (n_i . b_i = 0); for i = j, n_j . b_j = n_j . u.
    Then the slider rates the ordinary kinematics would assign to this twist are
    J^{-1} twist: row i solves v10 e_i + v32 d_i = b_i, i.e. v10_i = (b_i x d_i)/(e_i x d_i).
    For i != j this is 0. For i = j, b_j = u + mu d_j, so v10_j = (u x d_j)/(e_j x d_j):
    1 for set 'a' and 'z' (u = e_j, the slider moves), and for set 'y'
    (u = y1 = k x e_j, a fictitious joint translation across the rail with the slider
    locked) (y1 x d)/(e x d) = -(e . d)/(e x d) = -cos(phi - pi/3)/sin(phi - pi/3).
    The collar rates satisfy b_i - u delta_ij = v32_i d_i exactly (a vector identity).
    """
    robot = Robot(l0=0.3)
    q = np.array(pose, dtype=float)
    g = leg_geometry(robot, q.reshape(3, 1))
    vv = virtual_velocities(g)
    Jinv = inverse_jacobian(robot, q.reshape(3, 1))[0]
    A0, e, d = _points(robot, q)
    A1 = A0 + (robot.l0 / S3 + g.lam10[0])[:, None] * e
    r = A1 - q[:2]
    n = np.stack([-d[:, 1], d[:, 0]], axis=1)
    y1 = np.stack([-e[:, 1], e[:, 0]], axis=1)
    cot = math.cos(q[2] - math.pi / 3) / math.sin(q[2] - math.pi / 3)
    for key, u_of, gain in (("a", e, 1.0), ("y", y1, -cot), ("z", e, 1.0)):
        for j in range(3):
            vG = np.array([vv.vG[key][0][0, j], vv.vG[key][1][0, j]])
            w = vv.omega[key][0, j]
            b = vG + w * np.stack([-r[:, 1], r[:, 0]], axis=1)
            u = np.zeros((3, 2))
            u[j] = u_of[j]
            np.testing.assert_allclose(np.einsum("ij,ij->i", n, b), np.einsum("ij,ij->i", n, u),
                                       atol=1e-13, err_msg=f"{key} {j}")
            expect = np.zeros(3)
            expect[j] = gain
            np.testing.assert_allclose(Jinv @ np.array([vG[0], vG[1], w]), expect, atol=1e-12,
                                       err_msg=f"Jinv twist {key} {j}")
            np.testing.assert_allclose(b - u, vv.v32[key][0, j][:, None] * d, atol=1e-13,
                                       err_msg=f"v32 {key} {j}")
    # eq. (7): the collars turn with the platform, so omega is the same for every leg
    assert vv.omega["a"].shape == (1, 3)


def test_virtual_velocities_central_by_hand():
    r"""The platform's virtual rotation at the central configuration, by hand.

    The compatibility rows are n_i . vG + w m_i = n_i . u delta_ij with
    m_i = (A1_i - G) . d_i = l0/(2 sqrt3) at the centre (test_geometry derives it).
    Summing the three rows, sum_i n_i = 0 (normals of an equilateral triangle), so
    w sqrt3 l0/2 = n_j . u. Set a: n . e = (k x d) . e = -(e x d) = -sin(-60 deg) = sqrt3/2,
    w = 1/l0. Set y: n . y1 = (k x d) . (k x e) = d . e = cos(-60 deg) = 1/2, w = 1/(sqrt3 l0).
    """
    robot = Robot(l0=0.3)
    vv = virtual_velocities(leg_geometry(robot, np.zeros((3, 1))))
    np.testing.assert_allclose(vv.omega["a"], 1.0 / 0.3, rtol=1e-13)
    # set y: n . y1 = cos 60 = 1/2, so w = (1/2) / (sqrt3 l0 / 2) = 1/(sqrt3 l0)
    np.testing.assert_allclose(vv.omega["y"], 1.0 / (S3 * 0.3), rtol=1e-13)


def test_virtual_v32_legs_subset():
    g = leg_geometry(Robot(), np.array([[0.01], [0.02], [0.1]]))
    full = virtual_velocities(g)
    part = virtual_velocities(g, v32_legs=(0,))
    for key in "ayz":
        np.testing.assert_allclose(part.v32[key][:, :, 0], full.v32[key][:, :, 0], atol=1e-15)
        np.testing.assert_allclose(part.omega[key], full.omega[key], atol=1e-15)


# ---------------------------------------------------------------------------
# statics by virtual power, independent of the wrench code
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("pose", POSES)
def test_statics_by_virtual_power(pose):
    r"""At rest, sum_i f10_i v10_i = dV/dt for every twist, V the potential energy.

    V = g [m3 yG + sum_i (m1 + m2) y(A1_i)], y(A1_i) = y(A0_i) + (l0/sqrt3 + lam10_i) sin a_i.
    With the three twists of the unit basis, v10 = columns of the Jacobian dlam10/dq
    (finite differences of the position solution), so f10^T Jq = grad_q V.
    """
    robot = Robot(l0=0.3, m1=1.3, m2=0.6, m3=2.5, g=9.81)
    q = np.array(pose, dtype=float)
    h = 1e-6

    def lam(qq):
        return leg_geometry(robot, np.asarray(qq, dtype=float).reshape(3, 1)).lam10[0]

    Jq = np.column_stack([(lam(q + h * ek) - lam(q - h * ek)) / (2 * h) for ek in np.eye(3)])
    gradV = robot.g * (np.array([0.0, robot.m3, 0.0])
                       + (robot.m1 + robot.m2) * Jq.T @ np.sin(ALPHA))
    f = inverse_dynamics(robot, PoseTrajectory(q), [0.0]).f10[0]
    np.testing.assert_allclose(Jq.T @ f, gradV, rtol=1e-7, atol=1e-7)


# ---------------------------------------------------------------------------
# the blocked kernels
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("block", [1, 7, 64])
def test_results_do_not_depend_on_the_block_size(block, monkeypatch):
    """The kernels work on blocks of samples; several blocks and a short last one change nothing."""
    from prp3lib.engine import block as _kernel
    from prp3lib.accelerations import gamma10
    from prp3lib.velocities import type_ii_measure, v32
    robot, traj = Robot(l0=0.33, m2=0.9), MOTIONS["quintic"]
    t = np.linspace(0.0, 3.0, 150)
    ref_k = inverse_kinematics(robot, traj, t)
    ref_d = inverse_dynamics(robot, traj, t)
    ref_m = inverse_dynamics(robot, traj, t, kin=ref_k, method="planar")
    ref_cof = [np.array(c) for c in ref_k.cof]
    monkeypatch.setattr(_kernel, "BLOCK", block)
    kin = inverse_kinematics(robot, traj, t)
    dyn = inverse_dynamics(robot, traj, t)
    reuse = inverse_dynamics(robot, traj, t, kin=ref_k)
    for name in ("lam10", "lam32", "v10", "v32", "gamma10", "gamma32", "type_ii"):
        np.testing.assert_array_equal(getattr(kin, name), getattr(ref_k, name), err_msg=name)
    for name in ("dx", "dy", "rx", "ry", "D"):
        np.testing.assert_array_equal(getattr(kin.geom, name), getattr(ref_k.geom, name), err_msg=name)
    for a, b in zip(kin.cof, ref_cof):
        np.testing.assert_array_equal(a, b)
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(dyn, name), getattr(ref_d, name), err_msg=name)
        np.testing.assert_array_equal(getattr(reuse, name), getattr(ref_m, name), err_msg=name)
        np.testing.assert_array_equal(getattr(dyn, name), getattr(reuse, name), err_msg=name)
    np.testing.assert_array_equal(leg_geometry(robot, kin.q).lam32, ref_k.lam32)
    np.testing.assert_array_equal(v32(robot, kin.q, kin.qd), ref_k.v32)
    np.testing.assert_array_equal(gamma10(robot, kin.q, kin.qd, kin.qdd), ref_k.gamma10)
    np.testing.assert_array_equal(type_ii_measure(robot, kin.q), ref_k.type_ii)


def test_empty_time_array():
    kin = inverse_kinematics(Robot(), MOTIONS["mixed"], [])
    dyn = inverse_dynamics(Robot(), MOTIONS["mixed"], np.array([]))
    assert kin.lam10.shape == (0, 3) and dyn.f10.shape == (0, 3) and dyn.p10.shape == (0, 3)


class _Strided:
    """A user trajectory returning non-contiguous, Fortran-ordered and integer arrays."""

    def __init__(self, traj):
        self.traj = traj

    def evaluate(self, t):
        q, qd, qdd = self.traj.evaluate(t)
        big = np.zeros((6, 2 * t.size))
        big[::2, ::2] = q
        return big[::2, ::2], np.asfortranarray(qd), qdd.tolist()


def test_any_array_layout_from_a_trajectory():
    robot, traj = Robot(), MOTIONS["mixed"]
    a = inverse_dynamics(robot, traj, T)
    b = inverse_dynamics(robot, _Strided(traj), T)
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))


def test_cofactors_of_kinematics_are_those_of_the_geometry():
    from prp3lib.velocities import type_ii_matrix
    robot, traj = Robot(), MOTIONS["mixed"]
    kin = inverse_kinematics(robot, traj, T[::10])
    cx, cy, cm, det = kin.cof
    K = type_ii_matrix(robot, kin.q)
    adj = np.linalg.inv(K) * np.linalg.det(K)[:, None, None]        # adj(K) = det K K^-1
    np.testing.assert_allclose(det, np.linalg.det(K), rtol=1e-12)
    # column i of adj(K) holds the cofactors of row i of K
    np.testing.assert_allclose(np.stack([cx, cy, cm], axis=1), adj, atol=1e-13)
    np.testing.assert_allclose(kin.type_ii, det / (0.75 * robot.l0), rtol=1e-14)
    vv1 = virtual_velocities(kin.geom, cof=kin.cof)
    vv2 = virtual_velocities(kin.geom)
    for key in "ayz":
        np.testing.assert_allclose(vv1.omega[key], vv2.omega[key], rtol=1e-15)
