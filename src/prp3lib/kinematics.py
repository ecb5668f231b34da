r"""Inverse kinematics along a motion: positions, velocities and accelerations of every joint.

:func:`inverse_kinematics` chains eq. (7)-(10), (14) and (17) for all legs and
time samples at once. The result keeps the intermediate geometry so that
:func:`prp3lib.virtual_work.inverse_dynamics` can reuse it instead of solving
the kinematics again.
"""

from __future__ import annotations

import math

import numpy as np

from . import engine
from .checks import (flag, PHI_TYPE_I, finite_array, first_failure, first_mismatch, geometry_errors, non_finite_error,
                     robot_arg, sorted_times, step_bounds, type_ii_errors)
from .checks import checked as _checked
from .engine.block import det_scale
from .geometry import new_geometry
from .robot import Robot
from .trajectory import CosineTrajectory, PoseTrajectory, QuinticTrajectory, as_time, evaluate_motion
from .velocities import cofactors

__all__ = ["Kinematics", "inverse_kinematics", "check_motion", "motion_error", "check_reused",
           "REFINE", "motion_rows", "from_engine", "check_finite"]

#: Extra samples per step of a user trajectory (one without ``phi_bounds``), at which
#: the orientation is looked at for a passage through a singular one (see
#: :func:`inverse_kinematics`).
REFINE = 16

#: Steps of a user trajectory refined per call of its ``evaluate`` (bounded memory).
_REFINE_BLOCK = 4096


class Kinematics:
    r"""Joint positions, velocities and accelerations along a motion.

    Every joint array has shape ``(len(t), 3)``, columns legs A, B, C.

    Attributes
    ----------
    t : ndarray (N,)
    q, qd, qdd : ndarray (3, N)
        Platform pose (xG, yG, phi), its velocity and acceleration.
    lam10, phi21, lam32 : ndarray (N, 3)
        Joint positions (m, rad, m), eq. (7)-(10).
    v10, omega21, v32 : ndarray (N, 3)
        Relative velocities (m/s, rad/s, m/s), eq. (12)-(14).
    gamma10, eps21, gamma32 : ndarray (N, 3)
        Relative accelerations (m/s^2, rad/s^2, m/s^2), eq. (17)-(18).
    type_ii : ndarray (N,)
        Normalised type II measure (1 at the central configuration).
    geom : LegGeometry
        Edge directions and lever arms, reused by the dynamics.

    Notes
    -----
    The (N, 3) arrays are transposed views of leg-major (3, N) buffers (a
    leg's column is contiguous); ``phi21``, ``omega21`` and ``eps21`` are
    read-only broadcasts of one (N,) row. Every array is read-only and owned
    by the result (``t`` and the pose rows are copies of what was given), so
    that :func:`prp3lib.virtual_work.inverse_dynamics` can trust a reused
    result: it compares ``t``, ``q``, ``qd``, ``qdd`` with its own inputs.
    ``checked`` is False for a result of ``check=False``.
    """

    __slots__ = ("robot", "t", "q", "qd", "qdd", "lam10", "phi21", "lam32", "v10", "omega21",
                 "v32", "gamma10", "eps21", "gamma32", "geom", "_cof", "type_ii", "checked")

    @property
    def cof(self):
        """Cofactor columns (cx, cy, cm) of the type II matrix K, (N, 3) each, and det K, (N,).

        Computed from :attr:`geom` on first use and kept.
        """
        cof = getattr(self, "_cof", None)
        if cof is None:
            cof = self._cof = cofactors(self.geom)
        return cof

    @cof.setter
    def cof(self, value):
        self._cof = value

    def __repr__(self):
        return f"Kinematics(N={self.t.shape[0]}, legs=A,B,C)"


