"""The checkers of chapter 11: right answers pass, the explorer's readings pass, known mistakes get their hint."""


import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from prp3lib import CosineTrajectory, Robot, WorkspaceError, inverse_kinematics  # noqa: E402
from prp3lib.exercises import check, reference  # noqa: E402
from prp3lib.explorer import SLIDERS, Explorer  # noqa: E402

from _shared import (assert_reference_is_correct_and_finite, assert_registered, chapter_cells,  # noqa: E402
                     run_worked_solutions)

LABELS = ["explorer-1", "explorer-2"]


def test_all_registered():
    assert_registered(LABELS)


@pytest.mark.parametrize("label", LABELS)
def test_reference_is_correct_and_finite(label):
    assert_reference_is_correct_and_finite(label)


def test_explorer_1_by_hand():
    """G ends at 2 y*; at 2 y* = -l0/2 slider A reaches A0 and collar B the end of its edge: y* = -l0/4."""
    r = Robot()
    assert reference("explorer-1") == pytest.approx(-r.l0 / 4, abs=1e-9)
    t = np.linspace(0.0, 3.0, 301)
    with pytest.raises(WorkspaceError) as info:
        inverse_kinematics(r, CosineTrajectory(y_amp=-r.l0 / 4 - 1e-4), t)
    assert info.value.leg == "A" and "slider" in str(info.value)      # lam10 is checked first
    from prp3lib.geometry import leg_geometry
    g = leg_geometry(r, np.array([[0.0], [-r.l0 / 2], [0.0]]), check=False)
    assert g.lam10[0, 0] == pytest.approx(r.lam_min) and g.lam32[0, 1] == pytest.approx(r.lam_min)


def test_explorer_1_from_the_slider():
    """The last slider value without a message passes; the first with one is reported as a workspace exit."""
    lo, hi, step, *_ = SLIDERS["y_amp"]
    ex = Explorer()
    values = np.round(np.arange(0.0, lo - step / 2, -step), 6)
    last_ok = None
    for y in values:
        ex.update(y_amp=float(y), render=False)
        if ex.message:
            assert "Workspace exit" in ex.message
            assert "leg A" in ex.message or "leg B" in ex.message
            break
        last_ok = float(y)
    assert last_ok is not None
    assert check("explorer-1", last_ok).ok
    assert "twice the" in check("explorer-1", 2 * reference("explorer-1")).message
    assert "upward" in check("explorer-1", 0.15).message


def test_explorer_2_from_the_readouts():
    ex = Explorer()
    ex.update(m3=6.0, t=1.5, render=False)
    assert ex.readouts["t"] == pytest.approx(1.5)
    assert check("explorer-2", ex.readouts["f10"]).ok
    assert check("explorer-2", ex.readouts["f10"].tolist()).ok
    ex.update(m3=3.0, render=False)
    fb = check("explorer-2", ex.readouts["f10"])
    assert not fb.ok and "default robot" in fb.message


def test_explorer_2_does_not_depend_on_J3():
    """A vertical translation does not turn the platform: the platform's inertia plays no part."""
    ex = Explorer()
    a = ex.update(m3=6.0, J3=0.0675, t=1.5, render=False).readouts["f10"].copy()
    b = ex.update(J3=0.25, render=False).readouts["f10"]
    np.testing.assert_allclose(a, b, rtol=1e-12)


# ----------------------------------------------------------------- the chapter's worked solutions
def test_worked_solutions_pass():
    results = run_worked_solutions(chapter_cells("11-explorer"), "11-explorer.md", skip=lambda cell: "explorer()" in cell.source)
    assert set(results) == set(LABELS) and all(fb.ok for fb in results.values()), results
