"""Drawings of the mechanism: the robot at a pose, its two assemblies, its motion animated.
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry import leg_geometry
from ..robot import E_RAIL, LEGS, Robot
from .common import LEG_COLORS, LEG_MARKERS, axes

__all__ = ["robot_points", "slider_corners", "draw_robot", "update_robot", "pose_at", "draw_assembly",
           "animate_motion", "animation_html"]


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


def slider_corners(robot: Robot, i, joint):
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
        sl = mpatches.Polygon(slider_corners(robot, i, J), closed=True, fc=col, ec="k", lw=0.8, zorder=4)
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
        art["sliders"][i].set_xy(slider_corners(robot, i, J))
        art["collars"][i].set_data([J[0]], [J[1]])
    art["G"].set_data([P["G"][0]], [P["G"][1]])
    return art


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
        sl = mpatches.Polygon(slider_corners(robot, i, joints[i]), closed=True, fc=LEG_COLORS[i],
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