def inverse_kinematics(robot: Robot, traj, t, *, check=True) -> Kinematics:
    r"""Solve the inverse kinematics of the 3-PRP robot along a platform motion.

    Parameters
    ----------
    robot : Robot
    traj : trajectory
        Any object following the protocol of :mod:`prp3lib.trajectory`.
    t : array_like, 1-D
        Times (s), finite and non-decreasing (ValueError otherwise).
    check : bool
        Raise :class:`~prp3lib.errors.SingularityError` near type I or type II
        singularities or where the motion passes one between two samples, and
        :class:`~prp3lib.errors.WorkspaceError` outside the strokes (default);
        the error is that of the earliest sample at which any check fails
        (:func:`check_motion`). ``False`` skips the checks, for maps that
        probe them.

    Raises
    ------
    SingularityError, WorkspaceError
        See ``check``.
    ValueError
        For a pose, time or result that is not finite (a robot or a motion
        beyond the range of float64), naming the quantity, leg and time.
    TypeError
        For a robot that is not a :class:`~prp3lib.robot.Robot` or a
        trajectory that does not follow the protocol.

    Returns
    -------
    Kinematics

    Notes
    -----
    Eq. (7)-(10) for positions, (14) for velocities, (17) for accelerations.

    What the crossing test guarantees: the type I orientations are
    :math:`\phi = \pi/3 + k\pi`, and for this robot :math:`\det K` depends on
    :math:`\phi` alone and vanishes only at :math:`\phi = \pi/3 + 2k\pi` (a
    type I orientation too), so a passage through either singularity between
    two samples is a passage of :math:`\phi` through a type I orientation. For
    a trajectory with a ``phi_bounds`` method (the laws of
    :mod:`prp3lib.trajectory`) every such passage is found, however many
    there are within one step. For another trajectory a passage is found if
    the orientation of the two samples lie on its two sides (any odd or even
    number of passages that changes which two type I orientations enclose
    :math:`\phi`), or if one of :data:`REFINE` extra samples of the step
    (evaluated for every step, as the samples' rates say nothing certain
    about the orientation between them) lies past it: a passage out and
    back, a double crossing, is found when an extra sample falls beyond the
    singular orientation. One that goes out and back between two extra
    samples is not seen: sample such a motion more finely, or give the
    trajectory a ``phi_bounds`` method.

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [0.0, 1.5, 3.0])
    >>> kin.lam10[:, 0].round(5).tolist()
    [0.0, 0.02887, 0.05774]
    """
    check = flag(check, "check", "inverse_kinematics")
    robot_arg(robot)
    t, q, qd, qdd = motion_rows(traj, t)
    buf, _, total = engine.solve(robot, q, qd, qdd, False)       # q checked finite
    return from_engine(robot, traj, t, q, qd, qdd, buf, total, check)


def motion_rows(traj, t):
    """The motion's times and (3, N) rows, checked (:func:`~prp3lib.trajectory.evaluate_motion`) and owned.

    The caller's own time array is copied, and the rows of a trajectory of
    the user's (which may keep the arrays it returns).
    """
    t_in = t
    # the checks report the earliest failing sample and look between neighbours: times
    # must run forward (refused otherwise, before the motion is evaluated)
    t = sorted_times(t, "inverse_kinematics")
    t, q, qd, qdd = evaluate_motion(traj, t)
    if t is t_in:                    # the caller's own array: keep a copy
        t = t.copy()
    if type(traj) not in _FRESH:     # a trajectory of the user's may return arrays it keeps
        q, qd, qdd = (np.array(v) for v in (q, qd, qdd))
    return t, q, qd, qdd


def from_engine(robot, traj, t, q, qd, qdd, buf, total, check, forces=None):
    """The :class:`Kinematics` of a motion from the buffer of :func:`prp3lib.engine.block.solve`.

    Checks the motion (``check``: :func:`check_motion`) and the finiteness of
    the engine's outputs (``total`` finite, or :func:`check_finite` names the
    first output that is not; ``forces``, the engine's forces buffer, is
    named too). The arrays are made read-only.
    """
    n = q.shape[1]
    c, s, D, det = buf[:4]
    g = new_geometry(c, s, D, list(buf[4:22].reshape(6, 3, n)))
    v10_, v32_, g10_, g32_ = buf[22:34].reshape(4, 3, n)
    mu = np.divide(det, det_scale(robot), out=det)
    kin = Kinematics()
    kin.robot, kin.t, kin.q, kin.qd, kin.qdd, kin.geom, kin._cof, kin.type_ii = \
        robot, t, q, qd, qdd, g, None, mu
    kin.lam10, kin.lam32, kin.phi21 = g.lam10, g.lam32, engine.equal_columns(q[2])
    kin.v10, kin.v32, kin.omega21 = v10_.T, v32_.T, engine.equal_columns(qd[2])
    kin.gamma10, kin.gamma32, kin.eps21 = g10_.T, g32_.T, engine.equal_columns(qdd[2])
    kin.checked = False
    if check:
        check_motion(kin, traj)
    if not math.isfinite(total):     # the engine's sum of every output: one look when all is well
        check_finite(kin, [("kinematics", buf)] if forces is None else
                     [("kinematics", buf), ("forces", forces)])
    for v in (buf, t, q, qd, qdd, kin.type_ii, kin.lam10, kin.lam32, kin.v10, kin.v32,
              kin.gamma10, kin.gamma32, g.c, g.s, g.D, g.dx, g.dy, g.rx, g.ry):
        v.setflags(write=False)        # (a view keeps its own flag: each is set)
    return kin


