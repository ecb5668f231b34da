r"""Small tables of the book's numbers, rendered as HTML in a notebook and as text elsewhere.

:class:`Table` is the one table type; the functions build the tables that the
chapters show: the virtual velocities of eq. (16), the body wrenches of eq.
(19)-(22), the terms of eq. (23)-(25) and the forces of one sample.
"""

from __future__ import annotations

import html


from .kinematics import Kinematics, inverse_kinematics
from .robot import LEGS, Robot, leg_index as _leg
from .trajectory import PoseTrajectory
from .velocities import virtual_twist, virtual_velocities
from .virtual_work import virtual_work_terms
from .wrenches import body_wrenches_base

__all__ = ["Table", "virtual_velocity_table", "wrench_table", "virtual_work_table", "forces_table"]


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


def _fmt(x, digits):
    x = float(x)
    return f"{0.0 if abs(x) < 0.5 * 10.0 ** (-digits) else x:.{digits}f}"


#: The virtual sets of eq. (16) as the book names them, by code key.
_SET_NAMES = {"a": "𝒜", "y": "𝒴", "z": "𝒵"}


def virtual_velocity_table(robot: Robot, q, *, digits=4):
    r"""The nine virtual motions of eq. (16) at one pose, as a :class:`Table`.

    One row per set (:math:`\mathcal A`, :math:`\mathcal Y`, :math:`\mathcal Z`, code keys
    ``"a"``, ``"y"``, ``"z"``) and input leg: the platform twist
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
    ['𝒜', 'A', '0.000', '0.577', '3.333']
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
            rows.append([_SET_NAMES[key], name, *(f(x) for x in tw), *(f(x) for x in vv.v32[key][0, j])])
    header = ["set", "input leg", "vGx (m/s)", "vGy (m/s)", "omega (rad/s)",
              "v32 A (m/s)", "v32 B (m/s)", "v32 C (m/s)"]
    return Table(header, rows, caption=f"Virtual velocities per unit input at q = {tuple(float(v) for v in q)}")


def wrench_table(robot: Robot, kin: Kinematics, leg, *, sample=0, digits=4):
    r"""Inertia, weight and required wrenches of a leg's bodies at one sample, as a :class:`Table`.

    Base-frame components from :func:`~prp3lib.wrenches.body_wrenches_base`; moments about each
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


def virtual_work_table(robot: Robot, kin: Kinematics, *, sample=0, digits=4):
    r"""The terms of eq. (23)-(25) at one sample, one row per force and leg, as a :class:`Table`.

    Notes
    -----
    Eq. (23)-(25); the terms are those of :func:`~prp3lib.virtual_work.virtual_work_terms`.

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
