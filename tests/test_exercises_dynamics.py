"""Checkers of the exercises of chapters 5-8 (accelerations, virtual velocities, wrenches, virtual work).

For every exercise a right answer is derived here *without* the code that
the checker uses as reference: by hand (central configuration, closed forms),
from a loop closure solved here with numpy and differentiated by finite
differences, or by the independent Newton-Euler solver. Wrong answers (each
registered mistake and an arbitrary wrong value) must be refused, with the
targeted hint for the registered mistakes.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from prp3lib.exercises import check, exercises, reference
from prp3lib.robot import Robot

S3 = math.sqrt(3.0)
R = Robot()
ALPHA = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0])
LABELS = (
    [f"accelerations-{k}" for k in (1, 2, 3)]
    + [f"virtual-velocities-{k}" for k in (1, 2, 3)]
    + [f"wrenches-{k}" for k in (1, 2, 3)]
    + [f"virtual-work-{k}" for k in (1, 2, 3)]
)


# ---------------------------------------------------------------------------
# A hand-written loop closure (no prp3lib), used for finite differences
# ---------------------------------------------------------------------------
def _legs(q):
    """lam10, lam32 (3,), e (3,2), d (3,2), r = A1 - G (3,2) at the pose q, solved here."""
    x, y, phi = q
    l0 = R.l0
    A0 = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    e = np.stack([np.cos(ALPHA), np.sin(ALPHA)], axis=1)
    d = np.stack([np.cos(ALPHA + phi - math.pi / 3), np.sin(ALPHA + phi - math.pi / 3)], axis=1)
    ang = ALPHA - 2 * math.pi / 3 + phi                       # G -> A3, turned with the platform
    A3 = np.array([x, y]) + (l0 / S3) * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    lam10, lam32, r = np.empty(3), np.empty(3), np.empty((3, 2))
    for i in range(3):
        s, lam32[i] = np.linalg.solve(np.column_stack([e[i], d[i]]), A3[i] - A0[i])
        lam10[i] = s - l0 / S3
        r[i] = A0[i] + s * e[i] - np.array([x, y])
    return lam10, lam32, e, d, r


def _cosine(amp, t, T=3.0):
    return np.asarray(amp, float) * (1.0 - math.cos(math.pi * t / T))


def _gamma10_fd(amp, t, h=1e-3):
    """Second central difference of the hand-solved lam10 along the cosine law."""
    lam = [_legs(_cosine(amp, t + k * h))[0] for k in (-1, 0, 1)]
    return (lam[0] - 2 * lam[1] + lam[2]) / (h * h)


# ---------------------------------------------------------------------------
# Right answers, derived independently
# ---------------------------------------------------------------------------
def _right(label):
    m1, m2, m3, g, l0 = R.m1, R.m2, R.m3, R.g, R.l0
    if label == "accelerations-1":
        return 2.0 / S3 * 0.025 * (math.pi / 3) ** 2           # solve the y row: gamma10 sin60 = a_y
    if label == "accelerations-2":
        return _gamma10_fd((0.0, 0.0, math.pi / 12), 1.5)[0]
    if label == "accelerations-3":
        return l0 / 3.0 * (math.pi / 12) * (math.pi / 3) ** 2  # tangential term only
    if label == "virtual-velocities-1":
        return 1.0 / l0
    if label == "virtual-velocities-2":
        # K [vG; w] = (n_j . y1_j) e_j with K built here, leg B (j = 1)
        _, _, e, d, r = _legs((0.01, 0.02, 0.1))
        n = np.stack([-d[:, 1], d[:, 0]], axis=1)
        K = np.column_stack([n, np.einsum("ij,ij->i", r, d)])
        y1 = np.array([-e[1, 1], e[1, 0]])
        rhs = np.zeros(3)
        rhs[1] = n[1] @ y1
        return np.linalg.solve(K, rhs)[:2]
    if label == "virtual-velocities-3":
        phi = 0.1
        return math.cos(phi - math.pi / 3) / (-math.sin(phi - math.pi / 3))
    if label == "wrenches-1":
        return (m1 + m2 + m3) * g * math.sin(math.pi / 3)
    if label == "wrenches-2":
        return -R.J3 * (math.pi / 12) * (math.pi / 3) ** 2     # G fixed: moment about G
    if label == "wrenches-3":
        return -m3 * g * l0 / (2 * S3)                         # (G - A2^A)_x = -l0 / (2 sqrt3)
    if label == "virtual-work-1":
        return np.array([S3 / 2 * g * (m1 + m2 + 2 * m3 / 3), -S3 / 6 * m3 * g,
                         -S3 / 2 * g * (m1 + m2 + m3 / 3)])
    if label == "virtual-work-2":
        from prp3lib.newton_euler import newton_euler
        from prp3lib.trajectory import CosineTrajectory
        return newton_euler(R, CosineTrajectory(y_amp=0.025), [0.5]).f21y[0, 1]
    if label == "virtual-work-3":
        # f . dlam = dV with V(q) = m3 g yG + (m1 + m2) g sum_i y_A1,i; dlam = Jinv dq by
        # finite differences of the hand loop closure: f = Jinv^-T grad_q V
        q0 = np.array([0.01, 0.02, math.radians(6.0)])
        h = 1e-6

        def V(q):
            _, _, _, _, r = _legs(q)
            return m3 * g * q[1] + (m1 + m2) * g * np.sum(r[:, 1] + q[1])

        Jinv = np.empty((3, 3))
        gradV = np.empty(3)
        for k in range(3):
            dq = np.zeros(3)
            dq[k] = h
            Jinv[:, k] = (_legs(q0 + dq)[0] - _legs(q0 - dq)[0]) / (2 * h)
            gradV[k] = (V(q0 + dq) - V(q0 - dq)) / (2 * h)
        return np.linalg.solve(Jinv.T, gradV)
    raise KeyError(label)


def test_all_labels_registered():
    known = set(exercises())
    assert set(LABELS) <= known


@pytest.mark.parametrize("label", LABELS)
def test_reference_matches_independent_value(label):
    np.testing.assert_allclose(reference(label), _right(label), rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("label", LABELS)
def test_right_answer_accepted(label):
    fb = check(label, _right(label))
    assert fb.ok, fb.message
    assert "Correct" in repr(fb)


@pytest.mark.parametrize("label", LABELS)
def test_wrong_answer_refused(label):
    wrong = np.asarray(_right(label), float) * 1.37 + 0.11
    fb = check(label, wrong)
    assert not fb.ok
    assert fb.message


@pytest.mark.parametrize("label", LABELS)
def test_registered_mistakes_get_their_hint(label):
    from prp3lib.exercises import _REGISTRY
    ex = _REGISTRY[label]
    assert ex.mistakes, f"{label}: no known mistake registered"
    assert ex.unit is not None and ex.hint
    for wrong, why in ex.mistakes:
        value = np.asarray(wrong(), float)
        assert not np.allclose(value, reference(label), rtol=ex.rtol, atol=0.0), why
        fb = check(label, value)
        assert not fb.ok
        assert fb.message == why


def test_none_and_malformed_answers():
    assert not check("accelerations-1", None).ok
    assert not check("accelerations-1", ...).ok
    assert "shape" in check("virtual-work-1", [1.0, 2.0]).message
    assert not check("wrenches-1", "forty").ok


def test_sign_and_degree_slips_are_named():
    # the generic checks of prp3lib.exercises.check
    ref = _right("accelerations-2")
    assert "sign" in check("accelerations-2", -ref).message.lower()
    ref3 = _right("accelerations-3")
    assert "radians" in check("accelerations-3", ref3 * 180 / math.pi).message


def test_printed_eq24_mistake_is_far_from_right_answer():
    """The erratum of eq. (24) matters: at t = 0.5 s it changes f21y of leg B by more than 1 N."""
    from prp3lib.exercises import _REGISTRY
    printed = _REGISTRY["virtual-work-2"].mistakes[0][0]()
    assert abs(printed - _right("virtual-work-2")) > 1.0
