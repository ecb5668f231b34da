r"""Direct kinematics: the platform pose from the three slider positions, in closed form.

The inverse problem (:mod:`prp3lib.geometry`) goes from the pose to the joints;
the direct one goes back, from the actuated joints :math:`\lambda_{10}^i` to
:math:`(x_0^G, y_0^G, \phi)`. Write the loop closure of leg *i* (eq. 8-10) as

.. math::

   B_i + \lambda_{32}^i d_i = G + R(\phi)\, p_i, \qquad
   B_i = A_0^i + (l_0/\sqrt3 + \lambda_{10}^i)\, e_i,

with :math:`d_i = R(\phi) d_i^0` the platform edge and :math:`p_i` the vector
:math:`G \to A_3` at :math:`\phi = 0`. Crossing with :math:`d_i` removes the
unknown collar position :math:`\lambda_{32}^i`:
:math:`G\times d_i = B_i\times d_i - p_i\times d_i^0`. The three edges of the
platform close a triangle, :math:`\sum_i d_i = 0`, so the sum of the three
equations removes G as well and leaves one equation in :math:`\phi`,

.. math::

   a\cos\phi + b\sin\phi = c, \quad a = \sum_i B_i\times d_i^0,\quad
   b = \sum_i B_i\cdot d_i^0,\quad c = \sum_i p_i\times d_i^0 .

Its two roots per turn are symmetric about :math:`\chi = \operatorname{atan2}(b, a)`.
For this robot (platform and base of the same size) one of them is
:math:`\phi = \pi/3` for *every* slider position: there the platform edges lie
along the rails (the type I singularity), the sliders are decoupled from the
platform and this "assembly" is degenerate. The other root,
:math:`\phi = 2\chi - \pi/3`, is the robot's own: a real root always exists, and
the pose is unique. G then follows from two legs (a 2x2 system of determinant
:math:`d_A\times d_B = \sin(2\pi/3)`), and :math:`\lambda_{32}^i` from a dot
product. What the sliders cannot reach is a pose whose collars fit on their edges.
"""

from __future__ import annotations

import math

import numpy as np

from . import checks
from .errors import PRP3Error, WorkspaceError
from .geometry import check_strokes, first_failure, geometry_errors, leg_geometry
from .robot import LEGS, SQRT3, Robot
from .velocities import type_ii_errors, type_ii_measure

__all__ = ["ForwardKinematics", "AssemblyModes", "closure_sum", "pose_at", "assembly_modes",
           "forward_kinematics", "PHI_DEGENERATE"]

#: The root of eq. (a cos phi + b sin phi = c) that every slider position has: the platform's
#: edges on the rails (a type I orientation).
PHI_DEGENERATE = math.pi / 3.0


def _frame(robot):
    """Rails e, base vertices A0, edges d0 at phi = 0 and G -> A3 at phi = 0, (3, 2) each; kappa_i = p_i x d0_i."""
    beta = robot.alpha - math.pi / 3.0
    d0 = np.stack([np.cos(beta), np.sin(beta)], axis=1)
    p = robot.rG3
    kappa = p[:, 0] * d0[:, 1] - p[:, 1] * d0[:, 0]
    return robot.e, robot.r00, d0, p, kappa


def _sliders(robot, lam10):
    """Slider points B_i = A0_i + (l0/sqrt3 + lam10_i) e_i, components (N, 3) each."""
    e, A0, *_ = _frame(robot)
    s = robot.l0 / SQRT3 + lam10
    return A0[:, 0] + s * e[:, 0], A0[:, 1] + s * e[:, 1]


def _checked_lam10(robot, lam10, fn):
    robot = checks.robot_arg(robot, who=fn)
    lam, one = checks.leg_states(lam10, fn, "lam10")
    try:
        check_strokes(robot, lam, np.zeros_like(lam))
    except (PRP3Error, ValueError) as exc:
        exc.args = (f"{fn}: no pose has these slider positions: {exc}",)
        raise
    return robot, lam, one


