"""The checkers of chapters 9 and 10: right answers pass, known mistakes get their hint.

The references are recomputed here by independent means where one exists
(hand values, another formula), so that a checker cannot silently drift.
"""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, Robot, inverse_dynamics, inverse_kinematics
from prp3lib.exercises import check, reference
from prp3lib.crosschecks import energy, fd_step_study

from _shared import assert_reference_is_correct_and_finite, assert_registered

LABELS = ["simulations-1", "simulations-2", "simulations-3",
          "validation-1", "validation-2", "validation-3"]


def test_all_registered():
    assert_registered(LABELS)


@pytest.mark.parametrize("label", LABELS)
def test_reference_is_correct_and_finite(label):
    assert_reference_is_correct_and_finite(label)


def test_simulations_1_by_hand():
    """Delta V = g [(m1 + m2)(0.05 + 0 + 0.025) + m3 0.05], and the integral of the powers."""
    r = Robot()
    hand = r.g * ((r.m1 + r.m2) * (0.05 + 0.0 + 0.025) + r.m3 * 0.05)
    assert reference("simulations-1") == pytest.approx(hand, rel=1e-12)
    t = np.linspace(0.0, 3.0, 301)
    dyn = inverse_dynamics(r, CosineTrajectory(y_amp=0.025), t)
    assert check("simulations-1", np.trapezoid(dyn.p10.sum(axis=1), t)).ok
    fb = check("simulations-1", r.mass * r.g * 0.05)
    assert not fb.ok and "seven bodies" in fb.message
    assert "platform's share" in check("simulations-1", r.m3 * r.g * 0.05).message


def test_simulations_2_mistakes():
    ref = reference("simulations-2")
    p3 = np.abs(inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 301)).p10[:, 0]).max()
    assert ref > 6.0 * p3 * (1 + 5e-3)          # inertia adds more than the tolerance
    assert "1/dt^2" in check("simulations-2", 6.0 * p3).message
    assert "3 s motion" in check("simulations-2", p3).message


def test_simulations_3_legs_alike_without_gravity():
    ref = reference("simulations-3")
    assert ref.shape == (3,)
    np.testing.assert_allclose(ref, ref[0], rtol=1e-12)
    with_g = np.abs(inverse_dynamics(Robot(), CosineTrajectory(phi_amp=math.pi / 12),
                                     np.linspace(0, 3, 301)).f10).max(axis=0)
    assert "Robot(g=0.0)" in check("simulations-3", with_g).message
    assert not check("simulations-3", ref[:2]).ok      # wrong shape


def test_validation_1_central_vs_forward():
    r, traj = Robot(), CosineTrajectory(x_amp=0.02, y_amp=0.025, phi_amp=math.pi / 12)
    e = energy(r, inverse_kinematics(r, traj, [1.0 - 1e-3, 1.0, 1.0 + 1e-3]))
    assert check("validation-1", (e[2] - e[0]) / 2e-3).ok
    fb = check("validation-1", (e[2] - e[1]) / 1e-3)
    assert not fb.ok and "forward difference" in fb.message


def test_validation_2_second_order():
    assert reference("validation-2") == pytest.approx(4.0, rel=1e-3)
    assert "first-order" in check("validation-2", 2.0).message
    err = fd_step_study(Robot(), CosineTrajectory(phi_amp=math.pi / 12), np.linspace(0.1, 2.9, 29),
                        [1e-2, 5e-3])
    assert check("validation-2", err[0, 1] / err[1, 1]).ok     # leg B gives the same ratio


def test_validation_3_hand_value():
    """max |3 J2 phi' phi''| for phi = phi* (1 - cos w t): 3 J2 phi*^2 w^3 / 2."""
    r = Robot()
    w = math.pi / 3.0
    hand = 3.0 * r.J2 * (math.pi / 12) ** 2 * w ** 3 / 2.0
    assert reference("validation-3") == pytest.approx(hand, rel=1e-4)
    assert "three collars" in check("validation-3", hand / 3.0).message
