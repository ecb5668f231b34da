r"""Interact-ready callbacks for the book's sliders, and the explorer.

The callbacks never raise: a :class:`~prp3lib.errors.PRP3Error` (a
singularity, a pose outside the strokes) or an invalid argument becomes a
short message drawn in the figure, so a reader moving a slider sees what went
wrong (which leg, at what time, why), not a traceback.

* :func:`simulation_figure` draws the actuator powers and the joint forces of
  the three legs along a motion of the paper's law, eq. (4) (chapter 9);
* :func:`simulation_interact` wires it to ipywidgets sliders, through
  :func:`live_figure`, which any chapter can use for its own live figure;
* :func:`describe_error` turns a library error into that short message;
* :func:`html_table` shows a small table of results in a notebook and in the
  static book.

ipywidgets is imported only by :func:`simulation_interact`, so that this
module (and the book's API page) needs only matplotlib. No function here
leaves a figure open in pyplot: the figures are plain
:class:`matplotlib.figure.Figure` objects (display one to see it), and the
sliders show their figure as a PNG in an :class:`ipywidgets.Image`, drawn in
their own callback, whatever matplotlib backend the notebook uses.
"""

from __future__ import annotations

import math
import re

import numpy as np

from .checks import MAX_PLOT_SAMPLES, count
from .errors import PRP3Error, SingularityError, WorkspaceError
from .robot import LEGS, Robot
from .trajectory import CosineTrajectory
from .virtual_work import inverse_dynamics

# The explorer (chapter 11) lives in its own module.
from .explorer import DPI, Explorer, explorer, first_non_finite, format_time, png_bytes  # noqa: F401
from .plotting import BOOK_WIDTH

__all__ = ["simulation_figure", "simulation_interact", "live_figure", "describe_error",
           "html_table", "SLIDER_RANGES"]

#: Slider ranges of :func:`simulation_interact`: name -> (min, max, step).
#: The orientation step is pi/120, so that phi* = pi/6 (which brings phi to the
#: type I singularity pi/3 at the end of the motion) lies on the slider; phi* below
#: about -0.53 rad, or x* = y* = 0.06 m, take a slider off its rail.
SLIDER_RANGES = {
    "x_amp": (-0.06, 0.06, 0.001),
    "y_amp": (-0.06, 0.06, 0.001),
    "phi_amp": (-23 * math.pi / 120, 23 * math.pi / 120, math.pi / 120),
    "duration": (0.5, 6.0, 0.1),
}

#: Figure sizes (inches) of :func:`simulation_figure`: three panels in a column (the book's
#: column width, so that the page shows it at the size it is drawn) or in a row.
_FIGSIZE = {"column": (BOOK_WIDTH, 8.4), "row": (12.0, 3.7)}
_MESSAGE_HEIGHT = 2.4


def _when(err):
    if getattr(err, "time", None) is not None:
        return f"t = {format_time(err.time, '.3g')} s"
    if getattr(err, "index", None) is not None:
        return f"sample {err.index}"
    return "some time"


def describe_error(err):
    """A short, readable account of a library error: what, which leg, when, why.

    Parameters
    ----------
    err : Exception
        A :class:`~prp3lib.errors.PRP3Error`, or a ``ValueError`` /
        ``TypeError`` for a malformed argument.

    Returns
    -------
    str

    Examples
    --------
    >>> from prp3lib.errors import WorkspaceError, SingularityError
    >>> describe_error(WorkspaceError("leg B: slider leaves its base edge at t = 2.29 s (sample 229): "
    ...                               "lam10 = -0.1736 m, stroke [-0.1732, 0.3464] m",
    ...                               leg="B", time=2.29, value=-0.1736, limit=(-0.1732, 0.3464)))
    'Outside the workspace: leg B at t = 2.29 s. The slider leaves its base edge (lam10 = -0.1736 m, stroke [-0.173, 0.346] m).'
    >>> describe_error(SingularityError("...", kind="type I", time=2.95))[:60]
    'Type I singularity: all three legs (A, B, C) at t = 2.95 s. '
    >>> describe_error(ValueError("duration must be > 0 s, got 0.0"))
    'Invalid input: duration must be > 0 s, got 0.0.'
    """
    if isinstance(err, WorkspaceError):
        text = str(err)
        if "slider" in text:
            what, name = "The slider leaves its base edge", "lam10"
        elif "collar" in text:
            what, name = "The collar leaves its platform edge", "lam32"
        else:
            what, name = text, None
        detail = ""
        try:
            lo, hi = err.limit
            detail = f" ({name} = {float(err.value):.4g} m, stroke [{float(lo):.3g}, {float(hi):.3g}] m)"
        except (TypeError, ValueError):      # no value or limit given, or not numbers
            pass
        if not name:
            detail = ""
        leg = f"leg {err.leg}" if err.leg else "a leg"
        return f"Outside the workspace: {leg} at {_when(err)}. {what}{detail}."
    if isinstance(err, SingularityError):
        crossed = re.search(r"between t = (\S+) s and t = (\S+) s", str(err))
        where = (f"cross it between t = {crossed[1]} s and t = {crossed[2]} s" if crossed
                 else f"at {_when(err)}")
        if err.kind == "type I":
            legs = f"leg {err.leg}" if err.leg else "all three legs (A, B, C)"
            return (f"Type I singularity: {legs} {where}. Every slider rail is parallel to "
                    "its platform edge, so the joint rates are not determined by the platform's motion.")
        if err.kind == "type II":
            legs = f"leg {err.leg}" if err.leg else "the three legs together"
            return (f"Type II singularity: {legs} {where}. The normals to the platform edges "
                    "through the collars meet in one point: the actuators cannot hold the platform.")
        return f"Singularity at {_when(err)}: {err}"
    if isinstance(err, PRP3Error):
        leg = f" (leg {err.leg})" if err.leg else ""
        return f"Not possible{leg} at {_when(err)}: {err}"
    return f"Invalid input: {str(err).rstrip('.')}."


