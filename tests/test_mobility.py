"""Mobility from the rank of the constraints, against Grübler's count and against a motion."""

import numpy as np
import pytest

from prp3lib import Robot
from prp3lib.mobility import constraint_jacobian, loop_constraints, mobility_from_rank
from prp3lib.robot import mobility_planar

ROBOT = Robot()


def test_free_robot_agrees_with_grubler():
    assert mobility_from_rank(ROBOT) == (mobility_planar(8, [1] * 9), 9)


def test_welded_robot_translates_although_grubler_says_zero():
    assert mobility_planar(5, [1] * 6) == 0
    assert mobility_from_rank(ROBOT, welded=True) == (2, 7)
    # the null space is a pure translation of the platform (phi stays 0): move it and close the loops
    null = np.linalg.svd(constraint_jacobian(ROBOT, welded=True))[2][-2:]
    assert np.allclose(null[:, 2], 0.0, atol=1e-9)


def test_a_finite_translation_keeps_the_welded_loops_closed():
    """Translate the platform by (2, 1) cm, phi = 0: lam10 and lam32 from the rails close every loop."""
    from prp3lib.geometry import leg_geometry
    q = np.array([[0.02], [0.01], [0.0]])
    g = leg_geometry(ROBOT, q)
    x = np.concatenate([q[:, 0], g.lam10[0], g.lam32[0]])
    assert np.abs(loop_constraints(ROBOT, x, welded=True)).max() < 1e-12


def test_bad_coordinates():
    with pytest.raises(ValueError, match="12 coordinates"):
        loop_constraints(ROBOT, np.zeros(9))
