"""The widget callbacks of prp3lib.widgets never raise and say what went wrong.

* at the slider extremes (every corner of the ranges) the callback returns a
  figure, with curves or with a message;
* at a type I singularity (phi* = pi/6 brings phi to pi/3 at t = duration),
  outside the workspace (a large x*) and for invalid arguments the figure
  holds a message that names the leg and the time;
* at the defaults the plotted data are exactly inverse_dynamics' output;
* the sliders reach both the workspace border and the singularity.
"""

import io
import itertools
import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.text import Text  # noqa: E402

from prp3lib import CosineTrajectory, Robot, inverse_dynamics  # noqa: E402
from prp3lib.errors import SingularityError, WorkspaceError  # noqa: E402
from prp3lib.widgets import (SLIDER_RANGES, describe_error,  # noqa: E402
                             simulation_figure, simulation_interact)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def texts(fig):
    """All text drawn in a figure, newlines turned into spaces."""
    return " ".join(t.get_text().replace("\n", " ") for t in fig.findobj(Text))


def visible_lines(art):
    return [ln for k in ("p10", "f21y", "f21z") for ln in art[k]]


def test_defaults_plot_inverse_dynamics_output():
    fig, art = simulation_figure()
    assert isinstance(fig, Figure)
    assert art["message"] is None
    t = np.linspace(0.0, 3.0, 301)
    dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025, duration=3.0), t)
    for name in ("p10", "f21y", "f21z"):
        lines = art[name]
        assert len(lines) == 3
        for i, ln in enumerate(lines):
            np.testing.assert_array_equal(ln.get_xdata(), t)
            np.testing.assert_array_equal(ln.get_ydata(), getattr(dyn, name)[:, i])
    # a legend per axes with one entry per leg, axis labels with units
    for ax in art["axes"]:
        assert [tx.get_text() for tx in ax.get_legend().get_texts()][0].endswith("^A$")
        assert "(s)" in ax.get_xlabel()
        assert "(W)" in ax.get_ylabel() or "(N)" in ax.get_ylabel()


def test_reuses_a_given_figure():
    fig0 = plt.figure()
    fig, art = simulation_figure(fig=fig0)
    assert fig is fig0 and len(fig.axes) == 3
    fig, art = simulation_figure(x_amp=0.3, fig=fig0)      # now a message: old axes gone
    assert fig is fig0 and art["message"] is not None


CORNERS = list(itertools.product(*[(lo, hi) for lo, hi, _ in SLIDER_RANGES.values()]))


@pytest.mark.parametrize("x,y,phi,T", CORNERS)
def test_slider_extremes_never_raise(x, y, phi, T):
    fig, art = simulation_figure(x, y, phi, T)
    assert isinstance(fig, Figure)
    if art["message"] is None:
        assert len(visible_lines(art)) == 9
        assert all(np.isfinite(ln.get_ydata()).all() for ln in visible_lines(art))
    else:
        assert art["message"].get_text() in [t.get_text() for t in fig.findobj(Text)]
        assert not any(ax.get_visible() for ax in art["axes"])


@pytest.mark.parametrize("duration", [0.5, 3.0, 6.0])
def test_singularity_message_at_a_half_turn(duration):
    """phi* = pi/6 reaches phi = pi/3 at t = duration: the type II band is met one sample
    before the type I band (|det K| ~ (sqrt3/2) |phi - pi/3| is the smaller measure), so the
    first failure reported is type II, with the type I singularity next."""
    fig, art = simulation_figure(0.0, 0.0, math.pi / 6, duration)
    assert art["message"] is not None and art["dyn"] is None
    text = texts(fig)
    assert "Type II singularity" in text
    # the first sample within the library's tolerance, just before t = duration
    err = pytest.raises(SingularityError, inverse_dynamics, Robot(),
                        CosineTrajectory(phi_amp=math.pi / 6, duration=duration),
                        np.linspace(0.0, duration, 301)).value
    assert err.kind == "type II" and err.later[0].kind == "type I"
    assert err.later[0].index == err.index + 1
    assert 0.9 * duration < err.time <= duration
    assert f"t = {err.time:.3g} s" in text