def _new_figure(fig, layout, dpi=None):
    """(figure, created): the given figure cleared, or a new one, not managed by pyplot."""
    import matplotlib.figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    if isinstance(fig, matplotlib.figure.Figure):
        fig.clear()
        fig.set_layout_engine("constrained")
        return fig, False
    fig = matplotlib.figure.Figure(figsize=_FIGSIZE.get(layout, _FIGSIZE["column"]), dpi=dpi,
                                   layout="constrained")
    FigureCanvasAgg(fig)
    return fig, True


def _motion_title(x_amp, y_amp, phi_amp, duration):
    try:
        return (rf"$x^* = {float(x_amp):.3g}$ m, $y^* = {float(y_amp):.3g}$ m, "
                rf"$\phi^* = {float(phi_amp):.3g}$ rad, $\Delta t = {float(duration):.3g}$ s")
    except (TypeError, ValueError):
        return "motion of eq. (4)"


def _draw_message(fig, axes, text):
    from .plotting import show_message
    for ax in axes:
        ax.set_visible(False)
    over = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    over.set_axis_off()
    return show_message(over, text)


def simulation_figure(x_amp=0.0, y_amp=0.025, phi_amp=0.0, duration=3.0, robot=None, n=301, fig=None,
                      *, layout="column"):
    r"""Powers :math:`p_{10}` and joint forces :math:`f_{21y}, f_{21z}` of the three legs along a motion.

    The platform follows the paper's law, eq. (4): each of
    :math:`x_0^G, y_0^G, \phi` goes from 0 to twice its amplitude in
    ``duration`` s, starting and ending at rest. Never raises: a singularity,
    a pose outside the strokes or an invalid argument is drawn as a message.

    Parameters
    ----------
    x_amp, y_amp : float
        Amplitudes :math:`x^*, y^*` (m).
    phi_amp : float
        Amplitude :math:`\phi^*` (rad).
    duration : float
        :math:`\Delta t` (s).
    robot : Robot, optional
        Default ``Robot()`` (the paper's data).
    n : int
        Number of time samples, >= 2 and at most ``prp3lib.checks.MAX_PLOT_SAMPLES``.
    fig : matplotlib Figure, optional
        Cleared and reused; otherwise a new figure, not managed by pyplot
        (nothing piles up in ``plt.get_fignums()``; show it by displaying it).
    layout : {"column", "row"}
        Three panels stacked in a column (3 x 1, the default, readable at the
        width of a book page) or side by side (1 x 3).

    Returns
    -------
    fig : matplotlib Figure
    art : dict
        ``"axes"`` (three Axes), ``"p10"``, ``"f21y"``, ``"f21z"`` (lists of
        three Line2D, empty after an error), ``"message"`` (the Text drawn
        instead of the curves, or None), ``"dyn"`` (the
        :class:`~prp3lib.virtual_work.Dynamics`, or None).

    Notes
    -----
    Forces of eq. (23)-(25), powers :math:`p_{10} = f_{10} v_{10}`; the plots
    regenerate the paper's Fig. 3-8 for other motions.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> open_before = len(plt.get_fignums())
    >>> fig, art = simulation_figure()
    >>> [len(art[k]) for k in ("p10", "f21y", "f21z")], art["message"] is None
    ([3, 3, 3], True)
    >>> len(plt.get_fignums()) == open_before                # no pyplot figure left open
    True
    >>> fig, art = simulation_figure(phi_amp=-0.6)      # (and y* = 0.025 m)
    >>> print(art["message"].get_text())
    Outside the workspace: leg C at t = 2 s. The slider leaves
    its base edge (lam10 = -0.1739 m, stroke [-0.173, 0.346] m).
    """
    fig, created = _new_figure(fig, layout)
    axes = fig.subplots(1, 3) if layout == "row" else fig.subplots(3, 1)
    art = {"axes": list(axes), "p10": [], "f21y": [], "f21z": [], "message": None, "dyn": None}
    message = None
    try:
        with np.errstate(all="ignore"):
            robot = Robot() if robot is None else robot
            if not isinstance(robot, Robot):
                raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")
            n = count(n, "n", minimum=2, maximum=MAX_PLOT_SAMPLES)
            if layout not in _FIGSIZE:
                raise ValueError(f"layout must be 'column' or 'row', got {layout!r}")
            traj = CosineTrajectory(x_amp=x_amp, y_amp=y_amp, phi_amp=phi_amp, duration=duration)
            t = np.linspace(0.0, traj.duration, int(n))
            dyn = inverse_dynamics(robot, traj, t)
            bad = first_non_finite(dyn, ("p10", "f21y", "f21z"))
            if bad is not None:
                name, k, i = bad
                message = (f"No finite result: {name} of leg {LEGS[i]} at t = {t[k]:.3g} s "
                           "overflows (the masses, the amplitudes or the speeds are too large).")
    except (PRP3Error, ValueError, TypeError, ArithmeticError) as err:
        message = describe_error(err)
    if message is not None:
        if created:      # a message needs no room for three plots
            fig.set_size_inches(fig.get_size_inches()[0], _MESSAGE_HEIGHT)
        art["message"] = _draw_message(fig, axes, message)
        fig.suptitle(_motion_title(x_amp, y_amp, phi_amp, duration), fontsize=11)
        return fig, art
    from .plotting import plot_f21y, plot_f21z, plot_powers
    art["dyn"] = dyn
    art["p10"] = plot_powers(dyn, axes[0])
    art["f21y"] = plot_f21y(dyn, axes[1])
    art["f21z"] = plot_f21z(dyn, axes[2])
    fig.suptitle(_motion_title(x_amp, y_amp, phi_amp, duration), fontsize=11)
    return fig, art


