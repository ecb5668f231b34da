r"""The tangent form of the engine: the stages of :mod:`.stages` with their derivatives.

Every stage is plain arithmetic on its arguments, plus cos and sin of
:math:`\phi` (:func:`.stages.trig`), so the chain rule applied stage by stage
gives the exact derivatives of every quantity of the engine, in the paper's
order, with no step size. :class:`Dual` carries, beside each value
:math:`a`, its derivative :math:`\dot a` along one direction of the state
(a tangent): :math:`(a, \dot a) + (b, \dot b) = (a + b, \dot a + \dot b)`,
:math:`(a, \dot a)(b, \dot b) = (ab, \dot a b + a\dot b)`,
:math:`(a, \dot a)/(b, \dot b) = (a/b, (\dot a b - a\dot b)/b^2)`,
:math:`\cos(a, \dot a) = (\cos a, -\dot a\sin a)`. :func:`tangents` runs the
block form's own template of the whole route (``block.DRIVERS["dynamics"]``,
through :func:`.block.evaluate`) on such values, once per state for each of
the six directions :math:`\partial/\partial x^G, \dots,
\partial/\partial\dot\phi`. A term added to the stages and to that template
is differentiated with them.

Nothing here checks its inputs: :mod:`prp3lib.dynamics` does.
"""

from __future__ import annotations

import numpy as np

from .block import DRIVERS, constants, evaluate, force_values, legs_of, loaded

__all__ = ["Dual", "Tangents", "tangents"]


def _parts(x):
    """Value and derivative of a Dual, or of a constant (derivative 0)."""
    return (x.v, x.d) if isinstance(x, Dual) else (x, 0.0)


class Dual:
    r"""A value with its derivative along one direction: arrays ``v`` and ``d`` of one shape.

    The arithmetic of the stages (``+ - * /``, unary minus, indexing and item
    assignment) and the numpy functions cos, sin, tanh, exp and sqrt act on
    both parts by the chain rule.

    Notes
    -----
    Beyond the paper: forward differentiation of eq. (7)-(25).

    Examples
    --------
    >>> x = Dual(np.array([0.5]), np.array([1.0]))     # d/dx at x = 0.5
    >>> y = x * np.sin(x) + 1.0 / x
    >>> bool(np.isclose(y.d[0], np.sin(0.5) + 0.5 * np.cos(0.5) - 1 / 0.25))
    True
    """

    __slots__ = ("v", "d")

    def __init__(self, v, d):
        v = np.asarray(v, dtype=float)
        d = np.asarray(d, dtype=float)
        if d.shape != v.shape:
            d = np.array(np.broadcast_to(d, v.shape))
        self.v, self.d = v, d

    # arithmetic ---------------------------------------------------------------
    def __add__(self, o):
        b, db = _parts(o)
        return Dual(self.v + b, self.d + db)

    __radd__ = __add__

    def __sub__(self, o):
        b, db = _parts(o)
        return Dual(self.v - b, self.d - db)

    def __rsub__(self, o):
        b, db = _parts(o)
        return Dual(b - self.v, db - self.d)

    def __mul__(self, o):
        b, db = _parts(o)
        return Dual(self.v * b, self.d * b + self.v * db)

    __rmul__ = __mul__

    def __truediv__(self, o):
        b, db = _parts(o)
        q = self.v / b
        return Dual(q, (self.d - q * db) / b)

    def __rtruediv__(self, o):
        a, da = _parts(o)
        q = a / self.v
        return Dual(q, (da - q * self.d) / self.v)

    def __neg__(self):
        return Dual(-self.v, -self.d)

    def __getitem__(self, k):
        return Dual(self.v[k], self.d[k])

    def __setitem__(self, k, o):
        b, db = _parts(o)
        if not self.v.flags.writeable:
            self.v = self.v.copy()
        if not self.d.flags.writeable:
            self.d = self.d.copy()
        self.v[k] = b
        self.d[k] = db

    # numpy's functions (np.cos(x) and an array times x come here) -------------
    _CHAIN = {
        np.cos: lambda v: (np.cos(v), -np.sin(v)),
        np.sin: lambda v: (np.sin(v), np.cos(v)),
        np.tanh: lambda v: (np.tanh(v), 1.0 - np.tanh(v) ** 2),
        np.exp: lambda v: (np.exp(v), np.exp(v)),
        np.sqrt: lambda v: (np.sqrt(v), 0.5 / np.sqrt(v)),
    }
    _BINARY = {np.add: __add__, np.subtract: __sub__, np.multiply: __mul__,
               np.true_divide: __truediv__}

    def __array_ufunc__(self, ufunc, method, *inputs, **kw):
        if method != "__call__" or kw:
            return NotImplemented
        if ufunc in Dual._CHAIN and len(inputs) == 1:
            f, df = Dual._CHAIN[ufunc](inputs[0].v)
            return Dual(f, df * inputs[0].d)
        if ufunc is np.negative:
            return -inputs[0]
        if ufunc in Dual._BINARY:
            a, b = inputs
            if isinstance(a, Dual):
                return Dual._BINARY[ufunc](a, b)
            return Dual._BINARY[ufunc](Dual(a, 0.0), b)       # a constant array on the left
        return NotImplemented


