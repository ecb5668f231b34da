"""Direct kinematics (prp3lib.forward_kinematics): round trips with the inverse problem, the
hand-derived special cases, the degenerate second root, bad and singular input."""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from prp3lib import (CosineTrajectory, Robot, SingularityError, WorkspaceError, forward_kinematics,
                     inverse_kinematics)
from prp3lib.direct_kinematics import assembly_modes, closure_sum, pose_at
from prp3lib.geometry import leg_geometry, loop_closure_residual
from prp3lib.velocities import v10 as inverse_v10

S3 = math.sqrt(3.0)
PROFILE = settings(derandomize=True, deadline=None, database=None, max_examples=60,
                   suppress_health_check=[HealthCheck.too_slow])


def random_poses(robot, rng, n, margin=0.02):
    """Poses inside every stroke and at least ``margin`` (in sin(phi - pi/3)) from type I, (3, M)."""
    l0 = robot.l0
    q = np.stack([rng.uniform(-0.4, 0.4, n) * l0, rng.uniform(-0.4, 0.4, n) * l0,
                  rng.uniform(-math.pi / 3, math.pi, n)])
    g = leg_geometry(robot, q, check=False)
    lo, hi = robot.lam_min, robot.lam_max
    ok = (((g.lam10 > lo) & (g.lam10 < hi) & (g.lam32 > lo) & (g.lam32 < hi)).all(axis=1)
          & (np.abs(np.sin(q[2] - math.pi / 3)) > margin))
    return q[:, ok]


@PROFILE
@given(l0=st.floats(0.05, 5.0), seed=st.integers(0, 2 ** 32 - 1))
def test_round_trip_random_robots_and_poses(l0, seed):
    robot = Robot(l0=l0)
    rng = np.random.default_rng(seed)
    q = random_poses(robot, rng, 400)
    assert q.shape[1] > 20
    qd = rng.normal(size=q.shape) * np.array([[l0], [l0], [1.0]])
    lam10 = leg_geometry(robot, q).lam10
    v10 = inverse_v10(robot, q, qd)
    fk = forward_kinematics(robot, lam10, v10)
    assert fk.q.shape == fk.qd.shape == (q.shape[1], 3)
    assert np.abs(fk.q[:, :2] - q[:2].T).max() <= 1e-12 * max(1.0, l0)
    assert np.abs(fk.q[:, 2] - q[2]).max() <= 1e-12
    assert np.abs(fk.qd - qd.T).max() <= 1e-10 * max(1.0, np.abs(qd).max())


def test_round_trip_of_the_paper_motion():
    robot = Robot()
    t = np.linspace(0.0, 3.0, 301)
    kin = inverse_kinematics(robot, CosineTrajectory(x_amp=0.01, y_amp=0.025, phi_amp=math.pi / 12), t)
    fk = forward_kinematics(robot, kin.lam10, kin.v10)
    assert np.abs(fk.q - kin.q.T).max() < 1e-12
    assert np.abs(fk.qd - kin.qd.T).max() < 1e-10
    assert np.abs(fk.lam32 - kin.lam32).max() < 1e-12


def test_one_state_gives_3_vectors_and_satisfies_the_matrix_loop_closure():
    robot = Robot()
    lam10 = np.array([0.05, -0.02, 0.11])
    fk = forward_kinematics(robot, lam10, [0.1, 0.0, -0.2])
    assert fk.q.shape == fk.qd.shape == fk.lam32.shape == (3,)
    # eq. (8) with the 3x3 rotation matrices, an independent route to the closure
    res = loop_closure_residual(robot, fk.q.reshape(3, 1), lam10.reshape(1, 3), fk.lam32.reshape(1, 3))
    assert np.abs(res).max() < 1e-15


