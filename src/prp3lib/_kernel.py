r"""The fused kernel of the default route, block by block, in the paper's order.

:func:`solve` is what :func:`prp3lib.kinematics.inverse_kinematics` and
:func:`prp3lib.virtual_work.inverse_dynamics` run. For each block of
:data:`BLOCK` samples it goes through the stages once:

1. :func:`positions`, eq. (7)-(10): edge directions :math:`d_i`, the joint
   displacements :math:`\lambda_{10}, \lambda_{32}` by Cramer's rule with the
   determinant :math:`D = \sin(\phi - \pi/3)`, and the lever arms
   :math:`A_1 - G`;
2. :func:`velocities`, eq. (14): :math:`v_{10}, v_{32}`;
3. :func:`accelerations`, eq. (17): :math:`\gamma_{10}, \gamma_{32}`;
4. :func:`cofactors`, eq. (15)-(16): the type II matrix :math:`K` (its rows
   :math:`[n_i^T, (A_1 - G)\cdot d_i]`), the cofactors that give the virtual
   velocities, and :math:`\det K`;
5. :class:`Forces`, eq. (19)-(25): the required wrenches and the virtual
   work balance that gives :math:`f_{10}, p_{10}, f_{21y}, f_{21z}`.

Everything works on component arrays: (n,) rows for the pose and its
derivatives, leg-major (3, n) arrays for the legs (a leg's row contiguous), and
scratch arrays allocated once per call and reused from block to block. The
public functions of :mod:`prp3lib.geometry`, :mod:`prp3lib.velocities` and
:mod:`prp3lib.accelerations` compute the same quantities stage by stage with
the same steps; the matrix route of :mod:`prp3lib.wrenches` checks them.
This module imports only :mod:`prp3lib.robot`.
"""

from __future__ import annotations

import functools
import math
import types

import numpy as np

from .robot import SQRT3, Robot

#: Samples per block of the vectorised kernels. The temporaries of one block are
#: allocated once per call, stay in the cache and are reused from block to block.
BLOCK = 8192


def block_len(n):
    """Length of the scratch arrays for a motion of n samples."""
    return min(n, BLOCK)


def blocks(n):
    """Slices of ``range(n)`` in blocks of :data:`BLOCK` samples."""
    return [slice(k0, min(n, k0 + BLOCK)) for k0 in range(0, n, BLOCK)]


@functools.lru_cache(maxsize=64)
def constants(l0):
    """Per-leg constants of eq. (10) for edge parameter ``l0``, as read-only (3, 1) columns.

    ``cb, sb``: cos, sin of the edge angle alpha - pi/3 at phi = 0; ``e0, e1``: the
    rail e; ``A0x, A0y``: the base vertex; ``px, py``: G -> A3 at phi = 0.
    """
    robot = Robot(l0=l0)
    beta = robot.alpha - math.pi / 3.0
    e, A0, p = robot.e, robot.r00, robot.rG3
    cols = dict(cb=np.cos(beta), sb=np.sin(beta), e0=e[:, 0], e1=e[:, 1], A0x=A0[:, 0],
                A0y=A0[:, 1], px=p[:, 0], py=p[:, 1])
    for k, v in cols.items():
        v = np.ascontiguousarray(v, dtype=float).reshape(3, 1)
        v.setflags(write=False)
        cols[k] = v
    return types.SimpleNamespace(**cols)


#: The rail directions e_i alone (independent of l0), for the velocity and acceleration levels.
RAILS = constants(1.0)


def trig(phi, c, s, D, tmp):
    """cos, sin and the determinant ``D = sin(phi - pi/3) = s/2 - (sqrt3/2) c`` of eq. (10), block by block."""
    np.cos(phi, out=c)
    np.sin(phi, out=s)
    for b in blocks(phi.shape[0]):
        k = b.stop - b.start
        np.multiply(s[b], 0.5, out=D[b])
        np.multiply(c[b], 0.5 * SQRT3, out=tmp[:k])
        D[b] -= tmp[:k]



