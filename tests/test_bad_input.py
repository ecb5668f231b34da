r"""Malformed arguments and impossible requests: the exception type and what the message names.

Each test asserts the exception class *and* that the message (and, for the
robot errors, the attributes) point at the right leg, time, value and limit.
Expected values come from hand derivations in the comments or from a 2x2 loop
solved here, never from the code under test.
"""

import math
import re

import numpy as np
import pytest

from prp3lib import (CosineTrajectory, PoseTrajectory, PRP3Error, QuinticTrajectory, Robot,
                     SingularityError, WorkspaceError, inverse_dynamics, inverse_kinematics)
from prp3lib.accelerations import gamma10, gamma32
from prp3lib.geometry import TOL_TYPE_I, check_strokes, lam10, lam32, leg_geometry
from prp3lib.trajectory import as_time, evaluate_motion
from prp3lib.velocities import TOL_TYPE_II, inverse_jacobian, v10, v32
from prp3lib.virtual_work import f10, f21y, f21z, p10

S3 = math.sqrt(3.0)
ALPHA = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0])
T = np.linspace(0.0, 3.0, 301)
TRAJ = CosineTrajectory(y_amp=0.025)


# ---------------------------------------------------------------------------
# time arrays
# ---------------------------------------------------------------------------
def test_t_two_dimensional():
    with pytest.raises(ValueError, match=re.escape("t must be a 1-D array of times, got shape (2, 2)")):
        inverse_kinematics(Robot(), TRAJ, [[0.0, 1.0], [2.0, 3.0]])


@pytest.mark.parametrize("bad, text", [(np.nan, "t[2] = nan"), (np.inf, "t[2] = inf"), (-np.inf, "t[2] = -inf")])
def test_t_not_finite(bad, text):
    t = np.array([0.0, 1.0, bad, 2.0])
    with pytest.raises(ValueError, match=re.escape(f"t must be finite: {text}")):
        inverse_kinematics(Robot(), TRAJ, t)
    with pytest.raises(ValueError, match=re.escape(text)):
        inverse_dynamics(Robot(), TRAJ, t)


@pytest.mark.parametrize("t", [["a", "b"], "abc", ["0.0", "1.5"], np.array(["1.0"]), [b"1"],
                               np.array(["1"], dtype=object)])
def test_t_of_strings(t):
    """Strings are refused even when they spell numbers (they used to be parsed silently)."""
    with pytest.raises(TypeError, match="t must be an array of real numbers"):
        inverse_kinematics(Robot(), TRAJ, t)


@pytest.mark.parametrize("t", [[True, False], np.array([1, 2], dtype="datetime64[s]"), [None, 1.0],
                               [1.0 + 0j], [0.0, [1.0]]])
def test_t_of_other_non_reals(t):
    """Booleans, dates, None (which numpy would turn into nan) and complex numbers are refused."""
    with pytest.raises(TypeError, match="t must be an array of real numbers"):
        as_time(t)


def test_t_accepts_real_numbers():
    np.testing.assert_array_equal(as_time([0, 1.5, np.float32(2.0)]), [0.0, 1.5, 2.0])
    np.testing.assert_array_equal(as_time(np.array([1, 2], dtype=object)), [1.0, 2.0])
    np.testing.assert_array_equal(as_time(np.arange(3, dtype=np.int16)), [0.0, 1.0, 2.0])


def test_inverse_kinematics_needs_a_robot():
    with pytest.raises(TypeError, match="robot must be a prp3lib.Robot, got dict"):
        inverse_kinematics({"l0": 0.3}, TRAJ, T)


# ---------------------------------------------------------------------------
# trajectories
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("cls", [CosineTrajectory, QuinticTrajectory])
@pytest.mark.parametrize("duration", [0.0, -3.0])
def test_duration_not_positive(cls, duration):
    with pytest.raises(ValueError, match=re.escape(f"duration must be > 0 s, got {duration}")):
        cls(y_amp=0.01, duration=duration)


