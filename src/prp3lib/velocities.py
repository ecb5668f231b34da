r"""Velocities, connectivity conditions, Jacobians and virtual velocities, eq. (11)-(16).

Differentiating the loop closure of eq. (8) gives, for each leg, the
connectivity condition of eq. (14), which in the plane reads

.. math::

   v_{10}\, e_i + v_{32}\, d_i = \dot{\vec r}^G_0 + \dot\phi\, \vec k \times (A_1 - G),
   \qquad \omega_{21} = \dot\phi .

Its left side is the same 2x2 matrix as eq. (10); solving it leg by leg gives
the relative velocities. Collecting the three rows for :math:`v_{10}` gives the
inverse Jacobian :math:`J^{-1}`, whose singularities are discussed in
:mod:`prp3lib.singularities`.

The *virtual* velocities of eq. (15)-(16) answer another question: if joint
:math:`A_2` of one leg is given a unit velocity (along the rail, or across it)
while the other legs' joints :math:`A_2` stay fixed, how must the platform
move? Each collar slides along its platform edge, so only the component of a
leg's joint velocity normal to that edge, :math:`n_i = \vec k \times d_i`,
constrains the platform. The three such conditions form the 3x3 system
:math:`K\,[\vec v^G; \omega] = [n_i \cdot \vec v_{A_2,i}]` with rows
:math:`K_i = [\,n_i^T,\ (A_1-G)\cdot d_i\,]`, the type II matrix.
"""

from __future__ import annotations

import numpy as np

from . import engine
from .checks import TOL_TYPE_II, first_failure, type_ii_errors  # noqa: F401
from .checks import checked as _checked
from .engine.block import det_scale
from .engine.stages import cramer
from .frames import a10, a20, a21, a30, a32, u3, u3_tilde
from .geometry import inv_D, leg_geometry, r32, r3G
from .robot import E_RAIL, leg_index

__all__ = ["TOL_TYPE_II", "solve_leg", "velocity_rhs", "v10", "v32", "omega21",
           "inverse_jacobian", "type_ii_matrix", "type_ii_measure", "check_type_ii",
           "VirtualVelocities", "virtual_velocities", "angular_velocities", "joint_velocities",
           "connectivity_residual", "virtual_twist"]


@_checked
def solve_leg(geom, bx, by):
    r"""Solve :math:`a\, e_i + b\, d_i = (b_x, b_y)` for every leg and sample (Cramer's rule).

    Shared by the position (eq. 10), velocity (eq. 14) and acceleration
    (eq. 17) levels, which all have this left side.

    Returns
    -------
    along_rail, along_edge : ndarray (N, 3)

    Examples
    --------
    >>> from prp3lib.geometry import leg_geometry
    >>> from prp3lib.robot import Robot
    >>> g = leg_geometry(Robot(), np.zeros((3, 1)))
    >>> a, b = solve_leg(g, np.array([[0.5, -1.0, 0.5]]), np.array([[0.8660254, 0.0, -0.8660254]]))
    >>> a.round(6).tolist()   # each leg's rail direction e_i -> one unit along the rail
    [[1.0, 1.0, 1.0]]
    """
    return cramer(bx, by, geom.dx, geom.dy, E_RAIL[:, 0], E_RAIL[:, 1], inv_D(geom)[:, None])


@_checked
def velocity_rhs(geom, qd):
    r"""Right side of eq. (14): the velocity of the platform point at :math:`A_2`, (N, 3) x 2.

    :math:`\dot{\vec r}^G_0 + \dot\phi\,\vec k\times(A_1 - G)`.

    Examples
    --------
    >>> from prp3lib.geometry import leg_geometry
    >>> from prp3lib.robot import Robot
    >>> g = leg_geometry(Robot(), np.zeros((3, 1)))
    >>> bx, by = velocity_rhs(g, np.array([[0.0], [1.0], [0.0]]))
    >>> by.tolist()
    [[1.0, 1.0, 1.0]]
    """
    vx, vy, w = np.asarray(qd, dtype=float)
    w_ = w[:, None]
    return vx[:, None] - w_ * geom.ry, vy[:, None] + w_ * geom.rx


