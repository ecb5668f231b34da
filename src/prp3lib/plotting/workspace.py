"""Maps over the workspace and the singularities: the reachable region, the conditioning, the
type I and type II measures, the lines of force that meet at a type II singularity.
"""

from __future__ import annotations

import math

import numpy as np

from ..robot import LEGS, Robot
from .common import LEG_COLORS, axes
from .mechanism import draw_robot, robot_points

__all__ = ["plot_workspace", "plot_singularity_measures", "plot_condition_map", "plot_workspace_area",
           "draw_force_lines"]


def plot_workspace(robot: Robot, phi=0.0, ax=None, *, n=161, outline=True, legend=True):
    r"""Constant-orientation workspace: the positions of G reachable within the strokes.

    With ``legend=False`` no legend is drawn in the axes and its entries are
    returned as ``handles``, for one legend of a figure of several panels
    (outside the maps, where it hides no joint).

    Returns
    -------
    dict with the filled contour ``region``, the legend entries ``handles``, the
    ``legend`` (None if ``legend=False``) and, if ``outline``, the robot drawing ``robot``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> sorted(plot_workspace(Robot(), 0.0, n=41))
    ['boundary', 'handles', 'legend', 'region', 'robot']
    """
    from ..singularities import workspace_map
    ax = axes(ax, (5.5, 5.5))
    m = workspace_map(robot, phi, n=n)
    art = {}
    art["robot"] = draw_robot(robot, (0.0, 0.0, phi), ax, labels=False, frames=False) if outline else None
    art["region"] = ax.contourf(m.x, m.y, m.inside.astype(float), levels=[0.5, 1.5], colors=["#56B4E9"], alpha=0.45)
    art["boundary"] = ax.contour(m.x, m.y, m.margin, levels=[0.0], colors=["#0072B2"], linewidths=1.5)
    from matplotlib.patches import Patch
    handles = [Patch(fc="#56B4E9", alpha=0.45, ec="#0072B2", label="workspace of $G$")]
    if outline:
        handles.append(Patch(fc="#F0E442", alpha=0.55, ec="k", label="platform with $G$ at $O$"))
    art["handles"] = handles
    art["legend"] = ax.legend(handles=handles, loc="upper right", fontsize=9) if legend else None
    ax.set_title(rf"Workspace of $G$ at $\phi$ = {math.degrees(phi):.0f}$^\circ$")
    return art


def plot_singularity_measures(robot: Robot, ax=None, *, phi_range=(-math.pi, math.pi), n=720):
    r"""Type I and type II measures against the orientation :math:`\phi`.

    For this robot both depend on :math:`\phi` alone (the tests check it): a
    translation changes every :math:`\lambda_{32}^i` by :math:`e_i\times\Delta/\sin(\phi-\pi/3)`,
    and these add up to zero because :math:`\sum_i e_i = 0`.

    Returns
    -------
    dict with the two lines ``type_i``, ``type_ii`` and the marker lines ``marks``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> sorted(plot_singularity_measures(Robot(), n=61))
    ['marks', 'type_i', 'type_ii']
    """
    from ..singularities import type_i_measure
    from ..velocities import type_ii_measure
    ax = axes(ax, (7.0, 4.0))
    phi = np.linspace(phi_range[0], phi_range[1], n)
    q = np.zeros((3, n))
    q[2] = phi
    m1 = type_i_measure(phi)
    near = np.abs(m1) < 0.02          # break the line at the type I orientations
    m2 = np.ma.masked_where(near, type_ii_measure(robot, q))
    deg = np.degrees(phi)
    art = {}
    (art["type_i"],) = ax.plot(deg, m1, color="#0072B2", lw=2, label=r"type I: $\sin(\phi-\pi/3)$")
    clipped = np.ma.masked_where(np.abs(m2) > 3.0, m2)   # off the chart, not a plateau
    (art["type_ii"],) = ax.plot(deg, clipped, "--", color="#D55E00", lw=2,
                                label=r"type II: $\det K/\det K_{\rm central}$ (shown within $\pm 3$)")
    art["marks"] = [ax.axvline(v, color="0.5", lw=0.8, ls=":") for v in (-120.0, 60.0)]
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel(r"$\phi$ (deg)")
    ax.set_ylabel("measure")
    ax.set_xlim(deg[0], deg[-1])
    ax.set_ylim(-3.2, 3.2)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left")
    return art


