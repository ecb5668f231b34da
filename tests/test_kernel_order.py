"""The default route reads one way: one pass through the stages of prp3lib._kernel, in the paper's order (issue 7, item 5)."""

import ast
import pathlib

import numpy as np

import prp3lib._kernel as K
from prp3lib import CosineTrajectory, Robot, inverse_dynamics, inverse_kinematics

SRC = pathlib.Path(K.__file__).parent


def test_one_pass_through_the_stages_in_order(monkeypatch):
    calls = []
    for name in ("trig", "positions", "velocities", "accelerations", "cofactors"):
        fn = getattr(K, name)
        monkeypatch.setattr(K, name, lambda *a, _fn=fn, _n=name, **k: (calls.append(_n), _fn(*a, **k))[1])
    block = K.Forces.block
    monkeypatch.setattr(K.Forces, "block", lambda self, *a: (calls.append("forces"), block(self, *a))[1])
    ref = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 11))
    assert calls == ["trig", "positions", "velocities", "accelerations", "cofactors", "forces"]
    calls.clear()
    monkeypatch.setattr(K, "BLOCK", 4)                      # three blocks: the same order in each
    dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 11))
    assert calls == ["trig"] + ["positions", "velocities", "accelerations", "cofactors", "forces"] * 3
    np.testing.assert_array_equal(dyn.f10, ref.f10)
    calls.clear()
    inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 3))
    assert calls == ["trig", "positions", "velocities", "accelerations", "cofactors"]


def _imports(path):
    tree = ast.parse(path.read_text())
    return {(n.module or "") for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level}


def test_the_kernel_imports_only_the_robot_and_the_stage_modules_no_block_helpers():
    assert _imports(SRC / "_kernel.py") == {"robot"}
    for mod in ("geometry", "velocities", "accelerations", "kinematics", "virtual_work"):
        text = (SRC / f"{mod}.py").read_text()
        for old in ("_geometry_block", "_velocity_block", "_acceleration_block", "_lever_block",
                    "_cofactor_block", "class _PlanarForces", "class _Block"):
            assert old not in text, (mod, old)
