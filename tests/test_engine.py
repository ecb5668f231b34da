"""The engine reads one way: each stage once, in the paper's order, run by both forms."""

import ast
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


def _stage_calls(template):
    """The stages a driver template calls, in order (first calls only)."""
    names = []
    for n in ast.walk(ast.parse(template)):
        if isinstance(n, ast.Call) and isinstance(n.func, ast.Attribute) and \
                isinstance(n.func.value, ast.Name) and n.func.value.id == "S":
            names.append(n.func.attr)
    return list(dict.fromkeys(names))


def test_both_forms_are_written_as_the_stages_in_the_papers_order():
    from prp3lib.engine.state import SHARED, forces_body, pose_body
    blk = block._KIN_TEMPLATE + block._FORCES_TEMPLATE
    assert [n for n in _stage_calls(blk) if n in ORDER] == sorted(
        _stage_calls(blk), key=ORDER.index)
    assert set(_stage_calls(blk)) == set(ORDER)
    F = block.ForceConstants(Robot(), 0.0, 0.0)
    one = pose_body(block.constants(0.3)) + "\n" + "\n".join(
        SHARED + forces_body(F, "", "vx", "vy", "w", "ax", "ay", "eps"))
    assert set(_stage_calls(one)) == set(ORDER)


def test_the_compiled_block_form_is_the_stages_run_on_arrays():
    # the block form compiled from the stages equals the stages themselves called on the
    # whole arrays (the template run as plain Python, nothing compiled), bit for bit,
    # over several blocks and a short last one
    robot = Robot(l0=0.33, m2=0.9)
    t = np.linspace(0.0, 3.0, 23)
    q, qd, qdd = CosineTrajectory(x_amp=0.01, y_amp=0.02, phi_amp=0.3).evaluate(t)
    K = block.constants(robot.l0)
    F = block.ForceConstants(robot, K.e0, K.e1)
    names = ("x", "y", "phi", "vx", "vy", "w", "ax", "ay", "eps")
    inputs = dict(zip(names, [*q, *qd, *qdd]), **{k: getattr(K, k) for k in block._LEGS},
                  **{k: getattr(F, k) for k in block._FORCE})
    ns = block.evaluate(block._KIN_TEMPLATE + block._FORCES_TEMPLATE, **inputs)
    plain = [ns[k] for k in block._KIN_OUT + ("f10", "p10", "f21y", "f21z")]
    for size in (4, 8192):
        old = block.BLOCK
        block.BLOCK = size
        try:
            buf, out, _ = block.solve(robot, q, qd, qdd, True)
        finally:
            block.BLOCK = old
        rows = [buf[0], buf[1], buf[2], buf[3]] + list(buf[4:].reshape(10, 3, -1)) + list(out)
        for a, b in zip(rows, plain):
            np.testing.assert_array_equal(a, b)
    src = block._fused("dynamics").source
    called = {ast.unparse(n.func) for n in ast.walk(ast.parse(src)) if isinstance(n, ast.Call)}
    assert all(c.startswith("np.") for c in called), called
    assert inverse_dynamics(robot, CosineTrajectory(y_amp=0.025), t).f10.shape == (23, 3)
    inverse_kinematics(robot, CosineTrajectory(y_amp=0.025), t)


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
        if path.name == "checks.py":
            continue
        tree = ast.parse(path.read_text())
        for n in ast.walk(tree):
            if isinstance(n, ast.ImportFrom) and n.level:
                for a in n.names:
                    assert not (a.name.startswith("_") and a.name != "__version__"), (path, a.name)
