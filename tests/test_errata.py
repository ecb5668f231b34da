"""One test per entry of book/errata.md.

Each numerical erratum is evaluated as printed and as corrected; the corrected
form passes an independent check (a finite difference, an energy balance, the
Newton-Euler solution) that the printed form fails. The erratum of notation of
eq. (25) is shown to give the right numbers; the convention of eq. (19) is
checked against an energy route that never uses eq. (19).
"""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, PoseTrajectory, Robot, inverse_dynamics, inverse_kinematics
from prp3lib.frames import a10, a20, a30, a32, u1, u3, u3_tilde
from prp3lib.geometry import r32, r3G
from prp3lib.robot import E_RAIL
from prp3lib.velocities import angular_velocities, inverse_jacobian, virtual_velocities
from prp3lib.accelerations import angular_accelerations
from prp3lib.wrenches import planar_wrenches

ROBOT = Robot()
T = np.linspace(0.2, 2.8, 27)
MIXED = CosineTrajectory(x_amp=0.01, y_amp=0.02, phi_amp=0.15)


def _fd(f, t, h=1e-5):
    return (f(t + h) - f(t - h)) / (2 * h)


def test_eq12_omega30_in_platform_frame():
    """Eq. (12): omega_30 is phi-dot u3 in T2 (and T0), but -phi-dot u1 in T3, whose z3 lies in the plane."""
    kin = inverse_kinematics(ROBOT, MIXED, T)
    W = angular_velocities(ROBOT, kin, "A")[2]
    w3 = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=1)
    phid = kin.qd[2]
    assert np.allclose(w3, -phid[:, None] * u1, atol=1e-14)
    assert not np.allclose(w3, phid[:, None] * u3, atol=1e-3)


def test_eq14_v32_axis_is_a30():
    """Eq. (14): the collar's sliding velocity acts along a30^T u3 (z3 in T0), not a32^T u3."""
    kin = inverse_kinematics(ROBOT, MIXED, T)
    for j in range(3):
        al = ROBOT.alpha[j]
        lever = r32(kin.lam32[:, j]) + a32().T @ r3G(ROBOT)
        rot_term = np.einsum("nki,kl,nl->ni", a20(al, kin.q[2]), u3_tilde, lever)
        rhs = np.stack([kin.qd[0], kin.qd[1], 0 * kin.t], 1) - kin.qd[2][:, None] * rot_term
        z1 = a10(al).T @ u3
        corrected = kin.v10[:, j, None] * z1 + kin.v32[:, j, None] * a30(al, kin.q[2])[:, 2, :]
        printed = kin.v10[:, j, None] * z1 + kin.v32[:, j, None] * (a32().T @ u3)
        assert np.abs(corrected - rhs)[:, :2].max() < 1e-14
        assert np.abs(printed - rhs)[:, :2].max() > 1e-4


def test_eq17_skew_not_vector():
    """Eq. (17): the phi-dot^2, phi-ddot and Coriolis terms need the skew matrix u3~, not the vector u3.

    With u3 in their place the products are not even defined as vectors of the
    plane (a20^T u3 is normal to it, so u_j^T a20^T u3 = 0 and the terms vanish):
    the accelerations then miss the centripetal, tangential and Coriolis parts
    and disagree with a finite difference of v10.
    """
    kin = inverse_kinematics(ROBOT, MIXED, T)
    fd = _fd(lambda s: inverse_kinematics(ROBOT, MIXED, s).v10, T)
    assert np.abs(kin.gamma10 - fd).max() < 1e-7
    # the printed form: drop the three terms (their projections vanish)
    from prp3lib.velocities import solve_leg
    ax, ay, _ = kin.qdd
    printed = solve_leg(kin.geom, np.repeat(ax[:, None], 3, 1), np.repeat(ay[:, None], 3, 1))[0]
    assert np.abs(printed - fd).max() > 1e-3


def test_eq18_eps21_is_phi_ddot():
    """Eq. (18): epsilon_21 = phi-ddot u3 (printed with a single dot)."""
    kin = inverse_kinematics(ROBOT, MIXED, T)
    eps = angular_accelerations(ROBOT, kin, "A")[1][:, 2]
    fd = _fd(lambda s: CosineTrajectory(x_amp=0.01, y_amp=0.02, phi_amp=0.15).evaluate(s)[1][2], T)
    assert np.abs(eps - fd).max() < 1e-8
    printed = kin.qd[2]                                 # eps21 = phi-dot u3, as printed
    assert np.abs(printed - fd).max() > 1e-2


def _static_energy_route(robot, q):
    """Actuator forces at rest from the potential energy through the Jacobian."""
    J = np.linalg.inv(inverse_jacobian(robot, np.asarray(q, float).reshape(3, 1))[0])
    return robot.m3 * robot.g * J[1, :] + (robot.m1 + robot.m2) * robot.g * E_RAIL[:, 1]


