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

The package keeps the computation apart from the widget glue: ``compute`` (what
the explorer evaluates for given amplitudes, masses and time cursor: the
solution, the readouts, the messages, which values are refused), ``figure``
(the drawing and its PNG), ``ui`` (the ipywidgets controls and callbacks) and
``core`` (:class:`Explorer`, which holds the state and joins them).
"""

from __future__ import annotations

from .compute import DEFAULTS, LAWS, SLIDERS
from .compute import first_non_finite, format_time  # noqa: F401  (prp3lib.widgets uses them)
from .core import Explorer, explorer
from .figure import DPI, FIGSIZE, png_bytes  # noqa: F401  (the widgets and the benchmark use them)

__all__ = ["Explorer", "explorer", "DEFAULTS", "SLIDERS", "LAWS"]
