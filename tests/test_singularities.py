"""Singularities and workspace (prp3lib.singularities) against independent computations.

The type II measure as a function of phi against the determinant, the exact
workspace polygon against a grid, the reach against the strokes and the
condition number against numpy's.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from prp3lib import Robot, singularities
from prp3lib.geometry import check_strokes, leg_geometry
from prp3lib.singularities import workspace_map
from prp3lib.velocities import inverse_jacobian, type_ii_measure


S3 = math.sqrt(3.0)


def test_type_ii_measure_phi_matches_the_determinant():
    rng = np.random.default_rng(5)
    q = np.vstack([rng.uniform(-0.05, 0.05, (2, 200)), rng.uniform(-1.0, 0.95, (1, 200))])
    np.testing.assert_allclose(type_ii_measure(Robot(), q), singularities.type_ii_measure_phi(q[2]), atol=1e-11)
    assert abs(singularities.type_ii_measure_phi(math.pi / 3)) < 1e-15
    assert abs(singularities.type_ii_measure_phi(-2 * math.pi / 3 + 1e-6)) > 1e5     # the pole


@pytest.mark.parametrize("deg", [-50, -35, 0, 20, 45, 55, 90, 120, 150])
def test_workspace_polygon_against_the_grid(deg):
    robot = Robot()
    phi = math.radians(deg)
    area = singularities.workspace_area(robot, phi)
    m = workspace_map(robot, phi, n=401)
    h = m.x[0, 1] - m.x[0, 0]
    assert math.isclose(area, m.inside.sum() * h * h, rel_tol=0.03, abs_tol=3 * h * h)
    P = singularities.workspace_polygon(robot, phi)
    # vertices are inside (within rounding) and the centroid strictly inside the strokes
    for p in list(P) + [P.mean(axis=0)]:
        g = leg_geometry(robot, np.array([[p[0]], [p[1]], [phi]]), check=False)
        assert g.lam10.min() >= robot.lam_min - 1e-12 and g.lam10.max() <= robot.lam_max + 1e-12
        assert g.lam32.min() >= robot.lam_min - 1e-12 and g.lam32.max() <= robot.lam_max + 1e-12


def test_workspace_at_phi_zero_is_the_platform_triangle():
    robot = Robot(l0=0.4)
    assert math.isclose(singularities.workspace_area(robot, 0.0), 3 * S3 / 4 * 0.4 ** 2, rel_tol=1e-12)
    # the same triangle on the other side of the singularity, and nothing below -60 degrees
    assert math.isclose(singularities.workspace_area(Robot(), 2 * math.pi / 3),
                        singularities.workspace_area(Robot(), 0.0), rel_tol=1e-12)
    assert len(singularities.workspace_polygon(Robot(), 2 * math.pi / 3)) == 3
    for deg in (-61, -90, -150, -179):
        assert singularities.workspace_area(Robot(), math.radians(deg)) == 0.0
    for deg in (-59.9, 59.9, 60.1, 179.9):            # pinched to (nearly) a point
        assert singularities.workspace_area(Robot(), math.radians(deg)) < 1e-6
    with pytest.raises(ValueError):
        singularities.workspace_polygon(Robot(), math.pi / 3)


@pytest.mark.parametrize("direction", [(0, -1), (0, 1), (1, 0), (-1, 0.3), (0.2, -0.7)])
def test_reach_is_the_first_stroke_end(direction):
    robot = Robot()
    s = singularities.reach(robot, direction, 0.1)
    u = np.asarray(direction, float) / np.linalg.norm(direction)
    inside = leg_geometry(robot, np.array([[0.999 * s * u[0]], [0.999 * s * u[1]], [0.1]]))
    assert inside.lam10.shape == (1, 3)
    from prp3lib import WorkspaceError
    with pytest.raises(WorkspaceError):
        q = np.array([[1.001 * s * u[0]], [1.001 * s * u[1]], [0.1]])
        g = leg_geometry(robot, q, check=False)
        check_strokes(robot, g.lam10, g.lam32)


def test_condition_number():
    robot = Robot()
    q = np.array([[0.03, -0.02, 0.0], [0.01, 0.04, 0.0], [0.2, -0.3, 0.0]])
    J = inverse_jacobian(robot, q).copy()
    J[:, :, 2] /= robot.l0
    np.testing.assert_allclose(singularities.condition_number(robot, q), np.linalg.cond(J))
    assert math.isclose(singularities.condition_number(robot, np.zeros((3, 1)))[0], math.sqrt(6))
    # at fixed phi, kappa depends on |OG| only
    ang = np.linspace(0, 2 * np.pi, 9)
    ring = np.vstack([0.04 * np.cos(ang), 0.04 * np.sin(ang), np.full(9, 0.3)])
    k = singularities.condition_number(robot, ring)
    np.testing.assert_allclose(k, k[0], rtol=1e-10)
