r"""The block form of the engine: the stages of :mod:`.stages` over N samples, block by block.

Arrays are component arrays: (N,) rows for the pose and its derivatives,
leg-major (3, N) arrays for the legs (a leg's row contiguous), the per-leg
constants (3, 1) columns that broadcast over a block. Each driver of
:data:`DRIVERS` is a template of stage calls, compiled once
(``inline.compile_block``) into ufunc calls with ``out=`` buffers;
``_drive`` is the one block driver: it slices the inputs and outputs by
blocks of :data:`BLOCK` samples and runs a compiled driver on each, its
scratch buffers allocated once per call, so that a block stays in the cache.
:func:`evaluate` runs a template as plain Python on whole arrays (the
readable run the tests compare with).
"""

from __future__ import annotations

import functools
import math
import types

import numpy as np

from ..robot import Robot
from . import stages as S

#: Samples per block. The temporaries of a block are allocated, used and freed
#: while it is in the cache.
BLOCK = 16384

#: The rows of leg A and the cyclic successors of each leg (for the cofactors of K).
_NEXT1, _NEXT2 = [1, 2, 0], [2, 0, 1]


def blocks(n):
    """Slices of ``range(n)`` in blocks of :data:`BLOCK` samples."""
    return [slice(k0, min(n, k0 + BLOCK)) for k0 in range(0, n, BLOCK)]


@functools.lru_cache(maxsize=64)
def constants(l0):
    """Per-leg constants of eq. (10) for edge parameter ``l0``, as read-only (3, 1) columns.

    ``cb, sb``: cos, sin of the edge angle alpha - pi/3 at phi = 0; ``e0, e1``: the
    rail e; ``A0x, A0y``: the base vertex; ``px, py``: G -> A3 at phi = 0; and the
    float ``l0s3 = l0 / sqrt3``.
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
    return types.SimpleNamespace(**cols, l0s3=l0 / math.sqrt(3.0))


#: The rail directions e_i alone (independent of l0), for the velocity and acceleration levels.
RAILS = constants(1.0)


def det_scale(robot):
    """det K at the central configuration, (3 sqrt3 / 4) l0 / sqrt3 = 3 l0 / 4: the type II measure's unit."""
    return 0.75 * robot.l0


def legs_of(K):
    """The leg constants in the order of :func:`prp3lib.engine.stages.leg_position`."""
    return (K.cb, K.sb, K.e0, K.e1, K.A0x, K.A0y, K.px, K.py, K.l0s3)


class ForceConstants:
    """The constants of eq. (19)-(25) for a robot, as the block and single-state forms use them."""

    __slots__ = ("m1", "m2", "m3", "g", "Jsum", "ge1", "m2ge0", "e00", "e01",
                 "ox", "oy", "mp", "Jp", "Fc", "ive", "cv")

    def __init__(self, robot, e0, e1):
        self.m1, self.m2, self.m3, self.g = robot.m1, robot.m2, robot.m3, robot.g
        self.Jsum = 3.0 * robot.J2 + robot.J3
        self.ge1 = robot.g * e1
        self.m2ge0 = robot.m2 * robot.g * e0
        self.e00, self.e01 = float(RAILS.e0[0, 0]), float(RAILS.e1[0, 0])
        # past the paper: the payload (offset, mass, inertia) and the rails' friction per leg
        (self.ox, self.oy), self.mp, self.Jp = robot.payload_offset, robot.payload_mass, \
            robot.payload_inertia
        self.Fc, self.cv = robot.coulomb, robot.viscous
        self.ive = 1.0 / robot.friction_speed


def loaded(robot, wrench):
    """Whether the loaded drivers are needed: a payload, rail friction or an applied wrench.

    Otherwise the paper's drivers run, unchanged (a force limit acts outside the engine).
    """
    return wrench is not None or robot.has_payload or robot.has_friction