@pytest.mark.parametrize("q", [(0.0, 0.0, 0.0), (0.02, -0.01, 0.1), (-0.03, 0.02, -0.2)])
def test_convention_gravity_along_minus_y0(q):
    """Convention of eq. (19): with y0 up, static actuator forces are the slopes of V = sum m g y."""
    from prp3lib.crosschecks import potential_energy
    q = np.asarray(q, float)
    f = inverse_dynamics(ROBOT, PoseTrajectory(q), [0.0]).f10[0]
    # dV/dlam10_i by central differences of the potential energy along J columns
    J = np.linalg.inv(inverse_jacobian(ROBOT, q.reshape(3, 1))[0])
    h = 1e-6
    slopes = []
    for i in range(3):
        dq = h * J[:, i]
        Vp = potential_energy(ROBOT, inverse_kinematics(ROBOT, PoseTrajectory(q + dq), [0.0]))
        Vm = potential_energy(ROBOT, inverse_kinematics(ROBOT, PoseTrajectory(q - dq), [0.0]))
        slopes.append(float((Vp - Vm)[0]) / (2 * h))
    assert np.allclose(f, slopes, rtol=1e-6, atol=1e-6)
    assert np.allclose(f, _static_energy_route(ROBOT, q), rtol=1e-12, atol=1e-12)
    up = potential_energy(ROBOT, inverse_kinematics(ROBOT, PoseTrajectory(q + [0, 0.01, 0]), [0.0]))
    here = potential_energy(ROBOT, inverse_kinematics(ROBOT, PoseTrajectory(q), [0.0]))
    from prp3lib.plotting import robot_points
    rise = (robot_points(ROBOT, q + [0, 0.01, 0])["joints"] - robot_points(ROBOT, q)["joints"])[:, 1]
    lifted = ROBOT.g * (ROBOT.m3 * 0.01 + (ROBOT.m1 + ROBOT.m2) * rise.sum())
    assert float(up[0] - here[0]) == pytest.approx(lifted, rel=1e-9) and lifted > 0


def test_eq20_mass_factor_on_inertia_moment():
    """Eq. (20): m_k multiplies only r~ gamma in M_in; applied to J eps it breaks the power balance.

    The printed eq. (20) is emulated, without a second implementation, by handing
    inverse_dynamics a robot whose inertias are J2 -> m2 J2 and J3 -> m3 J3: the term
    J_k eps_k0 then becomes m_k J_k eps_k0, as printed. The printed gyroscopic term
    m_k omega~ J omega is not emulated, and needs not be: in plane motion omega and
    J omega are both normal to the plane, so it vanishes in both readings.
    """
    traj = CosineTrajectory(phi_amp=0.2)
    t = np.linspace(0.1, 2.9, 15)
    robot = ROBOT.replace(m3=3.0)
    dyn = inverse_dynamics(robot, traj, t)
    kin = dyn.kin
    # power balance with the corrected eq. (20): sum p10 = dE/dt (independent of the virtual-work code)
    vG, aG = kin.qd[:2], kin.qdd[:2]
    w, eps = kin.qd[2], kin.qdd[2]
    dE = (robot.m3 * (vG * aG).sum(0) + robot.J3 * w * eps + 3 * robot.J2 * w * eps
          + (robot.m1 + robot.m2) * (kin.v10 * kin.gamma10).sum(1)
          + robot.g * (robot.m3 * vG[1] + (robot.m1 + robot.m2) * (kin.v10 * E_RAIL[:, 1]).sum(1)))
    assert np.abs(dyn.p10.sum(1) - dE).max() < 1e-9
    # printed: the inertia moments J eps scaled by m_k, i.e. J2 -> m2 J2 and J3 -> m3 J3
    wrong = inverse_dynamics(robot.replace(J2=robot.m2 * robot.J2, J3=robot.m3 * robot.J3), traj, t)
    assert np.abs(wrong.p10.sum(1) - dE).max() > 1e-4


def test_eq24_25_use_their_own_virtual_sets():
    """Eq. (24)-(25): f21y needs the virtual velocities of its own set (y), not set a's as printed."""
    from prp3lib.newton_euler import newton_euler
    traj = MIXED
    dyn = inverse_dynamics(ROBOT, traj, T)
    ne = newton_euler(ROBOT, traj, T)
    assert np.abs(dyn.f21y - ne.f21y).max() < 1e-9 * max(1.0, np.abs(ne.f21y).max())
    printed = _literal_eq24(ROBOT, dyn.kin)
    assert np.abs(printed - ne.f21y).max() > 1e-2


def _literal_eq24(robot, kin):
    """Eq. (24) as transcribed: f21y from the virtual velocities of set a (built here from the wrenches)."""
    w = planar_wrenches(robot, kin)
    vv = virtual_velocities(kin.geom, cof=kin.cof, v32_legs=(0,))
    return w.F2y + vv.omega["a"] * w.M2sum[:, None] + vv.v32["a"][:, :, 0] * w.F3z[:, None]


