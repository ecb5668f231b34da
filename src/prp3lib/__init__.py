"""prp3lib: kinematics and virtual-work inverse dynamics of the 3-PRP planar parallel robot.

After S. Staicu and D. Chablat, "Internal joint forces in dynamics of a 3-PRP
planar parallel robot", Proc. Romanian Academy A 13(3), 235-242, 2012.

Examples
--------
>>> import numpy as np
>>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
>>> kin = inverse_kinematics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 7))
>>> kin.lam10.shape
(7, 3)
"""

from importlib.metadata import PackageNotFoundError as _NotInstalled
from importlib.metadata import version as _version

try:  # one source: the version of pyproject.toml, as installed (pip install -e . or the wheel)
    __version__ = _version("prp3lib")
except _NotInstalled:  # pragma: no cover - a source checkout imported without installing
    __version__ = "0+unknown"

from .errors import PRP3Error, SingularityError, WorkspaceError
from .robot import LEGS, Robot
from .trajectory import CosineTrajectory, PoseTrajectory, QuinticTrajectory

__all__ = ["PRP3Error", "SingularityError", "WorkspaceError", "LEGS", "Robot",
           "CosineTrajectory", "QuinticTrajectory", "PoseTrajectory"]

# the kinematics and dynamics layers (they import the modules above, never this package)
from .kinematics import Kinematics, inverse_kinematics
from .virtual_work import Dynamics, inverse_dynamics
from .direct_kinematics import ForwardKinematics, forward_kinematics

__all__ += ["Kinematics", "inverse_kinematics", "Dynamics", "inverse_dynamics",
            "ForwardKinematics", "forward_kinematics"]
