"""The tables the chapters print (prp3lib.tables), against numbers obtained another way.

The virtual twists of set A are the columns of the Jacobian, the inverse of
``inverse_jacobian`` (eq. 16: a unit rate of one slider, the others held); at rest the
wrench table shows only the weights, -m g along y0, and the required wrenches that
carry them, the platform's moment about A3 that of its weight at G, l0 / (2 sqrt 3)
from A3 along x0 at the central pose.
"""

import math

import numpy as np
import pytest

from prp3lib import PoseTrajectory, Robot, inverse_kinematics
from prp3lib.tables import virtual_velocity_table, wrench_table
from prp3lib.velocities import inverse_jacobian

ROBOT = Robot()


def test_the_twists_of_set_a_are_the_columns_of_the_jacobian():
    q = (0.01, -0.02, 0.1)
    table = virtual_velocity_table(ROBOT, q, digits=6)
    J = np.linalg.inv(inverse_jacobian(ROBOT, np.reshape(q, (3, 1)))[0])
    rows = [r for r in table.rows if r[0] == "𝒜"]
    assert [r[1] for r in rows] == ["A", "B", "C"]
    for j, row in enumerate(rows):
        np.testing.assert_allclose([float(x) for x in row[2:5]], J[:, j], atol=6e-7)
    assert len(table.header) == len(rows[0]) == 8


@pytest.mark.parametrize("leg", ["A", "B", "C"])
def test_at_rest_the_wrench_table_shows_the_weights_and_what_carries_them(leg):
    kin = inverse_kinematics(ROBOT, PoseTrajectory([0, 0, 0]), [0.0])
    rows = wrench_table(ROBOT, kin, leg, digits=4).rows
    bodies = 3 if leg == "A" else 2                   # the platform is in leg A's tree only
    assert len(rows) == 3 * bodies
    masses = (ROBOT.m1, ROBOT.m2, ROBOT.m3)[:bodies]
    moment = ROBOT.m3 * ROBOT.g * ROBOT.l0 / (2 * math.sqrt(3))
    for k, m in enumerate(masses):
        inertia, weight, required = rows[k], rows[bodies + k], rows[2 * bodies + k]
        assert [float(x) for x in inertia[2:]] == [0.0, 0.0, 0.0]
        expect_m = moment if k == 2 else 0.0
        np.testing.assert_allclose([float(x) for x in weight[2:]], [0.0, -m * ROBOT.g, expect_m], atol=5e-5)
        np.testing.assert_allclose([float(x) for x in required[2:]], [0.0, m * ROBOT.g, -expect_m], atol=5e-5)
