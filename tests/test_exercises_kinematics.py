r"""Exercises of chapters 1-4 (robot, frames, geometry, velocities) and their checkers.

For every numeric exercise a right answer is derived here by hand (or by a
route that does not use the function the checker's reference uses): rounded to
three significant figures it is accepted, 3 % off it is refused, and each
registered mistake gets its own hint, at the book's numbers and at two seeds
(tests/_exercise_checks.py). The worked solutions of the chapters are executed
and must pass their checkers.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from prp3lib.exercises import check  # noqa: E402

from _exercise_checks import assert_chapter_mix, assert_contract, assert_written  # noqa: E402
from _shared import chapter_cells, hand_base, hand_eq10, run_worked_solutions  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ["01-robot", "02-frames", "03-geometry", "04-velocities"]
S3 = math.sqrt(3.0)
L0 = 0.3
SHARES = np.array([2.0, -1.0, -1.0]) / S3


def _collar_side(phi, l0=L0):
    """|A2_A - A2_B| at G = O from the printed eq. (10): A2 = A0 + (lam10 + l0/sqrt3) e."""
    A0, e = hand_base(l0)
    lam10, _ = hand_eq10(0.0, 0.0, phi, l0)
    A2 = A0 + (lam10 + l0 / S3)[:, None] * e
    return float(np.linalg.norm(A2[0] - A2[1]))


def _pins(l0, lam_a, lam_b):
    """Pins A1, B1 on the sides A0 -> B0 and B0 -> C0 of the printed base triangle."""
    A0, B0, C0 = hand_base(l0)[0]
    edge = S3 * l0
    A1 = A0 + (1 / 3 + lam_a / edge) * (B0 - A0)
    B1 = B0 + (1 / 3 + lam_b / edge) * (C0 - B0)
    return [*A1, *B1]


def _y(y_amp, t):
    return y_amp * (1 - math.cos(math.pi * t / 3))


def _kappa_hand(phi):
    """kappa at G = O from a finite-difference Jacobian of the printed eq. (10)."""
    h = 1e-7
    cols = []
    for k in range(3):
        d = np.zeros(3)
        d[k] = h
        cols.append((hand_eq10(*(np.array([0, 0, phi]) + d))[0]
                     - hand_eq10(*(np.array([0, 0, phi]) - d))[0]) / (2 * h))
    Jinv = np.column_stack(cols)
    Jinv[:, 2] /= L0
    return np.linalg.cond(Jinv)


def _lowest_y(phi, x0, l0=L0):
    """The lowest y of G along x = x0 at fixed phi: every joint value of eq. (10) is linear in y;
    the first to reach its stroke [-l0/sqrt3, 2 l0/sqrt3] on the way down stops G."""
    lo, hi = -l0 / S3, 2 * l0 / S3
    at0 = np.concatenate(hand_eq10(x0, 0.0, phi, l0))
    slope = at0 - np.concatenate(hand_eq10(x0, -1.0, phi, l0))        # d(joint)/dy
    s = [((j - lo) / k if k > 0 else (hi - j) / -k) for j, k in zip(at0, slope) if abs(k) > 1e-12]
    return -min(s)


HAND = {
    # a pin divides its side of the base: a third of the way from i0, plus lambda10 of the edge l
    "robot-1": lambda l0, lam_a, lam_b: _pins(l0, lam_a, lam_b),
    # m3 (sqrt3 l0)^2 / 12 + m3 (l0 / sqrt3)^2 = 7 m3 l0^2 / 12
    "robot-2": lambda m3: 7.0 * m3 * L0 ** 2 / 12.0,
    # the side falls with phi on [-pi/6, pi/6]: the largest at -pi/6
    "robot-3": lambda phi_max_deg: max(_collar_side(-math.radians(phi_max_deg)),
                                       _collar_side(math.radians(phi_max_deg))),
    # the edge of leg C makes alpha_C + phi - pi/3 with x0
    "frames-1": lambda phi_deg: [math.cos(-2 * math.pi / 3 + math.radians(phi_deg)),
                                 math.sin(-2 * math.pi / 3 + math.radians(phi_deg)), 0.0],
    # theta_alpha y0 = (sin a, cos a, 0), theta_1: (x, y, z) -> (-z, y, x)... gives (0, cos a, sin a)
    "frames-2": lambda alpha_deg: [0.0, math.cos(math.radians(alpha_deg)), math.sin(math.radians(alpha_deg))],
    # the edge makes phi - pi/3 with the rail: phi = pi/3 + delta
    "frames-3": lambda delta_deg: math.pi / 3 + math.radians(delta_deg),
    "geometry-1": lambda y_amp, t: _y(y_amp, t) * SHARES,
    # at phi = 0 the workspace is the platform triangle, bottom edge y = -l0 / 2
    "geometry-2": lambda phi_deg, x0: _lowest_y(math.radians(phi_deg), x0),
    "geometry-3": lambda x: hand_eq10(x, 0.0, math.pi / 12)[1],
    "velocities-1": lambda y_amp, t: y_amp * math.pi / 3 * math.sin(math.pi * t / 3) * SHARES,
    "velocities-2": lambda phi_deg: -S3 * math.tan((math.radians(phi_deg) - math.pi / 3) / 2),
    # kappa grows with phi: the largest at the end of the rotation, phi = 2 phi*
    "velocities-3": lambda phi_amp_deg: _kappa_hand(2 * math.radians(phi_amp_deg)),
}
WRITTEN = ["robot-4", "frames-4", "geometry-4", "velocities-4"]


@pytest.mark.parametrize("label", sorted(HAND))
def test_checker_contract(label):
    rtol = 1e-5 if label == "velocities-3" else 1e-6          # finite-difference route
    assert_contract(label, HAND[label], rtol=rtol)


@pytest.mark.parametrize("label", WRITTEN)
def test_written_exercises(label):
    assert_written(label)


def test_every_chapter_has_each_kind():
    assert_chapter_mix("robot", pencil=["robot-1", "robot-2"], study=["robot-3"], written=["robot-4"])
    assert_chapter_mix("frames", pencil=["frames-1", "frames-2"], study=["frames-3"], written=["frames-4"])
    assert_chapter_mix("geometry", pencil=["geometry-1"], study=["geometry-2"], written=["geometry-4"])
    assert_chapter_mix("velocities", pencil=["velocities-1", "velocities-2"], study=["velocities-3"],
                       written=["velocities-4"])


def test_the_collar_side_is_largest_at_the_start_of_the_range():
    sides = [_collar_side(p) for p in np.linspace(-math.pi / 6, math.pi / 6, 25)]
    assert np.all(np.diff(sides) < 0)


def test_geometry_3_no_longer_accepts_lambda10():
    """At G = O lambda10 = lambda32 for every leg; at the exercise's poses they differ."""
    lam10, lam32 = hand_eq10(0.0, 0.0, math.pi / 12)
    np.testing.assert_allclose(lam10, lam32, atol=1e-15)
    for x in (0.025, 0.035, 0.045):
        lam10, lam32 = hand_eq10(x, 0.0, math.pi / 12)
        assert np.abs(lam10 - lam32).max() > 0.02


def test_typical_slips_are_named():
    assert "sign" in check("geometry-2", L0 / 2).message.lower()
    assert "millimetres" in check("geometry-1", 1e3 * HAND["geometry-1"](0.02, 2.0)).message
    assert "sign" in check("velocities-1", -HAND["velocities-1"](0.02, 1.0)).message.lower()


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_worked_solutions_pass(name, monkeypatch):
    monkeypatch.chdir(ROOT / "book")
    results = run_worked_solutions(chapter_cells(name), f"{name}.md")
    assert results and all(fb.ok is not False for fb in results.values()), results
    assert sum(fb.ok is True for fb in results.values()) >= 3
