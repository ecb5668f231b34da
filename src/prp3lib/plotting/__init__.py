r"""Figures for the book and the widgets.

Every function takes an optional ``ax`` (a new figure is made when it is
``None``), returns the artists it drew, and never calls ``plt.show()``.
Colours are fixed per leg (A, B, C) across the whole book.
"""

from __future__ import annotations

import math

import numpy as np

from ..accelerations import ACCELERATION_TERMS, acceleration_terms
from ..frames import a10, a20, a30
from ..geometry import leg_geometry
from ..kinematics import Kinematics, inverse_kinematics
from ..robot import E_RAIL, LEGS, Robot, leg_index as _leg
from ..trajectory import PoseTrajectory
from ..velocities import virtual_twist, virtual_velocities

__all__ = ["LEG_COLORS", "LEG_STYLES", "LEG_MARKERS", "BOOK_WIDTH", "book_figure", "draw_leg_dimensions",
           "draw_incline", "draw_trammel", "plot_force_residuals",
           "leg_figure", "free_body_loads", "draw_free_body", "pose_at", "draw_virtual_displacement",
           "plot_workspace_area", "legend_above", "plot_dynamics", "animation_html", "robot_points", "draw_robot", "update_robot", "plot_legs",
           "plot_powers", "plot_f21y", "plot_f21z", "plot_workspace", "plot_singularity_measures",
           "plot_condition_map",
           "animate_motion", "show_message", "plot_residual", "draw_platform_frame", "draw_leg_frames", "draw_force_lines", "plot_acceleration_terms", "draw_virtual_motion",
           "draw_assembly"]

#: One colour per leg, A, B, C (colour-blind safe).
LEG_COLORS = ("#0072B2", "#D55E00", "#009E73")
#: Line style and marker per leg A, B, C (Okabe-Ito colours above): colour is never the only cue.
LEG_STYLES = ("-", "--", "-.")
LEG_MARKERS = ("o", "s", "^")
#: Mathtext of the virtual sets of eq. (16), by code key: the actuator set and sets Y, Z.
SET_LABELS = {"a": r"$\mathcal{A}$", "y": r"$\mathcal{Y}$", "z": r"$\mathcal{Z}$"}


def axes(ax, figsize=(6.0, 4.0)):
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots(figsize=figsize, layout="constrained")
    return ax


def _legend_outside(ax):
    """One legend entry per leg, right of the axes, where it can never hide a curve."""
    return ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0,
                     frameon=False, handlelength=2.5)


def robot_points(robot: Robot, q):
    """Key points of the robot at one pose, for drawing.

    Parameters
    ----------
    q : sequence of 3 floats
        (xG, yG, phi).

    Returns
    -------
    dict
        ``base`` (3, 2) vertices A0, B0, C0; ``joints`` (3, 2) points A1 = A2;
        ``A3`` (3, 2); ``platform`` (3, 2) platform vertices; ``G`` (2,);
        ``lam10``, ``lam32`` (3,).

    Examples
    --------
    >>> p = robot_points(Robot(), (0.0, 0.0, 0.0))
    >>> p["platform"].round(4).tolist()
    [[0.2598, -0.15], [0.0, 0.3], [-0.2598, -0.15]]
    """
    q = np.asarray(q, dtype=float).reshape(3, 1)
    g = leg_geometry(robot, q, check=False)
    G = q[:2, 0]
    A1 = G + np.stack([g.rx[0], g.ry[0]], axis=1)
    c, s = math.cos(q[2, 0]), math.sin(q[2, 0])
    R = np.array([[c, -s], [s, c]])
    A3 = G + robot.rG3 @ R.T
    # platform vertex i ends edge i (direction d_i) and starts the next edge
    ang = robot.alpha - math.pi / 3.0 + q[2, 0]
    d = np.stack([np.cos(ang), np.sin(ang)], axis=1)
    half = 0.5 * robot.l
    mids = G + (robot.l0 / 2.0) * np.stack([np.sin(ang), -np.cos(ang)], axis=1)
    verts = mids + half * d
    return dict(base=robot.r00.copy(), joints=A1, A3=A3, platform=verts, G=G,
                lam10=g.lam10[0], lam32=g.lam32[0], d=d)


def _slider_corners(robot: Robot, i, joint):
    """Corners (4, 2) of the rectangle drawn for slider ``i``, centred on its joint, along its rail."""
    e = E_RAIL[i]
    n = np.array([-e[1], e[0]])
    size = 0.06 * robot.l0
    return np.array([joint + size * (a * e + b * n) for a, b in ((-1, -0.6), (1, -0.6), (1, 0.6), (-1, 0.6))])


def draw_robot(robot: Robot, q=(0.0, 0.0, 0.0), ax=None, *, labels=True, frames=True, path=None):
    r"""Draw the 3-PRP robot at a pose: base, rails, sliders, collars, platform.

    Parameters
    ----------
    robot : Robot
    q : sequence of 3 floats
        Platform pose (xG, yG, phi) in m, m, rad.
    ax : matplotlib Axes, optional
    labels : bool
        Label A0, B0, C0, A1, B1, C1, G and O.
    frames : bool
        Draw the base frame x0, y0 at O (``prp3lib.plotting.draw_platform_frame``
        adds the platform's frame at G).
    path : (2, M) array, optional
        A path of G to draw as a thin line.

    Returns
    -------
    dict of artists, which :func:`update_robot` moves to another pose.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> art = draw_robot(Robot(), (0.0, 0.02, 0.1))
    >>> sorted(art)[:4]
    ['G', 'base', 'collars', 'frames']
    """
    import matplotlib.patches as mpatches
    ax = axes(ax, (5.5, 5.5))
    P = robot_points(robot, q)
    base = P["base"]
    art = {}
    art["base"] = mpatches.Polygon(base, closed=True, fill=False, lw=2.5, ec="0.35")
    ax.add_patch(art["base"])
    art["platform"] = mpatches.Polygon(P["platform"], closed=True, fc="#F0E442", ec="k", lw=1.5, alpha=0.55)
    ax.add_patch(art["platform"])
    art["sliders"] = []
    art["collars"] = []
    for i in range(3):
        col = LEG_COLORS[i]
        J = P["joints"][i]
        sl = mpatches.Polygon(_slider_corners(robot, i, J), closed=True, fc=col, ec="k", lw=0.8, zorder=4)
        ax.add_patch(sl)
        art["sliders"].append(sl)
        # one marker shape per leg (o, s, ^): colour is never the only cue
        (cl,) = ax.plot([J[0]], [J[1]], LEG_MARKERS[i], ms=7, mfc="white", mec=col, mew=2, zorder=5)
        art["collars"].append(cl)
    (art["G"],) = ax.plot([P["G"][0]], [P["G"][1]], "k+", ms=10, mew=2, zorder=6)
    art["path"] = None
    if path is not None:
        (art["path"],) = ax.plot(path[0], path[1], "-", color="0.3", lw=1.0, zorder=3)
    art["frames"] = []
    if frames:
        L = 0.25 * robot.l0
        art["frames"].append(ax.annotate("", xy=(L, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="0.4")))
        art["frames"].append(ax.annotate("", xy=(0, L), xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="0.4")))
        art["frames"].append(ax.text(L, -0.03 * robot.l0, r"$x_0$", color="0.4", ha="left", va="top"))
        art["frames"].append(ax.text(-0.02 * robot.l0, L, r"$y_0$", color="0.4", ha="right", va="bottom"))
    art["labels"] = []
    if labels:
        off = 0.07 * robot.l0
        for i, name in enumerate(LEGS):
            b = base[i]
            u = b / np.linalg.norm(b)
            art["labels"].append(ax.text(*(b + off * u), f"${name}_0$", ha="center", va="center"))
            J = P["joints"][i]
            n = np.array([-E_RAIL[i][1], E_RAIL[i][0]])
            art["labels"].append(ax.text(*(J - 1.8 * off * n), f"${name}_1$", color=LEG_COLORS[i],
                                         ha="center", va="center", fontweight="bold"))
        art["labels"].append(ax.text(P["G"][0] + 0.5 * off, P["G"][1] + 0.5 * off, "$G$", ha="left"))
        art["labels"].append(ax.text(-0.6 * off, -0.6 * off, "$O$", ha="right", va="top", color="0.4"))
    lim = 1.2 * robot.l0
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-1.25 * robot.l0, 1.15 * robot.l0)
    ax.set_aspect("equal")
    ax.set_xlabel("$x_0$ (m)")
    ax.set_ylabel("$y_0$ (m)")
    art["robot"] = robot
    return art


def update_robot(art, q):
    """Move the artists made by :func:`draw_robot` to another pose (no new artists).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> art = draw_robot(Robot(), (0, 0, 0), labels=False, frames=False)
    >>> update_robot(art, (0.0, 0.03, 0.0)) is art
    True
    """
    robot = art["robot"]
    P = robot_points(robot, q)
    art["platform"].set_xy(P["platform"])
    for i in range(3):
        J = P["joints"][i]
        art["sliders"][i].set_xy(_slider_corners(robot, i, J))
        art["collars"][i].set_data([J[0]], [J[1]])
    art["G"].set_data([P["G"][0]], [P["G"][1]])
    return art


