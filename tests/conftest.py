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
  ``test_nbgrader.py`` and ``test_grading.py``;
* the fixture ``computed_once`` below: data that takes long to compute (a class's
  parameter table), computed by one pytest-xdist worker and read by the others.

Their ``assert`` statements get pytest's assertion messages (registered here).
"""
import fcntl
import json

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


@pytest.fixture(scope="session")
def computed_once(tmp_path_factory, worker_id):
    """``computed_once(name, make)``: ``make()`` (JSON data), computed once for the whole run.

    Under pytest-xdist the first worker to ask computes it and writes it as JSON in the
    run's shared temporary folder (under a lock); the others wait and read that file (a JSON
    round trip keeps every float exactly). Without xdist it is simply ``make()``.
    """
    def get(name, make):
        if worker_id == "master":
            return make()
        path = tmp_path_factory.getbasetemp().parent / f"{name}.json"
        with open(path.with_suffix(".lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if not path.is_file():
                path.write_text(json.dumps(make()))
            return json.loads(path.read_text())
    return get