@pytest.mark.parametrize("cls", [CosineTrajectory, QuinticTrajectory])
@pytest.mark.parametrize("name", ["x_amp", "y_amp", "phi_amp", "duration"])
def test_amplitude_not_finite(cls, name):
    with pytest.raises(ValueError, match=re.escape(f"{name} must be finite, got nan")):
        cls(**{name: math.nan})
    with pytest.raises(TypeError, match=re.escape(f"{name} must be a real number, got the string '0.1'")):
        cls(**{name: "0.1"})


def test_pose_trajectory_bad_state():
    with pytest.raises(ValueError, match=re.escape("PoseTrajectory: qd must be finite, got [0.0, nan, 0.0]")):
        PoseTrajectory([0, 0, 0], [0.0, math.nan, 0.0])
    with pytest.raises(ValueError, match=re.escape("PoseTrajectory: q must have 3 components (xG, yG, phi), got 2")):
        PoseTrajectory([0.0, 0.0])


class _NoEvaluate:
    duration = 1.0


class _NotCallable:
    evaluate = 3.0


class _Shape:
    def evaluate(self, t):
        z = np.zeros((2, t.size))
        return z, z, z


class _Two:
    def evaluate(self, t):
        z = np.zeros((3, t.size))
        return z, z


class _NaN:
    def __init__(self, which, row, k):
        self.which, self.row, self.k = which, row, k

    def evaluate(self, t):
        out = [np.zeros((3, t.size)) for _ in range(3)]
        out[self.which][self.row, self.k] = math.nan
        return tuple(out)


@pytest.mark.parametrize("traj", [_NoEvaluate(), _NotCallable(), None])
def test_trajectory_without_evaluate(traj):
    with pytest.raises(TypeError, match=re.escape("has no evaluate(t) method")):
        inverse_kinematics(Robot(), traj, T)


def test_trajectory_wrong_shape():
    with pytest.raises(ValueError, match=re.escape("trajectory pose must have shape (3, 301), got (2, 301)")):
        inverse_kinematics(Robot(), _Shape(), T)


def test_trajectory_wrong_count():
    with pytest.raises(TypeError, match=re.escape("must return three arrays (q, qd, qdd)")):
        inverse_dynamics(Robot(), _Two(), T)


@pytest.mark.parametrize("which, row, k, text", [
    (0, 0, 10, "trajectory pose is not finite: xG = nan at t = 0.1 s"),
    (1, 1, 150, "trajectory velocity is not finite: yG = nan at t = 1.5 s"),
    (2, 2, 300, "trajectory acceleration is not finite: phi = nan at t = 3.0 s"),
])
def test_trajectory_returning_nan(which, row, k, text):
    with pytest.raises(ValueError, match=re.escape(text)):
        inverse_kinematics(Robot(), _NaN(which, row, k), T)
    with pytest.raises(ValueError, match=re.escape(text)):
        evaluate_motion(_NaN(which, row, k), T)


# ---------------------------------------------------------------------------
# singularities
# ---------------------------------------------------------------------------
def test_type_i_singularity_on_the_cosine_law():
    r"""phi = pi/6 (1 - cos(pi t / 3)) reaches pi/3 at t = 3 s.

    The first sample refused is the first with |sin(phi - pi/3)| < TOL_TYPE_I; near
    the end pi/3 - phi ~ (pi/6)(pi/3)^2 (3 - t)^2 / 2 = 0.287 (3 - t)^2, below 1e-3
    for 3 - t < 0.059: t = 2.95 s on a 0.01 s grid.
    """
    traj = CosineTrajectory(phi_amp=np.pi / 6)
    phi = np.pi / 6 * (1.0 - np.cos(np.pi * T / 3.0))
    k = int(np.argmax(np.abs(np.sin(phi - np.pi / 3)) < 1e-3))
    assert T[k] == pytest.approx(2.95)
    # the type II measure -sqrt3 tan((phi - pi/3)/2) enters its band one sample earlier:
    # that is the first failure, the one reported
    k2 = int(np.argmax(np.abs(S3 * np.tan((phi - np.pi / 3) / 2)) < 1e-3))
    assert k2 == k - 1
    with pytest.raises(SingularityError) as info:
        inverse_kinematics(Robot(), traj, T)
    assert info.value.kind == "type II" and info.value.index == k2
    assert "type I singularity" in str(info.value)          # the robot's det K vanishes with it
    inverse_kinematics(Robot(), traj, T[:k2])                # every earlier sample passes
    # without the sample in the type II band only, the type I one is first, both named
    with pytest.raises(SingularityError) as info:
        inverse_kinematics(Robot(), traj, np.delete(T, k2))
    err = info.value
    assert err.kind == "type I"
    assert isinstance(err, PRP3Error)
    assert err.index == k2 and err.time == pytest.approx(2.95) and 2.9 < err.time <= 3.0
    assert err.limit == TOL_TYPE_I and abs(err.value) < TOL_TYPE_I
    assert f"type I singularity at t = 2.95 s (sample {k2})" in str(err)
    assert "|sin(phi - pi/3)|" in str(err)
    assert [e.kind for e in err.also] == ["type II"] and "at the same sample also: type II" in str(err)


