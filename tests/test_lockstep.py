"""Lock-step: the engine's block form, its single-state form, the matrix route and Newton-Euler agree.

Over random robots and states, to 1e-12 relative (the largest difference over
the largest value of the quantity): the kinematics (eq. 10, 14, 17), the
forces (eq. 23-25), the mass matrix and the bias forces. The matrix route
(``inverse_dynamics(method="matrix")``, the paper's 3x3 recursions) and
Newton-Euler (all joint reactions unknown, its own loop closure) do not use
the engine's stages; the block and single-state forms run the same ones.
"""

import numpy as np
import pytest
from _shared import random_case

from prp3lib import PoseTrajectory, inverse_dynamics, inverse_kinematics
from prp3lib.dynamics import actuator_forces, bias_forces, mass_matrix
from prp3lib.engine import one_state
from prp3lib.newton_euler import leg_kinematics, newton_euler

TOL = 1e-12
CASES = 40


def rel(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def _states(rng, n):
    """A random robot and n random states of it, rows (n, 3) each."""
    robot, _ = random_case(rng)
    rows = [random_case(rng)[1] for _ in range(n)]
    q, qd, qdd = (np.array([r.evaluate([0.0])[k][:, 0] for r in rows]) for k in range(3))
    return robot, q, qd, qdd


@pytest.mark.parametrize("seed", range(CASES))
def test_kinematics_and_forces_in_lock_step(seed):
    rng = np.random.default_rng(seed)
    robot, Q, Qd, Qdd = _states(rng, 4)
    block = actuator_forces(robot, Q, Qd, Qdd)                      # the block form, 4 states
    for k in range(4):
        q, qd, qdd = Q[k], Qd[k], Qdd[k]
        traj = PoseTrajectory(q, qd, qdd)
        kin = inverse_kinematics(robot, traj, [0.0])                # block form, one sample
        dyn = inverse_dynamics(robot, traj, [0.0])
        mat = inverse_dynamics(robot, traj, [0.0], method="matrix")
        ne = newton_euler(robot, traj, [0.0])
        nek = leg_kinematics(robot, q[:, None], qd[:, None], qdd[:, None])
        one = one_state(robot)
        P = one.pose(*q)
        v10, v32, g10, g32, f10, f21y, f21z = np.array(one.dynamics(q, qd, qdd)).reshape(7, 3)
        lam10 = [P[8], P[18], P[28]]
        lam32 = [P[9], P[19], P[29]]
        for name, single in (("lam10", lam10), ("lam32", lam32), ("v10", v10), ("v32", v32),
                             ("gamma10", g10), ("gamma32", g32)):
            assert rel(single, getattr(kin, name)[0]) < TOL, name
            assert rel(getattr(nek, name)[0], getattr(kin, name)[0]) < TOL, name
        for name, single in (("f10", f10), ("f21y", f21y), ("f21z", f21z)):
            ref = getattr(dyn, name)[0]
            assert rel(single, ref) < TOL, name
            assert rel(getattr(mat, name)[0], ref) < TOL, name
            assert rel(getattr(ne, name)[0], ref) < TOL, name
        assert rel(block[k], dyn.f10[0]) < TOL
        assert rel(actuator_forces(robot, q, qd, qdd), dyn.f10[0]) < TOL


@pytest.mark.parametrize("seed", range(CASES))
def test_mass_matrix_and_bias_forces_in_lock_step(seed):
    # the independent routes: column k of M is f10 at a unit acceleration k, no velocity, no
    # gravity (f10 is then linear in the accelerations); b is f10 at zero acceleration
    rng = np.random.default_rng(1000 + seed)
    robot, Q, Qd, _ = _states(rng, 3)
    weightless = robot.replace(g=0.0)
    M_block, b_block = mass_matrix(robot, Q), bias_forces(robot, Q, Qd)
    for k in range(3):
        q, qd = Q[k], Qd[k]
        M_one, b_one = mass_matrix(robot, q), bias_forces(robot, q, qd)
        for route in ("matrix", "newton_euler"):
            def f10(rob, qd_, qdd_):
                traj = PoseTrajectory(q, qd_, qdd_)
                if route == "matrix":
                    return inverse_dynamics(rob, traj, [0.0], method="matrix").f10[0]
                return newton_euler(rob, traj, [0.0]).f10[0]
            M_ref = np.stack([f10(weightless, np.zeros(3), np.eye(3)[c]) for c in range(3)], axis=1)
            b_ref = f10(robot, qd, np.zeros(3))
            assert rel(M_one, M_ref) < TOL and rel(M_block[k], M_ref) < TOL, route
            assert rel(b_one, b_ref) < TOL and rel(b_block[k], b_ref) < TOL, route


def test_the_tolerance_is_not_empty():
    # a wrong mass changes the forces far beyond the tolerance: the comparisons can fail
    rng = np.random.default_rng(5)
    robot, Q, Qd, Qdd = _states(rng, 1)
    a = actuator_forces(robot, Q[0], Qd[0], Qdd[0])
    b = actuator_forces(robot.replace(m3=robot.m3 * (1 + 1e-9)), Q[0], Qd[0], Qdd[0])
    assert rel(a, b) > TOL