# ---------------------------------------------------------------------------
# what the modules call
# ---------------------------------------------------------------------------
#: Rows of the buffer of :func:`solve`: (N,) rows, then leg-major (3, N) blocks.
ROWS = ("c", "s", "D", "det") + tuple(f"{name}{j}" for name in (
    "dx", "dy", "rx", "ry", "lam10", "lam32", "v10", "v32", "gamma10", "gamma32")
    for j in range(3))


#: The driver templates: calls of the stages, one line a stage, legs vectorised. Each
#: section's template is used alone (the per-section functions) and in the fused drivers.
_GEOMETRY = """
c, s, D = S.trig(np, phi)
invD = 1.0 / D
dx, dy, rx, ry, lam10, lam32 = S.leg_position(x, y, c, s, invD, cb, sb, e0, e1, A0x, A0y, px, py, l0s3)
"""
_VELOCITY = """
v10, v32 = S.leg_velocity(vx, vy, w, dx, dy, rx, ry, e0, e1, invD)
"""
_ACCELERATION = """
gamma10, gamma32 = S.leg_acceleration(ax, ay, eps, w, v32, dx, dy, rx, ry, e0, e1, invD)
"""
_LEVER = """
m = S.lever(dx, dy, rx, ry)
"""
_KIN_TEMPLATE = _GEOMETRY + _VELOCITY + _ACCELERATION + _LEVER

_ROW_A = """
cx, cy, cm = S.cofactor(dx[1], dy[1], m[1], dx[2], dy[2], m[2])
det = S.determinant(dx[0], dy[0], m[0], cx, cy, cm)
"""

_COFACTORS = """
cx, cy, cm = S.cofactor(dx[NEXT1], dy[NEXT1], m[NEXT1], dx[NEXT2], dy[NEXT2], m[NEXT2])
det = S.determinant(dx[0], dy[0], m[0], cx[0], cy[0], cm[0])
"""

_LEG_A = """
dx0 = dx[0]
dy0 = dy[0]
rx0 = rx[0]
ry0 = ry[0]
"""
_PLATFORM = """
F3x, F3y, M2, F3z = S.platform_wrench(ax, ay, eps, dx0, dy0, rx0, ry0, m3, g, Jsum)
"""
#: Past the paper: the payload and the applied wrench add to the platform's load (a loaded robot).
_PLATFORM_LOADED = """
F3xi, F3yi, M2i, F3zi = S.platform_wrench(ax, ay, eps, dx0, dy0, rx0, ry0, m3, g, Jsum)
F3x, F3y, M2, F3z = S.platform_load(F3xi, F3yi, M2i, ax, ay, eps, w, c, s, dx0, dy0, rx0, ry0, ox, oy, mp, Jp, g, Fex, Fey, Mez)
"""
_VIRTUAL_WORK = """
gA, gY = S.gains(c, s, D, det)
mom = S.edge_moment(dx0, dy0, rx0, ry0)
P = S.virtual_collar(cx, cy, cm, dx0, dy0, mom)
base, f21y, f21z = S.joint_forces(gamma10, P, cm, F3z, M2, gA, gY, ge1, m2, m2ge0)
ya, za = S.collar_a(F3x, F3y, F3z, dx0, dy0, e00, e01)
f21y[0] += ya
f21z[0] += za
"""
_ACTUATOR = """
f10 = S.actuator_force(base, f21z, m1)
p10 = f10 * v10
"""
#: Past the paper: the rails' friction adds to the actuator force.
_ACTUATOR_LOADED = """
f10i = S.actuator_force(base, f21z, m1)
f10 = S.rail_friction(np, f10i, v10, Fc, ive, cv)
p10 = f10 * v10
"""
_FORCES_TEMPLATE = _COFACTORS + _LEG_A + _PLATFORM + _VIRTUAL_WORK + _ACTUATOR
_FORCES_LOADED = _COFACTORS + _LEG_A + _PLATFORM_LOADED + _VIRTUAL_WORK + _ACTUATOR_LOADED

