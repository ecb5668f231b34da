r"""The explorer: one view of the robot, its actuator powers and joint forces, with sliders.

:class:`Explorer` holds a matplotlib figure (Agg canvas, not managed by
pyplot) with four axes: the robot at time :math:`t` with the path of its
platform centre G, and the time histories of the actuator powers
:math:`p_{10}^i`, the joint forces :math:`f_{21y}^i` and :math:`f_{21z}^i`,
each with a vertical cursor at :math:`t`. Numeric readouts at :math:`t`
(:math:`\lambda_{10}, v_{10}, f_{10}, p_{10}, f_{21y}, f_{21z}` for each leg)
come as a dict and as an HTML table.

:meth:`Explorer.update` is plain Python: the tests and the benchmark call it
without a browser. It works incrementally:

* the motion and the dynamics are solved only when a parameter other than the
  time cursor changes (the last :class:`~prp3lib.virtual_work.Dynamics` is
  cached), and the time cursor snaps to the nearest time sample;
* the artists drawn once at construction get new data (``set_data``,
  ``set_xy``, :func:`~prp3lib.plotting.update_robot`); the figure is never
  rebuilt;
* the figure is then rendered by the Agg canvas into a PNG that an
  :class:`ipywidgets.Image` shows (:attr:`Explorer.widget`), at the size it
  is drawn: 672 px wide at 96 dpi, so that one point of the figure is one
  CSS point of the page and its smallest text (9 pt) reads at 9 pt.

A motion that meets a singularity or leaves the workspace does not raise: the
first failing sample is found, the message names the leg (or all legs, for a
singularity) and the reason, the valid part of the path and of the curves is
drawn, and red marks show where the motion fails.

A value the explorer cannot use is refused, with a message, and the previous
value is kept (its slider goes back): a value that is not a finite real
number (``None``, ``"0.1"``, NaN), an unknown law, or one that makes the robot
or the motion invalid (a zero mass, a duration of 0 or ``1e-320`` s, an
amplitude of ``1e308`` m whose motion is not finite, a mass of ``1e308`` kg
whose forces are not finite). So a bad value never stays in
``Explorer.params`` and never spoils a later update.

:func:`explorer` is the notebook entry point (``prp3lib.widgets.explorer``).
"""

from __future__ import annotations

import html
import math
import struct
import textwrap
import time
import zlib

import numpy as np

from .checks import MAX_PLOT_SAMPLES, count
from .errors import PRP3Error, SingularityError, WorkspaceError
from .kinematics import inverse_kinematics
from .plotting import LEG_COLORS, draw_robot, plot_legs, update_robot
from .robot import LEGS, Robot
from .trajectory import CosineTrajectory, QuinticTrajectory
from .virtual_work import inverse_dynamics

__all__ = ["Explorer", "explorer", "DEFAULTS", "SLIDERS", "LAWS"]

#: Motion laws offered by the explorer.
LAWS = {"cosine": CosineTrajectory, "quintic": QuinticTrajectory}

#: Default parameters: the paper's first application (y* = 0.025 m, 3 s) and
#: the default robot. ``phi_amp`` is in rad, ``t`` the time cursor in s.
DEFAULTS = dict(x_amp=0.0, y_amp=0.025, phi_amp=0.0, duration=3.0,
                m1=1.0, m2=0.75, m3=3.0, J2=6.25e-4, J3=0.0675, t=1.5, law="cosine")

#: Slider ranges ``name: (min, max, step, label, unit)``, in SI units except
#: the orientation slider, which shows degrees (``update`` takes radians).
#: The masses start at 0 on purpose: a zero mass is refused by :class:`Robot`
#: and the explorer refuses it, says why and puts the slider back.
SLIDERS = {
    "x_amp": (-0.1, 0.1, 0.0025, "x*", "m"),
    "y_amp": (-0.1, 0.1, 0.0025, "y*", "m"),
    "phi_amp": (-40.0, 40.0, 1.0, "\u03c6*", "deg"),
    "duration": (0.5, 10.0, 0.1, "\u0394t", "s"),
    "m1": (0.0, 5.0, 0.05, "m1", "kg"),
    "m2": (0.0, 5.0, 0.05, "m2", "kg"),
    "m3": (0.0, 10.0, 0.1, "m3", "kg"),
    "J2": (0.0, 0.005, 0.000125, "J2", "kg m\u00b2"),
    "J3": (0.0, 0.3, 0.0025, "J3", "kg m\u00b2"),
    "t": (0.0, 3.0, 0.01, "t", "s"),
}

_FORMATS = {"x_amp": ".4f", "y_amp": ".4f", "phi_amp": ".0f", "duration": ".1f",
            "J2": ".6f", "J3": ".4f"}
_ROBOT_KEYS = ("m1", "m2", "m3", "J2", "J3")
_MOTION_KEYS = ("x_amp", "y_amp", "phi_amp", "duration", "law")
_SOLVE_KEYS = _ROBOT_KEYS + _MOTION_KEYS
#: Units of the parameters of ``update`` (the orientation in rad, unlike its slider).
_UNITS = dict({name: spec[4] for name, spec in SLIDERS.items()}, phi_amp="rad")
_QUANTITIES = (("p10", "p_{10}", "W"), ("f21y", "f_{21y}", "N"), ("f21z", "f_{21z}", "N"))
#: Readout columns: (key, HTML header, unit, format).
_READOUTS = (("lam10", "\u03bb<sub>10</sub>", "m", "{:+.4f}"),
             ("v10", "v<sub>10</sub>", "m/s", "{:+.4f}"),
             ("f10", "f<sub>10</sub>", "N", "{:+.3f}"),
             ("p10", "p<sub>10</sub>", "W", "{:+.4f}"),
             ("f21y", "f<sub>21y</sub>", "N", "{:+.3f}"),
             ("f21z", "f<sub>21z</sub>", "N", "{:+.3f}"))