def closure_sum(robot: Robot, lam10):
    r"""Coefficients of :math:`a\cos\phi + b\sin\phi = c`, the sum of the three loop closures.

    Parameters
    ----------
    robot : Robot
    lam10 : array_like, shape (3,) or (N, 3)
        Slider positions (m), one column a leg; finite, not checked against the strokes.

    Returns
    -------
    a, b, c : ndarray, shape (N,)
        (m); ``c`` is the same for every slider position, :math:`3 l_0/2`.

    Notes
    -----
    Eq. (10) of each leg crossed with its edge direction :math:`d_i`, then summed:
    :math:`\sum_i d_i = 0` removes the position of G.

    Examples
    --------
    >>> a, b, c = closure_sum(Robot(), [0.0, 0.0, 0.0])
    >>> [round(float(v[0]), 6) for v in (a, b, c)]        # 3 l0 / 2, sqrt3 l0 / 2, 3 l0 / 2
    [0.45, 0.259808, 0.45]
    """
    robot = checks.robot_arg(robot, who="closure_sum")
    lam, _ = checks.leg_states(lam10, "closure_sum", "lam10", finite=True)
    _, _, d0, _, kappa = _frame(robot)
    Bx, By = _sliders(robot, lam)
    a = (Bx * d0[:, 1] - By * d0[:, 0]).sum(axis=1)
    b = (Bx * d0[:, 0] + By * d0[:, 1]).sum(axis=1)
    return a, b, np.full(a.shape, kappa.sum())


def pose_at(robot: Robot, lam10, phi):
    r"""Position of G and collar positions for slider positions and a root :math:`\phi` of :func:`closure_sum`.

    Parameters
    ----------
    robot : Robot
    lam10 : array_like, shape (N, 3)
        Slider positions (m).
    phi : array_like, shape (N,)
        Orientations (rad), roots of :math:`a\cos\phi + b\sin\phi = c`.

    Returns
    -------
    x, y : ndarray (N,)
        Position of G (m), from the closures of legs A and B crossed with their edges.
    lam32 : ndarray (N, 3)
        :math:`\lambda_{32}^i = d_i\cdot(G + R p_i - B_i)` (m).

    Notes
    -----
    Eq. (10) crossed with :math:`d_i` is linear in G,
    :math:`G\times d_i = B_i\times d_i - p_i\times d_i^0`; two legs give G (the
    determinant :math:`d_A\times d_B = \sin(2\pi/3)` never vanishes), and the
    third closure holds because :math:`\phi` solves their sum.

    Examples
    --------
    >>> x, y, lam32 = pose_at(Robot(), np.zeros((1, 3)), np.zeros(1))
    >>> bool(np.allclose([x[0], y[0]], 0.0) and np.allclose(lam32, 0.0))
    True
    """
    robot = checks.robot_arg(robot, who="pose_at")
    lam = checks.leg_states(lam10, "pose_at", "lam10", finite=True)[0]
    phi = checks.finite_array(phi, "phi", "pose_at")
    if phi.ndim > 1 or phi.size != lam.shape[0]:
        raise ValueError(f"pose_at: phi must have shape ({lam.shape[0]},), one orientation a row "
                         f"of lam10, got shape {phi.shape}")
    phi = phi.reshape(-1, 1)
    _, _, d0, p, kappa = _frame(robot)
    c, s = np.cos(phi), np.sin(phi)
    dx, dy = c * d0[:, 0] - s * d0[:, 1], s * d0[:, 0] + c * d0[:, 1]
    Bx, By = _sliders(robot, lam)
    h = Bx * dy - By * dx - kappa                       # G x d_i = h_i
    det = dx[:, 0] * dy[:, 1] - dy[:, 0] * dx[:, 1]
    x = (dx[:, 0] * h[:, 1] - dx[:, 1] * h[:, 0]) / det
    y = (dy[:, 0] * h[:, 1] - dy[:, 1] * h[:, 0]) / det
    px, py = c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1]
    lam32 = dx * (x[:, None] + px - Bx) + dy * (y[:, None] + py - By)
    return x, y, lam32


class AssemblyModes:
    """The two roots of the direct problem for N slider positions.

    Attributes
    ----------
    phi : ndarray (N, 2)
        The roots :math:`\\chi \\pm \\arccos(c/r)`, wrapped into (-2 pi/3, 4 pi/3]: the
        robot's own first, the one nearer the degenerate :math:`\\pi/3` second.
    q : ndarray (N, 2, 3)
        Their poses (xG, yG, phi).
    lam32 : ndarray (N, 2, 3)
        Their collar positions (m).
    inside : ndarray of bool (N, 2)
        True where every collar is inside its stroke.
    degenerate : ndarray of bool (N, 2)
        True for the root at a type I orientation (the platform's edges on the rails).
    """

    __slots__ = ("phi", "q", "lam32", "inside", "degenerate")


