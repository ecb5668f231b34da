"""Exercise control-5 (the largest stable sampling period of a held PD loop): the checker's
reference against the spectral radius of the one-step matrix, written out here by hand and
bisected (no prp3lib.control)."""

import numpy as np

from prp3lib.control import largest_stable_period, sampled_pd_matrix

from _exercise_checks import assert_contract


def radius(kp, kd, T):
    phi = np.array([[1 - kp * T * T / 2, T - kd * T * T / 2], [-kp * T, 1 - kd * T]])
    return np.abs(np.linalg.eigvals(phi)).max()


def hand_t_max(wn, zeta):
    """Bisection of the first period at which the spectral radius reaches 1."""
    kp, kd = wn * wn, 2 * zeta * wn
    lo, hi = 1e-6, 10.0 / wn
    Ts = np.linspace(lo, hi, 4001)
    first = Ts[np.argmax([radius(kp, kd, T) >= 1 for T in Ts])]
    lo, hi = first - (Ts[1] - Ts[0]), first
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if radius(kp, kd, mid) < 1 else (lo, mid)
    return 0.5 * (lo + hi)


def test_control_5_contract():
    assert_contract("control-5", hand_t_max, rtol=1e-7)


def test_the_matrix_and_the_limit_by_hand():
    assert np.allclose(sampled_pd_matrix(400.0, 40.0, 0.01), [[0.98, 0.008], [-4.0, 0.6]])
    assert largest_stable_period(400.0, 40.0) == 0.05                 # 1 / wn at zeta = 1
    assert np.isclose(largest_stable_period(400.0, 8.0), 0.04)        # zeta = 0.2: 2 kd / kp
    assert np.isclose(largest_stable_period(100.0, 20.0, mass=2.0), 0.2)   # 2 m / kd


# ---------------------------------------------------------------------------
# control-6: the largest stable period of the joint PD loop, by an independent route:
# the linearisation by central differences of the forward dynamics and of the PD forces,
# the hold by scipy's matrix exponential, a bisection of the spectral radius
# ---------------------------------------------------------------------------
def pd_limit_by_differences(wn, y):
    from scipy.linalg import expm

    from prp3lib import PoseTrajectory, Robot
    from prp3lib.control import JointPD
    from prp3lib.dynamics import bias_forces, forward_dynamics

    r = Robot()
    m = r.mass / 3
    kp, kd = m * wn * wn, 2 * m * wn
    q0 = np.array([0.0, y, 0.0])
    f0 = bias_forces(r, q0, np.zeros(3))
    pd = JointPD(r, PoseTrajectory(q0), kp, kd)
    x0, h = np.concatenate([q0, np.zeros(3)]), 1e-6
    H, B, F = np.zeros((6, 6)), np.zeros((6, 3)), np.zeros((3, 6))
    H[:3, 3:] = np.eye(3)
    for k in range(6):
        up, dn = x0.copy(), x0.copy()
        up[k] += h
        dn[k] -= h
        H[3:, k] = (forward_dynamics(r, up[:3], up[3:], f0)
                    - forward_dynamics(r, dn[:3], dn[3:], f0)) / (2 * h)
        F[:, k] = (pd.pd_forces(0.0, up[:3], up[3:]) - pd.pd_forces(0.0, dn[:3], dn[3:])) / (2 * h)
    for j in range(3):
        df = np.zeros(3)
        df[j] = h
        B[3:, j] = (forward_dynamics(r, q0, np.zeros(3), f0 + df)
                    - forward_dynamics(r, q0, np.zeros(3), f0 - df)) / (2 * h)

    def rho(T):
        big = np.zeros((9, 9))
        big[:6, :6], big[:6, 6:] = H * T, B * T
        E = expm(big)
        return np.abs(np.linalg.eigvals(E[:6, :6] + E[:6, 6:] @ F)).max()

    Ts = np.linspace(0.1 / wn, 3.0 / wn, 600)
    first = int(np.argmax([rho(T) >= 1 for T in Ts]))
    lo, hi = Ts[first - 1], Ts[first]
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if rho(mid) < 1 else (lo, mid)
    return 0.5 * (lo + hi)


def test_control_6_contract():
    assert_contract("control-6", pd_limit_by_differences, rtol=1e-6)
