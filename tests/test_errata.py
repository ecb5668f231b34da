"""One test per erratum of book/errata.md.

Each test evaluates the equation as printed (in the transcription) and as
corrected, and checks the corrected form against an independent quantity
(a finite difference, an energy balance, a statics solution) while the printed
form fails the same check.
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
    assert np.abs(kin.qd[2] - fd).max() > 1e-2          # phi-dot is not the angular acceleration


def _static_energy_route(robot, q):
    """Actuator forces at rest from the potential energy through the Jacobian."""
    J = np.linalg.inv(inverse_jacobian(robot, np.asarray(q, float).reshape(3, 1))[0])
    return robot.m3 * robot.g * J[1, :] + (robot.m1 + robot.m2) * robot.g * E_RAIL[:, 1]


@pytest.mark.parametrize("q", [(0.0, 0.0, 0.0), (0.02, -0.01, 0.1), (-0.03, 0.02, -0.2)])
def test_eq19_weight_sign(q):
    """Eq. (19): with y0 up the weight is -m g a_k0 u2; the printed +9.81 m a_k0 u2 with eq. (22) flips gravity."""
    expected = _static_energy_route(ROBOT, q)
    f = inverse_dynamics(ROBOT, PoseTrajectory(q), [0.0]).f10[0]
    assert np.allclose(f, expected, rtol=1e-12, atol=1e-12)
    # as printed, F* = +m g a_k0 u2 enters eq. (22) with a minus sign: at rest
    # (no inertia) every required wrench, and so every force, changes sign
    printed = -f
    assert np.abs(printed - expected).min() > 1.0


def test_eq20_mass_factor_on_inertia_moment():
    """Eq. (20): m_k multiplies only r~ gamma in M_in; applied to J eps it breaks the power balance."""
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
    kin = dyn.kin
    w = planar_wrenches(ROBOT, kin)
    vv = virtual_velocities(kin.geom, cof=kin.cof, v32_legs=(0,))
    printed = w.F2y + vv.omega["a"] * w.M2sum[:, None] + vv.v32["a"][:, :, 0] * w.F3z[:, None]
    assert np.abs(printed - ne.f21y).max() > 1e-2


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