class Tangents:
    r"""Result of :func:`tangents`: values and first derivatives at N states, legs along the middle axis.

    Attributes
    ----------
    f10, lam10, v10 : ndarray (N, 3)
        Actuator forces (eq. 23), slider positions (eq. 10) and rates (eq. 14), legs A, B, C.
    df10_dq, df10_dqd : ndarray (N, 3, 3)
        :math:`\partial f_{10,i}/\partial q_k` and :math:`\partial f_{10,i}/\partial\dot q_k`
        at fixed :math:`\ddot q` (row *i* a leg, column *k* a coordinate).
    dlam10_dq : ndarray (N, 3, 3)
        :math:`\partial\lambda_{10}/\partial q`, the inverse Jacobian :math:`J^{-1}`.
    dv10_dq, dv10_dqd : ndarray (N, 3, 3)
        :math:`\partial v_{10}/\partial q` (at fixed :math:`\dot q`) and
        :math:`\partial v_{10}/\partial\dot q = J^{-1}`.
    """

    __slots__ = ("f10", "lam10", "v10", "df10_dq", "df10_dqd", "dlam10_dq", "dv10_dq", "dv10_dqd")


def tangents(robot, q, qd, qdd):
    r"""The engine's forces and slider states with their derivatives along the six state directions.

    Parameters
    ----------
    robot : Robot
    q, qd, qdd : ndarray (N, 3)
        States and (fixed) accelerations, finite, not checked.

    Returns
    -------
    Tangents

    Notes
    -----
    Eq. (10), (14), (17) and (19)-(25) differentiated by the chain rule, stage by stage.

    Examples
    --------
    At rest, :math:`\partial f_{10}/\partial\dot q = 0` and
    :math:`\partial\lambda_{10}/\partial y^G` is the column of eq. (14):

    >>> from prp3lib import Robot
    >>> z = np.zeros((1, 3))
    >>> tg = tangents(Robot(), z, z, z)
    >>> float(abs(tg.df10_dqd).max()), tg.dlam10_dq[0, :, 1].round(4).tolist()
    (0.0, [1.1547, -0.5774, -0.5774])
    """
    n = q.shape[0]
    # a payload or rail friction (past the paper): the loaded template, at zero applied wrench
    # (a wrench given as a function of time does not depend on the state)
    with_load = loaded(robot, None)
    names, template, _ = DRIVERS["dynamics_loaded" if with_load else "dynamics"]
    eye = np.repeat(np.eye(6), n, axis=1)          # (6, 6n): direction k on the columns of block k
    x6 = np.tile(np.concatenate([q, qd], axis=1).T, (1, 6))      # (6, 6n)
    motion = [Dual(x6[k], eye[k]) for k in range(6)] + list(np.tile(qdd.T, (1, 6)))
    if with_load:
        motion += [np.zeros(6 * n)] * 3
    values = motion + list(legs_of(constants(robot.l0))) + force_values(robot, with_load)
    ns = evaluate(template, **dict(zip(names, values)))
    out = Tangents()

    def split(x):
        """(3 legs, 6n) value and derivative -> value (N, 3) and derivatives (N, 3 legs, 6 directions)."""
        v = np.broadcast_to(x.v, (3, 6 * n))[:, :n].T
        d = np.broadcast_to(x.d, (3, 6 * n)).reshape(3, 6, n).transpose(2, 0, 1)
        return np.ascontiguousarray(v), d

    for name in ("f10", "lam10", "v10"):
        v, d = split(ns[name])
        setattr(out, name, v)
        setattr(out, f"d{name}_dq", np.ascontiguousarray(d[:, :, :3]))
        if name != "lam10":
            setattr(out, f"d{name}_dqd", np.ascontiguousarray(d[:, :, 3:]))
    return out