#: The forces of kinematics already solved (``inverse_dynamics(kin=...)``).
_FORCES_ONLY = _LEVER + _FORCES_TEMPLATE
_FORCES_ONLY_LOADED = _LEVER + _FORCES_LOADED

_SHAPES = dict(**dict.fromkeys(("x", "y", "phi", "vx", "vy", "w", "ax", "ay", "eps"), "r"),
               **dict.fromkeys(("cb", "sb", "e0", "e1", "A0x", "A0y", "px", "py", "ge1", "m2ge0"), "c"),
               **dict.fromkeys(("l0s3", "m1", "m2", "m3", "g", "Jsum", "e00", "e01"), "s"),
               **dict.fromkeys(("ox", "oy", "mp", "Jp", "ive"), "s"),
               **dict.fromkeys(("Fc", "cv"), "c"),
               **dict.fromkeys(("Fex", "Fey", "Mez"), "r"),
               **dict.fromkeys(("c", "s", "D", "invD"), "r"),
               **dict.fromkeys(("dx", "dy", "rx", "ry", "gamma10", "v10", "v32"), "l"))
_LEGS = ("cb", "sb", "e0", "e1", "A0x", "A0y", "px", "py", "l0s3")
_FORCE = ("m1", "m2", "m3", "g", "Jsum", "ge1", "m2ge0", "e00", "e01")
#: The constants of a loaded robot (payload, friction) and the applied wrench's rows.
_LOAD = ("ox", "oy", "mp", "Jp", "Fc", "ive", "cv")
_WRENCH = ("Fex", "Fey", "Mez")
_NS = dict(NEXT1=_NEXT1, NEXT2=_NEXT2)
_KIN_OUT = ("c", "s", "D", "det", "dx", "dy", "rx", "ry", "lam10", "lam32", "v10", "v32",
            "gamma10", "gamma32")


_MOTION = ("x", "y", "phi", "vx", "vy", "w", "ax", "ay", "eps")
_GEOM_OUT = ("c", "s", "D", "dx", "dy", "rx", "ry", "lam10", "lam32")
_LEG_ROWS = ("dx", "dy", "rx", "ry")

#: The compiled drivers: (inputs, template, outputs).
DRIVERS = {
    "dynamics": (_MOTION + _LEGS + _FORCE, _KIN_TEMPLATE + _FORCES_TEMPLATE,
                 _KIN_OUT + ("f10", "p10", "f21y", "f21z")),
    "kinematics": (_MOTION + _LEGS, _KIN_TEMPLATE + _ROW_A, _KIN_OUT),
    "forces": (("c", "s", "D", "ax", "ay", "eps") + _LEG_ROWS + ("gamma10", "v10") + _FORCE,
               _FORCES_ONLY, ("f10", "p10", "f21y", "f21z")),
    "geometry": (("x", "y", "phi") + _LEGS, _GEOMETRY, _GEOM_OUT),
    "velocities": (("vx", "vy", "w") + _LEG_ROWS + ("e0", "e1", "invD"), _VELOCITY, ("v10", "v32")),
    "accelerations": (("ax", "ay", "eps", "w", "v32") + _LEG_ROWS + ("e0", "e1", "invD"),
                      _ACCELERATION, ("gamma10", "gamma32")),
    "cofactors": (_LEG_ROWS, _LEVER + _COFACTORS, ("cx", "cy", "cm", "det")),
    "dynamics_loaded": (_MOTION + _WRENCH + _LEGS + _FORCE + _LOAD,
                        _KIN_TEMPLATE + _FORCES_LOADED, _KIN_OUT + ("f10", "p10", "f21y", "f21z")),
    "forces_loaded": (("c", "s", "D", "ax", "ay", "eps", "w") + _WRENCH + _LEG_ROWS
                      + ("gamma10", "v10") + _FORCE + _LOAD,
                      _FORCES_ONLY_LOADED, ("f10", "p10", "f21y", "f21z")),
}


