"""Answer checkers of the student kit: ``prp3lib.exercises`` without the reference answers.

This module is the kit's ``prp3lib/exercises/__init__.py`` (tools/kit.py stages it
so, and setuptools builds the wheel); the hash is tools/kit_hash.py, shipped as
``_kit_hash.py``; the book's own ``__init__.py`` is shipped beside it as ``_core.py`` (the shared
machinery: :class:`Feedback`, the parsing of an answer and of a seed) and the
chapters' checker modules, which compute the reference answers, are left out.

What the kit knows of an answer (``kit_answers.json``, written for one seed):
for each element of each answer a grid step ``s`` (twice its tolerance) and an
offset ``o`` that puts the reference at the centre of its cell, and, for the
WHOLE answer, ONE hash of the reference's grid point ``(k_1, ..., k_n)``,
``k_i = round((reference_i - o_i) / s_i)``: PBKDF2-HMAC-SHA256
(``hashlib.pbkdf2_hmac``) of the label and the n integers, with a salt of the
exercise's own and many iterations, truncated to 64 bits. An answer is accepted
when the hash of its own grid point is that hash: exactly the answers within the
tolerance of every element, as the book's check (the offsets tell nothing of the
integers k_i). The sign and unit slips are judged with the same hash; the usual
mistakes, and the right sizes with wrong signs, by the hashes of the grid points
of the reference's grid within their tolerance.

Honest limits: the steps give away the order of magnitude of each element, and
an answer can be brute-forced by hashing grid points until one is in the set.
For a one-number answer that is a few thousand hashes, minutes: a one-number
answer cannot be protected by hashing. For an answer of several numbers the
grid points multiply (tests/test_student_kit.py estimates the days for the
weakest of them), unless the elements are related (three equal peaks are one
number). Calling :func:`check` in a loop is as slow as the hashes. Grading never
relies on the kit: it runs on the instructor's side against each student's own
numbers.
"""
from __future__ import annotations

import json
import math
from importlib import resources

import numpy as np

from ._core import Feedback, as_numbers, parse_seed, table_values, unit_slips
from ._kit_hash import digest

__all__ = ["Feedback", "check", "exercises", "values", "numbers_table", "substitutions", "set_seed", "get_seed"]

_DATA = json.loads(resources.files(__name__).joinpath("kit_answers.json").read_text())
_SEED = _DATA["seed"]


def exercises():
    """The labels of the kit's exercises, sorted."""
    return sorted(_DATA["exercises"])


def get_seed():
    """The seed this kit was built for (None: the book's numbers)."""
    return _SEED


def set_seed(seed):
    """Accept the kit's own seed; any other seed needs another kit (ValueError)."""
    seed = parse_seed(seed)
    if seed != _DATA["seed"]:
        raise ValueError(f"this kit was built for seed {_DATA['seed']}, not {seed}: ask for the kit of your seed")


def values(label, seed=None):
    """The parameter values of exercise ``label`` in this kit.

    A kit of the book's numbers (seed None) gives the student's own numbers when
    the course has them (``_core.table_values``: the student of this kernel in
    ``prp3-params.json``), as the book's ``values`` does: the grading kernel of a
    course with personal numbers runs this kit.
    """
    if seed is not None:
        set_seed(seed)
    if label not in _DATA["exercises"]:
        raise KeyError(f"No exercise {label!r}.")
    book = dict(_DATA["values"].get(label, {}))
    if seed is None and _SEED is None and book:
        mine = table_values(label, list(book))
        if mine is not None:
            return mine
    return book


def numbers_table(labels=None, student=None):
    """The statement values of this kernel's student, as Markdown (the set-up cell shows it).

    The kit's counterpart of the book's ``numbers_table``: one line per exercise
    of ``labels`` that has parameters, with the values :func:`values` gives (the
    student's own row of ``prp3-params.json`` when the course has one).
    """
    labels = exercises() if labels is None else list(labels)
    rows = []
    for label in labels:
        if label not in _DATA["exercises"]:
            continue
        book = dict(_DATA["values"].get(label, {}))
        vals = (table_values(label, list(book), student) if student and book else None) or values(label)
        if vals:
            rows.append(f"* **{label}**: " + "; ".join(f"{k} = {v:g}" for k, v in vals.items()))
    if not rows:
        return ""
    return "**The numbers of your exercises:**\n\n" + "\n".join(rows)


def substitutions(seed=None):
    """The statements' substitutions of this kit's numbers."""
    if seed is not None:
        set_seed(seed)
    return dict(_DATA["substitutions"])


def _code(label, entry, a):
    """The hash of the grid point of answer ``a`` ("" if it is off any grid)."""
    ks = []
    for x, s, o in zip(np.ravel(a), entry["step"], entry["offset"]):
        q = (float(x) - o) / s
        if not math.isfinite(q) or abs(q) > 1e15:
            return ""
        ks.append(int(round(q)))
    return digest(bytes.fromhex(entry["salt"]), _DATA["iterations"], label, ks)


def check(label, answer) -> Feedback:
    """Check an answer; never raises, it says what is wrong instead (as the book's ``check``)."""
    entry = _DATA["exercises"].get(label) if isinstance(label, str) else None
    if entry is None:
        return Feedback(False, f"No exercise {label!r}. The labels are the ex-... names of the statements.")
    if entry["kind"] == "written":
        return Feedback(None, f"Written answer ({label}): it is graded by your instructor.")
    a, why = as_numbers(answer)
    if why:
        return Feedback(False, why)
    size = int(np.prod(entry["shape"]))
    if a.size != size:
        want = "one number" if size == 1 else f"{size} numbers (shape {tuple(entry['shape'])})"
        return Feedback(False, f"Expected {want}, got {a.size}.")
    unit = f" {entry['unit']}" if entry["unit"] else " SI units"
    tail = f" {entry['hint']}" if entry["hint"] else ""
    ref = set(entry["ref"])
    code = _code(label, entry, a)
    if code in ref:
        return Feedback(True, f"Within {entry['rule']}.")
    for mistake in entry["mistakes"]:
        if code in set(mistake["set"]):
            return Feedback(False, mistake["hint"])
    if entry["nonzero"] and _code(label, entry, -a) in ref:
        return Feedback(False, "Check the sign (the direction convention)." + tail)
    if entry["abs"] and _code(label, entry, np.abs(a)) in set(entry["abs"]):
        return Feedback(False, "The sizes are right but some signs are not (the direction convention)." + tail)
    if entry["nonzero"]:
        for factor, name in unit_slips(entry["unit"]):
            if _code(label, entry, a / factor) in ref:
                return Feedback(False, f"Looks like a unit slip ({name}): answer in{unit}." + tail)
    return Feedback(False, f"Not within {entry['rule']}; answer in{unit}.{tail}")
