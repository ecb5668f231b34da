"""The robot's parameters (prp3lib.robot): every bad one refused with a message naming it,
and Grübler's count of mobility_planar."""

import math
import re

import pytest

from prp3lib.robot import Robot, mobility_planar


@pytest.mark.parametrize("name", ["l0", "m1", "m2", "m3"])
@pytest.mark.parametrize("value", [0.0, -1.0, -1e-300])
def test_non_positive_length_or_mass(name, value):
    with pytest.raises(ValueError, match=re.escape(f"Robot: {name} must be > 0, got {value}")):
        Robot(**{name: value})


@pytest.mark.parametrize("name", ["J2", "J3", "g"])
def test_negative_inertia_or_gravity(name):
    with pytest.raises(ValueError, match=re.escape(f"Robot: {name} must be >= 0, got -0.5")):
        Robot(**{name: -0.5})
    Robot(**{name: 0.0})          # zero is allowed


@pytest.mark.parametrize("name", ["l0", "m1", "m2", "m3", "J2", "J3", "g"])
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_parameter(name, value):
    with pytest.raises(ValueError, match=re.escape(f"Robot: {name} must be finite, got {value}")):
        Robot(**{name: value})


@pytest.mark.parametrize("name", ["l0", "m1", "m2", "m3", "J2", "J3", "g"])
@pytest.mark.parametrize("value", [True, "1.0", None, [1.0]])
def test_non_real_parameter(name, value):
    if name == "J3" and value is None:           # None means the uniform plate: m3 l**2 / 12, side l = sqrt(3) l0
        assert Robot(J3=None).J3 == pytest.approx(3.0 * (math.sqrt(3.0) * 0.3) ** 2 / 12.0, rel=1e-12)
        return
    kind = type(value).__name__
    with pytest.raises(TypeError, match=re.escape(f"Robot: {name} must be a real number, got {kind}")):
        Robot(**{name: value})


def test_robot_positional_arguments():
    with pytest.raises(TypeError, match="positional"):
        Robot(0.3)


def test_robot_replace_checks_too():
    with pytest.raises(ValueError, match=re.escape("Robot: l0 must be > 0, got -0.3")):
        Robot().replace(l0=-0.3)


def test_mobility_planar():
    assert mobility_planar(8, [1] * 9) == 3
    assert mobility_planar(4, [1] * 4) == 1          # four-bar
    assert mobility_planar(5, [1] * 6) == 0          # 3-PRP with welded revolutes
    with pytest.raises(ValueError):
        mobility_planar(3, [3])
