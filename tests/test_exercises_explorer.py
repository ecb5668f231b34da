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
from _shared import chapter_cells, run_worked_solutions  # noqa: E402

L0 = Robot().l0
HAND = {
    # G ends at 2 y* = -l0/2 (bottom edge of the workspace triangle): y* = -l0/4, or the
    # slider value just above it
    "explorer-1": lambda l0: -math.floor(l0 / 4 / 0.0025 + 1e-9) * 0.0025,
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


def test_explorer_1_from_the_slider():
    """The last slider value without a message passes; the next one, which has a message, is refused."""
    lo, hi, step, *_ = SLIDERS["y_amp"]
    assert get("explorer-1").resolution == step
    ex = Explorer()
    last_ok, first_bad = None, None
    for y in np.round(np.arange(0.0, lo - step / 2, -step), 6):
        if ex.update(y_amp=float(y), render=False).message:
            assert "Workspace exit" in ex.message
            first_bad = float(y)
            break
        last_ok = float(y)
    assert check("explorer-1", last_ok).ok
    fb = check("explorer-1", first_bad)
    assert fb.ok is False and "workspace exit" in fb.message
    assert np.all(get("explorer-1").tolerance(last_ok) < step / 2)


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


def test_worked_solutions_pass():
    results = run_worked_solutions(chapter_cells("11-explorer"), "11-explorer.md",
                                   skip=lambda cell: "explorer()" in cell.source)
    assert results and all(fb.ok is not False for fb in results.values()), results
    assert sum(fb.ok is True for fb in results.values()) == 3
