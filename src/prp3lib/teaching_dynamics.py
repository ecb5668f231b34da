r"""Small teaching helpers for the chapters on accelerations, virtual velocities, wrenches and virtual work.

Nothing here changes the model of :mod:`prp3lib.accelerations`,
:mod:`prp3lib.velocities`, :mod:`prp3lib.wrenches` or
:mod:`prp3lib.virtual_work`. The functions take those results apart (the
terms of eq. 17, the three terms of eq. 23-25), express them in the base
frame, or compute the same quantity by a second, independent route (the
rigid-body acceleration of a platform point, the statics from the potential
energy), so that a chapter can show, plot and check them without doing
mechanics in the notebook.

Conventions are those of :mod:`prp3lib.robot`: planar, :math:`y_0` up,
columns are legs A, B, C.
"""

from __future__ import annotations

import html

import numpy as np

from .accelerations import joint_accelerations
from .frames import a10, a20, a21, a30, u2, u3
from .kinematics import Kinematics, inverse_kinematics
from .robot import E_RAIL, LEGS, Robot
from .trajectory import PoseTrajectory
from .velocities import inverse_jacobian, virtual_velocities
from .wrenches import inertia_wrench, planar_wrenches, weight_wrench, wrench_tree

__all__ = ["ACCELERATION_TERMS", "acceleration_terms", "plot_acceleration_terms",
           "joint_accelerations_base", "platform_point_acceleration", "virtual_twist", "Table",
           "virtual_velocity_table", "draw_virtual_motion", "body_wrenches_base", "wrench_table",
           "TreeComponents", "tree_components", "virtual_work_terms", "virtual_work_table",
           "forces_table", "printed_joint_forces", "static_actuator_forces"]

#: Names of the four right-hand terms of eq. (17), in the order of :func:`acceleration_terms`.
ACCELERATION_TERMS = ("translation", "tangential", "centripetal", "coriolis")


def _leg(leg):
    return LEGS.index(leg) if isinstance(leg, str) else int(leg)


def _solve(geom, bx, by):
    """Solve a e_i + b d_i = (bx, by) leg by leg (the 2x2 system of eq. 10, 14, 17)."""
    e = E_RAIL
    invD = (1.0 / geom.D)[:, None]
    return (bx * geom.dy - by * geom.dx) * invD, (e[:, 0] * by - e[:, 1] * bx) * invD


# ---------------------------------------------------------------------------
# Accelerations, eq. (17)-(18)
# ---------------------------------------------------------------------------

def acceleration_terms(kin: Kinematics):
    r"""The slider and collar accelerations split into the four terms of eq. (17).

    The right side of eq. (17) is the acceleration of the platform point that
    coincides with :math:`A_2`, plus the Coriolis term of the collar sliding on
    the turning edge. Since the 2x2 system is linear, each term gives its own
    share of :math:`(\gamma_{10}, \gamma_{32})`:

    ``translation``
        :math:`\ddot{\vec r}^G_0`
    ``tangential``
        :math:`\ddot\phi\,\vec k\times(A_1-G)`
    ``centripetal``
        :math:`-\dot\phi^2 (A_1-G)`
    ``coriolis``
        :math:`-2 v_{32}\dot\phi\,\vec k\times d_i`

    Parameters
    ----------
    kin : Kinematics

    Returns
    -------
    dict
        ``{name: (gamma10_part, gamma32_part)}``, each part (N, 3) in m/s^2;
        the four parts add up to ``kin.gamma10`` and ``kin.gamma32``.

    Notes
    -----
    Eq. (17), right-hand side term by term.

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=np.pi / 12), [1.5])
    >>> parts = acceleration_terms(kin)
    >>> total = sum(parts[k][0] for k in ACCELERATION_TERMS)
    >>> bool(np.allclose(total, kin.gamma10))
    True
    >>> round(float(parts["coriolis"][0][0, 0]), 5)   # leg A, m/s^2
    -0.01868
    """
    g = kin.geom
    ax, ay, eps = kin.qdd
    w = kin.qd[2][:, None]
    eps = eps[:, None]
    zero = np.zeros_like(g.rx)
    rhs = {
        "translation": (ax[:, None] + zero, ay[:, None] + zero),
        "tangential": (-eps * g.ry, eps * g.rx),
        "centripetal": (-w * w * g.rx, -w * w * g.ry),
        "coriolis": (2.0 * w * kin.v32 * g.dy, -2.0 * w * kin.v32 * g.dx),
    }
    return {k: _solve(g, *rhs[k]) for k in ACCELERATION_TERMS}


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
    Eq. (17); the terms are those of :func:`acceleration_terms`.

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


