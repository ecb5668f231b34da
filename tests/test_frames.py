"""Rotation matrices of eq. (1)-(3), (5)-(7) (prp3lib.frames).

The expected values are written out here from the paper's definitions
(eq. 2-3, typed in by hand as ``ROT``, ``THETA_1``, ``THETA_2``) or are
properties that hold for any proper rotation (orthonormality, det = +1); none
is produced by the code under test.
"""

import math

import numpy as np
import pytest

from prp3lib import frames
from prp3lib.frames import (a10, a20, a21, a30, a30_central, a32, rot, skew, theta_1, theta_2,
                            theta_alpha, u1, u2, u3, u3_tilde)

S3 = math.sqrt(3.0)
ALPHAS = [math.pi / 3.0, math.pi, -math.pi / 3.0]       # eq. (1), legs A, B, C
RNG = np.random.default_rng(20120903)
ANGLES = RNG.uniform(-2.0 * math.pi, 2.0 * math.pi, size=25)

# eq. (2), typed in from the paper
THETA_1 = np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
THETA_2 = 0.5 * np.array([[1.0, -S3, 0.0], [S3, 1.0, 0.0], [0.0, 0.0, 2.0]])


def ROT(a):
    """eq. (3): the paper's rot(phi), rows (c, s, 0), (-s, c, 0), (0, 0, 1)."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def assert_proper_rotation(m):
    m = np.asarray(m)
    eye = np.broadcast_to(np.eye(3), m.shape)
    np.testing.assert_allclose(m @ np.swapaxes(m, -1, -2), eye, atol=1e-14)
    np.testing.assert_allclose(np.swapaxes(m, -1, -2) @ m, eye, atol=1e-14)
    np.testing.assert_allclose(np.linalg.det(m), 1.0, atol=1e-14)


def test_constant_matrices_are_the_papers():
    np.testing.assert_array_equal(theta_1(), THETA_1)
    np.testing.assert_allclose(theta_2(), THETA_2, atol=1e-16)
    np.testing.assert_array_equal(u3_tilde, [[0, -1, 0], [1, 0, 0], [0, 0, 0]])
    np.testing.assert_array_equal(np.stack([u1, u2, u3]), np.eye(3))


@pytest.mark.parametrize("a", ANGLES[:8])
def test_rot_is_the_papers_matrix(a):
    np.testing.assert_allclose(rot(a), ROT(a), atol=1e-15)
    np.testing.assert_allclose(theta_alpha(a), ROT(a), atol=1e-15)


def test_rot_vectorised_matches_scalar():
    m = rot(ANGLES)
    assert m.shape == (ANGLES.size, 3, 3)
    for k, a in enumerate(ANGLES):
        np.testing.assert_allclose(m[k], ROT(a), atol=1e-15)


@pytest.mark.parametrize("name", ["rot", "theta_alpha", "a10", "a21", "a20_A", "a20_B", "a20_C",
                                  "a30_A", "a30_B", "a30_C", "a30_central"])
def test_orthonormal_det_plus_one(name):
    phis = ANGLES
    alphas = RNG.uniform(-math.pi, math.pi, size=phis.size)
    if name == "rot":
        m = rot(phis)
    elif name == "theta_alpha":
        m = theta_alpha(phis)
    elif name == "a10":
        m = a10(phis)
    elif name == "a21":
        m = a21(phis)
    elif name == "a30_central":
        m = a30_central(alphas)
    else:
        fn, leg = name.split("_")
        al = ALPHAS["ABC".index(leg)]
        m = (a20 if fn == "a20" else a30)(al, phis)
    assert m.shape == (phis.size, 3, 3)
    assert_proper_rotation(m)


def test_constant_rotations_orthonormal():
    for m in (theta_1(), theta_2(), a32()):
        assert_proper_rotation(m)


@pytest.mark.parametrize("j", range(3))
def test_eq5_platform_orientation_is_rot_phi(j):
    """eq. (5): a30_central(alpha)^T a30(alpha, phi) = R = rot(phi), for every leg."""
    al = ALPHAS[j]
    for phi in ANGLES:
        np.testing.assert_allclose(a30_central(al).T @ a30(al, phi), ROT(phi), atol=1e-14)


def test_eq5_fails_for_a_wrong_collar_angle():
    """eq. (7) is needed: with phi21 != phi the product is not rot(phi)."""
    al, phi = ALPHAS[0], 0.3
    wrong = THETA_1 @ THETA_2 @ ROT(phi + 0.1) @ THETA_1.T @ THETA_1 @ ROT(al)
    assert not np.allclose(a30_central(al).T @ wrong, ROT(phi))


@pytest.mark.parametrize("j", range(3))
def test_eq6_composition_from_the_papers_matrices(j):
    """eq. (2), (3), (6): a10 = th1 th_a, a21 = rot(phi) th1^T, a32 = th1 th2, a30 = a32 a21 a10."""
    al = ALPHAS[j]
    A10 = THETA_1 @ ROT(al)
    A32 = THETA_1 @ THETA_2
    np.testing.assert_allclose(a10(al), A10, atol=1e-15)
    np.testing.assert_allclose(a32(), A32, atol=1e-15)
    np.testing.assert_allclose(a30_central(al), THETA_1 @ THETA_2 @ ROT(al), atol=1e-15)
    for phi in ANGLES[:10]:
        A21 = ROT(phi) @ THETA_1.T
        np.testing.assert_allclose(a21(phi), A21, atol=1e-15)
        np.testing.assert_allclose(a20(al, phi), A21 @ A10, atol=1e-15)
        np.testing.assert_allclose(a30(al, phi), A32 @ A21 @ A10, atol=1e-15)
        # eq. (7): the collar frame is the base frame turned by alpha + phi
        np.testing.assert_allclose(a20(al, phi), ROT(al + phi), atol=1e-14)


@pytest.mark.parametrize("j", range(3))
def test_rail_and_edge_directions(j):
    """z1 is the rail e_i; z3 the platform edge at angle alpha + phi - pi/3; x3 the plane normal."""
    al = ALPHAS[j]
    np.testing.assert_allclose(a10(al).T @ u3, [math.cos(al), math.sin(al), 0.0], atol=1e-15)
    for phi in ANGLES[:10]:
        b = al + phi - math.pi / 3.0
        A30 = a30(al, phi)
        np.testing.assert_allclose(A30.T @ u3, [math.cos(b), math.sin(b), 0.0], atol=1e-14)
        # the platform's x3 is -z0 (eq. 2: a30 = th1 th2 rot(alpha + phi))
        np.testing.assert_allclose(A30.T @ u1, [0.0, 0.0, -1.0], atol=1e-14)
        # the collar's z2 is the revolute axis z0
        np.testing.assert_allclose(a20(al, phi).T @ u3, [0.0, 0.0, 1.0], atol=1e-14)


def test_central_rails_are_the_base_edges():
    """At the central configuration z1 runs from A0 towards B0 (leg A), B0 -> C0, C0 -> A0."""
    l0 = 1.0
    V = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    for j in range(3):
        edge = V[(j + 1) % 3] - V[j]
        edge /= np.linalg.norm(edge)
        np.testing.assert_allclose((a10(ALPHAS[j]).T @ u3)[:2], edge, atol=1e-15)


def test_skew_is_the_cross_product():
    a, b = RNG.normal(size=(2, 7, 3))
    np.testing.assert_allclose(np.einsum("nij,nj->ni", skew(a), b), np.cross(a, b), atol=1e-15)
    np.testing.assert_array_equal(skew(u3), u3_tilde)


def test_public_names():
    for name in frames.__all__:
        assert hasattr(frames, name)
