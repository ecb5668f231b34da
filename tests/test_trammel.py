"""The two-block example of chapter 8: virtual work against Newton's law, the hand formulas and energy."""

import math

import numpy as np
import pytest

from prp3lib.trammel import (trammel_newton, trammel_positions, trammel_virtual_displacements,
                             trammel_virtual_work)

G = 9.81


@pytest.mark.parametrize("m_v,psi_deg", [(2.0, 60.0), (0.5, 20.0), (5.0, 75.0)])
def test_at_rest_the_hand_formulas(m_v, psi_deg):
    psi = math.radians(psi_deg)
    hand = (m_v * G / math.tan(psi), m_v * G / math.sin(psi))
    assert trammel_virtual_work(1.3, m_v, 0.4, psi) == pytest.approx(hand, rel=1e-12)
    Q, f_r, N_H, N_V = trammel_newton(1.3, m_v, 0.4, psi)
    assert (Q, f_r) == pytest.approx(hand, rel=1e-12)
    assert N_H == pytest.approx(1.3 * G + m_v * G, rel=1e-12)   # the floor carries both weights
    assert N_V == pytest.approx(hand[0], rel=1e-12)             # the wall pushes back as Q does


def test_virtual_work_equals_newton_in_motion():
    rng = np.random.default_rng(7)
    for _ in range(50):
        m_h, m_v, L = rng.uniform(0.1, 5.0, 3)
        psi, psi_d, psi_dd = rng.uniform(0.05, 1.5), rng.uniform(-3, 3), rng.uniform(-20, 20)
        vw = trammel_virtual_work(m_h, m_v, L, psi, psi_d, psi_dd)
        ne = trammel_newton(m_h, m_v, L, psi, psi_d, psi_dd)[:2]
        assert vw == pytest.approx(ne, rel=1e-10, abs=1e-10)


def test_the_power_of_the_push_is_the_rate_of_the_energy():
    """Along psi(t) = 0.3 + 0.8 t^2: Q (-x_dot) = dE/dt, E by a finite difference of the positions."""
    m_h, m_v, L, h = 1.2, 2.5, 0.6, 1e-5

    def psi(t):
        return 0.3 + 0.8 * t ** 2, 1.6 * t, 1.6

    def energy(t):
        p, pd, _ = psi(t)
        y = L * math.sin(p)
        xd, yd = -L * math.sin(p) * pd, L * math.cos(p) * pd
        return 0.5 * m_h * xd ** 2 + 0.5 * m_v * yd ** 2 + m_v * G * y

    for t in (0.1, 0.4, 0.7):
        Q, _ = trammel_virtual_work(m_h, m_v, L, *psi(t))
        (_, x_d, _), _ = trammel_positions(L, *psi(t))
        dE = (energy(t + h) - energy(t - h)) / (2 * h)
        assert -Q * x_d == pytest.approx(dE, rel=1e-7)


def test_the_virtual_displacements_are_the_differentials():
    L, psi, h = 0.5, 0.7, 1e-6
    dx, dy = trammel_virtual_displacements(L, psi)
    assert dx == pytest.approx((L * math.cos(psi + h) - L * math.cos(psi - h)) / (2 * h), rel=1e-8)
    assert dy == pytest.approx((L * math.sin(psi + h) - L * math.sin(psi - h)) / (2 * h), rel=1e-8)


@pytest.mark.parametrize("kw,word", [(dict(m_h=0.0), "m_h"), (dict(m_v=-1.0), "m_v"), (dict(L=0.0), "L"),
                                     (dict(psi=0.0), "psi"), (dict(psi=math.pi / 2), "psi"),
                                     (dict(psi_dd=math.nan), "psi_dd"), (dict(g=math.inf), "g")])
def test_bad_input_names_the_argument(kw, word):
    args = dict(m_h=1.0, m_v=2.0, L=0.5, psi=0.8, psi_d=0.0, psi_dd=0.0, g=G) | kw
    for f in (trammel_virtual_work, trammel_newton):
        with pytest.raises(ValueError, match=word):
            f(**args)