#: The library's laws: each call of their ``evaluate`` returns new arrays.
_FRESH = (CosineTrajectory, QuinticTrajectory, PoseTrajectory)


@_checked
def check_motion(kin, traj=None):
    """Raise the error of the earliest sample at which any check of a kinematics fails.

    The checks, at each sample: type I (``|sin(phi - pi/3)| <`` ``prp3lib.checks.TOL_TYPE_I``),
    type II (``|type_ii| <`` ``prp3lib.checks.TOL_TYPE_II``), a
    passage through a singular orientation since the previous sample (see
    :func:`inverse_kinematics` for what is guaranteed), and the strokes.
    The error raised is that of the earliest failing sample (at a tie: type
    I, crossings, type II, strokes); the others failing there are named in its
    message and kept in its ``also``. Marks ``kin.checked`` when all pass.

    Parameters
    ----------
    kin : Kinematics
    traj : trajectory, optional
        The motion ``kin`` was computed from, for the orientation between samples.

    Notes
    -----
    Beyond the paper: the singularities of Sect. 2 and the strokes of the
    data after Fig. 4-5, checked as one set.

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory
    >>> traj = CosineTrajectory(x_amp=0.1, phi_amp=np.pi / 6)
    >>> kin = inverse_kinematics(Robot(), traj, np.linspace(0, 3, 301), check=False)
    >>> check_motion(kin, traj)
    Traceback (most recent call last):
    ...
    prp3lib.errors.WorkspaceError: leg C: collar leaves its platform edge at t = 1.64 s (sample 164): lam32 = -0.1771 m, stroke [-0.1732, 0.3464] m
    """
    err = motion_error(kin.robot, kin.t, kin.q, kin.qd, kin.qdd, kin.geom, kin.type_ii, traj)
    if err is not None:
        raise err
    kin.checked = True


def motion_error(robot, t, q, qd, qdd, geom, type_ii, traj=None):
    """The error :func:`check_motion` raises, from the arrays themselves (None if all pass).

    ``geom`` needs ``D`` (N,), ``lam10`` and ``lam32`` (N, 3); ``type_ii`` is the
    normalised det K (N,). :mod:`prp3lib.newton_euler` checks its own
    measures with it, so that both routes refuse the same motions.

    Notes
    -----
    Beyond the paper (see :func:`check_motion`).

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory
    >>> kin = inverse_kinematics(Robot(), PoseTrajectory([0.0, 0.0, 1.0466]), [0.0], check=False)
    >>> err = motion_error(Robot(), kin.t, kin.q, kin.qd, kin.qdd, kin.geom, kin.type_ii)
    >>> err.kind, err.index, [e.kind for e in err.also]
    ('type I', 0, ['type II'])
    """
    bounds = _orientation_bounds(traj, t, q, qd, qdd) if t.shape[0] > 1 else None
    # (bounds None: no crossing possible, or none to look for)
    gi, cross, stroke = geometry_errors(robot, geom, t, bounds)
    ii, ii_cross = type_ii_errors(type_ii, t)
    return first_failure([gi, cross, ii, ii_cross, stroke])


def check_reused(robot, traj, t, kin):
    """Refuse a Kinematics that does not belong to this robot, these times and this motion.

    The motion is evaluated at ``kin.t`` and compared with the poses, rates
    and accelerations ``kin`` was computed from (9 numbers a sample, each to
    1e-12 relative to its own magnitude, whatever the size of the others, so
    that the decision does not depend on the units or the scale of the motion);
    a result of ``check=False`` is checked now (:func:`check_motion`).

    Raises
    ------
    TypeError
        If ``kin`` is not a :class:`Kinematics`.
    ValueError
        If it belongs to another robot, other times or another motion.

    Notes
    -----
    Beyond the paper: what makes a reused result safe.

    Examples
    --------
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), [0.0, 1.5])
    >>> check_reused(Robot(), CosineTrajectory(y_amp=0.02), None, kin)
    Traceback (most recent call last):
    ...
    ValueError: kin was computed for another motion: its pose yG at t = 1.5 s (sample 1) is 0.025, the trajectory gives 0.02
    """
    if not isinstance(kin, Kinematics):
        raise TypeError("kin must be a prp3lib.kinematics.Kinematics (a result of "
                        f"inverse_kinematics), got {type(kin).__name__}")
    if kin.robot is not robot and kin.robot != robot:
        raise ValueError(f"kin was computed for another robot ({kin.robot}, not {robot})")
    if t is not None:
        t_ = as_time(t)
        if t_.shape != kin.t.shape or not np.array_equal(t_, kin.t):
            raise ValueError(f"kin was computed at other times than t ({kin.t.shape[0]} samples "
                             f"from {kin.t[:1]} s, t has {t_.shape[0]} from {t_[:1]} s)")
    if traj is not None:
        _, q, qd, qdd = evaluate_motion(traj, kin.t)
        for name, mine, theirs in (("pose", q, kin.q), ("velocity", qd, kin.qd),
                                   ("acceleration", qdd, kin.qdd)):
            # element by element: a tolerance scaled by the largest |value| would let a
            # small coordinate (phi beside a large xG, or a whole small motion) differ freely
            bad = first_mismatch(mine, theirs, 1e-12)
            if bad is not None:
                r, k = bad
                raise ValueError(
                    f"kin was computed for another motion: its {name} {('xG', 'yG', 'phi')[r]} "
                    f"at t = {kin.t[k]:.6g} s (sample {k}) is {theirs[r, k]:.6g}, the trajectory "
                    f"gives {mine[r, k]:.6g}")
    if not getattr(kin, "checked", False):
        check_motion(kin, traj)


