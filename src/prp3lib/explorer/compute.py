"""What the explorer computes for a set of parameters, without a figure or a widget.

:func:`solve` turns the parameters (the trajectory's amplitudes, its duration and
law, the masses and inertias) into a :class:`Solution`: the robot, the motion, its
kinematics and dynamics over the valid part, and the first failure along it
(a singularity, a stroke limit). :func:`readouts_at` gives the numbers at the
time cursor, :func:`solution_messages` the sentences that say what went wrong,
:func:`accept` which values of an update can be used and why the others cannot.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import PRP3Error, SingularityError, WorkspaceError
from ..kinematics import inverse_kinematics
from ..robot import LEGS
from ..trajectory import CosineTrajectory, QuinticTrajectory
from ..virtual_work import inverse_dynamics

__all__ = ["LAWS", "DEFAULTS", "SLIDERS", "ROBOT_KEYS", "MOTION_KEYS", "SOLVE_KEYS", "UNITS", "QUANTITIES",
           "READOUTS", "format_time", "first_non_finite", "real", "describe", "Solution", "solve",
           "solution_messages", "readouts_at", "accept", "assignments", "law_name"]

#: Motion laws offered by the explorer.
LAWS = {"cosine": CosineTrajectory, "quintic": QuinticTrajectory}

#: Default parameters: the paper's first application (y* = 0.025 m, 3 s) and
#: the default robot. ``phi_amp`` is in rad, ``t`` the time cursor in s.
DEFAULTS = dict(x_amp=0.0, y_amp=0.025, phi_amp=0.0, duration=3.0,
                m1=1.0, m2=0.75, m3=3.0, J2=6.25e-4, J3=0.0675, t=1.5, law="cosine")

#: Slider ranges ``name: (min, max, step, label, unit)``, in SI units except
#: the orientation slider, which shows degrees (``update`` takes radians).
#: The masses start at 0 on purpose: a zero mass is refused by :class:`Robot`
#: and the explorer refuses it, says why and puts the slider back.
SLIDERS = {
    "x_amp": (-0.1, 0.1, 0.0025, "x*", "m"),
    "y_amp": (-0.1, 0.1, 0.0025, "y*", "m"),
    "phi_amp": (-40.0, 40.0, 1.0, "\u03c6*", "deg"),
    "duration": (0.5, 10.0, 0.1, "\u0394t", "s"),
    "m1": (0.0, 5.0, 0.05, "m1", "kg"),
    "m2": (0.0, 5.0, 0.05, "m2", "kg"),
    "m3": (0.0, 10.0, 0.1, "m3", "kg"),
    "J2": (0.0, 0.005, 0.000125, "J2", "kg m\u00b2"),
    "J3": (0.0, 0.3, 0.0025, "J3", "kg m\u00b2"),
    "t": (0.0, 3.0, 0.01, "t", "s"),
}

ROBOT_KEYS = ("m1", "m2", "m3", "J2", "J3")
MOTION_KEYS = ("x_amp", "y_amp", "phi_amp", "duration", "law")
SOLVE_KEYS = ROBOT_KEYS + MOTION_KEYS
#: Units of the parameters of ``update`` (the orientation in rad, unlike its slider).
UNITS = dict({name: spec[4] for name, spec in SLIDERS.items()}, phi_amp="rad")
QUANTITIES = (("p10", "p_{10}", "W"), ("f21y", "f_{21y}", "N"), ("f21z", "f_{21z}", "N"))
#: Readout columns: (key, HTML header, unit, format).
READOUTS = (("lam10", "\u03bb<sub>10</sub>", "m", "{:+.4f}"),
             ("v10", "v<sub>10</sub>", "m/s", "{:+.4f}"),
             ("f10", "f<sub>10</sub>", "N", "{:+.3f}"),
             ("p10", "p<sub>10</sub>", "W", "{:+.4f}"),
             ("f21y", "f<sub>21y</sub>", "N", "{:+.3f}"),
             ("f21z", "f<sub>21z</sub>", "N", "{:+.3f}"))
_FORCE_NAMES = ("f10", "p10", "f21y", "f21z")


def format_time(value, fmt=".2f"):
    """``value`` formatted as a time in s, or as given when it is not a number.

    Errors raised outside prp3lib may carry any ``time``; a message about them
    must not fail in turn.

    Examples
    --------
    >>> format_time(2.954), format_time(1.0, ".3g"), format_time("soon")
    ('2.95', '1', 'soon')
    """
    try:
        return format(float(value), fmt)
    except (TypeError, ValueError, OverflowError):
        return str(value)


def first_non_finite(dyn, names=_FORCE_NAMES):
    """``(name, sample, leg index)`` of the first non-finite value among ``dyn``'s outputs, or None.

    Used by the widgets to refuse, with a message, a robot whose forces
    overflow (a mass of 1e308 kg, say) rather than to show ``inf``.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> first_non_finite(SimpleNamespace(f10=np.array([[1.0, 2.0, 3.0], [1.0, np.inf, 3.0]])), ["f10"])
    ('f10', 1, 1)
    """
    for name in names:
        bad = ~np.isfinite(np.asarray(getattr(dyn, name), dtype=float))
        if bad.any():
            k, i = np.argwhere(bad)[0]
            return name, int(k), int(i)
    return None

def real(value):
    """``value`` as a finite float, or None if it is not a finite real number (booleans refused)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        return None
    try:
        v = float(value)
    except OverflowError:          # an int beyond the float range
        return None
    return v if math.isfinite(v) else None


