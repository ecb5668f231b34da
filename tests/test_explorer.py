"""The explorer (prp3lib.explorer): driven through Explorer.update, without a browser."""
from __future__ import annotations

import io
import itertools
import math

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from prp3lib import CosineTrajectory, QuinticTrajectory, Robot  # noqa: E402
from prp3lib.errors import SingularityError, WorkspaceError  # noqa: E402
from prp3lib.explorer import DEFAULTS, SLIDERS, Explorer, explorer  # noqa: E402
from prp3lib.explorer.compute import describe as _describe  # noqa: E402
from prp3lib.kinematics import inverse_kinematics  # noqa: E402
from prp3lib.virtual_work import inverse_dynamics  # noqa: E402

FORCE_KEYS = ("f10", "p10", "f21y", "f21z")


@pytest.fixture
def ex():
    return Explorer()


def _slider_to_param(name, value):
    return math.radians(value) if name == "phi_amp" else value


def _artists(ex):
    """Every artist of the figure, by identity, with the explorer's own handles."""
    ids = [id(ax) for ax in ex.figure.axes]
    for ax in ex.figure.axes:
        ids += [id(a) for a in ax.get_children()]
    for key, lines in ex.lines.items():
        ids += [id(line) for line in lines]
        ids += [id(ex.cursors[key]), id(ex.dots[key]), id(ex.fail_lines[key])]
    for key in ("platform", "G", "path"):
        ids.append(id(ex.art[key]))
    ids += [id(a) for a in ex.art["sliders"] + ex.art["collars"]]
    return ids


def _reference(ex, **params):
    """inverse_dynamics / inverse_kinematics of the explorer's parameters at the readout time."""
    p = dict(ex.params, **params)
    robot = Robot(m1=p["m1"], m2=p["m2"], m3=p["m3"], J2=p["J2"], J3=p["J3"])
    law = {"cosine": CosineTrajectory, "quintic": QuinticTrajectory}[p["law"]]
    traj = law(x_amp=p["x_amp"], y_amp=p["y_amp"], phi_amp=p["phi_amp"], duration=p["duration"])
    t = np.array([ex.readouts["t"]])
    return inverse_dynamics(robot, traj, t)