def _wrap(phi):
    """Angles into (-2 pi/3, 4 pi/3], the range between the type II poles that holds the strokes' [-pi/3, pi]."""
    return 4.0 * math.pi / 3.0 - np.mod(4.0 * math.pi / 3.0 - phi, 2.0 * math.pi)


def assembly_modes(robot: Robot, lam10):
    r"""Both roots of the direct problem, from the general solution of :math:`a\cos\phi + b\sin\phi = c`.

    Parameters
    ----------
    robot : Robot
    lam10 : array_like, shape (3,) or (N, 3)
        Slider positions (m), inside the strokes.

    Returns
    -------
    AssemblyModes

    Notes
    -----
    The sum of the loop closures of eq. (10) (:func:`closure_sum`); with
    :math:`r = \sqrt{a^2+b^2}` the roots are :math:`\operatorname{atan2}(b, a)
    \pm\arccos(c/r)`. This is the textbook route, kept as a check of
    :func:`forward_kinematics` (which uses the reflection :math:`2\chi - \pi/3`,
    exact also where the roots come close); one root is always the type I
    orientation :math:`\pi/3`.

    Examples
    --------
    >>> m = assembly_modes(Robot(), [0.0, 0.0, 0.0])
    >>> np.round(m.phi, 12).tolist(), m.degenerate.tolist()
    ([[0.0, 1.047197551197]], [[False, True]])
    """
    robot, lam, _ = _checked_lam10(robot, lam10, "assembly_modes")
    a, b, c = closure_sum(robot, lam)
    psi = np.arctan2(b, a)
    beta = np.arccos(np.clip(c / np.hypot(a, b), -1.0, 1.0))
    phi = _wrap(np.stack([psi - beta, psi + beta], axis=1))
    off = np.abs(np.angle(np.exp(1j * (phi - PHI_DEGENERATE))))   # angular distance to pi/3
    swap = off[:, 0] < off[:, 1]                        # the degenerate root second
    phi[swap] = phi[swap, ::-1]
    n = lam.shape[0]
    m = AssemblyModes()
    m.phi = phi
    m.q = np.empty((n, 2, 3))
    m.lam32 = np.empty((n, 2, 3))
    for k in range(2):
        x, y, l32 = pose_at(robot, lam, phi[:, k])
        m.q[:, k] = np.stack([x, y, phi[:, k]], axis=1)
        m.lam32[:, k] = l32
    m.inside = ((m.lam32 >= robot.lam_min) & (m.lam32 <= robot.lam_max)).all(axis=2)
    m.degenerate = np.abs(np.sin(phi - PHI_DEGENERATE)) < 1e-9
    return m


class ForwardKinematics:
    """The pose (and its rates) of the robot's own assembly mode for given slider positions.

    Attributes
    ----------
    q : ndarray (N, 3), or (3,) for one state
        Platform pose (xG, yG, phi), (m, m, rad).
    qd : ndarray (N, 3) or (3,), or None
        Its rates (m/s, m/s, rad/s), when slider velocities were given.
    lam32 : ndarray (N, 3) or (3,)
        Positions of the platform in the collars (m).
    """

    __slots__ = ("q", "qd", "lam32")

    def __repr__(self):
        return f"ForwardKinematics(q shape {self.q.shape}, qd {'None' if self.qd is None else 'given'})"


def _checked_rates(v10, n, fn):
    v, _ = checks.leg_states(v10, fn, "v10")
    if v.shape[0] != n:
        raise ValueError(f"{fn}: v10 must have the shape of lam10, {n} state(s) of 3 legs; "
                         f"got {v.shape[0]}")
    bad = ~np.isfinite(v)
    if bad.any():
        k = int(np.argmax(bad.any(axis=1)))
        j = int(np.argmax(bad[k]))
        raise ValueError(f"{fn}: leg {LEGS[j]}: v10 is not finite at sample {k}: {v[k, j]}")
    return v