def _solve_ed(K, bx, by, dx, dy, invD, a, b, T):
    """The 2x2 system of eq. (10), (14) and (17) for every leg: ``a e + b d = (bx, by)``.

    By Cramer's rule with ``invD = 1/D``, ``D = e x d``: ``a = (b x d)/D`` and
    ``b = (e x b)/D``, written into ``a`` and ``b`` (leg-major (3, n)); ``T`` is scratch.
    """
    np.multiply(bx, dy, out=a)
    np.multiply(by, dx, out=T)
    a -= T
    a *= invD
    np.multiply(by, K.e0, out=b)
    np.multiply(bx, K.e1, out=T)
    b -= T
    b *= invD

def positions(K, l0, x, y, c, s, invD, dx, dy, rx, ry, lam10, lam32, wx, wy, X, Y, T):
    """Eq. (10) for one block, all legs: edge directions, joint displacements, lever arms.

    (n,) inputs ``x, y, c, s, invD`` (``invD = 1 / sin(phi - pi/3)``); leg-major
    (3, n) outputs ``dx ... lam32`` and scratch ``wx, wy, X, Y, T``; ``K`` from
    :func:`constants`.
    """
    np.multiply(c, K.cb, out=dx)                    # d = R d0
    np.multiply(s, K.sb, out=T)
    dx -= T
    np.multiply(s, K.cb, out=dy)
    np.multiply(c, K.sb, out=T)
    dy += T
    np.multiply(c, K.px, out=wx)                    # w = A3 - A0 = R p + (G - A0)
    np.multiply(s, K.py, out=T)
    wx -= T
    np.subtract(x, K.A0x, out=X)
    wx += X
    np.multiply(s, K.px, out=wy)
    np.multiply(c, K.py, out=T)
    wy += T
    np.subtract(y, K.A0y, out=Y)
    wy += Y
    _solve_ed(K, wx, wy, dx, dy, invD, lam10, lam32, T)     # (l0/sqrt3 + lam10) e + lam32 d = w
    np.multiply(lam10, K.e0, out=rx)                # r = A1 - G = A0 + (l0/sqrt3 + lam10) e - G
    rx -= X
    np.multiply(lam10, K.e1, out=ry)
    ry -= Y
    lam10 -= l0 / SQRT3


def velocities(K, vx, vy, w, invD, dx, dy, rx, ry, v10, v32, bx, by, T):
    """Eq. (14) for one block, all legs: (n,) inputs, leg-major (3, n) arrays, scratch ``bx, by, T``.

    The same arithmetic as ``solve_leg(geom, *velocity_rhs(geom, qd))`` of
    :mod:`prp3lib.velocities`.
    """
    np.multiply(w, ry, out=bx)                      # vG + w k x (A1 - G), the platform
    np.subtract(vx, bx, out=bx)                     # point at A2
    np.multiply(w, rx, out=by)
    by += vy
    _solve_ed(K, bx, by, dx, dy, invD, v10, v32, T)


def accelerations(K, ax, ay, eps, w2, w_2, invD, dx, dy, rx, ry, v32, g10, g32, bx, by, cor, T):
    """Eq. (17) for one block, all legs: (n,) inputs (``w2 = w^2``, ``w_2 = 2 w``),
    leg-major (3, n) arrays, scratch ``bx, by, cor, T``.

    The same arithmetic as ``solve_leg(geom, *acceleration_rhs(geom, qd, qdd, v32))``
    of :mod:`prp3lib.accelerations`.
    """
    np.multiply(w_2, v32, out=cor)                  # Coriolis, 2 w v32
    np.multiply(eps, ry, out=bx)                    # bx = ax - eps ry - w^2 rx + cor dy
    np.subtract(ax, bx, out=bx)
    np.multiply(w2, rx, out=T)
    bx -= T
    np.multiply(cor, dy, out=T)
    bx += T
    np.multiply(eps, rx, out=by)                    # by = ay + eps rx - w^2 ry - cor dx
    by += ay
    np.multiply(w2, ry, out=T)
    by -= T
    np.multiply(cor, dx, out=T)
    by -= T
    _solve_ed(K, bx, by, dx, dy, invD, g10, g32, T)


