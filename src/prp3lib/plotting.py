r"""Figures for the book and the widgets.

Every function takes an optional ``ax`` (a new figure is made when it is
``None``), returns the artists it drew, and never calls ``plt.show()``.
Colours are fixed per leg (A, B, C) across the whole book.
"""

from __future__ import annotations

import math

import numpy as np

from .accelerations import ACCELERATION_TERMS, acceleration_terms
from .frames import a10, a20, a30
from .geometry import leg_geometry
from .kinematics import Kinematics, inverse_kinematics
from .robot import E_RAIL, LEGS, Robot, leg_index as _leg
from .trajectory import PoseTrajectory
from .velocities import virtual_twist, virtual_velocities

__all__ = ["LEG_COLORS", "robot_points", "draw_robot", "update_robot", "plot_legs",
           "plot_powers", "plot_f21y", "plot_f21z", "plot_workspace", "plot_singularity_measures",
           "plot_condition_map",
           "animate_motion", "show_message", "plot_residual", "draw_platform_frame", "draw_leg_frames", "draw_force_lines", "plot_acceleration_terms", "draw_virtual_motion"]

#: One colour per leg, A, B, C (colour-blind safe).
LEG_COLORS = ("#0072B2", "#D55E00", "#009E73")


def _axes(ax, figsize=(6.0, 4.0)):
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
    ax = _axes(ax, (5.5, 5.5))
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
        (cl,) = ax.plot([J[0]], [J[1]], "o", ms=7, mfc="white", mec=col, mew=2, zorder=5)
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
    ax = _axes(ax)
    values = np.asarray(values)
    lines = []
    styles = ("-", "--", "-.")
    for i, name in enumerate(LEGS):
        lab = f"${symbol}^{name}$" if symbol else f"leg {name}"
        (ln,) = ax.plot(t, values[:, i], styles[i], color=LEG_COLORS[i], lw=2, label=lab)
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


def plot_workspace(robot: Robot, phi=0.0, ax=None, *, n=161, outline=True):
    r"""Constant-orientation workspace: the positions of G reachable within the strokes.

    Returns
    -------
    dict with the filled contour ``region`` and, if ``outline``, the robot drawing ``robot``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> sorted(plot_workspace(Robot(), 0.0, n=41))
    ['boundary', 'legend', 'region', 'robot']
    """
    from .singularities import workspace_map
    ax = _axes(ax, (5.5, 5.5))
    m = workspace_map(robot, phi, n=n)
    art = {}
    art["robot"] = draw_robot(robot, (0.0, 0.0, phi), ax, labels=False, frames=False) if outline else None
    art["region"] = ax.contourf(m.x, m.y, m.inside.astype(float), levels=[0.5, 1.5], colors=["#56B4E9"], alpha=0.45)
    art["boundary"] = ax.contour(m.x, m.y, m.margin, levels=[0.0], colors=["#0072B2"], linewidths=1.5)
    from matplotlib.patches import Patch
    handles = [Patch(fc="#56B4E9", alpha=0.45, ec="#0072B2", label="workspace of $G$")]
    if outline:
        handles.append(Patch(fc="#F0E442", alpha=0.55, ec="k", label="platform with $G$ at $O$"))
    art["legend"] = ax.legend(handles=handles, loc="upper right", fontsize="small")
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
    from .singularities import type_i_measure
    from .velocities import type_ii_measure
    ax = _axes(ax, (7.0, 4.0))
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
    from .singularities import workspace_map
    from .velocities import inverse_jacobian
    ax = _axes(ax, (6.0, 5.0))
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
    ax = _axes(ax, (5.0, 5.0))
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
    ax = _axes(ax)
    r = np.abs(np.asarray(residual, dtype=float))
    r = np.maximum(r, np.finfo(float).tiny)
    if r.ndim == 1:
        r = r[:, None]
    lines = []
    for i in range(r.shape[1]):
        name = f"leg {LEGS[i]}" if r.shape[1] == 3 else label
        (ln,) = ax.semilogy(t, r[:, i], color=LEG_COLORS[i % 3], lw=1.5, label=name)
        lines.append(ln)
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    _legend_outside(ax)
    return lines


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
    from .plotting import LEG_COLORS, robot_points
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
    from .plotting import LEG_COLORS, robot_points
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
    from .plotting import LEG_COLORS, robot_points
    P = robot_points(robot, q)
    h = 1.2 * robot.l0 if half_length is None else float(half_length)
    lines = []
    for i, name in enumerate(LEGS):
        d = P["d"][i]
        n = np.array([-d[1], d[0]])
        J = P["joints"][i]
        ends = np.stack([J - h * n, J + h * n])
        (ln,) = ax.plot(ends[:, 0], ends[:, 1], ":", color=LEG_COLORS[i], lw=2.0, zorder=3,
                        label=f"force line {name}")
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
    the chosen leg (along :math:`e_j` for sets a and z, along
    :math:`y_1 = \vec k\times e_j` for set y) and the resulting virtual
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
    from .plotting import LEG_COLORS, draw_robot, robot_points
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
    ax.legend(loc="lower left", fontsize=8)
    ax.set_title(f"set {key}, leg {LEGS[j]}: $\\omega^v$ = {w:.3f} rad/s per m/s")
    return art
