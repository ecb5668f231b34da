r"""Platform motions: the paper's cosine law, eq. (4), and a quintic rest-to-rest law.

The trajectory protocol
-----------------------
Any object with a method ``evaluate(t)`` can drive the robot. It receives a
1-D float array ``t`` of times (s) and returns three arrays ``q, qd, qdd``,
each of shape ``(3, len(t))``: rows are the platform pose
:math:`(x_0^G, y_0^G, \phi)` in m, m, rad; its first time derivative
(m/s, m/s, rad/s); and its second (m/s^2, m/s^2, rad/s^2). The library checks
the shapes and that every value is finite. An optional ``duration`` attribute
is used only for plots.

An optional method ``phi_bounds(t, phi)`` returns, for the times ``t`` and
the orientations ``phi`` at them, two (N - 1,) arrays: the least and the
largest orientation over each step ``[t[k], t[k+1]]``. With it the library
finds every passage through a singular orientation between two samples,
however many there are (the laws of this module have it); without it, see
:func:`prp3lib.kinematics.inverse_kinematics` for what is guaranteed.

An optional method ``evaluate_one(t)`` returns the same three quantities at
one time ``t`` (a float, not checked) as three lists of 3 floats: the
controllers of :mod:`prp3lib.control` use it, one state per call, when it is
there (the laws of this module have it), and ``evaluate`` otherwise.
"""

from __future__ import annotations

import math

import numpy as np

from .checks import all_finite, as_time, real_array, real_number

__all__ = ["CosineTrajectory", "QuinticTrajectory", "PoseTrajectory", "evaluate_motion", "as_time"]


class _RestToRest:
    """Shared machinery: q(t) = q_amp * shape(t / duration).

    What happens after ``duration`` is the subclass's ``shape``: the cosine law
    of eq. (4) simply continues (periodic, period ``2 * duration``), it is not held.
    """

    def __init__(self, *, x_amp=0.0, y_amp=0.0, phi_amp=0.0, duration=3.0):
        self.x_amp = real_number(x_amp, "x_amp")
        self.y_amp = real_number(y_amp, "y_amp")
        self.phi_amp = real_number(phi_amp, "phi_amp")
        duration = real_number(duration, "duration")
        if duration <= 0.0:
            raise ValueError(f"duration must be > 0 s, got {duration}")
        self.duration = duration

    @property
    def amplitudes(self):
        """(x_amp, y_amp, phi_amp) as a (3, 1) array."""
        return np.array([[self.x_amp], [self.y_amp], [self.phi_amp]])

    def evaluate(self, t):
        """Pose, velocity and acceleration of the platform at times ``t``.

        Returns
        -------
        q, qd, qdd : ndarray, shape (3, len(t))
            Rows (xG, yG, phi) and their first and second derivatives.
        """
        t = as_time(t)
        out = np.empty((3, 3, t.shape[0]))
        self._shape_into(t, out[0, 2], out[1, 2], out[2, 2])
        for k in range(3):
            shape = out[k, 2]                    # the law, scaled in place last
            np.multiply(shape, self.x_amp, out=out[k, 0])
            np.multiply(shape, self.y_amp, out=out[k, 1])
            shape *= self.phi_amp
        return out[0], out[1], out[2]

    def evaluate_one(self, t):
        """``evaluate`` at one time ``t`` (a float), as three lists of 3 floats.

        The single-state path of the controllers of :mod:`prp3lib.control`,
        with the same arithmetic as ``evaluate``; ``t`` is not checked.

        Notes
        -----
        Eq. (4) at one time: ``q = q* (1 - cos(pi t / duration))`` for the cosine law.

        Examples
        --------
        >>> q, qd, qdd = CosineTrajectory(y_amp=0.025).evaluate_one(1.5)
        >>> q == CosineTrajectory(y_amp=0.025).evaluate([1.5])[0][:, 0].tolist()
        True
        """
        amp = (self.x_amp, self.y_amp, self.phi_amp)
        return [[v * a for a in amp] for v in self._shape_at(t)]

    def phi_bounds(self, t, phi):
        """Least and largest orientation over each step between the samples ``t``, (N - 1,) each.

        ``phi`` are the orientations at ``t``. The law is monotone between its
        turning points (the ends of each period for the cosine law), so the
        bounds are the ends' values and those of any turning point inside.
        """
        lo, hi = np.minimum(phi[:-1], phi[1:]), np.maximum(phi[:-1], phi[1:])
        for at, value in self._turning_points(t):
            np.minimum(lo, np.where(at, value, lo), out=lo)
            np.maximum(hi, np.where(at, value, hi), out=hi)
        return lo, hi

    def _turning_points(self, t):
        """Pairs (mask over the steps, orientation) of the law's turning points inside the steps."""
        return ()

    def __repr__(self):
        return (f"{type(self).__name__}(x_amp={self.x_amp!r}, y_amp={self.y_amp!r}, "
                f"phi_amp={self.phi_amp!r}, duration={self.duration!r})")


