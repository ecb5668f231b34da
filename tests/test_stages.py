"""tools.stages: the table of ``make test``'s stages."""
import os
import subprocess
import sys

import pytest

from tools import stages


def write(folder, name, text):
    (folder / name).write_text(text)


def test_the_table_orders_by_start_and_names_failed_and_missing_stages(tmp_path):
    write(tmp_path, ".start", "1000.0")
    write(tmp_path, "unit", "1010.0 1100.5 0")
    write(tmp_path, "nbval", "1001.0 1050.0 0")
    write(tmp_path, "book", "1050.0 1140.0 2")
    rows = stages.read_stages(tmp_path, ["stage-unit", "stage-nbval", "stage-book", "stage-browser"])
    lines = stages.table(rows, 1000.0)
    assert [line.split()[0] for line in lines[1:5]] == ["nbval", "unit", "book", "browser"]
    assert lines[1].split()[1:] == ["1s", "49s", "passed"]
    assert lines[2].split()[1:3] == ["10s", "90s"]  # 90.5 s rounds to 90
    assert "FAILED (exit 2)" in lines[3]
    assert "not run" in lines[4]
    assert lines[-1] == "wall time: 140 s"


def test_a_garbled_stage_file_is_named(tmp_path):
    write(tmp_path, "unit", "soon")
    with pytest.raises(ValueError, match="unit"):
        stages.read_stages(tmp_path, ["unit"])


def test_main_prints_the_table_from_the_start_file(tmp_path, capsys):
    write(tmp_path, ".start", "0")
    write(tmp_path, "unit", "5 65 0")
    assert stages.main([str(tmp_path), "stage-unit"]) == 0
    out = capsys.readouterr().out
    assert "unit" in out and "60s" in out and "wall time: 65 s" in out


GROUPED = '''
import os, pytest

@pytest.mark.xdist_group("one-course")
@pytest.mark.parametrize("i", range(6))
def test_in_the_group(i):
    with open(os.path.join(os.environ["WORKERS_OUT"], str(i)), "w") as out:
        out.write(os.environ["PYTEST_XDIST_WORKER"])
'''


@pytest.mark.slow
def test_loadgroup_keeps_a_group_on_one_worker(tmp_path):
    """The coursework stage's ``--dist loadgroup`` keeps the one nbgrader course's tests together.

    pytest-xdist 3.8.0 under pytest 9.2 spread a group over the workers as if unmarked.
    """
    (tmp_path / "test_grouped.py").write_text(GROUPED)
    (tmp_path / "pytest.ini").write_text("[pytest]\n")
    (tmp_path / "workers").mkdir()
    env = {**os.environ, "WORKERS_OUT": str(tmp_path / "workers")}
    run = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-n", "2",
                          "--dist", "loadgroup", "test_grouped.py"],
                         cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    workers = {p.read_text() for p in (tmp_path / "workers").iterdir()}
    assert len(list((tmp_path / "workers").iterdir())) == 6
    assert len(workers) == 1, f"the group ran on {sorted(workers)}"