_RED = "#B00020"
#: Figure size (inches) and resolution: 672 x 460 px, one figure point = one CSS point.
FIGSIZE = (7.0, 4.8)
DPI = 96
_MIN_FONT = 9      # pt: the smallest text of the figure
_BAND_X0 = 0.515   # figure fraction: the frames of the time axes lie right of it
_FORCE_NAMES = ("f10", "p10", "f21y", "f21z")


def format_time(value, fmt=".2f"):
    """``value`` formatted as a time in s, or as given when it is not a number.

    Errors raised outside prp3lib may carry any ``time``; a message about them
    must not fail in turn.

    Examples
    --------
    >>> format_time(2.954), format_time(1.0, ".3g"), format_time("soon")
    ('2.95', '1', 'soon')
    """
    try:
        return format(float(value), fmt)
    except (TypeError, ValueError, OverflowError):
        return str(value)


def first_non_finite(dyn, names=_FORCE_NAMES):
    """``(name, sample, leg index)`` of the first non-finite value among ``dyn``'s outputs, or None.

    Used by the widgets to refuse, with a message, a robot whose forces
    overflow (a mass of 1e308 kg, say) rather than to show ``inf``.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> first_non_finite(SimpleNamespace(f10=np.array([[1.0, 2.0, 3.0], [1.0, np.inf, 3.0]])), ["f10"])
    ('f10', 1, 1)
    """
    for name in names:
        bad = ~np.isfinite(np.asarray(getattr(dyn, name), dtype=float))
        if bad.any():
            k, i = np.argwhere(bad)[0]
            return name, int(k), int(i)
    return None


def _chunk(tag, data):
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))


def png_bytes(canvas):
    r"""The Agg canvas's pixels as PNG bytes (RGBA, no filter, zlib level 1).

    About twice as fast as PIL's encoder at its fastest setting for the
    explorer's figure (its rows need no filter: most are white).

    Examples
    --------
    >>> from matplotlib.backends.backend_agg import FigureCanvasAgg
    >>> from matplotlib.figure import Figure
    >>> canvas = FigureCanvasAgg(Figure(figsize=(1, 0.5), dpi=20))
    >>> canvas.draw()
    >>> png = png_bytes(canvas)
    >>> png[:8], struct.unpack(">II", png[16:24])
    (b'\x89PNG\r\n\x1a\n', (20, 10))
    """
    rgba = np.asarray(canvas.buffer_rgba())
    h, w = rgba.shape[:2]
    rows = np.empty((h, 1 + 4 * w), dtype=np.uint8)
    rows[:, 0] = 0                                  # filter type 0 (none) on every row
    rows[:, 1:] = rgba.reshape(h, 4 * w)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
            + _chunk(b"IDAT", zlib.compress(rows.tobytes(), 1)) + _chunk(b"IEND", b""))


