"""Robots and motions beyond float64: a clear ValueError, never an inf, a NaN or an OverflowError."""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, Robot, inverse_dynamics, inverse_kinematics
from prp3lib.newton_euler import newton_euler
from prp3lib.singularities import workspace_map
from prp3lib.trajectory import as_time

T = np.linspace(0.0, 3.0, 31)


@pytest.mark.parametrize("kw, what", [
    (dict(l0=1e154), "J3 (about G) is not finite"),
    (dict(m3=1e200, g=1e200), "weight"),
    (dict(l0=1e-310), "l0**2 underflows"),
    (dict(m1=1e308, m2=1e308), "moving mass"),
    (dict(m3=1e300, l0=1e5), "J3 (about G) is not finite"),
])
def test_robot_beyond_float64(kw, what):
    with pytest.raises(ValueError, match=re_escape(what)):
        Robot(**kw)


def re_escape(s):
    import re
    return re.escape(s)


def test_robot_at_large_but_representable_values_gives_finite_forces():
    # every derived constant is finite: the forces are finite and scale with the masses
    big = Robot(m1=1e100, m2=0.75e100, m3=3e100, J2=6.25e96)
    ref = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), T)
    dyn = inverse_dynamics(big, CosineTrajectory(y_amp=0.025), T)
    np.testing.assert_allclose(dyn.f10, 1e100 * ref.f10, rtol=1e-12)


@pytest.mark.parametrize("make", [lambda: Robot(l0=10 ** 400), lambda: Robot(m3=-(10 ** 400)),
                                  lambda: CosineTrajectory(x_amp=10 ** 400),
                                  lambda: as_time([0.0, 10 ** 400])])
def test_huge_integers_are_a_value_error(make):
    with pytest.raises(ValueError, match="too large for a float"):
        make()


class _Rates:
    """A user motion at rest at the centre with a given constant velocity."""

    def __init__(self, qd):
        self.qd = np.asarray(qd, float).reshape(3, 1)

    def evaluate(self, t):
        n = len(t)
        return np.zeros((3, n)), np.repeat(self.qd, n, axis=1), np.zeros((3, n))


@pytest.mark.parametrize("call", [inverse_kinematics, inverse_dynamics, newton_euler])
def test_rates_beyond_float64(call):
    with pytest.raises(ValueError, match="not finite at t = 0 s"):
        call(Robot(), _Rates([0.0, 0.0, 1e200]), T)     # phi'^2 overflows


def test_huge_but_finite_rates_give_the_right_answer():
    traj = _Rates([1e200, 0.0, 0.0])      # no rotation: every product stays finite
    dyn = inverse_dynamics(Robot(), traj, T)
    ne = newton_euler(Robot(), traj, T)
    assert np.isfinite(dyn.p10).all()
    np.testing.assert_allclose(dyn.p10, ne.p10, rtol=1e-9)
    # eq. (14) at phi = 0, by hand: v10_i = d_iy x' / sin(phi - pi/3), d_i at angle alpha_i - pi/3
    D = math.sin(-math.pi / 3)
    dy = np.sin(np.array([math.pi / 3, math.pi, -math.pi / 3]) - math.pi / 3)
    np.testing.assert_allclose(dyn.kin.v10[0], 1e200 * dy / D, rtol=1e-12)


def test_workspace_map_beyond_float64():
    with pytest.raises(ValueError, match="half_width = 1e\\+308 m"):
        workspace_map(Robot(), half_width=1e308)
    m = workspace_map(Robot(), half_width=1e100, n=5)    # all but the centre far outside
    assert m.inside.sum() == 1 and m.inside[2, 2] and np.isfinite(m.margin).all()