def test_eq24_literal_reading_ranges_quoted_in_the_errata():
    """The errata's figures: |literal - corrected| is 3.6-4.8 N on the lift, 0-16.9 N on the rotation."""
    from prp3lib.newton_euler import newton_euler
    t = np.linspace(0.0, 3.0, 121)
    ranges = {}
    for name, traj in (("lift", CosineTrajectory(y_amp=0.025)),
                       ("rotation", CosineTrajectory(phi_amp=math.pi / 12))):
        gap = np.abs(_literal_eq24(ROBOT, inverse_kinematics(ROBOT, traj, t))
                     - newton_euler(ROBOT, traj, t).f21y)
        ranges[name] = (round(gap.min(), 1), round(gap.max(), 1))
        if name == "rotation":
            # legs B and C agree at mid-motion; leg A's gap is largest at the end
            assert np.abs(gap[60, 1:]).max() < 1e-9
            assert np.unravel_index(gap.argmax(), gap.shape) == (120, 0)
    assert ranges == {"lift": (3.6, 4.8), "rotation": (0.0, 16.9)}


def test_sect3_actuator_axis_is_u3():
    """Sect. 3: the actuator forces act along z1 = a10^T u3 (the rail); u1 is normal to the plane."""
    for j in range(3):
        assert np.allclose(a10(ROBOT.alpha[j]).T @ u3, [*E_RAIL[j], 0.0])
        assert np.allclose(a10(ROBOT.alpha[j]).T @ u1, [0.0, 0.0, -1.0])


def test_eq4_period():
    """Eq. (4) as transcribed, 1 - cos(pi t / 3), is the law 1 - cos(pi t / dt) with dt = 3 s: rest to rest."""
    traj = CosineTrajectory(y_amp=0.025, duration=3.0)
    q, qd, qdd = traj.evaluate(np.array([0.0, 3.0]))
    assert np.allclose(q[1], [0.0, 0.05]) and np.allclose(qd[1], 0.0, atol=1e-15)
    assert math.isclose(traj.evaluate([1.0])[0][1, 0], 0.025 * (1 - math.cos(math.pi / 3)))


def _perp(v):
    return np.stack([-v[..., 1], v[..., 0]], axis=-1)


@pytest.mark.parametrize("key", ["a", "y", "z"])
def test_eq15_printed_conditions_fail(key):
    """Eq. (15): v32 twice and no fictitious translation of A2 violates the conditions; the corrected form holds."""
    kin = inverse_kinematics(ROBOT, MIXED, T)
    g = kin.geom
    vv = virtual_velocities(g, cof=kin.cof)
    e, y1 = E_RAIL[0], _perp(E_RAIL[0])
    d = np.stack([g.dx[:, 0], g.dy[:, 0]], 1)
    r = np.stack([g.rx[:, 0], g.ry[:, 0]], 1)                     # A1 - G
    vx, vy = vv.vG[key]
    vG = np.stack([vx[:, 0], vy[:, 0]], 1)
    w = vv.omega[key][:, 0]
    v32 = vv.v32[key][:, 0, 0]
    v10 = 1.0 if key == "a" else 0.0
    u = {"a": 0 * e, "y": y1, "z": e}[key]                       # fictitious translation of A2
    rhs = vG + w[:, None] * _perp(r)
    corrected = v10 * e + u + v32[:, None] * d
    assert np.abs(corrected - rhs).max() < 1e-12
    printed = v10 * e + v32[:, None] * (a32().T @ u3)[:2] + v32[:, None] * d
    assert np.abs(printed - rhs).max() > 1e-2


def test_eq16_three_different_sets():
    """Eq. (16): the three sets, all labelled a in print, are different motions (y differs from a)."""
    kin = inverse_kinematics(ROBOT, MIXED, T)
    vv = virtual_velocities(kin.geom, cof=kin.cof)
    assert np.abs(vv.omega["y"] - vv.omega["a"]).max() > 1e-2


def test_eq25_printed_label_gives_the_right_force():
    """Eq. (25) as printed (set a) agrees with Newton-Euler: set z moves the platform as set a does."""
    from prp3lib.newton_euler import newton_euler
    ne = newton_euler(ROBOT, MIXED, T)
    kin = inverse_kinematics(ROBOT, MIXED, T)
    w = planar_wrenches(ROBOT, kin)
    vv = virtual_velocities(kin.geom, cof=kin.cof, v32_legs=(0,))
    printed = w.F2z + vv.omega["a"] * w.M2sum[:, None] + vv.v32["a"][:, :, 0] * w.F3z[:, None]
    assert np.abs(printed - ne.f21z).max() < 1e-9 * max(1.0, np.abs(ne.f21z).max())
    # independently of the library's sets: the platform twist of a unit input along e_j at A2
    # solves K twist = (n_j . e_j) e_j, the same whether the slider moves (a) or the collar leaves it (z)
    g = kin.geom
    d = np.stack([g.dx, g.dy], -1)
    n = _perp(d)
    r = np.stack([g.rx, g.ry], -1)
    K = np.concatenate([n, (r * d).sum(-1)[..., None]], -1)
    rhs = np.zeros((len(T), 3))
    rhs[:, 0] = (n[:, 0] * E_RAIL[0]).sum(-1)
    tw = np.linalg.solve(K, rhs[..., None])[..., 0]
    assert np.allclose(tw[:, 2], vv.omega["a"][:, 0], atol=1e-12)