def test_type_i_singularity_exactly():
    with pytest.raises(SingularityError, match="type I singularity at t = 0.5 s"):
        inverse_kinematics(Robot(), PoseTrajectory([0.0, 0.0, math.pi / 3]), [0.5])


TYPE_II_PHI = math.pi / 3 - 1.1e-3


def test_type_ii_singularity():
    r"""A type II pose that is not type I.

    test_geometry.py shows sum lam32 = sqrt3 l0/2 + (3 l0/2) tan((phi - pi/3)/2) for
    every position of G: no translation reaches the type II locus
    sum lam32 = sqrt3 l0/2 (where the measure 1 - 2 sum lam32/(sqrt3 l0) vanishes);
    only phi -> pi/3 does, where the rails also become parallel to the edges. The
    normalised measure -sqrt3 tan(u/2), u = phi - pi/3, is below TOL_TYPE_II for
    |u| < 1.155e-3, and |sin u| below TOL_TYPE_I only for |u| < 1e-3: at
    u = -1.1e-3 the pose passes the type I test and fails the type II one. With
    G = O the joint values stay near l0/(2 sqrt3) (inside the strokes).
    """
    u = TYPE_II_PHI - math.pi / 3
    assert abs(math.sin(u)) > TOL_TYPE_I
    measure = -S3 * math.tan(u / 2)
    assert abs(measure) < TOL_TYPE_II
    with pytest.raises(SingularityError) as info:
        inverse_kinematics(Robot(), PoseTrajectory([0.0, 0.0, TYPE_II_PHI]), [0.0, 0.5])
    err = info.value
    assert err.kind == "type II"
    assert err.index == 0 and err.time == 0.0
    assert err.value == pytest.approx(measure, rel=1e-6)
    assert err.limit == TOL_TYPE_II
    assert "type II singularity at t = 0 s (sample 0)" in str(err)
    assert f"{measure:.3g}" in str(err)


def test_type_ii_singularity_raised_by_dynamics_and_on_a_path():
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(SingularityError, match="type II"):
        inverse_dynamics(Robot(), PoseTrajectory([0.0, 0.0, TYPE_II_PHI]), t)
    # a slow rotation whose samples step over the type I band but land in the type II one
    traj = CosineTrajectory(phi_amp=TYPE_II_PHI / 2, duration=2.0)     # reaches TYPE_II_PHI at t = 2
    with pytest.raises(SingularityError) as info:
        inverse_kinematics(Robot(), traj, np.linspace(0.0, 2.0, 5))
    assert info.value.kind == "type II" and info.value.time == 2.0 and info.value.index == 4


