r"""The engine: the mechanics of the 3-PRP robot written once, in two forms of one source.

Layers: :mod:`prp3lib.robot`, :mod:`prp3lib.trajectory`, :mod:`prp3lib.checks`
and :mod:`prp3lib.errors` below; this package; then the per-section modules
(:mod:`~prp3lib.geometry`, :mod:`~prp3lib.velocities`,
:mod:`~prp3lib.accelerations`, :mod:`~prp3lib.wrenches`,
:mod:`~prp3lib.virtual_work`), :mod:`~prp3lib.kinematics` and
:mod:`~prp3lib.dynamics` above, which call it and compute none of its
quantities themselves.

* :mod:`.stages`: each stage of the paper once, in its order, as plain
  arithmetic: frames and leg geometry (eq. 7-10), velocities and the type II
  matrix (eq. 11-16), accelerations (eq. 17-18), wrenches and virtual work
  (eq. 19-25); the mass matrix and the bias forces come from the last two.
* :mod:`.block`: the stages over N samples, block by block (numpy).
* :mod:`.state`: the stages at one state (Python floats).

The lock-step rule: the two forms run the same functions of :mod:`.stages`,
and ``tests/test_lockstep.py`` checks, over random robots and states, that
they agree with each other, with the readable matrix route
(``inverse_dynamics(method="matrix")``) and with Newton-Euler
(:mod:`prp3lib.newton_euler`), which do not use this package, to 1e-12.
"""

from . import block, stages, state  # noqa: F401
from .block import BLOCK, blocks, constants, equal_columns, solve  # noqa: F401
from .state import State, solve3  # noqa: F401
from .state import state as one_state  # noqa: F401
