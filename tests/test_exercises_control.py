"""The checkers of chapter 12: references recomputed by hand, known mistakes get their hint."""

import pytest

from _shared import assert_reference_is_correct_and_finite, assert_registered
from prp3lib import Robot
from prp3lib.dynamics import simulate
from prp3lib.exercises import check, reference

LABELS = ["control-1", "control-2", "control-3"]


def test_all_registered():
    assert_registered(LABELS + ["control-4"])
    assert check("control-4", ...).ok is None          # a written answer, graded by hand


@pytest.mark.parametrize("label", LABELS)
def test_reference_is_correct_and_finite(label):
    assert_reference_is_correct_and_finite(label)


def test_control_1_growth_rate_measured():
    # the growth of a small error with the static forces held, measured in a simulation
    import numpy as np
    from prp3lib.dynamics import bias_forces
    r = Robot()
    q0 = np.array([0.0, 0.05, 0.0])
    f0 = bias_forces(r, q0, [0, 0, 0])
    t = np.linspace(0.0, 2.0, 101)
    sim = simulate(r, lambda tk, q, qd: f0, t, q0 + [1e-8, 0, 0], [0, 0, 0], method="DOP853",
                   rtol=1e-11, atol=1e-16)
    err = np.linalg.norm(sim.q - q0, axis=1)
    rate = np.polyfit(t[t >= 1.0], np.log(err[t >= 1.0]), 1)[0]
    assert reference("control-1") == pytest.approx(rate, rel=0.01)
    assert "central configuration" in check("control-1", 6.179).message


@pytest.mark.parametrize("seed", [None, 3, 11])
def test_control_2_by_hand(seed):
    from prp3lib.exercises import get_seed, set_seed, values
    before = get_seed()
    set_seed(seed)
    try:
        wn = values("control-2")["wn"]
        assert 10.0 <= wn <= 40.0
        r = Robot()
        hand = 0.2 * r.m3 * r.g / ((0.8 * r.m3 + 2 * (r.m1 + r.m2)) * wn ** 2)
        assert reference("control-2", seed) == pytest.approx(hand, rel=1e-9)
        assert check("control-2", float(f"{hand:.3g}")).ok                 # three figures
        assert not check("control-2", 1.03 * hand).ok                      # 3 % off
        assert "platform's mass only" in check("control-2", 0.2 * r.g / (0.8 * wn ** 2)).message
    finally:
        set_seed(before)


def test_control_3_by_hand():
    # slider A at rest: f10^A = 31.859 N (chapter 8's statics), so kp = 31.859 N / 1.5 mm
    assert reference("control-3") == pytest.approx(31859.0 / 1.5, rel=1e-4)
    assert not check("control-3", Robot().mass * Robot().g / 3 / 1.5e-3).ok