# ---------------------------------------------------------------------------
# strokes
# ---------------------------------------------------------------------------
def test_slider_leaves_its_base_edge():
    r"""x = 0.1 (1 - cos(pi t/3)) at phi = 0.

    test_geometry.py derives lam10 = (0, -x, x), lam32 = (x, 0, -x) for a horizontal
    translation. lam10_B = -x leaves the stroke [-l0/sqrt3, 2 l0/sqrt3] when
    x > l0/sqrt3 = 0.1732, i.e. cos(pi t/3) < -0.732, t > 2.2847 s: sample 229 at 2.29 s.
    (lam32_C = -x leaves at the same sample; the slider is reported first.)
    """
    l0 = 0.3
    x = 0.1 * (1.0 - np.cos(np.pi * T / 3.0))
    k = int(np.argmax(-x < -l0 / S3))
    assert k == 229
    with pytest.raises(WorkspaceError) as info:
        inverse_kinematics(Robot(), CosineTrajectory(x_amp=0.1), T)
    err = info.value
    assert err.leg == "B" and err.index == k and err.time == pytest.approx(2.29)
    assert err.value == pytest.approx(-x[k], rel=1e-12)
    assert err.limit == pytest.approx((-l0 / S3, 2 * l0 / S3))
    msg = str(err)
    assert msg.startswith("leg B: slider leaves its base edge at t = 2.29 s (sample 229)")
    assert f"lam10 = {-x[k]:.4g} m" in msg
    assert "stroke [-0.1732, 0.3464] m" in msg


def _solve_loops(l0, q):
    """Each leg's 2x2 loop (l0/sqrt3 + lam10) e + lam32 d = A3 - A0, solved here."""
    x, y, phi = q
    A0 = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    e = np.stack([np.cos(ALPHA), np.sin(ALPHA)], axis=1)
    p = A0 + l0 / S3 * e
    c, s = math.cos(phi), math.sin(phi)
    A3 = np.array([x, y]) + p @ np.array([[c, -s], [s, c]]).T
    ang = ALPHA - math.pi / 3 + phi
    d = np.stack([np.cos(ang), np.sin(ang)], axis=1)
    out = np.array([np.linalg.solve(np.column_stack([e[i], d[i]]), A3[i] - A0[i]) for i in range(3)])
    return out[:, 0] - l0 / S3, out[:, 1]


def _find_collar_out_pose(l0=0.3):
    """Search a grid for a pose with every slider inside its stroke and a collar outside."""
    lo, hi = -l0 / S3, 2 * l0 / S3
    margin = 0.005
    for phi in np.linspace(-0.6, 0.6, 13):
        for x in np.linspace(-0.15, 0.15, 13):
            for y in np.linspace(-0.15, 0.15, 13):
                l10, l32 = _solve_loops(l0, (x, y, phi))
                out32 = (l32 < lo - margin) | (l32 > hi + margin)
                if (l10 > lo + margin).all() and (l10 < hi - margin).all() and out32.sum() == 1:
                    return (x, y, phi), int(np.argmax(out32)), l32
    raise AssertionError("no pose found")


def test_collar_leaves_its_platform_edge():
    q, leg, l32 = _find_collar_out_pose()
    with pytest.raises(WorkspaceError) as info:
        inverse_kinematics(Robot(), PoseTrajectory(q), [0.0, 0.25])
    err = info.value
    assert err.leg == "ABC"[leg] and err.index == 0 and err.time == 0.0
    assert err.value == pytest.approx(l32[leg], rel=1e-10)
    msg = str(err)
    assert msg.startswith(f"leg {'ABC'[leg]}: collar leaves its platform edge at t = 0 s (sample 0)")
    assert f"lam32 = {l32[leg]:.4g} m" in msg and "stroke [-0.1732, 0.3464] m" in msg
    # the same pose at rest is refused by the dynamics, too
    with pytest.raises(WorkspaceError, match="collar leaves its platform edge"):
        inverse_dynamics(Robot(), PoseTrajectory(q), [0.0])


def test_check_strokes_directly():
    with pytest.raises(WorkspaceError, match=re.escape("leg C: collar leaves its platform edge at sample 1")):
        check_strokes(Robot(), np.zeros((2, 3)), np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -0.2]]))
    check_strokes(Robot(), np.full((2, 3), -0.3 / S3), np.full((2, 3), 0.6 / S3))   # ends allowed


