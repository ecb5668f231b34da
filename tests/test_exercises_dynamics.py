"""Checkers of the exercises of chapters 5-8 (accelerations, virtual velocities, wrenches, virtual work).

For every numeric exercise a right answer is derived here *without* the code
that the checker uses as reference: by hand (central configuration, closed
forms), from a loop closure solved here with numpy and differentiated by finite
differences, or by the independent Newton-Euler solver. The contract of
tests/_exercise_checks.py (3 s.f. accepted, 3 % off refused, each mistake
named, two seeds for parameterised exercises) is checked for each.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from prp3lib.exercises import check  # noqa: E402
from prp3lib.newton_euler import newton_euler  # noqa: E402
from prp3lib.robot import Robot  # noqa: E402
from prp3lib.trajectory import CosineTrajectory  # noqa: E402

from _exercise_checks import assert_chapter_mix, assert_contract, assert_written  # noqa: E402
from _shared import chapter_cells, run_worked_solutions  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
S3 = math.sqrt(3.0)
R = Robot()
M1, M2, M3, G, L0 = R.m1, R.m2, R.m3, R.g, R.l0
ALPHA = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0])
T = np.linspace(0.0, 3.0, 301)


# ---------------------------------------------------------------------------
# A hand-written loop closure (no prp3lib), used for finite differences
# ---------------------------------------------------------------------------
def _legs(q, l0=L0):
    """lam10, lam32 (3,), e (3,2), d (3,2), r = A1 - G (3,2) at the pose q, solved here."""
    x, y, phi = q
    A0 = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    e = np.stack([np.cos(ALPHA), np.sin(ALPHA)], axis=1)
    d = np.stack([np.cos(ALPHA + phi - math.pi / 3), np.sin(ALPHA + phi - math.pi / 3)], axis=1)
    ang = ALPHA - 2 * math.pi / 3 + phi                       # G -> A3, turned with the platform
    A3 = np.array([x, y]) + (l0 / S3) * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    lam10, lam32, r = np.empty(3), np.empty(3), np.empty((3, 2))
    for i in range(3):
        s, lam32[i] = np.linalg.solve(np.column_stack([e[i], d[i]]), A3[i] - A0[i])
        lam10[i] = s - l0 / S3
        r[i] = A0[i] + s * e[i] - np.array([x, y])
    return lam10, lam32, e, d, r


def _coriolis_peak_time(phi_amp_deg, duration=3.0, h=1e-6):
    """argmax over the 301 samples of |gamma10^A share of -2 v32 phi' k x d|, v32 by finite differences."""
    amp, w = math.radians(phi_amp_deg), math.pi / duration
    share = []
    times = np.linspace(0.0, duration, 301)
    for t in times:
        pose = lambda s: (0.0, 0.0, amp * (1 - math.cos(w * s)))      # noqa: E731
        v32 = (_legs(pose(t + h))[1] - _legs(pose(t - h))[1]) / (2 * h)
        phid = amp * w * math.sin(w * t)
        _, _, e, d, _ = _legs(pose(t))
        b = -2 * v32[0] * phid * np.array([-d[0, 1], d[0, 0]])
        share.append(np.linalg.solve(np.column_stack([e[0], d[0]]), b)[0])
    return float(times[int(np.argmax(np.abs(share)))])


def _virtual_G_velocity(q, leg, key):
    """v_G of a set ('a' or 'y') for a unit input at ``leg``, from K built here."""
    _, _, e, d, r = _legs(q)
    n = np.stack([-d[:, 1], d[:, 0]], axis=1)
    K = np.column_stack([n, np.einsum("ij,ij->i", r, d)])
    u = e[leg] if key == "a" else np.array([-e[leg, 1], e[leg, 0]])
    rhs = np.zeros(3)
    rhs[leg] = n[leg] @ u
    return np.linalg.solve(K, rhs)[:2]


def _statics_central(m3):
    return np.array([S3 / 2 * G * (M1 + M2 + 2 * m3 / 3), -S3 / 6 * m3 * G,
                     -S3 / 2 * G * (M1 + M2 + m3 / 3)])


def _statics_fd(q0, h=1e-6):
    """f = Jinv^-T grad_q V, V = m3 g yG + (m1 + m2) g sum y_A1, by finite differences of the loop closure."""
    def V(q):
        return M3 * G * q[1] + (M1 + M2) * G * np.sum(_legs(q)[4][:, 1] + q[1])
    Jinv, gradV = np.empty((3, 3)), np.empty(3)
    for k in range(3):
        dq = np.zeros(3)
        dq[k] = h
        Jinv[:, k] = (_legs(q0 + dq)[0] - _legs(q0 - dq)[0]) / (2 * h)
        gradV[k] = (V(q0 + dq) - V(q0 - dq)) / (2 * h)
    return np.linalg.solve(Jinv.T, gradV)


def _F1_lift_peak(duration, y_amp=0.025, m3=M3):
    """F1 . e_A of leg A at t = 0 of the lift, where the upward acceleration is largest."""
    ydd = y_amp * (math.pi / duration) ** 2
    return ((M1 + M2) * (2 / S3 * ydd + G * S3 / 2) + m3 * (ydd + G) * S3 / 2)


def _inertial_part_newton_euler(y_amp=0.025):
    """max |f10^A - static| along the vertical motion: Newton-Euler minus the statics of the potential energy."""
    traj = CosineTrajectory(y_amp=y_amp)
    f10 = newton_euler(R, traj, T).f10
    static = np.array([_statics_fd(q)[0] for q in traj.evaluate(T)[0].T])
    return float(np.abs(f10[:, 0] - static).max())


