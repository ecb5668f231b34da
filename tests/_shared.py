"""Helpers shared by several test modules (imported as ``from _shared import ...``).

pytest puts this folder on ``sys.path`` (the tests are not a package), so the
test modules import it directly. Nothing here is collected as a test.
"""

import math
import re

import numpy as np

from prp3lib.exercises import check, exercises, reference
from prp3lib.robot import Robot
from prp3lib.kinematics import inverse_kinematics
from prp3lib.trajectory import CosineTrajectory, PoseTrajectory, QuinticTrajectory

# ---------------------------------------------------------------------------
# Hand-written robot data for the Newton-Euler and energy tests
# ---------------------------------------------------------------------------
#: Rail directions alpha_i of legs A, B, C (rad).
ALPHA = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0])
S3 = math.sqrt(3.0)
#: The paper's 3 s on 301 samples.
T = np.linspace(0.0, 3.0, 301)


def random_case(rng):
    """A random robot and a random state (pose, rates, accelerations) at t = 0."""
    robot = Robot(l0=rng.uniform(0.2, 0.5), m1=rng.uniform(0.2, 3), m2=rng.uniform(0.2, 3),
                  m3=rng.uniform(0.5, 10), J2=rng.uniform(0, 0.01), J3=rng.uniform(0.01, 0.5),
                  g=rng.uniform(0, 15))
    q = [*rng.uniform(-0.05, 0.05, 2), rng.uniform(-0.4, 0.4)]
    qd = [*rng.uniform(-0.5, 0.5, 2), rng.uniform(-2, 2)]
    qdd = [*rng.uniform(-5, 5, 2), rng.uniform(-20, 20)]
    return robot, PoseTrajectory(q, qd, qdd)


# ---------------------------------------------------------------------------
# Finite differences of chapters 4-5 (velocities, accelerations, inverse kinematics)
# ---------------------------------------------------------------------------
#: The step of the central differences and the tolerance, of each signal's peak, they are held to:
#: the error of a central difference is O(h^2) ~ 1e-10 of the signal, far below FD_RTOL.
FD_H = 1e-5
FD_RTOL = 1e-7
#: Four motions of chapters 4-5: the paper's two, a mixed cosine and a quintic, with their times.
FD_CASES = {
    "paper_y": (Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0.0, 3.0, 61)),
    "paper_phi": (Robot(), CosineTrajectory(phi_amp=np.pi / 12), np.linspace(0.0, 3.0, 61)),
    "mixed": (Robot(l0=0.4), CosineTrajectory(x_amp=0.015, y_amp=-0.02, phi_amp=0.3, duration=1.3),
              np.linspace(0.0, 1.3, 53)),
    "quintic": (Robot(l0=0.25), QuinticTrajectory(x_amp=-0.02, y_amp=0.015, phi_amp=-0.25, duration=2.0),
                np.linspace(0.05, 1.95, 48)),
}


def fd_close(actual, expected, what):
    """``actual`` equals ``expected`` to FD_RTOL of the peak of ``expected``."""
    scale = max(np.abs(expected).max(), 1e-12)
    np.testing.assert_allclose(actual, expected, rtol=FD_RTOL, atol=FD_RTOL * scale, err_msg=what)


def central_difference(f, t):
    """The central difference of ``f`` at times ``t``, step FD_H."""
    return (f(t + FD_H) - f(t - FD_H)) / (2.0 * FD_H)


def kin_at(robot, traj):
    """``inverse_kinematics`` of ``robot`` on ``traj`` as a function of the times."""
    return lambda t: inverse_kinematics(robot, traj, t)


def assert_rates_are_derivatives(name, pairs):
    """On the motion ``FD_CASES[name]``, each ``(rate, level)`` attribute pair of ``inverse_kinematics``:
    the rate equals the central difference of the level (``fd_close``)."""
    robot, traj, t = FD_CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    K = kin_at(robot, traj)
    for rate, level in pairs:
        fd_close(getattr(kin, rate), central_difference(lambda s: getattr(K(s), level), t), rate)


def rail_base(l0):
    """The base vertices A0 and the rail directions (cos alpha_i, sin alpha_i)."""
    A0 = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    e = np.stack([np.cos(ALPHA), np.sin(ALPHA)], axis=1)
    return A0, e


def point_A1(robot, kin, j):
    """A1 = A0 + (l0/sqrt3 + lam10) e_i, (N, 3) with z = 0."""
    A0, e = rail_base(robot.l0)
    p = A0[j] + (robot.l0 / S3 + kin.lam10[:, j])[:, None] * e[j]
    return np.column_stack([p, np.zeros(len(p))])


