r"""Inverse geometry, eq. (7)-(10) (prp3lib.geometry) and the type II measure.

Independent routes used for the expected values:

* the matrix form of the loop closure, eq. (8), with the 3x3 matrices
  (``loop_closure_residual``), which shares nothing with the planar closed
  form of ``leg_geometry`` but the unknowns it checks;
* the points of the mechanism built here from the base triangle alone
  (``_points``) and each leg's 2x2 loop solved here with ``np.linalg.solve``;
* values derived by hand in the comments.
"""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, QuinticTrajectory, Robot, inverse_kinematics
from prp3lib.geometry import (leg_geometry, lam10, lam32, loop_closure_residual, phi21, r3G, r10,
                              sin_type_i)
from prp3lib.velocities import type_ii_matrix, type_ii_measure
from prp3lib import geometry
from _shared import hand_eq10

S3 = math.sqrt(3.0)
ALPHA = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0])
T = np.linspace(0.0, 3.0, 301)
RNG = np.random.default_rng(8)

MOTIONS = {
    "paper_y": CosineTrajectory(y_amp=0.025),
    "paper_phi": CosineTrajectory(phi_amp=np.pi / 12),
    "mixed": CosineTrajectory(x_amp=0.01, y_amp=-0.02, phi_amp=-0.2),
    "quintic": QuinticTrajectory(x_amp=-0.03, y_amp=0.02, phi_amp=0.25),
}


def _base(l0):
    """Base vertices A0, B0, C0 and rail directions, from the description of Fig. 1."""
    A0 = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    # rail i runs along the base edge leaving i0: A0 -> B0, B0 -> C0, C0 -> A0
    e = np.roll(A0, -1, axis=0) - A0
    e /= np.linalg.norm(e, axis=1)[:, None]
    return A0, e


def _points(l0, q):
    """A3 (G + R p_i) and the edge directions d_i, independent of the library.

    At the central configuration every joint value is 0, so A3 = A1 = A0 + l0/sqrt3 e
    (a third of the base edge l = sqrt3 l0 from i0); this fixes the platform vectors
    p_i = G -> A3 at phi = 0. The platform edge through A3 has the direction angle
    alpha_i + phi - pi/3 (the coefficient of lam32 in eq. 10); both turn with the
    platform, R being the active rotation by phi.
    """
    x, y, phi = q
    A0, e = _base(l0)
    p = A0 + (l0 / S3) * e                       # G -> A3 at the central configuration
    c, s = math.cos(phi), math.sin(phi)
    R = np.array([[c, -s], [s, c]])
    A3 = np.array([x, y]) + p @ R.T
    ang = ALPHA - math.pi / 3.0 + phi
    d = np.stack([np.cos(ang), np.sin(ang)], axis=1)
    return A0, e, A3, d


def _solve_loops(l0, q):
    """(l0/sqrt3 + lam10) e + lam32 d = A3 - A0, solved leg by leg with np.linalg.solve."""
    A0, e, A3, d = _points(l0, q)
    lam10_, lam32_ = np.empty(3), np.empty(3)
    for i in range(3):
        sol = np.linalg.solve(np.column_stack([e[i], d[i]]), A3[i] - A0[i])
        lam10_[i], lam32_[i] = sol[0] - l0 / S3, sol[1]
    return lam10_, lam32_


def _random_poses(n, l0=0.3, seed=3):
    rng = np.random.default_rng(seed)
    q = np.stack([rng.uniform(-0.04, 0.04, n) * l0 / 0.3, rng.uniform(-0.04, 0.04, n) * l0 / 0.3,
                  rng.uniform(-0.4, 0.4, n)])
    return q


# ---------------------------------------------------------------------------
# eq. (8): the matrix loop closure
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("name", list(MOTIONS))
def test_loop_closure_matrix_form_along_motions(name):
    robot = Robot()
    kin = inverse_kinematics(robot, MOTIONS[name], T)
    res = loop_closure_residual(robot, kin.q, kin.lam10, kin.lam32)
    assert res.shape == (T.size, 3, 3)
    assert np.abs(res).max() <= 1e-12


@pytest.mark.parametrize("l0", [0.3, 0.05, 1.7])
def test_loop_closure_matrix_form_random_poses(l0):
    robot = Robot(l0=l0)
    q = _random_poses(200, l0)
    g = leg_geometry(robot, q)
    res = loop_closure_residual(robot, q, g.lam10, g.lam32)
    assert np.abs(res).max() <= 1e-12 * max(1.0, l0)