def _orientation_bounds(traj, t, q, qd, qdd):
    """Bounds of phi over each step: the law's own (``phi_bounds``), or the samples' refined near a singular orientation."""
    phi = q[2]
    own = getattr(traj, "phi_bounds", None)
    if callable(own):
        # first the whole motion at once: the law's range between the first and last times
        i, j = int(np.argmin(t)), int(np.argmax(t))
        glo, ghi = _law_bounds(own, t[[i, j]], phi[[i, j]])
        glo, ghi = min(float(glo[0]), float(phi.min())), max(float(ghi[0]), float(phi.max()))
        if PHI_TYPE_I + math.floor((ghi - PHI_TYPE_I) / math.pi) * math.pi < glo:
            return None                  # no type I orientation anywhere in reach
        return _law_bounds(own, t, phi)
    lo, hi = step_bounds(phi)
    if traj is None:
        return lo, hi
    # every step of a user's law gets REFINE extra samples: the rates at its two ends
    # bound nothing in between (a bump out and back has zero rates at both ends)
    lo, hi = lo.copy(), hi.copy()
    frac = np.arange(1, REFINE + 1) / (REFINE + 1.0)
    for k0 in range(0, lo.shape[0], _REFINE_BLOCK):
        k = np.arange(k0, min(lo.shape[0], k0 + _REFINE_BLOCK))
        tt = (t[k][:, None] + frac[None, :] * (t[k + 1] - t[k])[:, None]).ravel()
        try:
            _, qq, _, _ = evaluate_motion(traj, tt)
        except (TypeError, ValueError) as exc:
            raise type(exc)(
                f"inverse_kinematics: the trajectory failed at the {tt.shape[0]} extra times "
                f"(t = {tt[0]:.6g} .. {tt[-1]:.6g} s, {REFINE} in each step between the "
                f"{t.shape[0]} given samples) at which a trajectory without a phi_bounds method "
                f"is looked at for a passage through a singular orientation: {exc}") from None
        sub = qq[2].reshape(k.shape[0], REFINE)
        lo[k] = np.minimum(lo[k], sub.min(axis=1))
        hi[k] = np.maximum(hi[k], sub.max(axis=1))
    return lo, hi


def _law_bounds(own, t, phi):
    """A law's ``phi_bounds(t, phi)``, checked: two real, finite (N - 1,) arrays."""
    try:
        lo, hi = own(t, phi)
    except (TypeError, ValueError) as exc:
        if "unpack" not in str(exc):
            raise
        raise TypeError("trajectory.phi_bounds(t, phi) must return two arrays (lo, hi)") from None
    shape = (t.shape[0] - 1,)
    return tuple(finite_array(v, f"trajectory.phi_bounds(t, phi)'s {what} bounds", shape=shape)
                 for v, what in ((lo, "lower"), (hi, "upper")))


#: Names of the rows of the engine's buffers, for the finiteness message.
_ROWS = {
    "kinematics": (("cos(phi)", None), ("sin(phi)", None), ("sin(phi - pi/3)", None),
                   ("type_ii", None)) + tuple(
        (name, j) for name in ("dx", "dy", "rx", "ry", "lam10", "lam32", "v10", "v32",
                               "gamma10", "gamma32") for j in range(3)),
    "forces": tuple((name, j) for name in ("f10", "p10", "f21y", "f21z") for j in range(3)),
}


def check_finite(kin, buffers):
    """Raise ValueError naming the first output of the engine that is not finite, if one is.

    ``buffers``: ``("kinematics", buf)`` and ``("forces", out)`` pairs as
    :func:`prp3lib.engine.block.solve` returns them.
    """
    non_finite_error(kin, buffers, _ROWS)
