r"""Figures for the book and the widgets, one module per kind of drawing.

* ``common``: the legs' colours, the column width, shared helpers;
* ``mechanism``: the robot at a pose, its assemblies, its motion animated;
* ``legs``: the frames of a leg and one leg dimensioned;
* ``workspace``: workspace, conditioning and singularity maps;
* ``motion``: motion and force plots against time, residuals;
* ``free_body``: free-body diagrams and the worked examples of forces;
* ``virtual``: the virtual motions of eq. (16);
* :mod:`~prp3lib.plotting.control`: the control chapter's plots and sliders (imported on its own:
  it needs scipy).

Every function takes an optional ``ax`` (a new figure is made when it is
``None``), returns the artists it drew, and never calls ``plt.show()``.
Colours are fixed per leg (A, B, C) across the whole book. Every name of
``__all__`` is importable from ``prp3lib.plotting`` itself.
"""

from __future__ import annotations

from .common import BOOK_WIDTH, LEG_COLORS, LEG_MARKERS, LEG_STYLES, book_figure, show_message
from .common import SET_LABELS  # noqa: F401  (chapter 6 labels its sets with it)
from .free_body import draw_free_body, draw_incline, draw_trammel, free_body_loads
from .legs import draw_leg_dimensions, draw_leg_frames, draw_platform_frame, leg_figure
from .mechanism import (animate_motion, animation_html, draw_assembly, draw_robot, pose_at, robot_points,
                        update_robot)
from .motion import (legend_above, plot_acceleration_terms, plot_dynamics, plot_f21y, plot_f21z,
                     plot_force_residuals, plot_legs, plot_powers, plot_residual)
from .virtual import draw_virtual_displacement, draw_virtual_motion
from .workspace import (draw_force_lines, plot_condition_map, plot_singularity_measures, plot_workspace,
                        plot_workspace_area)

__all__ = ["LEG_COLORS", "LEG_STYLES", "LEG_MARKERS", "BOOK_WIDTH", "book_figure", "draw_leg_dimensions",
           "draw_incline", "draw_trammel", "plot_force_residuals",
           "leg_figure", "free_body_loads", "draw_free_body", "pose_at", "draw_virtual_displacement",
           "plot_workspace_area", "legend_above", "plot_dynamics", "animation_html", "robot_points", "draw_robot", "update_robot", "plot_legs",
           "plot_powers", "plot_f21y", "plot_f21z", "plot_workspace", "plot_singularity_measures",
           "plot_condition_map",
           "animate_motion", "show_message", "plot_residual", "draw_platform_frame", "draw_leg_frames", "draw_force_lines", "plot_acceleration_terms", "draw_virtual_motion",
           "draw_assembly"]
