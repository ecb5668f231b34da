"""Forward dynamics (prp3lib.dynamics): the model against inverse dynamics, energy and growth rates."""

import math

import numpy as np
import pytest
from _shared import T, random_case

from prp3lib import (CosineTrajectory, PRP3Error, Robot, SingularityError, WorkspaceError,
                     inverse_dynamics, inverse_kinematics)
from prp3lib.dynamics import (actuator_forces, bias_forces, forward_dynamics, mass_matrix,
                              open_loop_eigenvalues, pose_mass_matrix, simulate, state_matrix)
from prp3lib.crosschecks import kinetic_energy        # the one import of the energy functions
from prp3lib.velocities import inverse_jacobian

ROBOT = Robot()
MOTIONS = [CosineTrajectory(y_amp=0.025), CosineTrajectory(phi_amp=math.pi / 12),
           CosineTrajectory(x_amp=0.02, y_amp=-0.015, phi_amp=0.2, duration=1.0)]


class States:
    """A trajectory over given (N, 3) states, for the library's functions that take a motion."""

    def __init__(self, q, qd, qdd=None):
        self.rows = (q.T, qd.T, np.zeros_like(q.T) if qdd is None else qdd.T)

    def evaluate(self, t):
        return self.rows


def rel(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


@pytest.mark.parametrize("traj", MOTIONS, ids=["vertical", "rotation", "mixed"])
def test_model_reproduces_inverse_dynamics(traj):
    dyn = inverse_dynamics(ROBOT, traj, T)
    q, qd, qdd = (a.T for a in traj.evaluate(T))
    f = np.einsum("nij,nj->ni", mass_matrix(ROBOT, q), qdd) + bias_forces(ROBOT, q, qd)
    assert rel(f, dyn.f10) < 1e-10
    assert rel(forward_dynamics(ROBOT, q, qd, dyn.f10), qdd) < 1e-10


def test_model_at_random_states():
    rng = np.random.default_rng(11)
    for _ in range(20):
        robot, state = random_case(rng)
        q, qd, qdd = (a.T for a in state.evaluate([0.0]))
        f10 = inverse_dynamics(robot, state, [0.0]).f10
        M, b = mass_matrix(robot, q), bias_forces(robot, q, qd)
        assert rel(M[0] @ qdd[0] + b[0], f10[0]) < 1e-10
        assert rel(forward_dynamics(robot, q, qd, f10), qdd) < 1e-10


def test_pose_mass_matrix_is_the_kinetic_energy_and_positive_definite():
    # a grid of poses inside the workspace; independent formula from the bodies' velocities:
    # m3 (vx^2 + vy^2) + (3 J2 + J3) w^2 + (m1 + m2) |v10|^2, v10 = J^-1 qd (eq. 14)
    rng = np.random.default_rng(3)
    q = np.column_stack([rng.uniform(-0.03, 0.03, 200), rng.uniform(-0.03, 0.03, 200),
                         rng.uniform(-0.5, 0.5, 200)])
    Mq = pose_mass_matrix(ROBOT, q)
    Jinv = inverse_jacobian(ROBOT, q.T)
    ref = (ROBOT.m1 + ROBOT.m2) * np.einsum("nik,nij->nkj", Jinv, Jinv)
    ref[:, 0, 0] += ROBOT.m3
    ref[:, 1, 1] += ROBOT.m3
    ref[:, 2, 2] += 3 * ROBOT.J2 + ROBOT.J3
    assert rel(Mq, ref) < 1e-12
    assert np.abs(Mq - np.swapaxes(Mq, 1, 2)).max() < 1e-12 * np.abs(Mq).max()
    assert np.linalg.eigvalsh(Mq).min() > 0.1
    # and the library's kinetic energy
    qd = rng.normal(size=(200, 3))
    T_ = kinetic_energy(ROBOT, inverse_kinematics(ROBOT, States(q, qd), np.zeros(200), check=False))
    assert rel(0.5 * np.einsum("ni,nij,nj->n", qd, Mq, qd), T_) < 1e-12


def test_kinetic_energy_is_conserved_without_gravity_and_forces():
    robot = ROBOT.replace(g=0.0)
    t = np.linspace(0.0, 0.5, 51)
    sim = simulate(robot, np.zeros((51, 3)), t, [0.0, 0.0, 0.0], [0.05, -0.03, 0.4],
                   method="DOP853", rtol=1e-12, atol=1e-14)
    kin = inverse_kinematics(robot, States(sim.q, sim.qd), t, check=False)
    T_ = kinetic_energy(robot, kin)
    assert np.abs(sim.q).max() > 0.01                     # it did move
    assert np.abs(T_ / T_[0] - 1.0).max() < 1e-8


@pytest.mark.parametrize("traj", MOTIONS[:2], ids=["vertical", "rotation"])
def test_replay_of_the_forces_reproduces_the_motion_over_one_second(traj):
    t = np.linspace(0.0, 1.0, 1001)
    f10 = inverse_dynamics(ROBOT, traj, t).f10
    q, qd, _ = traj.evaluate(t)
    sim = simulate(ROBOT, f10, t, q[:, 0], qd[:, 0], method="DOP853", rtol=1e-12, atol=1e-13)
    err = np.abs(sim.q - q.T).max(axis=0)
    assert err[:2].max() < 1e-6 and err[2] < 1e-6
    assert rel(sim.f10, f10) < 1e-12                        # the spline passes through the samples


def test_linearisation_at_the_centre_is_a_saddle_growing_at_about_6_per_second():
    lam = open_loop_eigenvalues(ROBOT, [0.0, 0.0, 0.0])[0]
    assert 6.0 < lam[0].real < 6.4 and abs(lam[0].imag) == 0.0
    assert lam[-1].real == pytest.approx(-lam[0].real, rel=1e-6)     # a saddle: +-lambda
    A = state_matrix(ROBOT, [0.0, 0.0, 0.0])[0]
    assert np.abs(A[:3, :3]).max() == 0.0 and np.abs(A[3:, 3:]).max() < 1e-6  # no velocity term at rest


def test_growth_rate_of_a_small_error_matches_the_eigenvalue():
    # independent route: the forces held at their static values, a 1e-8 m error at the start,
    # and the slope of log |error| measured in the simulation over [1, 2] s
    f0 = bias_forces(ROBOT, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    t = np.linspace(0.0, 2.0, 201)
    sim = simulate(ROBOT, lambda tk, q, qd: f0, t, [1e-8, 0.0, 0.0], [0.0, 0.0, 0.0],
                   method="DOP853", rtol=1e-11, atol=1e-16)
    err = np.linalg.norm(sim.q, axis=1)
    late = t >= 1.0
    rate = np.polyfit(t[late], np.log(err[late]), 1)[0]
    lam = open_loop_eigenvalues(ROBOT, [0.0, 0.0, 0.0])[0, 0].real
    assert rate == pytest.approx(lam, rel=0.01)
    assert err[-1] / err[0] > 1e4                          # it does grow


def test_errors_near_singularities_and_outside_the_strokes():
    with pytest.raises(SingularityError) as e1:
        mass_matrix(ROBOT, [0.0, 0.0, math.pi / 3])
    assert e1.value.kind == "type I"
    with pytest.raises(SingularityError) as e2:     # type II measure sqrt3 tan(d/2) < 1e-3
        forward_dynamics(ROBOT, [0.0, 0.0, math.pi / 3 - 1.1e-3], [0, 0, 0], [0, 0, 0])
    assert e2.value.kind == "type II"
    with pytest.raises(WorkspaceError, match="leg"):
        forward_dynamics(ROBOT, [0.2, 0.0, 0.0], [0, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match=r"qd must have shape \(N, 3\)"):
        forward_dynamics(ROBOT, [0.0, 0.0, 0.0], [0.0, 0.0], [0, 0, 0])
    with pytest.raises(ValueError, match="f10 is not finite"):
        forward_dynamics(ROBOT, [0.0, 0.0, 0.0], [0, 0, 0], [0, math.nan, 0])
    with pytest.raises(TypeError, match="robot"):
        actuator_forces("robot", [0, 0, 0], [0, 0, 0], [0, 0, 0])


def test_simulate_stops_at_a_stroke_end_with_the_time():
    # no actuator forces: the platform falls until a slider reaches the end of its rail
    t = np.linspace(0.0, 1.0, 101)
    with pytest.raises(WorkspaceError) as err:
        simulate(ROBOT, np.zeros((101, 3)), t, [0, 0, 0], [0, 0, 0])
    e = err.value
    assert 0.0 < e.time < 1.0 and e.leg in "ABC" and "t = " in str(e)
    res = e.result
    assert res.t[-1] <= e.time and res.q.shape == (res.t.shape[0], 3)


def test_simulate_rejects_bad_inputs():
    t = np.linspace(0.0, 0.1, 3)
    with pytest.raises(ValueError, match="increasing"):
        simulate(ROBOT, np.zeros((3, 3)), t[::-1], [0, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="3 forces"):
        simulate(ROBOT, lambda tk, q, qd: np.zeros(2), t, [0, 0, 0], [0, 0, 0])
    with pytest.raises(WorkspaceError):
        simulate(ROBOT, np.zeros((3, 3)), t, [0.3, 0, 0], [0, 0, 0])
    assert issubclass(WorkspaceError, PRP3Error)


# ---------------------------------------------------------------------------
# one state (3,) against the block route on (1, 3), through the public calls
# ---------------------------------------------------------------------------
@pytest.mark.slow
@pytest.mark.parametrize("part", range(4))
def test_one_state_equals_the_block_route_at_random_states(part):
    """200 random states, drawn in one sequence, checked by quarters (``part``)."""
    from prp3lib.dynamics import slider_states
    from prp3lib.geometry import lam10
    from prp3lib.velocities import v10
    rng = np.random.default_rng(12)
    for i in range(200):
        robot, state = random_case(rng)
        f10 = rng.uniform(-50, 50, 3)
        if i // 50 != part:
            continue
        q, qd, qdd = (a[:, 0] for a in state.evaluate([0.0]))
        M = mass_matrix(robot, q)
        assert M.shape == (3, 3) and rel(M, mass_matrix(robot, q[None])[0]) < 1e-12
        b = bias_forces(robot, q, qd)
        assert b.shape == (3,) and rel(b, bias_forces(robot, q[None], qd[None])[0]) < 1e-12
        f = actuator_forces(robot, q.tolist(), qd.tolist(), qdd.tolist())
        assert f.shape == (3,)
        assert rel(f, actuator_forces(robot, q[None], qd[None], qdd[None])[0]) < 1e-12
        a = forward_dynamics(robot, q, qd, f10)
        assert a.shape == (3,)
        assert rel(a, forward_dynamics(robot, q[None], qd[None], f10[None])[0]) < 1e-12
        lam, v = slider_states(robot, q, qd)
        assert rel(lam, lam10(robot, q[:, None])[0]) < 1e-12
        assert rel(v, v10(robot, q[:, None], qd[:, None])[0]) < 1e-12


def _margins_by_arrays(robot, q):
    from prp3lib.geometry import leg_geometry
    from prp3lib.velocities import type_ii_measure
    g = leg_geometry(robot, np.array(q, dtype=float)[:, None], check=False)
    lam = np.concatenate([g.lam10[0], g.lam32[0]])
    lo, hi = robot.lam_min, robot.lam_max
    return (min((lam - lo).min(), (hi - lam).min()), float(g.D[0]),
            float(type_ii_measure(robot, geom=g)[0]))


def test_single_state_margins_equal_the_vectorised_ones_outside_and_near_the_limits():
    # poses beyond a stroke end and near both singularities: the events' measures agree
    from prp3lib.engine import one_state
    one = one_state(ROBOT)
    poses = [[0.2, 0.0, 0.0], [0.0, -0.3, 0.1], [0.0, 0.0, math.pi / 3 - 1e-3],
             [0.01, 0.02, math.pi / 3 + 2e-4], [0.0, 0.0, math.pi / 3 - 1.1e-3]]
    for q in poses:
        assert np.array(one.margins(q)) == pytest.approx(_margins_by_arrays(ROBOT, q),
                                                         rel=1e-12, abs=1e-15)
    assert one.margins(poses[0])[0] < 0 < _margins_by_arrays(ROBOT, np.zeros(3))[0]


def test_one_state_checks_as_the_block_route():
    for q in ([0.0, 0.0, math.pi / 3], [0.0, 0.0, math.pi / 3 - 1.1e-3], [0.2, 0.0, 0.0]):
        errs = []
        for arg in (q, [q]):
            with pytest.raises(PRP3Error) as e:
                forward_dynamics(ROBOT, arg, [0, 0, 0], [0, 0, 0])
            errs.append((type(e.value), str(e.value)))
        assert errs[0] == errs[1]
    for bad in ([0, math.inf, 0], [0, 0, math.nan], [True, 0, 0], ["0", 0, 0], [0, 0]):
        with pytest.raises((TypeError, ValueError)):
            actuator_forces(ROBOT, bad, [0, 0, 0], [0, 0, 0])


def test_the_spline_of_the_replayed_forces_is_scipys_cubic_spline():
    from scipy.interpolate import CubicSpline
    from prp3lib.dynamics import _force_law
    t = np.linspace(0.0, 1.0, 21)
    f = inverse_dynamics(ROBOT, MOTIONS[2], t).f10
    law, ref = _force_law(f, t), CubicSpline(t, f, axis=0)
    tk = np.concatenate([np.random.default_rng(5).uniform(0.0, 1.0, 200), t, [-0.01, 1.01]])
    got = np.array([law(x, None, None) for x in tk])
    assert rel(got, ref(tk)) < 1e-13


@pytest.mark.parametrize("case", ["replay", "zero forces, no gravity"])
def test_fast_and_vectorised_right_hand_sides_simulate_the_same_motion(case):
    t = np.linspace(0.0, 0.5, 26)
    if case == "replay":
        robot, f10 = ROBOT, inverse_dynamics(ROBOT, MOTIONS[2], t).f10
        q0, qd0 = [a[:, 0] for a in MOTIONS[2].evaluate([0.0])[:2]]
    else:
        robot, f10, q0, qd0 = ROBOT.replace(g=0.0), np.zeros((26, 3)), [0, 0, 0], [0.05, -0.03, 0.4]
    # RK45 takes the same steps with both (same evaluations); DOP853's step control can part
    # ways on a rounding difference, and then the runs differ by the integration error
    fast = simulate(robot, f10, t, q0, qd0, method="RK45", rtol=1e-10, atol=1e-12)
    slow = simulate(robot, f10, t, q0, qd0, method="RK45", rtol=1e-10, atol=1e-12,
                    rhs="vectorised")
    assert fast.stats["nfev"] == slow.stats["nfev"]
    assert np.abs(fast.q).max() > 1e-3                     # it did move
    assert rel(fast.q, slow.q) < 1e-10 and rel(fast.qd, slow.qd) < 1e-10
    with pytest.raises(ValueError, match="rhs"):
        simulate(robot, f10, t, q0, qd0, rhs="compiled")


@pytest.mark.parametrize("case", ["stroke end", "singularity"])
def test_both_right_hand_sides_stop_at_the_same_limit(case):
    # falling without forces until a slider leaves its rail; spinning without gravity
    # until the type II singularity near phi = pi/3 (reached before type I)
    t = np.linspace(0.0, 1.0, 101)
    robot, qd0, kind = ((ROBOT, [0, 0, 0], WorkspaceError) if case == "stroke end"
                        else (ROBOT.replace(g=0.0), [0, 0, 4.0], SingularityError))
    errs = []
    for rhs in ("fast", "vectorised"):
        with pytest.raises(kind) as err:
            simulate(robot, np.zeros((101, 3)), t, [0, 0, 0], qd0, method="RK45", rhs=rhs)
        errs.append(err.value)
    a, b = errs
    assert 0.0 < a.time < 1.0 and a.time == pytest.approx(b.time, rel=1e-9)
    assert str(a).split(" at t = ")[0] == str(b).split(" at t = ")[0]
    if case == "singularity":
        assert a.kind == b.kind == "type II"



@pytest.mark.parametrize("method", ["RK45", "DOP853", "Radau"])
def test_simulate_calls_a_stateful_law_once_per_evaluation(method):
    # a law that keeps a state (it counts its calls and records its times): simulate calls it
    # only through the integrator, never again after integrating, and reports the statistics
    f0 = bias_forces(ROBOT, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    calls = []

    def law(tk, q, qd):
        calls.append(tk)
        return f0 - 50.0 * np.array(q) - 5.0 * np.array(qd)

    t = np.linspace(0.0, 0.2, 21)
    sim = simulate(ROBOT, law, t, [1e-4, 0.0, 0.0], [0.0, 0.0, 0.0], method=method, max_step=0.005)
    # (an implicit method also evaluates the law for its finite-difference Jacobians, 6 each,
    # which solve_ivp counts in njev, not in nfev)
    assert sim.nfev == sim.stats["nfev"] > t.shape[0]
    assert len(calls) == sim.nfev + 6 * sim.njev
    assert sim.status == 0 and isinstance(sim.message, str) and sim.nlu >= 0
    assert (sim.njev > 0) == (method == "Radau")
    # the forces at the outputs: the law's own values at the steps (at most 5 ms apart), interpolated
    ref = np.array([f0 - 50.0 * q - 5.0 * qd for q, qd in zip(sim.q, sim.qd)])
    assert np.abs(sim.f10 - ref).max() < 1e-6 * np.abs(ref).max()
    assert len(calls) == sim.nfev + 6 * sim.njev      # reading the result called nothing
