r"""Inverse kinematics, eq. (7)-(18): the module functions of velocities and accelerations
give what ``inverse_kinematics`` gives, and the finite-difference comparison of
test_velocities.py and test_accelerations.py rejects a wrong velocity.

The expected values are central finite differences (step ``FD_H`` of _shared.py) of
the positions, held to ``FD_RTOL`` of each signal's peak.
"""

import numpy as np
import pytest

from prp3lib import CosineTrajectory, inverse_kinematics
from prp3lib.accelerations import eps21, gamma10, gamma32
from prp3lib.velocities import omega21, v10, v32
from _shared import FD_CASES, central_difference, fd_close


def test_finite_difference_check_can_fail():
    """A wrong velocity (v10 of another motion) is rejected by the same comparison."""
    robot, traj, t = FD_CASES["mixed"]
    other = CosineTrajectory(x_amp=0.015, y_amp=-0.02, phi_amp=0.31, duration=1.3)
    wrong = inverse_kinematics(robot, other, t).v10
    with pytest.raises(AssertionError):
        fd_close(wrong, central_difference(lambda s: inverse_kinematics(robot, traj, s).lam10, t), "v10")


@pytest.mark.parametrize("name", list(FD_CASES))
def test_module_functions_agree_with_inverse_kinematics(name):
    robot, traj, t = FD_CASES[name]
    kin = inverse_kinematics(robot, traj, t)
    q, qd, qdd = kin.q, kin.qd, kin.qdd
    fd_close(v10(robot, q, qd), central_difference(lambda s: inverse_kinematics(robot, traj, s).lam10, t), "v10()")
    fd_close(v32(robot, q, qd), kin.v32, "v32()")
    fd_close(gamma10(robot, q, qd, qdd), kin.gamma10, "gamma10()")
    fd_close(gamma32(robot, q, qd, qdd), kin.gamma32, "gamma32()")
    np.testing.assert_array_equal(omega21(qd), kin.omega21)
    np.testing.assert_array_equal(eps21(qdd), kin.eps21)