def plot_legs(t, values, ax=None, *, ylabel="", title=None, symbol=None, unit=None):
    r"""Time histories of a per-leg quantity, one line per leg with a legend.

    Parameters
    ----------
    t : (N,) array
    values : (N, 3) array
    symbol : str, optional
        LaTeX symbol without the leg superscript, e.g. ``r"p_{10}"``; the
        legend reads :math:`p_{10}^A` etc.
    unit : str, optional
        Appended to the y label.

    Returns
    -------
    list of three Line2D

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> lines = plot_legs(np.linspace(0, 1, 5), np.zeros((5, 3)), symbol="f_{10}", unit="N")
    >>> [l.get_label() for l in lines]
    ['$f_{10}^A$', '$f_{10}^B$', '$f_{10}^C$']
    """
    ax = axes(ax)
    values = np.asarray(values)
    lines = []
    for i, name in enumerate(LEGS):
        lab = f"${symbol}^{name}$" if symbol else f"leg {name}"
        (ln,) = ax.plot(t, values[:, i], LEG_STYLES[i], color=LEG_COLORS[i], lw=2, label=lab,
                        marker=LEG_MARKERS[i], markevery=max(1, len(t) // 10), ms=5)
        lines.append(ln)
    yl = ylabel or (f"${symbol}$" if symbol else "")
    if unit:
        yl = f"{yl} ({unit})"
    ax.set_ylabel(yl)
    ax.set_xlabel("$t$ (s)")
    ax.grid(True, alpha=0.3)
    _legend_outside(ax)
    if title:
        ax.set_title(title)
    return lines


def plot_powers(dyn, ax=None, title="Actuator powers"):
    r"""Powers :math:`p_{10}^i` of the three actuators (W) against time (the paper's Fig. 3, 6).

    Notes
    -----
    :math:`p_{10} = f_{10} v_{10}`, with :math:`f_{10}` from eq. (23).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import CosineTrajectory, inverse_dynamics
    >>> dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 31))
    >>> [line.get_label() for line in plot_powers(dyn)]
    ['$p_{10}^A$', '$p_{10}^B$', '$p_{10}^C$']
    """
    return plot_legs(dyn.kin.t, dyn.p10, ax, symbol="p_{10}", unit="W", title=title)


def plot_f21y(dyn, ax=None, title="Joint forces across the rails"):
    r"""Joint forces :math:`f_{21y}^i` (N) against time (the paper's Fig. 4, 7).

    Notes
    -----
    Eq. (24).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import CosineTrajectory, inverse_dynamics
    >>> turn = inverse_dynamics(Robot(), CosineTrajectory(phi_amp=np.pi / 12), np.linspace(0, 3, 7))
    >>> bool(np.array_equal(plot_f21y(turn)[1].get_ydata(), turn.f21y[:, 1]))   # leg B's line
    True
    """
    return plot_legs(dyn.kin.t, dyn.f21y, ax, symbol="f_{21y}", unit="N", title=title)


def plot_f21z(dyn, ax=None, title="Joint forces along the rails"):
    r"""Joint forces :math:`f_{21z}^i` (N) against time (the paper's Fig. 5, 8).

    Notes
    -----
    Eq. (25).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import PoseTrajectory, inverse_dynamics
    >>> rest = inverse_dynamics(Robot(), PoseTrajectory([0, 0, 0]), [0.0, 1.0])
    >>> plot_f21z(rest)[0].axes.get_ylabel()
    '$f_{21z}$ (N)'
    """
    return plot_legs(dyn.kin.t, dyn.f21z, ax, symbol="f_{21z}", unit="N", title=title)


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


def animate_motion(robot: Robot, kin, *, frames=40, interval=80, ax=None):
    r"""An animation of the robot along a computed motion (matplotlib ``FuncAnimation``).

    Call ``.to_jshtml()`` on the result to embed it in a static page.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.2), np.linspace(0, 3, 31))
    >>> anim = animate_motion(Robot(), kin, frames=5)
    >>> type(anim).__name__
    'FuncAnimation'
    """
    from matplotlib.animation import FuncAnimation
    ax = axes(ax, (5.0, 5.0))
    idx = np.linspace(0, kin.t.shape[0] - 1, frames).round().astype(int)
    art = draw_robot(robot, kin.q[:, 0], ax, labels=False, frames=True, path=kin.q[:2])
    stamp = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top")

    def step(k):
        i = idx[k]
        update_robot(art, kin.q[:, i])
        stamp.set_text(f"t = {kin.t[i]:.2f} s")
        return [art["platform"], art["G"], stamp, *art["sliders"], *art["collars"]]

    anim = FuncAnimation(ax.figure, step, frames=len(idx), interval=interval, blit=False)
    return anim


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


def plot_residual(t, residual, ax=None, *, label="", ylabel="residual"):
    """Plot the absolute value of a residual on a log axis (validation chapter).

    Zeros are drawn at the smallest positive float so that the log axis stays defined.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> plot_residual(np.arange(3.0), np.zeros((3, 3)))[0].get_label()
    'leg A'
    """
    ax = axes(ax)
    r = np.abs(np.asarray(residual, dtype=float))
    r = np.maximum(r, np.finfo(float).tiny)
    if r.ndim == 1:
        r = r[:, None]
    lines = []
    for i in range(r.shape[1]):
        name = f"leg {LEGS[i]}" if r.shape[1] == 3 else label
        (ln,) = ax.semilogy(t, r[:, i], LEG_STYLES[i % 3], color=LEG_COLORS[i % 3], lw=1.5, label=name,
                            marker=LEG_MARKERS[i % 3], markevery=max(1, len(t) // 8), ms=5)
        lines.append(ln)
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    _legend_outside(ax)
    return lines


def plot_force_residuals(t, residuals, *, ylabel, floor=1e-17, height=6.6):
    r"""Three stacked log panels, one per force :math:`f_{10}, f_{21y}, f_{21z}`, of a residual.

    One y label for the three panels (a long label never runs into the next
    panel), the time axis labelled once at the bottom, one legend of the legs
    above the top panel; exact zeros drawn at ``floor``.

    Parameters
    ----------
    t : array (N,)
    residuals : dict
        ``"f10"``, ``"f21y"``, ``"f21z"`` -> array (N, 3), per leg.
    ylabel : str
        The quantity drawn, with its unit.
    floor : float
        Where exact zeros are drawn (a log axis cannot show 0).
    height : float
        Figure height (in); the width is :data:`BOOK_WIDTH`.

    Returns
    -------
    (Figure, array of 3 Axes)

    Notes
    -----
    Beyond the paper: the residual figures of chapter 10.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> zero = np.zeros((4, 3))
    >>> fig, axes = plot_force_residuals(np.arange(4.0), dict(f10=zero, f21y=zero, f21z=zero),
    ...                                  ylabel="r (N)")
    >>> [ax.get_title() for ax in axes], fig.get_supylabel()
    (['$f_{10}$', '$f_{21y}$', '$f_{21z}$'], 'r (N)')
    """
    import matplotlib.pyplot as plt
    from ..crosschecks import with_floor
    fig, axes = plt.subplots(3, 1, figsize=(BOOK_WIDTH, height), layout="constrained",
                             sharex=True, sharey=True)
    for ax, name in zip(axes, ("f10", "f21y", "f21z")):
        shown = with_floor(residuals[name], floor)
        plot_residual(t, shown, ax, ylabel="")
        ax.get_legend().remove()
        ax.set_title(f"${name[0]}_{{{name[1:]}}}$", fontsize=10)
    for ax in axes[:-1]:
        ax.set_xlabel("")
    fig.supylabel(ylabel, fontsize=10)
    legend_above(axes[0])
    return fig, axes


# ---------------------------------------------------------------------------
# frames, lines of force, terms of eq. (17) and virtual motions
# ---------------------------------------------------------------------------
def _arrow(ax, start, vec, color, label, *, lw=1.6, ls="-", label_pos=1.12, fontsize=10):
    (x0, y0), (dx, dy) = start, vec
    arr = ax.annotate("", xy=(x0 + dx, y0 + dy), xytext=(x0, y0),
                      arrowprops=dict(arrowstyle="-|>", color=color, lw=lw, ls=ls,
                                      shrinkA=0, shrinkB=0, mutation_scale=12), zorder=7)
    txt = ax.text(x0 + label_pos * dx, y0 + label_pos * dy, label, color=color,
                  ha="center", va="center", fontsize=fontsize, zorder=8, clip_on=True)
    return [arr, txt]


def draw_platform_frame(robot: Robot, q, ax, *, length=None, points=True, color="#CC79A7"):
    r"""Draw the platform frame :math:`Gx_Gy_G` and the points :math:`A_3, B_3, C_3` on an axes.

    Completes :func:`prp3lib.plotting.draw_robot` (which draws the base frame
    :math:`Ox_0y_0`): the platform frame is the base frame turned by
    :math:`\phi`, the columns of :math:`R^T` (:math:`R = \mathrm{rot}(\phi)`).

    Parameters
    ----------
    robot : Robot
    q : sequence of 3 floats
        Pose (xG, yG, phi).
    ax : matplotlib Axes
    length : float, optional
        Arrow length (m); default ``0.4 l0``.
    points : bool
        Mark and label the platform points :math:`A_3, B_3, C_3` (eq. 9).

    Returns
    -------
    list of artists

    Notes
    -----
    Eq. (5): :math:`R = \mathrm{rot}(\phi)`; eq. (9): :math:`A_3 = G - a_{30}^T\vec r_3^G`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> len(draw_platform_frame(Robot(), (0.0, 0.0, 0.2), ax)) > 4
    True
    """
    from . import LEG_COLORS, robot_points
    x, y, phi = (float(v) for v in q)
    L = 0.4 * robot.l0 if length is None else float(length)
    c, s = math.cos(phi), math.sin(phi)
    art = []
    art += _arrow(ax, (x, y), (L * c, L * s), color, r"$x_G$", lw=1.8)
    art += _arrow(ax, (x, y), (-L * s, L * c), color, r"$y_G$", lw=1.8)
    if points:
        P = robot_points(robot, q)
        for i, name in enumerate(LEGS):
            A3 = P["A3"][i]
            (m,) = ax.plot([A3[0]], [A3[1]], "D", ms=5, mfc=LEG_COLORS[i], mec="k", mew=0.6, zorder=6)
            # the label goes inside the platform, towards G
            inward = np.array([x, y]) - A3
            inward = inward / max(np.linalg.norm(inward), 1e-12)
            t = ax.text(*(A3 + 0.09 * robot.l0 * inward), f"${name}_3$", color=LEG_COLORS[i],
                        ha="center", va="center", fontsize=10, zorder=8)
            art += [m, t]
    return art


def draw_leg_frames(robot: Robot, q, ax, leg="A", *, length=None, labels=True):
    r"""Draw the in-plane axes of the frames :math:`T_1, T_2, T_3` of one leg, from :mod:`prp3lib.frames`.

    The rows of :math:`a_{k0}` are the axes of :math:`T_k` in base
    coordinates. :math:`T_1` (at :math:`A_1`): :math:`y_1, z_1`, with
    :math:`z_1` along the rail; :math:`T_2` (at :math:`A_2 = A_1`, dashed):
    :math:`x_2, y_2`, its :math:`z_2` being the revolute axis, normal to the
    plane; :math:`T_3` (at :math:`A_3`): :math:`y_3, z_3`, with :math:`z_3`
    along the platform edge. :math:`x_1` and :math:`x_3` point into the page
    (:math:`-z_0`), drawn as a circled cross.

    Parameters
    ----------
    robot : Robot
    q : sequence of 3 floats
        Pose (xG, yG, phi).
    ax : matplotlib Axes
    leg : {"A", "B", "C"} or int
    length : float, optional
        Arrow length (m); default ``0.3 l0``.
    labels : bool
        Label the points :math:`A_1 = A_2` and :math:`A_3` (outside the rail
        and the platform).

    Returns
    -------
    list of artists

    Notes
    -----
    Eq. (2)-(3) and (6): :math:`a_{10} = \theta_1\theta_\alpha`,
    :math:`a_{20} = a_{21}a_{10}`, :math:`a_{30} = a_{32}a_{20}`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> len(draw_leg_frames(Robot(), (0.02, 0.01, 0.3), ax, "B")) >= 14
    True
    """
    from . import LEG_COLORS, robot_points
    j = LEGS.index(leg) if isinstance(leg, str) else int(leg)
    x, y, phi = (float(v) for v in q)
    L = 0.3 * robot.l0 if length is None else float(length)
    al = robot.alpha[j]
    P = robot_points(robot, q)
    A1, A3 = P["joints"][j], P["A3"][j]
    M1, M2, M3 = a10(al), a20(al, phi), a30(al, phi)
    col = LEG_COLORS[j]
    art = []
    art += _arrow(ax, A1, L * M1[1, :2], col, r"$y_1$")
    art += _arrow(ax, A1, L * M1[2, :2], col, r"$z_1$")
    art += _arrow(ax, A1, 0.75 * L * M2[0, :2], "0.25", r"$x_2$", ls="--", lw=1.2)
    art += _arrow(ax, A1, 0.75 * L * M2[1, :2], "0.25", r"$y_2$", ls="--", lw=1.2)
    art += _arrow(ax, A3, L * M3[1, :2], "k", r"$y_3$")
    art += _arrow(ax, A3, L * M3[2, :2], "k", r"$z_3$")
    for pnt in (A1, A3):          # x1 and x3 = -z0: into the page
        art += ax.plot([pnt[0]], [pnt[1]], "o", ms=9, mfc="white", mec="k", mew=1.0, zorder=9)
        art += ax.plot([pnt[0]], [pnt[1]], "x", ms=6, mec="k", mew=1.0, zorder=10)
    if labels:
        name = LEGS[j]
        l0 = robot.l0        # A1 behind the slider along the rail, A3 outside the platform
        p1 = A1 - 0.15 * l0 * M1[2, :2] - 0.08 * l0 * M1[1, :2]
        p3 = A3 - 0.07 * l0 * M3[1, :2] + 0.06 * l0 * M3[2, :2]
        art.append(ax.text(*p1, f"${name}_1 = {name}_2$", color=col,
                           ha="center", va="center", fontsize=10, zorder=8, clip_on=True))
        art.append(ax.text(*p3, f"${name}_3$", color="k",
                           ha="center", va="center", fontsize=10, zorder=8, clip_on=True))
    return art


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
    from . import LEG_COLORS, robot_points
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


def plot_acceleration_terms(kin: Kinematics, leg="A", ax=None, *, which="gamma10"):
    r"""Plot the four terms of eq. (17) in one leg's :math:`\gamma_{10}` (or :math:`\gamma_{32}`) and their sum.

    Parameters
    ----------
    kin : Kinematics
    leg : str or int
    ax : matplotlib Axes, optional
    which : {"gamma10", "gamma32"}

    Returns
    -------
    list of five Line2D (the four terms, then the total)

    Notes
    -----
    Eq. (17); the terms are those of :func:`~prp3lib.accelerations.acceleration_terms`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.2), np.linspace(0, 3, 11))
    >>> [l.get_label() for l in plot_acceleration_terms(kin, "A")][-1]
    'total'
    """
    if which not in ("gamma10", "gamma32"):
        raise ValueError(f"which must be 'gamma10' or 'gamma32', got {which!r}")
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots(figsize=(6.0, 4.0), layout="constrained")
    j = _leg(leg)
    col = 0 if which == "gamma10" else 1
    parts = acceleration_terms(kin)
    styles = {"translation": ("#56B4E9", "-"), "tangential": ("#E69F00", "--"),
              "centripetal": ("#CC79A7", "-."), "coriolis": ("#009E73", ":")}
    lines = []
    for name in ACCELERATION_TERMS:
        c, ls = styles[name]
        (ln,) = ax.plot(kin.t, parts[name][col][:, j], ls, color=c, lw=2, label=name.capitalize())
        lines.append(ln)
    total = kin.gamma10 if which == "gamma10" else kin.gamma32
    (ln,) = ax.plot(kin.t, total[:, j], "-", color="k", lw=1.2, label="total")
    lines.append(ln)
    sym = r"\gamma_{10}" if which == "gamma10" else r"\gamma_{32}"
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel(f"${sym}^{LEGS[j]}$ (m/s$^2$)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    return lines


def draw_virtual_motion(robot: Robot, q, key, leg, ax=None, *, scale=0.08):
    r"""Draw the robot at a pose with the virtual velocities of one motion of eq. (16).

    Arrows (``scale`` metres per m/s): the unit input at joint :math:`A_2` of
    the chosen leg (along :math:`e_j` for sets :math:`\mathcal A` and :math:`\mathcal Z`, along
    :math:`y_1 = \vec k\times e_j` for set :math:`\mathcal Y`) and the resulting virtual
    velocities of G and of the platform's vertices.

    Returns
    -------
    dict with the robot drawing ``robot`` and the arrow sets ``input`` and ``platform``.

    Notes
    -----
    Eq. (15)-(16).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> sorted(draw_virtual_motion(Robot(), (0.0, 0.0, 0.0), "a", "A"))
    ['input', 'platform', 'robot']
    """
    from . import LEG_COLORS, draw_robot, robot_points
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots(figsize=(5.5, 5.5), layout="constrained")
    j = _leg(leg)
    kin = inverse_kinematics(robot, PoseTrajectory(q), [0.0])
    vv = virtual_velocities(kin.geom, cof=kin.cof)
    vx, vy, w = virtual_twist(vv, key, j)[0]
    art = {"robot": draw_robot(robot, q, ax, labels=True, frames=False)}
    P = robot_points(robot, q)
    pts = np.vstack([P["G"][None, :], P["platform"]])
    rel = pts - P["G"]
    vel = np.stack([vx - w * rel[:, 1], vy + w * rel[:, 0]], axis=1)
    k = 1.0 / scale
    art["platform"] = ax.quiver(pts[:, 0], pts[:, 1], vel[:, 0], vel[:, 1], angles="xy",
                                scale_units="xy", scale=k, color="0.25", width=0.006, zorder=7,
                                label="virtual velocity of the platform")
    e = E_RAIL[j]
    u = e if key in ("a", "z") else np.array([-e[1], e[0]])
    A2 = P["joints"][j]
    art["input"] = ax.quiver([A2[0]], [A2[1]], [u[0]], [u[1]], angles="xy", scale_units="xy",
                             scale=k, color=LEG_COLORS[j], width=0.009, zorder=8,
                             label=f"unit input at $A_2$ of leg {LEGS[j]}")
    tips = np.vstack([pts + scale * vel, A2 + scale * u])           # keep every arrow in view
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    pad = 0.03 * robot.l0
    ax.set_xlim(min(x0, tips[:, 0].min() - pad), max(x1, tips[:, 0].max() + pad))
    ax.set_ylim(min(y0, tips[:, 1].min() - pad), max(y1, tips[:, 1].max() + pad))
    ax.legend(loc="lower left", fontsize=9)
    ax.set_title(f"set {SET_LABELS[key]}, leg {LEGS[j]}: $\\omega^v$ = {w:.3f} rad/s per m/s")
    return art


# ---------------------------------------------------------------------------
# drawings that name things: one leg dimensioned, free-body diagrams, the
# virtual motions as displaced robots
# ---------------------------------------------------------------------------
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


def _dimension(ax, p, q, offset, label, *, color="k", fontsize=10):
    """A dimension line from p to q, shifted by ``offset`` (a vector), with extension lines."""
    p, q, offset = (np.asarray(v, dtype=float) for v in (p, q, offset))
    art = [ax.plot(*np.stack([p, p + 1.15 * offset]).T, "-", color=color, lw=0.6)[0],
           ax.plot(*np.stack([q, q + 1.15 * offset]).T, "-", color=color, lw=0.6)[0]]
    art.append(ax.annotate("", xy=q + offset, xytext=p + offset,
                           arrowprops=dict(arrowstyle="<|-|>", color=color, lw=1.0,
                                           shrinkA=0, shrinkB=0, mutation_scale=10)))
    mid = 0.5 * (p + q) + 1.9 * offset
    art.append(ax.text(*mid, label, color=color, ha="center", va="center", fontsize=fontsize,
                       bbox=dict(fc="white", ec="none", pad=0.5)))
    return art


def _angle_arc(ax, centre, radius, a0, a1, label, *, color="k", fontsize=10, label_r=1.35):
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


def draw_leg_dimensions(robot: Robot, q=(0.06, 0.04, 0.3), leg="A", ax=None):
    r"""A dimensioned drawing of one leg: every variable of the leg named where it is measured.

    Shows the base edge from :math:`i_0` with the rail direction :math:`e_i`
    and its angle :math:`\alpha_i` from :math:`x_0`, the slider's place at the
    central configuration (a third of the edge from :math:`i_0`) and
    :math:`\lambda_{10}^i` from it, the pin :math:`A_1 = A_2`, the collar angle
    :math:`\varphi_{21}^i` between the edge direction at the central
    configuration and now, the edge direction :math:`d_i`, :math:`\lambda_{32}^i`
    from :math:`A_2` to :math:`A_3`. The frames of the leg are drawn by
    :func:`draw_leg_frames` (beside it in the book).

    Parameters
    ----------
    robot : Robot
    q : sequence of 3 floats
        Pose (xG, yG, phi); the default makes every dimension visible.
    leg : {"A", "B", "C"} or int
    ax : matplotlib Axes, optional

    Returns
    -------
    dict
        ``"values"``: the drawn :math:`\lambda_{10}, \varphi_{21}, \lambda_{32}`
        (m, rad, m) from :func:`robot_points`; ``"artists"``: list of artists.

    Notes
    -----
    Eq. (1) (:math:`\alpha_i`), (7) (:math:`\varphi_{21} = \phi`), (9)-(10).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> out = draw_leg_dimensions(Robot())
    >>> [round(v, 4) for v in out["values"]]
    [0.0579, 0.3, 0.0748]
    """
    import matplotlib.patches as mpatches
    ax = axes(ax, (BOOK_WIDTH, 5.2))
    j = _leg(leg)
    name = LEGS[j]
    col = LEG_COLORS[j]
    P = robot_points(robot, q)
    l0, e = robot.l0, E_RAIL[j]
    n = np.array([-e[1], e[0]])             # y1, into the base triangle
    i0, i1 = robot.r00[j], robot.r00[(j + 1) % 3]
    home = i0 + (l0 / math.sqrt(3.0)) * e   # the slider at the central configuration
    A1, A3, d = P["joints"][j], P["A3"][j], P["d"][j]
    lam10, lam32, phi = float(P["lam10"][j]), float(P["lam32"][j]), float(q[2])
    art = []
    # base edge, the whole robot faint behind
    draw_robot(robot, q, ax, labels=False, frames=False)
    for a in ax.patches:
        a.set_alpha(0.25)
    art += ax.plot(*np.stack([i0, i1]).T, "-", color="0.3", lw=3, zorder=2)
    art.append(ax.text(*(i0 + 0.45 * l0 * e + 0.03 * l0 * n), f"rail {name}", rotation=math.degrees(
        math.atan2(e[1], e[0])), rotation_mode="anchor", fontsize=10, color="0.3", ha="center"))
    art.append(ax.text(*(i0 - 0.06 * l0 * n - 0.04 * l0 * e), f"${name}_0$", ha="center",
                       va="center", fontsize=11))
    # e_i and alpha_i at i0
    art += _arrow(ax, i0, 0.35 * l0 * e, col, "", lw=2.0)
    art.append(ax.text(*(i0 + 0.3 * l0 * e - 0.07 * l0 * n), f"$e_{name}$", color=col, fontsize=11,
                       ha="center", va="center"))
    art += ax.plot(*np.stack([i0, i0 + 0.3 * l0 * np.array([1.0, 0.0])]).T, ":", color="0.3", lw=1.0)
    art.append(ax.text(*(i0 + 0.33 * l0 * np.array([1.0, 0.0])), "$x_0$", fontsize=10,
                       ha="left", va="center", color="0.3"))
    a_e = math.atan2(e[1], e[0])
    art += _angle_arc(ax, i0, 0.16 * l0, 0.0, a_e, rf"$\alpha_{name}$")
    # lambda10 from the one-third point, outside the base
    art += ax.plot([home[0]], [home[1]], "|", ms=14, mew=2, color="0.3")
    art += _dimension(ax, home, A1, -0.16 * l0 * n, rf"$\lambda_{{10}}^{name}$ = {1000 * lam10:.1f} mm")
    art += _dimension(ax, i0, home, -0.16 * l0 * n, r"$l_0/\sqrt{3}$")
    # the pin
    art += ax.plot([A1[0]], [A1[1]], "o", ms=9, mfc="white", mec=col, mew=2.5, zorder=9)
    art.append(ax.text(*(A1 - 0.2 * l0 * n + 0.05 * l0 * e), f"${name}_1 = {name}_2$", color=col,
                       fontsize=11, ha="center", va="center", fontweight="bold",
                       bbox=dict(fc="white", ec="none", alpha=0.85, pad=0.5)))
    # the platform edge through the collar: central direction, present direction, phi21
    a_d0 = robot.alpha[j] - math.pi / 3.0
    d0 = np.array([math.cos(a_d0), math.sin(a_d0)])
    art += ax.plot(*np.stack([A1 - 0.05 * l0 * d0, A1 + 0.42 * l0 * d0]).T, "--", color="0.4", lw=1.0)
    art += _arrow(ax, A1, 0.42 * l0 * d, "k", f"$d_{name}$", lw=1.6)
    art += _angle_arc(ax, A1, 0.3 * l0, a_d0, a_d0 + phi, rf"$\varphi_{{21}}^{name}$", label_r=1.25)
    # lambda32 from A2 to A3 along the edge, on the platform side
    art += ax.plot([A3[0]], [A3[1]], "D", ms=7, mfc=col, mec="k", zorder=9)
    nd = np.array([-d[1], d[0]])
    side = 1.0 if np.dot(P["G"] - A1, nd) > 0 else -1.0
    art += _dimension(ax, A1, A3, side * 0.1 * l0 * nd, rf"$\lambda_{{32}}^{name}$ = {1000 * lam32:.1f} mm")
    art.append(ax.text(*(A3 + side * 0.03 * l0 * nd - 0.07 * l0 * d), f"${name}_3$", fontsize=11,
                       ha="center", va="center"))
    pts = np.stack([i0, A1 + 0.25 * l0 * e, A3, home - 0.3 * l0 * n, A1 + 0.45 * l0 * d])
    lo, hi = pts.min(0) - 0.08 * l0, pts.max(0) + 0.08 * l0
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_axis_off()
    art.append(mpatches.Patch(color="none"))
    return {"values": (lam10, phi, lam32), "artists": art}


def leg_figure(robot: Robot, q=(0.06, 0.04, 0.3), leg="A"):
    r"""The book's drawing of one leg: dimensions (left, :func:`draw_leg_dimensions`) and frames (right).

    The right panel zooms on the leg and draws the in-plane axes of
    :math:`T_1, T_2, T_3` (:func:`draw_leg_frames`).

    Returns
    -------
    (Figure, dict)
        The figure and the output of :func:`draw_leg_dimensions`.

    Notes
    -----
    Eq. (1)-(3), (7), (9)-(10).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig, out = leg_figure(Robot())
    >>> len(fig.axes), bool(fig.get_size_inches()[0] <= BOOK_WIDTH)
    (2, True)
    """
    fig, (left, right) = book_figure(2, 5.0)
    out = draw_leg_dimensions(robot, q, leg, left)
    left.set_title("dimensions of leg " + LEGS[_leg(leg)], fontsize=10)
    draw_robot(robot, q, right, labels=False, frames=False)
    draw_leg_frames(robot, q, right, leg)
    P = robot_points(robot, q)
    c = 0.5 * (P["joints"][_leg(leg)] + P["A3"][_leg(leg)])
    h = 0.55 * robot.l0
    right.set_xlim(c[0] - h, c[0] + h)
    right.set_ylim(c[1] - h, c[1] + h)
    right.set_title("frames $T_1$, $T_2$ (dashed), $T_3$", fontsize=10)
    return fig, out


def free_body_loads(robot: Robot, traj, t, body, leg="A"):
    r"""The loads on one body at one instant, for a free-body diagram; base frame, N and N m.

    :math:`f_{10}, f_{21y}, f_{21z}` come from :func:`prp3lib.virtual_work.inverse_dynamics`
    (virtual work, eq. 23-25); the reactions that virtual work never needs
    (the rail's normal force :math:`n_{10}` and moment :math:`\mu_{10}`, the
    edge's normal force :math:`f_{32}` and moment :math:`\mu_{32}`) come from
    :func:`prp3lib.newton_euler.newton_euler`; the weights from the masses.

    Parameters
    ----------
    robot : Robot
    traj : trajectory
    t : float
        Time (s).
    body : {"slider", "collar", "platform"}
    leg : {"A", "B", "C"} or int
        The leg of the slider or collar (ignored for the platform).

    Returns
    -------
    list of dict
        One per load: ``symbol`` (LaTeX), ``point`` (2,) point of application
        (m), ``force`` (2,) N or None, ``moment`` N m (about ``point``) or None,
        ``value`` the signed scalar shown in the label.

    Notes
    -----
    Eq. (19), (23)-(25) and the Newton-Euler model of :mod:`prp3lib.newton_euler`.

    Examples
    --------
    >>> from prp3lib import CosineTrajectory
    >>> loads = free_body_loads(Robot(), CosineTrajectory(y_amp=0.025), 1.0, "slider")
    >>> [(L["symbol"], round(L["value"], 2)) for L in loads][:2]
    [('$f_{10}^A$', 31.2), ('$n_{10}^A$', 18.0)]
    """
    from ..newton_euler import newton_euler
    from ..virtual_work import inverse_dynamics
    if body not in ("slider", "collar", "platform"):
        raise ValueError(f"body must be 'slider', 'collar' or 'platform', got {body!r}")
    t = float(t)
    dyn = inverse_dynamics(robot, traj, [t])
    ne = newton_euler(robot, traj, [t])
    P = robot_points(robot, dyn.kin.q[:, 0])
    down = np.array([0.0, -1.0])
    if body == "platform":
        loads = []
        for i, name in enumerate(LEGS):
            n = np.array([-P["d"][i][1], P["d"][i][0]])
            A2 = P["joints"][i]
            loads.append(dict(symbol=f"$f_{{32}}^{name}$", point=A2, force=ne.f32[0, i] * n,
                              moment=None, value=float(ne.f32[0, i])))
            loads.append(dict(symbol=f"$\\mu_{{32}}^{name}$", point=A2, force=None,
                              moment=float(ne.m32[0, i]), value=float(ne.m32[0, i])))
        loads.append(dict(symbol="$m_3 g$", point=P["G"], force=robot.m3 * robot.g * down,
                          moment=None, value=robot.m3 * robot.g))
        return loads
    j = _leg(leg)
    name = LEGS[j]
    e = E_RAIL[j]
    y1 = np.array([-e[1], e[0]])
    A = P["joints"][j]
    f10, f21y, f21z = (float(v[0, j]) for v in (dyn.f10, dyn.f21y, dyn.f21z))
    if body == "slider":
        return [
            dict(symbol=f"$f_{{10}}^{name}$", point=A, force=f10 * e, moment=None, value=f10),
            dict(symbol=f"$n_{{10}}^{name}$", point=A, force=float(ne.n10[0, j]) * y1, moment=None,
                 value=float(ne.n10[0, j])),
            dict(symbol=f"$\\mu_{{10}}^{name}$", point=A, force=None, moment=float(ne.m10[0, j]),
                 value=float(ne.m10[0, j])),
            dict(symbol=f"$-f_{{21y}}^{name}$", point=A, force=-f21y * y1, moment=None, value=-f21y),
            dict(symbol=f"$-f_{{21z}}^{name}$", point=A, force=-f21z * e, moment=None, value=-f21z),
            dict(symbol="$m_1 g$", point=A, force=robot.m1 * robot.g * down, moment=None,
                 value=robot.m1 * robot.g),
        ]
    n = np.array([-P["d"][j][1], P["d"][j][0]])
    return [
        dict(symbol=f"$f_{{21y}}^{name}$", point=A, force=f21y * y1, moment=None, value=f21y),
        dict(symbol=f"$f_{{21z}}^{name}$", point=A, force=f21z * e, moment=None, value=f21z),
        dict(symbol=f"$-f_{{32}}^{name}$", point=A, force=-float(ne.f32[0, j]) * n, moment=None,
             value=-float(ne.f32[0, j])),
        dict(symbol=f"$-\\mu_{{32}}^{name}$", point=A, force=None, moment=-float(ne.m32[0, j]),
             value=-float(ne.m32[0, j])),
        dict(symbol="$m_2 g$", point=A, force=robot.m2 * robot.g * down, moment=None,
             value=robot.m2 * robot.g),
    ]


def draw_free_body(robot: Robot, traj, t, body, leg="A", ax=None, *, length=None):
    r"""A free-body diagram: the body cut free, every load an arrow at its point, labelled with its value.

    Forces are arrows of length proportional to their size (``scale`` m per N,
    the largest force ``length`` long), starting at their point of
    application; moments are curved arrows about their point (counter-
    clockwise for a positive value). Forces are labelled ``symbol = value N``.

    Parameters
    ----------
    robot, traj, t, body, leg
        As :func:`free_body_loads`.
    ax : matplotlib Axes, optional
    length : float, optional
        Drawn length of the largest force (m); default ``0.18 l0`` for a
        slider or collar, ``0.35 l0`` for the platform.

    Returns
    -------
    dict
        ``loads`` (from :func:`free_body_loads`), ``arrows``: one
        ``(annotation, load)`` pair per force, whose arrow runs from
        ``xytext`` to ``xy`` = ``point + scale * force``; ``scale``.

    Notes
    -----
    Eq. (19), (23)-(25) and the Newton-Euler model of :mod:`prp3lib.newton_euler`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import CosineTrajectory
    >>> fb = draw_free_body(Robot(), CosineTrajectory(y_amp=0.025), 1.0, "collar")
    >>> len(fb["arrows"]), round(float(fb["scale"]) * 1e3, 3)      # forces, mm per N
    (4, 2.381)
    """
    import matplotlib.patches as mpatches
    ax = axes(ax, (3.5, 3.5))
    loads = free_body_loads(robot, traj, t, body, leg)
    l0 = robot.l0
    fmax = max(np.linalg.norm(L["force"]) for L in loads if L["force"] is not None)
    if length is None:
        length = (0.35 if body == "platform" else 0.18) * l0
    scale = length / fmax
    q = pose_at(robot, traj, t)
    P = robot_points(robot, q)
    art = {"loads": loads, "arrows": [], "scale": scale, "labels": []}
    if body == "platform":
        ax.add_patch(mpatches.Polygon(P["platform"], closed=True, fc="#F0E442", ec="k", lw=1.2,
                                      alpha=0.5))
        ax.plot(*P["G"], "k+", ms=9, mew=2)
        ax.text(P["G"][0] + 0.03 * l0, P["G"][1] + 0.03 * l0, "$G$", fontsize=10)
        colors = {name: LEG_COLORS[i] for i, name in enumerate(LEGS)}
    else:
        j = _leg(leg)
        e = E_RAIL[j]
        A = P["joints"][j]
        ax.plot(*np.stack([A - 0.25 * l0 * e, A + 0.25 * l0 * e]).T, ":", color="0.5", lw=1.0)
        if body == "slider":
            ax.add_patch(mpatches.Polygon(_slider_corners(robot, j, A), closed=True,
                                          fc=LEG_COLORS[j], ec="k", alpha=0.6))
        else:
            d = P["d"][j]
            ax.plot(*np.stack([A - 0.05 * l0 * d, A + 0.05 * l0 * d]).T, "-", color=LEG_COLORS[j],
                    lw=6, solid_capstyle="butt", alpha=0.7)
        ax.plot(*A, "o", ms=7, mfc="white", mec=LEG_COLORS[j], mew=2, zorder=9)
        colors = {}
    small = []
    label_kw = dict(fontsize=9, ha="center", va="center", zorder=10, clip_on=False,
                    bbox=dict(fc="white", ec="none", alpha=0.8, pad=0.3))
    forces = [L for L in loads if L["force"] is not None]
    tips = {id(L): np.asarray(L["point"], float) + scale * L["force"] for L in forces}
    pts = [np.asarray(L["point"]) for L in loads] + list(tips.values())
    if body == "platform":
        pts += list(P["platform"])
    pts = np.array(pts)
    pad = 0.2 * l0
    ax.set_xlim(pts[:, 0].min() - pad, pts[:, 0].max() + pad)
    ax.set_ylim(pts[:, 1].min() - pad, pts[:, 1].max() + pad)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    drawn = []                                           # (start, tip) of every drawn arrow
    for L in forces:
        col = next((c for k, c in colors.items() if f"^{k}" in L["symbol"]), "k")
        p = np.asarray(L["point"], dtype=float)
        u = L["force"] / max(np.linalg.norm(L["force"]), 1e-300)
        # a force along another one at the same point is drawn beside it, not on top of it
        start = p
        for s0, t0 in drawn:
            v = t0 - s0
            if np.allclose(s0, p) and np.linalg.norm(v) > 0 and u @ v / np.linalg.norm(v) > 0.98:
                start = p + 0.06 * l0 * np.array([-u[1], u[0]])
        if start is not p:                               # a thin leader back to the point
            ax.plot(*np.stack([p, start]).T, "-", color=col, lw=0.8, zorder=8)
        tip = start + scale * L["force"]
        a = ax.annotate("", xy=tip, xytext=start, arrowprops=dict(
            arrowstyle="-|>", color=col, lw=1.6, shrinkA=0, shrinkB=0, mutation_scale=12), zorder=8)
        art["arrows"].append((a, L))
        drawn.append((start, tip))
    for (a, L), (start, tip) in zip(art["arrows"], drawn):
        col = a.arrow_patch.get_edgecolor()
        if L["symbol"].startswith("$-"):
            # the reaction of the other body: name it, and give the value of the action
            action = "$" + L["symbol"][2:]
            text = f"{L['symbol']} (reaction)\n{action} = {-L['value']:.2f} N"
        else:
            text = f"{L['symbol']} = {L['value']:.2f} N"
        art["labels"].append(ax.text(*tip, text, color=col, **label_kw))
    _place_labels(ax, art["labels"], drawn, l0)
    for L in loads:
        if L["force"] is not None:
            continue
        col = next((c for k, c in colors.items() if f"^{k}" in L["symbol"]), "k")
        p = np.asarray(L["point"], dtype=float)
        if abs(L["value"]) < 5e-4:
            small.append(f"{L['symbol']} = 0")
        else:
            r = 0.035 * l0 if body != "platform" else 0.05 * l0
            sgn = 1.0 if L["value"] >= 0 else -1.0
            art["labels"] += _angle_arc(ax, p, r, 0.25 * math.pi, 0.25 * math.pi + sgn * 1.5 * math.pi,
                                        "", color=col)
            art["labels"].append(ax.text(*(p + np.array([0.0, -2.2 * r])),
                                         f"{L['symbol']} = {L['value']:.3g} N m", color=col,
                                         **label_kw))
    if small:
        art["labels"].append(ax.text(0.02, 0.02, ", ".join(small) + " (N m)", transform=ax.transAxes,
                                     fontsize=9, ha="left", va="bottom"))
    return art


def _place_labels(ax, labels, arrows, size):
    """Move each label of ``arrows`` (start, tip pairs, same order) to the first free spot.

    Candidates: beyond the tip, then beside the tip on either side, then beside the
    middle of the arrow, at growing distances; a spot is free when the label's box
    meets no label placed before it and no arrow. The last candidate is kept when
    none is free.
    """
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    to_disp = ax.transData.transform
    samples = [to_disp(s + np.linspace(0.0, 1.0, 30)[:, None] * (t - s)) for s, t in arrows]
    placed = []
    for text, (s, t) in zip(labels, arrows):
        v = t - s
        u = v / max(np.linalg.norm(v), 1e-300)
        w = np.array([-u[1], u[0]])
        candidates = []
        for k in (1.0, 1.6, 2.4):
            d = 0.09 * size * k
            candidates += [t + d * u, t + d * w, t - d * w, s + 0.5 * v + d * w, s + 0.5 * v - d * w,
                           t + d * (u + w), t + d * (u - w)]
        for c in candidates:
            text.set_position(c)
            bb = text.get_window_extent(renderer).expanded(1.04, 1.1)
            if any(bb.overlaps(o) for o in placed):
                continue
            if any(bb.contains(*pt) for pts in samples for pt in pts):
                continue
            break
        placed.append(text.get_window_extent(renderer).expanded(1.04, 1.1))


def pose_at(robot: Robot, traj, t):
    """The pose (xG, yG, phi) of a trajectory at time t (s), as a (3,) array.

    Examples
    --------
    >>> from prp3lib import CosineTrajectory
    >>> pose_at(Robot(), CosineTrajectory(y_amp=0.025), 3.0).round(3).tolist()
    [0.0, 0.05, 0.0]
    """
    from ..trajectory import evaluate_motion
    return evaluate_motion(traj, np.array([float(t)]))[1][:, 0]


def draw_virtual_displacement(robot: Robot, q, key, leg="A", ax=None, *, step=0.03):
    r"""A virtual motion of eq. (16) drawn as the displaced robot over the real one.

    The real robot is drawn solid; the platform displaced by ``step`` times
    the virtual twist of the set (:func:`prp3lib.velocities.virtual_twist`) is
    drawn dashed, with the displaced joint :math:`A_2'` of the input leg. For
    set :math:`\mathcal A` the slider moves and the pin stays whole; for sets :math:`\mathcal Y` and :math:`\mathcal Z` the
    slider stays and the collar leaves it (across the rail for y, along it
    for z): the cut revolute joint is marked with a red cross and the gap
    :math:`A_1A_2'` drawn.

    Parameters
    ----------
    robot : Robot
    q : sequence of 3 floats
        Pose (xG, yG, phi).
    key : {"a", "y", "z"}
    leg : {"A", "B", "C"} or int
    ax : matplotlib Axes, optional
    step : float
        Size of the drawn displacement (m per unit input velocity).

    Returns
    -------
    dict
        ``twist`` (3,) the virtual twist per unit input, ``platform`` (3, 2)
        the displaced vertices, ``A2`` the displaced joint, ``cut`` (bool).

    Notes
    -----
    Eq. (15)-(16).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> out = draw_virtual_displacement(Robot(), (0.0, 0.0, 0.0), "y", "A")
    >>> out["cut"], out["twist"].round(3).tolist()
    (True, [-0.0, 0.333, 1.925])
    """
    import matplotlib.patches as mpatches
    if key not in ("a", "y", "z"):
        raise ValueError(f"key must be 'a', 'y' or 'z', got {key!r}")
    ax = axes(ax, (3.5, 3.5))
    j = _leg(leg)
    kin = inverse_kinematics(robot, PoseTrajectory(q), [0.0])
    vv = virtual_velocities(kin.geom, cof=kin.cof)
    tw = virtual_twist(vv, key, j)[0]
    draw_robot(robot, q, ax, labels=False, frames=False)
    P = robot_points(robot, q)
    G = P["G"]
    vx, vy, w = step * tw
    rel = P["platform"] - G
    moved = G + np.array([vx, vy]) + rel + w * np.stack([-rel[:, 1], rel[:, 0]], axis=1)
    ax.add_patch(mpatches.Polygon(moved, closed=True, fill=False, ec="k", lw=1.5, ls="--", zorder=6))
    e = E_RAIL[j]
    u = e if key in ("a", "z") else np.array([-e[1], e[0]])
    A1 = P["joints"][j]
    A2 = A1 + step * u
    col = LEG_COLORS[j]
    ax.plot(*A2, "o", ms=7, mfc="white", mec="k", mew=1.5, zorder=8)
    ax.annotate("", xy=A2, xytext=A1, arrowprops=dict(arrowstyle="-|>", color=col, lw=2,
                                                      shrinkA=0, shrinkB=0), zorder=9)
    cut = key in ("y", "z")
    away = np.array([e[1], -e[0]])                  # the rail's normal pointing away from G
    if away @ (A1 - G) < 0:
        away = -away
    if cut:
        ax.plot(*A1, "x", ms=12, mew=3, color="#B00020", zorder=10)
        # beside the rail, outside the platform, clear of the cross and of A2'
        ax.text(*(A1 + 0.3 * robot.l0 * away), "cut", color="#B00020", fontsize=10, ha="center",
                va="center", fontweight="bold", bbox=dict(fc="white", ec="none", pad=0.3), zorder=11)
    name = LEGS[j]
    ax.text(*(A2 + 0.22 * robot.l0 * u), f"${name}_2'$", fontsize=10, ha="center", va="center",
            bbox=dict(fc="white", ec="none", pad=0.3, alpha=0.85), zorder=11)
    what = {"a": f"slider {name} moves,\npin whole", "y": f"collar {name} leaves its\nslider across the rail",
            "z": f"collar {name} leaves its\nslider along the rail"}[key]
    ax.set_title(f"set {SET_LABELS[key]}: {what}", fontsize=10)
    ax.set_xlabel("")
    ax.set_ylabel("")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_xlim(G[0] - 1.0 * robot.l0, G[0] + 1.0 * robot.l0)
    ax.set_ylim(G[1] - 0.75 * robot.l0, G[1] + 1.12 * robot.l0)
    return {"twist": tw, "platform": moved, "A2": A2, "cut": cut}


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


# ---------------------------------------------------------------------------
# the worked examples of chapters 6 and 8: the incline and the two blocks
# ---------------------------------------------------------------------------
#: Colour of a force that works in the drawn virtual motion, and of one that does not.
WORKS, IDLE = "#000000", "#8C8C8C"


def _force(ax, start, vec, label, works, at=None):
    """A force arrow from ``start`` along ``vec``, its label at ``at`` (default: past the tip).

    A force that does no work in the drawn virtual motion is grey and dotted.
    """
    start, vec = np.asarray(start, dtype=float), np.asarray(vec, dtype=float)
    color = WORKS if works else IDLE
    arr = ax.annotate("", xy=start + vec, xytext=start,
                      arrowprops=dict(arrowstyle="-|>", color=color, lw=1.8, ls="-" if works else ":",
                                      shrinkA=0, shrinkB=0, mutation_scale=14), zorder=7)
    at = start + vec + 0.3 * vec / np.linalg.norm(vec) if at is None else np.asarray(at, dtype=float)
    txt = ax.text(*at, label, color=color, fontsize=10, ha="center", va="center", zorder=8)
    return arr, txt


def _virtual(ax, start, vec, label, at=None):
    """A virtual displacement: a thick dashed blue arrow and its label."""
    start, vec = np.asarray(start, dtype=float), np.asarray(vec, dtype=float)
    arr = ax.annotate("", xy=start + vec, xytext=start,
                      arrowprops=dict(arrowstyle="-|>", color=LEG_COLORS[0], lw=2.6, ls="--",
                                      shrinkA=0, shrinkB=0, mutation_scale=16), zorder=9)
    at = start + vec + 0.3 * vec / np.linalg.norm(vec) if at is None else np.asarray(at, dtype=float)
    txt = ax.text(*at, label, color=LEG_COLORS[0], fontsize=11, ha="center", va="center", zorder=9)
    return arr, txt


def _sketch_axes(ax, xlim, ylim):
    ax.set_aspect("equal")
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xticks([])
    ax.set_yticks([])
    for side in ax.spines.values():
        side.set_visible(False)


def draw_incline(m=2.0, beta=math.radians(30.0), s_ddot=1.0, ax=None, *, g=9.81):
    r"""The slider on an incline of chapter 6, drawn for its two virtual motions.

    Two panels. Left, the virtual displacement :math:`\delta s` along the incline:
    the push :math:`Q`, the weight :math:`m g` and the inertia force
    :math:`-m\ddot s` work, the normal force :math:`N` does not (grey, dotted).
    Right, the contact cut (red cross) and the virtual displacement :math:`\delta n`
    off the incline: :math:`N` and the weight work, :math:`Q` and :math:`-m\ddot s`
    do not. Each panel's title gives the one equation of its motion solved,
    with the value of :func:`prp3lib.incline.incline_virtual_work`.

    Parameters
    ----------
    m, beta, s_ddot, g : float
        As :func:`prp3lib.incline.incline_newton`; ``beta`` between 10 and 45
        degrees keeps the labels apart.
    ax : pair of matplotlib Axes, optional
        The two panels; a new figure of the book's width when None.

    Returns
    -------
    dict
        ``values`` (Q, N) in N; ``arrows``, per panel (``"s"``, ``"n"``), the pairs
        (arrow, label) by name (``"Q"``, ``"N"``, ``"W"``, ``"I"``, ``"delta"``);
        ``works``, per panel, the names of the forces drawn as working.

    Notes
    -----
    Beyond the paper: the principle behind eq. (23)-(25) on one body (the worked
    example of chapter 6).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> out = draw_incline()
    >>> [round(v, 2) for v in out["values"]], out["works"]["n"]
    ([11.81, 16.99], ['N', 'W'])
    """
    import matplotlib.patches as mpatches
    from ..incline import incline_virtual_work
    Q, N = incline_virtual_work(m, beta, s_ddot, g)
    if not math.radians(10.0) <= beta <= math.radians(45.0):
        raise ValueError(f"beta must be between 10 and 45 degrees for the sketch, got {beta!r} rad")
    if ax is None:
        ax = book_figure(2, 3.5)[1]
    t = np.array([math.cos(beta), math.sin(beta)])
    n = np.array([-math.sin(beta), math.cos(beta)])
    base = 2.4 * t                       # middle of the block's face on the incline
    C = base + 0.45 * n                  # the block's centre
    out = {"values": (Q, N), "arrows": {}, "works": {}}
    panels = (("s", r"$\delta s$ along the plane", rf"$Q = m(g\sin\beta + \ddot s)$ = {Q:.2f} N"),
              ("n", r"contact cut, $\delta n$ off the plane", rf"$N = m g\cos\beta$ = {N:.2f} N"))
    foot = -0.4 * t
    for a, (key, title, result) in zip(ax, panels):
        ground = np.array([foot, 5.4 * t, 5.4 * t + np.array([0.0, -1.4]), foot + np.array([0.0, -1.4])])
        a.add_patch(mpatches.Polygon(ground, closed=True, fc="#EBEBEB", ec="none", zorder=1))
        a.plot(*np.stack([foot, 5.4 * t]).T, "k-", lw=1.5, zorder=2)
        a.plot([foot[0], foot[0] + 1.5], [foot[1]] * 2, "k-", lw=0.8, zorder=2)
        _angle_arc(a, foot, 1.1, 0.0, beta, r"$\beta$", label_r=1.3)
        corners = np.array([base - 0.45 * t, base + 0.45 * t, base + 0.45 * t + 0.9 * n,
                            base - 0.45 * t + 0.9 * n])
        a.add_patch(mpatches.Polygon(corners, closed=True, fc="white", ec="k", lw=1.5, zorder=5))
        a.text(*(C + 0.24 * t + 0.12 * n), "$m$", ha="center", va="center", fontsize=10, zorder=6)
        along = key == "s"
        works = {"Q": along, "I": along, "W": True, "N": not along}
        arrows = {"Q": _force(a, C + 0.45 * t, 1.0 * t, "$Q$", works["Q"]),
                  "I": _force(a, C - 0.45 * t, -0.7 * t, r"$-m\ddot s$", works["I"],
                              at=C - 1.15 * t + 0.42 * n),
                  "W": _force(a, C, np.array([0.0, -1.25]), "$mg$", works["W"],
                              at=C + np.array([-0.42, -1.2])),
                  "N": _force(a, C + 0.45 * n, 0.9 * n, "$N$", works["N"])}
        if along:
            arrows["delta"] = _virtual(a, base + 0.75 * t - 0.45 * n, 1.2 * t, r"$\delta s$",
                                       at=base + 1.45 * t - 0.85 * n)
        else:
            arrows["delta"] = _virtual(a, base + 2.15 * t, 0.9 * n, r"$\delta n$")
            a.plot(*base, "x", ms=11, mew=2.5, color="#B00020", zorder=10)
        a.set_title(f"{title}\n{result}", fontsize=10)
        top = max(3.6, float((base + 2.15 * t + 1.3 * n)[1]) + 0.3, float(5.4 * t[1]) + 0.2)
        _sketch_axes(a, (-0.9, 5.0), (-1.1, top))
        out["arrows"][key] = arrows
        out["works"][key] = sorted(k for k, w in works.items() if w)
    return out


def draw_trammel(m_h=1.0, m_v=2.0, L=0.5, psi=math.radians(60.0), ax=None, *, g=9.81):
    r"""The two blocks joined by a rod of chapter 8, with their forces and a virtual motion.

    Block H on the horizontal rail, block V on the vertical one, the rod at the angle
    :math:`\psi`. Drawn: the push :math:`Q`, the weight :math:`m_V g` of block V, the
    rails' normal forces :math:`N_H`, :math:`N_V` (grey and dotted: they never work),
    and the virtual displacements of the rod-intact motion, :math:`\delta x_H` and
    :math:`\delta y_V`, in proportion (:func:`prp3lib.trammel.trammel_virtual_displacements`).
    The title gives :math:`Q` at rest by :func:`prp3lib.trammel.trammel_newton`. The
    arrows' lengths are not to scale of the forces.

    Parameters
    ----------
    m_h, m_v, L, g : float
        As :func:`prp3lib.trammel.trammel_virtual_work` (at rest).
    psi : float
        Rod angle (rad); between 40 and 70 degrees keeps the labels apart.
    ax : matplotlib Axes, optional

    Returns
    -------
    dict
        ``values`` (Q, f_r, N_H, N_V) in N; ``arrows`` the pairs (arrow, label) by name
        (``"Q"``, ``"W"``, ``"N_H"``, ``"N_V"``, ``"dx"``, ``"dy"``).

    Notes
    -----
    Beyond the paper: the worked example of chapter 8.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> out = draw_trammel()
    >>> [round(v, 2) for v in out["values"]]
    [11.33, 22.66, 29.43, 11.33]
    """
    import matplotlib.patches as mpatches
    from ..trammel import trammel_newton, trammel_virtual_displacements
    values = trammel_newton(m_h, m_v, L, psi, g=g)
    if not math.radians(40.0) <= psi <= math.radians(70.0):
        raise ValueError(f"psi must be between 40 and 70 degrees for the sketch, got {psi!r} rad")
    dx, dy = trammel_virtual_displacements(L, psi)
    ax = axes(ax, (4.0, 3.6))
    u = 1.0 / L                                         # the sketch is drawn for L = 1
    H = np.array([math.cos(psi), 0.0])
    V = np.array([0.0, math.sin(psi)])
    s = 0.09                                            # half side of a block
    ax.add_patch(mpatches.Rectangle((-0.45, -0.45), 1.95, 0.45 - s, fc="#EBEBEB", ec="none", zorder=1))
    ax.add_patch(mpatches.Rectangle((-0.45, -0.45), 0.45 - s, 1.65, fc="#EBEBEB", ec="none", zorder=1))
    ax.plot([-s, 1.5], [-s, -s], "k-", lw=1.2, zorder=2)
    ax.plot([-s, -s], [-s, 1.2], "k-", lw=1.2, zorder=2)
    ax.plot(*np.stack([H, V]).T, "-", color="#555555", lw=3, zorder=3)
    for P, name in ((H, "H"), (V, "V")):
        ax.add_patch(mpatches.Rectangle(P - s, 2 * s, 2 * s, fc="white", ec="k", lw=1.5, zorder=5))
        ax.text(*P, name, ha="center", va="center", fontsize=10, zorder=6)
    _angle_arc(ax, H, 0.24, math.pi - psi, math.pi, r"$\psi$", label_r=1.5)
    ax.text(*(0.5 * (H + V) + 0.09 * np.array([math.sin(psi), math.cos(psi)])), "$L$",
            fontsize=10, ha="center", va="center")
    arrows = {
        "Q": _force(ax, H + np.array([s + 0.32, 0.0]), np.array([-0.32, 0.0]), "$Q$", True,
                    at=H + np.array([s + 0.2, 0.08])),
        "W": _force(ax, V - np.array([0.0, s]), np.array([0.0, -0.3]), "$m_V g$", True,
                    at=V + np.array([0.0, -s - 0.4])),
        "N_H": _force(ax, H - np.array([0.0, s + 0.3]), np.array([0.0, 0.3]), "$N_H$", False,
                      at=H + np.array([0.2, -s - 0.22])),
        "N_V": _force(ax, V - np.array([s + 0.3, 0.0]), np.array([0.3, 0.0]), "$N_V$", False,
                      at=V + np.array([-s - 0.2, 0.1])),
        "dx": _virtual(ax, np.array([H[0] - s, -s - 0.12]), 0.55 * u * np.array([dx, 0.0]),
                       r"$\delta x_H$", at=np.array([H[0] - s + 0.27 * u * dx, -s - 0.24])),
        "dy": _virtual(ax, V + np.array([s + 0.1, 0.0]), 0.55 * u * np.array([0.0, dy]),
                       r"$\delta y_V$", at=V + np.array([s + 0.3, 0.32 * u * dy])),
    }
    ax.set_title(rf"rod intact: $\delta x_H = -L\sin\psi\,\delta\psi$, $\delta y_V = L\cos\psi\,\delta\psi$"
                 "\n" rf"at rest, $Q = m_V g\cot\psi$ = {values[0]:.2f} N", fontsize=10)
    _sketch_axes(ax, (-0.45, 1.5), (-0.45, 1.2))
    return {"values": values, "arrows": arrows}


def legend_above(ax):
    """Put the legend of ``ax`` in one row above the curves, where it hides no data.

    Returns
    -------
    Legend

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> lines = plot_legs(np.linspace(0, 1, 5), np.ones((5, 3)), symbol="f")
    >>> legend_above(lines[0].axes)._ncols
    3
    """
    lo, hi = ax.get_ylim()
    if ax.get_yscale() == "log":
        ax.set_ylim(lo, hi * (hi / lo) ** 0.35)
    else:
        ax.set_ylim(lo, hi + 0.3 * (hi - lo))
    return ax.legend(loc="upper center", ncols=3)


def plot_dynamics(dyn, *, height=5.6):
    r"""The four outputs of the inverse dynamics on one figure: :math:`f_{10}`, :math:`p_{10}`, :math:`f_{21y}`, :math:`f_{21z}`.

    Returns
    -------
    (Figure, (2, 2) array of Axes)

    Notes
    -----
    Eq. (23)-(25) and :math:`p_{10} = f_{10}v_{10}`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import CosineTrajectory, inverse_dynamics
    >>> dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 7))
    >>> fig, axs = plot_dynamics(dyn)
    >>> [ax.get_ylabel() for ax in axs.flat][:2]
    ['$f_{10}$ (N)', '$p_{10}$ (W)']
    """
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(2, 2, figsize=(BOOK_WIDTH, height), layout="constrained", sharex=True)
    plot_legs(dyn.kin.t, dyn.f10, axs[0, 0], symbol="f_{10}", unit="N", title="Actuator forces")
    plot_powers(dyn, axs[0, 1])
    plot_f21y(dyn, axs[1, 0])
    plot_f21z(dyn, axs[1, 1])
    for ax in axs.flat:
        ax.get_legend().remove()
        ax.title.set_fontsize(10)
    handles, labels = axs[0, 0].get_legend_handles_labels()
    fig.legend(handles, ["leg A", "leg B", "leg C"], loc="outside lower center", ncols=3)
    return fig, axs


def animation_html(anim, alt, caption=None):
    r"""The HTML of a matplotlib animation (``to_jshtml``) made accessible.

    matplotlib writes the frame as an ``<img>`` without ``alt`` and the frame
    slider as an ``<input type="range">`` without a label; screen readers then
    announce nothing useful (WCAG 2.1: 1.1.1, 4.1.2). This adds ``alt`` (what
    the animation shows) and an ``aria-label`` to the slider; with a caption
    it wraps the animation in a ``<figure>`` with a ``<figcaption>``, as the
    book's static figures are.

    Parameters
    ----------
    anim : matplotlib.animation.Animation
    alt : str
        What the animation shows, in words.
    caption : str, optional
        Plain-text caption shown under the animation.

    Returns
    -------
    str

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.2), np.linspace(0, 3, 5))
    >>> html = animation_html(animate_motion(Robot(), kin, frames=2), "the platform turns")
    >>> 'alt="the platform turns"' in html and 'aria-label="frame of the animation"' in html
    True
    >>> html = animation_html(animate_motion(Robot(), kin, frames=2), "turns", caption="A turn.")
    >>> html.startswith("<figure") and "<figcaption>A turn.</figcaption></figure>" in html
    True
    """
    import html as _html
    if not isinstance(alt, str) or not alt.strip():
        raise ValueError("alt must be a non-empty description of what the animation shows")
    text = anim.to_jshtml()
    text = text.replace('<img id="_anim_img', f'<img alt="{_html.escape(alt, quote=True)}" id="_anim_img')
    text = text.replace('type="range" class="anim-slider"',
                        'type="range" class="anim-slider" aria-label="frame of the animation"')
    if caption is not None:
        if not isinstance(caption, str) or not caption.strip():
            raise ValueError("caption must be a non-empty text, or None for no caption")
        text = (f'<figure class="prp3-animation">{text}'
                f"<figcaption>{_html.escape(caption)}</figcaption></figure>")
    return text


def draw_assembly(robot: Robot, lam10, mode=0, ax=None, *, labels=True):
    r"""Draw one of the two assemblies of the robot for given slider positions.

    Parameters
    ----------
    robot : Robot
    lam10 : sequence of 3 floats
        Slider positions (m), inside the strokes.
    mode : {0, 1}
        0: the robot's own pose (:func:`prp3lib.direct_kinematics.forward_kinematics`); 1: the other
        root of :math:`a\cos\phi + b\sin\phi = c`, the degenerate assembly at
        :math:`\phi = \pi/3` (the platform on the base, every edge on its rail).
    ax : matplotlib Axes, optional
    labels : bool
        Name the sliders and G, and give the orientation in the title.

    Returns
    -------
    dict of artists: ``base``, ``platform``, ``sliders``, ``collars``, ``G``, ``labels``, ``title``.

    Notes
    -----
    The sliders are drawn at their own positions (eq. 9), not from the pose, so that
    the degenerate assembly, where eq. (10) gives no unique joint values, is drawn too.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> art = draw_assembly(Robot(), (0.05, 0.0, -0.03), mode=1)
    >>> on_base = art["platform"].get_xy()[:3]              # the base triangle itself
    >>> bool(np.allclose(np.sort(on_base, axis=0), np.sort(Robot().r00, axis=0)))
    True
    """
    import matplotlib.patches as mpatches
    from ..direct_kinematics import assembly_modes
    if mode not in (0, 1):
        raise ValueError(f"draw_assembly: mode must be 0 (the robot's pose) or 1 (the other root), got {mode!r}")
    lam = np.asarray(lam10, dtype=float).reshape(3)
    m = assembly_modes(robot, lam)
    q = m.q[0, mode]
    P = robot_points(robot, q)
    joints = robot.r00 + (robot.l0 / math.sqrt(3.0) + lam)[:, None] * robot.e
    ax = axes(ax, (4.5, 4.5))
    art = {"base": mpatches.Polygon(robot.r00, closed=True, fill=False, lw=2.5, ec="0.35")}
    ax.add_patch(art["base"])
    style = (dict(fc="#F0E442", ec="k", lw=1.5, alpha=0.55) if mode == 0 else
             dict(fc="none", ec="k", lw=1.5, ls="--", hatch="//"))
    art["platform"] = mpatches.Polygon(P["platform"], closed=True, **style)
    ax.add_patch(art["platform"])
    art["sliders"], art["collars"] = [], []
    for i in range(3):
        sl = mpatches.Polygon(_slider_corners(robot, i, joints[i]), closed=True, fc=LEG_COLORS[i],
                              ec="k", lw=0.8, zorder=4)
        ax.add_patch(sl)
        art["sliders"].append(sl)
        (cl,) = ax.plot([joints[i, 0]], [joints[i, 1]], LEG_MARKERS[i], ms=7, mfc="white",
                        mec=LEG_COLORS[i], mew=2, zorder=5)
        art["collars"].append(cl)
    (art["G"],) = ax.plot([q[0]], [q[1]], "k+", ms=10, mew=2, zorder=6)
    art["labels"], art["title"] = [], None
    if labels:
        off = 0.1 * robot.l0
        for i, name in enumerate(LEGS):
            n = np.array([-E_RAIL[i][1], E_RAIL[i][0]])
            art["labels"].append(ax.text(*(joints[i] - off * n), f"${name}_1$", color=LEG_COLORS[i],
                                         ha="center", va="center", fontweight="bold"))
        art["labels"].append(ax.text(q[0] + 0.4 * off, q[1] + 0.4 * off, "$G$", ha="left"))
        what = "the robot's pose" if mode == 0 else "the other root"
        art["title"] = ax.set_title(f"{what}: $\\phi$ = {math.degrees(q[2]):.1f}°", fontsize=10)
    ax.set_xlim(-1.2 * robot.l0, 1.2 * robot.l0)
    ax.set_ylim(-1.25 * robot.l0, 1.15 * robot.l0)
    ax.set_aspect("equal")
    ax.set_xlabel("$x_0$ (m)")
    ax.set_ylabel("$y_0$ (m)")
    return art