# ----------------------------------------------------------------- the readouts
@pytest.mark.parametrize("params", [
    dict(),
    dict(t=0.0),
    dict(t=1.2),
    dict(t=3.0),
    dict(x_amp=0.02, y_amp=-0.015, phi_amp=-0.2, t=2.1),
    dict(m1=2.5, m2=0.3, m3=7.0, J2=0.002, J3=0.15, t=0.9),
    dict(law="quintic", duration=2.0, x_amp=-0.02, phi_amp=0.15, t=1.37),
])
def test_readouts_equal_inverse_dynamics_at_t(ex, params):
    ex.update(**params)
    assert ex.message == ""
    assert ex.error is None
    if "t" in params:
        step = ex.params["duration"] / (ex.n - 1)
        assert abs(ex.readouts["t"] - params["t"]) <= 0.5 * step + 1e-12
    dyn = _reference(ex)
    for key in FORCE_KEYS:
        np.testing.assert_allclose(ex.readouts[key], getattr(dyn, key)[0], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(ex.readouts["lam10"], dyn.kin.lam10[0], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(ex.readouts["v10"], dyn.kin.v10[0], rtol=1e-9, atol=1e-12)
    # the dots on the time axes sit at the readouts
    for key in ("p10", "f21y", "f21z"):
        np.testing.assert_allclose(ex.dots[key].get_offsets()[:, 1], ex.readouts[key])


def test_readout_table_has_units_and_values(ex):
    table = ex.update(t=1.5).readout_html()
    for unit in ("(m)", "(m/s)", "(N)", "(W)"):
        assert unit in table
    for name in ("leg A", "leg B", "leg C"):
        assert name in table
    assert f"{ex.readouts['f10'][0]:+.3f}" in table
    assert "t = 1.50 s" in table


# ----------------------------------------------------------------- caching and incrementality
def test_time_cursor_alone_does_not_solve_again(ex):
    dyn = ex.dyn
    solves = ex.n_solves
    for t in np.linspace(0.0, 3.0, 13):
        ex.update(t=float(t))
        assert ex.dyn is dyn
        assert ex.last_update_ms["solve"] is False
    assert ex.n_solves == solves
    ex.update(y_amp=0.03)
    assert ex.n_solves == solves + 1
    assert ex.dyn is not dyn
    ex.update(y_amp=0.03)          # same values again: cached
    assert ex.n_solves == solves + 1


def test_updates_reuse_the_same_artists(ex):
    before = _artists(ex)
    n_texts = len(ex.figure.texts)
    for params in (dict(y_amp=0.04, t=0.5), dict(phi_amp=math.pi / 6, y_amp=0.0, t=3.0),
                   dict(phi_amp=0.0, x_amp=0.1), dict(x_amp=0.0, m1=0.0), dict(m1=1.0),
                   dict(duration=0.5, law="quintic"), dict(t=0.2), dict(**DEFAULTS)):
        ex.update(**params)
        assert _artists(ex) == before, f"new or removed artists after update({params})"
        assert len(ex.figure.texts) == n_texts


def test_png_changes_with_the_cursor_and_blitting_matches_a_full_draw(ex):
    from PIL import Image

    png1 = ex.update(t=0.3).png
    assert png1.startswith(b"\x89PNG\r\n\x1a\n")
    png2 = ex.update(t=2.4).png
    assert png1 != png2
    blitted = np.asarray(Image.open(io.BytesIO(ex.update(y_amp=-0.03, t=1.0).png)))
    full = np.asarray(Image.open(io.BytesIO(ex.redraw())))
    assert blitted.shape == full.shape
    assert np.array_equal(blitted, full)
    w, h = ex.figure.canvas.get_width_height(physical=True)
    assert blitted.shape[:2] == (h, w)


# ----------------------------------------------------------------- slider extremes
@pytest.mark.parametrize("name", [n for n in SLIDERS])
@pytest.mark.parametrize("end", [0, 1])
def test_each_slider_at_its_extremes_never_raises(ex, name, end):
    value = _slider_to_param(name, SLIDERS[name][end])
    ex.update(**{name: value})
    assert isinstance(ex.message, str)
    assert ex.png.startswith(b"\x89PNG")
    if ex.error is not None:
        assert ex.message and "(red marks)" in ex.message


def test_all_corners_of_the_motion_sliders_never_raise(ex):
    names = ("x_amp", "y_amp", "phi_amp", "duration")
    for ends in itertools.product((0, 1), repeat=len(names)):
        params = {n: _slider_to_param(n, SLIDERS[n][e]) for n, e in zip(names, ends)}
        ex.update(render=False, t=SLIDERS["t"][1], **params)
        assert isinstance(ex.message, str)
        if ex.error is None:
            assert ex.message == ""
        else:
            leg = ex.error.leg
            assert (f"leg {leg}" in ex.message) if leg else ("all legs" in ex.message)


# ----------------------------------------------------------------- failures
def test_singularity_at_the_end_of_a_rotation():
    """phi* = pi/6: phi reaches pi/3 at t = duration, a type I singularity (type II comes just before)."""
    ex = Explorer()
    ex.update(x_amp=0.0, y_amp=0.0, phi_amp=np.pi / 6, t=3.0)
    traj = CosineTrajectory(phi_amp=np.pi / 6)
    t = np.linspace(0.0, 3.0, ex.n)
    assert math.isclose(traj.evaluate([3.0])[0][2, 0], np.pi / 3)
    err = ex.error
    assert isinstance(err, SingularityError)
    assert err.kind in ("type I", "type II")
    assert "singularity" in ex.message and "all legs" in ex.message
    assert "type I singularity" in ex.message          # reported, even though type II comes first
    assert "Type II singularity" in ex.message
    assert f"t = {err.time:.2f} s" in ex.message
    k = err.index
    assert 0 < k < ex.n and err.time == pytest.approx(t[k])
    # the earliest failure: the samples before it pass every check, one more does not
    inverse_kinematics(Robot(), traj, t[:k])
    with pytest.raises(SingularityError):
        inverse_kinematics(Robot(), traj, t[:k + 1])
    # the path is drawn up to that point; the failure is marked on every axes
    x, y = ex.art["path"].get_data()
    assert len(x) == k
    kin_nc = inverse_kinematics(Robot(), traj, t[:k], check=False)
    np.testing.assert_allclose(ex.kin.lam10, kin_nc.lam10)
    for key, line in ex.fail_lines.items():
        assert line.get_visible()
        assert line.get_xdata()[0] == pytest.approx(err.time)
        assert len(ex.lines[key][0].get_xdata()) == k
    fx, fy = ex._fail_pose.get_data()
    assert (fx[0], fy[0]) == pytest.approx((0.0, 0.0))
    # the cursor past the failure shows the last valid sample
    assert ex.index == k - 1
    assert "past the failure" in ex.readouts["note"]
    assert ex._fig_msg.get_visible() and "singularity" in ex._fig_msg.get_text()
    assert "singularity" in ex.message_html()


def test_type_i_message_names_its_kind_and_all_legs():
    """A type I singularity concerns every leg at once (err.leg is None)."""
    err = SingularityError("type I singularity at t = 3 s (sample 300): |sin(phi - pi/3)| = 0",
                           kind="type I", time=3.0, index=300)
    text = _describe(err)
    assert text.startswith("Type I singularity (all legs)")
    assert "t = 3 s" in text
    assert _describe(err, short=True) == "Type I singularity (all legs) at t = 3.00 s"


def test_workspace_exit_names_the_leg():
    ex = Explorer()
    ex.update(x_amp=0.1, y_amp=0.0, t=3.0)
    err = ex.error
    assert isinstance(err, WorkspaceError)
    assert err.leg in "ABC"
    assert f"leg {err.leg}" in ex.message
    assert "Workspace exit" in ex.message
    assert "slider leaves its base edge" in ex.message or "collar leaves its platform edge" in ex.message
    k = err.index
    q = CosineTrajectory(x_amp=0.1).evaluate(np.linspace(0, 3, ex.n))[0]
    fx, fy = ex._fail_pose.get_data()
    assert (fx[0], fy[0]) == pytest.approx((q[0, k], q[1, k]))
    planned = ex._planned.get_data()[0]
    assert len(planned) == ex.n                           # the whole planned path, dotted
    assert len(ex.art["path"].get_data()[0]) == k         # the valid part, solid
    # moving back inside clears everything
    ex.update(x_amp=0.01)
    assert ex.error is None and ex.message == ""
    assert not any(line.get_visible() for line in ex.fail_lines.values())
    assert not ex._fig_msg.get_visible()


@pytest.mark.parametrize("phi_deg", [33.0, 36.0, 39.0])
def test_a_singularity_stepped_over_between_samples_is_caught(phi_deg):
    """These phi* take phi across pi/3 between two samples, none within the library's tolerance."""
    ex = Explorer()
    ex.update(y_amp=0.0, phi_amp=math.radians(phi_deg), t=3.0)
    err = ex.error
    assert isinstance(err, SingularityError)
    assert "all legs" in ex.message and "Type I singularity" in ex.message
    assert "crossed between" in ex.message
    k = err.index
    phi = ex._sol.q[2]
    assert np.sin(phi[k] - np.pi / 3) > 0
    d = np.sin(phi - np.pi / 3)
    assert np.all(d[:k] < 0)                      # the valid part stays before the crossing
    assert len(ex.art["path"].get_data()[0]) == k
    assert ex.dyn.kin.t.shape[0] == k


@pytest.mark.slow
def test_large_x_amplitude_from_the_slider_range():
    ex = Explorer()
    ex.update(x_amp=SLIDERS["x_amp"][1])
    assert isinstance(ex.error, WorkspaceError)
    ex.update(x_amp=SLIDERS["x_amp"][0])
    assert isinstance(ex.error, WorkspaceError)


@pytest.mark.parametrize("params, text", [
    (dict(m1=0.0), "m1 must be > 0"),
    (dict(m3=0.0), "m3 must be > 0"),
    (dict(J2=-1.0), "J2 must be >= 0"),
    (dict(duration=0.0), "duration must be > 0"),
    (dict(law="bogus"), "Unknown motion law"),
    (dict(x_amp=None), "Refused x_amp = None: not a finite real number"),
    (dict(y_amp="0.1"), "Refused y_amp = '0.1'"),
    (dict(phi_amp=float("nan")), "Refused phi_amp = nan"),
    (dict(t=None), "Refused t = None"),
    (dict(m2=True), "Refused m2 = True"),
    (dict(x_amp=1e308), "Refused x_amp = 1e+308 m: the motion is not valid"),
    (dict(duration=1e-320), "the motion is not valid"),
    (dict(m1=1e308), "Refused m1 = 1e+308 kg"),
    (dict(J3=10 ** 400), "Refused J3 = 1000"),
])
def test_a_value_that_cannot_be_used_is_refused_and_the_last_valid_view_kept(ex, params, text):
    ex.widget                                     # the case: with the widget built
    dyn, png, readouts, before = ex.dyn, ex.png or ex.render_png(), dict(ex.readouts), dict(ex.params)
    ex.update(**params)
    assert text in ex.message and ex.refused == ex.message
    assert ex.params == before                     # nothing refused stays in the parameters
    assert ex.dyn is dyn                           # the last valid view (no new solve kept)
    assert all(np.isfinite(ex.readouts[k]).all() for k in FORCE_KEYS)
    np.testing.assert_array_equal(ex.readouts["f10"], readouts["f10"])
    assert ex._fig_msg.get_visible() and ex._fig_msg.get_text().split()[0] in ("Refused", "Unknown")
    assert ex.png != png                           # the figure says it too
    assert "&#9888;" in ex._message.value
    # the bad value poisons nothing: the next updates work, and the message goes
    ex.update(y_amp=0.03)
    assert ex.message == "" and ex.params["y_amp"] == 0.03 and not ex._fig_msg.get_visible()
    ex.update(t=2.0)
    assert ex.readouts["t"] == pytest.approx(2.0)


def test_a_refused_value_keeps_a_valid_value_given_with_it(ex):
    ex.update(x_amp=None, y_amp=0.01, t=1.0)
    assert ex.params["y_amp"] == 0.01 and ex.params["x_amp"] == 0.0 and ex.readouts["t"] == 1.0
    ex.update(duration=1e-320, t=2.0)                  # t is kept, on the old duration
    assert ex.params["duration"] == 3.0 and ex.readouts["t"] == pytest.approx(2.0)


def test_huge_mass_readouts_are_never_inf(ex):
    ex.update(m1=1e308, m2=1e308)
    assert "not finite" in ex.message or "not valid" in ex.message
    assert all(np.isfinite(ex.readouts[k]).all() for k in FORCE_KEYS)
    assert "inf" not in ex.readout_html()


@pytest.mark.parametrize("kw, error, words", [
    (dict(dpi=0), ValueError, "dpi must be"),
    (dict(dpi=float("nan")), ValueError, "dpi must be"),
    (dict(dpi="80"), ValueError, "dpi must be"),
    (dict(n=1), ValueError, "n must be >= 2"),
    (dict(n=2.5), TypeError, "n must be an integer"),
    (dict(robot="paper"), TypeError, "robot must be a prp3lib.Robot"),
    (dict(x_amp=None), ValueError, "invalid initial parameter: Refused x_amp = None"),
    (dict(m1=0.0), ValueError, "m1 must be > 0"),
    (dict(zeta=1.0), TypeError, "unknown explorer parameter"),
])
def test_a_bad_construction_is_a_clear_programming_error(kw, error, words):
    with pytest.raises(error, match=words):
        Explorer(**kw)


def test_the_widget_callback_survives_an_exception(ex, monkeypatch):
    ex.widget

    def broken(**params):
        raise RuntimeError("boom")
    monkeypatch.setattr(ex, "update", broken)
    ex._controls["m1"].value = 2.0                  # no exception escapes the callback
    assert "RuntimeError: boom" in ex.message and "boom" in ex._message.value


def test_unknown_parameter_is_a_programming_error(ex):
    with pytest.raises(TypeError, match="unknown explorer parameter"):
        ex.update(z_amp=1.0)


# ----------------------------------------------------------------- the widget
def test_widget_sliders_drive_update():
    ex = explorer()
    w = ex.widget
    assert type(w).__name__ == "HBox"
    c = ex._controls
    assert set(SLIDERS) <= set(c)
    for name, (lo, hi, step, label, unit) in SLIDERS.items():
        assert unit in c[name].description
    solves = ex.n_solves
    png = ex._image.value
    c["t"].value = 2.5
    assert ex.n_solves == solves and ex.readouts["t"] == pytest.approx(2.5)
    assert ex._image.value != png
    c["phi_amp"].value = 10.0                              # degrees on the slider
    assert ex.params["phi_amp"] == pytest.approx(math.radians(10.0))
    assert ex.n_solves == solves + 1
    c["duration"].value = 1.0                              # the cursor follows the new duration
    assert c["t"].max == 1.0 and ex.params["t"] <= 1.0
    c["m2"].value = 0.0
    assert "m2 must be &gt; 0" in ex._message.value       # HTML-escaped
    assert c["m2"].value == 0.75 and ex.params["m2"] == 0.75   # refused: the slider goes back
    ex.update(m2=0.5, y_amp=0.04)                          # code -> sliders
    assert c["m2"].value == 0.5 and c["y_amp"].value == 0.04
    assert "feasible" in ex._message.value
    ex.update(x_amp=0.2)                                   # beyond the slider: the slider clips,
    c["t"].value = 0.5                                     # but moving another one keeps x* = 0.2
    assert ex.params["x_amp"] == 0.2 and c["x_amp"].value == SLIDERS["x_amp"][1]
    bundle = ex._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle


def test_widgets_module_exports_explorer():
    import prp3lib.widgets as widgets
    assert widgets.explorer is explorer


# ----------------------------------------------------------------- drawn at the size it is shown
def _decode(png):
    from PIL import Image
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGBA"))


def test_png_is_the_canvas_pixels(ex):
    png = ex.update(t=0.8).png
    assert np.array_equal(_decode(png), np.asarray(ex.figure.canvas.buffer_rgba()))


def test_figure_is_drawn_at_page_scale_with_text_of_at_least_9_pt(ex):
    from matplotlib.text import Text
    assert ex.dpi == 96                              # 1 pt of the figure = 1 CSS pt of the page
    h, w = _decode(ex.update(t=1.0).png).shape[:2]
    assert (w, h) == (672, 460)                      # JupyterLab shows it 1:1 (see the browser test)
    ex.update(x_amp=None, y_amp=0.0, phi_amp=math.pi / 6)   # the message and the failure marks too
    sizes = {t.get_text(): t.get_fontsize() for t in ex.figure.findobj(Text)
             if t.get_visible() and t.get_text().strip()}
    assert sizes and min(sizes.values()) >= 9, {k: v for k, v in sizes.items() if v < 9}


def test_kept_frames_give_the_same_pixels_as_a_fresh_draw(ex):
    a = _decode(ex.update(y_amp=0.02, t=1.0).png)
    ex.update(y_amp=-0.03, phi_amp=0.2)             # other limits: other frames
    again = _decode(ex.update(y_amp=0.02, phi_amp=0.0, t=1.0).png)   # the first frames, kept
    assert np.array_equal(a, again)
    assert np.array_equal(again, _decode(ex.redraw()))   # everything drawn again from scratch


def test_limits_round_out_and_frame_the_data(ex):
    for key in ("p10", "f21y", "f21z"):
        lo, hi = ex.axes[key].get_ylim()
        vals = getattr(ex.dyn, key)
        assert lo < vals.min() and vals.max() < hi
        span = vals.max() - vals.min()
        assert hi - lo < 2.0 * span + 1e-9          # not a loose frame
    before = [ex.axes[k].get_ylim() for k in ("p10", "f21y", "f21z")]
    frames = [len(f) for f in ex.update(t=1.0)._frames]
    assert frames == [1, 1, 1]
    ex.update(y_amp=0.0251)                         # a nearby motion: the same limits, frames kept
    assert [ex.axes[k].get_ylim() for k in ("p10", "f21y", "f21z")] == before
    assert [len(f) for f in ex._frames] == frames


def test_the_computation_imports_no_figure_and_no_widget():
    """explorer/compute.py evaluates the parameters without matplotlib or ipywidgets (the figure
    and the widget read what it computed); the figure imports no ipywidgets."""
    import ast
    from pathlib import Path

    import prp3lib.explorer as pkg

    def imported(name):
        tree = ast.parse((Path(pkg.__file__).parent / f"{name}.py").read_text())
        found = set()
        for n in ast.walk(tree):
            if isinstance(n, ast.Import):
                found |= {a.name.split(".")[0] for a in n.names}
            elif isinstance(n, ast.ImportFrom):
                found.add("." * n.level + (n.module or "").split(".")[0])
        return found

    assert not imported("compute") & {"matplotlib", "ipywidgets", "..plotting", ".figure", ".ui"}
    assert "ipywidgets" not in imported("figure") and ".ui" not in imported("figure")
    assert "ipywidgets" in imported("ui")                  # the parser sees a lazy import