def describe(err, *, short=False):
    """A readable sentence for a :class:`~prp3lib.errors.PRP3Error`: which leg, why, and when.

    Parameters
    ----------
    err : PRP3Error
    short : bool
        One line for the figure (kind, leg, time) instead of the full reason.

    Examples
    --------
    >>> from prp3lib.errors import WorkspaceError
    >>> err = WorkspaceError("leg B: slider leaves its base edge at t = 1.38 s (sample 138): "
    ...                      "lam10 = -0.1749 m, stroke [-0.1732, 0.3464] m", leg="B", time=1.38, index=138)
    >>> describe(err)
    'Workspace exit, leg B: slider leaves its base edge at t = 1.38 s (sample 138): lam10 = -0.1749 m, stroke [-0.1732, 0.3464] m.'
    >>> describe(err, short=True)
    'Workspace exit, leg B: slider leaves its base edge at t = 1.38 s'
    """
    text = str(err).strip().rstrip(".")
    when = f" at t = {format_time(err.time)} s" if getattr(err, "time", None) is not None else ""
    if isinstance(err, SingularityError):
        kind = getattr(err, "kind", None) or "singular configuration"
        who = f"leg {err.leg}" if err.leg else "all legs"
        head = f"{kind[0].upper()}{kind[1:]} singularity ({who})"
        if short:
            return head + when
        prefix = f"{kind} singularity".lower()
        if text.lower().startswith(prefix):
            text = text[len(prefix):].lstrip(" :")
        return f"{head} {text}."
    if isinstance(err, WorkspaceError):
        if short:
            reason = text.split(" at t =")[0].split(" at sample")[0]
            if err.leg and not reason.startswith("leg"):
                reason = f"leg {err.leg}: {reason}"
            return f"Workspace exit, {reason}{when}"
        return f"Workspace exit, {text}."
    who = f"leg {err.leg}: " if getattr(err, "leg", None) else ""
    if short:
        return f"{type(err).__name__}, {who}{text[:60]}"
    return f"{type(err).__name__}, {who}{text}."

class Solution:
    """What one parameter set gives: the motion, its valid part and its failure, if any."""

    __slots__ = ("robot", "traj", "t", "q", "kin", "dyn", "n_valid", "error", "later", "invalid")

    def __init__(self):
        self.robot = self.traj = self.t = self.q = self.kin = self.dyn = None
        self.later = []         # failures further along the motion
        self.n_valid = 0
        self.error = None       # the first PRP3Error along the motion
        self.invalid = None     # message of a ValueError/TypeError from Robot or the trajectory


def solve(base_robot, p, n):
    """Robot, motion, kinematics and dynamics for the parameters ``p`` (errors caught).

    ``base_robot`` gives the geometry and gravity, ``p`` the masses, inertias and
    motion (the keys of ``DEFAULTS``), ``n`` the number of time samples.

    A :class:`~prp3lib.errors.PRP3Error` along the motion (a singularity,
    a stroke) is kept in ``error`` with the valid part before it; a robot
    or a motion that is not valid, or forces that are not finite, set
    ``invalid`` (the reason, a phrase).
    """
    sol = Solution()
    try:
        sol.robot = base_robot.replace(**{k: p[k] for k in ROBOT_KEYS})
    except (ValueError, TypeError, ArithmeticError) as exc:
        sol.invalid = f"the robot is not valid ({_phrase(exc)})"
        return sol
    try:
        traj = LAWS[p["law"]](x_amp=p["x_amp"], y_amp=p["y_amp"], phi_amp=p["phi_amp"],
                              duration=p["duration"])
        t = np.linspace(0.0, traj.duration, n)
        q = traj.evaluate(t)[0]
        if not (np.isfinite(t).all() and t[-1] > 0.0 and np.isfinite(q).all()):
            raise ValueError("its time samples or poses are not finite")
    except (ValueError, TypeError, ArithmeticError) as exc:
        sol.invalid = f"the motion is not valid ({_phrase(exc)})"
        return sol
    sol.traj, sol.t, sol.q = traj, t, q
    try:
        try:
            sol.kin = inverse_kinematics(sol.robot, traj, t)
        except PRP3Error as exc:
            sol.error, sol.kin, sol.later = _first_failure(sol.robot, traj, t, exc)
        sol.n_valid = sol.kin.t.shape[0] if sol.kin is not None else 0
        if sol.kin is not None:
            sol.dyn = inverse_dynamics(sol.robot, traj, sol.kin.t, kin=sol.kin)
            bad = first_non_finite(sol.dyn)
            if bad is not None:
                name, k, i = bad
                raise ArithmeticError(f"{name} of leg {LEGS[i]} at t = {format_time(sol.kin.t[k])} s")
    except ArithmeticError as exc:
        sol.invalid = f"the forces are not finite ({exc})"
    except (PRP3Error, ValueError, TypeError) as exc:
        sol.invalid = f"the dynamics cannot be computed ({_phrase(exc)})"
    return sol


