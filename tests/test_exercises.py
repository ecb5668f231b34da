"""The checker of prp3lib.exercises: acceptance rule, malformed answers, hints, seeds.

A fixture registers throw-away exercises (removed after each test), so that
the shipped registry holds no fake exercise. The expected values here are
written by hand, never taken from the checker.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from prp3lib.errors import PRP3Error

from prp3lib import exercises as ex_pkg
from prp3lib.exercises import (Exercise, Param, check, exercises, get, get_seed, reference, register,
                               set_seed, substitutions, values)

SCALAR = 40.3546          # an "exact" answer whose 3 s.f. rounding is 40.4
ARRAY = np.array([31.8612, -8.49613, -23.3651, 0.0012345])


def _round3(x):
    x = np.asarray(x, dtype=float)
    return np.array([float(f"{v:.3g}") for v in x.ravel()]).reshape(x.shape)


@pytest.fixture
def demo():
    """Register demo exercises for one test, remove them after."""
    made = [
        Exercise("zz-scalar", lambda: SCALAR, unit="N", hint="Sum the forces.",
                 mistakes=[(lambda: SCALAR / 2, "You halved it.")]),
        Exercise("zz-array", lambda: ARRAY, unit="N"),
        Exercise("zz-param", lambda m, t: m * 9.81 * t, unit="N s",
                 params={"m": Param(1.0, 5.0, 2.0, 0.5), "t": Param(1, 9, 3, 1)},
                 mistakes=[(lambda m, t: m * t, "You forgot g.")]),
        Exercise("zz-quantised", lambda: -0.0375, unit="m", resolution=0.0025),
        Exercise("zz-written", None, kind="written"),
        Exercise("zz-zero", lambda: np.array([0.0, 2.0e-17]), unit="m", atol=1e-6),
    ]
    ex_pkg._load_all()
    for ex in made:
        register(ex)
    old = ex_pkg._SEED
    yield {ex.label: ex for ex in made}
    for ex in made:
        ex_pkg._REGISTRY.pop(ex.label)
    ex_pkg._SEED = old


def test_the_shipped_registry_holds_no_demo_exercise():
    assert not [label for label in exercises() if label.startswith("zz-")]


# ---------------------------------------------------------------- the acceptance rule
def test_three_significant_figures_accepted_three_percent_off_refused(demo):
    assert check("zz-scalar", 40.4).ok and check("zz-scalar", 40.35).ok
    assert check("zz-scalar", SCALAR).ok
    assert not check("zz-scalar", SCALAR * 1.03).ok
    assert not check("zz-scalar", SCALAR * 0.97).ok
    assert not check("zz-scalar", 41.0).ok


def test_arrays_per_element_with_a_floor_for_small_components(demo):
    assert check("zz-array", [31.86, -8.496, -23.37, 0.001]).ok        # the rounding
    assert check("zz-array", _round3(ARRAY)).ok
    assert check("zz-array", [31.9, -8.50, -23.4, 0.0]).ok               # 0.00123 -> 0 at this scale
    for k in range(4):
        wrong = ARRAY.copy()
        wrong[k] *= 1.03
        assert not check("zz-array", wrong).ok or k == 3, k             # the near-zero one is floored
    assert not check("zz-array", ARRAY + np.array([0, 0.3, 0, 0])).ok   # 3.5 % off on one element
    assert not check("zz-array", ARRAY[:3]).ok
    assert "4 numbers" in check("zz-array", ARRAY[:3]).message
    assert check("zz-array", ARRAY.reshape(2, 2)).ok                     # same size: reshaped


@pytest.mark.parametrize("x", [0.000123456, 1.23456, 987.654, 1.0049e6, 9.9951e-3])
def test_the_rule_at_every_magnitude(x):
    ex = Exercise("zz-rule", lambda: x)
    assert ex.accepts(_round3(x), x)
    assert not ex.accepts(1.03 * x, x) and not ex.accepts(0.97 * x, x)


def test_an_explicit_tolerance_is_used_and_a_wide_one_refused():
    ex = Exercise("zz-rule", lambda: 1.0, rtol=1e-3)
    assert ex.accepts(1.0009, 1.0) and not ex.accepts(1.002, 1.0)
    with pytest.raises(ValueError, match="3 %"):
        Exercise("zz-rule", lambda: 1.0, rtol=0.05)


def test_zero_reference_uses_its_absolute_tolerance(demo):
    assert check("zz-zero", [0.0, 0.0]).ok
    assert not check("zz-zero", [0.0, 1e-3]).ok


def test_a_quantised_answer_refuses_the_next_step(demo):
    assert check("zz-quantised", -0.0375).ok
    assert not check("zz-quantised", -0.0350).ok and not check("zz-quantised", -0.0400).ok
    assert np.all(demo["zz-quantised"].tolerance(-0.0375) < 0.0025 / 2)


# ---------------------------------------------------------------- malformed answers never raise
@pytest.mark.parametrize("answer, words", [
    ("-0.15", "text"), (b"1", "text"), (["1", 2], "text"), (True, "True/False"),
    (np.bool_(False), "True/False"), ([1.0, True, 2.0, 3.0], "True/False"),
    (40.35 + 0j, "complex"), (np.complex128(40.35), "complex"), (np.array([1j, 2, 3, 4]), "complex"),
    (float("nan"), "finite"), (float("inf"), "finite"), ([1, 2, math.inf, 4], "finite"),
    (10 ** 400, "too large"), (-(10 ** 400), "too large"), (None, "No answer"), (..., "No answer"),
    ({"a": 1}, "number"), ([[1, 2], [3]], "shape"), (object(), "number"), (print, "number"),
    ([], "Expected"),
])
def test_malformed_answers_are_refused_with_a_clear_message(demo, answer, words):
    for label in ("zz-scalar", "zz-array"):
        fb = check(label, answer)
        assert fb.ok is False and not fb, (label, answer)
        if not (label == "zz-array" and words == "Expected"):
            assert words in fb.message or (words == "Expected" and "Expected" in fb.message), fb.message


def test_numpy_scalars_and_integers_are_numbers(demo):
    assert check("zz-scalar", np.float32(40.35)).ok
    assert check("zz-array", np.array(ARRAY, dtype=np.float32)).ok
    assert check("zz-array", tuple(ARRAY)).ok


# ---------------------------------------------------------------- hints
def test_known_mistake_sign_and_unit_hints(demo):
    assert check("zz-scalar", SCALAR / 2).message == "You halved it."
    assert "sign" in check("zz-scalar", -SCALAR).message.lower()
    assert "sign" in check("zz-array", -ARRAY).message.lower()                   # whole array flipped
    assert "signs" in check("zz-array", ARRAY * [1, 1, -1, 1]).message          # one component flipped
    assert "unit slip (kN instead of N)" in check("zz-scalar", SCALAR * 1e-3).message
    assert "degrees" not in check("zz-scalar", math.degrees(SCALAR)).message     # a force is no angle
    fb = check("zz-scalar", 12.0)
    assert "Sum the forces." in fb.message and "N" in fb.message
    assert "40.3" not in fb.message and "40.4" not in fb.message                 # never leaks the answer


@pytest.mark.parametrize("label", ["ROBOT-1", " robot-1", "ex-robot-1", "robot1", "robto-1"])
def test_a_mistyped_label_gets_a_did_you_mean(label):
    fb = check(label, 3)
    assert fb.ok is False and "Did you mean 'robot-1'?" in fb.message
    with pytest.raises(KeyError, match="robot-1"):
        get(label)


def test_an_unknown_label_or_a_non_string_label_never_raises():
    assert check("no-such-thing-at-all", 1).ok is False
    assert "No exercise" in check(42, 1).message
    assert check(None, 1).ok is False


def test_written_exercises_are_left_to_the_instructor(demo):
    for answer in (..., "my explanation", None, 3):
        fb = check("zz-written", answer)
        assert fb.ok is None and not fb and "instructor" in fb.message
        assert "Written answer" in fb._repr_html_()
    assert reference("zz-written") is None


def test_feedback_keeps_ok_and_message(demo):
    fb = check("zz-scalar", 40.4)
    assert fb.ok is True and bool(fb) and isinstance(fb.message, str)
    assert repr(fb).startswith("Correct.") and "Correct." in fb._repr_html_()
    assert repr(check("zz-scalar", 1.0)).startswith("Not yet.")


def test_a_failing_reference_is_reported_not_raised(demo):
    register(Exercise("zz-broken", lambda: 1 / 0))
    try:
        fb = check("zz-broken", 1.0)
        assert fb.ok is False and "ZeroDivisionError" in fb.message
    finally:
        ex_pkg._REGISTRY.pop("zz-broken")


# ---------------------------------------------------------------- parameters and seeds
def test_param_grid_format_and_bad_params():
    p = Param(1.0, 5.0, 2.0, 0.5)
    assert p.grid() == [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0]
    assert p.format(2.0) == "2.0" and Param(1, 9, 3, 1).format(3) == "3"
    assert Param(0.01, 0.04, 0.025, 0.005).format(0.025) == "0.025"
    with pytest.raises(ValueError, match="grid"):
        Param(0.0, 1.0, 0.33, 0.1)
    with pytest.raises(ValueError, match="outside"):
        Param(0.0, 1.0, 2.0, 0.5)
    with pytest.raises(ValueError, match="step"):
        Param(0.0, 1.0, 0.5, 0.0)
    with pytest.raises(TypeError):
        Param(0.0, 1.0, math.nan, 0.5)
    with pytest.raises(TypeError, match="Param"):
        Exercise("zz-x", lambda m: m, params={"m": 3.0})


def test_values_defaults_seeds_and_the_global_seed(demo):
    set_seed(None)
    assert values("zz-param") == {"m": 2.0, "t": 3}
    assert values("zz-scalar") == {}
    draws = {tuple(values("zz-param", seed).values()) for seed in range(40)}
    assert len(draws) > 10                                             # seeds give different numbers
    for seed in range(40):
        v = values("zz-param", seed)
        assert v == values("zz-param", seed)                           # reproducible
        assert v["m"] in Param(1.0, 5.0, 2.0, 0.5).grid() and v["t"] in range(1, 10)
    set_seed(5)
    assert get_seed() == 5 and values("zz-param") == values("zz-param", 5)
    set_seed(None)
    assert get_seed() is None
    for bad in (-1, 1.5, "abc", True):
        with pytest.raises(ValueError):
            set_seed(bad)


@pytest.mark.parametrize("seed", [3, 11])
def test_check_and_reference_follow_the_seed(demo, seed):
    v = values("zz-param", seed)
    right = v["m"] * 9.81 * v["t"]                                      # by hand
    set_seed(seed)
    assert check("zz-param", float(f"{right:.3g}")).ok
    assert not check("zz-param", right * 1.03).ok
    assert check("zz-param", v["m"] * v["t"]).message == "You forgot g."
    np.testing.assert_allclose(reference("zz-param", seed), right)
    set_seed(None)
    assert reference("zz-param") == pytest.approx(2.0 * 9.81 * 3)


def test_the_seed_is_read_from_prp3_seed_at_first_use(demo, monkeypatch):
    monkeypatch.setenv("PRP3_SEED", "11")
    ex_pkg._SEED = ex_pkg._UNSET
    assert get_seed() == 11
    monkeypatch.setenv("PRP3_SEED", "not-a-seed")
    ex_pkg._SEED = ex_pkg._UNSET
    with pytest.raises(ValueError, match="PRP3_SEED"):
        get_seed()
    monkeypatch.setenv("PRP3_SEED", "")
    ex_pkg._SEED = ex_pkg._UNSET
    assert get_seed() is None


def test_substitutions_name_and_format(demo):
    subs = substitutions()
    assert subs["zz_param__m"] == "2.0" and subs["zz_param__t"] == "3"
    v = values("zz-param", 3)
    s3 = substitutions(3)
    assert s3["zz_param__m"] == f"{v['m']:.1f}" and s3["zz_param__t"] == f"{v['t']:.0f}"


# ---------------------------------------------------------------- the shipped exercises
def _every_parameter_set(ex):
    """The book's values, every corner of the parameters' box, and 30 students' draws."""
    import itertools
    from prp3lib.exercises import student_values
    names = list(ex.params)
    yield {n: ex.params[n].default for n in names}
    for combo in itertools.product(*((ex.params[n].low, ex.params[n].high) for n in names)):
        yield dict(zip(names, combo))
    for k in range(30):
        yield student_values(ex.label, f"s{k:03d}", "soundness-secret")


