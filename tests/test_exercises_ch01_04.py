r"""Exercises of chapters 1-4 and the helpers of prp3lib.teaching.

For every exercise: a right answer derived here by hand (or by a route that
does not use the function the checker's reference uses) is accepted, wrong
answers are refused, and each registered "known mistake" is recognised with
its own hint. The worked solutions of the notebooks are executed and must pass
their checkers. The teaching helpers are compared with independent routes.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from prp3lib import CosineTrajectory, Robot, inverse_kinematics  # noqa: E402
from prp3lib import exercises as ex_pkg  # noqa: E402
from prp3lib.exercises import check, exercises, reference  # noqa: E402
from prp3lib.geometry import check_strokes, leg_geometry  # noqa: E402
from prp3lib.singularities import workspace_map  # noqa: E402
from prp3lib.velocities import inverse_jacobian, type_ii_measure, v10  # noqa: E402
from prp3lib import teaching  # noqa: E402

from _shared import chapter_cells, run_worked_solutions  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ["01-robot", "02-frames", "03-geometry", "04-velocities"]
S3 = math.sqrt(3.0)
L0 = 0.3
ALPHA = np.array([math.pi / 3, math.pi, -math.pi / 3])


# ---------------------------------------------------------------------------
# independent routes (nothing from prp3lib.geometry / velocities)
# ---------------------------------------------------------------------------
def _base(l0=L0):
    A0 = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    e = np.roll(A0, -1, axis=0) - A0              # rail i: from i0 to the next vertex
    return A0, e / np.linalg.norm(e, axis=1)[:, None]


def _solve_eq10(x, y, phi, l0=L0):
    """Eq. (10) as printed in the paper, each leg's 2x2 system solved with np.linalg.solve."""
    A0, _ = _base(l0)
    lam10, lam32 = np.empty(3), np.empty(3)
    for i, a in enumerate(ALPHA):
        M = np.array([[math.cos(a), math.cos(phi - math.pi / 3 + a)],
                      [math.sin(a), math.sin(phi - math.pi / 3 + a)]])
        rhs = np.array([
            x - A0[i, 0] - l0 / (2 * S3) * math.cos(phi + a) + l0 / 2 * math.sin(phi + a),
            y - A0[i, 1] - l0 / (2 * S3) * math.sin(phi + a) - l0 / 2 * math.cos(phi + a)])
        s, lam32[i] = np.linalg.solve(M, rhs)
        lam10[i] = s - l0 / S3
    return lam10, lam32


# ---------------------------------------------------------------------------
# registry
# ---------------------------------------------------------------------------
LABELS = ["robot-1", "robot-2", "robot-3", "frames-1", "frames-2", "frames-3",
          "geometry-1", "geometry-2", "geometry-3", "velocities-1", "velocities-2", "velocities-3"]


def test_all_labels_registered():
    assert set(LABELS) <= set(exercises())


# hand values, derived in the comments
def _hand_velocities_1():
    # finite difference of the own eq. (10) solution along the paper's rotation
    traj = CosineTrajectory(phi_amp=math.pi / 12)
    h = 1e-6
    qp, qm = traj.evaluate([1.5 + h])[0][:, 0], traj.evaluate([1.5 - h])[0][:, 0]
    return (_solve_eq10(*qp)[0] - _solve_eq10(*qm)[0]) / (2 * h)


HAND = {
    # M = 3 (n - 1) - 2 j with n = 8 links (base included), j = 9 joints
    "robot-1": 3 * (8 - 1) - 2 * 9,
    # parallel axis: m3 l^2 / 12 + m3 (l0 / sqrt3)^2 = 3 * 0.27 / 12 + 3 * 0.03
    "robot-2": 3.0 * (S3 * L0) ** 2 / 12 + 3.0 * (L0 / S3) ** 2,
    # collars at l0 / sqrt3 from O, 120 degrees apart: side sqrt3 * l0 / sqrt3 = l0
    "robot-3": L0,
    # edge of leg C at angle alpha_C + phi - pi/3 = -7 pi / 12
    "frames-1": [math.cos(-7 * math.pi / 12), math.sin(-7 * math.pi / 12), 0.0],
    # theta_1 sends the normal of the plane to -x: x1 = -z0
    "frames-2": [0.0, 0.0, -1.0],
    # the edge is turned phi - pi/3 from the rail
    "frames-3": math.cos(0.2 - math.pi / 3),
    # vertical translation by y = 2 y* = 0.05 at phi = 0: (y / sqrt3) (2, -1, -1)
    "geometry-1": [2 * 0.05 / S3, -0.05 / S3, -0.05 / S3],
    # at phi = 0 the workspace is the platform triangle, bottom edge y = -l0 / 2
    "geometry-2": -L0 / 2,
    # at G = O, phi = pi/6: (l0/2 + (l0/sqrt3) sin(-pi/2)) / sin(-pi/6) for every leg
    "geometry-3": [2 * L0 * (1 / S3 - 0.5)] * 3,
    "velocities-1": None,        # filled lazily (finite difference)
    # -sqrt3 tan((phi - pi/3)/2) at phi = -pi/6: -sqrt3 tan(-pi/4) = sqrt3
    "velocities-2": S3,
    # singular values sqrt2, sqrt2, 1/sqrt3 at the centre: kappa = sqrt6
    "velocities-3": math.sqrt(6.0),
}