def cofactors(dx, dy, rx, ry, m, cx, cy, cm, det, T, legs=(0, 1, 2)):
    """Eq. (15)-(16) for one block: K's lever column, cofactor rows ``legs`` of K and det K.

    Row i of K is ``(kx, ky, km) = (-dy_i, dx_i, m_i)`` with the lever
    ``m_i = (A1_i - G) . d_i`` (written into ``m``); its cofactors use rows i+1
    and i+2 (cyclically). Row 0 is always computed (det K expands along it).
    Leg-major (3, n) arrays, (n,) ``det``, (3, n) scratch ``T``.
    """
    np.multiply(rx, dx, out=m)
    np.multiply(ry, dy, out=T)
    m += T
    tmp = T[0]
    for j in sorted(set(legs) | {0}):
        j1, j2 = (j + 1) % 3, (j + 2) % 3
        np.multiply(dx[j1], m[j2], out=cx[j])       # ky1 km2 - km1 ky2
        np.multiply(m[j1], dx[j2], out=tmp)
        cx[j] -= tmp
        np.multiply(dy[j1], m[j2], out=cy[j])       # km1 kx2 - kx1 km2
        np.multiply(m[j1], dy[j2], out=tmp)
        cy[j] -= tmp
        np.multiply(dx[j1], dy[j2], out=cm[j])      # kx1 ky2 - ky1 kx2
        np.multiply(dy[j1], dx[j2], out=tmp)
        cm[j] -= tmp
    np.multiply(dx[0], cy[0], out=det)              # kx0 cx0 + ky0 cy0 + km0 cm0
    np.multiply(dy[0], cx[0], out=tmp)
    det -= tmp
    np.multiply(m[0], cm[0], out=tmp)
    det += tmp