def simulation_interact(robot=None, n=301, *, layout="column"):
    r"""Sliders for :math:`x^*, y^*, \phi^*` and :math:`\Delta t`, wired to :func:`simulation_figure`.

    Each slider, once released, draws :func:`simulation_figure` into one
    figure of the widget's own (cleared and reused, never managed by pyplot)
    and shows it as a PNG in an :class:`ipywidgets.Image`, at the size it is
    drawn. The figure thus changes with the sliders under any matplotlib
    backend (``interact``'s own capture of figures depends on the backend's
    name, which changed with matplotlib 3.11), and no figure piles up.

    Parameters
    ----------
    robot : Robot, optional
    n : int
        Time samples per motion.
    layout : {"column", "row"}
        Arrangement of the three panels (see :func:`simulation_figure`).

    Returns
    -------
    ipywidgets.VBox
        The four sliders (ranges in :data:`SLIDER_RANGES`, updated on
        release), then the ``Image`` (CSS class ``prp3-figure``); the box has
        the CSS class ``prp3-simulation``.

    Notes
    -----
    The motion law is eq. (4); the ranges reach the workspace border and the
    type I singularity (:math:`\phi^* = \pi/6`), where the figure shows a
    message instead of the curves.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> open_before = len(plt.get_fignums())
    >>> w = simulation_interact()
    >>> [c.description for c in w.children[:4]], type(w.children[4]).__name__
    (['x* (m)', 'y* (m)', 'φ* (rad)', 'Δt (s)'], 'Image')
    >>> png = w.children[4].value
    >>> w.children[2].value = 0.3                       # φ* = 0.3 rad: a new figure
    >>> w.children[4].value != png, len(plt.get_fignums()) == open_before
    (True, True)
    """
    import ipywidgets as widgets

    defaults = {"x_amp": 0.0, "y_amp": 0.025, "phi_amp": 0.0, "duration": 3.0}
    labels = {"x_amp": "x* (m)", "y_amp": "y* (m)", "phi_amp": "φ* (rad)", "duration": "Δt (s)"}
    formats = {"x_amp": ".3f", "y_amp": ".3f", "phi_amp": ".3f", "duration": ".1f"}
    sliders = {}
    for name, (lo, hi, step) in SLIDER_RANGES.items():
        sliders[name] = widgets.FloatSlider(
            value=defaults[name], min=lo, max=hi, step=step, description=labels[name],
            readout_format=formats[name], continuous_update=False,
            style={"description_width": "initial"}, layout=widgets.Layout(width="360px"))

    def draw(fig, **values):
        simulation_figure(**values, robot=robot, n=n, fig=fig, layout=layout)

    box = live_figure(draw, sliders, figsize=_FIGSIZE.get(layout, _FIGSIZE["column"]))
    box.add_class("prp3-simulation")
    return box