def _geom(robot, q, t=None, check=True):
    return leg_geometry(robot, q, t, check=check)


def leg_velocities(geom, qd):
    """v10 and v32 of eq. (14) as leg-major (3, N) arrays, for a geometry already solved."""
    return engine.block.velocities_of(geom.dx.T, geom.dy.T, geom.rx.T, geom.ry.T, inv_D(geom),
                                      np.asarray(qd, dtype=float))


@_checked
def v10(robot, q, qd):
    r"""Slider velocities :math:`v_{10}^i = \dot\lambda_{10}^i` (m/s), eq. (14); (N, 3).

    Notes
    -----
    Eq. (13)-(14).

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> v10(Robot(), np.zeros((3, 1)), np.array([[0.0], [0.1], [0.0]])).round(5).tolist()
    [[0.11547, -0.05774, -0.05774]]
    """
    return leg_velocities(_geom(robot, q), qd)[0].T


@_checked
def v32(robot, q, qd):
    r"""Slip velocities :math:`v_{32}^i = \dot\lambda_{32}^i` (m/s) of the platform in the collars, eq. (14); (N, 3).

    :math:`v_{32}^i` is the velocity of the platform relative to collar *i*
    along the edge direction :math:`d_i` (:math:`\lambda_{32} = (A_3 - A_2)\cdot d_i`):
    positive when the platform slips through the collar along :math:`+d_i`,
    that is when the collar moves along :math:`-d_i` relative to the platform.

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> v32(Robot(), np.zeros((3, 1)), np.array([[0.0], [0.1], [0.0]])).round(5).tolist()
    [[-0.05774, 0.11547, -0.05774]]
    """
    return leg_velocities(_geom(robot, q), qd)[1].T


@_checked
def omega21(qd):
    r"""Collar angular velocities :math:`\omega_{21}^i = \dot\phi`, eq. (12); (N, 3), equal columns.

    Examples
    --------
    >>> omega21(np.array([[0.0], [0.0], [0.5]])).tolist()
    [[0.5, 0.5, 0.5]]
    """
    return engine.equal_columns(qd[2])


@_checked
def inverse_jacobian(robot, q):
    r"""Inverse Jacobian :math:`J^{-1}`, (N, 3, 3): :math:`v_{10} = J^{-1} [\dot x^G, \dot y^G, \dot\phi]^T`.

    Row *i* is :math:`[\,d_{iy},\ -d_{ix},\ -(A_1-G)\cdot d_i\,] / \sin(\phi-\pi/3)`;
    it blows up at a type I singularity and loses rank at a type II one.

    Notes
    -----
    Eq. (14), collected over the three legs.

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> Jinv = inverse_jacobian(Robot(), np.zeros((3, 1)))
    >>> (Jinv[0] @ [0.0, 0.1, 0.0]).round(5).tolist()
    [0.11547, -0.05774, -0.05774]
    """
    g = _geom(robot, q)
    invD = inv_D(g)[:, None]
    m = g.rx * g.dx + g.ry * g.dy
    return np.stack([g.dy * invD, -g.dx * invD, -m * invD], axis=2)


def _K_rows(geom):
    """Rows of the type II matrix K as component arrays (N, 3): (n_x, n_y, (A1 - G).d)."""
    return -geom.dy, geom.dx, geom.rx * geom.dx + geom.ry * geom.dy


@_checked
def type_ii_matrix(robot, q):
    r"""The platform's 3x3 system :math:`K`, (N, 3, 3); row *i* is :math:`[n_i^T,\ (A_1-G)\cdot d_i]`.

    :math:`K` maps the platform twist to the normal velocities
    :math:`n_i\cdot\vec v_{A_2}` and, transposed, the normal forces of the
    collars on the platform to the platform's resultant force and moment about G.

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> K = type_ii_matrix(Robot(), np.zeros((3, 1)))
    >>> K.shape
    (1, 3, 3)
    """
    g = _geom(robot, q, check=False)
    return np.stack(_K_rows(g), axis=2)