def _real(value):
    """``value`` as a finite float, or None if it is not a finite real number (booleans refused)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        return None
    try:
        v = float(value)
    except OverflowError:          # an int beyond the float range
        return None
    return v if math.isfinite(v) else None


def _describe(err, *, short=False):
    """A readable sentence for a :class:`~prp3lib.errors.PRP3Error`: which leg, why, and when.

    Parameters
    ----------
    err : PRP3Error
    short : bool
        One line for the figure (kind, leg, time) instead of the full reason.

    Examples
    --------
    >>> from prp3lib.errors import WorkspaceError
    >>> err = WorkspaceError("leg B: slider leaves its base edge at t = 1.38 s (sample 138): "
    ...                      "lam10 = -0.1749 m, stroke [-0.1732, 0.3464] m", leg="B", time=1.38, index=138)
    >>> _describe(err)
    'Workspace exit, leg B: slider leaves its base edge at t = 1.38 s (sample 138): lam10 = -0.1749 m, stroke [-0.1732, 0.3464] m.'
    >>> _describe(err, short=True)
    'Workspace exit, leg B: slider leaves its base edge at t = 1.38 s'
    """
    text = str(err).strip().rstrip(".")
    when = f" at t = {format_time(err.time)} s" if getattr(err, "time", None) is not None else ""
    if isinstance(err, SingularityError):
        kind = getattr(err, "kind", None) or "singular configuration"
        who = f"leg {err.leg}" if err.leg else "all legs"
        head = f"{kind[0].upper()}{kind[1:]} singularity ({who})"
        if short:
            return head + when
        prefix = f"{kind} singularity".lower()
        if text.lower().startswith(prefix):
            text = text[len(prefix):].lstrip(" :")
        return f"{head} {text}."
    if isinstance(err, WorkspaceError):
        if short:
            reason = text.split(" at t =")[0].split(" at sample")[0]
            if err.leg and not reason.startswith("leg"):
                reason = f"leg {err.leg}: {reason}"
            return f"Workspace exit, {reason}{when}"
        return f"Workspace exit, {text}."
    who = f"leg {err.leg}: " if getattr(err, "leg", None) else ""
    if short:
        return f"{type(err).__name__}, {who}{text[:60]}"
    return f"{type(err).__name__}, {who}{text}."


class _Solution:
    """What one parameter set gives: the motion, its valid part and its failure, if any."""

    __slots__ = ("robot", "traj", "t", "q", "kin", "dyn", "n_valid", "error", "later", "invalid")

    def __init__(self):
        self.robot = self.traj = self.t = self.q = self.kin = self.dyn = None
        self.later = []         # failures further along the motion
        self.n_valid = 0
        self.error = None       # the first PRP3Error along the motion
        self.invalid = None     # message of a ValueError/TypeError from Robot or the trajectory


class Explorer:
    r"""Robot drawing, time histories and readouts that follow a set of parameters.

    Parameters
    ----------
    robot : Robot, optional
        The robot whose geometry (``l0``) and gravity are used; the masses and
        inertias start from it and follow the sliders. Default ``Robot()``.
    n : int
        Number of time samples over the motion (default 301), at most
        ``prp3lib.checks.MAX_PLOT_SAMPLES``.
    dpi : float
        Resolution of the PNG shown by the widget, in [10, 600] (default 96,
        at which JupyterLab shows the figure at the size it is drawn).
    **params
        Initial values of the parameters of :meth:`update` (default
        :data:`DEFAULTS`, with the robot's masses and inertias).

    Raises
    ------
    TypeError, ValueError
        For a bad ``robot``, ``n`` or ``dpi``, an unknown parameter, or an
        initial value that :meth:`update` would refuse (there is no earlier
        value to keep): construction is code, not a slider.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure (a plain figure: display it for a static view).
    axes : dict
        ``robot``, ``p10``, ``f21y``, ``f21z`` axes.
    params : dict
        The current parameters.
    dyn : Dynamics or None
        The cached dynamics of the valid part of the motion.
    error : PRP3Error or None
        The first failure along the motion (a singularity, a stroke limit).
    message : str
        Empty when all is well, else what went wrong (also drawn in the figure).
    refused : str
        What the last update refused and why (empty if nothing); it starts
        ``message``.
    readouts : dict
        ``t`` (s), ``index`` and, for each leg, ``lam10`` (m), ``v10`` (m/s),
        ``f10`` (N), ``p10`` (W), ``f21y``, ``f21z`` (N) as arrays of 3
        (NaN where undefined).
    n_solves : int
        How many times the motion and dynamics were solved (the cache at work).
    png : bytes
        The last PNG rendered (empty until the first render).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> ex = Explorer()
    >>> ex.message
    ''
    >>> ex.update(t=0.75).readouts["t"], ex.n_solves         # the cursor alone: no new solve
    (0.75, 1)
    >>> ex.update(y_amp=0.0, phi_amp=np.pi / 6).error.kind    # phi reaches pi/3 at the end
    'type II'
    >>> ex.message[:60]
    'Type II singularity (all legs) at t = 2.94 s (sample 294): n'
    >>> "type I singularity (all legs) at t = 2.95 s" in ex.message
    True
    """

    def __init__(self, robot=None, *, n=301, dpi=DPI, **params):
        if robot is None:
            robot = Robot()
        if not isinstance(robot, Robot):
            raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")
        n = count(n, "n", "Explorer", minimum=2, maximum=MAX_PLOT_SAMPLES)
        d = _real(dpi)
        if d is None or not 10.0 <= d <= 600.0:
            raise ValueError(f"dpi must be a number of dots per inch in [10, 600], got {dpi!r}")
        self.base_robot = robot
        self.n = int(n)
        self.dpi = d
        start = dict(DEFAULTS, m1=robot.m1, m2=robot.m2, m3=robot.m3, J2=robot.J2, J3=robot.J3)
        self._check_keys(params)
        values, refused = _accept(params, start)
        if refused:
            raise ValueError("invalid initial parameter: " + " ".join(refused))
        start.update(values)
        self.params = start
        self.dyn = None
        self.kin = None
        self.error = None
        self.message = ""
        self.short_message = ""
        self.refused = ""
        self.readouts = {}
        self.index = 0
        self.n_solves = 0
        self.png = b""
        self.last_update_ms = {}
        self._key = None
        self._sol = None
        self._sol_message = self._sol_short = ""
        self._widget = None
        self._controls = {}
        self._syncing = False
        self._build_figure()
        self.update(render=False)
        if self._sol.invalid:           # no earlier parameters to fall back on
            raise ValueError(f"invalid initial parameters: {self._sol.invalid}")

    # ------------------------------------------------------------------ figure
    def _build_figure(self):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        from matplotlib.lines import Line2D

        fig = Figure(figsize=FIGSIZE, dpi=self.dpi)
        FigureCanvasAgg(fig)
        self.figure = fig
        w_in, h_in = FIGSIZE
        side = 0.42                                   # the robot axes: square, 0.42 of the width
        ax_r = fig.add_axes((0.085, 0.935 - side * w_in / h_in, side, side * w_in / h_in))
        axes = {"robot": ax_r}
        h, gap, bottom = 0.235, 0.035, 0.10
        for j, (key, _, _) in enumerate(_QUANTITIES):
            y0 = bottom + (2 - j) * (h + gap)
            axes[key] = fig.add_axes((0.63, y0, 0.35, h), sharex=axes.get("p10"))
        self.axes = axes
        robot = self.base_robot
        # robot, with the planned path (dotted) and its valid part (solid)
        self.art = draw_robot(robot, (0.0, 0.0, 0.0), ax_r, labels=False, frames=True,
                              path=np.zeros((2, 1)))
        off = 0.07 * robot.l0
        for i, name in enumerate(LEGS):
            b = robot.r00[i]
            ax_r.text(*(b + off * b / np.linalg.norm(b)), f"${name}_0$", ha="center", va="center",
                      color=LEG_COLORS[i])
        (self._planned,) = ax_r.plot([], [], ":", color="0.55", lw=1.0, zorder=2, label="planned path")
        self.art["path"].set_label("path of $G$")
        (self._fail_pose,) = ax_r.plot([], [], "X", color=_RED, ms=11, mec="white", zorder=7,
                                       label="failure")
        self._stamp = ax_r.text(0.02, 0.02, "", transform=ax_r.transAxes, va="bottom", ha="left")
        self._fig_msg = ax_r.text(0.5, 0.985, "", transform=ax_r.transAxes, ha="center", va="top",
                                  fontsize=_MIN_FONT, color=_RED, zorder=10, visible=False,
                                  bbox=dict(boxstyle="round", fc="#FFF4F4", ec=_RED))
        ax_r.text(0.5, 1.01, "Robot at time $t$", transform=ax_r.transAxes, ha="center", va="bottom",
                  fontsize=10)
        # the legends live in the figure, drawn once with the fixed parts (below the robot)
        handles = [self._planned, self.art["path"], self._fail_pose]
        fig.legend(handles=handles, labels=[a.get_label() for a in handles], loc="lower left",
                   bbox_to_anchor=(0.0, 0.0), ncols=1, fontsize=_MIN_FONT, frameon=False)
        styles = ("-", "--", "-.")
        legs = [Line2D([], [], ls=styles[i], color=LEG_COLORS[i], lw=2) for i in range(3)]
        fig.legend(handles=legs, labels=[f"leg {name}" for name in LEGS], loc="lower left",
                   bbox_to_anchor=(0.32, 0.0), ncols=1, fontsize=_MIN_FONT, frameon=False)
        # time histories; their y labels are figure texts too (fixed, drawn once)
        self.lines, self.cursors, self.fail_lines, self.dots = {}, {}, {}, {}
        for key, sym, unit in _QUANTITIES:
            ax = axes[key]
            self.lines[key] = plot_legs(np.zeros(0), np.zeros((0, 3)), ax, symbol=sym, unit=unit)
            ax.get_legend().remove()
            box = ax.get_position()
            fig.text(0.54, box.y0 + 0.5 * box.height, ax.get_ylabel(), rotation=90,
                     ha="center", va="center", fontsize=10)
            ax.set_ylabel("")
            ax.tick_params(labelsize=_MIN_FONT)
            self.cursors[key] = ax.axvline(0.0, color="k", lw=1.0, alpha=0.7)
            self.fail_lines[key] = ax.axvline(0.0, color=_RED, lw=1.5, ls="--", visible=False)
            self.dots[key] = ax.scatter([0.0] * 3, [0.0] * 3, s=22, c=list(LEG_COLORS),
                                        zorder=5, edgecolors="k", linewidths=0.5)
            if key != "f21z":
                ax.tick_params(labelbottom=False)
                ax.set_xlabel("")
        ax_r.tick_params(labelsize=_MIN_FONT)
        self._time_title = axes["p10"].text(1.0, 1.04, "", transform=axes["p10"].transAxes,
                                            ha="right", va="bottom", fontsize=_MIN_FONT)
        # the curves: drawn on the frames of the time axes after each solve (see render_png)
        self._data_artists = [*(ln for key, _, _ in _QUANTITIES for ln in self.lines[key]),
                              *self.fail_lines.values(), self._time_title]
        for artist in self._data_artists:
            artist.set_animated(True)
        # the moving artists: skipped by canvas.draw(), drawn on top by render_png
        art = self.art
        self._animated = [self._planned, art["path"], art["platform"], *art["sliders"],
                          *art["collars"], art["G"], self._fail_pose, self._stamp, self._fig_msg]
        for key, _, _ in _QUANTITIES:
            self._animated += [self.cursors[key], self.dots[key]]
        self._animated.sort(key=lambda a: a.get_zorder())   # stable: the drawing order of draw()
        for artist in self._animated:
            artist.set_animated(True)
        self._bg_base = self._bg_full = self._bg_size = None
        self._frames, self._bands = [], []

    # ------------------------------------------------------------------ update
    @staticmethod
    def _check_keys(params):
        unknown = set(params) - set(DEFAULTS)
        if unknown:
            raise TypeError(f"unknown explorer parameter(s): {', '.join(sorted(unknown))}; "
                            f"known: {', '.join(DEFAULTS)}")

    def update(self, *, render=True, **params):
        """Set some parameters and refresh the view; never raises for a parameter's value.

        A value that cannot be used (see the module's notes) is refused: the
        previous value is kept, and ``refused`` and ``message`` say
        which value and why, until the next update.

        Parameters
        ----------
        render : bool
            Also render the PNG shown by the widget (default True).
        **params
            Any of ``x_amp``, ``y_amp`` (m), ``phi_amp`` (rad), ``duration``
            (s), ``law`` (``"cosine"`` or ``"quintic"``), ``m1``, ``m2``,
            ``m3`` (kg), ``J2``, ``J3`` (kg m^2), ``t`` (s, the time cursor).

        Returns
        -------
        Explorer
            ``self``, so that calls chain.

        Raises
        ------
        TypeError
            For an unknown parameter name (a programming error, not a value).

        Examples
        --------
        >>> import matplotlib
        >>> matplotlib.use("Agg")
        >>> ex = Explorer()
        >>> print(ex.update(x_amp=None).refused)
        Refused x_amp = None: not a finite real number. Kept x_amp = 0 m.
        >>> ex.update(m1=1e308).params["m1"], ex.refused[:49]
        (1.0, 'Refused m1 = 1e+308 kg: the robot is not valid (R')
        >>> ex.update(y_amp=0.03).message, ex.params["y_amp"]     # nothing stays behind
        ('', 0.03)
        """
        self._check_keys(params)
        t0 = time.perf_counter()
        with np.errstate(all="ignore"):
            values, refused = _accept(params, self.params)
            old = dict(self.params)
            self.params.update(values)
            self._clamp_cursor()
            key = tuple(self.params[k] for k in _SOLVE_KEYS)
            solved = key != self._key
            if solved:
                sol = self._solve()
                if sol.invalid and self._sol is not None:
                    # refuse the values that make the robot or the motion invalid; keep the last valid ones
                    changed = [k for k in _SOLVE_KEYS if self.params[k] != old[k]]
                    refused.append(f"Refused {_assignments(changed, self.params)}: {sol.invalid}. "
                                   f"Kept {_assignments(changed, old)}.")
                    self.params = dict(old, **{k: v for k, v in values.items() if k not in changed})
                    self._clamp_cursor()
                    solved = False
                else:
                    self._sol, self._key = sol, key
                    self._apply_solution()
                    self._bg_full = None
            self.refused = " ".join(refused)
            self._apply_messages()
            self._apply_cursor()
            t1 = time.perf_counter()
            if render:
                self.png = self.render_png()
        t2 = time.perf_counter()
        self.last_update_ms = dict(solve=solved, compute=1e3 * (t1 - t0), render=1e3 * (t2 - t1),
                                   total=1e3 * (t2 - t0))
        if self._widget is not None:
            self._sync_widget()
        return self

    def _clamp_cursor(self):
        """Keep the time cursor on the motion: 0 <= t <= duration."""
        d, tc = self.params["duration"], self.params["t"]
        if d > 0:
            self.params["t"] = min(max(tc, 0.0), d)

    def _solve(self):
        """Robot, motion, kinematics and dynamics for the current parameters (errors caught).

        A :class:`~prp3lib.errors.PRP3Error` along the motion (a singularity,
        a stroke) is kept in ``error`` with the valid part before it; a robot
        or a motion that is not valid, or forces that are not finite, set
        ``invalid`` (the reason, a phrase).
        """
        p = self.params
        sol = _Solution()
        self.n_solves += 1
        try:
            sol.robot = self.base_robot.replace(**{k: p[k] for k in _ROBOT_KEYS})
        except (ValueError, TypeError, ArithmeticError) as exc:
            sol.invalid = f"the robot is not valid ({_phrase(exc)})"
            return sol
        try:
            traj = LAWS[p["law"]](x_amp=p["x_amp"], y_amp=p["y_amp"], phi_amp=p["phi_amp"],
                                  duration=p["duration"])
            t = np.linspace(0.0, traj.duration, self.n)
            q = traj.evaluate(t)[0]
            if not (np.isfinite(t).all() and t[-1] > 0.0 and np.isfinite(q).all()):
                raise ValueError("its time samples or poses are not finite")
        except (ValueError, TypeError, ArithmeticError) as exc:
            sol.invalid = f"the motion is not valid ({_phrase(exc)})"
            return sol
        sol.traj, sol.t, sol.q = traj, t, q
        try:
            try:
                sol.kin = inverse_kinematics(sol.robot, traj, t)
            except PRP3Error as exc:
                sol.error, sol.kin, sol.later = self._first_failure(sol.robot, traj, t, exc)
            sol.n_valid = sol.kin.t.shape[0] if sol.kin is not None else 0
            if sol.kin is not None:
                sol.dyn = inverse_dynamics(sol.robot, traj, sol.kin.t, kin=sol.kin)
                bad = first_non_finite(sol.dyn)
                if bad is not None:
                    name, k, i = bad
                    raise ArithmeticError(f"{name} of leg {LEGS[i]} at t = {format_time(sol.kin.t[k])} s")
        except ArithmeticError as exc:
            sol.invalid = f"the forces are not finite ({exc})"
        except (PRP3Error, ValueError, TypeError) as exc:
            sol.invalid = f"the dynamics cannot be computed ({_phrase(exc)})"
        return sol

    @staticmethod
    def _first_failure(robot, traj, t, err):
        """The earliest failure, the kinematics before it, and the later failures.

        The library reports the earliest sample at which any check fails, and
        keeps the failures at later samples in ``err.later``; the samples
        before the reported one are solved again for the curves up to it.

        Returns
        -------
        err : PRP3Error
            The earliest failure.
        kin : Kinematics or None
            The kinematics of the samples before it (None if there is none).
        later : list of PRP3Error
            The failures further along the motion.
        """
        later = list(getattr(err, "later", ()) or ())
        k = err.index if err.index is not None else 0
        if k <= 0:
            return err, None, later
        try:
            return err, inverse_kinematics(robot, traj, t[:k]), later
        except PRP3Error:                # cannot happen: the samples before the earliest pass
            return err, None, later

    def _apply_solution(self):
        """New data into the existing artists after a solve."""
        sol = self._sol
        self.dyn, self.kin, self.error = sol.dyn, sol.kin, sol.error
        msgs, short = [], []
        if sol.invalid:                  # only at construction: later, invalid values are refused
            msgs.append(f"Invalid parameters: {sol.invalid}.")
            short.append(msgs[-1])
        if sol.error is not None:
            msgs.append(_describe(sol.error))
            short.append(_describe(sol.error, short=True))
            if sol.later:
                msgs.append("Further along: " + "; ".join(
                    _lower_first(_describe(e, short=True)) for e in sorted(sol.later, key=_index)) + ".")
            msgs.append("The path and the curves stop there (red marks).")
        self._sol_message = " ".join(msgs)
        self._sol_short = " ".join(short)
        ax_r = self.axes["robot"]
        if sol.robot is not None:
            self.art["robot"] = sol.robot
        if sol.q is not None:
            nv = sol.n_valid
            self._planned.set_data(sol.q[0], sol.q[1])
            self.art["path"].set_data(sol.q[0, :nv], sol.q[1, :nv])
        else:
            self._planned.set_data([], [])
            self.art["path"].set_data([], [])
        err = sol.error
        if err is not None and err.index is not None and sol.q is not None:
            k = int(err.index)
            self._fail_pose.set_data([sol.q[0, k]], [sol.q[1, k]])
            for line in self.fail_lines.values():
                line.set_xdata([sol.t[k], sol.t[k]])
                line.set_visible(True)
        else:
            self._fail_pose.set_data([], [])
            for line in self.fail_lines.values():
                line.set_visible(False)
        duration = sol.traj.duration if sol.traj is not None else self.params.get("duration", 1.0)
        if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
            duration = 1.0
        for key, _, _ in _QUANTITIES:
            ax = self.axes[key]
            if sol.dyn is not None:
                tt, vals = sol.dyn.kin.t, getattr(sol.dyn, key)
            else:
                tt, vals = np.zeros(0), np.zeros((0, 3))
            for i, line in enumerate(self.lines[key]):
                line.set_data(tt, vals[:, i])
            ax.set_xlim(0.0, duration)
            ax.set_ylim(*_limits(vals))
        if sol.error is not None:
            self._time_title.set_text(f"Valid up to t = {sol.t[sol.n_valid - 1]:.2f} s"
                                      if sol.n_valid else "No valid sample")
            self._time_title.set_color(_RED)
        elif sol.dyn is None:
            self._time_title.set_text("No dynamics for these parameters")
            self._time_title.set_color(_RED)
        else:
            i = int(np.argmax(np.abs(sol.dyn.f10).max(axis=0)))
            self._time_title.set_text(f"{_law_name(sol.traj)} law; largest "
                                      f"|f\u2081\u2080| = {np.abs(sol.dyn.f10).max():.2f} N (leg {LEGS[i]})")
            self._time_title.set_color("k")
        ax_r.figure.stale = True

    def _apply_messages(self):
        """The message of this update: what was refused, then what the motion meets."""
        self.message = " ".join(m for m in (self.refused, self._sol_message) if m)
        self.short_message = " ".join(m for m in (self.refused, self._sol_short) if m)
        if self.short_message:
            self._fig_msg.set_text("\n".join(textwrap.wrap(self.short_message, 50)[:5]))
            self._fig_msg.set_visible(True)
        else:
            self._fig_msg.set_visible(False)

    def _apply_cursor(self):
        """Move the robot, the cursors, the dots and the readouts to the time cursor."""
        sol = self._sol
        nan3 = np.full(3, np.nan)
        ro = {"t": float("nan"), "index": None, "requested_t": self.params["t"], "note": ""}
        for key, *_ in _READOUTS:
            ro[key] = nan3.copy()
        if sol.t is None:
            self.index = None
            self.readouts = ro
            self._stamp.set_text("")
            return
        try:
            t_req = float(self.params["t"])
        except (TypeError, ValueError):
            t_req = 0.0
        if not math.isfinite(t_req):
            t_req = 0.0
        n = sol.t.shape[0]
        k = int(round(min(max(t_req, 0.0), sol.t[-1]) / sol.t[-1] * (n - 1)))
        if sol.n_valid == 0:
            shown = None
        else:
            shown = min(k, sol.n_valid - 1)
            if shown < k:
                ro["note"] = (f"The cursor (t = {sol.t[k]:.2f} s) is past the failure; "
                              f"showing the last valid sample.")
        self.index = shown
        if shown is None:
            self.readouts = ro
            self._stamp.set_text("no valid pose")
            return
        tk = float(sol.t[shown])
        update_robot(self.art, sol.q[:, shown])
        self._stamp.set_text(f"t = {tk:.2f} s")      # no mathtext: a new string at every move
        ro["t"], ro["index"] = tk, shown
        ro["lam10"] = sol.kin.lam10[shown].copy()
        ro["v10"] = sol.kin.v10[shown].copy()
        for key, _, _ in _QUANTITIES:
            self.cursors[key].set_xdata([tk, tk])
        if sol.dyn is not None:
            for key in ("f10", "p10", "f21y", "f21z"):
                ro[key] = getattr(sol.dyn, key)[shown].copy()
            for key, _, _ in _QUANTITIES:
                self.dots[key].set_offsets(np.column_stack([np.full(3, tk), ro[key]]))
                self.dots[key].set_visible(True)
        else:
            for key, _, _ in _QUANTITIES:
                self.dots[key].set_visible(False)
        self.readouts = ro

    # ------------------------------------------------------------------ output
    def render_png(self):
        """Draw the figure with the Agg canvas and return it as PNG bytes.

        Blitting keeps it cheap, in three layers:

        * the fixed parts (the robot's base and axes, the legends, the labels)
          are drawn once;
        * the frame of each time axes (its ticks, tick labels and grid, in a
          horizontal band of the figure) is drawn once per set of axis limits
          and kept (up to 32 per axes): the limits are rounded out to a step, so
          that a new motion often finds its frames already drawn; the curves,
          the failure lines and the title are drawn on the frames after each
          solve;
        * the moving artists (the robot, the paths, the cursors, the dots,
          the message) are drawn on top at every call.
        """
        from matplotlib.transforms import Bbox

        fig = self.figure
        canvas = fig.canvas
        size = canvas.get_width_height(physical=True)
        time_axes = [self.axes[key] for key, _, _ in _QUANTITIES]
        if self._bg_base is None or self._bg_size != size:
            for ax in time_axes:
                ax.set_visible(False)
            try:
                canvas.draw()
            finally:
                for ax in time_axes:
                    ax.set_visible(True)
            self._bg_base = canvas.copy_from_bbox(fig.bbox)
            self._bg_size = size
            self._bg_full = None
            self._frames = [{} for _ in time_axes]
            w, h = size
            edges = [1.0] + [0.5 * (a.get_position().y0 + b.get_position().y1)
                             for a, b in zip(time_axes, time_axes[1:])] + [0.0]
            self._bands = [Bbox.from_extents(_BAND_X0 * w, edges[j + 1] * h, w, edges[j] * h)
                           for j in range(len(time_axes))]
        if self._bg_full is None:
            canvas.restore_region(self._bg_base)
            for ax, frames, band in zip(time_axes, self._frames, self._bands):
                key = (ax.get_xlim(), ax.get_ylim())
                frame = frames.get(key)
                if frame is None:
                    fig.draw_artist(ax)                 # skips its animated curves
                    if len(frames) >= 32:
                        frames.pop(next(iter(frames)))
                    frame = frames[key] = canvas.copy_from_bbox(band)
                else:
                    canvas.restore_region(frame)
            for artist in self._data_artists:
                if artist.get_visible():
                    fig.draw_artist(artist)
            self._bg_full = canvas.copy_from_bbox(fig.bbox)
        else:
            canvas.restore_region(self._bg_full)
        for artist in self._animated:
            if artist.get_visible():
                fig.draw_artist(artist)
        return png_bytes(canvas)

    def redraw(self):
        """Forget the cached backgrounds (after changing the figure by hand); returns a new PNG."""
        self._bg_base = self._bg_full = None
        self.png = self.render_png()
        return self.png

    def readout_html(self):
        """The readouts at the cursor as an HTML table (units in the header)."""
        ro = self.readouts
        head = "".join(f"<th style='padding:2px 8px'>{h} ({u})</th>" for _, h, u, _ in _READOUTS)
        rows = []
        for i, name in enumerate(LEGS):
            cells = []
            for key, _, _, fmt in _READOUTS:
                v = ro.get(key, np.full(3, np.nan))[i]
                cells.append("<td style='padding:2px 8px;text-align:right;font-family:monospace'>"
                             + ("\u2014" if not np.isfinite(v) else fmt.format(v)) + "</td>")
            rows.append(f"<tr><th style='color:{LEG_COLORS[i]};padding:2px 8px'>leg {name}</th>"
                        + "".join(cells) + "</tr>")
        t = ro.get("t", float("nan"))
        cap = f"Readouts at t = {t:.2f} s" if np.isfinite(t) else "Readouts: no valid sample"
        note = f"<div style='color:{_RED}'>{html.escape(ro['note'])}</div>" if ro.get("note") else ""
        return (f"<div class='prp3-readouts'><b>{cap}</b>{note}<table style='border-collapse:collapse'>"
                f"<tr><th></th>{head}</tr>{''.join(rows)}</table></div>")

    def message_html(self):
        """The message as HTML: red when something is wrong, a short green note otherwise."""
        if self.message:
            return (f"<div class='prp3-message' style='color:{_RED};border:1px solid {_RED};"
                    f"padding:4px 8px;background:#FFF4F4'>&#9888; {html.escape(self.message)}</div>")
        return ("<div class='prp3-message' style='color:#1b7a1b;padding:4px 8px'>"
                "The whole motion is feasible: no singularity, every stroke respected.</div>")

    # ------------------------------------------------------------------ widget
    @property
    def widget(self):
        """The ipywidgets container (sliders, message, figure, readouts), built on first use."""
        if self._widget is None:
            self._build_widget()
        return self._widget

    def _build_widget(self):
        import ipywidgets as W

        style = {"description_width": "70px"}
        layout = W.Layout(width="320px")
        c = {}
        for name, (lo, hi, step, label, unit) in SLIDERS.items():
            value = self._slider_value(name)
            fmt = _FORMATS.get(name, ".2f")
            c[name] = W.FloatSlider(value=value, min=lo, max=hi, step=step,
                                    description=f"{label} ({unit})", readout_format=fmt,
                                    continuous_update=(name == "t"), style=style, layout=layout)
        c["t"].max = self.params["duration"]
        c["law"] = W.ToggleButtons(options=[("cosine, eq. (4)", "cosine"), ("quintic", "quintic")],
                                   value=self.params["law"], description="law", style=style)
        for name, ctl in c.items():
            ctl.observe(self._on_change, names="value")
            ctl.add_class(f"prp3-{name}")
        self._controls = c
        self._control_names = {id(ctl): name for name, ctl in c.items()}
        if not self.png:
            self.png = self.render_png()
        w, _ = self.figure.canvas.get_width_height(physical=True)
        # shown at the size it is drawn (max-width keeps it inside a narrow page)
        self._image = W.Image(value=self.png, format="png",
                              layout=W.Layout(width=f"{w}px", max_width="100%", height="auto"))
        self._image.add_class("prp3-figure")
        self._message = W.HTML(self.message_html())
        self._readout = W.HTML(self.readout_html())
        motion = W.VBox([W.HTML("<b>Motion</b>"), c["law"], c["x_amp"], c["y_amp"], c["phi_amp"],
                         c["duration"]])
        masses = W.VBox([W.HTML("<b>Masses and inertias</b>"), c["m1"], c["m2"], c["m3"],
                         c["J2"], c["J3"]])
        cursor = W.VBox([W.HTML("<b>Time cursor</b>"), c["t"]])
        left = W.VBox([motion, masses, cursor], layout=W.Layout(min_width="330px"))
        right = W.VBox([self._message, self._image, self._readout])
        self._widget = W.HBox([left, right])
        self._widget.add_class("prp3-explorer")

    def _slider_value(self, name):
        v = self.params[name]
        return math.degrees(v) if name == "phi_amp" else float(v)

    def _on_change(self, change):
        """A control moved: update that one parameter (the others keep their exact values)."""
        if self._syncing:
            return
        name = self._control_names[id(change["owner"])]
        value = change["new"]
        if name == "phi_amp":
            value = math.radians(value)
        try:
            self.update(**{name: value})
        except Exception as exc:   # noqa: BLE001  a callback's last resort: a message, not a traceback
            self.message = f"Unexpected error, the view was not updated: {type(exc).__name__}: {exc}"
            self._message.value = self.message_html()

    def _sync_widget(self):
        """Copy the parameters into the controls (without callbacks) and show the new PNG."""
        c = self._controls
        self._syncing = True
        try:
            c["t"].max = self.params["duration"]
            for name in SLIDERS:
                v = self._slider_value(name)
                if c[name].value != v:
                    c[name].value = v
            if c["law"].value != self.params["law"] and self.params["law"] in LAWS:
                c["law"].value = self.params["law"]
        finally:
            self._syncing = False
        if self.png:
            self._image.value = self.png
        self._message.value = self.message_html()
        self._readout.value = self.readout_html()

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def __repr__(self):
        state = "ok" if not self.message else "message: " + self.message[:60]
        return f"Explorer({state})"


def _accept(params, current):
    """The usable values among ``params`` (floats, a known law) and a sentence per refused one."""
    values, refused = {}, []
    for name, v in params.items():
        if name == "law":
            if isinstance(v, str) and v in LAWS:
                values[name] = v
            else:
                refused.append(f"Unknown motion law {_show(v)} refused; choose one of "
                               f"{', '.join(map(repr, LAWS))}. Kept law = {current['law']!r}.")
            continue
        x = _real(v)
        if x is None:
            refused.append(f"Refused {name} = {_show(v)}: not a finite real number. "
                           f"Kept {_assignments([name], current)}.")
        else:
            values[name] = x
    return values, refused


def _show(value):
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _assignments(names, params):
    """``x_amp = 0.1 m, law = 'cosine'``: the named parameters with their values and units."""
    parts = []
    for name in names:
        v = params[name]
        parts.append(f"{name} = {v!r}" if name == "law" else f"{name} = {v:g} {_UNITS[name]}")
    return ", ".join(parts)


def _phrase(exc):
    """An exception's text as a phrase inside a sentence (no final full stop)."""
    return str(exc).strip().rstrip(".") or type(exc).__name__


def _law_name(traj):
    """Short name of a motion law, for titles."""
    for name, cls in LAWS.items():
        if type(traj) is cls:
            return name
    return type(traj).__name__


def _limits(vals):
    """Axis limits that frame the finite values with a margin, rounded out to a tick step.

    The step is 1, 2, 2.5 or 5 times a power of ten, at least an eighth of
    the span: nearby motions share their limits, and so their frames.

    Examples
    --------
    >>> _limits([0.0, 0.93]), _limits([-12.1, 13.4]), _limits([]), _limits([2.0, 2.0])
    ((-0.2, 1.0), (-15.0, 15.0), (-1.0, 1.0), (1.85, 2.1))
    """
    v = np.asarray(vals, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return -1.0, 1.0
    lo, hi = float(v.min()), float(v.max())
    span = hi - lo
    pad = 0.04 * span if span > 1e-9 * max(1.0, abs(hi)) else max(0.05 * abs(hi), 1e-3)
    lo, hi = lo - pad, hi + pad
    raw = (hi - lo) / 8.0
    mag = 10.0 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1.0, 2.0, 2.5, 5.0, 10.0) if m * mag >= raw)
    return (round(math.floor(lo / step) * step, 12), round(math.ceil(hi / step) * step, 12))


def explorer(robot=None, **kwargs):
    r"""The interactive explorer of the book's last chapter: sliders, robot, forces, readouts.

    Parameters
    ----------
    robot : Robot, optional
        Geometry and starting masses (default ``Robot()``).
    **kwargs
        Passed to :class:`Explorer` (``n``, ``dpi`` and initial parameters).

    Returns
    -------
    Explorer
        Displaying it (the last line of a cell) shows its ipywidgets
        container; ``.update(...)`` changes the parameters from code.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> ex = explorer(y_amp=0.03)
    >>> type(ex.widget).__name__
    'HBox'
    """
    ex = Explorer(robot, **kwargs)
    if not ex.png:
        ex.png = ex.render_png()
    return ex


def _index(err):
    return err.index if err.index is not None else -1


def _lower_first(text):
    return text[:1].lower() + text[1:]
