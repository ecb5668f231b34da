"""newton_euler is held to the main route's contract: same refusals, same error types, blockwise."""

import math

import numpy as np
import pytest

import prp3lib.newton_euler as ne_mod
from prp3lib import (CosineTrajectory, PoseTrajectory, PRP3Error, Robot, inverse_dynamics,
                     inverse_kinematics)
from prp3lib.newton_euler import newton_euler

R = Robot()
T = np.linspace(0.0, 3.0, 301)
TYPE_II_PHI = math.pi / 3 - 1.1e-3     # |sin| = 1.1e-3 passes type I, |det K| = 0.95e-3 does not

REFUSED = {
    "workspace": (CosineTrajectory(x_amp=0.1), T),
    "type I at a sample": (PoseTrajectory([0.0, 0.0, math.pi / 3 + 5e-4]), [0.0, 1.0]),
    "type II only": (PoseTrajectory([0.0, 0.0, TYPE_II_PHI]), [0.0, 1.0]),
    "type I crossed": (CosineTrajectory(phi_amp=0.6), T),
    "two crossings in a step": (CosineTrajectory(phi_amp=np.pi), [0.0, 3.0]),
    "stroke then singularity": (CosineTrajectory(x_amp=0.1, phi_amp=np.pi / 6), T),
}


@pytest.mark.parametrize("name", list(REFUSED))
def test_refuses_what_inverse_dynamics_refuses(name):
    traj, t = REFUSED[name]
    with pytest.raises(PRP3Error) as a:
        inverse_dynamics(R, traj, t)
    with pytest.raises(PRP3Error) as b:
        newton_euler(R, traj, t)
    ea, eb = a.value, b.value
    assert type(ea) is type(eb) and getattr(ea, "kind", None) == getattr(eb, "kind", None)
    assert ea.index == eb.index and ea.leg == eb.leg
    assert ea.value == pytest.approx(eb.value, rel=1e-6, abs=1e-12)


@pytest.mark.parametrize("args, what", [((None, CosineTrajectory(), T), "robot must be a prp3lib.Robot"),
                                        ((R, None, T), "has no evaluate"),
                                        ((R, CosineTrajectory(), None), "t must be"),
                                        ((R, CosineTrajectory(), "abc"), "t must be")])
def test_none_and_malformed_inputs(args, what):
    with pytest.raises(TypeError, match=what):
        newton_euler(*args)


@pytest.mark.parametrize("kin", [object(), {}, [1, 2, 3]])
def test_kin_that_is_no_kinematics(kin):
    with pytest.raises(TypeError, match="kin must be a Kinematics, a LegKinematics"):
        newton_euler(R, CosineTrajectory(), T, kin=kin)


def test_a_kinematics_is_checked_against_the_motion():
    kin = inverse_kinematics(R, CosineTrajectory(y_amp=0.02), T)
    with pytest.raises(ValueError, match="another motion"):
        newton_euler(R, CosineTrajectory(y_amp=0.025), T, kin=kin)


@pytest.mark.parametrize("block", [1, 7, 64])
def test_blocks_change_nothing(block, monkeypatch):
    traj = CosineTrajectory(x_amp=0.01, y_amp=0.025, phi_amp=0.2)
    ref = newton_euler(R, traj, T)
    monkeypatch.setattr(ne_mod, "BLOCK", block)
    res = newton_euler(R, traj, T)
    for name in ("f10", "p10", "f21y", "f21z", "n10", "m10", "f32", "m32", "residual"):
        np.testing.assert_array_equal(getattr(res, name), getattr(ref, name), err_msg=name)
    for name in ("lam10", "v10", "gamma10", "lam32", "v32", "gamma32", "A1", "d"):
        np.testing.assert_array_equal(getattr(res.kin, name), getattr(ref.kin, name), err_msg=name)