class CosineTrajectory(_RestToRest):
    r"""The paper's motion law, eq. (4): :math:`q = q^* (1 - \cos(\pi t / \Delta t))`.

    Each of :math:`x_0^G, y_0^G, \phi` follows the same law with its own
    amplitude :math:`q^*`; the platform starts at rest in the central
    configuration and ends at rest at :math:`2 q^*` after ``duration`` s.
    The printed eq. (4) has :math:`\cos(\pi t/3)`, that is
    :math:`\Delta t = 3` s.

    Parameters
    ----------
    x_amp, y_amp : float
        Amplitudes :math:`x^*, y^*` (m).
    phi_amp : float
        Amplitude :math:`\phi^*` (rad).
    duration : float
        :math:`\Delta t` (s), > 0.

    Notes
    -----
    Eq. (4). Outside ``[0, duration]`` the law is continued as written (it is
    periodic), so sample inside the interval.

    Examples
    --------
    >>> traj = CosineTrajectory(y_amp=0.025)
    >>> q, qd, qdd = traj.evaluate([0.0, 1.5, 3.0])
    >>> q[1].round(4).tolist()
    [0.0, 0.025, 0.05]
    >>> float(qdd[1, 0].round(6))  # y* (pi/3)^2
    0.027416
    """

    def _turning_points(self, t):
        """The law turns at t = m duration: phi = 0 for m even, 2 phi* for m odd."""
        if t.shape[0] < 2:
            return ()
        u = t / self.duration
        a, b = np.minimum(u[:-1], u[1:]), np.maximum(u[:-1], u[1:])
        m_lo, m_hi = np.ceil(a), np.floor(b)
        inside = m_hi >= m_lo
        if not inside.any():
            return ()
        several = m_hi > m_lo                        # both parities inside
        odd_lo = np.mod(m_lo, 2.0) == 1.0
        return ((inside & (several | ~odd_lo), 0.0), (inside & (several | odd_lo), 2.0 * self.phi_amp))

    def _shape_into(self, t, s, sd, sdd):
        """The law 1 - cos(w t) and its two derivatives, written into s, sd, sdd."""
        w = math.pi / self.duration
        np.multiply(t, w, out=sd)
        np.cos(sd, out=s)
        np.sin(sd, out=sd)
        sd *= w
        np.multiply(s, w * w, out=sdd)
        np.subtract(1.0, s, out=s)

    def _shape_at(self, t):
        """:meth:`_shape_into` at one time (floats)."""
        w = math.pi / self.duration
        wt = t * w
        c = math.cos(wt)
        return 1.0 - c, math.sin(wt) * w, c * (w * w)


class QuinticTrajectory(_RestToRest):
    r"""A quintic rest-to-rest law: :math:`q = 2 q^* (10\tau^3 - 15\tau^4 + 6\tau^5)`.

    With :math:`\tau = t/\Delta t` clipped to [0, 1]. It reaches the same end
    pose :math:`2q^*` as :class:`CosineTrajectory` but starts and stops with
    zero acceleration, so the actuator forces have no jump at the ends.

    Examples
    --------
    >>> q, qd, qdd = QuinticTrajectory(x_amp=0.01).evaluate([0.0, 1.5, 3.0])
    >>> q[0].round(6).tolist(), qd[0, 0].item(), abs(qdd[0, 2]).item()
    ([0.0, 0.01, 0.02], 0.0, 0.0)
    """

    def _shape_into(self, t, s, sd, sdd):
        """The law 2 (10 tau^3 - 15 tau^4 + 6 tau^5) and its two derivatives, into s, sd, sdd."""
        T = self.duration
        tau = np.clip(t / T, 0.0, 1.0)
        t2 = tau * tau
        s[...] = 2.0 * t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2)
        sd[...] = 2.0 * 30.0 * t2 * (1.0 - tau) ** 2 / T
        sdd[...] = 2.0 * 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (T * T)

    def _shape_at(self, t):
        """:meth:`_shape_into` at one time (floats)."""
        T = self.duration
        tau = min(max(t / T, 0.0), 1.0)
        t2 = tau * tau
        return (2.0 * t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2),
                2.0 * 30.0 * t2 * (1.0 - tau) ** 2 / T,
                2.0 * 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (T * T))