def cofactors(geom):
    """Columns of adj(K) (cofactor rows of K) and det K, component arrays (N, 3) and (N,).

    Row i of K is ``(kx, ky, km) = (-dy_i, dx_i, m_i)``, ``m_i = (A1_i - G) . d_i``;
    the (N, 3) results are views of leg-major (3, N) arrays (eq. 15-16).
    """
    cx, cy, cm, det = engine.block.cofactors_of(geom.dx.T, geom.dy.T, geom.rx.T, geom.ry.T)
    return cx.T, cy.T, cm.T, det


@_checked
def type_ii_measure(robot, q=None, *, geom=None):
    r"""Normalised type II measure :math:`\det K / \det K_{\rm central}`, (N,).

    It is 1 at the central configuration and 0 where the three lines through
    the collars normal to the platform edges meet in one point. For this robot
    it equals :math:`1 - \tfrac{2}{\sqrt3\, l_0}\sum_i \lambda_{32}^i` (a check
    the tests make).

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> type_ii_measure(Robot(), np.zeros((3, 1))).round(12).tolist()
    [1.0]
    """
    if geom is None:
        geom = _geom(robot, q, check=False)
    return cofactors(geom)[3] / det_scale(robot)


@_checked
def check_type_ii(robot, geom, t=None, tol=TOL_TYPE_II, measure=None):
    """Raise :class:`SingularityError` where ``|type_ii_measure| < tol``.

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> from prp3lib.geometry import leg_geometry
    >>> check_type_ii(Robot(), leg_geometry(Robot(), np.zeros((3, 1))))
    """
    mu = type_ii_measure(robot, geom=geom) if measure is None else measure
    err = first_failure(type_ii_errors(mu, t, tol))
    if err is not None:
        raise err


class VirtualVelocities:
    r"""Virtual velocities of eq. (16) for the three sets and three legs.

    For set ``s`` in ``("a", "y", "z")`` (a unit velocity of the slider along
    its rail; of joint :math:`A_2` across the rail, :math:`y_1`; of joint
    :math:`A_2` along the rail, :math:`z_1`) applied at leg ``j``, with the other
    legs' joints held:

    ``omega[s]`` : (N, 3), column j
        :math:`\omega^{v}_{21}`, equal in the three legs (eq. 7).
    ``vG[s]`` : tuple of two (N, 3) arrays
        virtual velocity of G (x and y).
    ``v32[s]`` : (N, 3, 3), ``[:, j, i]``
        :math:`v^{v}_{32}` of leg ``i`` for an input at leg ``j``.
    """

    __slots__ = ("omega", "vG", "v32")


