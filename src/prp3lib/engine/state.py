r"""The single-state form of the engine: the stages of :mod:`.stages` on Python floats.

A vectorised call costs a fixed few tens of microseconds whatever the number
of samples; a controller, :func:`prp3lib.dynamics.simulate` or a MuJoCo
comparison asks for one state at a time, thousands of times. :class:`State`
runs the same stage functions as :mod:`.block`, for the three legs, on
floats: the drivers below are written as calls of the stages, and
``inline.compile_driver`` inlines them into flat code for each robot
(its constants as literals). Nothing here checks its inputs: the public
functions of :mod:`prp3lib.dynamics` do (:mod:`prp3lib.checks`).

The mass matrix and the bias forces come from the same stages: the forces
are affine in the platform's accelerations, so :math:`b(q, \dot q)` is
eq. (23) at :math:`\ddot q = 0` and column *k* of :math:`M(q)` is eq. (23)
at rest for a unit acceleration along coordinate *k* less eq. (23) at rest,
as the block form computes it (the folding of the inliner drops the velocity
terms, which vanish at rest).
"""

from __future__ import annotations

import functools

from ..errors import SingularityError
from ..robot import Robot
from .block import ForceConstants, RAILS, constants, det_scale, legs_of, loaded
from .inline import compile_driver

LEGS3 = (0, 1, 2)

#: The names of a pose (eq. 7-10 and K of eq. 15-16), in the order of :meth:`State.pose`.
POSE = ("c", "s", "D", "invD") + tuple(f"{n}{j}" for j in LEGS3 for n in (
    "dx", "dy", "rx", "ry", "lam10_", "lam32_", "m", "cx", "cy", "cm")) + ("det",)


def pose_body(K):
    lines = ["c, s, D = S.trig(math, phi)", "invD = 1.0 / D"]
    cols = legs_of(K)
    for j in LEGS3:
        lit = ", ".join(repr(float(c[j, 0])) for c in cols[:-1]) + f", {cols[-1]!r}"
        lines.append(f"dx{j}, dy{j}, rx{j}, ry{j}, lam10_{j}, lam32_{j} = "
                     f"S.leg_position(x, y, c, s, invD, {lit})")
        lines.append(f"m{j} = S.lever(dx{j}, dy{j}, rx{j}, ry{j})")
    for j in LEGS3:
        a, b = (j + 1) % 3, (j + 2) % 3
        lines.append(f"cx{j}, cy{j}, cm{j} = S.cofactor(dx{a}, dy{a}, m{a}, dx{b}, dy{b}, m{b})")
    lines.append("det = S.determinant(dx0, dy0, m0, cx0, cy0, cm0)")
    return "\n".join(lines)


def forces_body(F, tag, vx, vy, w, ax, ay, eps, gravity=True, load=None):
    """Eq. (14), (17), (19)-(25) at one state, names suffixed by ``tag``.

    ``load``: the names of the applied wrench ``(Fex, Fey, Mez)`` for a loaded
    robot (its payload and rail friction from ``F``, past the paper), or None.
    """
    e = [(float(RAILS.e0[j, 0]), float(RAILS.e1[j, 0])) for j in LEGS3]
    g = F.g if gravity else 0.0
    # the platform's wrench (eq. 19-22) needs only the pose and the accelerations: it comes
    # first, then each leg's eq. (14), (17) and (24)-(25) in turn
    wrench = (f"S.platform_wrench({ax}, {ay}, {eps}, dx0, dy0, rx0, ry0, {F.m3!r}, {g!r}, "
              f"{F.Jsum!r})")
    if load is None:
        L = [f"F3x{tag}, F3y{tag}, M2{tag}, F3z{tag} = {wrench}"]
    else:
        L = [f"F3xi{tag}, F3yi{tag}, M2i{tag}, F3zi{tag} = {wrench}",
             f"F3x{tag}, F3y{tag}, M2{tag}, F3z{tag} = S.platform_load(F3xi{tag}, F3yi{tag}, "
             f"M2i{tag}, {ax}, {ay}, {eps}, {w}, c, s, dx0, dy0, rx0, ry0, {F.ox!r}, {F.oy!r}, "
             f"{F.mp!r}, {F.Jp!r}, {g!r}, {', '.join(load)})"]
    for j in LEGS3:
        e0, e1 = e[j]
        L += [f"v10_{j}{tag}, v32_{j}{tag} = S.leg_velocity({vx}, {vy}, {w}, dx{j}, dy{j}, "
              f"rx{j}, ry{j}, {e0!r}, {e1!r}, invD)",
              f"g10_{j}{tag}, g32_{j}{tag} = S.leg_acceleration({ax}, {ay}, {eps}, {w}, "
              f"v32_{j}{tag}, dx{j}, dy{j}, rx{j}, ry{j}, {e0!r}, {e1!r}, invD)",
              f"base{j}{tag}, f21y_{j}{tag}, f21z_{j}{tag} = S.joint_forces(g10_{j}{tag}, P{j}, "
              f"cm{j}, F3z{tag}, M2{tag}, gA, gY, {g * e1!r}, {F.m2!r}, {F.m2 * g * e0!r})"]
    L.append(f"ya{tag}, za{tag} = S.collar_a(F3x{tag}, F3y{tag}, F3z{tag}, dx0, dy0, "
             f"{F.e00!r}, {F.e01!r})")
    L.append(f"f21y_A{tag} = f21y_0{tag} + ya{tag}")
    L.append(f"f21z_A{tag} = f21z_0{tag} + za{tag}")
    for j, z in zip(LEGS3, ("A", 1, 2)):
        if load is None:
            L.append(f"f10_{j}{tag} = S.actuator_force(base{j}{tag}, f21z_{z}{tag}, {F.m1!r})")
        else:
            L.append(f"f10i_{j}{tag} = S.actuator_force(base{j}{tag}, f21z_{z}{tag}, {F.m1!r})")
            L.append(f"f10_{j}{tag} = S.rail_friction(math, f10i_{j}{tag}, v10_{j}{tag}, "
                     f"{F.Fc[j]!r}, {F.ive!r}, {F.cv[j]!r})")
    return L