def point_A3(robot, traj, t, j):
    """A3 = G + R p_i from the trajectory alone: p_i = A0 + l0/sqrt3 e_i (central configuration)."""
    A0, e = rail_base(robot.l0)
    p = A0[j] + robot.l0 / S3 * e[j]
    q = traj.evaluate(t)[0]
    c, s = np.cos(q[2]), np.sin(q[2])
    return np.column_stack([q[0] + c * p[0] - s * p[1], q[1] + s * p[0] + c * p[1], np.zeros(len(t))])


# ---------------------------------------------------------------------------
# Exercise checkers and the notebooks' worked solutions
# ---------------------------------------------------------------------------
def assert_registered(labels):
    """Every label has a checker."""
    assert set(labels) <= set(exercises())


def assert_reference_is_correct_and_finite(label):
    """The reference is finite and accepted; a wrong value, None and a non-number are refused."""
    ref = reference(label)
    assert np.all(np.isfinite(ref))
    assert check(label, ref).ok
    assert not check(label, ref * 1.1 + 1.0).ok
    assert not check(label, None).ok
    assert "number" in check(label, "abc").message


def run_worked_solutions(cells, filename, skip=lambda cell: False):
    """Run a notebook's code cells in one namespace; return ``{label: feedback}`` of its check cells.

    IPython magics (lines starting with ``%``) are dropped; a cell tagged
    ``check`` is not run but its label is checked against the ``answer`` left
    by the solution before it. Cells for which ``skip(cell)`` is true are not run.
    """
    import matplotlib.pyplot as plt
    ns, results = {}, {}
    for cell in cells:
        if cell.cell_type != "code" or skip(cell):
            continue
        src = "\n".join(line for line in cell.source.splitlines() if not line.lstrip().startswith("%"))
        if "check" in cell.metadata.get("tags", []):
            label = re.search(r'check\("([^"]+)", answer\)', src).group(1)
            results[label] = check(label, ns["answer"])
            continue
        exec(compile(src, filename, "exec"), ns)
        plt.close("all")
    return results


# ---------------------------------------------------------------------------
# The chapters' MyST Markdown sources
# ---------------------------------------------------------------------------
def chapter_sources():
    """The chapter sources ``book/NN-*.md``, sorted."""
    from pathlib import Path
    book = Path(__file__).resolve().parent.parent / "book"
    return sorted(book.glob("[0-9][0-9]-*.md"))


def chapter_cells(name):
    """The cells of chapter ``name`` (``"03-geometry"``), read from its MyST source with jupytext."""
    import jupytext
    path = next(p for p in chapter_sources() if p.stem == name)
    return jupytext.read(path, fmt="md:myst").cells


# ---------------------------------------------------------------------------
# Hand routes of chapters 3-4 (numpy only: nothing from prp3lib.geometry / velocities)
# ---------------------------------------------------------------------------
def hand_base(l0=0.3):
    A0 = np.array([[0.0, -l0], [S3 / 2 * l0, l0 / 2], [-S3 / 2 * l0, l0 / 2]])
    e = np.roll(A0, -1, axis=0) - A0              # rail i: from i0 to the next vertex
    return A0, e / np.linalg.norm(e, axis=1)[:, None]


def hand_eq10(x, y, phi, l0=0.3):
    """Eq. (10) as printed in the paper, each leg's 2x2 system solved with np.linalg.solve."""
    A0, _ = hand_base(l0)
    lam10, lam32 = np.empty(3), np.empty(3)
    for i, a in enumerate(ALPHA):
        M = np.array([[math.cos(a), math.cos(phi - math.pi / 3 + a)],
                      [math.sin(a), math.sin(phi - math.pi / 3 + a)]])
        rhs = np.array([
            x - A0[i, 0] - l0 / (2 * S3) * math.cos(phi + a) + l0 / 2 * math.sin(phi + a),
            y - A0[i, 1] - l0 / (2 * S3) * math.sin(phi + a) - l0 / 2 * math.cos(phi + a)])
        s, lam32[i] = np.linalg.solve(M, rhs)
        lam10[i] = s - l0 / S3
    return lam10, lam32


def hand_velocities_1():
    # finite difference of the own eq. (10) solution along the paper's rotation
    traj = CosineTrajectory(phi_amp=math.pi / 12)
    h = 1e-6
    qp, qm = traj.evaluate([1.5 + h])[0][:, 0], traj.evaluate([1.5 - h])[0][:, 0]
    return (hand_eq10(*qp)[0] - hand_eq10(*qm)[0]) / (2 * h)