HAND = {
    "accelerations-1": lambda y_amp: 2.0 / S3 * y_amp * (math.pi / 3) ** 2,
    "accelerations-2": _coriolis_peak_time,
    "accelerations-3": lambda phi_amp_deg: L0 / 3.0 * math.radians(phi_amp_deg) * (math.pi / 3) ** 2,
    "virtual-velocities-1": lambda l0: 1.0 / l0,
    "virtual-velocities-2": lambda phi_deg: _virtual_G_velocity((0.0, 0.0, math.radians(phi_deg)), 1, "y"),
    "virtual-velocities-3": lambda phi: math.cos(phi - math.pi / 3) / (-math.sin(phi - math.pi / 3)),
    # set A, input at leg A, at the centre, by hand: vG = (0, 1/sqrt3), omega = 1/l0, slips (0, 1, 0)
    "virtual-velocities-5": lambda l0: np.array([0.0, 1.0 / S3, 1.0 / l0, 0.0, 1.0, 0.0]),
    "wrenches-1": lambda m3: (M1 + M2 + m3) * G * math.sin(math.pi / 3),
    "wrenches-2": lambda phi_amp_deg: -M3 * (S3 * L0) ** 2 / 12 * math.radians(phi_amp_deg) * (math.pi / 3) ** 2,
    "wrenches-3": lambda m3: -m3 * G * L0 / (2 * S3),
    "wrenches-4": _F1_lift_peak,
    "virtual-work-1": _statics_central,
    "virtual-work-2": _inertial_part_newton_euler,
    "virtual-work-3": lambda phi_deg: _statics_fd(np.array([0.01, 0.02, math.radians(phi_deg)])),
    # two blocks joined by a rod, at rest: Q = m_V g cot(psi), by hand
    "virtual-work-5": lambda m_v, psi_deg: m_v * G / math.tan(math.radians(psi_deg)),
}
WRITTEN = ["accelerations-4", "virtual-velocities-4", "wrenches-5", "virtual-work-4"]
TOLERANCE = {"virtual-work-3": 1e-5, "virtual-work-2": 1e-4}


@pytest.mark.parametrize("label", sorted(HAND))
def test_checker_contract(label):
    assert_contract(label, HAND[label], rtol=TOLERANCE.get(label, 1e-6), atol=1e-9)


@pytest.mark.parametrize("label", WRITTEN)
def test_written_exercises(label):
    assert_written(label)


def test_every_chapter_has_each_kind():
    assert_chapter_mix("accelerations", pencil=["accelerations-1", "accelerations-3"],
                       study=["accelerations-2"], written=["accelerations-4"])
    assert_chapter_mix("virtual-velocities", pencil=["virtual-velocities-1", "virtual-velocities-3",
                                                     "virtual-velocities-5"],
                       study=["virtual-velocities-2"], written=["virtual-velocities-4"])
    assert_chapter_mix("wrenches", pencil=["wrenches-1", "wrenches-2", "wrenches-3"],
                       study=["wrenches-4"], written=["wrenches-5"])
    assert_chapter_mix("virtual-work", pencil=["virtual-work-1", "virtual-work-5"], study=["virtual-work-2"],
                       written=["virtual-work-4"])


def test_the_coriolis_peak_is_one_sample_not_a_neighbour():
    """accelerations-2 is quantised by the sample spacing: the neighbouring samples are refused."""
    t_peak = _coriolis_peak_time(15)
    assert check("accelerations-2", t_peak).ok
    assert not check("accelerations-2", t_peak + 0.01).ok and not check("accelerations-2", t_peak - 0.01).ok


def test_the_lift_peak_is_at_the_start_and_above_the_static_value():
    assert _F1_lift_peak(2.0) - (M1 + M2 + M3) * G * S3 / 2 > 0.2      # more than the 3 s.f. tolerance
    assert "at rest" in check("wrenches-4", (M1 + M2 + M3) * G * S3 / 2).message


def test_sign_and_degree_slips_are_named():
    ref = HAND["accelerations-3"](15.0)
    assert "sign" in check("accelerations-3", -ref).message.lower()
    assert "radians" in check("accelerations-3", ref * 180 / math.pi).message
    assert "sign" in check("virtual-work-3", -HAND["virtual-work-3"](6.0)).message.lower()


@pytest.mark.parametrize("name", ["05-accelerations", "06-virtual-velocities", "07-wrenches",
                                  "08-virtual-work"])
def test_worked_solutions_pass(name, monkeypatch):
    monkeypatch.chdir(ROOT / "book")
    results = run_worked_solutions(chapter_cells(name), f"{name}.md")
    assert results and all(fb.ok is not False for fb in results.values()), results
    assert sum(fb.ok is True for fb in results.values()) >= 3


def test_virtual_velocities_2_avoids_the_pose_where_sets_y_and_a_coincide():
    """At phi = 15 deg the factor cos(phi - pi/3) / -sin(phi - pi/3) is 1: set y's twist is set a's."""
    from prp3lib.exercises import get
    q = (0.0, 0.0, math.pi / 12)
    np.testing.assert_allclose(_virtual_G_velocity(q, 1, "y"), _virtual_G_velocity(q, 1, "a"), atol=1e-12)
    assert 15 not in get("virtual-velocities-2").params["phi_deg"].grid()