@_checked
def virtual_velocities(geom, *, cof=None, v32_legs=(0, 1, 2)):
    r"""Virtual velocities of the three sets of eq. (16), from the constraint equations (15).

    Parameters
    ----------
    geom : LegGeometry
        From :func:`prp3lib.geometry.leg_geometry`.
    cof : tuple, optional
        Cofactors of K already computed (as kept in a :class:`~prp3lib.kinematics.Kinematics`).
    v32_legs : tuple of int
        Legs whose virtual collar velocities are wanted (the virtual-work
        formulas need only leg A's, whose open tree carries the platform).

    Notes
    -----
    Eq. (15)-(16). An input :math:`\vec u` at joint :math:`A_2` of leg *j*
    moves the platform with twist :math:`K^{-1}\hat e_j\,(n_j\cdot\vec u)`;
    :math:`n_j\cdot e_j = -\sin(\phi-\pi/3)` and
    :math:`n_j\cdot y_1 = \cos(\phi-\pi/3)`. Each collar then slides with
    :math:`v_{32}^i = d_i\cdot(\vec v^G + \omega\,\vec k\times(A_1-G) - \vec u_i)`.

    Examples
    --------
    >>> from prp3lib.robot import Robot
    >>> from prp3lib.geometry import leg_geometry
    >>> vv = virtual_velocities(leg_geometry(Robot(), np.zeros((3, 1))))
    >>> vv.omega["a"].round(4).tolist()  # a unit slider speed turns the platform
    [[3.3333, 3.3333, 3.3333]]
    """
    cx, cy, cm, det = cofactors(geom) if cof is None else cof
    invdet = (1.0 / det)[:, None]
    D = geom.D[:, None]
    C = (0.5 * geom.c + (0.5 * np.sqrt(3.0)) * geom.s)[:, None]     # cos(phi - pi/3)
    e = E_RAIL
    legs = list(v32_legs)
    dx, dy = geom.dx[:, legs], geom.dy[:, legs]
    mom = geom.rx[:, legs] * dy - geom.ry[:, legs] * dx           # d_i . (k x r_i)
    vv = VirtualVelocities()
    vv.omega, vv.vG, vv.v32 = {}, {}, {}
    for key, gain in (("a", -D), ("y", C)):
        g = gain * invdet
        w = cm * g
        vx, vy = cx * g, cy * g
        vv.omega[key], vv.vG[key] = w, (vx, vy)
        # v32[:, j, i] = d_i . (vG + w k x r_i) - d_i . u_j delta_ij
        v = (vx[:, :, None] * dx[:, None, :] + vy[:, :, None] * dy[:, None, :]
             + w[:, :, None] * mom[:, None, :])
        for col, i in enumerate(legs):
            if key == "a":     # d_i . e_i = cos(phi - pi/3)
                v[:, i, col] -= e[i, 0] * geom.dx[:, i] + e[i, 1] * geom.dy[:, i]
            else:              # d_i . y1_i = sin(phi - pi/3)
                v[:, i, col] -= e[i, 0] * geom.dy[:, i] - e[i, 1] * geom.dx[:, i]
        vv.v32[key] = v
    vv.omega["z"], vv.vG["z"], vv.v32["z"] = vv.omega["a"], vv.vG["a"], vv.v32["a"]
    return vv


# ---------------------------------------------------------------------------
# The matrix recursions of eq. (11)-(13), leg by leg, for teaching and checks
# ---------------------------------------------------------------------------

@_checked
def angular_velocities(robot, kin, leg):
    r"""Absolute angular velocities :math:`\vec\omega_{k0}` of a leg's bodies from the recursion (11).

    :math:`\tilde\omega_{k0} = a_{k,k-1}\tilde\omega_{k-1,0}a_{k,k-1}^T + \omega_{k,k-1}\tilde u_3`,
    with :math:`\omega_{10} = 0`, :math:`\omega_{21} = \dot\phi`, :math:`\omega_{32} = 0`.

    Returns
    -------
    list of three (N, 3, 3) skew matrices, each in its body's own frame.

    Notes
    -----
    Eq. (11)-(12).

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.2), [1.0])
    >>> W = angular_velocities(Robot(), kin, "A")
    >>> bool(np.isclose(W[1][0, 1, 0], kin.qd[2, 0]))   # the collar turns with phi-dot about z2
    True
    >>> bool(np.isclose(W[2][0, 1, 2], kin.qd[2, 0]))   # the same vector is -phi-dot x3 in T3
    True
    """
    j = "ABC".index(leg) if isinstance(leg, str) else leg
    alpha = robot.alpha[j]
    phi = kin.q[2]
    A = [np.broadcast_to(a10(alpha), phi.shape + (3, 3)), a21(phi), np.broadcast_to(a32(), phi.shape + (3, 3))]
    rel = [np.zeros_like(phi), kin.qd[2], np.zeros_like(phi)]
    out, W = [], np.zeros(phi.shape + (3, 3))
    for a, w in zip(A, rel):
        W = a @ W @ np.swapaxes(a, -1, -2) + w[:, None, None] * u3_tilde
        out.append(W)
    return out