class Forces:
    r"""Eq. (19)-(25) in component form, block by block, into leg-major (3, N) outputs.

    Per block (see :func:`prp3lib.wrenches.planar_wrenches` and
    :func:`prp3lib.velocities.virtual_velocities` for the same terms one by one):
    the platform's required force ``F3 = m3 (a_G + g y0)`` (eq. 19-20, 22), its
    moment about A2 of leg A ``M2sum = (3 J2 + J3) phi'' - (A1_A - G) x F3`` and
    its force along edge A ``F3z = d_A . F3`` (eq. 21). The virtual twists of
    sets A and Y (keys "a", "y") at leg j (eq. 16) are ``gain * (cx_j, cy_j, cm_j) / det K`` with
    gains ``-sin(phi - pi/3)`` and ``cos(phi - pi/3)``, so both sets share
    ``Q_j = cm_j M2sum + P_j F3z`` with ``P_j = (cx_j, cy_j) . d_A + cm_j (A1_A - G) x d_A``
    (leg A's virtual collar velocity before the gain). Leg A's collar also
    carries the platform, less the part of F3 along edge A, along which it
    slides: ``(U, V) = F3 - F3z d_A``. Eq. (23) gives ``f10``, (24) ``f21y``,
    (25) ``f21z``.
    """

    def __init__(self, robot, n):
        self.m1, self.m2, self.m3, self.g = robot.m1, robot.m2, robot.m3, robot.g
        self.Jsum = 3.0 * robot.J2 + robot.J3
        self.ge1 = robot.g * RAILS.e1                  # (3, 1) columns
        self.m2ge0 = robot.m2 * robot.g * RAILS.e0
        self.e00, self.e01 = float(RAILS.e0[0, 0]), float(RAILS.e1[0, 0])
        self.out = np.empty((4, 3, n))
        self.f10, self.p10, self.f21y, self.f21z = self.out
        self._s1 = np.empty((10, block_len(n)))

    def block(self, b, c, s, D, det, ax, ay, eps, dx0, dy0, rx0, ry0, cx, cy, cm, gamma10, v10,
              Q, base, T):
        """Forces of the block ``b`` (a slice); ``Q, base, T`` are (3, n) scratch arrays."""
        k = b.stop - b.start
        F3x, F3y, M2, F3z, mom, gA, gY, U, V, tmp = self._s1[:, :k]
        m1, m2, m3 = self.m1, self.m2, self.m3
        # platform: required force and its moment about A2 of leg A
        np.multiply(ax, m3, out=F3x)
        np.add(ay, self.g, out=F3y)
        F3y *= m3
        np.multiply(eps, self.Jsum, out=M2)
        np.multiply(rx0, F3y, out=tmp)
        M2 -= tmp
        np.multiply(ry0, F3x, out=tmp)
        M2 += tmp
        np.multiply(dx0, F3x, out=F3z)
        np.multiply(dy0, F3y, out=tmp)
        F3z += tmp
        np.multiply(rx0, dy0, out=mom)                 # (A1_A - G) x d_A
        np.multiply(ry0, dx0, out=tmp)
        mom -= tmp
        # gains of the virtual sets A and Y (keys "a", "y") over det K
        np.divide(D, det, out=gA)
        np.negative(gA, out=gA)
        np.multiply(c, 0.5, out=gY)                    # cos(phi - pi/3)
        np.multiply(s, 0.5 * SQRT3, out=tmp)
        gY += tmp
        gY /= det
        # Q_j = cm_j M2sum + P_j F3z, all legs
        np.multiply(cx, dx0, out=Q)
        np.multiply(cy, dy0, out=T)
        Q += T
        np.multiply(cm, mom, out=T)
        Q += T
        Q *= F3z
        np.multiply(cm, M2, out=T)
        Q += T
        f10, p10 = self.f10[:, b], self.p10[:, b]
        f21y, f21z = self.f21y[:, b], self.f21z[:, b]
        # slider and collar translate with gamma10 e: required force m (gamma10 + g e_y) along e
        np.add(gamma10, self.ge1, out=base)
        np.multiply(base, m2, out=f21z)
        np.multiply(gA, Q, out=T)
        f21z += T
        np.multiply(gY, Q, out=f21y)
        f21y += self.m2ge0
        # leg A's collar carries the platform: F3 less its part along edge A,
        # (U, V) = F3 - (d_A . F3) d_A
        np.multiply(dx0, F3z, out=U)
        np.subtract(F3x, U, out=U)
        np.multiply(dy0, F3z, out=V)
        np.subtract(F3y, V, out=V)
        e00, e01 = self.e00, self.e01
        np.multiply(U, e00, out=tmp)
        f21z[0] += tmp
        np.multiply(V, e01, out=tmp)
        f21z[0] += tmp
        np.multiply(V, e00, out=tmp)
        f21y[0] += tmp
        np.multiply(U, e01, out=tmp)
        f21y[0] -= tmp
        np.multiply(base, m1, out=f10)
        f10 += f21z
        np.multiply(f10, v10, out=p10)


