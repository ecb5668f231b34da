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


#: The wall time of each coursework test (s, the ``--durations`` of one run of ``make test-coursework``
#: on a loaded 2-core machine), by which the tests are dealt to the xdist workers; a test not named
#: here counts one second.
COURSEWORK_SECONDS = {
    "test_grading.py::test_cheats_earn_nothing": 500, "test_nbgrader.py::test_round_trip": 300,
    "test_hub.py::test_a_class_on_a_hub": 700, "test_hub.py::test_an_exam_has_numbers_of_its_own": 590,
    "test_licence_and_binder.py::test_binder_and_the_install_cell_in_a_fresh_venv": 600,
    "test_student_kit.py::test_the_kit_works_alone_in_a_fresh_venv": 450,
    "test_student_site.py::test_no_accepted_answer_in_the_student_pages": 110,
    "test_student_site.py::test_no_reference_answer_in_the_student_edition": 90,
    "test_launch.py::test_unset_url_no_button_one_notice": 95, "test_launch.py::test_reader_site_links": 90,
    "test_launch.py::test_student_site_links": 70,
}


def pytest_collection_modifyitems(config, items):
    """The coursework tests dealt to the xdist workers in groups of about equal time.

    ``make test-coursework`` runs on every core (``--dist loadgroup``). The tests of the one
    nbgrader course (``_course.COURSE``) share its directory and its kernel's user: they keep to
    one group, one after the other. The others (and that pair) go, longest first, each to the
    group of least time so far (``COURSEWORK_SECONDS``), one group per worker: xdist's own
    scheduler queues two or three tests ahead on each worker, and so could put the longest tests
    on one of them.
    """
    import os

    import _course
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "0") or 0)
    units = {}
    for item in items:
        if not isinstance(item, pytest.Function):
            continue
        if getattr(item.module, "COURSE", None) == _course.COURSE:
            units.setdefault("nbgrader-course", []).append(item)
        elif workers > 1 and item.get_closest_marker("coursework"):
            units.setdefault(item.nodeid, []).append(item)
    if workers <= 1:
        for item in units.get("nbgrader-course", []):
            item.add_marker(pytest.mark.xdist_group("nbgrader-course"))
        return
    cost = {unit: sum(COURSEWORK_SECONDS.get(i.nodeid.split("/")[-1], 1) for i in its) for unit, its in units.items()}
    load = [0.0] * workers
    for unit in sorted(units, key=lambda u: (-cost[u], u)):
        k = load.index(min(load))
        load[k] += cost[unit]
        for item in units[unit]:
            item.add_marker(pytest.mark.xdist_group(f"coursework-{k + 1}"))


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