def joint_accelerations_base(robot: Robot, kin: Kinematics, leg):
    r"""Accelerations of the joints :math:`A_1, A_2, A_3` of a leg from the recursion (18), in the base frame.

    :func:`prp3lib.accelerations.joint_accelerations` returns each vector in
    its own body's frame; this maps them back with :math:`a_{k0}^T`.

    Returns
    -------
    list of three (N, 3) arrays (m/s^2), base-frame components.

    Notes
    -----
    Eq. (18) followed by :math:`a_{k0}^T` of eq. (3).

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [0.0])
    >>> G1, G2, G3 = joint_accelerations_base(Robot(), kin, "A")
    >>> G3[0].round(6).tolist()   # A3 moves with the (non-turning) platform
    [0.0, 0.027416, 0.0]
    """
    j = _leg(leg)
    phi = kin.q[2]
    al = robot.alpha[j]
    n = phi.shape[0]
    A = [np.broadcast_to(a10(al), (n, 3, 3)), a20(al, phi), a30(al, phi)]
    return [np.einsum("nki,nk->ni", a, g) for a, g in zip(A, joint_accelerations(robot, kin, j))]


def platform_point_acceleration(robot: Robot, kin: Kinematics, leg):
    r"""Acceleration of the platform point :math:`A_3` of a leg as a point of a rigid body, (N, 2).

    :math:`\vec a_{A_3} = \ddot{\vec r}^G + \ddot\phi\,\vec k\times\vec\rho
    - \dot\phi^2\vec\rho`, with :math:`\vec\rho = A_3 - G = R(\phi)\,\vec\rho_0`
    fixed in the platform. Nothing from eq. (17)-(18) is used: it is an
    independent check of the recursion (18) carried to the platform.

    Notes
    -----
    Rigid-body kinematics (not an equation of the paper); compare with
    eq. (18) for k = 3.

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.2), [0.0])
    >>> platform_point_acceleration(Robot(), kin, "A").round(5).tolist()   # eps k x rho, at rest
    [[0.0329, 0.01899]]
    """
    j = _leg(leg)
    phi, w, eps = kin.q[2], kin.qd[2], kin.qdd[2]
    c, s = np.cos(phi), np.sin(phi)
    p = robot.rG3[j]
    rho_x = c * p[0] - s * p[1]
    rho_y = s * p[0] + c * p[1]
    ax = kin.qdd[0] - eps * rho_y - w * w * rho_x
    ay = kin.qdd[1] + eps * rho_x - w * w * rho_y
    return np.stack([ax, ay], axis=1)


# ---------------------------------------------------------------------------
# Virtual velocities, eq. (15)-(16)
# ---------------------------------------------------------------------------

def virtual_twist(vv, key, leg):
    r"""The platform's virtual twist :math:`[v^{Gv}_x, v^{Gv}_y, \omega^v]` for one set and one input leg, (N, 3).

    Parameters
    ----------
    vv : VirtualVelocities
        From :func:`prp3lib.velocities.virtual_velocities`.
    key : {"a", "y", "z"}
        The set of eq. (16).
    leg : str or int
        The leg that receives the unit input.

    Notes
    -----
    Eq. (15)-(16).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot
    >>> from prp3lib.geometry import leg_geometry
    >>> vv = virtual_velocities(leg_geometry(Robot(), np.zeros((3, 1))))
    >>> virtual_twist(vv, "a", "A").round(4).tolist()
    [[-0.0, 0.5774, 3.3333]]
    """
    if key not in ("a", "y", "z"):
        raise ValueError(f"key must be 'a', 'y' or 'z', got {key!r}")
    j = _leg(leg)
    vx, vy = vv.vG[key]
    return np.stack([vx[:, j], vy[:, j], vv.omega[key][:, j]], axis=1)