@pytest.mark.slow
@pytest.mark.parametrize("label", exercises())
def test_every_shipped_exercise_is_sound(label):
    """At the book's values, the corners of the parameters and 30 students' draws: the reference is finite and accepted, and no
    registered mistake is accepted as right (two quantities that coincide would both pass);
    every exercise has a hint."""
    ex = get(label)
    if ex.kind == "written":
        assert check(label, "anything").ok is None
    else:
        assert ex.hint, label
        for p in _every_parameter_set(ex):
            ref = np.asarray(ex.reference(**p), dtype=float)
            assert np.all(np.isfinite(ref)), label
            assert ex.accepts(ref, ref), label
            for wrong, hint in ex.mistakes:
                try:
                    w = np.asarray(wrong(**p), dtype=float).reshape(ref.shape)
                except PRP3Error:               # a slip out of the workspace: check() skips it too
                    continue
                assert not ex.accepts(w, ref), (label, p, hint)


def test_a_static_substitution_block_in_the_config_matches_the_defaults():
    """While _config.yml carries a static myst_substitutions block, it must be the seed-None numbers,
    and every substitution a statement uses must be defined."""
    import re
    from pathlib import Path
    import yaml
    root = Path(__file__).resolve().parent.parent
    parse = yaml.safe_load((root / "_config.yml").read_text())["parse"]
    static = parse.get("myst_substitutions")
    if static is not None:
        assert "substitution" in parse["myst_enable_extensions"]
        assert {k: str(v) for k, v in static.items()} == substitutions(None)
    used = set()
    for path in sorted((root / "book").glob("[0-9][0-9]-*.md")):
        used |= set(re.findall(r"\{\{\s*([a-z0-9_]+)\s*\}\}", path.read_text()))
    assert used <= set(substitutions(None)), sorted(used - set(substitutions(None)))
    assert len(used) >= 11


def test_unit_slips_are_those_of_the_answer_unit():
    from prp3lib.exercises import Exercise, register, unit_slips
    assert all("kN" not in name for _, name in unit_slips("m"))                   # a length is no force
    assert [f for f, _ in unit_slips("m")] == [1e3, 1e-3]
    assert "radians" in unit_slips("rad")[0][1] and unit_slips("degrees of freedom") == ()
    ex = Exercise("zz-length", lambda: 0.125, unit="m")
    from prp3lib.exercises import _judge  # noqa: F401  (the one rule of check and grade)
    msg = _judge(ex, 125.0, {}).message
    assert "millimetres instead of metres" in msg and "kN" not in msg
    assert "kN" not in _judge(ex, 0.000125, {}).message


def test_a_written_answer_names_no_folded_solution():
    label = next(lb for lb in exercises() if get(lb).kind == "written")
    msg = check(label, "text").message
    assert "folded" not in msg and "model answer" not in msg and "instructor" in msg
