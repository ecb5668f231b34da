"""The explorer's widget: the ipywidgets sliders and buttons, their callbacks, the message and
the readouts as HTML, and the PNG of the figure in an ``Image``.

:class:`ExplorerWidget` is the part of :class:`~prp3lib.explorer.Explorer` that talks to
ipywidgets (imported on first use of ``widget``); a callback calls ``update`` and never
raises: an unexpected error becomes a message.
"""

from __future__ import annotations

import html
import math

import numpy as np

from ..plotting import LEG_COLORS
from ..robot import LEGS
from .compute import LAWS, READOUTS, SLIDERS
from .figure import RED

__all__ = ["ExplorerWidget"]

#: Readout format of each slider (``.2f`` when not listed).
_FORMATS = {"x_amp": ".4f", "y_amp": ".4f", "phi_amp": ".0f", "duration": ".1f",
            "J2": ".6f", "J3": ".4f"}


class ExplorerWidget:
    """The widget half of :class:`~prp3lib.explorer.Explorer` (a base class; it holds no state of its own)."""

    def readout_html(self):
        """The readouts at the cursor as an HTML table (units in the header)."""
        ro = self.readouts
        head = "".join(f"<th style='padding:2px 8px'>{h} ({u})</th>" for _, h, u, _ in READOUTS)
        rows = []
        for i, name in enumerate(LEGS):
            cells = []
            for key, _, _, fmt in READOUTS:
                v = ro.get(key, np.full(3, np.nan))[i]
                cells.append("<td style='padding:2px 8px;text-align:right;font-family:monospace'>"
                             + ("\u2014" if not np.isfinite(v) else fmt.format(v)) + "</td>")
            rows.append(f"<tr><th style='color:{LEG_COLORS[i]};padding:2px 8px'>leg {name}</th>"
                        + "".join(cells) + "</tr>")
        t = ro.get("t", float("nan"))
        cap = f"Readouts at t = {t:.2f} s" if np.isfinite(t) else "Readouts: no valid sample"
        note = f"<div style='color:{RED}'>{html.escape(ro['note'])}</div>" if ro.get("note") else ""
        return (f"<div class='prp3-readouts'><b>{cap}</b>{note}<table style='border-collapse:collapse'>"
                f"<tr><th></th>{head}</tr>{''.join(rows)}</table></div>")

    def message_html(self):
        """The message as HTML: red when something is wrong, a short green note otherwise."""
        if self.message:
            return (f"<div class='prp3-message' style='color:{RED};border:1px solid {RED};"
                    f"padding:4px 8px;background:#FFF4F4'>&#9888; {html.escape(self.message)}</div>")
        return ("<div class='prp3-message' style='color:#1b7a1b;padding:4px 8px'>"
                "The whole motion is feasible: no singularity, every stroke respected.</div>")

    @property
    def widget(self):
        """The ipywidgets container (sliders, message, figure, readouts), built on first use."""
        if self._widget is None:
            self._build_widget()
        return self._widget

    @property
    def controls(self):
        """The widget's controls by name (the sliders of ``SLIDERS`` and ``"law"``), built on first use."""
        return dict(self.widget and self._controls)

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
