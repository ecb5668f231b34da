"""Platform motions (prp3lib.trajectory): eq. (4) and the quintic rest-to-rest law.

Expected values: finite differences of the positions (central, step 1e-5),
the end values written from the formulas (2 q* at t = duration), and the
rest-to-rest conditions.
"""

import math

import numpy as np
import pytest

from prp3lib.trajectory import (CosineTrajectory, PoseTrajectory, QuinticTrajectory, as_time,
                                evaluate_motion)

H = 1e-5
AMPS = dict(x_amp=0.013, y_amp=-0.025, phi_amp=math.pi / 12)


def _fd(f, t):
    return (f(t + H) - f(t - H)) / (2.0 * H)


def _check_derivatives(traj, t, rtol=1e-7):
    q, qd, qdd = traj.evaluate(t)
    fq = _fd(lambda s: traj.evaluate(s)[0], t)
    fqd = _fd(lambda s: traj.evaluate(s)[1], t)
    for a, b in ((qd, fq), (qdd, fqd)):
        for row in range(3):
            scale = np.abs(b[row]).max()
            np.testing.assert_allclose(a[row], b[row], rtol=rtol, atol=rtol * scale)


@pytest.mark.parametrize("duration", [3.0, 0.7, 10.0])
def test_cosine_derivatives_are_finite_differences(duration):
    traj = CosineTrajectory(**AMPS, duration=duration)
    _check_derivatives(traj, np.linspace(0.0, duration, 41))


@pytest.mark.parametrize("duration", [3.0, 1.3])
def test_quintic_derivatives_are_finite_differences(duration):
    traj = QuinticTrajectory(**AMPS, duration=duration)
    # inside (0, T): the law is clipped outside, where its third derivative jumps
    _check_derivatives(traj, np.linspace(0.01, duration - 0.01, 41))


def test_cosine_is_eq4():
    """q / q* = 1 - cos(pi t / 3) for the paper's duration of 3 s."""
    traj = CosineTrajectory(**AMPS)
    t = np.linspace(0.0, 3.0, 13)
    q, qd, qdd = traj.evaluate(t)
    amp = np.array([[AMPS["x_amp"]], [AMPS["y_amp"]], [AMPS["phi_amp"]]])
    np.testing.assert_allclose(q, amp * (1.0 - np.cos(math.pi * t / 3.0)), atol=1e-16)
    assert q.shape == qd.shape == qdd.shape == (3, t.size)


@pytest.mark.parametrize("cls", [CosineTrajectory, QuinticTrajectory])
def test_end_values(cls):
    traj = cls(**AMPS, duration=2.5)
    q, qd, qdd = traj.evaluate([0.0, 2.5])
    amp = np.array([AMPS["x_amp"], AMPS["y_amp"], AMPS["phi_amp"]])
    np.testing.assert_allclose(q[:, 0], 0.0, atol=1e-16)
    np.testing.assert_allclose(q[:, 1], 2.0 * amp, rtol=1e-15)
    # both start and end at rest
    np.testing.assert_allclose(qd[:, [0, 1]], 0.0, atol=1e-15)


def test_cosine_midpoint_and_accelerations():
    """At t = T/2 the cosine law is at q*, fastest (q* pi/T) and without acceleration."""
    T = 3.0
    traj = CosineTrajectory(**AMPS, duration=T)
    q, qd, qdd = traj.evaluate([T / 2])
    amp = np.array([AMPS["x_amp"], AMPS["y_amp"], AMPS["phi_amp"]])
    np.testing.assert_allclose(q[:, 0], amp, rtol=1e-15)
    np.testing.assert_allclose(qd[:, 0], amp * math.pi / T, rtol=1e-15)
    np.testing.assert_allclose(qdd[:, 0], 0.0, atol=1e-16)
    # the cosine law starts with a jump of acceleration, q* (pi / T)^2
    np.testing.assert_allclose(traj.evaluate([0.0])[2][:, 0], amp * (math.pi / T) ** 2, rtol=1e-15)


def test_quintic_rest_to_rest():
    T = 2.0
    traj = QuinticTrajectory(**AMPS, duration=T)
    q, qd, qdd = traj.evaluate([0.0, T / 2, T])
    amp = np.array([AMPS["x_amp"], AMPS["y_amp"], AMPS["phi_amp"]])
    for k in (0, 2):
        np.testing.assert_allclose(qd[:, k], 0.0, atol=1e-16)
        np.testing.assert_allclose(qdd[:, k], 0.0, atol=1e-16)
    np.testing.assert_allclose(q[:, 2], 2.0 * amp, rtol=1e-15)
    np.testing.assert_allclose(q[:, 1], amp, rtol=1e-15)          # symmetric law
    # peak speed of 10 t^3 - 15 t^4 + 6 t^5 is 15/8 at mid-time
    np.testing.assert_allclose(qd[:, 1], 2.0 * amp * 15.0 / 8.0 / T, rtol=1e-15)
    # held at rest after the end and before the start
    q2, qd2, qdd2 = traj.evaluate([-1.0, T + 1.0])
    np.testing.assert_allclose(q2[:, 0], 0.0, atol=0)
    np.testing.assert_allclose(q2[:, 1], 2.0 * amp, rtol=1e-15)
    np.testing.assert_allclose(np.abs(qd2) + np.abs(qdd2), 0.0, atol=1e-16)


def test_pose_trajectory():
    traj = PoseTrajectory([0.01, 0.02, 0.1], [1.0, 2.0, 3.0], [4.0, 5.0, 6.0])
    q, qd, qdd = traj.evaluate([0.0, 1.0, 7.0])
    np.testing.assert_array_equal(q, np.repeat([[0.01], [0.02], [0.1]], 3, axis=1))
    np.testing.assert_array_equal(qd, np.repeat([[1.0], [2.0], [3.0]], 3, axis=1))
    np.testing.assert_array_equal(qdd, np.repeat([[4.0], [5.0], [6.0]], 3, axis=1))
    q, qd, qdd = PoseTrajectory([0.0, 0.0, 0.2]).evaluate([0.5])
    np.testing.assert_array_equal(qd, 0.0)
    np.testing.assert_array_equal(qdd, 0.0)


def test_evaluate_motion_and_as_time():
    t, q, qd, qdd = evaluate_motion(CosineTrajectory(**AMPS), [0.0, 1.0])
    assert t.dtype == np.float64 and q.shape == (3, 2)
    np.testing.assert_array_equal(as_time(1.5), [1.5])
    np.testing.assert_array_equal(as_time(np.arange(3)), [0.0, 1.0, 2.0])
    assert as_time([]).shape == (0,)


def test_repr():
    assert repr(CosineTrajectory(y_amp=0.025)) == \
        "CosineTrajectory(x_amp=0.0, y_amp=0.025, phi_amp=0.0, duration=3.0)"
    assert "QuinticTrajectory(" in repr(QuinticTrajectory())