def test_loop_closure_residual_detects_a_wrong_solution():
    """The check can fail: perturbing lam32 by 1 um leaves a 1 um residual."""
    robot = Robot()
    q = _random_poses(5)
    g = leg_geometry(robot, q)
    bad = g.lam32 + 1e-6
    res = loop_closure_residual(robot, q, g.lam10, bad)
    np.testing.assert_allclose(np.linalg.norm(res, axis=2), 1e-6, rtol=1e-6)


def test_r3G_and_r10_are_the_papers_vectors():
    """eq. (9): r3^G = l0/2 [0, 1, -1/sqrt3] and A1 at the central configuration."""
    robot = Robot(l0=0.4)
    np.testing.assert_allclose(r3G(robot), 0.2 * np.array([0.0, 1.0, -1.0 / S3]))
    A0, e = _base(0.4)
    for j in range(3):
        np.testing.assert_allclose(r10(robot, 0.0, j)[:2], A0[j] + 0.4 / S3 * e[j], atol=1e-15)
        np.testing.assert_allclose(r10(robot, 0.05, "ABC"[j])[:2], A0[j] + (0.4 / S3 + 0.05) * e[j],
                                   atol=1e-15)


# ---------------------------------------------------------------------------
# by hand
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("l0", [0.3, 1.0])
def test_central_configuration_all_zero(l0):
    robot = Robot(l0=l0)
    q = np.zeros((3, 1))
    g = leg_geometry(robot, q)
    np.testing.assert_allclose(g.lam10, 0.0, atol=1e-15)
    np.testing.assert_allclose(g.lam32, 0.0, atol=1e-15)
    np.testing.assert_array_equal(phi21(q), 0.0)
    kin = inverse_kinematics(robot, CosineTrajectory(), [0.0, 1.0])   # zero amplitudes
    np.testing.assert_allclose(kin.lam10, 0.0, atol=1e-15)
    np.testing.assert_allclose(kin.lam32, 0.0, atol=1e-15)
    np.testing.assert_array_equal(kin.phi21, 0.0)


@pytest.mark.parametrize("h", [0.025, -0.04, 0.1])
def test_vertical_translation_by_hand(h):
    r"""Translate the platform by (0, h) at phi = 0.

    At phi = 0 every point of the platform moves by (0, h); at the central
    configuration lam = 0, so the loop of leg i becomes
    lam10 e_i + lam32 d_i = (0, h), with d_i at angle alpha_i - pi/3.

    * Leg A: e = (1/2, sqrt3/2), d = (1, 0). y: lam10 sqrt3/2 = h, so
      lam10 = h / sin 60deg = 2h/sqrt3; x: lam10/2 + lam32 = 0, lam32 = -h/sqrt3.
    * Leg B: e = (-1, 0), d = (-1/2, sqrt3/2). y: lam32 sqrt3/2 = h, lam32 = 2h/sqrt3;
      x: -lam10 - lam32/2 = 0, lam10 = -h/sqrt3.
    * Leg C: e = (1/2, -sqrt3/2), d = (-1/2, -sqrt3/2). x: lam10 = lam32;
      y: -sqrt3/2 (lam10 + lam32) = h, lam10 = lam32 = -h/sqrt3.
    """
    robot = Robot()
    g = leg_geometry(robot, np.array([[0.0], [h], [0.0]]))
    np.testing.assert_allclose(g.lam10[0], [2 * h / S3, -h / S3, -h / S3], rtol=1e-13, atol=1e-17)
    np.testing.assert_allclose(g.lam32[0], [-h / S3, 2 * h / S3, -h / S3], rtol=1e-13, atol=1e-17)
    np.testing.assert_allclose(lam10(robot, np.array([[0.0], [h], [0.0]]))[0], g.lam10[0])
    np.testing.assert_allclose(lam32(robot, np.array([[0.0], [h], [0.0]]))[0], g.lam32[0])


@pytest.mark.parametrize("x", [0.02, -0.1])
def test_horizontal_translation_by_hand(x):
    r"""Translate by (x, 0) at phi = 0: lam10 e + lam32 d = (x, 0).

    * A: e = (1/2, sqrt3/2), d = (1, 0): y gives lam10 = 0, then lam32 = x.
    * B: e = (-1, 0), d = (-1/2, sqrt3/2): y gives lam32 = 0, then lam10 = -x.
    * C: e = (1/2, -sqrt3/2), d = (-1/2, -sqrt3/2): y gives lam32 = -lam10,
      x gives lam10 = x.
    """
    g = leg_geometry(Robot(), np.array([[x], [0.0], [0.0]]))
    np.testing.assert_allclose(g.lam10[0], [0.0, -x, x], atol=1e-15)
    np.testing.assert_allclose(g.lam32[0], [x, 0.0, -x], atol=1e-15)


