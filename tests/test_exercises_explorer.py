"""The checkers of chapter 11: right answers (by hand, from the explorer's own readings, or from
Newton-Euler) pass at 3 s.f., 3 % off fails, known mistakes get their hint, and the answer that is
quantised by a slider step refuses the neighbouring steps."""

import math

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from prp3lib import CosineTrajectory, Robot, WorkspaceError, inverse_kinematics  # noqa: E402
from prp3lib.exercises import check, get  # noqa: E402
from prp3lib.explorer import SLIDERS, Explorer  # noqa: E402
from prp3lib.newton_euler import newton_euler  # noqa: E402

from _exercise_checks import assert_chapter_mix, assert_contract, assert_written  # noqa: E402
from _shared import chapter_cells, hand_eq10, run_worked_solutions  # noqa: E402

L0 = Robot().l0


def _within_strokes(l0, y_amp, phi_amp):
    """Every joint of the printed eq. (10) within [-l0/sqrt3, 2 l0/sqrt3] at the 301 samples of 3 s."""
    s = 1 - np.cos(np.pi * np.linspace(0.0, 3.0, 301) / 3.0)
    lo, hi = -l0 / math.sqrt(3), 2 * l0 / math.sqrt(3)
    for y, phi in zip(y_amp * s, phi_amp * s):
        joints = np.concatenate(hand_eq10(0.0, y, phi, l0))
        if np.any(joints < lo - 1e-12) or np.any(joints > hi + 1e-12):
            return False
    return True


def _hand_limits(l0, phi_amp):
    out = []
    for far in (-0.5, 0.5):
        ok, bad = 0.0, far
        while abs(bad - ok) > 1e-10:
            mid = (ok + bad) / 2
            ok, bad = (mid, bad) if _within_strokes(l0, mid, phi_amp) else (ok, mid)
        out.append(ok)
    return out
HAND = {
    # the strokes of the printed eq. (10) along the sampled motion, bisected on y*
    "explorer-1": lambda l0, phi_deg: _hand_limits(l0, math.radians(phi_deg)),
    "explorer-2": lambda m3: newton_euler(Robot(m3=m3), CosineTrajectory(y_amp=0.025), [1.5]).f10[0],
    # the right edge of the triangle crosses y = 0 at x = l0 / sqrt3; x* is half of it
    "explorer-3": lambda l0: l0 / math.sqrt(3) / 2,
}


@pytest.mark.parametrize("label", sorted(HAND))
def test_checker_contract(label):
    assert_contract(label, HAND[label], rtol=1e-9, atol=1e-9)


def test_written_exercise():
    assert_written("explorer-4")


def test_every_chapter_has_each_kind():
    assert_chapter_mix("explorer", pencil=["explorer-3"], study=["explorer-1"], written=["explorer-4"])


def test_explorer_1_limit_by_hand():
    """At 2 y* = -l0/2 slider A reaches A0 and collar B the end of its edge; just below, A leaves first."""
    r = Robot()
    t = np.linspace(0.0, 3.0, 301)
    with pytest.raises(WorkspaceError) as info:
        inverse_kinematics(r, CosineTrajectory(y_amp=-r.l0 / 4 - 1e-4), t)
    assert info.value.leg == "A" and "slider" in str(info.value)
    from prp3lib.geometry import leg_geometry
    g = leg_geometry(r, np.array([[0.0], [-r.l0 / 2], [0.0]]), check=False)
    assert g.lam10[0, 0] == pytest.approx(r.lam_min) and g.lam32[0, 1] == pytest.approx(r.lam_min)


def test_explorer_1_by_bisection_with_the_explorer():
    """The student's route: the explorer's messages bisected on y*; the slider's steps are refused."""
    ex = Explorer(Robot(l0=0.3), phi_amp=math.radians(10.0))
    limits = []
    for far in (-0.2, 0.2):
        ok, bad = 0.0, far
        while abs(bad - ok) > 1e-5:
            mid = (ok + bad) / 2
            ok, bad = (mid, bad) if not ex.update(y_amp=mid, render=False).message else (ok, mid)
        assert "Workspace exit" in ex.update(y_amp=bad, render=False).message
        limits.append(ok)
    assert check("explorer-1", limits).ok
    steps = [math.ceil(limits[0] / 0.0025) * 0.0025, math.floor(limits[1] / 0.0025) * 0.0025]
    fb = check("explorer-1", steps)
    assert fb.ok is False and "slider values" in fb.message
    assert check("explorer-1", [-L0 / 4, L0 / 2]).message.startswith("Those are the limits of the pure")


def test_explorer_2_from_the_readouts():
    for m3 in (6.0, 7.5):
        ex = Explorer()
        ex.update(m3=m3, t=1.5, render=False)
        assert ex.readouts["t"] == pytest.approx(1.5)
        np.testing.assert_allclose(ex.readouts["f10"], HAND["explorer-2"](m3), rtol=1e-9)


def test_explorer_2_does_not_depend_on_J3():
    """A vertical translation does not turn the platform: the platform's inertia plays no part."""
    ex = Explorer()
    a = ex.update(m3=6.0, J3=0.0675, t=1.5, render=False).readouts["f10"].copy()
    b = ex.update(J3=0.25, render=False).readouts["f10"]
    np.testing.assert_allclose(a, b, rtol=1e-12)


def test_explorer_3_slider_values_on_either_side():
    ex = Explorer(y_amp=0.0)
    assert not ex.update(x_amp=0.085, render=False).message
    assert ex.update(x_amp=0.0875, render=False).message
    assert "last feasible value of the slider" in check("explorer-3", 0.085).message


@pytest.mark.slow
def test_worked_solutions_pass():
    results = run_worked_solutions(chapter_cells("11-explorer"), "11-explorer.md",
                                   skip=lambda cell: "explorer()" in cell.source)
    assert results and all(fb.ok is not False for fb in results.values()), results
    assert sum(fb.ok is True for fb in results.values()) == 3
