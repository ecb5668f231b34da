"""The direct-kinematics exercises of chapter 3 (geometry-5, geometry-6): each checker's reference
against a route that does not use prp3lib.direct_kinematics (the closed form found by hand for phi,
and the paper's eq. (10) as printed, solved numerically, for the rest)."""

import math

import numpy as np
from scipy.optimize import fsolve

from prp3lib.exercises import check

from _exercise_checks import assert_contract
from _shared import hand_eq10

S3 = math.sqrt(3.0)
L0 = 0.3
LO = -L0 / S3


def hand_pose(a, b, c):
    """phi from tan((phi - pi/3)/2) = (2 sum - sqrt3 l0)/(3 l0); G from legs A and B of eq. (10)."""
    phi = math.pi / 3 + 2 * math.atan((2 * (a + b + c) - S3 * L0) / (3 * L0))
    # at fixed phi the printed eq. (10) is affine in G: three evaluations give it exactly
    base = hand_eq10(0.0, 0.0, phi)[0][:2]
    cols = [hand_eq10(0.01, 0.0, phi)[0][:2] - base, hand_eq10(0.0, 0.01, phi)[0][:2] - base]
    x, y = 0.01 * np.linalg.solve(np.column_stack(cols), np.array([a, b]) - base)
    assert abs(hand_eq10(x, y, phi)[0][2] - c) < 1e-12       # the third leg closes too
    return [x, y, phi]


def hand_limit(b, c):
    """Pose with sliders B = b, C = c and collar A at its lower stroke end; slider A's value there."""
    def eqs(v):
        lam10, lam32 = hand_eq10(*v)
        return [lam10[1] - b, lam10[2] - c, lam32[0] - LO]
    v = fsolve(eqs, [-0.05, 0.15, 0.3], xtol=1e-12)
    assert np.abs(eqs(v)).max() < 1e-12
    lam10, lam32 = hand_eq10(*v)
    assert (lam32[1:] > LO).all() and (lam32 < 2 * L0 / S3).all()   # the others still inside
    return [lam10[0], v[2]]


def test_geometry_5_contract():
    assert_contract("geometry-5", hand_pose, rtol=1e-9, atol=1e-12)


def test_geometry_6_contract():
    assert_contract("geometry-6", hand_limit, rtol=1e-9, atol=1e-12)


def test_geometry_5_refuses_the_degenerate_root_and_degrees():
    right = np.asarray(hand_pose(0.06, 0.01, -0.005))
    assert check("geometry-5", right).ok
    assert not check("geometry-5", [0.0, 0.0, math.pi / 3]).ok
    assert not check("geometry-5", [right[0], right[1], math.degrees(right[2])]).ok
