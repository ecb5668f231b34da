r"""Two blocks joined by a rod: virtual work with two bodies, between the incline and the robot.

Block H (mass :math:`m_H`) slides on a horizontal rail, the :math:`x_0` axis; block V
(mass :math:`m_V`) slides on a vertical rail, the :math:`y_0` axis (up). A rigid
massless rod of length :math:`L` joins them by two pins, at the angle :math:`\psi`
to the horizontal rail, so that

.. math::

   x_H = L\cos\psi, \qquad y_V = L\sin\psi .

The motion :math:`\psi(t)` is prescribed. A push :math:`Q` on block H, along
:math:`-x_0` (towards the corner of the rails), drives it; the rod pushes the blocks
apart with the force :math:`f_r` (positive in compression). Two routes give
:math:`Q` and :math:`f_r`:

* virtual work (:func:`trammel_virtual_work`), one unknown per virtual motion, as
  the robot's sets of eq. (16): with the rod intact, a virtual :math:`\delta\psi`
  moves both blocks, :math:`\delta x_H = -L\sin\psi\,\delta\psi`,
  :math:`\delta y_V = L\cos\psi\,\delta\psi`, and only :math:`Q`, the weights and the
  inertia forces work (the rails' normal forces are perpendicular to the motion,
  the rod's two forces cancel in total); with the rod *cut* (its length free) and
  block H held, block V alone moves by :math:`\delta y_V` and the rod's force works;
* Newton's law for each block (:func:`trammel_newton`): four scalar equations for
  :math:`Q`, :math:`f_r` and the two rails' normal forces, solved as one linear
  system.

Beyond the paper: the worked example of chapter 8 of the book.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["trammel_positions", "trammel_virtual_displacements", "trammel_virtual_work",
           "trammel_newton"]


def _check(m_h, m_v, L, psi, psi_d, psi_dd, g):
    for name, value in (("m_h", m_h), ("m_v", m_v), ("L", L)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    if not (isinstance(psi, (int, float)) and 0.0 < psi < math.pi / 2):
        raise ValueError(f"rod angle psi must be in (0, pi/2) rad, strictly (at 0 or pi/2 a "
                         f"block is at the corner and the rod aligned with a rail), got {psi!r}")
    for name, value in (("psi_d", psi_d), ("psi_dd", psi_dd), ("g", g)):
        if not (isinstance(value, (int, float)) and math.isfinite(value)):
            raise ValueError(f"{name} must be a finite number, got {value!r}")


def trammel_positions(L, psi, psi_d=0.0, psi_dd=0.0):
    r"""Positions, velocities and accelerations of the two blocks, :math:`(x_H, \dot x_H, \ddot x_H), (y_V, \dot y_V, \ddot y_V)`.

    Parameters
    ----------
    L : float
        Rod length (m).
    psi, psi_d, psi_dd : float
        Rod angle to the horizontal rail (rad), in (0, pi/2), and its rates.

    Returns
    -------
    (x, x_d, x_dd), (y, y_d, y_dd) : tuples of float
        m, m/s, m/s^2.

    Notes
    -----
    Beyond the paper: :math:`x_H = L\cos\psi`, :math:`y_V = L\sin\psi` differentiated twice.

    Examples
    --------
    >>> (x, _, _), (y, _, _) = trammel_positions(0.5, math.radians(60))
    >>> round(x, 4), round(y, 4)
    (0.25, 0.433)
    """
    _check(1.0, 1.0, L, psi, psi_d, psi_dd, 0.0)
    c, s = math.cos(psi), math.sin(psi)
    x = (L * c, -L * s * psi_d, -L * (c * psi_d ** 2 + s * psi_dd))
    y = (L * s, L * c * psi_d, L * (-s * psi_d ** 2 + c * psi_dd))
    return x, y


def trammel_virtual_displacements(L, psi):
    r"""The virtual displacements :math:`(\delta x_H, \delta y_V)` of the blocks per unit :math:`\delta\psi` (m/rad).

    Parameters
    ----------
    L, psi : float
        As :func:`trammel_positions`.

    Returns
    -------
    (dx, dy) : tuple of float

    Notes
    -----
    Beyond the paper: the first variation of :math:`x_H = L\cos\psi`, :math:`y_V = L\sin\psi`.

    Examples
    --------
    >>> dx, dy = trammel_virtual_displacements(0.5, math.radians(60))
    >>> round(dx, 4), round(dy, 4)
    (-0.433, 0.25)
    """
    _check(1.0, 1.0, L, psi, 0.0, 0.0, 0.0)
    return -L * math.sin(psi), L * math.cos(psi)


def trammel_virtual_work(m_h, m_v, L, psi, psi_d=0.0, psi_dd=0.0, g=9.81):
    r"""Push :math:`Q` (N, along :math:`-x_0`) and rod compression :math:`f_r` (N), by virtual work.

    Rod intact, virtual :math:`\delta\psi`:
    :math:`-(Q + m_H\ddot x_H)\,\delta x_H - m_V(g + \ddot y_V)\,\delta y_V = 0`.
    Rod cut, block H held, virtual :math:`\delta y_V`:
    :math:`f_r\sin\psi\,\delta y_V - m_V(g + \ddot y_V)\,\delta y_V = 0`.

    Parameters
    ----------
    m_h, m_v : float
        Masses of the horizontal and the vertical block (kg).
    L, psi, psi_d, psi_dd : float
        As :func:`trammel_positions`.
    g : float
        Gravitational acceleration (m/s^2), along :math:`-y_0`.

    Returns
    -------
    (Q, f_r) : tuple of float

    Notes
    -----
    Beyond the paper: the principle of virtual work of eq. (23)-(25) on a two-block model.

    Examples
    --------
    At rest, the push that holds block V is :math:`m_V g\cot\psi`:

    >>> Q, f_r = trammel_virtual_work(1.0, 2.0, 0.5, math.radians(60))
    >>> round(Q, 3), round(f_r, 3)          # 2 g / tan 60 deg, 2 g / sin 60 deg
    (11.327, 22.655)
    """
    _check(m_h, m_v, L, psi, psi_d, psi_dd, g)
    (_, _, x_dd), (_, _, y_dd) = trammel_positions(L, psi, psi_d, psi_dd)
    dx, dy = trammel_virtual_displacements(L, psi)
    Q = -m_h * x_dd - m_v * (g + y_dd) * dy / dx
    # cut rod: its compression pushes V along the rod, from H to V, (-cos psi, sin psi)
    f_r = m_v * (g + y_dd) / math.sin(psi)
    return float(Q), float(f_r)


def trammel_newton(m_h, m_v, L, psi, psi_d=0.0, psi_dd=0.0, g=9.81):
    r"""Push, rod compression and the rails' normal forces by Newton's law: :math:`(Q, f_r, N_H, N_V)` (N).

    Block H: :math:`-Q + f_r\cos\psi = m_H\ddot x_H`, :math:`N_H - f_r\sin\psi - m_H g = 0`;
    block V: :math:`N_V - f_r\cos\psi = 0`, :math:`f_r\sin\psi - m_V g = m_V\ddot y_V`;
    one :math:`4\times4` linear system. :math:`N_H` acts along :math:`+y_0` on block H,
    :math:`N_V` along :math:`+x_0` on block V.

    Parameters
    ----------
    m_h, m_v, L, psi, psi_d, psi_dd, g
        As :func:`trammel_virtual_work`.

    Returns
    -------
    (Q, f_r, N_H, N_V) : tuple of float

    Notes
    -----
    Beyond the paper: the independent route of the two-block example (chapter 10 does the
    same for the robot).

    Examples
    --------
    >>> Q, f_r, N_H, N_V = trammel_newton(1.0, 2.0, 0.5, math.radians(60))
    >>> round(Q, 3), round(f_r, 3), round(N_H, 3), round(N_V, 3)
    (11.327, 22.655, 29.43, 11.327)
    """
    _check(m_h, m_v, L, psi, psi_d, psi_dd, g)
    (_, _, x_dd), (_, _, y_dd) = trammel_positions(L, psi, psi_d, psi_dd)
    c, s = math.cos(psi), math.sin(psi)
    #              Q     f_r   N_H  N_V
    A = np.array([[-1.0, c,    0.0, 0.0],     # block H along x0
                  [0.0,  -s,   1.0, 0.0],     # block H along y0
                  [0.0,  -c,   0.0, 1.0],     # block V along x0
                  [0.0,  s,    0.0, 0.0]])    # block V along y0
    b = np.array([m_h * x_dd, m_h * g, 0.0, m_v * (g + y_dd)])
    Q, f_r, N_H, N_V = np.linalg.solve(A, b)
    return float(Q), float(f_r), float(N_H), float(N_V)
