"""The explorer's figure: the robot at the time cursor and three time histories, drawn once
and then only given new data, rendered to PNG by blitting.

:class:`ExplorerFigure` is the part of :class:`~prp3lib.explorer.Explorer` that draws;
it reads the explorer's current :class:`~prp3lib.explorer.compute.Solution`
(``self._sol``) and parameters, and computes nothing itself.
"""

from __future__ import annotations

import math
import struct
import textwrap
import zlib

import numpy as np

from ..plotting import LEG_COLORS, draw_robot, plot_legs, update_robot
from ..robot import LEGS
from .compute import QUANTITIES, law_name, readouts_at

__all__ = ["FIGSIZE", "DPI", "RED", "MIN_FONT", "png_bytes", "limits", "ExplorerFigure"]

#: The colour of what went wrong: messages, failure marks.
RED = "#B00020"
#: Figure size (inches) and resolution: 672 x 460 px, one figure point = one CSS point.
FIGSIZE = (7.0, 4.8)
DPI = 96
MIN_FONT = 9      # pt: the smallest text of the figure
_BAND_X0 = 0.515   # figure fraction: the frames of the time axes lie right of it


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

def limits(vals):
    """Axis limits that frame the finite values with a margin, rounded out to a tick step.

    The step is 1, 2, 2.5 or 5 times a power of ten, at least an eighth of
    the span: nearby motions share their limits, and so their frames.

    Examples
    --------
    >>> limits([0.0, 0.93]), limits([-12.1, 13.4]), limits([]), limits([2.0, 2.0])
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

class ExplorerFigure:
    """The drawing half of :class:`~prp3lib.explorer.Explorer` (a base class; it holds no state of its own)."""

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
        for j, (key, _, _) in enumerate(QUANTITIES):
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
        (self._fail_pose,) = ax_r.plot([], [], "X", color=RED, ms=11, mec="white", zorder=7,
                                       label="failure")
        self._stamp = ax_r.text(0.02, 0.02, "", transform=ax_r.transAxes, va="bottom", ha="left")
        self._fig_msg = ax_r.text(0.5, 0.985, "", transform=ax_r.transAxes, ha="center", va="top",
                                  fontsize=MIN_FONT, color=RED, zorder=10, visible=False,
                                  bbox=dict(boxstyle="round", fc="#FFF4F4", ec=RED))
        ax_r.text(0.5, 1.01, "Robot at time $t$", transform=ax_r.transAxes, ha="center", va="bottom",
                  fontsize=10)
        # the legends live in the figure, drawn once with the fixed parts (below the robot)
        handles = [self._planned, self.art["path"], self._fail_pose]
        fig.legend(handles=handles, labels=[a.get_label() for a in handles], loc="lower left",
                   bbox_to_anchor=(0.0, 0.0), ncols=1, fontsize=MIN_FONT, frameon=False)
        styles = ("-", "--", "-.")
        legs = [Line2D([], [], ls=styles[i], color=LEG_COLORS[i], lw=2) for i in range(3)]
        fig.legend(handles=legs, labels=[f"leg {name}" for name in LEGS], loc="lower left",
                   bbox_to_anchor=(0.32, 0.0), ncols=1, fontsize=MIN_FONT, frameon=False)
        # time histories; their y labels are figure texts too (fixed, drawn once)
        self.lines, self.cursors, self.fail_lines, self.dots = {}, {}, {}, {}
        for key, sym, unit in QUANTITIES:
            ax = axes[key]
            self.lines[key] = plot_legs(np.zeros(0), np.zeros((0, 3)), ax, symbol=sym, unit=unit)
            ax.get_legend().remove()
            box = ax.get_position()
            fig.text(0.54, box.y0 + 0.5 * box.height, ax.get_ylabel(), rotation=90,
                     ha="center", va="center", fontsize=10)
            ax.set_ylabel("")
            ax.tick_params(labelsize=MIN_FONT)
            self.cursors[key] = ax.axvline(0.0, color="k", lw=1.0, alpha=0.7)
            self.fail_lines[key] = ax.axvline(0.0, color=RED, lw=1.5, ls="--", visible=False)
            self.dots[key] = ax.scatter([0.0] * 3, [0.0] * 3, s=22, c=list(LEG_COLORS),
                                        zorder=5, edgecolors="k", linewidths=0.5)
            if key != "f21z":
                ax.tick_params(labelbottom=False)
                ax.set_xlabel("")
        ax_r.tick_params(labelsize=MIN_FONT)
        self._time_title = axes["p10"].text(1.0, 1.04, "", transform=axes["p10"].transAxes,
                                            ha="right", va="bottom", fontsize=MIN_FONT)
        # the curves: drawn on the frames of the time axes after each solve (see render_png)
        self._data_artists = [*(ln for key, _, _ in QUANTITIES for ln in self.lines[key]),
                              *self.fail_lines.values(), self._time_title]
        for artist in self._data_artists:
            artist.set_animated(True)
        # the moving artists: skipped by canvas.draw(), drawn on top by render_png
        art = self.art
        self._animated = [self._planned, art["path"], art["platform"], *art["sliders"],
                          *art["collars"], art["G"], self._fail_pose, self._stamp, self._fig_msg]
        for key, _, _ in QUANTITIES:
            self._animated += [self.cursors[key], self.dots[key]]
        self._animated.sort(key=lambda a: a.get_zorder())   # stable: the drawing order of draw()
        for artist in self._animated:
            artist.set_animated(True)
        self._bg_base = self._bg_full = self._bg_size = None
        self._frames, self._bands = [], []

    def _apply_solution(self):
        """New data into the existing artists after a solve."""
        sol = self._sol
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
        for key, _, _ in QUANTITIES:
            ax = self.axes[key]
            if sol.dyn is not None:
                tt, vals = sol.dyn.kin.t, getattr(sol.dyn, key)
            else:
                tt, vals = np.zeros(0), np.zeros((0, 3))
            for i, line in enumerate(self.lines[key]):
                line.set_data(tt, vals[:, i])
            ax.set_xlim(0.0, duration)
            ax.set_ylim(*limits(vals))
        if sol.error is not None:
            self._time_title.set_text(f"Valid up to t = {sol.t[sol.n_valid - 1]:.2f} s"
                                      if sol.n_valid else "No valid sample")
            self._time_title.set_color(RED)
        elif sol.dyn is None:
            self._time_title.set_text("No dynamics for these parameters")
            self._time_title.set_color(RED)
        else:
            i = int(np.argmax(np.abs(sol.dyn.f10).max(axis=0)))
            self._time_title.set_text(f"{law_name(sol.traj)} law; largest "
                                      f"|f\u2081\u2080| = {np.abs(sol.dyn.f10).max():.2f} N (leg {LEGS[i]})")
            self._time_title.set_color("k")
        ax_r.figure.stale = True

    def _draw_message(self):
        """The short message of this update drawn in the figure, or hidden when there is none."""
        if self.short_message:
            self._fig_msg.set_text("\n".join(textwrap.wrap(self.short_message, 50)[:5]))
            self._fig_msg.set_visible(True)
        else:
            self._fig_msg.set_visible(False)

    def _apply_cursor(self):
        """Move the robot, the cursors, the dots and the readouts to the time cursor."""
        sol = self._sol
        self.index, self.readouts = readouts_at(sol, self.params["t"])
        if sol.t is None:
            self._stamp.set_text("")
            return
        shown = self.index
        if shown is None:
            self._stamp.set_text("no valid pose")
            return
        tk = self.readouts["t"]
        update_robot(self.art, sol.q[:, shown])
        self._stamp.set_text(f"t = {tk:.2f} s")      # no mathtext: a new string at every move
        for key, _, _ in QUANTITIES:
            self.cursors[key].set_xdata([tk, tk])
        if sol.dyn is not None:
            for key, _, _ in QUANTITIES:
                self.dots[key].set_offsets(np.column_stack([np.full(3, tk), self.readouts[key]]))
                self.dots[key].set_visible(True)
        else:
            for key, _, _ in QUANTITIES:
                self.dots[key].set_visible(False)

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
        time_axes = [self.axes[key] for key, _, _ in QUANTITIES]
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