def test_pure_rotation_is_symmetric():
    """A rotation about O is symmetric under the 120-degree turn: the legs' values are equal."""
    g = leg_geometry(Robot(), np.array([[0.0, 0.0], [0.0, 0.0], [0.2, -0.3]]))
    for arr in (g.lam10, g.lam32):
        np.testing.assert_allclose(arr - arr[:, :1], 0.0, atol=1e-15)
    # and it is the value solved here
    for k, phi in enumerate((0.2, -0.3)):
        l10, l32 = _solve_loops(0.3, (0.0, 0.0, phi))
        np.testing.assert_allclose(g.lam10[k], l10, atol=1e-14)
        np.testing.assert_allclose(g.lam32[k], l32, atol=1e-14)


# ---------------------------------------------------------------------------
# point positions, independent of the solver
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("l0", [0.3, 0.8])
def test_points_lie_on_rails_and_edges(l0):
    robot = Robot(l0=l0)
    q = _random_poses(60, l0, seed=11)
    g = leg_geometry(robot, q)
    for k in range(q.shape[1]):
        A0, e, A3, d = _points(l0, q[:, k])
        A1 = A0 + (l0 / S3 + g.lam10[k])[:, None] * e
        # A1 lies on the platform edge line through A3 (2-D cross product zero) ...
        cross = (A1[:, 0] - A3[:, 0]) * d[:, 1] - (A1[:, 1] - A3[:, 1]) * d[:, 0]
        np.testing.assert_allclose(cross, 0.0, atol=1e-14 * l0)
        # ... at the signed distance lam32 from A1 to A3: A3 = A1 + lam32 d
        np.testing.assert_allclose(A1 + g.lam32[k][:, None] * d, A3, atol=1e-14 * l0)
        # the library's lever arms are A1 - G
        np.testing.assert_allclose(np.stack([g.rx[k], g.ry[k]], axis=1), A1 - q[:2, k], atol=1e-14 * l0)
        # and its edge directions are d
        np.testing.assert_allclose(np.stack([g.dx[k], g.dy[k]], axis=1), d, atol=1e-15)


def test_random_poses_match_own_2x2_solve():
    robot = Robot()
    q = _random_poses(100, seed=5)
    g = leg_geometry(robot, q)
    for k in range(q.shape[1]):
        l10, l32 = _solve_loops(0.3, q[:, k])
        np.testing.assert_allclose(g.lam10[k], l10, atol=1e-14)
        np.testing.assert_allclose(g.lam32[k], l32, atol=1e-14)


def test_vectorised_equals_one_sample_at_a_time():
    robot = Robot(l0=0.35)
    q = _random_poses(40, 0.35, seed=2)
    g = leg_geometry(robot, q)
    for k in range(q.shape[1]):
        g1 = leg_geometry(robot, q[:, k:k + 1])
        for name in ("lam10", "lam32", "dx", "dy", "rx", "ry"):
            np.testing.assert_allclose(getattr(g1, name)[0], getattr(g, name)[k], rtol=0, atol=1e-15)


def test_shapes():
    g = leg_geometry(Robot(), _random_poses(7))
    for name in ("lam10", "lam32", "dx", "dy", "rx", "ry"):
        assert getattr(g, name).shape == (7, 3)
    assert g.D.shape == (7,)
    np.testing.assert_allclose(g.D, sin_type_i(_random_poses(7)[2]), atol=1e-15)