def test_hand_cases():
    robot = Robot()
    l0 = robot.l0
    # G raised by y at phi = 0: lam10 = (y / sqrt3) (2, -1, -1), the translation of chapter 3
    y = 0.04
    fk = forward_kinematics(robot, (y / S3) * np.array([2.0, -1.0, -1.0]))
    assert np.allclose(fk.q, [0.0, y, 0.0], atol=1e-15)
    # equal sliders u: by symmetry G = O, and (by hand, from the factored equation)
    # tan((phi - pi/3) / 2) = (6 u - sqrt3 l0) / (3 l0); each collar at lam32 = u
    for u in (-0.15, -0.05, 0.0, 0.05, 0.12):
        fk = forward_kinematics(robot, [u, u, u])
        phi = math.pi / 3 + 2 * math.atan((6 * u - S3 * l0) / (3 * l0))
        assert abs(fk.q[2] - phi) < 1e-14
        assert np.allclose(fk.q[:2], 0.0, atol=1e-15) and np.allclose(fk.lam32, u, atol=1e-15)
    # the coefficients at the home position: a = 3 l0 / 2, b = sqrt3 l0 / 2, c = 3 l0 / 2
    a, b, c = closure_sum(robot, np.zeros(3))
    assert np.allclose([a[0], b[0], c[0]], [1.5 * l0, 0.5 * S3 * l0, 1.5 * l0], rtol=1e-15)


def test_the_other_root_is_the_platform_lying_on_the_base():
    robot = Robot(l0=0.4)
    rng = np.random.default_rng(7)
    lam10 = leg_geometry(robot, random_poses(robot, rng, 300)).lam10
    m = assembly_modes(robot, lam10)
    fk = forward_kinematics(robot, lam10)
    # the general roots psi +- arccos(c / r) contain the reflected root of forward_kinematics
    assert np.abs(m.phi[:, 0] - fk.q[:, 2]).max() < 1e-9
    # the other one: phi = pi/3 (every rail along its platform edge), G = O and, by hand,
    # lam32 = l0 / sqrt3 - lam10 (the collar takes up what the slider leaves)
    assert np.abs(m.phi[:, 1] - math.pi / 3).max() < 1e-9 and m.degenerate[:, 1].all()
    assert not m.degenerate[:, 0].any()
    assert np.abs(m.q[:, 1, :2]).max() < 1e-12
    assert np.abs(m.lam32[:, 1] - (robot.l0 / S3 - lam10)).max() < 1e-12
    assert m.inside[:, 1].all()          # it respects the strokes: it is excluded as singular
    for k in range(2):                   # both satisfy the loop closures of eq. (8)
        res = loop_closure_residual(robot, m.q[:, k].T, lam10, m.lam32[:, k])
        assert np.abs(res).max() < 1e-12
    with pytest.raises(SingularityError, match="type I"):
        leg_geometry(robot, m.q[:5, 1].T)


@pytest.mark.parametrize("bad, exc, match", [
    ("0.1", TypeError, "lam10 must be an array of real numbers"),
    ([0.1j, 0.0, 0.0], TypeError, "lam10 must be an array of real numbers"),
    ([0.0, 0.0], ValueError, r"lam10 must have shape \(N, 3\)"),
    (np.zeros((2, 2)), ValueError, r"lam10 must have shape \(N, 3\)"),
    ([0.0, float("nan"), 0.0], ValueError, "leg B: lam10 is not finite"),
    ([0.0, 0.0, float("inf")], ValueError, "leg C: lam10 is not finite"),
    ([0.0, 0.4, 0.0], WorkspaceError, r"leg B: slider leaves its base edge .*lam10 = 0.4 m"),
    ([-0.2, 0.0, 0.0], WorkspaceError, r"leg A: slider leaves its base edge .*lam10 = -0.2 m"),
    ([0.3, 0.3, -0.17], WorkspaceError, r"leg C: collar leaves its platform edge .*lam32 = 0.3782 m"),
])
def test_bad_slider_positions(bad, exc, match):
    with pytest.raises(exc, match=match) as info:
        forward_kinematics(Robot(), bad)
    assert str(info.value).startswith("forward_kinematics: ")


