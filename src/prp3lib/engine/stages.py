r"""The mechanics of the 3-PRP robot, written once, stage by stage in the paper's order.

Every function here is plain arithmetic (``+ - * /``) on its arguments, so
that the same source runs on Python floats (one state: :mod:`.state`) and on
numpy arrays (a block of samples, legs along the first axis, per-leg
constants as (3, 1) columns: :mod:`.block`). The only functions that need a
library, cos and sin, take it as the injected namespace ``xp`` (``math``
or ``numpy``). The 2x2 systems of eq. (10), (14) and (17) are solved by
the one Cramer formula :func:`cramer`.

Per leg *i* (constants of :func:`prp3lib.engine.block.constants`): the edge
angle at :math:`\phi = 0`, :math:`\beta_i = \alpha_i - \pi/3`
(``cb, sb``), the rail :math:`e_i` (``e0, e1``), the base vertex
:math:`A_0` (``A0x, A0y``) and :math:`A_3 - G` at :math:`\phi = 0`
(``px, py``). This module imports nothing of the package.
"""

from __future__ import annotations

import math

#: sqrt(3) / 2
H3 = 0.5 * math.sqrt(3.0)


# ---------------------------------------------------------------------------
# eq. (7)-(10): frames and leg geometry
# ---------------------------------------------------------------------------
def trig(xp, phi):
    r"""cos, sin of :math:`\phi` and :math:`D = \sin(\phi - \pi/3)`, the determinant of every leg's 2x2 system."""
    c = xp.cos(phi)
    s = xp.sin(phi)
    return c, s, s * 0.5 - c * H3


def cramer(bx, by, dx, dy, e0, e1, invD):
    r"""Solve :math:`a\,e + b\,d = (b_x, b_y)` by Cramer's rule, :math:`D = e\times d`, ``invD = 1/D``.

    :math:`a = (b\times d)/D`, :math:`b = (e\times b)/D`: the one solve of
    eq. (10), (14) and (17).
    """
    return (bx * dy - by * dx) * invD, (by * e0 - bx * e1) * invD


def leg_position(x, y, c, s, invD, cb, sb, e0, e1, A0x, A0y, px, py, l0s3):
    r"""Eq. (7)-(10) for a leg: edge direction :math:`d`, lever :math:`A_1 - G`, :math:`\lambda_{10}, \lambda_{32}`.

    :math:`d = R(\phi) d^0`, :math:`w = A_3 - A_0 = R(\phi) p + G - A_0`, and
    :math:`(l_0/\sqrt3 + \lambda_{10}) e + \lambda_{32} d = w` (``l0s3`` is
    :math:`l_0/\sqrt3`). Returns ``dx, dy, rx, ry, lam10, lam32``.
    """
    dx = c * cb - s * sb
    dy = s * cb + c * sb
    X = x - A0x
    Y = y - A0y
    wx = c * px - s * py + X
    wy = s * px + c * py + Y
    L, lam32 = cramer(wx, wy, dx, dy, e0, e1, invD)
    return dx, dy, L * e0 - X, L * e1 - Y, L - l0s3, lam32


# ---------------------------------------------------------------------------
# eq. (11)-(16): velocities, the type II matrix and the virtual velocities
# ---------------------------------------------------------------------------
def leg_velocity(vx, vy, w, dx, dy, rx, ry, e0, e1, invD):
    r"""Eq. (14) for a leg: :math:`v_{10} e + v_{32} d = \dot{\vec r}^G + \dot\phi\,\vec k\times(A_1 - G)`; ``v10, v32``."""
    return cramer(vx - w * ry, vy + w * rx, dx, dy, e0, e1, invD)


def lever(dx, dy, rx, ry):
    r""":math:`m = (A_1 - G)\cdot d`, the third entry of the leg's row :math:`(-d_y, d_x, m)` of the type II matrix K (eq. 15)."""
    return rx * dx + ry * dy


