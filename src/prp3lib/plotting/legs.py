"""Drawings that name the parts of a leg: the frames of eq. (2)-(6) and one leg dimensioned.
"""

from __future__ import annotations

import math

import numpy as np

from ..frames import a10, a20, a30
from ..robot import E_RAIL, LEGS, Robot, leg_index as _leg
from .common import BOOK_WIDTH, LEG_COLORS, angle_arc, axes, book_figure
from .mechanism import draw_robot, robot_points

__all__ = ["draw_platform_frame", "draw_leg_frames", "draw_leg_dimensions", "leg_figure"]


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
    art += angle_arc(ax, i0, 0.16 * l0, 0.0, a_e, rf"$\alpha_{name}$")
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
    art += angle_arc(ax, A1, 0.3 * l0, a_d0, a_d0 + phi, rf"$\varphi_{{21}}^{name}$", label_r=1.25)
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