def _hand(label):
    return _hand_velocities_1() if label == "velocities-1" else HAND[label]


@pytest.mark.parametrize("label", LABELS)
def test_hand_value_is_accepted(label):
    fb = check(label, _hand(label))
    assert fb.ok, (label, fb.message)
    np.testing.assert_allclose(reference(label), _hand(label), rtol=1e-6, atol=1e-9)


def test_eq10_as_printed_matches_the_geometry_references():
    q = CosineTrajectory(y_amp=0.025).evaluate([3.0])[0][:, 0]
    np.testing.assert_allclose(reference("geometry-1"), _solve_eq10(*q)[0], atol=1e-14)
    q = CosineTrajectory(phi_amp=math.pi / 12).evaluate([3.0])[0][:, 0]
    np.testing.assert_allclose(reference("geometry-3"), _solve_eq10(*q)[1], atol=1e-14)


def _perturbed(value):
    v = np.asarray(value, dtype=float)
    return v * 1.1 + 0.01


@pytest.mark.parametrize("label", LABELS)
def test_wrong_answers_are_refused(label):
    ref = reference(label)
    assert not check(label, _perturbed(ref)).ok
    assert not check(label, None).ok
    assert not check(label, np.full(ref.size + 1, 1.0)).ok         # wrong shape
    assert not check(label, np.full(ref.shape, np.nan)).ok


@pytest.mark.parametrize("label", LABELS)
def test_each_known_mistake_gets_its_own_hint(label):
    ex = ex_pkg._REGISTRY[label]
    assert ex.unit and ex.hint
    assert 1 <= len(ex.mistakes)
    ref = reference(label)
    for wrong, why in ex.mistakes:
        value = np.asarray(wrong(), dtype=float)
        assert value.shape == ref.shape or value.size == ref.size, (label, why)
        fb = check(label, value)
        assert not fb.ok, (label, why)
        assert fb.message == why, (label, fb.message, why)


def test_typical_slips_are_named():
    # degrees instead of radians, and a sign slip, for scalar answers
    assert "degrees" in check("frames-3", math.cos(math.radians(0.2) - math.pi / 3)).message
    assert "sign" in check("geometry-2", L0 / 2).message.lower()
    assert "l0/sqrt(3)" in check("geometry-1", np.array(HAND["geometry-1"]) + L0 / S3).message
    assert "millimetres" in check("geometry-1", 1e3 * np.array(HAND["geometry-1"])).message
    assert "base" in check("robot-1", 0).message


# ---------------------------------------------------------------------------
# the notebooks: structure, and the worked solutions pass their checkers
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_worked_solutions_pass(name, monkeypatch, tmp_path):
    monkeypatch.chdir(ROOT / "book")
    results = run_worked_solutions(chapter_cells(name), f"{name}.md")
    assert results and all(fb.ok for fb in results.values()), results


# ---------------------------------------------------------------------------
# prp3lib.teaching against independent routes
# ---------------------------------------------------------------------------
def test_mobility_planar():
    assert teaching.mobility_planar(8, [1] * 9) == 3
    assert teaching.mobility_planar(4, [1] * 4) == 1          # four-bar
    assert teaching.mobility_planar(5, [1] * 6) == 0          # 3-PRP with welded revolutes
    with pytest.raises(ValueError):
        teaching.mobility_planar(3, [3])


@pytest.mark.parametrize("phi", [-0.7, -0.2, 0.0, 0.4, 0.9])
def test_translation_shift_and_lam32_sum(phi):
    rng = np.random.default_rng(11)
    for _ in range(5):
        x, y = rng.uniform(-0.05, 0.05, 2)
        dx, dy = rng.uniform(-0.03, 0.03, 2)
        l10a, l32a = _solve_eq10(x, y, phi)
        l10b, l32b = _solve_eq10(x + dx, y + dy, phi)
        d10, d32 = teaching.translation_shift(phi, (dx, dy))
        np.testing.assert_allclose(l10b - l10a, d10, atol=1e-13)
        np.testing.assert_allclose(l32b - l32a, d32, atol=1e-13)
        assert math.isclose(l32a.sum(), teaching.lam32_sum(Robot(), phi), abs_tol=1e-13)
    with pytest.raises(ValueError):
        teaching.translation_shift(math.pi / 3, (0.01, 0.0))


