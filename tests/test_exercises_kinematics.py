r"""Exercises of chapters 1-4 (robot, frames, geometry, velocities) and their checkers.

For every exercise: a right answer derived here by hand (or by a route that
does not use the function the checker's reference uses) is accepted, wrong
answers are refused, and each registered "known mistake" is recognised with
its own hint. The worked solutions of the notebooks are executed and must pass
their checkers.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from prp3lib import CosineTrajectory  # noqa: E402
from prp3lib import exercises as ex_pkg  # noqa: E402
from prp3lib.exercises import check, exercises, reference  # noqa: E402

from _shared import chapter_cells, hand_eq10, hand_velocities_1, run_worked_solutions  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ["01-robot", "02-frames", "03-geometry", "04-velocities"]
S3 = math.sqrt(3.0)
L0 = 0.3
ALPHA = np.array([math.pi / 3, math.pi, -math.pi / 3])


# ---------------------------------------------------------------------------
# independent routes (nothing from prp3lib.geometry / velocities)
# ---------------------------------------------------------------------------
# ---------------------------------------------------------------------------
# registry
# ---------------------------------------------------------------------------
LABELS = ["robot-1", "robot-2", "robot-3", "frames-1", "frames-2", "frames-3",
          "geometry-1", "geometry-2", "geometry-3", "velocities-1", "velocities-2", "velocities-3"]


def test_all_labels_registered():
    assert set(LABELS) <= set(exercises())


# hand values, derived in the comments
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
    return hand_velocities_1() if label == "velocities-1" else HAND[label]


@pytest.mark.parametrize("label", LABELS)
def test_hand_value_is_accepted(label):
    fb = check(label, _hand(label))
    assert fb.ok, (label, fb.message)
    np.testing.assert_allclose(reference(label), _hand(label), rtol=1e-6, atol=1e-9)


def test_eq10_as_printed_matches_the_geometry_references():
    q = CosineTrajectory(y_amp=0.025).evaluate([3.0])[0][:, 0]
    np.testing.assert_allclose(reference("geometry-1"), hand_eq10(*q)[0], atol=1e-14)
    q = CosineTrajectory(phi_amp=math.pi / 12).evaluate([3.0])[0][:, 0]
    np.testing.assert_allclose(reference("geometry-3"), hand_eq10(*q)[1], atol=1e-14)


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
