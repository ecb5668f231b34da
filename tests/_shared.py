"""Helpers shared by several test modules (imported as ``from _shared import ...``).

pytest puts this folder on ``sys.path`` (the tests are not a package), so the
test modules import it directly. Nothing here is collected as a test.
"""

import math
import re

import numpy as np

from prp3lib.exercises import check, exercises, reference
from prp3lib.robot import Robot
from prp3lib.trajectory import CosineTrajectory, PoseTrajectory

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
