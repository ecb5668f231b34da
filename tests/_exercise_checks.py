"""The contract every exercise's checker must meet, for the tests/test_exercises_*.py modules.

A test module gives, for each numeric exercise, a *hand* function of the
exercise's parameters that computes the right answer by hand or by an
independent route (never the checker's reference function). The contract:

* the hand value, rounded to three significant figures, is accepted;
* 3 % above and 3 % below it are refused;
* each registered mistake, evaluated at the same parameters, gets its own hint;
* the reference agrees with the hand value (so the hand route tests it);
* all this at the default numbers and, for a parameterised exercise, at two seeds.
"""

import numpy as np

from prp3lib import exercises as ex_pkg
from prp3lib.exercises import check, get, reference, set_seed, values

SEEDS = (3, 11)


def round3(x):
    x = np.asarray(x, dtype=float)
    return np.array([float(f"{v:.3g}") for v in x.ravel()]).reshape(x.shape)


def seeds_of(label):
    """None (the book's numbers), plus two seeds if the exercise has parameters."""
    return (None, *SEEDS) if get(label).params else (None,)


def assert_contract(label, hand, rtol=1e-6, atol=1e-12):
    ex = get(label)
    assert ex.kind == "numeric" and ex.hint, label
    try:
        for seed in seeds_of(label):
            set_seed(seed)
            p = values(label)
            right = np.asarray(hand(**p), dtype=float)
            np.testing.assert_allclose(reference(label), right.reshape(reference(label).shape),
                                       rtol=rtol, atol=atol, err_msg=f"{label} seed {seed}")
            fb = check(label, round3(right))
            assert fb.ok, (label, seed, fb.message)
            for factor in (1.03, 0.97):
                fb = check(label, right * factor)
                assert fb.ok is False, (label, seed, factor)
            for wrong, why in ex.mistakes:
                fb = check(label, wrong(**p))
                assert fb.ok is False and fb.message == why, (label, seed, why, fb.message)
    finally:
        set_seed(None)


def assert_written(label):
    ex = get(label)
    assert ex.kind == "written"
    for answer in (..., "my answer", None):
        fb = check(label, answer)
        assert fb.ok is None and "instructor" in fb.message


def assert_chapter_mix(prefix, pencil, study, written):
    """A chapter's exercises: at least one of each kind, and one parameterised exercise."""
    labels = [lab for lab in ex_pkg.exercises() if lab.rsplit("-", 1)[0] == prefix]
    assert set(pencil) | set(study) | set(written) <= set(labels)
    assert pencil and study and written, prefix
    assert all(get(lab).kind == "written" for lab in written)
    assert any(get(lab).params for lab in labels), f"{prefix}: no parameterised exercise"
