r"""Singularities and workspace maps (Sect. 2 of the paper, after eq. 14).

Collecting eq. (14) over the legs gives :math:`J_q\,\dot\lambda_{10} = J_x\,\dot{\vec x}`
with :math:`\dot{\vec x} = (\dot x^G, \dot y^G, \dot\phi)`. For this robot

* :math:`J_q = \sin(\phi - \pi/3)\, I`: it vanishes when every rail is parallel
  to its platform edge. This is the **type I** (serial) singularity: a leg's
  2x2 system of eq. (10) and (14) degenerates, so the joint values and rates
  are no longer determined by the pose (a collar and its slider can move
  together along the common direction while the platform stays still). It
  depends on :math:`\phi` alone.
* :math:`J_x = -K` (up to the same factor), where row *i* of :math:`K` is
  :math:`[n_i^T, (A_1-G)\cdot d_i]`. When :math:`\det K = 0` the lines through
  the collars normal to the platform edges meet in one point; the platform can
  then turn about it with the sliders locked. This is the **type II**
  (parallel) singularity. Here :math:`\det K` is proportional to
  :math:`\sqrt3 l_0/2 - \sum_i \lambda_{32}^i`.

The maps below sample these measures over a grid of platform positions at a
fixed orientation and mark the points that lie inside the strokes.
"""

from __future__ import annotations

import math

import numpy as np

from .geometry import leg_geometry, sin_type_i
from .robot import Robot
from .velocities import type_ii_measure

__all__ = ["type_i_measure", "type_ii_measure", "WorkspaceMap", "workspace_map",
           "type_ii_locus_sum"]


def type_i_measure(phi):
    r"""Type I measure :math:`\sin(\phi - \pi/3)`; zero at :math:`\phi = \pi/3 + k\pi`.

    Examples
    --------
    >>> round(float(type_i_measure(0.0)), 4)
    -0.866
    """
    return sin_type_i(phi)


def type_ii_locus_sum(robot: Robot):
    r"""The value of :math:`\sum_i\lambda_{32}^i` on the type II locus, :math:`\sqrt3\,l_0/2` (m).

    Examples
    --------
    >>> round(type_ii_locus_sum(Robot()), 4)
    0.2598
    """
    return math.sqrt(3.0) * robot.l0 / 2.0


class WorkspaceMap:
    """Samples of a constant-orientation map.

    Attributes
    ----------
    x, y : ndarray (ny, nx)
        Grid of platform centre positions (m).
    phi : float
        Orientation (rad).
    inside : ndarray of bool (ny, nx)
        True where every slider and collar is inside its stroke.
    type_ii : ndarray (ny, nx)
        Normalised type II measure (1 at the central configuration).
    type_i : float
        Type I measure at this orientation.
    margin : ndarray (ny, nx)
        Smallest distance of any joint to a stroke end (m), negative outside.
    """

    __slots__ = ("x", "y", "phi", "inside", "type_ii", "type_i", "margin")


def workspace_map(robot: Robot, phi=0.0, *, half_width=None, n=121):
    r"""Workspace and type II measure over a square grid at a fixed orientation.

    Parameters
    ----------
    robot : Robot
    phi : float
        Platform orientation (rad). At a type I orientation
        (:math:`|\sin(\phi-\pi/3)| < 10^{-3}`) a :class:`~prp3lib.errors.SingularityError`
        is raised, since no point is reachable in a determined way.
    half_width : float, optional
        Half the side of the square (m); default ``l0``.
    n : int
        Samples per side.

    Notes
    -----
    Uses eq. (10) for the joint values and the stroke limits of
    :class:`~prp3lib.robot.Robot`; the measure is that of eq. (14)-(16).

    Examples
    --------
    >>> m = workspace_map(Robot(), 0.0, n=41)
    >>> bool(m.inside[20, 20]), m.inside.shape   # the centre is inside
    (True, (41, 41))
    """
    if not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    phi = float(phi)
    if not math.isfinite(phi):
        raise ValueError(f"phi must be finite, got {phi}")
    hw = robot.l0 if half_width is None else float(half_width)
    if not (hw > 0 and math.isfinite(hw)):
        raise ValueError(f"half_width must be a positive length, got {half_width!r}")
    xs = np.linspace(-hw, hw, n)
    X, Y = np.meshgrid(xs, xs)
    q = np.stack([X.ravel(), Y.ravel(), np.full(X.size, phi)])
    from .geometry import _raise_type_i
    _raise_type_i(None, np.array([sin_type_i(phi)]), 1e-3)
    g = leg_geometry(robot, q, check=False)
    lo, hi = robot.lam_min, robot.lam_max
    margin = np.minimum(np.minimum(g.lam10 - lo, hi - g.lam10),
                        np.minimum(g.lam32 - lo, hi - g.lam32)).min(axis=1)
    m = WorkspaceMap()
    m.x, m.y, m.phi = X, Y, phi
    m.margin = margin.reshape(X.shape)
    m.inside = m.margin >= 0.0
    m.type_ii = type_ii_measure(robot, geom=g).reshape(X.shape)
    m.type_i = float(sin_type_i(phi))
    return m