def test_singularity_crossed_between_samples_is_reported():
    """phi* = 0.6 steps over phi = pi/3 between two samples; the figure says so, without a traceback."""
    t = np.linspace(0.0, 3.0, 301)
    with pytest.raises(SingularityError):
        inverse_dynamics(Robot(), CosineTrajectory(phi_amp=0.6), t)
    fig, art = simulation_figure(0.0, 0.0, 0.6, 3.0)
    text = texts(fig)
    assert "Type I singularity" in text and "cross it between" in text
    assert "t = 2.3 s and t = 2.31 s" in text


@pytest.mark.parametrize("kw, leg", [(dict(x_amp=0.2), "B"), (dict(x_amp=-0.2), "C"),
                                     (dict(y_amp=-0.2), "A"), (dict(phi_amp=-0.6, y_amp=0.0), "A")])
def test_workspace_message_names_leg_and_time(kw, leg):
    args = dict(x_amp=0.0, y_amp=0.0, phi_amp=0.0, duration=3.0) | kw
    err = pytest.raises(WorkspaceError, inverse_dynamics, Robot(), CosineTrajectory(**args),
                        np.linspace(0.0, 3.0, 301)).value
    fig, art = simulation_figure(**args)
    text = texts(fig)
    assert art["message"] is not None
    assert "Outside the workspace" in text
    assert err.leg == leg and f"leg {leg}" in text
    assert f"t = {err.time:.3g} s" in text
    assert "slider leaves its base edge" in text or "collar leaves its platform edge" in text


@pytest.mark.parametrize("kw, words", [
    (dict(duration=0.0), "duration"),
    (dict(duration=-1.0), "duration"),
    (dict(x_amp=float("nan")), "x_amp"),
    (dict(y_amp="big"), "y_amp"),
    (dict(phi_amp=None), "phi_amp"),
    (dict(robot="paper"), "robot"),
    (dict(n=1), "n must be"),
    (dict(n=2.5), "n must be"),
    (dict(n=True), "n must be"),
])
def test_invalid_arguments_give_a_message(kw, words):
    fig, art = simulation_figure(**kw)
    assert isinstance(fig, Figure)
    text = texts(fig)
    assert "Invalid input" in text and words in text


def test_other_robot_and_few_samples():
    fig, art = simulation_figure(robot=Robot(m3=5.0), n=2)
    assert art["message"] is None
    assert art["p10"][0].get_xdata().shape == (2,)


def test_describe_error_without_time():
    text = describe_error(WorkspaceError("collar leaves its platform edge", leg="A", index=4))
    assert text.startswith("Outside the workspace: leg A at sample 4.")
    assert "collar leaves its platform edge" in text
    assert "Type II singularity" in describe_error(SingularityError("x", kind="type II", time=1.0))


def _png_pixels(png):
    from PIL import Image
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def test_interact_sliders_reach_border_and_singularity():
    import ipywidgets as widgets
    w = simulation_interact()
    assert isinstance(w, widgets.VBox)
    s = dict(zip(("x_amp", "y_amp", "phi_amp", "duration"), w.children[:4]))
    assert (s["x_amp"].min, s["x_amp"].max) == (-0.06, 0.06)
    assert s["x_amp"].value == 0.0 and s["y_amp"].value == 0.025 and s["duration"].value == 3.0
    assert (s["duration"].min, s["duration"].max) == (0.5, 6.0)
    phi = s["phi_amp"]
    assert phi.min <= -0.5 and phi.max >= 0.5
    k = (math.pi / 6 - phi.min) / phi.step           # pi/6 lies on the slider's grid
    assert abs(k - round(k)) < 1e-9 and phi.min + round(k) * phi.step <= phi.max
    assert all(not sl.continuous_update for sl in s.values())
    # the border is reachable: phi* at its minimum leaves the workspace
    fig, art = simulation_figure(0.0, 0.0, phi.min, 3.0)
    assert "Outside the workspace" in texts(fig)


def test_interact_draws_its_own_figure_and_piles_none_up():
    """The sliders' figure is a PNG drawn by the callback: it changes, under any backend, and no
    pyplot figure is left (matplotlib 3.11's inline backend is not captured by ``interact``)."""
    w = simulation_interact()
    image = w.children[4]
    first = bytes(image.value)
    assert first.startswith(b"\x89PNG") and plt.get_fignums() == []
    # the PNG is the figure simulation_figure draws for the same values (an independent render)
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    ref = Figure(figsize=(7.0, 8.4), dpi=96)      # the book column's width
    FigureCanvasAgg(ref)
    simulation_figure(0.0, 0.025, 0.0, 3.0, fig=ref)
    ref.canvas.draw()
    assert np.array_equal(_png_pixels(first), np.asarray(ref.canvas.buffer_rgba())[:, :, :3])
    seen = {first}
    for i, value in enumerate((0.02, -0.01, 0.3, 2.0)):
        w.children[i].value = value
        assert bytes(image.value) not in seen, f"the figure did not change with slider {i}"
        seen.add(bytes(image.value))
    assert plt.get_fignums() == []
    width = _png_pixels(image.value).shape[1]
    assert image.layout.width == f"{width}px"        # shown at the size it is drawn