def plot_condition_map(robot: Robot, phi=0.0, ax=None, *, n=81, levels=15):
    r"""Condition number of the Jacobian over the workspace at a fixed orientation.

    The rotation column of :math:`J^{-1}` is scaled by :math:`l_0` so that its
    entries share units; the map shows :math:`\log_{10}\kappa` inside the
    strokes. Large values warn of poor force transmission.

    Returns
    -------
    dict with ``field``, ``colorbar`` and ``boundary``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> sorted(plot_condition_map(Robot(), 0.0, n=21))
    ['boundary', 'colorbar', 'field']
    """
    from ..singularities import workspace_map
    from ..velocities import inverse_jacobian
    ax = axes(ax, (6.0, 5.0))
    m = workspace_map(robot, phi, n=n)
    inside = m.inside.ravel()
    q = np.stack([m.x.ravel()[inside], m.y.ravel()[inside], np.full(int(inside.sum()), m.phi)])
    Jinv = inverse_jacobian(robot, q)
    Jinv[:, :, 2] *= 1.0 / robot.l0
    logk = np.zeros(m.x.size)
    logk[inside] = np.log10(np.linalg.cond(Jinv))
    field = np.ma.masked_where(~m.inside, logk.reshape(m.x.shape))
    art = {}
    art["field"] = ax.contourf(m.x, m.y, field, levels=levels, cmap="viridis")
    art["colorbar"] = ax.figure.colorbar(art["field"], ax=ax, label=r"$\log_{10}\kappa(J^{-1})$")
    art["boundary"] = ax.contour(m.x, m.y, m.margin, levels=[0.0], colors=["k"], linewidths=1.0)
    ax.set_aspect("equal")
    ax.set_xlabel("$x_0^G$ (m)")
    ax.set_ylabel("$y_0^G$ (m)")
    ax.set_title(rf"Conditioning at $\phi$ = {math.degrees(m.phi):.0f}$^\circ$")
    return art


def plot_workspace_area(robot: Robot, ax=None, *, n=720):
    r"""Area of the constant-orientation workspace (cm²) against :math:`\phi` (deg), with the closing angles.

    Parameters
    ----------
    robot : Robot
    ax : matplotlib Axes, optional
    n : int
        Number of orientations between -179.75 and 179.75 deg (these ends avoid
        the singular 60 and -120 deg for even ``n``).

    Returns
    -------
    Line2D of the area

    Notes
    -----
    Beyond the paper; the area is :func:`prp3lib.singularities.workspace_area`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> plot_workspace_area(Robot(), n=24).get_label()
    'area'
    """
    from ..singularities import workspace_area
    ax = axes(ax)
    phis = np.radians(np.linspace(-179.75, 179.75, n))
    area = [1e4 * workspace_area(robot, ph) for ph in phis]
    (ln,) = ax.plot(np.degrees(phis), area, color="k", lw=2, label="area")
    for v in (-60, 60, 180):
        ax.axvline(v, color="0.5", ls=":", lw=1, label="closes" if v == -60 else None)
    ax.set_xlim(-180, 180)
    ax.set_xticks(range(-180, 181, 60))
    ax.set_xlabel(r"$\phi$ (deg)")
    ax.set_ylabel("area (cm$^2$)")
    ax.set_title("Workspace area")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="center left", fontsize=9)
    return ln


#: Dash patterns of the force lines of legs A, B, C (dotted, dashed, dash-dot-dot).
_FORCE_LINE_DASHES = (":", (0, (6, 2)), (0, (5, 2, 1, 2, 1, 2)))


def draw_force_lines(robot: Robot, q, ax, *, half_length=None):
    r"""Draw, for each leg, the line through the collar normal to its platform edge.

    A frictionless collar sliding on the edge, pinned to its slider, can push
    on the platform only along the edge's normal :math:`n_i = \vec k\times d_i`
    through :math:`A_2`. The type II singularity (:math:`\det K = 0`) is the
    pose where the three lines meet in one point (or are parallel).

    Parameters
    ----------
    robot : Robot
    q : sequence of 3 floats
        Pose (xG, yG, phi).
    ax : matplotlib Axes
    half_length : float, optional
        Half the drawn length of each line (m); default ``1.2 l0``.

    Returns
    -------
    list of three Line2D, labelled "force line A" etc.

    Notes
    -----
    Rows of :math:`K` (:func:`prp3lib.velocities.type_ii_matrix`), from the
    connectivity conditions (14).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> [l.get_label() for l in draw_force_lines(Robot(), (0.0, 0.0, 0.0), ax)]
    ['force line A', 'force line B', 'force line C']
    """
    P = robot_points(robot, q)
    h = 1.2 * robot.l0 if half_length is None else float(half_length)
    lines = []
    for i, name in enumerate(LEGS):
        d = P["d"][i]
        n = np.array([-d[1], d[0]])
        J = P["joints"][i]
        ends = np.stack([J - h * n, J + h * n])
        (ln,) = ax.plot(ends[:, 0], ends[:, 1], color=LEG_COLORS[i], lw=2.0, zorder=3,
                        ls=_FORCE_LINE_DASHES[i], label=f"force line {name}")
        lines.append(ln)
    return lines