def test_type_ii_measure_phi_matches_the_determinant():
    rng = np.random.default_rng(5)
    q = np.vstack([rng.uniform(-0.05, 0.05, (2, 200)), rng.uniform(-1.0, 0.95, (1, 200))])
    np.testing.assert_allclose(type_ii_measure(Robot(), q), teaching.type_ii_measure_phi(q[2]), atol=1e-11)
    assert abs(teaching.type_ii_measure_phi(math.pi / 3)) < 1e-15
    assert abs(teaching.type_ii_measure_phi(-2 * math.pi / 3 + 1e-6)) > 1e5     # the pole


@pytest.mark.parametrize("deg", [-50, -35, 0, 20, 45, 55, 90, 120, 150])
def test_workspace_polygon_against_the_grid(deg):
    robot = Robot()
    phi = math.radians(deg)
    area = teaching.workspace_area(robot, phi)
    m = workspace_map(robot, phi, n=401)
    h = m.x[0, 1] - m.x[0, 0]
    assert math.isclose(area, m.inside.sum() * h * h, rel_tol=0.03, abs_tol=3 * h * h)
    P = teaching.workspace_polygon(robot, phi)
    # vertices are inside (within rounding) and the centroid strictly inside the strokes
    for p in list(P) + [P.mean(axis=0)]:
        g = leg_geometry(robot, np.array([[p[0]], [p[1]], [phi]]), check=False)
        assert g.lam10.min() >= robot.lam_min - 1e-12 and g.lam10.max() <= robot.lam_max + 1e-12
        assert g.lam32.min() >= robot.lam_min - 1e-12 and g.lam32.max() <= robot.lam_max + 1e-12


def test_workspace_at_phi_zero_is_the_platform_triangle():
    robot = Robot(l0=0.4)
    assert math.isclose(teaching.workspace_area(robot, 0.0), 3 * S3 / 4 * 0.4 ** 2, rel_tol=1e-12)
    # the same triangle on the other side of the singularity, and nothing below -60 degrees
    assert math.isclose(teaching.workspace_area(Robot(), 2 * math.pi / 3),
                        teaching.workspace_area(Robot(), 0.0), rel_tol=1e-12)
    assert len(teaching.workspace_polygon(Robot(), 2 * math.pi / 3)) == 3
    for deg in (-61, -90, -150, -179):
        assert teaching.workspace_area(Robot(), math.radians(deg)) == 0.0
    for deg in (-59.9, 59.9, 60.1, 179.9):            # pinched to (nearly) a point
        assert teaching.workspace_area(Robot(), math.radians(deg)) < 1e-6
    with pytest.raises(ValueError):
        teaching.workspace_polygon(Robot(), math.pi / 3)


@pytest.mark.parametrize("direction", [(0, -1), (0, 1), (1, 0), (-1, 0.3), (0.2, -0.7)])
def test_reach_is_the_first_stroke_end(direction):
    robot = Robot()
    s = teaching.reach(robot, direction, 0.1)
    u = np.asarray(direction, float) / np.linalg.norm(direction)
    inside = leg_geometry(robot, np.array([[0.999 * s * u[0]], [0.999 * s * u[1]], [0.1]]))
    assert inside.lam10.shape == (1, 3)
    from prp3lib import WorkspaceError
    with pytest.raises(WorkspaceError):
        q = np.array([[1.001 * s * u[0]], [1.001 * s * u[1]], [0.1]])
        g = leg_geometry(robot, q, check=False)
        check_strokes(robot, g.lam10, g.lam32)


def test_condition_number():
    robot = Robot()
    q = np.array([[0.03, -0.02, 0.0], [0.01, 0.04, 0.0], [0.2, -0.3, 0.0]])
    J = inverse_jacobian(robot, q).copy()
    J[:, :, 2] /= robot.l0
    np.testing.assert_allclose(teaching.condition_number(robot, q), np.linalg.cond(J))
    assert math.isclose(teaching.condition_number(robot, np.zeros((3, 1)))[0], math.sqrt(6))
    # at fixed phi, kappa depends on |OG| only
    ang = np.linspace(0, 2 * np.pi, 9)
    ring = np.vstack([0.04 * np.cos(ang), 0.04 * np.sin(ang), np.full(9, 0.3)])
    k = teaching.condition_number(robot, ring)
    np.testing.assert_allclose(k, k[0], rtol=1e-10)


def test_v10_reference_is_a_derivative():
    traj = CosineTrajectory(phi_amp=math.pi / 12)
    kin = inverse_kinematics(Robot(), traj, [1.5])
    q, qd, _ = traj.evaluate([1.5])
    np.testing.assert_allclose(v10(Robot(), q, qd)[0], kin.v10[0])
    np.testing.assert_allclose(kin.v10[0], _hand_velocities_1(), rtol=1e-6)


def test_drawings_do_not_fail():
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots()
    for q in [(0, 0, 0), (0.03, -0.02, 0.3)]:
        assert teaching.draw_platform_frame(Robot(), q, ax)
        for leg in "ABC":
            assert teaching.draw_leg_frames(Robot(), q, ax, leg)
        assert len(teaching.draw_force_lines(Robot(), q, ax)) == 3
    plt.close(fig)