@functools.lru_cache(maxsize=len(DRIVERS))
def _fused(which):
    """The driver ``which`` of :data:`DRIVERS`, compiled from the stages (``inline.compile_block``)."""
    from .inline import compile_block
    args, template, outputs = DRIVERS[which]
    return compile_block(f"{which}_block", args, _SHAPES, template, outputs, _NS)


def evaluate(template, **inputs):
    """Run a driver template as plain Python on whole arrays (the stages called, nothing compiled).

    The readable run of the block form, for the tests: ``dict`` of every name
    the template defines.
    """
    ns = dict(inputs, S=S, np=np, **_NS)
    exec(compile(template, "<prp3lib.engine template>", "exec"), ns)
    return ns


def _drive(fn, n, ins, consts, outs, total_of=(), tail=()):
    """The one block driver: ``fn`` over the blocks of ``n`` samples, scratch allocated once.

    ``fn``'s inputs are ``ins`` (sliced), ``consts`` (whole), ``tail`` (sliced); its outputs
    ``outs`` (sliced). Returns the sum of the outputs numbered in ``total_of`` (finite only
    if each of them is), taken while the block is in the cache.
    """
    m = min(n, BLOCK)
    R, L = np.empty((fn.rows, m)), np.empty((fn.legs, 3, m))
    total = 0.0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # checked afterwards
        for b in blocks(n):
            k = b.stop - b.start
            ob = [o[..., b] for o in outs]
            fn(*[a[..., b] for a in ins], *consts, *[a[..., b] for a in tail], *ob, [r[:k] for r in R],
               [leg[:, :k] for leg in L])
            for i in total_of:
                total += np.add.reduce(ob[i], axis=None)
    return total


def solve(robot, q, qd, qdd, with_forces, wrench=None):
    """The whole route over N samples: eq. (10), (14), (17), (15)-(16) and, ``with_forces``, (19)-(25).

    ``q, qd, qdd`` are (3, N) rows (checked finite by the caller). Returns
    ``(buf, forces, total)``: ``buf`` (34, N) with the rows :data:`ROWS`
    (``det`` is det K), ``forces`` (4, 3, N) ``f10, p10, f21y, f21z`` or
    None, and ``total``, a sum that is finite only if every output is (it
    adds ``lam32``, ``gamma32`` and ``p10, f21y``, or without forces ``v10,
    gamma10, det K``: the outputs that every intermediate enters; IEEE
    arithmetic carries a NaN or an infinity from any input to them, and the
    only divisions are by ``D`` and ``det K``).

    Past the paper, ``wrench`` (3, N) rows :math:`F_{ex}, F_{ey}, M_e` applied
    to the platform (or None); with it, or for a robot with a payload or rail
    friction, the loaded drivers run (:func:`loaded`).
    """
    n = q.shape[1]
    buf = np.empty((34, n))
    rows = [buf[0], buf[1], buf[2], buf[3]] + list(buf[4:].reshape(10, 3, n))
    K = constants(robot.l0)
    if with_forces and loaded(robot, wrench):
        out = np.empty((4, 3, n))
        we = np.zeros((3, n)) if wrench is None else wrench
        total = _drive(_fused("dynamics_loaded"), n, [*q, *qd, *qdd, *we],
                       [*legs_of(K), *_forces(robot), *_loads(robot)], rows + list(out),
                       (9, 13, 15, 16))
        return buf, out, total
    if with_forces:
        out = np.empty((4, 3, n))
        total = _drive(_fused("dynamics"), n, [*q, *qd, *qdd], [*legs_of(K), *_forces(robot)],
                       rows + list(out), (9, 13, 15, 16))
        return buf, out, total
    total = _drive(_fused("kinematics"), n, [*q, *qd, *qdd], legs_of(K), rows, (9, 13, 10, 12, 3))
    return buf, None, total


