"""The errors of prp3lib (prp3lib.errors): what they carry, and that one except catches them all."""

import pytest

from prp3lib.errors import PRP3Error, SingularityError, WorkspaceError


def test_an_error_keeps_what_went_wrong():
    other = WorkspaceError("collar B leaves its edge", leg="B")
    err = PRP3Error("slider A out of stroke", leg="A", time=1.25, index=5, value=0.31, limit=(-0.3, 0.3),
                    also=[other])
    assert str(err) == "slider A out of stroke"
    assert (err.leg, err.time, err.index, err.value, err.limit) == ("A", 1.25, 5, 0.31, (-0.3, 0.3))
    assert err.also == (other,) and err.later == ()
    bare = PRP3Error("x")
    assert (bare.leg, bare.time, bare.index, bare.value, bare.limit, bare.also) == (None,) * 5 + ((),)


@pytest.mark.parametrize("kind", ["type I", "type II"])
def test_a_singularity_says_its_kind_and_is_caught_as_a_prp3_error(kind):
    with pytest.raises(PRP3Error) as info:
        raise SingularityError("singular", kind=kind, time=0.5, value=1e-12)
    assert isinstance(info.value, SingularityError) and info.value.kind == kind
    assert (info.value.time, info.value.value) == (0.5, 1e-12)


def test_the_errors_are_exceptions_of_their_own():
    assert issubclass(WorkspaceError, PRP3Error) and issubclass(SingularityError, PRP3Error)
    assert not issubclass(WorkspaceError, SingularityError) and not issubclass(SingularityError, WorkspaceError)