# ---------------------------------------------------------------------------
# nothing returns NaN silently
# ---------------------------------------------------------------------------
SINGULAR_Q = np.array([[0.0], [0.0], [math.pi / 3]])
TYPE_II_Q = np.array([[0.0], [0.0], [TYPE_II_PHI]])
OUTSIDE_Q = np.array([[0.2], [0.0], [0.0]])

# functions of the pose alone: the inverse geometry and kinematics stay determined
# at a type II pose (only the platform's force system degenerates there)
POSE_FUNCTIONS = [
    lambda q: lam10(Robot(), q), lambda q: lam32(Robot(), q), lambda q: leg_geometry(Robot(), q).rx,
    lambda q: v10(Robot(), q, np.ones((3, 1))), lambda q: v32(Robot(), q, np.ones((3, 1))),
    lambda q: gamma10(Robot(), q, np.ones((3, 1)), np.ones((3, 1))),
    lambda q: gamma32(Robot(), q, np.ones((3, 1)), np.ones((3, 1))),
    lambda q: inverse_jacobian(Robot(), q),
]
# functions of a motion: inverse_kinematics checks type II for the dynamics that follows
MOTION_FUNCTIONS = [
    lambda q: inverse_kinematics(Robot(), PoseTrajectory(q[:, 0]), [0.0]),
    lambda q: inverse_dynamics(Robot(), PoseTrajectory(q[:, 0]), [0.0]),
    lambda q: inverse_dynamics(Robot(), PoseTrajectory(q[:, 0]), [0.0], method="matrix"),
    lambda q: f10(Robot(), PoseTrajectory(q[:, 0]), [0.0]),
    lambda q: p10(Robot(), PoseTrajectory(q[:, 0]), [0.0]),
    lambda q: f21y(Robot(), PoseTrajectory(q[:, 0]), [0.0]),
    lambda q: f21z(Robot(), PoseTrajectory(q[:, 0]), [0.0]),
]


@pytest.mark.parametrize("fn", POSE_FUNCTIONS + MOTION_FUNCTIONS)
def test_functions_raise_at_type_i_and_outside_poses(fn):
    with pytest.raises(SingularityError, match="type I singularity"):
        fn(SINGULAR_Q)
    with pytest.raises(WorkspaceError, match="leg B: slider leaves its base edge"):
        fn(OUTSIDE_Q)


@pytest.mark.parametrize("fn", MOTION_FUNCTIONS)
def test_motion_functions_raise_at_type_ii(fn):
    with pytest.raises(SingularityError, match="type II singularity"):
        fn(TYPE_II_Q)


@pytest.mark.parametrize("fn", POSE_FUNCTIONS)
def test_pose_functions_are_finite_at_type_ii(fn):
    assert np.isfinite(fn(TYPE_II_Q)).all()


@pytest.mark.parametrize("row, name", [(0, "xG"), (1, "yG"), (2, "phi")])
def test_geometry_refuses_a_non_finite_pose(row, name):
    """leg_geometry used to return NaN joint values for a NaN pose (no check caught them)."""
    q = np.zeros((3, 4))
    q[row, 2] = math.nan
    for fn in (lambda: lam10(Robot(), q), lambda: inverse_jacobian(Robot(), q),
               lambda: v10(Robot(), q, np.zeros((3, 4)))):
        with pytest.raises(ValueError, match=re.escape(f"pose is not finite: {name} = nan at sample 2")):
            fn()
    with pytest.raises(ValueError, match=re.escape(f"{name} = inf at t = 7 s (sample 2)")):
        q[row, 2] = math.inf
        leg_geometry(Robot(), q, np.array([1.0, 3.0, 7.0, 9.0]))


