"""A Kinematics handed to inverse_dynamics or newton_euler is checked, never trusted."""

import numpy as np
import pytest

from prp3lib import (CosineTrajectory, Dynamics, PoseTrajectory, Robot, SingularityError,
                     inverse_dynamics, inverse_kinematics)
from prp3lib.newton_euler import newton_euler

R = Robot()
T = np.linspace(0.0, 3.0, 31)


def test_kin_of_another_motion_is_refused():
    kin = inverse_kinematics(R, CosineTrajectory(y_amp=0.025), T)
    other = CosineTrajectory(x_amp=-0.02, phi_amp=-np.pi / 12)
    # the premise: the forces of the two motions differ by newtons
    assert np.abs(inverse_dynamics(R, other, T).f10 - inverse_dynamics(R, CosineTrajectory(y_amp=0.025), T).f10).max() > 1.0
    for t in (T, None):
        with pytest.raises(ValueError, match="kin was computed for another motion: its pose"):
            inverse_dynamics(R, other, t, kin=kin)
    with pytest.raises(ValueError, match="another motion"):
        newton_euler(R, other, T, kin=kin)


def test_kin_of_the_same_motion_is_accepted_with_t_none():
    traj = CosineTrajectory(y_amp=0.025)
    kin = inverse_kinematics(R, traj, T)
    a = inverse_dynamics(R, CosineTrajectory(y_amp=0.025), None, kin=kin)   # an equal law
    b = inverse_dynamics(R, traj, T)
    np.testing.assert_array_equal(a.f10, b.f10)


def test_kin_differing_only_in_velocity_is_refused():
    kin = inverse_kinematics(R, PoseTrajectory([0, 0, 0.1], qd=[0.1, 0, 0]), T)
    with pytest.raises(ValueError, match="its velocity xG at t = 0 s"):
        inverse_dynamics(R, PoseTrajectory([0, 0, 0.1]), T, kin=kin)


def test_unchecked_kin_is_checked():
    traj = PoseTrajectory([0, 0, np.pi / 3], qd=[0.1, 0, 0.1])
    kin = inverse_kinematics(R, traj, [0.0], check=False)
    assert not kin.checked
    with pytest.raises(SingularityError, match="type I"):
        inverse_dynamics(R, traj, [0.0], kin=kin)
    with pytest.raises(SingularityError, match="type I"):
        inverse_dynamics(R, None, None, kin=kin)
    # an unchecked kin of a valid motion passes and gives the forces of the checked route
    good = CosineTrajectory(y_amp=0.025)
    kin = inverse_kinematics(R, good, T, check=False)
    np.testing.assert_array_equal(inverse_dynamics(R, good, T, kin=kin).f10,
                                  inverse_dynamics(R, good, T).f10)
    assert kin.checked


@pytest.mark.parametrize("bad", [object(), {}, {"t": T}, "kin", 3])
def test_kin_that_is_not_a_kinematics(bad):
    with pytest.raises(TypeError, match="kin must be a prp3lib.kinematics.Kinematics"):
        inverse_dynamics(R, CosineTrajectory(), T, kin=bad)


def test_a_dynamics_is_not_a_kinematics():
    dyn = inverse_dynamics(R, CosineTrajectory(), T)
    assert isinstance(dyn, Dynamics)
    with pytest.raises(TypeError, match="got Dynamics"):
        inverse_dynamics(R, CosineTrajectory(), T, kin=dyn)


def test_kin_of_another_robot_is_refused():
    kin = inverse_kinematics(Robot(m3=4.0), CosineTrajectory(), T)
    with pytest.raises(ValueError, match="another robot"):
        inverse_dynamics(R, CosineTrajectory(), T, kin=kin)


def test_kin_does_not_alias_the_callers_arrays():
    tt = np.linspace(0.0, 3.0, 31)
    traj = CosineTrajectory(y_amp=0.025)
    kin = inverse_kinematics(R, traj, tt)
    assert not np.shares_memory(kin.t, tt)
    tt += 0.5                                  # the caller changes its array afterwards
    np.testing.assert_array_equal(kin.t, T)
    with pytest.raises(ValueError, match="other times"):
        inverse_dynamics(R, traj, tt, kin=kin)
    # and the result cannot be changed in place
    for name in ("t", "q", "qd", "qdd", "lam10", "v10", "gamma10", "type_ii"):
        with pytest.raises(ValueError, match="read-only"):
            getattr(kin, name)[0] = 1.0


def test_user_trajectory_arrays_are_copied():
    class Stored:
        def __init__(self):
            self.q = np.zeros((3, 31))
            self.z = np.zeros((3, 31))

        def evaluate(self, t):
            if len(t) == self.q.shape[1]:        # its own arrays at the given times
                return self.q, self.z, self.z
            z = np.zeros((3, len(t)))             # (the crossing test's extra times)
            return z, z, z

    traj = Stored()
    kin = inverse_kinematics(R, traj, T)
    traj.q[1] = 0.01                          # the trajectory changes its own array
    assert float(np.abs(kin.q).max()) == 0.0
    with pytest.raises(ValueError, match="another motion"):
        inverse_dynamics(R, traj, T, kin=kin)


def test_pose_trajectory_keeps_a_copy():
    q = np.array([0.0, 0.0, 0.1])
    traj = PoseTrajectory(q)
    q[2] = 0.5
    assert traj.evaluate([0.0])[0][2, 0] == 0.1