def live_figure(draw, controls, *, figsize=(BOOK_WIDTH, 4.5), dpi=DPI):
    r"""Controls wired to a drawing function whose figure is shown as a PNG: a live figure for any chapter.

    At every change of a control, ``draw(fig, **values)`` draws into ``fig``
    (cleared first; one figure, reused, never managed by pyplot) and the
    figure is shown as a PNG in an :class:`ipywidgets.Image`, at the size it
    is drawn. The figure follows the controls under any matplotlib backend
    (``interact`` captures figures only for the backend names it knows, and
    matplotlib 3.11 renamed the inline backend), and no figure piles up. An
    exception in ``draw`` becomes a message under the figure: the widget
    never raises and the next change draws again.

    Parameters
    ----------
    draw : callable
        ``draw(fig, **values)``, with ``values`` the controls' values by name.
    controls : dict of ipywidgets value widgets
        Name -> widget (sliders, toggles); shown in this order above the figure.
    figsize : (float, float)
        Figure size in inches.
    dpi : float
        Dots per inch (default 96: one figure point is one CSS point of the page).

    Returns
    -------
    ipywidgets.VBox
        The controls, then the ``Image`` (CSS class ``prp3-figure``), then an
        ``HTML`` message line (empty unless ``draw`` failed).

    Notes
    -----
    Beyond the paper: the book's mechanism for live figures
    (:func:`simulation_interact`, chapter 9); the explorer (chapter 11) renders
    its own figure the same way, with blitting.

    Examples
    --------
    >>> import ipywidgets as widgets
    >>> def draw(fig, k):
    ...     fig.subplots().plot([0, 1], [0, k])
    >>> box = live_figure(draw, {"k": widgets.FloatSlider(value=1.0, min=0.0, max=2.0)})
    >>> png = box.children[1].value
    >>> box.children[0].value = 2.0
    >>> box.children[1].value != png, box.children[2].value
    (True, '')
    """
    import ipywidgets as widgets
    import matplotlib.figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = matplotlib.figure.Figure(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    width, _ = fig.canvas.get_width_height(physical=True)
    image = widgets.Image(format="png", layout=widgets.Layout(width=f"{width}px", max_width="100%",
                                                              height="auto"))
    image.add_class("prp3-figure")
    note = widgets.HTML("")

    def _update(change=None):
        try:
            fig.clear()
            draw(fig, **{name: c.value for name, c in controls.items()})
            fig.canvas.draw()
            image.value = png_bytes(fig.canvas)
            note.value = ""
        except Exception as exc:   # noqa: BLE001  a callback's last resort: a message, not a traceback
            import html
            note.value = (f"<span style='color:#B00020'>The figure could not be drawn: "
                          f"{html.escape(type(exc).__name__)}: {html.escape(str(exc))}</span>")

    for c in controls.values():
        c.observe(_update, names="value")
    _update()
    return widgets.VBox([*controls.values(), image, note])


def html_table(header, rows, *, align=None):
    r"""A small HTML table for a notebook cell (it renders in JupyterLab and in the static book).

    Parameters
    ----------
    header : sequence of str
        Column titles.
    rows : sequence of sequences
        Cell values; floats are shown as given (format them before).
    align : sequence of {"left", "center", "right"}, optional
        One per column; default left for the first column, right for the others.

    Returns
    -------
    IPython.display.HTML

    Examples
    --------
    >>> t = html_table(["leg", "peak (W)"], [["A", "0.921"]])
    >>> "<td style=\"text-align: right\">0.921</td>" in t.data
    True
    """
    import html

    from IPython.display import HTML

    header = [str(h) for h in header]
    if align is None:
        align = ["left"] + ["right"] * (len(header) - 1)
    if len(align) != len(header):
        raise ValueError(f"align needs {len(header)} entries, got {len(align)}")

    def cells(values, tag):
        return "".join(f'<{tag} style="text-align: {a}">{html.escape(str(v))}</{tag}>'
                       for v, a in zip(values, align))

    body = "".join(f"<tr>{cells(r, 'td')}</tr>" for r in rows)
    return HTML(f'<table class="table"><thead><tr>{cells(header, "th")}</tr></thead>'
                f"<tbody>{body}</tbody></table>")
