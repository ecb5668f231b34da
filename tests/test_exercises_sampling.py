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
