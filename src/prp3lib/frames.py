r"""Frames and rotation matrices of the recursive formulation, eq. (1)-(3), (5)-(6).

The paper follows each leg from the base frame :math:`T_0` through the
slider frame :math:`T_1`, the collar frame :math:`T_2` and the platform frame
:math:`T_3`. A matrix :math:`a_{k,k-1}` maps coordinates in
:math:`T_{k-1}` to coordinates in :math:`T_k` (so its transpose maps back),
and :math:`a_{k0} = a_{k,k-1} \cdots a_{10}` (eq. 3).

Conventions: ``rot(phi)`` is the paper's
:math:`\begin{bmatrix}\cos & \sin & 0\\ -\sin & \cos & 0\\ 0&0&1\end{bmatrix}`,
the coordinate transform of a frame turned by ``phi`` about z. Every function
accepts scalar or array angles and returns arrays of shape ``(..., 3, 3)``.

The joint axis of each relative motion is the local :math:`z_k` axis: the
slider's :math:`z_1` lies along the rail, the collar's :math:`z_2` is normal to
the plane (the revolute axis) and the platform's :math:`z_3` lies along its
edge.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["u1", "u2", "u3", "u3_tilde", "rot", "theta_alpha", "theta_1", "theta_2",
           "a10", "a21", "a32", "a20", "a30", "a30_central", "skew"]

#: Unit vector of the local x axis, eq. (9).
u1 = np.array([1.0, 0.0, 0.0])
#: Unit vector of the local y axis, eq. (9).
u2 = np.array([0.0, 1.0, 0.0])
#: Unit vector of the local z axis (each joint's axis), eq. (9).
u3 = np.array([0.0, 0.0, 1.0])
#: Skew-symmetric matrix of u3, eq. (9): ``u3_tilde @ v == cross(u3, v)``.
u3_tilde = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])


def skew(v):
    """Skew-symmetric matrix of a vector: ``skew(a) @ b == np.cross(a, b)``.

    Examples
    --------
    >>> bool(np.allclose(skew(u3), u3_tilde))
    True
    """
    v = np.asarray(v, dtype=float)
    if v.ndim == 0 or v.shape[-1] != 3:
        raise ValueError(f"skew: v must be a 3-vector (or an array of them along the last axis), "
                         f"got shape {v.shape}")
    out = np.zeros(v.shape[:-1] + (3, 3))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


def rot(phi):
    r"""Relative rotation matrix about z by ``phi``, eq. (3).

    Notes
    -----
    Eq. (3), :math:`a^\varphi_{k,k-1} = \mathrm{rot}(\varphi_{k,k-1})`; the
    platform's orientation matrix :math:`R = \mathrm{rot}(\phi)` of eq. (5).

    Examples
    --------
    >>> rot(np.pi / 2).round(12).tolist()
    [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    """
    phi = np.asarray(phi, dtype=float)
    c, s = np.cos(phi), np.sin(phi)
    out = np.zeros(phi.shape + (3, 3))
    out[..., 0, 0], out[..., 0, 1] = c, s
    out[..., 1, 0], out[..., 1, 1] = -s, c
    out[..., 2, 2] = 1.0
    return out


def theta_alpha(alpha):
    r"""Orientation of rail *i* in the base, :math:`\theta^i_\alpha = \mathrm{rot}(\alpha_i)`, eq. (2).

    Examples
    --------
    >>> theta_alpha(np.pi / 3)[0, :2].round(4).tolist()
    [0.5, 0.866]
    """
    return rot(alpha)


def theta_1():
    r"""The constant matrix :math:`\theta_1` of eq. (2), which swaps x and z.

    Examples
    --------
    >>> theta_1() @ u1
    array([0., 0., 1.])
    """
    return np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])


def theta_2():
    r"""The constant matrix :math:`\theta_2 = \mathrm{rot}(-\pi/3)` of eq. (2).

    Examples
    --------
    >>> bool(np.allclose(theta_2(), rot(-np.pi / 3)))
    True
    """
    s3 = math.sqrt(3.0)
    return 0.5 * np.array([[1.0, -s3, 0.0], [s3, 1.0, 0.0], [0.0, 0.0, 2.0]])


def a10(alpha):
    r"""Base to slider, :math:`a_{10} = \theta_1 \theta_\alpha`, eq. (2).

    Its transpose maps the slider's :math:`z_1` axis onto the rail direction
    :math:`e_i = (\cos\alpha_i, \sin\alpha_i, 0)`.

    Examples
    --------
    >>> (a10(np.pi / 3).T @ u3).round(4).tolist()
    [0.5, 0.866, 0.0]
    """
    return theta_1() @ theta_alpha(alpha)


def a21(phi):
    r"""Slider to collar, :math:`a_{21} = \mathrm{rot}(\varphi_{21})\,\theta_1^T`, eq. (2).

    Examples
    --------
    >>> (a21(0.0) @ theta_1() @ u3).tolist()   # z2 is the base's z0
    [0.0, 0.0, 1.0]
    """
    return rot(phi) @ theta_1().T


def a32():
    r"""Collar to platform, :math:`a_{32} = \theta_1 \theta_2`, eq. (2) (constant).

    Examples
    --------
    >>> a32().shape
    (3, 3)
    """
    return theta_1() @ theta_2()


def a20(alpha, phi):
    r""":math:`a_{20} = a_{21} a_{10}`, eq. (3); equals :math:`\mathrm{rot}(\alpha_i + \phi)`.

    Examples
    --------
    >>> bool(np.allclose(a20(1.0, 0.2), rot(1.2)))
    True
    """
    return a21(phi) @ a10(alpha)


def a30(alpha, phi):
    r""":math:`a_{30} = a_{32} a_{21} a_{10}`, eq. (3) and (6).

    Examples
    --------
    >>> ((a30(np.pi / 3, 0.0).T @ u3).round(12) + 0.0).tolist()   # z3 along edge A
    [1.0, 0.0, 0.0]
    """
    return a32() @ a20(alpha, phi)


def a30_central(alpha):
    r""":math:`\mathring a_{30} = \theta_1\theta_2\theta^i_\alpha`, eq. (6): the platform frame at phi = 0.

    Notes
    -----
    Eq. (5) states :math:`\mathring a_{30}^T a_{30} = R`; with the matrices of
    eq. (2) this holds with :math:`R = \mathrm{rot}(\phi)` for every leg
    exactly when :math:`\varphi_{21} = \phi`, which is eq. (7).

    Examples
    --------
    >>> bool(np.allclose(a30_central(np.pi).T @ a30(np.pi, 0.3), rot(0.3)))
    True
    """
    return theta_1() @ theta_2() @ theta_alpha(alpha)