def _forces(robot):
    F = ForceConstants(robot, RAILS.e0, RAILS.e1)
    return [F.m1, F.m2, F.m3, F.g, F.Jsum, F.ge1, F.m2ge0, F.e00, F.e01]


def force_values(robot, with_load=False):
    """The constants of a robot that the force drivers take: those of ``_FORCE`` and, ``with_load``, ``_LOAD``."""
    return [*_forces(robot), *(_loads(robot) if with_load else [])]


def _loads(robot):
    """The constants of :data:`_LOAD`: the payload's as floats, the friction's as (3, 1) columns."""
    F = ForceConstants(robot, RAILS.e0, RAILS.e1)
    col = lambda v: np.array(v, dtype=float).reshape(3, 1)   # noqa: E731
    return [F.ox, F.oy, F.mp, F.Jp, col(F.Fc), F.ive, col(F.cv)]


def geometry_of(robot, q):
    """Eq. (7)-(10) over N samples: ``c, s, D`` (N,) and ``dx, dy, rx, ry, lam10, lam32`` (3, N)."""
    n = q.shape[1]
    buf = np.empty((3 + 18, n))
    rows = [buf[0], buf[1], buf[2]] + list(buf[3:].reshape(6, 3, n))
    _drive(_fused("geometry"), n, list(q), legs_of(constants(robot.l0)), rows)
    return rows


def velocities_of(dx, dy, rx, ry, invD, qd):
    """Eq. (14) over N samples: ``v10, v32`` (3, N)."""
    n = invD.shape[0]
    out = np.empty((2, 3, n))
    vx, vy, w = qd
    _drive(_fused("velocities"), n, [vx, vy, w, dx, dy, rx, ry], [RAILS.e0, RAILS.e1], list(out),
           tail=[invD])
    return out


def accelerations_of(dx, dy, rx, ry, invD, qd, qdd, v32):
    """Eq. (17) over N samples: ``gamma10, gamma32`` (3, N)."""
    n = invD.shape[0]
    out = np.empty((2, 3, n))
    ax, ay, eps = qdd
    _drive(_fused("accelerations"), n, [ax, ay, eps, qd[2], v32, dx, dy, rx, ry],
           [RAILS.e0, RAILS.e1], list(out), tail=[invD])
    return out


def cofactors_of(dx, dy, rx, ry):
    """K's cofactor rows ``cx, cy, cm`` (3, N) and det K (N,) over N samples (eq. 15-16)."""
    n = dx.shape[1]
    out = np.empty((3, 3, n))
    det = np.empty(n)
    _drive(_fused("cofactors"), n, [dx, dy, rx, ry], [], [out[0], out[1], out[2], det])
    return out[0], out[1], out[2], det


def forces_of(robot, c, s, D, qdd, dx, dy, rx, ry, gamma10, v10, w=None, wrench=None):
    """Eq. (15)-(16) and (19)-(25) for kinematics already solved: (4, 3, N) ``f10, p10, f21y, f21z``.

    A loaded robot or a ``wrench`` (3, N) needs the rate ``w`` (N,) of the platform too.
    """
    n = D.shape[0]
    out = np.empty((4, 3, n))
    if loaded(robot, wrench):
        we = np.zeros((3, n)) if wrench is None else wrench
        _drive(_fused("forces_loaded"), n, [c, s, D, *qdd, w, *we, dx, dy, rx, ry, gamma10, v10],
               [*_forces(robot), *_loads(robot)], list(out))
        return out
    _drive(_fused("forces"), n, [c, s, D, *qdd, dx, dy, rx, ry, gamma10, v10], _forces(robot),
           list(out))
    return out


def equal_columns(row):
    r"""A read-only (N, 3) broadcast of an (N,) row: :math:`\varphi_{21}, \omega_{21}, \varepsilon_{21}` (eq. 7, 12, 18)."""
    row = np.asarray(row, dtype=float)
    return np.broadcast_to(row[:, None], (row.shape[0], 3))
