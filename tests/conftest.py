"""pytest configuration of tests/, and where the shared test helpers live.

The tests are not a package: pytest puts this folder on ``sys.path``, and the test
modules import the helper modules below directly (``from _shared import ...``).
No helper is copied between test modules; one that two modules need goes into one
of these, each named for what it serves (nothing in them is collected as a test):

* ``_shared.py``: hand-written robot data, random robots and states, the hand routes
  of chapters 3-4 (eq. 10, the paper's velocities), the chapters' sources and cells,
  the registration and worked-solution checks of the exercises;
* ``_exercise_checks.py``: the contract every exercise's checker meets, for the
  ``test_exercises_*.py`` modules;
* ``_course.py``: one nbgrader course, its set-up and submissions, for
  ``test_nbgrader.py`` and ``test_grading.py``.

Their ``assert`` statements get pytest's assertion messages (registered here).
"""
import pytest

pytest.register_assert_rewrite("_shared", "_exercise_checks", "_course")


def pytest_collection_modifyitems(config, items):
    """The tests of the one nbgrader course (``_course.COURSE``) run on one xdist worker, one after the other.

    ``make test-coursework`` runs on every core (``--dist loadgroup``): the course's tests
    share its directory and its kernel's user, so they keep to one group.
    """
    import _course
    for item in items:
        if isinstance(item, pytest.Function) and getattr(item.module, "COURSE", None) == _course.COURSE:
            item.add_marker(pytest.mark.xdist_group("nbgrader-course"))
