"""Free-body diagrams: a body of the robot cut free with its loads, and the worked examples
of chapters 6 and 8 (the slider on an incline, two blocks joined by a rod).
"""

from __future__ import annotations

import math

import numpy as np

from ..robot import E_RAIL, LEGS, Robot, leg_index as _leg
from .common import LEG_COLORS, angle_arc, axes, book_figure
from .mechanism import pose_at, robot_points, slider_corners

__all__ = ["free_body_loads", "draw_free_body", "draw_incline", "draw_trammel"]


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
            ax.add_patch(mpatches.Polygon(slider_corners(robot, j, A), closed=True,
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
            art["labels"] += angle_arc(ax, p, r, 0.25 * math.pi, 0.25 * math.pi + sgn * 1.5 * math.pi,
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
        angle_arc(a, foot, 1.1, 0.0, beta, r"$\beta$", label_r=1.3)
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
    angle_arc(ax, H, 0.24, math.pi - psi, math.pi, r"$\psi$", label_r=1.5)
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