class PoseTrajectory:
    """A fixed pose with given velocity and acceleration, the same at every time.

    Useful for a single configuration (statics, a random state in a test).

    Parameters
    ----------
    q, qd, qdd : sequence of 3 floats
        (xG, yG, phi), its rate and its acceleration. ``qd`` and ``qdd``
        default to zero (rest).

    Examples
    --------
    >>> q, qd, qdd = PoseTrajectory([0.01, 0.0, 0.1]).evaluate([0.0, 1.0])
    >>> q.shape, float(qd.sum())
    ((3, 2), 0.0)
    """

    def __init__(self, q, qd=(0.0, 0.0, 0.0), qdd=(0.0, 0.0, 0.0)):
        vals = []
        for name, v in (("q", q), ("qd", qd), ("qdd", qdd)):
            v = real_array(v, f"PoseTrajectory: {name}")
            if v.size != 3:
                raise ValueError(f"PoseTrajectory: {name} must have 3 components (xG, yG, phi), "
                                 f"got {v.size}")
            vals.append(v.reshape(3, 1).copy())          # a copy: the caller's array is not kept
        self.q, self.qd, self.qdd = vals
        for name, v in (("q", self.q), ("qd", self.qd), ("qdd", self.qdd)):
            if not np.isfinite(v).all():
                raise ValueError(f"PoseTrajectory: {name} must be finite, got {v.ravel().tolist()}")

    def evaluate(self, t):
        """Broadcast the fixed state over ``t``; returns (q, qd, qdd), each (3, len(t))."""
        n = as_time(t).shape[0]
        return tuple(np.repeat(v, n, axis=1) for v in (self.q, self.qd, self.qdd))

    def evaluate_one(self, t):
        """The fixed state as three lists of 3 floats (see ``evaluate_one`` of the rest-to-rest laws)."""
        return [v[:, 0].tolist() for v in (self.q, self.qd, self.qdd)]

    def phi_bounds(self, t, phi):
        """The orientation over each step: the fixed one, (N - 1,) twice."""
        lo = np.full(max(np.shape(t)[0] - 1, 0), float(self.q[2, 0]))
        return lo, lo.copy()


def evaluate_motion(traj, t):
    """Evaluate a trajectory and check what it returns against the protocol.

    Returns
    -------
    t : ndarray
        The checked time array.
    q, qd, qdd : ndarray, shape (3, len(t))

    Examples
    --------
    >>> t, q, qd, qdd = evaluate_motion(CosineTrajectory(), [0.0, 1.0])
    >>> q.shape
    (3, 2)
    """
    t = as_time(t)
    if not callable(getattr(traj, "evaluate", None)):
        raise TypeError(f"trajectory {traj!r} has no evaluate(t) method (see prp3lib.trajectory)")
    out = traj.evaluate(t)
    try:
        q, qd, qdd = out
    except (TypeError, ValueError):
        raise TypeError("trajectory.evaluate(t) must return three arrays (q, qd, qdd)") from None
    res = []
    for name, v in (("pose", q), ("velocity", qd), ("acceleration", qdd)):
        if not (type(v) is np.ndarray and v.dtype == np.float64):
            v = real_array(v, f"trajectory {name}")
        if v.shape != (3, t.shape[0]):
            raise ValueError(f"trajectory {name} must have shape (3, {t.shape[0]}), got {v.shape}")
        if not all_finite(v):
            r, c = np.argwhere(~np.isfinite(v))[0]
            comp = ("xG", "yG", "phi")[r]
            raise ValueError(f"trajectory {name} is not finite: {comp} = {v[r, c]} at t = {t[c]} s")
        res.append(v)
    return (t, *res)
