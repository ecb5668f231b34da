"""Answer checkers of the student kit: ``prp3lib.exercises`` without the reference answers.

This module is the kit's ``prp3lib/exercises/__init__.py`` (written by tools/kit.py);
the book's own ``__init__.py`` is shipped beside it as ``_core.py`` (the shared
machinery: :class:`Feedback`, the parsing of an answer and of a seed) and the
chapters' checker modules, which compute the reference answers, are left out.

What the kit knows of an answer (``kit_answers.json``, written for one seed):
for each element of each answer, the decade ``e`` of a grid step ``10**e``
(the power of ten at or below half the tolerance) and the salted, slow hashes
(PBKDF2-SHA256, truncated to 64 bits) of every grid point ``k`` with
``|k 10**e - reference| <= tolerance``. An answer is accepted when, element by
element, the hash of ``round(answer / 10**e)`` is in that set: the accepted
region holds every answer within 3/4 of the tolerance and none beyond 5/4 of it
(half a grid step either way). The usual
mistakes, the sign and the unit slips are judged the same way.

Honest limits: the data give away the order of magnitude of each answer (the
decade of its grid), and an answer can be brute-forced, by hashing every
grid point of that decade (a few thousand points, about a minute of CPU) or by calling
:func:`check` in a loop; integer or otherwise low-entropy answers (a count of
degrees of freedom) fall at once. The hashes keep answers out of sight; they
do not make them secret. Per-student numbers (``make student SEED=N``) make a
copied answer useless.
"""
from __future__ import annotations

import hashlib
import json
import math
from importlib import resources

import numpy as np

from ._core import _UNIT_SLIPS, Feedback, _as_numbers, _parse_seed

__all__ = ["Feedback", "check", "exercises", "values", "substitutions", "set_seed", "get_seed"]

_DATA = json.loads(resources.files(__name__).joinpath("kit_answers.json").read_text())
_SALT = bytes.fromhex(_DATA["salt"])
_SEED = _DATA["seed"]


def digest(salt, iterations, label, index, k):
    """The hash of grid point ``k`` of element ``index`` of exercise ``label`` (hex, 64 bits)."""
    return hashlib.pbkdf2_hmac("sha256", f"{label}|{index}|{k}".encode(), salt, iterations)[:8].hex()


def exercises():
    """The labels of the kit's exercises, sorted."""
    return sorted(_DATA["exercises"])


def get_seed():
    """The seed this kit was built for (None: the book's numbers)."""
    return _SEED


def set_seed(seed):
    """Accept the kit's own seed; any other seed needs another kit (ValueError)."""
    seed = _parse_seed(seed)
    if seed != _DATA["seed"]:
        raise ValueError(f"this kit was built for seed {_DATA['seed']}, not {seed}: ask for the kit of your seed")


def values(label, seed=None):
    """The parameter values of exercise ``label`` in this kit."""
    if seed is not None:
        set_seed(seed)
    if label not in _DATA["exercises"]:
        raise KeyError(f"No exercise {label!r}.")
    return dict(_DATA["values"].get(label, {}))


def substitutions(seed=None):
    """The statements' substitutions of this kit's numbers."""
    if seed is not None:
        set_seed(seed)
    return dict(_DATA["substitutions"])


def _codes(label, entry, a):
    out = []
    for i, (x, e) in enumerate(zip(a.ravel(), entry["exp"])):
        q = x / 10.0 ** e
        out.append(digest(_SALT, _DATA["iterations"], label, i, int(round(q))) if math.isfinite(q) else "")
    return out


def _within(codes, sets):
    return all(c in s for c, s in zip(codes, sets))


def check(label, answer) -> Feedback:
    """Check an answer; never raises, it says what is wrong instead (as the book's ``check``)."""
    entry = _DATA["exercises"].get(label) if isinstance(label, str) else None
    if entry is None:
        return Feedback(False, f"No exercise {label!r}. The labels are the ex-... names of the statements.")
    if entry["kind"] == "written":
        return Feedback(None, f"Written answer ({label}): it is graded by your instructor.")
    a, why = _as_numbers(answer)
    if why:
        return Feedback(False, why)
    size = int(np.prod(entry["shape"]))
    if a.size != size:
        want = "one number" if size == 1 else f"{size} numbers (shape {tuple(entry['shape'])})"
        return Feedback(False, f"Expected {want}, got {a.size}.")
    unit = f" {entry['unit']}" if entry["unit"] else " SI units"
    tail = f" {entry['hint']}" if entry["hint"] else ""
    ref = [set(s) for s in entry["ref"]]
    codes = _codes(label, entry, a)
    if _within(codes, ref):
        return Feedback(True, f"Within {entry['rule']}.")
    for mistake in entry["mistakes"]:
        if _within(codes, [set(s) for s in mistake["sets"]]):
            return Feedback(False, mistake["hint"])
    if entry["nonzero"] and _within(_codes(label, entry, -a), ref):
        return Feedback(False, "Check the sign (the direction convention)." + tail)
    if entry["abs"] and _within(_codes(label, entry, np.abs(a)), [set(s) for s in entry["abs"]]):
        return Feedback(False, "The sizes are right but some signs are not (the direction convention)." + tail)
    if entry["nonzero"]:
        for factor, name in _UNIT_SLIPS:
            if _within(_codes(label, entry, a / factor), ref):
                return Feedback(False, f"Looks like a unit slip ({name}): answer in{unit}." + tail)
    return Feedback(False, f"Not within {entry['rule']}; answer in{unit}.{tail}")
