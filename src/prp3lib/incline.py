r"""A slider on an incline: the smallest problem that shows virtual work at work.

A block of mass :math:`m` slides without friction on a plane inclined by
:math:`\beta` to the horizontal; a force :math:`Q` along the incline pushes it
up with the acceleration :math:`\ddot s`. The incline pushes back with the normal
force :math:`N`. Two routes give :math:`Q` and :math:`N`:

* Newton's law, :math:`Q\,\vec t + N\,\vec n - m g\,\vec y = m\ddot s\,\vec t`,
  with :math:`\vec t = (\cos\beta, \sin\beta)` and
  :math:`\vec n = (-\sin\beta, \cos\beta)`: two scalar equations, solved as a
  2x2 linear system in base components (:func:`incline_newton`);
* virtual work: in a virtual displacement :math:`\delta s` along the incline
  the normal force does no work, so one equation gives :math:`Q` alone; to
  find :math:`N` the contact is *cut* and the block given a virtual
  displacement :math:`\delta n` off the incline, in which :math:`Q` does no
  work (:func:`incline_virtual_work`). The robot's sets :math:`\mathcal Y` and :math:`\mathcal Z` of eq. (16)
  cut its revolute joints in the same way.

Beyond the paper: a worked example for chapter 6 of the book.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["incline_newton", "incline_virtual_work"]


def _check(m, beta, g):
    if not (math.isfinite(m) and m > 0.0):
        raise ValueError(f"mass m must be a positive finite number of kg, got {m}")
    if not (math.isfinite(beta) and -math.pi / 2 < beta < math.pi / 2):
        raise ValueError(f"incline angle beta must be in (-pi/2, pi/2) rad, got {beta}")
    if not math.isfinite(g):
        raise ValueError(f"g must be finite, got {g}")


def incline_newton(m, beta, s_ddot=0.0, g=9.81):
    r"""Push :math:`Q` and normal force :math:`N` (N) on a slider on an incline, by Newton's law.

    Solves :math:`Q\,\vec t + N\,\vec n = m\ddot s\,\vec t + m g\,\vec y` in the
    horizontal and vertical components.

    Parameters
    ----------
    m : float
        Mass (kg).
    beta : float
        Incline angle (rad), in (-pi/2, pi/2).
    s_ddot : float
        Acceleration up the incline, :math:`\ddot s` (m/s^2).
    g : float
        Gravitational acceleration (m/s^2).

    Returns
    -------
    (Q, N) : tuple of float

    Notes
    -----
    Beyond the paper (the worked example of chapter 6).

    Examples
    --------
    >>> Q, N = incline_newton(2.0, math.radians(30), s_ddot=1.0)
    >>> round(Q, 3), round(N, 3)          # m (g sin 30 + s''), m g cos 30
    (11.81, 16.991)
    """
    _check(m, beta, g)
    t = np.array([math.cos(beta), math.sin(beta)])
    n = np.array([-math.sin(beta), math.cos(beta)])
    rhs = m * s_ddot * t + m * g * np.array([0.0, 1.0])
    Q, N = np.linalg.solve(np.column_stack([t, n]), rhs)
    return float(Q), float(N)


def incline_virtual_work(m, beta, s_ddot=0.0, g=9.81):
    r"""The same :math:`Q` and :math:`N` by virtual work, one unknown per virtual displacement.

    Along the incline (:math:`\delta s`): :math:`(Q - m g\sin\beta - m\ddot s)\,\delta s = 0`,
    :math:`N` does no work. Off the incline, contact cut (:math:`\delta n`):
    :math:`(N - m g\cos\beta)\,\delta n = 0`, :math:`Q` does no work.

    Parameters
    ----------
    m, beta, s_ddot, g
        As :func:`incline_newton`.

    Returns
    -------
    (Q, N) : tuple of float

    Notes
    -----
    Beyond the paper (the worked example of chapter 6).

    Examples
    --------
    >>> Q, N = incline_virtual_work(2.0, math.radians(30), s_ddot=1.0)
    >>> round(Q, 3), round(N, 3)
    (11.81, 16.991)
    """
    _check(m, beta, g)
    # work of the weight -m g y0 and of the inertia force -m a t per unit virtual displacement
    weight = np.array([0.0, -m * g])
    inertia = -m * s_ddot * np.array([math.cos(beta), math.sin(beta)])
    for_s = np.array([math.cos(beta), math.sin(beta)])     # delta s along the incline
    for_n = np.array([-math.sin(beta), math.cos(beta)])    # delta n off the incline
    Q = -float((weight + inertia) @ for_s)                 # Q * 1 + (W + I) . t = 0
    N = -float((weight + inertia) @ for_n)                 # N * 1 + (W + I) . n = 0
    return Q, N