@_checked
def joint_velocities(robot, kin, leg):
    r"""Velocities :math:`\vec v_{k0}` of the joints :math:`A_1, A_2, A_3` from the recursion (13).

    :math:`\vec v_{k0} = a_{k,k-1}\vec v_{k-1,0} + a_{k,k-1}\tilde\omega_{k-1,0}\vec r_{k,k-1} + v_{k,k-1}\vec u_3`,
    each in its body's frame; :math:`\vec r_{21} = 0`, :math:`\vec r_{32} = \lambda_{32} a_{32}^T u_3`.

    Notes
    -----
    Eq. (13).

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [1.0])
    >>> V = joint_velocities(Robot(), kin, "A")
    >>> bool(np.isclose(V[0][0, 2], kin.v10[0, 0]))   # the slider moves along its z1
    True
    """
    j = "ABC".index(leg) if isinstance(leg, str) else leg
    alpha = robot.alpha[j]
    phi = kin.q[2]
    n = phi.shape[0]
    W = angular_velocities(robot, kin, j)
    A = [np.broadcast_to(a10(alpha), (n, 3, 3)), a21(phi), np.broadcast_to(a32(), (n, 3, 3))]
    rvec = [np.zeros((n, 3)), np.zeros((n, 3)), r32(kin.lam32[:, j])]
    vrel = [kin.v10[:, j], np.zeros(n), kin.v32[:, j]]
    out, v, Wprev = [], np.zeros((n, 3)), np.zeros((n, 3, 3))
    for k in range(3):
        a = A[k]
        v = np.einsum("nij,nj->ni", a, v + np.einsum("nij,nj->ni", Wprev, rvec[k])) + vrel[k][:, None] * u3
        out.append(v)
        Wprev = W[k]
    return out


@_checked
def connectivity_residual(robot, kin):
    r"""Residual of the connectivity conditions (14) in matrix form, (N, 3 legs, 2) in m/s.

    :math:`v_{10}\,u_j^T a_{10}^T u_3 + v_{32}\,u_j^T a_{30}^T u_3 - u_j^T\dot{\vec r}^G_0
    + \dot\phi\, u_j^T a_{20}^T\tilde u_3\{\vec r_{32} + a_{32}^T \vec r_3^G\}`, j = 1, 2.
    (As corrected: see the errata, eq. 14.)

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(x_amp=0.01, phi_amp=0.1), [0.7, 1.9])
    >>> float(np.abs(connectivity_residual(Robot(), kin)).max()) < 1e-15
    True
    """
    n = kin.t.shape[0]
    out = np.empty((n, 3, 2))
    phi = kin.q[2]
    rg3 = r3G(robot)
    for j in range(3):
        al = robot.alpha[j]
        z1 = a10(al).T @ u3
        A30 = a30(al, phi)
        A20 = a20(al, phi)
        z3 = A30[:, 2, :]                                   # a30^T u3 (rows of a30 are frame axes)
        lever = r32(kin.lam32[:, j]) + (a32().T @ rg3)     # A2 -> G in frame 2
        rot_term = np.einsum("nki,kl,nl->ni", A20, u3_tilde, lever)
        lhs = kin.v10[:, j, None] * z1 + kin.v32[:, j, None] * z3
        rhs = np.stack([kin.qd[0], kin.qd[1], np.zeros(n)], axis=1) - kin.qd[2][:, None] * rot_term
        out[:, j, :] = (lhs - rhs)[:, :2]
    return out


# ---------------------------------------------------------------------------
# one virtual motion as a platform twist
# ---------------------------------------------------------------------------
@_checked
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
    j = leg_index(leg)
    vx, vy = vv.vG[key]
    return np.stack([vx[:, j], vy[:, j], vv.omega[key][:, j]], axis=1)
