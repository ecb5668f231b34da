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


# ---------------------------------------------------------------- a real robot's forces
def _power_by_hand(vy, Fc, cv):
    # at the centre a rise at vy drives slider A up its 60-degree rail at 2 vy / sqrt(3) and
    # sliders B, C down at vy / sqrt(3) (eq. 14 by hand); at these speeds tanh(v / 1 mm/s) = 1,
    # so sum |v| = 4 vy / sqrt(3) and sum v^2 = 2 vy^2
    return Fc * 4.0 * vy / 3 ** 0.5 + cv * 2.0 * vy * vy


def test_control_7_contract():
    from _exercise_checks import assert_contract
    assert_contract("control-7", _power_by_hand, rtol=1e-12)


def _payload_error_by_another_route(mp):
    # the same closed loop integrated by another route: the block form of the model
    # (rhs="vectorised"), DOP853, the error of G by hand from the plan
    import numpy as np
    from prp3lib import CosineTrajectory
    from prp3lib.control import ComputedForce
    traj = CosineTrajectory(y_amp=0.025)
    t = np.linspace(0.0, 3.0, 61)
    sim = simulate(Robot(payload_mass=mp), ComputedForce(Robot(), traj, 20.0), t, [0, 0, 0],
                   [0, 0, 0], method="DOP853", rtol=1e-10, atol=1e-12, rhs="vectorised")
    y_plan = 0.025 * (1.0 - np.cos(np.pi * t / 3.0))
    return np.hypot(sim.q[:, 0], sim.q[:, 1] - y_plan).max()


@pytest.mark.slow
def test_control_8_contract():
    from _exercise_checks import assert_contract
    assert_contract("control-8", _payload_error_by_another_route, rtol=1e-5)


def test_control_8_is_near_the_sag_at_rest():
    # the linear estimate at rest, m_p g over the model's pose mass along y (6.5 kg at the
    # centre, by hand: m3 + 2 (m1 + m2)) times wn^2, within 2 % of the simulated error
    r = Robot()
    hand = 0.6 * r.g / ((r.m3 + 2 * (r.m1 + r.m2)) * 20.0 ** 2)
    assert reference("control-8") == pytest.approx(hand, rel=0.02)