_UNPACK = ", ".join(POSE) + " = P"
SHARED = ["gA, gY = S.gains(c, s, D, det)", "mom = S.edge_moment(dx0, dy0, rx0, ry0)"] + [
    f"P{j} = S.virtual_collar(cx{j}, cy{j}, cm{j}, dx0, dy0, mom)" for j in LEGS3]


@functools.lru_cache(maxsize=64)
def _drivers(robot, with_load=False):
    """The compiled drivers of a robot; ``with_load``: its payload, friction and an applied wrench
    (the drivers that take forces then take the wrench ``Fex, Fey, Mez`` after their arguments)."""
    K = constants(robot.l0)
    F = ForceConstants(robot, 0.0, 0.0)
    load = ("Fex", "Fey", "Mez") if with_load else None
    extra = load or ()
    pose = compile_driver("pose", ("x", "y", "phi"), pose_body(K), POSE)
    head = [_UNPACK] + SHARED
    full = "\n".join(head + forces_body(F, "", "vx", "vy", "w", "ax", "ay", "eps", load=load))
    out = tuple(f"{n}_{j}" for n in ("v10", "v32", "g10", "g32", "f10") for j in LEGS3) + (
        "f21y_A", "f21y_1", "f21y_2", "f21z_A", "f21z_1", "f21z_2")
    args = ("P", "vx", "vy", "w", "ax", "ay", "eps") + extra
    dynamics = compile_driver("dynamics", args, full, out)
    forces = compile_driver("forces", args, full, ("f10_0", "f10_1", "f10_2"))
    # column k of M: eq. (23) at rest for a unit acceleration k less eq. (23) at rest, as the
    # block form differences it (the same arithmetic: the two forms give the same M); the
    # applied wrench, constant in the accelerations, is left out of the columns
    rest = ("0.0", "0.0", "0.0") if with_load else None
    cols = [forces_body(F, f"_k{k}", "0.0", "0.0", "0.0", *u, load=rest)
            for k, u in enumerate((("1.0", "0.0", "0.0"), ("0.0", "1.0", "0.0"),
                                   ("0.0", "0.0", "1.0"), ("0.0", "0.0", "0.0")))]
    cols.append([f"M{i}{k} = f10_{i}_k{k} - f10_{i}_k3" for i in LEGS3 for k in range(3)])
    M = tuple(f"M{i}{k}" for i in LEGS3 for k in range(3))
    mass = compile_driver("mass_matrix", ("P",), "\n".join(head + sum(cols, [])), M)
    bias = forces_body(F, "_b", "vx", "vy", "w", "0.0", "0.0", "0.0", load=load)
    model = compile_driver("model", ("P", "vx", "vy", "w") + extra,
                           "\n".join(head + sum(cols, []) + bias),
                           M + ("f10_0_b", "f10_1_b", "f10_2_b"))
    joints = compile_driver("joints", ("P", "vx", "vy", "w"), "\n".join(
        [_UNPACK] + [f"v10_{j}, v32_{j} = S.leg_velocity(vx, vy, w, dx{j}, dy{j}, rx{j}, ry{j}, "
                     f"{float(RAILS.e0[j, 0])!r}, {float(RAILS.e1[j, 0])!r}, invD)" for j in LEGS3]),
        ("lam10_0", "lam10_1", "lam10_2", "v10_0", "v10_1", "v10_2"))
    return pose, dynamics, forces, mass, model, joints


@functools.lru_cache(maxsize=64)
def state(robot: Robot):
    """The :class:`State` of a robot (shared: it keeps the last pose it solved)."""
    return State(robot)