def solve(robot, q, qd, qdd, out, with_forces):
    """The whole default route over a motion, block by block: eq. (10), (14), (17), (15)-(16), (19)-(25).

    Parameters
    ----------
    robot : Robot
    q, qd, qdd : ndarray (3, N)
        Pose rows and their derivatives (checked finite by the caller).
    out : ndarray (34, N) or more rows
        Filled with rows ``c, s, D, det K`` and the leg-major (3, N) blocks
        ``dx, dy, rx, ry, lam10, lam32, v10, v32, gamma10, gamma32``.
    with_forces : bool
        Also run stage 5 (only the dynamics need all three cofactor rows).

    Returns
    -------
    forces : Forces or None
    total : float
        A sum that is finite only if every output is (or inf when huge
        finite values overflow it): the caller's finiteness check, which
        looks at each array only when it is not. It adds the outputs that
        depend on every other: ``lam32``, ``gamma32`` and, with the forces,
        ``p10 = f10 v10`` and ``f21y`` (``f10`` holds ``f21z`` and
        ``gamma10``; every intermediate, ``det K`` too, enters them), or
        without them ``v10``, ``gamma10`` and ``det K``. IEEE arithmetic
        carries a NaN or an infinity from any input to these (an infinity
        times zero or less another is a NaN; the only divisions are by
        ``D`` and ``det K``, finite and nonzero where the checks pass).
    """
    n = q.shape[1]
    x, y, phi = q
    vx, vy, w = qd
    ax, ay, eps = qdd
    c, s, D, det = out[:4]
    dx, dy, rx, ry, l10, l32, v10, v32, g10, g32 = out[4:34].reshape(10, 3, n)
    K, l0 = constants(robot.l0), robot.l0
    forces = Forces(robot, n) if with_forces else None
    legs = (0, 1, 2) if with_forces else (0,)
    k = block_len(n)
    invD_, w2_, w_2_ = np.empty((3, k))
    S0, S1, S2, S3, S4, m_, cx_, cy_, cm_ = np.empty((9, 3, k))
    trig(phi, c, s, D, invD_)
    total = 0.0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # checked afterwards
        for b in blocks(n):
            k = b.stop - b.start
            invD, w2, w_2 = invD_[:k], w2_[:k], w_2_[:k]
            s0, s1, s2, s3, T = S0[:, :k], S1[:, :k], S2[:, :k], S3[:, :k], S4[:, :k]
            m, cx, cy, cm = m_[:, :k], cx_[:, :k], cy_[:, :k], cm_[:, :k]
            bdx, bdy, brx, bry = dx[:, b], dy[:, b], rx[:, b], ry[:, b]
            np.divide(1.0, D[b], out=invD)
            # 1. eq. (10)
            positions(K, l0, x[b], y[b], c[b], s[b], invD, bdx, bdy, brx, bry, l10[:, b], l32[:, b],
                      s0, s1, s2, s3, T)
            # 2. eq. (14)
            wb = w[b]
            velocities(K, vx[b], vy[b], wb, invD, bdx, bdy, brx, bry, v10[:, b], v32[:, b],
                       s0, s1, T)
            # 3. eq. (17)
            np.multiply(wb, wb, out=w2)
            np.multiply(wb, 2.0, out=w_2)
            accelerations(K, ax[b], ay[b], eps[b], w2, w_2, invD, bdx, bdy, brx, bry, v32[:, b],
                          g10[:, b], g32[:, b], s0, s1, s2, T)
            # 4. eq. (15)-(16)
            cofactors(bdx, bdy, brx, bry, m, cx, cy, cm, det[b], T, legs)
            # 5. eq. (19)-(25)
            if forces is not None:
                forces.block(b, c[b], s[b], D[b], det[b], ax[b], ay[b], eps[b], bdx[0], bdy[0],
                             brx[0], bry[0], cx, cy, cm, g10[:, b], v10[:, b], s0, s1, T)
            # the finiteness sum, while the block is in the cache (see Returns)
            total += np.add.reduce(out[19:22, b], axis=None)          # lam32
            total += np.add.reduce(out[31:34, b], axis=None)          # gamma32
            if forces is not None:
                total += np.add.reduce(forces.out[1:3, :, b], axis=None)   # p10, f21y
            else:
                total += np.add.reduce(out[22:25, b], axis=None)      # v10
                total += np.add.reduce(out[28:31, b], axis=None)      # gamma10
                total += np.add.reduce(out[3, b])                     # det K
    return forces, total


def forces_of(robot, c, s, D, qdd, dx, dy, rx, ry, gamma10, v10):
    """Stages 4-5 only, for kinematics already solved: leg-major (3, N) inputs, (N,) ``c, s, D``."""
    n = D.shape[0]
    forces = Forces(robot, n)
    k = block_len(n)
    m_, cx_, cy_, cm_, T_, Q_, base_ = np.empty((7, 3, k))
    det_ = np.empty(k)
    ax, ay, eps = qdd
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # checked afterwards
        for b in blocks(n):
            k = b.stop - b.start
            m, cx, cy, cm, T, det = m_[:, :k], cx_[:, :k], cy_[:, :k], cm_[:, :k], T_[:, :k], det_[:k]
            bdx, bdy, brx, bry = dx[:, b], dy[:, b], rx[:, b], ry[:, b]
            cofactors(bdx, bdy, brx, bry, m, cx, cy, cm, det, T)
            forces.block(b, c[b], s[b], D[b], det, ax[b], ay[b], eps[b], bdx[0], bdy[0], brx[0],
                         bry[0], cx, cy, cm, gamma10[:, b], v10[:, b], Q_[:, :k], base_[:, :k], T)
    return forces
