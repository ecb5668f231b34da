r"""Small quantities and drawings used by the first chapters of the book (ch. 1-4).

Everything here is built on the core modules (:mod:`prp3lib.robot`,
:mod:`prp3lib.frames`, :mod:`prp3lib.geometry`, :mod:`prp3lib.velocities`,
:mod:`prp3lib.singularities`) and adds what a lecture needs on top of them:

* counting: :func:`mobility_planar` (Gruebler's formula);
* closed forms that the book derives by hand and uses as checks:
  :func:`translation_shift`, :func:`lam32_sum`, :func:`type_ii_measure_phi`;
* the constant-orientation workspace as an exact polygon:
  :func:`workspace_polygon`, :func:`workspace_area`, :func:`reach`;
* the conditioning of the inverse Jacobian at a pose: :func:`condition_number`;
* drawings that complete :func:`prp3lib.plotting.draw_robot`:
  :func:`draw_platform_frame`, :func:`draw_leg_frames`, :func:`draw_force_lines`.
"""

from __future__ import annotations

import math

import numpy as np

from .frames import a10, a20, a30
from .geometry import leg_geometry
from .robot import E_RAIL, LEGS, SQRT3, Robot

__all__ = ["mobility_planar", "translation_shift", "lam32_sum", "type_ii_measure_phi",
           "workspace_polygon", "workspace_area", "reach", "condition_number",
           "draw_platform_frame", "draw_leg_frames", "draw_force_lines"]


# ---------------------------------------------------------------------------
# counting
# ---------------------------------------------------------------------------
def mobility_planar(n_links, joint_freedoms):
    r"""Mobility of a planar linkage by Gruebler's formula.

    Parameters
    ----------
    n_links : int
        Number of links, the fixed base included.
    joint_freedoms : sequence of int
        Freedom of each joint (1 for a revolute or a prismatic joint).

    Returns
    -------
    int
        :math:`M = 3(n - 1) - \sum_j (3 - f_j)`, which is
        :math:`3(n-1) - 2j` when every joint has one freedom.

    Notes
    -----
    Sect. 2 of the paper: seven moving bodies (three sliders, three collars,
    the platform), three revolute and six prismatic joints. The formula only
    counts; special geometries (the singularities of eq. 14) can change the
    actual mobility locally.

    Examples
    --------
    >>> mobility_planar(8, [1] * 9)     # 3-PRP: base + 7 bodies, 9 one-freedom joints
    3
    >>> mobility_planar(4, [1] * 4)     # a four-bar linkage
    1
    """
    n = int(n_links)
    if n < 1:
        raise ValueError(f"n_links must be >= 1 (the base counts), got {n_links!r}")
    f = [int(x) for x in joint_freedoms]
    if any(x < 1 or x > 2 for x in f):
        raise ValueError(f"a planar joint has 1 or 2 freedoms, got {joint_freedoms!r}")
    return 3 * (n - 1) - sum(3 - x for x in f)