def test_check_false_skips_the_checks():
    """check=False returns the (out-of-stroke, singular) solution, for maps that probe the limits."""
    kin = inverse_kinematics(Robot(), CosineTrajectory(x_amp=0.1), T, check=False)
    x = 0.1 * (1.0 - np.cos(np.pi * T / 3.0))
    np.testing.assert_allclose(kin.lam10, np.column_stack([0 * x, -x, x]), atol=1e-15)
    np.testing.assert_allclose(kin.lam32, np.column_stack([x, 0 * x, -x]), atol=1e-15)
    kin = inverse_kinematics(Robot(), PoseTrajectory([0.0, 0.0, TYPE_II_PHI]), [0.0], check=False)
    assert abs(kin.type_ii[0]) < TOL_TYPE_II
    assert np.isfinite(kin.lam10).all()
    # check=True (the default) refuses both
    with pytest.raises(WorkspaceError):
        inverse_kinematics(Robot(), CosineTrajectory(x_amp=0.1), T)
    with pytest.raises(SingularityError):
        inverse_kinematics(Robot(), PoseTrajectory([0.0, 0.0, TYPE_II_PHI]), [0.0])


def test_kin_computed_at_other_times_is_refused():
    from prp3lib import CosineTrajectory, Robot, inverse_dynamics, inverse_kinematics
    traj = CosineTrajectory(y_amp=0.025)
    kin = inverse_kinematics(Robot(), traj, np.linspace(0.0, 3.0, 11))
    with pytest.raises(ValueError, match="other times than t"):
        inverse_dynamics(Robot(), traj, np.linspace(0.0, 3.0, 12), kin=kin)
    assert inverse_dynamics(Robot(), traj, np.linspace(0.0, 3.0, 11), kin=kin).f10.shape == (11, 3)


# ---------------------------------------------------------------------------
# the smaller items
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("t", [[0.0, True], [np.True_, 1.0], np.array([True, False]), (0.5, False)])
def test_t_with_booleans_is_refused(t):
    with pytest.raises(TypeError, match="t must be an array of real numbers"):
        as_time(t)


def test_zero_d_array_is_one_time_like_a_numpy_scalar():
    assert as_time(np.array(1.5)).tolist() == as_time(np.float64(1.5)).tolist() == [1.5]
    kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), np.array(1.5))
    assert kin.t.tolist() == [1.5]


@pytest.mark.parametrize("q", [["0", "0", "0"], np.array(["0", "0", "0"]), [0.0, "0", 0.0],
                               [0.0, True, 0.0], [0j, 0, 0]])
def test_pose_of_strings_booleans_or_complex_is_refused(q):
    with pytest.raises(TypeError, match="PoseTrajectory: q must be an array of real numbers"):
        PoseTrajectory(q)


class _Returns:
    def __init__(self, q):
        self.q = q

    def evaluate(self, t):
        z = np.zeros((3, len(t)))
        return self.q, z, z


def test_complex_trajectory_output_is_refused_not_truncated():
    q = np.zeros((3, 3), complex)
    q[1] = 0.01 + 0.5j
    with pytest.raises(TypeError, match="trajectory pose must be an array of real numbers, got dtype complex"):
        inverse_dynamics(Robot(), _Returns(q), [0.0, 1.0, 2.0])


def test_masked_values_are_refused_and_unmasked_arrays_accepted():
    with pytest.raises(ValueError, match="t has masked values"):
        as_time(np.ma.array([0.0, 1.0], mask=[False, True]))
    assert as_time(np.ma.array([0.0, 1.0], mask=[False, False])).tolist() == [0.0, 1.0]
    with pytest.raises(ValueError, match="PoseTrajectory: q has masked values"):
        PoseTrajectory(np.ma.array([0.0, 0.0, 0.1], mask=[0, 0, 1]))
    q = np.ma.array(np.zeros((3, 2)), mask=np.zeros((3, 2), bool))
    q.mask[1, 1] = True
    with pytest.raises(ValueError, match="trajectory pose has masked values"):
        inverse_kinematics(Robot(), _Returns(q), [0.0, 1.0])


KIN = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025, phi_amp=0.1), np.linspace(0, 3, 7))