class State:
    """The engine at one state of one robot, in floats.

    The methods take three floats or sequences of three floats and return
    tuples of floats; ``P`` is a pose of :meth:`pose` (the names of
    :data:`POSE`). The last pose is kept (the controller, the right-hand side
    and the events of ``simulate`` ask for the same pose in turn).
    """

    __slots__ = ("robot", "_pose", "_dynamics", "_forces", "_mass", "_model", "_joints",
                 "lo", "hi", "scale", "_key", "_value", "_loaded", "_own", "_rest", "_passed")

    def __init__(self, robot):
        self.robot = robot
        #: a payload or rail friction: the loaded drivers always (past the paper)
        self._loaded = loaded(robot, None)
        self._own = _drivers(robot, self._loaded)
        (self._pose, self._dynamics, self._forces, self._mass, self._model,
         self._joints) = self._own
        self._rest = (0.0, 0.0, 0.0) if self._loaded else ()
        self.lo, self.hi = robot.lam_min, robot.lam_max
        self.scale = det_scale(robot)
        self._key = self._value = self._passed = None

    def pose(self, x, y, phi):
        """Eq. (7)-(10) and K's cofactors and determinant (eq. 15-16) at a pose; a tuple, names :data:`POSE`."""
        key = (x, y, phi)
        if key == self._key:
            return self._value
        try:
            P = self._pose(x, y, phi)
        except ZeroDivisionError:
            raise SingularityError(f"type I singularity at phi = {phi!r}: every slider rail is "
                                   "parallel to its platform edge", kind="type I", value=phi) from None
        self._key, self._value = key, P
        return P

    def _guard(self, P, fn, *args):
        try:
            return fn(P, *args)
        except ZeroDivisionError:
            raise SingularityError("type II singularity: det K = 0", kind="type II",
                                   value=0.0) from None

    def _with(self, which, wrench):
        """The driver ``which`` (1 dynamics, 2 forces, 4 model) and the wrench arguments it takes."""
        if wrench is None:
            return self._own[which], self._rest
        return _drivers(self.robot, True)[which], tuple(wrench)

    def dynamics(self, q, qd, qdd, wrench=None):
        """Everything at one state: v10, v32, gamma10, gamma32, f10, f21y, f21z (three each), a flat tuple.

        ``wrench``: three floats applied to the platform (past the paper), or None.
        """
        fn, we = self._with(1, wrench)
        return self._guard(self.pose(*q), fn, *qd, *qdd, *we)

    def forces(self, q, qd, qdd, wrench=None):
        """f10 (eq. 23) at one state: three floats."""
        fn, we = self._with(2, wrench)
        return self._guard(self.pose(*q), fn, *qd, *qdd, *we)

    def mass_matrix(self, q):
        """M(q), nine floats row by row (row i: leg i): f10 at rest for a unit acceleration k, less f10 at rest."""
        return self._guard(self.pose(*q), self._mass)

    def model(self, q, qd, wrench=None):
        """M(q) (nine floats) and b(q, qd) (three), twelve floats."""
        fn, we = self._with(4, wrench)
        return self._guard(self.pose(*q), fn, *qd, *we)

    def accelerations(self, q, qd, f10, wrench=None):
        """Solve M qdd = f10 - b at one state: three floats."""
        a, b, c, d, e, f, g, h, k, b0, b1, b2 = self.model(q, qd, wrench)
        return solve3(((a, b, c), (d, e, f), (g, h, k)), (f10[0] - b0, f10[1] - b1, f10[2] - b2))

    def joints(self, q, qd):
        """lam10 (eq. 10) and v10 (eq. 14) of legs A, B, C: two tuples of three floats."""
        r = self._joints(self.pose(*q), *qd)
        return r[:3], r[3:]

    def margins(self, q):
        """Stroke margin (m, negative outside), the type I measure D and the normalised det K at a pose."""
        return self._margins(self.pose(*q))

    def _margins(self, P):
        lam = P[8], P[9], P[18], P[19], P[28], P[29]
        return min(min(lam) - self.lo, self.hi - max(lam)), P[2], P[34] / self.scale

    def passes(self, q, test):
        """``test(*margins)`` at the pose ``q``, remembered while the pose is the last one solved.

        A controller asks for the mass matrix and the bias forces at one pose: the
        second call finds the pose and its verdict.
        """
        P = self.pose(*q)
        if self._passed is P:
            return True
        if not test(*self._margins(P)):
            return False
        self._passed = P
        return True


def solve3(A, r):
    """x with A x = r for a 3x3 list of rows A and a 3-list r: Gaussian elimination, partial pivoting."""
    (a, b, c), (d, e, f), (g, h, k) = A
    r0, r1, r2 = r
    if abs(d) > abs(a):                     # pivot of column 0
        a, b, c, r0, d, e, f, r1 = d, e, f, r1, a, b, c, r0
    if abs(g) > abs(a):
        a, b, c, r0, g, h, k, r2 = g, h, k, r2, a, b, c, r0
    l1, l2 = d / a, g / a
    e, f, r1 = e - l1 * b, f - l1 * c, r1 - l1 * r0
    h, k, r2 = h - l2 * b, k - l2 * c, r2 - l2 * r0
    if abs(h) > abs(e):                     # pivot of column 1
        e, f, r1, h, k, r2 = h, k, r2, e, f, r1
    l2 = h / e
    k, r2 = k - l2 * f, r2 - l2 * r1
    x2 = r2 / k
    x1 = (r1 - f * x2) / e
    return (r0 - b * x1 - c * x2) / a, x1, x2
