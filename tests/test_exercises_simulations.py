"""Checkers of the exercises of chapters 9 (simulations) and 10 (validation).

Right answers come by hand (potential and kinetic energy, closed forms) or from
the Newton-Euler solver, which shares no code with the virtual work the
checkers use; the contract of tests/_exercise_checks.py is checked for each.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from prp3lib.newton_euler import newton_euler  # noqa: E402
from prp3lib.robot import Robot  # noqa: E402
from prp3lib.trajectory import CosineTrajectory  # noqa: E402
from prp3lib.virtual_work import inverse_dynamics  # noqa: E402

from _exercise_checks import assert_chapter_mix, assert_contract, assert_written  # noqa: E402
from _shared import chapter_cells, run_worked_solutions  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
S3 = math.sqrt(3.0)
R = Robot()
M12, M3, G = R.m1 + R.m2, R.m3, R.g
T = np.linspace(0.0, 3.0, 301)
W = math.pi / 3
GENERAL = CosineTrajectory(x_amp=0.02, y_amp=0.025, phi_amp=math.pi / 12, duration=3.0)


def _peak_power_A_newton_euler(duration=0.5):
    """max |f10^A v10^A| of the fast lift: f10 from Newton-Euler, v10 = (2 / sqrt3) ydot by hand."""
    t = np.linspace(0.0, duration, 301)
    f10 = newton_euler(R, CosineTrajectory(y_amp=0.025, duration=duration), t).f10[:, 0]
    ydot = 0.025 * math.pi / duration * np.sin(math.pi * t / duration)
    return float(np.abs(f10 * 2 / S3 * ydot).max())


def _forward_error(t=1.0, h=1e-3, d=1e-3):
    """(E(t+h) - E(t)) / h - E'(t) = (h/2) P' + (h^2/6) P'' + O(h^3), P = dE/dt the actuators' power."""
    P = inverse_dynamics(R, GENERAL, [t - d, t, t + d]).p10.sum(axis=1)
    return h / 2 * (P[2] - P[0]) / (2 * d) + h * h / 6 * (P[2] - 2 * P[1] + P[0]) / d ** 2


def _ydot(y_amp, t):
    return y_amp * W * math.sin(W * t)


HAND = {
    # sliders A and C (and collars) rise by 2 y* and y*, B not; the platform by 2 y*
    "simulations-1": lambda y_amp: G * (M12 * 3 * y_amp + M3 * 2 * y_amp),
    "simulations-2": _peak_power_A_newton_euler,
    "simulations-3": lambda phi_amp_deg: np.abs(newton_euler(
        R.replace(g=0.0), CosineTrajectory(phi_amp=math.radians(phi_amp_deg)), T).f10).max(axis=0),
    "validation-1": _forward_error,
    # second-order central difference: dividing h by r divides the error by r^2
    "validation-2": lambda r: r ** 2,
    # max |3 J2 phi' phi''| for phi = phi* (1 - cos w t): 3 J2 phi*^2 w^3 / 2
    "validation-3": lambda phi_amp_deg: 3.0 * R.J2 * math.radians(phi_amp_deg) ** 2 * W ** 3 / 2.0,
    # (1/2) m3 ydot^2 + (1/2)(m1 + m2) sum (v10_i)^2, sum of the squares 2 ydot^2
    "validation-4": lambda y_amp, t: (0.5 * M3 + M12) * _ydot(y_amp, t) ** 2,
}
WRITTEN = ["simulations-4", "validation-5"]
TOLERANCE = {"validation-1": 1e-3, "validation-2": 1e-4, "validation-3": 1e-4}


@pytest.mark.parametrize("label", sorted(HAND))
def test_checker_contract(label):
    assert_contract(label, HAND[label], rtol=TOLERANCE.get(label, 1e-6), atol=1e-12)


@pytest.mark.parametrize("label", WRITTEN)
def test_written_exercises(label):
    assert_written(label)


def test_every_chapter_has_each_kind():
    assert_chapter_mix("simulations", pencil=["simulations-1"], study=["simulations-2", "simulations-3"],
                       written=["simulations-4"])
    assert_chapter_mix("validation", pencil=["validation-4"],
                       study=["validation-1", "validation-2", "validation-3"], written=["validation-5"])


def test_the_fast_lift_is_more_than_six_times_the_slow_one():
    slow = np.abs(newton_euler(R, CosineTrajectory(y_amp=0.025), T).f10[:, 0]
                  * 2 / S3 * 0.025 * W * np.sin(W * T)).max()
    assert _peak_power_A_newton_euler() > 6.0 * slow * 1.01


def test_legs_alike_without_gravity():
    peaks = HAND["simulations-3"](15.0)
    np.testing.assert_allclose(peaks, peaks[0], rtol=1e-9)


@pytest.mark.parametrize("name", ["09-simulations", "10-validation"])
def test_worked_solutions_pass(name, monkeypatch):
    monkeypatch.chdir(ROOT / "book")
    results = run_worked_solutions(chapter_cells(name), f"{name}.md",
                                   skip=lambda cell: "HTML(" in cell.source or "animation" in cell.source)
    assert results and all(fb.ok is not False for fb in results.values()), results
    assert sum(fb.ok is True for fb in results.values()) >= 3