@pytest.mark.parametrize("call, what", [
    (lambda: v10(Robot(), np.array(1.0), np.zeros((3, 1))), "v10: q must have shape (3, N)"),
    (lambda: v10(Robot(), np.zeros((4, 2)), np.zeros((4, 2))), "v10: q must have shape (3, N)"),
    (lambda: v32(Robot(), np.zeros((3, 2)), np.zeros((2, 2))), "v32: qd must have shape (3, N)"),
    (lambda: gamma10(Robot(), np.zeros((3, 1)), np.zeros((3, 1)), np.zeros(5)), "gamma10: qdd must have shape"),
    (lambda: lam10(Robot(), np.zeros(2)), "lam10: q must have shape (3, N)"),
    (lambda: inverse_jacobian(Robot(), [[0.0], [0.0]]), "inverse_jacobian: q must have shape (3, N)"),
])
def test_low_level_helpers_name_the_bad_shape(call, what):
    with pytest.raises(ValueError, match=re.escape(what)):
        call()


@pytest.mark.parametrize("leg", [5, "D", -1, 1.0, True, None])
def test_leg_out_of_range_is_a_clear_error(leg):
    from prp3lib.accelerations import joint_accelerations
    from prp3lib.geometry import r10
    from prp3lib.velocities import angular_velocities
    from prp3lib.wrenches import wrench_tree
    for call in (lambda: r10(Robot(), 0.0, leg), lambda: angular_velocities(Robot(), KIN, leg),
                 lambda: joint_accelerations(Robot(), KIN, leg), lambda: wrench_tree(Robot(), KIN, leg)):
        with pytest.raises(ValueError, match=r"leg must be one of 'A', 'B', 'C' \(or 0, 1, 2\)"):
            call()


@pytest.mark.parametrize("bad", [None, object(), {}, "kin", np.zeros(3)])
def test_helpers_taking_a_kinematics_refuse_other_objects(bad):
    from prp3lib.crosschecks import energy, heights, kinetic_energy
    from prp3lib.virtual_work import virtual_work_terms
    from prp3lib.wrenches import planar_wrenches
    for fn in (heights, kinetic_energy, energy, planar_wrenches, virtual_work_terms):
        with pytest.raises(TypeError, match=f"{fn.__name__}: kin must be a Kinematics"):
            fn(Robot(), bad)


def test_crosschecks_refuse_the_wrong_result_object():
    from prp3lib.crosschecks import peak_values, power_balance_residual, work_done
    for fn in (work_done, peak_values):
        for bad in (None, KIN, {}):
            with pytest.raises(TypeError, match=f"{fn.__name__}: dyn must be a Dynamics"):
                fn(bad)
    with pytest.raises(TypeError, match="power_balance_residual: dyn must be a Dynamics"):
        power_balance_residual(Robot(), KIN)
    with pytest.raises(TypeError, match="robot must be a prp3lib.Robot"):
        power_balance_residual(None, inverse_dynamics(Robot(), CosineTrajectory(), [0.0, 1.0]))


def test_residual_with_another_robot_is_refused():
    from prp3lib.crosschecks import energy_rate, newton_euler_residual, power_balance_residual
    traj, t = CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 7)
    dyn = inverse_dynamics(Robot(), traj, t)
    other = Robot(m3=4.0)
    for call in (lambda: power_balance_residual(other, dyn),
                 lambda: newton_euler_residual(other, traj, t, dyn=dyn),
                 lambda: energy_rate(other, dyn.kin)):
        with pytest.raises(ValueError, match="computed for another robot"):
            call()
    with pytest.raises(ValueError, match="other times"):
        newton_euler_residual(Robot(), traj, t[:-1], dyn=dyn)


@pytest.mark.parametrize("arg, what", [([], "max_abs: residual is empty"),
                                       (np.zeros((0, 3)), "max_abs: residual is empty"),
                                       ({"f10": np.array([])}, "max_abs: residual 'f10' is empty")])
def test_max_abs_of_nothing(arg, what):
    from prp3lib.crosschecks import max_abs
    with pytest.raises(ValueError, match=re.escape(what)):
        max_abs(arg)