def test_workspace_error_names_the_sample_and_leg():
    lam = np.zeros((4, 3))
    lam[2] = [0.3, 0.3, -0.17]
    with pytest.raises(WorkspaceError) as info:
        forward_kinematics(Robot(), lam)
    assert info.value.leg == "C" and info.value.index == 2
    assert info.value.limit == pytest.approx((Robot().lam_min, Robot().lam_max))


def test_bad_rates_and_robot():
    with pytest.raises(ValueError, match="v10 must have the shape of lam10"):
        forward_kinematics(Robot(), np.zeros((2, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="leg A: v10 is not finite at sample 0: nan"):
        forward_kinematics(Robot(), np.zeros(3), [float("nan"), 0.0, 0.0])
    with pytest.raises(TypeError, match="v10 must be an array of real numbers"):
        forward_kinematics(Robot(), np.zeros(3), "fast")
    with pytest.raises(TypeError, match="robot must be a prp3lib.Robot"):
        forward_kinematics(None, np.zeros(3))


@pytest.mark.parametrize("dphi, shifted", [(0.0, False), (4e-4, False), (-9e-4, False), (4e-4, True)])
def test_singular_slider_positions(dphi, shifted):
    robot = Robot()
    if shifted:     # G off the centre: the slider positions from the inverse problem
        lam10 = leg_geometry(robot, np.array([[2e-5], [-1e-5], [math.pi / 3 + dphi]]), check=False).lam10
        assert (np.abs(lam10) < robot.lam_max).all()
    else:           # equal sliders u, tan(dphi / 2) = (6 u - sqrt3 l0) / (3 l0) by hand
        l0 = robot.l0
        lam10 = np.full(3, (3 * l0 * math.tan(dphi / 2) + S3 * l0) / 6)
    with pytest.raises(SingularityError, match="type I singularity") as info:
        forward_kinematics(robot, lam10)
    assert info.value.kind == "type I"
    # for this robot det K vanishes at the same orientation: the type II check fires too
    assert "type II" in str(info.value)


def test_just_off_the_singularity_is_accepted():
    robot = Robot()
    q = np.array([[2e-4], [-1e-4], [math.pi / 3 - 0.01]])
    lam10 = leg_geometry(robot, q).lam10
    assert abs(forward_kinematics(robot, lam10).q[0, 2] - q[2, 0]) < 1e-12


@pytest.mark.parametrize("lam10, what", [([0.0, math.nan, 0.0], r"closure_sum: lam10 is not finite at sample 0, column 1: nan"),
                                         ([[0.0, 0.0, -math.inf]], r"closure_sum: lam10 is not finite at sample 0, column 2: -inf")])
def test_closure_sum_refuses_slider_positions_that_are_not_finite(lam10, what):
    with pytest.raises(ValueError, match=what):
        closure_sum(Robot(), lam10)


@pytest.mark.parametrize("phi, error, what", [
    (True, TypeError, "pose_at: phi must be an array of real numbers, got dtype bool"),
    ("0.1", TypeError, "pose_at: phi must be an array of real numbers, got a string '0.1'"),
    (None, TypeError, "pose_at: phi must be an array of real numbers"),
    ([1j], TypeError, "pose_at: phi must be an array of real numbers, got dtype complex128"),
    ([math.nan], ValueError, r"pose_at: phi must be finite, got nan at index \(0,\)"),
    ([0.1, 0.2], ValueError, r"pose_at: phi must have shape \(1,\), one orientation a row of lam10, got shape \(2,\)"),
])
def test_pose_at_checks_its_orientations(phi, error, what):
    with pytest.raises(error, match=what):
        pose_at(Robot(), np.zeros((1, 3)), phi)
    x, y, lam32 = pose_at(Robot(), np.zeros((1, 3)), 0.0)      # one number for one row: accepted
    assert abs(x[0]) < 1e-15 and abs(y[0]) < 1e-15