def cofactor(dx1, dy1, m1, dx2, dy2, m2):
    r"""The cofactors ``(cx, cy, cm)`` of a row of K from the two other rows (legs i+1, i+2), eq. (15)-(16)."""
    return dx1 * m2 - m1 * dx2, dy1 * m2 - m1 * dy2, dx1 * dy2 - dy1 * dx2


def determinant(dx0, dy0, m0, cx0, cy0, cm0):
    r""":math:`\det K`, expanded along leg A's row :math:`(-d_y, d_x, m)`."""
    return dx0 * cy0 - dy0 * cx0 + m0 * cm0


def gains(c, s, D, det):
    r"""The gains of the virtual sets :math:`\mathcal A` and :math:`\mathcal Y` over det K (eq. 16).

    An input at :math:`A_2` of a leg moves the platform with the cofactor
    column times :math:`n\cdot u/\det K`: :math:`n\cdot e = -\sin(\phi - \pi/3)`,
    :math:`n\cdot y_1 = \cos(\phi - \pi/3)`.
    """
    return -(D / det), (c * 0.5 + s * H3) / det


def virtual_collar(cx, cy, cm, dx0, dy0, mom):
    r"""Leg A's virtual collar velocity for a unit input at a leg, before the gain (eq. 16).

    :math:`P = (c_x, c_y)\cdot d_A + c_m\,(A_1^A - G)\times d_A`; ``mom`` is
    :math:`(A_1^A - G)\times d_A` (:func:`edge_moment`).
    """
    return cx * dx0 + cy * dy0 + cm * mom


def edge_moment(dx0, dy0, rx0, ry0):
    r""":math:`(A_1^A - G)\times d_A`."""
    return rx0 * dy0 - ry0 * dx0


# ---------------------------------------------------------------------------
# eq. (17)-(18): accelerations
# ---------------------------------------------------------------------------
def leg_acceleration(ax, ay, eps, w, v32, dx, dy, rx, ry, e0, e1, invD):
    r"""Eq. (17) for a leg; ``gamma10, gamma32``.

    :math:`\gamma_{10} e + \gamma_{32} d = \ddot{\vec r}^G + \ddot\phi\,\vec k\times r
    - \dot\phi^2 r - 2 v_{32}\dot\phi\,\vec k\times d`, :math:`r = A_1 - G`.
    """
    w2 = w * w
    cor = (w * 2.0) * v32
    bx = ax - eps * ry - w2 * rx + cor * dy
    by = ay + eps * rx - w2 * ry - cor * dx
    return cramer(bx, by, dx, dy, e0, e1, invD)


# ---------------------------------------------------------------------------
# eq. (19)-(25): wrenches and virtual work
# ---------------------------------------------------------------------------
def platform_wrench(ax, ay, eps, dx0, dy0, rx0, ry0, m3, g, Jsum):
    r"""The platform's required force :math:`\vec F_3 = m_3(\ddot{\vec r}^G + g\vec y_0)` (eq. 19-20, 22).

    Returns ``F3x, F3y``, the moment about leg A's :math:`A_2` of every
    body that turns with the platform, :math:`M_2 = (3J_2 + J_3)\ddot\phi
    - (A_1^A - G)\times\vec F_3` (``Jsum`` is :math:`3J_2 + J_3`; eq. 21),
    and :math:`F_{3z} = d_A\cdot\vec F_3`.
    """
    F3x = ax * m3
    F3y = (ay + g) * m3
    return F3x, F3y, eps * Jsum - rx0 * F3y + ry0 * F3x, dx0 * F3x + dy0 * F3y