# ---------------------------------------------------------------------------
# closed forms
# ---------------------------------------------------------------------------
def _cross(a, b):
    """2-D cross product a_x b_y - a_y b_x along the last axis."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def translation_shift(phi, delta):
    r"""Change of the joint values when the platform is translated by :math:`\Delta` at fixed :math:`\phi`.

    Parameters
    ----------
    phi : float
        Platform orientation (rad), away from the type I orientations.
    delta : sequence of 2 floats
        Translation :math:`\Delta = (\Delta x, \Delta y)` of G (m).

    Returns
    -------
    dlam10, dlam32 : ndarray, shape (3,)
        :math:`\Delta\lambda_{10}^i = (\Delta\times d_i)/\sin(\phi-\pi/3)` and
        :math:`\Delta\lambda_{32}^i = (e_i\times\Delta)/\sin(\phi-\pi/3)` (m),
        legs A, B, C.

    Notes
    -----
    Eq. (10) is linear in :math:`(x_0^G, y_0^G)` at fixed :math:`\phi`, and a
    translation adds :math:`\Delta` to every right-hand side; Cramer's rule with
    the determinant :math:`e_i\times d_i = \sin(\phi-\pi/3)` gives the shifts.
    Since :math:`\sum_i e_i = 0`, the shifts of :math:`\lambda_{32}` add up to zero.

    Examples
    --------
    >>> d10, d32 = translation_shift(0.0, (0.0, 0.05))
    >>> d10.round(5).tolist()       # vertical: (y / sqrt3) (2, -1, -1)
    [0.05774, -0.02887, -0.02887]
    >>> abs(float(d32.sum())) < 1e-15
    True
    """
    phi = float(phi)
    delta = np.asarray(delta, dtype=float).reshape(2)
    D = math.sin(phi - math.pi / 3.0)
    if abs(D) < 1e-12:
        raise ValueError(f"phi = {phi} is a type I orientation: sin(phi - pi/3) = 0")
    ang = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0]) + phi - math.pi / 3.0
    d = np.stack([np.cos(ang), np.sin(ang)], axis=1)
    dlam10 = _cross(np.broadcast_to(delta, (3, 2)), d) / D
    dlam32 = _cross(E_RAIL, np.broadcast_to(delta, (3, 2))) / D
    return dlam10, dlam32


def lam32_sum(robot: Robot, phi):
    r"""Closed form of :math:`\sum_i \lambda_{32}^i` (m), the same at every position of G.

    Notes
    -----
    From eq. (10) at G = O, :math:`\lambda_{32}^i\sin(\phi-\pi/3) =
    l_0/2 + (l_0/\sqrt3)\sin(\phi - 2\pi/3)` for every leg, and a translation
    does not change the sum (:func:`translation_shift`); hence
    :math:`\sum_i\lambda_{32}^i = \tfrac{\sqrt3}{2}l_0 + \tfrac32 l_0\tan\tfrac{\phi-\pi/3}{2}`.

    Examples
    --------
    >>> round(float(lam32_sum(Robot(), 0.0)), 12)
    0.0
    >>> round(float(lam32_sum(Robot(), np.pi / 6)), 5)     # 3 x 0.04641 m
    0.13923
    """
    phi = np.asarray(phi, dtype=float)
    return 0.5 * SQRT3 * robot.l0 + 1.5 * robot.l0 * np.tan(0.5 * (phi - math.pi / 3.0))


def type_ii_measure_phi(phi):
    r"""Closed form of the normalised type II measure, :math:`-\sqrt3\tan\frac{\phi - \pi/3}{2}`.

    It equals :func:`prp3lib.velocities.type_ii_measure` at every position of G:
    1 at :math:`\phi = 0`, zero at :math:`\phi = \pi/3`, a pole at
    :math:`\phi = -2\pi/3`. It does not depend on :math:`l_0`.

    Notes
    -----
    :math:`\det K` is proportional to :math:`\sqrt3 l_0/2 - \sum_i\lambda_{32}^i`
    (see :mod:`prp3lib.singularities`), with the sum of :func:`lam32_sum`.

    Examples
    --------
    >>> round(float(type_ii_measure_phi(0.0)), 12)
    1.0
    >>> round(float(type_ii_measure_phi(-np.pi / 6)), 4)    # sqrt(3)
    1.7321
    """
    phi = np.asarray(phi, dtype=float)
    return -SQRT3 * np.tan(0.5 * (phi - math.pi / 3.0))


# ---------------------------------------------------------------------------
# the constant-orientation workspace, exactly
# ---------------------------------------------------------------------------
def _affine_joints(robot, phi):
    """Joint values as affine functions of G at fixed phi: lam = A @ (x, y) + b, 6 rows."""
    q = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [phi, phi, phi]])
    g = leg_geometry(robot, q, check=False)
    lam = np.concatenate([g.lam10, g.lam32], axis=1)        # (3 samples, 6 joints)
    b = lam[0]
    A = np.stack([lam[1] - b, lam[2] - b], axis=1)          # (6, 2)
    return A, b


def _clip(poly, a, c):
    """Keep the part of a convex polygon where a . p <= c (Sutherland-Hodgman, one edge)."""
    out = []
    n = len(poly)
    for k in range(n):
        P, Q = poly[k], poly[(k + 1) % n]
        fp, fq = a @ P - c, a @ Q - c
        if fp <= 0.0:
            out.append(P)
        if fp * fq < 0.0:
            out.append(P + (fp / (fp - fq)) * (Q - P))
    return out


def workspace_polygon(robot: Robot, phi=0.0):
    r"""The constant-orientation workspace of G as an exact convex polygon.

    Parameters
    ----------
    robot : Robot
    phi : float
        Platform orientation (rad), not a type I orientation.

    Returns
    -------
    ndarray, shape (M, 2)
        Vertices (m), counter-clockwise; empty (0, 2) when nothing is reachable.

    Notes
    -----
    At fixed :math:`\phi` every joint value of eq. (10) is an affine function of
    :math:`(x_0^G, y_0^G)`, so each stroke limit of
    :class:`~prp3lib.robot.Robot` is a half-plane and the workspace is the
    intersection of twelve half-planes. :func:`prp3lib.singularities.workspace_map`
    samples the same set on a grid.

    The workspace is empty for :math:`-\pi < \phi \le -\pi/3`; it shrinks to
    a point at :math:`\phi = -\pi/3, \pi/3, \pi`, and at
    :math:`\phi = 2\pi/3` it is the same triangle as at :math:`\phi = 0`,
    on the other side of the singularity at :math:`\pi/3`.

    Examples
    --------
    >>> P = workspace_polygon(Robot(), 0.0)       # at phi = 0: the platform's own triangle
    >>> len(P), bool(np.allclose(np.sort(P[:, 1]), [-0.15, -0.15, 0.3]))
    (3, True)
    >>> len(workspace_polygon(Robot(), 2 * np.pi / 3)), len(workspace_polygon(Robot(), -1.2))
    (3, 0)
    """
    phi = float(phi)
    if abs(math.sin(phi - math.pi / 3.0)) < 1e-3:
        raise ValueError(f"phi = {phi:.6g} rad is (near) a type I orientation: the workspace is degenerate")
    A, b = _affine_joints(robot, phi)
    big = 10.0 * robot.l0
    poly = [np.array(p, dtype=float) for p in ((-big, -big), (big, -big), (big, big), (-big, big))]
    lo, hi = robot.lam_min, robot.lam_max
    for k in range(6):
        for a, c in ((A[k], hi - b[k]), (-A[k], b[k] - lo)):
            poly = _clip(poly, a, c)
            if not poly:
                return np.zeros((0, 2))
    P = np.array(poly)
    # drop repeated vertices (a clip through an existing vertex) and collinear ones
    tol = 1e-12 * robot.l0
    keep = [0] + [k for k in range(1, len(P)) if np.linalg.norm(P[k] - P[k - 1]) > tol]
    P = P[keep]
    if len(P) > 1 and np.linalg.norm(P[-1] - P[0]) <= tol:
        P = P[:-1]
    if len(P) > 3:
        prev, nxt = np.roll(P, 1, axis=0), np.roll(P, -1, axis=0)
        turn = _cross(P - prev, nxt - P)
        P = P[np.abs(turn) > 1e-12 * robot.l0 ** 2]
    return P


def workspace_area(robot: Robot, phi=0.0):
    r"""Area (m^2) of the constant-orientation workspace of G, from :func:`workspace_polygon`.

    Notes
    -----
    Eq. (10) and the stroke limits; shoelace formula on the exact polygon. At
    :math:`\phi = 0` the workspace is the platform's triangle, of area
    :math:`\tfrac{\sqrt3}{4}l^2 = \tfrac{3\sqrt3}{4}l_0^2`.

    Examples
    --------
    >>> round(workspace_area(Robot(), 0.0), 5), round(3 * math.sqrt(3) / 4 * 0.3**2, 5)
    (0.11691, 0.11691)
    """
    P = workspace_polygon(robot, phi)
    if len(P) < 3:
        return 0.0
    x, y = P[:, 0], P[:, 1]
    return float(0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def reach(robot: Robot, direction, phi=0.0, start=(0.0, 0.0)):
    r"""How far G can travel from ``start`` along ``direction`` at fixed :math:`\phi` before a joint hits a stroke end.

    Parameters
    ----------
    robot : Robot
    direction : sequence of 2 floats
        Direction of travel (normalised here).
    phi : float
        Platform orientation (rad).
    start : sequence of 2 floats
        Starting position of G (m), inside the strokes.

    Returns
    -------
    float
        Distance (m).

    Notes
    -----
    Eq. (10) is affine in the position of G, so each of the six joint values
    varies linearly along the ray and the first stroke end is found exactly.

    Examples
    --------
    >>> round(reach(Robot(), (0.0, -1.0)), 6)   # straight down from O: l0 / 2
    0.15
    >>> round(reach(Robot(), (0.0, 1.0)), 6)    # straight up: l0
    0.3
    """
    u = np.asarray(direction, dtype=float).reshape(2)
    nu = float(np.linalg.norm(u))
    if not (nu > 0.0 and math.isfinite(nu)):
        raise ValueError(f"direction must be a non-zero finite 2-vector, got {direction!r}")
    u = u / nu
    A, b = _affine_joints(robot, float(phi))
    p0 = np.asarray(start, dtype=float).reshape(2)
    lam0 = A @ p0 + b
    slope = A @ u
    lo, hi = robot.lam_min, robot.lam_max
    tol = 1e-12
    if np.any(lam0 < lo - tol) or np.any(lam0 > hi + tol):
        raise ValueError(f"start {tuple(p0)} is outside the strokes at phi = {phi}")
    s = np.inf
    for l, k in zip(lam0, slope):
        if k > tol:
            s = min(s, (hi - l) / k)
        elif k < -tol:
            s = min(s, (lo - l) / k)
    return float(max(s, 0.0))


# ---------------------------------------------------------------------------
# conditioning
# ---------------------------------------------------------------------------
def condition_number(robot: Robot, q, length=None):
    r"""Condition number of the inverse Jacobian, the rotation column divided by a length, (N,).

    Parameters
    ----------
    robot : Robot
    q : array_like, shape (3, N)
        Platform poses.
    length : float, optional
        Characteristic length L (m) that makes the columns of
        :math:`J^{-1}` share units (:math:`L\dot\phi` is a speed); default ``l0``.

    Notes
    -----
    Eq. (14) collected over the legs gives :math:`J^{-1}`
    (:func:`prp3lib.velocities.inverse_jacobian`); this is the quantity
    mapped by :func:`prp3lib.plotting.plot_condition_map`. At the central
    configuration the singular values are :math:`\sqrt2, \sqrt2, 1/\sqrt3`,
    so :math:`\kappa = \sqrt6`.

    Examples
    --------
    >>> round(float(condition_number(Robot(), np.zeros((3, 1)))[0]), 4), round(math.sqrt(6), 4)
    (2.4495, 2.4495)
    """
    from .velocities import inverse_jacobian
    L = robot.l0 if length is None else float(length)
    if not (L > 0.0 and math.isfinite(L)):
        raise ValueError(f"length must be a positive length, got {length!r}")
    Jinv = inverse_jacobian(robot, np.asarray(q, dtype=float).reshape(3, -1)).copy()
    Jinv[:, :, 2] /= L
    return np.linalg.cond(Jinv)


# ---------------------------------------------------------------------------
# drawings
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
