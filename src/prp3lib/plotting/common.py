"""What every figure of the book shares: the legs' colours, styles and markers, the
column width, a new axes when none is given, a message drawn instead of a figure, an
angle's arc.

The helpers here (``axes``, ``angle_arc``) are public within ``prp3lib.plotting``: its
modules import them.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["LEG_COLORS", "LEG_STYLES", "LEG_MARKERS", "SET_LABELS", "BOOK_WIDTH", "book_figure",
           "show_message", "axes", "angle_arc"]


#: One colour per leg, A, B, C (colour-blind safe).
LEG_COLORS = ("#0072B2", "#D55E00", "#009E73")
#: Line style and marker per leg A, B, C (Okabe-Ito colours above): colour is never the only cue.
LEG_STYLES = ("-", "--", "-.")
#: Marker per leg A, B, C.
LEG_MARKERS = ("o", "s", "^")
#: Mathtext of the virtual sets of eq. (16), by code key: the actuator set and sets Y, Z.
SET_LABELS = {"a": r"$\mathcal{A}$", "y": r"$\mathcal{Y}$", "z": r"$\mathcal{Z}$"}


def axes(ax, figsize=(6.0, 4.0)):
    """``ax``, or the axes of a new figure of ``figsize`` (in) when ``ax`` is None.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> ax = axes(None, (3.0, 2.0))
    >>> axes(ax) is ax, ax.figure.get_size_inches().tolist()
    (True, [3.0, 2.0])
    """
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots(figsize=figsize, layout="constrained")
    return ax


#: Width (in) of a figure that fills the book's content column at 100 dpi
#: (about 720 px); a figure this wide is shown at its own size, so a 10 pt
#: label reads 10 pt on the page.
BOOK_WIDTH = 7.0


def book_figure(ncols=1, height=3.6, *, width=BOOK_WIDTH, **kwargs):
    """A figure of the book's column width with ``ncols`` axes side by side.

    Returns
    -------
    (Figure, Axes or array of Axes)

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig, axes = book_figure(2)
    >>> fig.get_size_inches().tolist(), len(axes)
    ([7.0, 3.6], 2)
    """
    import matplotlib.pyplot as plt
    if width > BOOK_WIDTH:
        raise ValueError(f"width must be <= BOOK_WIDTH = {BOOK_WIDTH} in (wider figures are "
                         f"shrunk on the page and their labels fall below 9 pt), got {width}")
    return plt.subplots(1, ncols, figsize=(width, height), layout="constrained", **kwargs)


def show_message(ax, text):
    """Write a short message across an axes (used by widgets instead of a traceback).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> show_message(ax, "out of the workspace").get_text()
    'out of the workspace'
    """
    import textwrap
    wrapped = "\n".join(textwrap.wrap(text, 60))
    return ax.text(0.5, 0.5, wrapped, transform=ax.transAxes, ha="center", va="center",
                   fontsize=10, color="#B00020", wrap=True,
                   bbox=dict(boxstyle="round", fc="#FFF4F4", ec="#B00020"))


def angle_arc(ax, centre, radius, a0, a1, label, *, color="k", fontsize=10, label_r=1.35):
    """An arc with an arrow head from angle a0 to a1 (rad) about ``centre``, and its label."""
    import matplotlib.patches as mpatches
    c = np.asarray(centre, dtype=float)
    p0 = c + radius * np.array([math.cos(a0), math.sin(a0)])
    p1 = c + radius * np.array([math.cos(a1), math.sin(a1)])
    rad = 0.0 if a1 == a0 else math.copysign(math.tan(abs(a1 - a0) / 4.0), a1 - a0)
    arc = mpatches.FancyArrowPatch(p0, p1, connectionstyle=f"arc3,rad={rad}", arrowstyle="-|>",
                                   mutation_scale=10, color=color, lw=1.0)
    ax.add_patch(arc)
    am = 0.5 * (a0 + a1)
    txt = ax.text(*(c + label_r * radius * np.array([math.cos(am), math.sin(am)])), label,
                  color=color, ha="center", va="center", fontsize=fontsize)
    return [arc, txt]