def forward_kinematics(robot: Robot, lam10, v10=None):
    r"""Platform pose from the slider positions (direct kinematics), and its rates from the slider velocities.

    Parameters
    ----------
    robot : Robot
    lam10 : array_like, shape (3,) or (N, 3)
        Slider positions :math:`\lambda_{10}^i` (m), one column a leg.
    v10 : array_like, same shape, optional
        Slider velocities (m/s).

    Returns
    -------
    ForwardKinematics
        ``q`` (and ``qd``): (N, 3), or (3,) for one state, columns (xG, yG, phi).

    Raises
    ------
    WorkspaceError
        A slider outside its stroke, or a collar that would leave its platform
        edge (no pose of the robot has these slider positions).
    SingularityError
        The pose is within the library's tolerances of a type I
        (``prp3lib.checks.TOL_TYPE_I``) or type II
        (``prp3lib.checks.TOL_TYPE_II``) singularity.
    ValueError, TypeError
        Malformed input: wrong shape, not finite, not real numbers.

    Notes
    -----
    Closed form, no iteration. The sum of the loop closures of eq. (10)
    crossed with the edge directions gives :math:`a\cos\phi+b\sin\phi=c`
    (:func:`closure_sum`); its roots are symmetric about
    :math:`\chi=\operatorname{atan2}(b,a)` and one is the degenerate
    :math:`\pi/3`, so the robot's root is :math:`\phi = 2\chi-\pi/3`; G and
    :math:`\lambda_{32}` follow from :func:`pose_at`. The rates solve the
    velocity equations of eq. (14) collected over the legs,
    :math:`K\,\dot{\vec x} = -\sin(\phi-\pi/3)\,v_{10}` (:math:`K` of
    :func:`prp3lib.velocities.type_ii_matrix`, rows :math:`[n_i^T, (A_1-G)\cdot d_i]`).

    Examples
    --------
    >>> fk = forward_kinematics(Robot(), [0.02887, -0.01443, -0.01443])
    >>> fk.q.round(4).tolist()        # G raised by 2.5 cm, no rotation
    [-0.0, 0.025, 0.0]
    >>> forward_kinematics(Robot(), [0.3, 0.3, -0.17])
    Traceback (most recent call last):
    ...
    prp3lib.errors.WorkspaceError: forward_kinematics: no pose has these slider positions: leg C: collar leaves its platform edge at sample 0: lam32 = 0.3782 m, stroke [-0.1732, 0.3464] m
    """
    fn = "forward_kinematics"
    robot, lam, one = _checked_lam10(robot, lam10, fn)
    n = lam.shape[0]
    v = None if v10 is None else _checked_rates(v10, n, fn)
    a, b, _ = closure_sum(robot, lam)
    phi = _wrap(2.0 * np.arctan2(b, a) - PHI_DEGENERATE)
    x, y, lam32 = pose_at(robot, lam, phi)
    q = np.stack([x, y, phi])                            # (3, N), the library's pose rows
    # the pose's geometry, its joints and lever arms A1 - G from the direct solution (eq. 10's
    # Cramer solve would lose them near type I, where this solution stays well conditioned)
    g = leg_geometry(robot, q, check=False)
    Bx, By = _sliders(robot, lam)
    g.lam10[...], g.lam32[...], g.rx[...], g.ry[...] = lam, lam32, Bx - x[:, None], By - y[:, None]
    try:
        check_strokes(robot, lam, lam32)
        stroke = None
    except (PRP3Error, ValueError) as exc:
        stroke = exc
    type_i = geometry_errors(robot, g, None, None)[0]
    err = first_failure([type_i, stroke, type_ii_errors(type_ii_measure(robot, geom=g))[0]])
    if err is not None:
        err.args = (f"{fn}: {'no pose has these slider positions: ' if err is stroke else ''}"
                    f"{err.args[0]}",)
        raise err
    out = ForwardKinematics()
    out.q, out.lam32, out.qd = q.T.copy(), lam32, None
    if v is not None:
        K = np.stack([-g.dy, g.dx, g.rx * g.dx + g.ry * g.dy], axis=2)   # type_ii_matrix's rows
        out.qd = -np.linalg.solve(K, (g.D[:, None] * v)[..., None])[..., 0]
    if one:
        out.q, out.lam32 = out.q[0], out.lam32[0]
        out.qd = None if out.qd is None else out.qd[0]
    return out
