"""The engine reads one way: each stage once, in the paper's order, run by both forms."""

import ast
import math
import pathlib

import numpy as np

import prp3lib
import prp3lib.engine.stages as S
from prp3lib import CosineTrajectory, Robot, inverse_dynamics, inverse_kinematics
from prp3lib.engine import block, one_state

SRC = pathlib.Path(prp3lib.__file__).parent

#: The stages in the paper's order: eq. (10), (14), (15)-(16), (17), (19)-(25).
ORDER = ["trig", "leg_position", "leg_velocity", "leg_acceleration", "lever", "cofactor",
         "determinant", "platform_wrench", "gains", "edge_moment", "virtual_collar",
         "joint_forces", "collar_a", "actuator_force"]


def _spy(monkeypatch, calls):
    for name in ORDER:
        fn = getattr(S, name)
        monkeypatch.setattr(S, name, lambda *a, _fn=fn, _n=name: (calls.append(_n), _fn(*a))[1])


def test_the_block_form_runs_each_stage_once_a_block_in_order(monkeypatch):
    calls = []
    ref = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 11))
    _spy(monkeypatch, calls)
    dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 11))
    stages = [c for c in calls if c != "cramer"]
    assert stages == ORDER
    np.testing.assert_array_equal(dyn.f10, ref.f10)
    calls.clear()
    monkeypatch.setattr(block, "BLOCK", 4)                   # three blocks: the same order in each
    dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 11))
    assert calls == ORDER * 3
    np.testing.assert_array_equal(dyn.f10, ref.f10)
    calls.clear()
    inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 3))
    assert calls == ORDER[:7]


def test_the_single_state_form_is_the_stages_inlined():
    # the compiled drivers call nothing but math.cos and math.sin: every operation comes from
    # a stage's body, and changing a stage changes the single-state form with it
    one = one_state(Robot(l0=0.31))
    for fn in (one._pose, one._dynamics, one._model):
        tree = ast.parse(fn.source)
        called = {ast.unparse(n.func) for n in ast.walk(tree) if isinstance(n, ast.Call)}
        assert called <= {"math.cos", "math.sin"}, called
    # the single-state form agrees with the block form to rounding
    q, qd, qdd = (0.01, -0.02, 0.3), (0.1, 0.2, -0.4), (1.0, -2.0, 3.0)
    buf, out, _ = block.solve(one.robot, *(np.array(v)[:, None] for v in (q, qd, qdd)), True)
    f = one.forces(q, qd, qdd)
    assert max(abs(a - b) for a, b in zip(f, out[0, :, 0])) < 1e-12 * max(map(abs, f))


def _imports(path):
    tree = ast.parse(path.read_text())
    return {(n.module or "") for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level}


def test_the_engine_imports_only_the_layer_below():
    assert _imports(SRC / "engine" / "stages.py") == set()
    for f in ("block.py", "state.py", "inline.py"):
        mods = _imports(SRC / "engine" / f)
        assert mods <= {"", "robot", "errors", "stages", "block", "inline"}, (f, mods)
    assert not (SRC / "_kernel.py").exists()
    for mod in ("geometry", "velocities", "accelerations", "kinematics", "virtual_work", "dynamics"):
        text = (SRC / f"{mod}.py").read_text()
        for old in ("_OneState", "_solve_ab", "broadcast_to(phi[:, None]", "broadcast_to(w[:, None]",
                    "broadcast_to(e[:, None]", "__wrapped__", "with_forces=True", "for b in blocks(",
                    "_kernel"):
            assert old not in text, (mod, old)


def test_no_module_imports_a_private_name_of_another():
    # (the one exception: checks takes the trajectory module's test of real arrays)
    for path in SRC.rglob("*.py"):
        if path.name in ("checks.py", "plot_control.py"):
            continue
        tree = ast.parse(path.read_text())
        for n in ast.walk(tree):
            if isinstance(n, ast.ImportFrom) and n.level:
                for a in n.names:
                    assert not (a.name.startswith("_") and a.name != "__version__"), (path, a.name)
    assert math.isfinite(1.0)
