"""The incline example of chapter 6: Newton and virtual work agree with the hand formulas."""

import math

import pytest

from prp3lib.incline import incline_newton, incline_virtual_work


@pytest.mark.parametrize("beta,s_ddot", [(0.0, 0.0), (math.radians(30), 1.0), (-0.4, -2.5), (1.2, 0.3)])
def test_both_routes_give_the_hand_formulas(beta, s_ddot):
    m, g = 2.5, 9.81
    hand = (m * (g * math.sin(beta) + s_ddot), m * g * math.cos(beta))
    assert incline_newton(m, beta, s_ddot, g) == pytest.approx(hand, rel=1e-12, abs=1e-12)
    assert incline_virtual_work(m, beta, s_ddot, g) == pytest.approx(hand, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("kw,word", [(dict(m=0.0, beta=0.1), "mass"), (dict(m=1.0, beta=2.0), "beta"),
                                     (dict(m=1.0, beta=0.1, g=math.nan), "g")])
def test_bad_input(kw, word):
    for f in (incline_newton, incline_virtual_work):
        with pytest.raises(ValueError, match=word):
            f(**kw)