def test_interact_update_never_raises():
    w = simulation_interact()
    w.children[2].value = math.pi / 6     # singular
    w.children[0].value = 0.06            # and x at its maximum
    assert bytes(w.children[4].value).startswith(b"\x89PNG")
    assert w.children[5].value == ""      # no unexpected error


def test_simulation_figure_leaves_no_pyplot_figure():
    for kw in (dict(), dict(phi_amp=-0.6), dict(x_amp=None)):
        fig, art = simulation_figure(**kw)
        assert isinstance(fig, Figure)
    assert plt.get_fignums() == []


@pytest.mark.parametrize("kw, words", [
    (dict(x_amp=1e308), "not finite"),
    (dict(duration=1e-320), "t must be sorted"),     # linspace over a subnormal span goes back
])
def test_extreme_values_give_a_message(kw, words):
    fig, art = simulation_figure(**kw)
    assert art["message"] is not None and words in art["message"].get_text().replace("\n", " ")
    assert art["p10"] == []


def test_a_mass_whose_forces_overflow_gives_a_message():
    try:
        robot = Robot(m1=1e308)
    except ValueError as exc:        # the library may refuse it itself: then it must name m1
        assert "m1" in str(exc)
        return
    fig, art = simulation_figure(robot=robot)
    assert "No finite result: p10 of leg A" in art["message"].get_text().replace("\n", " ")


def test_describe_error_with_a_time_or_limit_that_is_not_a_number():
    text = describe_error(WorkspaceError("leg A: slider leaves its base edge", leg="A", time="soon",
                                         value="far", limit=("lo", None)))
    assert text == "Outside the workspace: leg A at t = soon s. The slider leaves its base edge."
    assert "t = 1.5 s" in describe_error(SingularityError("x", kind="type I", time=np.float64(1.5)))


def test_row_layout_and_bad_layout():
    fig, art = simulation_figure(layout="row")
    assert art["message"] is None
    (x0, y0), (x1, y1) = (art["axes"][0].get_position().p0, art["axes"][1].get_position().p0)
    assert x1 > x0 and abs(y1 - y0) < 1e-9          # side by side
    fig, art = simulation_figure(layout="column")
    assert art["axes"][1].get_position().p0[1] < art["axes"][0].get_position().p0[1]
    fig, art = simulation_figure(layout="diagonal")
    assert "Invalid input" in texts(fig) and "layout" in texts(fig)


def test_message_figure_is_short():
    fig, art = simulation_figure(phi_amp=math.pi / 6, y_amp=0.0)
    assert fig.get_size_inches()[1] < 3.0


def test_html_table():
    from prp3lib.widgets import html_table
    t = html_table(["motion", "leg", "x"], [["a<b", "A", "1.0"]])
    assert "a&lt;b" in t.data and t.data.count("<tr>") == 2
    with pytest.raises(ValueError, match="align"):
        html_table(["a", "b"], [], align=["left"])


def test_live_figure_survives_a_failing_draw_and_recovers():
    import ipywidgets as widgets
    from prp3lib.widgets import live_figure

    def draw(fig, k):
        if k < 0:
            raise ValueError(f"k must be >= 0, got {k}")
        fig.subplots().plot([0, 1], [0, k])

    slider = widgets.FloatSlider(value=1.0, min=-1.0, max=2.0)
    box = live_figure(draw, {"k": slider}, figsize=(3.0, 2.0))
    image, note = box.children[1], box.children[2]
    good = bytes(image.value)
    assert _png_pixels(good).shape[:2] == (192, 288) and note.value == ""   # 96 dpi
    slider.value = -0.5                                 # draw raises: a message, no exception
    assert "ValueError: k must be &gt;= 0, got -0.5" in note.value
    slider.value = 1.0                                  # and the next change draws again
    assert note.value == "" and np.array_equal(_png_pixels(bytes(image.value)), _png_pixels(good))
    assert plt.get_fignums() == []
