"""pytest configuration of tests/: the shared helpers of ``_shared.py`` get pytest's assertion messages."""
import pytest

pytest.register_assert_rewrite("_shared")



def pytest_collection_modifyitems(config, items):
    """The tests of the one nbgrader course (``_course.COURSE``) run on one xdist worker, one after the other.

    ``make test-coursework`` runs on every core (``--dist loadgroup``): the course's tests
    share its directory and its kernel's user, so they keep to one group.
    """
    import _course
    for item in items:
        if isinstance(item, pytest.Function) and getattr(item.module, "COURSE", None) == _course.COURSE:
            item.add_marker(pytest.mark.xdist_group("nbgrader-course"))