def _first_failure(robot, traj, t, err):
    """The earliest failure, the kinematics before it, and the later failures.

    The library reports the earliest sample at which any check fails, and
    keeps the failures at later samples in ``err.later``; the samples
    before the reported one are solved again for the curves up to it.

    Returns
    -------
    err : PRP3Error
        The earliest failure.
    kin : Kinematics or None
        The kinematics of the samples before it (None if there is none).
    later : list of PRP3Error
        The failures further along the motion.
    """
    later = list(getattr(err, "later", ()) or ())
    k = err.index if err.index is not None else 0
    if k <= 0:
        return err, None, later
    try:
        return err, inverse_kinematics(robot, traj, t[:k]), later
    except PRP3Error:                # cannot happen: the samples before the earliest pass
        return err, None, later


def solution_messages(sol):
    """``(message, short)``: what a solution meets, in full and in one line per item for the figure."""
    msgs, short = [], []
    if sol.invalid:                  # only at construction: later, invalid values are refused
        msgs.append(f"Invalid parameters: {sol.invalid}.")
        short.append(msgs[-1])
    if sol.error is not None:
        msgs.append(describe(sol.error))
        short.append(describe(sol.error, short=True))
        if sol.later:
            msgs.append("Further along: " + "; ".join(
                _lower_first(describe(e, short=True)) for e in sorted(sol.later, key=_index)) + ".")
        msgs.append("The path and the curves stop there (red marks).")
    return " ".join(msgs), " ".join(short)


def readouts_at(sol, requested_t):
    """``(index, readouts)`` at the time cursor: the sample shown (None if none) and the numbers there.

    The cursor snaps to the nearest time sample, and to the last valid one when it
    is past a failure (``readouts["note"]`` says so); NaN where a number is undefined.
    """
    nan3 = np.full(3, np.nan)
    ro = {"t": float("nan"), "index": None, "requested_t": requested_t, "note": ""}
    for key, *_ in READOUTS:
        ro[key] = nan3.copy()
    if sol.t is None:
        return None, ro
    try:
        t_req = float(requested_t)
    except (TypeError, ValueError):
        t_req = 0.0
    if not math.isfinite(t_req):
        t_req = 0.0
    n = sol.t.shape[0]
    k = int(round(min(max(t_req, 0.0), sol.t[-1]) / sol.t[-1] * (n - 1)))
    if sol.n_valid == 0:
        return None, ro
    shown = min(k, sol.n_valid - 1)
    if shown < k:
        ro["note"] = (f"The cursor (t = {sol.t[k]:.2f} s) is past the failure; "
                      f"showing the last valid sample.")
    tk = float(sol.t[shown])
    ro["t"], ro["index"] = tk, shown
    ro["lam10"] = sol.kin.lam10[shown].copy()
    ro["v10"] = sol.kin.v10[shown].copy()
    if sol.dyn is not None:
        for key in ("f10", "p10", "f21y", "f21z"):
            ro[key] = getattr(sol.dyn, key)[shown].copy()
    return shown, ro


def accept(params, current):
    """The usable values among ``params`` (floats, a known law) and a sentence per refused one."""
    values, refused = {}, []
    for name, v in params.items():
        if name == "law":
            if isinstance(v, str) and v in LAWS:
                values[name] = v
            else:
                refused.append(f"Unknown motion law {_show(v)} refused; choose one of "
                               f"{', '.join(map(repr, LAWS))}. Kept law = {current['law']!r}.")
            continue
        x = real(v)
        if x is None:
            refused.append(f"Refused {name} = {_show(v)}: not a finite real number. "
                           f"Kept {assignments([name], current)}.")
        else:
            values[name] = x
    return values, refused


def _show(value):
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def assignments(names, params):
    """``x_amp = 0.1 m, law = 'cosine'``: the named parameters with their values and units."""
    parts = []
    for name in names:
        v = params[name]
        parts.append(f"{name} = {v!r}" if name == "law" else f"{name} = {v:g} {UNITS[name]}")
    return ", ".join(parts)


def _phrase(exc):
    """An exception's text as a phrase inside a sentence (no final full stop)."""
    return str(exc).strip().rstrip(".") or type(exc).__name__


def law_name(traj):
    """Short name of a motion law, for titles."""
    for name, cls in LAWS.items():
        if type(traj) is cls:
            return name
    return type(traj).__name__

def _index(err):
    return err.index if err.index is not None else -1


def _lower_first(text):
    return text[:1].lower() + text[1:]