def joint_forces(gamma10, P, cm, F3z, M2, gA, gY, ge1, m2, m2ge0):
    r"""Eq. (24)-(25) for a leg's joint :math:`A_2`, less leg A's collar term: ``base, f21y, f21z``.

    The collar translates with :math:`\gamma_{10} e`; its required force
    along the rail is :math:`m_2(\gamma_{10} + g e_y)` (``ge1`` is
    :math:`g e_y`, ``base`` is :math:`\gamma_{10} + g e_y`); the rest is the
    virtual power of the bodies turning with the platform and of the
    platform sliding along edge A, :math:`Q = c_m M_2 + P F_{3z}`, with the
    gain of the set (``m2ge0`` is :math:`m_2 g e_x`, the collar's weight
    across the rail).
    """
    Q = P * F3z + cm * M2
    base = gamma10 + ge1
    return base, gY * Q + m2ge0, base * m2 + gA * Q


def collar_a(F3x, F3y, F3z, dx0, dy0, e00, e01):
    r"""Leg A's collar carries the platform, less the part of :math:`\vec F_3` along edge A (eq. 24-25).

    :math:`(U, V) = \vec F_3 - F_{3z} d_A`; returns its components across
    and along rail A, added to :math:`f_{21y}^A` and :math:`f_{21z}^A`.
    """
    U = F3x - dx0 * F3z
    V = F3y - dy0 * F3z
    return V * e00 - U * e01, U * e00 + V * e01


def actuator_force(base, f21z, m1):
    r"""Eq. (23): :math:`f_{10} = m_1(\gamma_{10} + g e_y) + f_{21z}` (the slider's required force plus the joint's)."""
    return base * m1 + f21z


# ---------------------------------------------------------------------------
# past the paper: a payload, an applied wrench and rail friction
# ---------------------------------------------------------------------------
def platform_load(F3x, F3y, M2, ax, ay, eps, w, c, s, dx0, dy0, rx0, ry0, ox, oy, mp, Jp, g,
                  Fex, Fey, Mez):
    r"""A payload fixed to the platform and a wrench applied to it, added to the platform's load.

    The payload's centre :math:`P = G + \rho`, :math:`\rho = R(\phi)\rho^0`
    (``ox, oy`` are :math:`\rho^0`), accelerates at
    :math:`\ddot{\vec r}^P = \ddot{\vec r}^G + \ddot\phi\,\vec k\times\rho - \dot\phi^2\rho`;
    its required force is :math:`\vec F_p = m_p(\ddot{\vec r}^P + g\vec y_0)` and its
    moment about P :math:`J_p\ddot\phi`. The applied wrench :math:`(\vec F_e, M_e)`,
    the force at G, is subtracted: the actuators need not supply it. Returns the
    platform's ``F3x, F3y``, the moment ``M2`` about leg A's :math:`A_2` as
    :func:`platform_wrench` gives it, and ``F3z``:

    .. math::

       M_2' = M_2 + J_p\ddot\phi + \rho\times\vec F_p - M_e - (A_1^A - G)\times(\vec F_p - \vec F_e).
    """
    qx = c * ox - s * oy
    qy = s * ox + c * oy
    w2 = w * w
    Fpx = (ax - eps * qy - w2 * qx) * mp
    Fpy = (ay + eps * qx - w2 * qy + g) * mp
    Fx = Fpx - Fex
    Fy = Fpy - Fey
    Fx3 = F3x + Fx
    Fy3 = F3y + Fy
    Mp = eps * Jp + qx * Fpy - qy * Fpx - Mez
    return Fx3, Fy3, M2 + Mp - (rx0 * Fy - ry0 * Fx), dx0 * Fx3 + dy0 * Fy3


def rail_friction(xp, f10, v10, Fc, ive, cv):
    r"""The actuator force with the rail's friction overcome: :math:`f_{10} + F_c\tanh(v_{10}/v_\epsilon) + c_v v_{10}`.

    Coulomb's force :math:`F_c` smoothed over the speed :math:`v_\epsilon`
    (``ive`` is :math:`1/v_\epsilon`) plus the viscous :math:`c_v v_{10}`; the
    rail pushes the slider with minus this along :math:`e`, against its rate.
    """
    u = v10 * ive
    return f10 + Fc * xp.tanh(u) + cv * v10
