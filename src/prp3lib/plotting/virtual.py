"""The virtual motions of eq. (16): the virtual velocities drawn as arrows, or the robot
displaced along them.
"""

from __future__ import annotations

import numpy as np

from ..kinematics import inverse_kinematics
from ..robot import E_RAIL, LEGS, Robot, leg_index as _leg
from ..trajectory import PoseTrajectory
from ..velocities import virtual_twist, virtual_velocities
from .common import LEG_COLORS, SET_LABELS, axes
from .mechanism import draw_robot, robot_points

__all__ = ["draw_virtual_motion", "draw_virtual_displacement"]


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