class Table:
    """A small table that renders as HTML in a notebook and as aligned text elsewhere.

    Examples
    --------
    >>> print(Table(["x", "y"], [["1", "2"]]))
    x  y
    1  2
    >>> "text-align:right" in Table(["x"], [["-0.5"]])._repr_html_()
    True
    """

    def __init__(self, header, rows, caption=""):
        self.header = [str(h) for h in header]
        self.rows = [[str(c) for c in r] for r in rows]
        self.caption = caption

    def __str__(self):
        cols = list(zip(self.header, *self.rows))
        widths = [max(len(c) for c in col) for col in cols]
        lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip()
                 for r in [self.header, *self.rows]]
        return "\n".join(([self.caption] if self.caption else []) + lines)

    __repr__ = __str__

    def _repr_html_(self):
        e = html.escape
        pad = "padding:0.15em 0.8em;"

        def cell(tag, c):
            num = c.replace(".", "", 1).lstrip("-").isdigit()
            align = "right" if num else "left"
            return f'<{tag} style="{pad}text-align:{align}">{e(c)}</{tag}>'

        head = "".join(f'<th style="{pad}text-align:left">{e(h)}</th>' for h in self.header)
        body = "".join("<tr>" + "".join(cell("td", c) for c in r) + "</tr>" for r in self.rows)
        cap = f"<caption>{e(self.caption)}</caption>" if self.caption else ""
        return (f'<table class="prp3-table" style="border-collapse:collapse">{cap}'
                f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")


def virtual_velocity_table(robot: Robot, q, *, digits=4):
    r"""The nine virtual motions of eq. (16) at one pose, as a :class:`Table`.

    One row per set and input leg: the platform twist
    :math:`(v^{Gv}_x, v^{Gv}_y, \omega^v)` and the sliding rates
    :math:`v^v_{32}` of the three collars.

    Parameters
    ----------
    robot : Robot
    q : sequence of 3 floats
        Pose (xG, yG, phi) in m, m, rad.
    digits : int
        Decimals shown.

    Notes
    -----
    Eq. (15)-(16), evaluated by :func:`prp3lib.velocities.virtual_velocities`.

    Examples
    --------
    >>> t = virtual_velocity_table(Robot(), (0.0, 0.0, 0.0), digits=3)
    >>> t.rows[0][:5]
    ['a', 'A', '0.000', '0.577', '3.333']
    """
    kin = inverse_kinematics(robot, PoseTrajectory(q), [0.0])
    vv = virtual_velocities(kin.geom, cof=kin.cof)
    fmt = f"{{:.{digits}f}}"

    def f(x):
        x = float(x)
        return fmt.format(0.0 if abs(x) < 0.5 * 10.0 ** (-digits) else x)

    rows = []
    for key in ("a", "y", "z"):
        for j, name in enumerate(LEGS):
            tw = virtual_twist(vv, key, j)[0]
            rows.append([key, name, *(f(x) for x in tw), *(f(x) for x in vv.v32[key][0, j])])
    header = ["set", "input leg", "vGx (m/s)", "vGy (m/s)", "omega (rad/s)",
              "v32 A (m/s)", "v32 B (m/s)", "v32 C (m/s)"]
    return Table(header, rows, caption=f"Virtual velocities per unit input at q = {tuple(float(v) for v in q)}")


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


# ---------------------------------------------------------------------------
# Wrenches, eq. (19)-(22)
# ---------------------------------------------------------------------------

def body_wrenches_base(robot: Robot, kin: Kinematics, leg, kind="required"):
    r"""Wrenches of a leg's three bodies about their first joints, in base-frame components.

    Parameters
    ----------
    robot : Robot
    kin : Kinematics
    leg : str or int
    kind : {"inertia", "weight", "required"}
        :math:`(\vec F^{in}_k, \vec M^{in}_k)` of eq. (20), :math:`(\vec F^*_k, \vec M^*_k)`
        of eq. (19) (the weight, :math:`y_0` up), or the required wrench
        :math:`(\vec F_{k0}, \vec M_{k0}) = -(\text{inertia}) - (\text{weight})` of eq. (22).

    Returns
    -------
    list of three (F, M) pairs, each (N, 3): :math:`a_{k0}^T` times the
    body-frame vectors of :mod:`prp3lib.wrenches`. In the plane F has no z
    component and M only a z component (counter-clockwise positive).

    Notes
    -----
    Eq. (19), (20), (22), mapped to the base by :math:`a_{k0}^T` (eq. 3).

    Examples
    --------
    >>> from prp3lib import PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> F, M = body_wrenches_base(Robot(), kin, "B", "weight")[0]
    >>> (F[0].round(3) + 0.0).tolist()   # slider B's weight, y0 up
    [0.0, -9.81, 0.0]
    """
    if kind not in ("inertia", "weight", "required"):
        raise ValueError(f"kind must be 'inertia', 'weight' or 'required', got {kind!r}")
    j = _leg(leg)
    phi = kin.q[2]
    al = robot.alpha[j]
    n = phi.shape[0]
    A = [np.broadcast_to(a10(al), (n, 3, 3)), a20(al, phi), a30(al, phi)]
    if kind == "inertia":
        body = inertia_wrench(robot, kin, j)
    elif kind == "weight":
        body = weight_wrench(robot, kin, j)
    else:
        body = [(-fi - fs, -mi - ms) for (fi, mi), (fs, ms)
                in zip(inertia_wrench(robot, kin, j), weight_wrench(robot, kin, j))]
    to0 = lambda a, v: np.einsum("nki,nk->ni", a, v)     # a_k0^T v
    return [(to0(a, F), to0(a, M)) for a, (F, M) in zip(A, body)]


def _fmt(x, digits):
    x = float(x)
    return f"{0.0 if abs(x) < 0.5 * 10.0 ** (-digits) else x:.{digits}f}"


def wrench_table(robot: Robot, kin: Kinematics, leg, *, sample=0, digits=4):
    r"""Inertia, weight and required wrenches of a leg's bodies at one sample, as a :class:`Table`.

    Base-frame components from :func:`body_wrenches_base`; moments about each
    body's first joint (:math:`A_1`, :math:`A_2`, :math:`A_3`), counter-clockwise positive.
    Leg A's tree includes the platform; for legs B and C the platform row is
    left out (it is not part of their trees).

    Notes
    -----
    Eq. (19), (20), (22).

    Examples
    --------
    >>> from prp3lib import PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> wrench_table(Robot(), kin, "B", digits=3).rows[-1]
    ['required', 'collar B', '0.000', '7.357', '0.000']
    """
    j = _leg(leg)
    names = (f"slider {LEGS[j]}", f"collar {LEGS[j]}", "platform")
    nb = 3 if j == 0 else 2
    rows = []
    for kind in ("inertia", "weight", "required"):
        for name, (F, M) in list(zip(names, body_wrenches_base(robot, kin, j, kind)))[:nb]:
            rows.append([kind, name, _fmt(F[sample, 0], digits), _fmt(F[sample, 1], digits),
                         _fmt(M[sample, 2], digits)])
    return Table(["wrench", "body", "Fx (N)", "Fy (N)", "M about first joint (N m)"], rows,
                 caption=f"Leg {LEGS[j]} at t = {float(kin.t[sample]):g} s, base-frame components")


class TreeComponents:
    r"""Scalar components of the accumulated wrenches of eq. (21), taken from :func:`prp3lib.wrenches.wrench_tree`.

    Attributes
    ----------
    F1z : ndarray (N, 3)
        :math:`u_3^T\vec F_1`, the accumulated force at :math:`A_1` along the rail
        (slider, collar and, in leg A, platform); one column a leg.
    F2y, F2z : ndarray (N, 3)
        :math:`u_2^T a_{21}^T\vec F_2` and :math:`u_3^T a_{21}^T\vec F_2`.
    M2sum : ndarray (N,)
        :math:`\sum_i u_3^T\vec M_2^i`.
    F3z : ndarray (N,)
        :math:`u_3^T\vec F_3^A`.
    """

    __slots__ = ("F1z", "F2y", "F2z", "M2sum", "F3z")


def tree_components(robot: Robot, kin: Kinematics) -> TreeComponents:
    r"""The components of eq. (21) that eq. (23)-(25) use, computed with the 3x3 matrices.

    Compare with :func:`prp3lib.wrenches.planar_wrenches`: there ``F10z`` is
    the slider's own term :math:`u_3^T\vec F_{10}` (eq. 22), so
    ``F1z == F10z + F2z``, while ``F2y``, ``F2z``, ``M2sum`` and ``F3z`` are
    the same quantities.

    Notes
    -----
    Eq. (21)-(22), with the open trees of :func:`prp3lib.wrenches.wrench_tree`
    (the platform in leg A's tree).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> tree_components(Robot(), kin).F1z.round(4).tolist()   # rest: weights along the rails
    [[40.3546, 0.0, -14.8675]]
    """
    trees = [wrench_tree(robot, kin, j) for j in range(3)]
    A21T = np.swapaxes(a21(kin.q[2]), -1, -2)
    out = TreeComponents()
    out.F1z = np.stack([tr[0][0] @ u3 for tr in trees], axis=1)
    F2_in_1 = [np.einsum("nij,nj->ni", A21T, tr[1][0]) for tr in trees]
    out.F2y = np.stack([f @ u2 for f in F2_in_1], axis=1)
    out.F2z = np.stack([f @ u3 for f in F2_in_1], axis=1)
    out.M2sum = sum(tr[1][1] @ u3 for tr in trees)
    out.F3z = trees[0][2][0] @ u3
    return out


# ---------------------------------------------------------------------------
# Virtual work, eq. (23)-(25)
# ---------------------------------------------------------------------------

def virtual_work_terms(robot: Robot, kin: Kinematics):
    r"""The three terms of eq. (23)-(25) for each unknown force, (N, 3) each.

    For the set of virtual velocities that exposes the force (``"a"`` for
    :math:`f_{10}`, ``"y"`` for :math:`f_{21y}`, ``"z"`` for :math:`f_{21z}`),

    ``direct``
        the accumulated force of the leg along the virtual translation:
        :math:`u_3^T\vec F_1`, :math:`u_2^T a_{21}^T\vec F_2` or :math:`u_3^T a_{21}^T\vec F_2`;
    ``rotation``
        :math:`\omega^v_{21}\sum_i u_3^T\vec M_2^i` (all collars turn with the platform);
    ``sliding``
        :math:`v^{Av}_{32}\,u_3^T\vec F^A_3` (the platform slides along edge A).

    Their sum is ``inverse_dynamics(...).f10``, ``.f21y``, ``.f21z``.

    Returns
    -------
    dict
        ``{"f10": {...}, "f21y": {...}, "f21z": {...}}``, inner keys
        ``direct``, ``rotation``, ``sliding`` (N).

    Notes
    -----
    Eq. (23)-(25), each with its own set of virtual velocities of eq. (16)
    (the printed eq. 24-25 reuse set a; see the errata).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> T = virtual_work_terms(Robot(), kin)
    >>> sum(T["f10"].values()).round(3).tolist()
    [[31.859, -8.496, -23.363]]
    """
    w = planar_wrenches(robot, kin)
    vv = virtual_velocities(kin.geom, cof=kin.cof, v32_legs=(0,))
    direct = {"f10": w.F10z + w.F2z, "f21y": w.F2y, "f21z": w.F2z}
    sets = {"f10": "a", "f21y": "y", "f21z": "z"}
    out = {}
    for name, key in sets.items():
        out[name] = {
            "direct": direct[name],
            "rotation": vv.omega[key] * w.M2sum[:, None],
            "sliding": vv.v32[key][:, :, 0] * w.F3z[:, None],
        }
    return out


def virtual_work_table(robot: Robot, kin: Kinematics, *, sample=0, digits=4):
    r"""The terms of eq. (23)-(25) at one sample, one row per force and leg, as a :class:`Table`.

    Notes
    -----
    Eq. (23)-(25); the terms are those of :func:`virtual_work_terms`.

    Examples
    --------
    >>> from prp3lib import PoseTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> virtual_work_table(Robot(), kin, digits=3).rows[0]
    ['f10', 'A', '40.355', '-8.496', '0.000', '31.859']
    """
    T = virtual_work_terms(robot, kin)
    rows = []
    for name in ("f10", "f21y", "f21z"):
        parts = T[name]
        total = parts["direct"] + parts["rotation"] + parts["sliding"]
        for j, leg in enumerate(LEGS):
            rows.append([name, leg, *(_fmt(parts[k][sample, j], digits)
                                      for k in ("direct", "rotation", "sliding")),
                         _fmt(total[sample, j], digits)])
    return Table(["force", "leg", "direct (N)", "rotation (N)", "sliding (N)", "total (N)"], rows,
                 caption=f"Terms of eq. (23)-(25) at t = {float(kin.t[sample]):g} s")


def forces_table(dyn, *, sample=0, digits=4):
    r"""Actuator forces and powers and joint forces of a :class:`~prp3lib.virtual_work.Dynamics` at one sample.

    Notes
    -----
    Eq. (23)-(25).

    Examples
    --------
    >>> from prp3lib import PoseTrajectory, inverse_dynamics
    >>> dyn = inverse_dynamics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> forces_table(dyn, digits=3).rows[0]
    ['A', '31.859', '0.000', '13.489', '23.363']
    """
    rows = [[leg, _fmt(dyn.f10[sample, j], digits), _fmt(dyn.p10[sample, j], digits),
             _fmt(dyn.f21y[sample, j], digits), _fmt(dyn.f21z[sample, j], digits)]
            for j, leg in enumerate(LEGS)]
    return Table(["leg", "f10 (N)", "p10 (W)", "f21y (N)", "f21z (N)"], rows,
                 caption=f"Inverse dynamics at t = {float(dyn.kin.t[sample]):g} s")


def printed_joint_forces(robot: Robot, kin: Kinematics):
    r"""The joint forces as eq. (24)-(25) are printed, with set a's virtual velocities, (N, 3) x 2.

    Only to show the size of the erratum: the correct forces use sets y and z
    (:func:`prp3lib.virtual_work.inverse_dynamics`). Set z moves the platform
    exactly as set a, so only :math:`f_{21y}` changes.

    Returns
    -------
    f21y_printed, f21z_printed : ndarray (N, 3)

    Notes
    -----
    Eq. (24)-(25) as printed (see the errata).

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics, inverse_dynamics
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0])
    >>> fy, fz = printed_joint_forces(Robot(), kin)
    >>> dyn = inverse_dynamics(Robot(), None, [0.0], kin=kin)
    >>> bool(np.allclose(fz, dyn.f21z)), bool(np.allclose(fy, dyn.f21y))
    (True, False)
    """
    T = virtual_work_terms(robot, kin)
    a = T["f10"]
    common_a = a["rotation"] + a["sliding"]
    return T["f21y"]["direct"] + common_a, T["f21z"]["direct"] + common_a


def static_actuator_forces(robot: Robot, q):
    r"""Actuator forces that hold the robot at rest at a pose, from the potential energy, (3,) in N.

    The potential energy is :math:`V = m_3 g\, y^G + (m_1+m_2) g \sum_i y_{A_1,i}`
    (the collars sit on the sliders; their rotation does no work against
    gravity). With :math:`\delta y_{A_1,i} = \sin\alpha_i\,\delta\lambda_{10}^i`
    and :math:`\delta\vec q = J\,\delta\vec\lambda_{10}`,
    :math:`J = (J^{-1})^{-1}`, virtual work at rest gives

    .. math::

       f_{10}^i = \frac{\partial V}{\partial\lambda_{10}^i}
       = m_3 g\, J_{2i} + (m_1 + m_2)\, g \sin\alpha_i .

    It uses only :func:`prp3lib.velocities.inverse_jacobian`, none of the
    wrenches of eq. (19)-(22): an independent check of eq. (23) at rest.

    Parameters
    ----------
    robot : Robot
    q : sequence of 3 floats
        Pose (xG, yG, phi) in m, m, rad.

    Notes
    -----
    Principle of virtual work at rest; compare with eq. (23) for zero
    velocities and accelerations.

    Examples
    --------
    >>> static_actuator_forces(Robot(), (0.0, 0.0, 0.0)).round(3).tolist()
    [31.859, -8.496, -23.363]
    """
    q = np.asarray(q, dtype=float).reshape(3, 1)
    J = np.linalg.inv(inverse_jacobian(robot, q)[0])
    return robot.m3 * robot.g * J[1] + (robot.m1 + robot.m2) * robot.g * np.sin(robot.alpha)