# ---------------------------------------------------------------------------
# the type II measure
# ---------------------------------------------------------------------------
def test_type_ii_closed_form():
    r"""type_ii_measure = 1 - 2 / (sqrt3 l0) sum_i lam32_i.

    Derivation. Row i of K is [n_i^T, m_i] with n_i = k x d_i and
    m_i = (A1_i - G) . d_i. Expanding det K along its last column, the
    cofactor of m_i is the 2-D cross product n_{i+1} x n_{i+2} = d_{i+1} x d_{i+2}
    = sin(2 pi / 3) = sqrt3/2 (the edges are 120 degrees apart, cyclically), so
    det K = sqrt3/2 sum_i m_i. With A1 = A3 - lam32 d and A3 - G = R p_i,
    m_i = p_i . d_i(phi=0) - lam32_i = |p| cos(60 deg) - lam32_i = l0/(2 sqrt3) - lam32_i
    (p_i has length l0/sqrt3 and makes 60 degrees with the edge). So
    det K = sqrt3/2 (sqrt3 l0/2 - sum lam32) and, at the centre (lam32 = 0),
    det K0 = 3 l0 / 4; the ratio is 1 - 2/(sqrt3 l0) sum lam32.
    """
    for l0 in (0.3, 0.9):
        robot = Robot(l0=l0)
        q = _random_poses(300, l0, seed=4)
        g = leg_geometry(robot, q)
        mu = type_ii_measure(robot, q)
        np.testing.assert_allclose(mu, 1.0 - 2.0 / (S3 * l0) * g.lam32.sum(axis=1), rtol=0, atol=1e-12)
        # the same from the solver-independent loop solution
        sums = np.array([_solve_loops(l0, q[:, k])[1].sum() for k in range(q.shape[1])])
        np.testing.assert_allclose(mu, 1.0 - 2.0 / (S3 * l0) * sums, atol=1e-12)
        # and as a determinant of K built from the points
        dets = []
        for k in range(q.shape[1]):
            A0, e, A3, d = _points(l0, q[:, k])
            l10, l32 = _solve_loops(l0, q[:, k])
            A1 = A0 + (l0 / S3 + l10)[:, None] * e
            n = np.stack([-d[:, 1], d[:, 0]], axis=1)
            m = np.einsum("ij,ij->i", A1 - q[:2, k], d)
            dets.append(np.linalg.det(np.column_stack([n, m])))
        np.testing.assert_allclose(mu, np.array(dets) / (0.75 * l0), atol=1e-12)
        np.testing.assert_allclose(np.linalg.det(type_ii_matrix(robot, q)) / (0.75 * l0), mu, atol=1e-12)


def test_type_ii_measure_depends_on_phi_only():
    r"""Consequence: sum lam32 does not change with a translation.

    lam32_i sin(phi - pi/3) = e_i x (G - A0_i) + e_i x R p_i and sum_i e_i = 0, so
    sum_i lam32_i = 3 [l0/2 + l0/sqrt3 sin(phi - 2pi/3)] / sin(phi - pi/3)
    = sqrt3 l0/2 + (3 l0 / 2) tan((phi - pi/3)/2); the measure is
    -sqrt3 tan((phi - pi/3)/2). It vanishes only at phi = pi/3 (mod 2 pi), the
    type I orientation: for this robot the type II locus of the normalised
    measure lies inside the type I one.
    """
    q = _random_poses(200, seed=9)
    mu = type_ii_measure(Robot(), q)
    np.testing.assert_allclose(mu, -S3 * np.tan((q[2] - math.pi / 3.0) / 2.0), atol=1e-12)
    assert type_ii_measure(Robot(), np.zeros((3, 1)))[0] == pytest.approx(1.0, abs=1e-14)


def test_type_ii_measure_of_kinematics():
    kin = inverse_kinematics(Robot(), MOTIONS["mixed"], T)
    np.testing.assert_allclose(kin.type_ii, 1.0 - 2.0 / (S3 * 0.3) * kin.lam32.sum(axis=1), atol=1e-12)


@pytest.mark.parametrize("phi", [-0.7, -0.2, 0.0, 0.4, 0.9])
def test_translation_shift_and_lam32_sum(phi):
    rng = np.random.default_rng(11)
    for _ in range(5):
        x, y = rng.uniform(-0.05, 0.05, 2)
        dx, dy = rng.uniform(-0.03, 0.03, 2)
        l10a, l32a = hand_eq10(x, y, phi)
        l10b, l32b = hand_eq10(x + dx, y + dy, phi)
        d10, d32 = geometry.translation_shift(phi, (dx, dy))
        np.testing.assert_allclose(l10b - l10a, d10, atol=1e-13)
        np.testing.assert_allclose(l32b - l32a, d32, atol=1e-13)
        assert math.isclose(l32a.sum(), geometry.lam32_sum(Robot(), phi), abs_tol=1e-13)
    with pytest.raises(ValueError):
        geometry.translation_shift(math.pi / 3, (0.01, 0.0))
