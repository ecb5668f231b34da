"""The input contract of the dynamics, control and MuJoCo layers: one test per behaviour.

Each test names a behaviour the library guarantees: a bad argument is refused
with a clear exception naming it (never a hang, a silent NaN or an IndexError
from inside), a physically impossible request raises a PRP3Error naming the
time and the leg. Expected values are derived by hand in the comments.
"""

import contextlib
import math
import signal
import types

import numpy as np
import pytest

from prp3lib import (CosineTrajectory, PoseTrajectory, PRP3Error, Robot, SingularityError,
                     WorkspaceError, inverse_dynamics, inverse_kinematics)
from prp3lib import mujoco as pm
from prp3lib.control import ComputedForce, Disturbed, JointPD, gains
from prp3lib.dynamics import bias_forces, simulate, state_matrix
from prp3lib.explorer import Explorer
from prp3lib.kinematics import check_reused
from prp3lib.newton_euler import leg_kinematics, newton_euler
from prp3lib.robot import LEGS

R = Robot()
S3 = math.sqrt(3.0)
LIFT = CosineTrajectory(y_amp=0.025)
T = np.linspace(0.0, 3.0, 31)


@contextlib.contextmanager
def time_limit(seconds):
    """Raise TimeoutError in the test if the block runs longer than ``seconds`` (a hang is a defect)."""
    def expire(signum, frame):
        raise TimeoutError(f"still running after {seconds} s")
    old = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, old)


def held_statics(t, q, qd):
    return bias_forces(R, [0, 0, 0], [0, 0, 0])


@pytest.mark.slow
def test_simulate_refuses_degenerate_tolerances_instead_of_hanging():
    for kw, name in ((dict(atol=0.0), "atol"), (dict(atol=math.nan), "atol"),
                     (dict(rtol=math.nan), "rtol"), (dict(rtol=0.0), "rtol"),
                     (dict(rtol=-1e-6), "rtol"), (dict(max_step=math.nan), "max_step")):
        with time_limit(10.0), pytest.raises(ValueError, match=f"simulate: {name} must be"):
            simulate(R, held_statics, [0.0, 0.5], [0, 0, 0], [0, 0, 0], **kw)
    # a tiny but positive tolerance still ends, at the end of the interval: it does not hang
    with time_limit(60.0), np.errstate(over="ignore"):     # (scipy's error norm of 1e300 terms)
        sim = simulate(R, held_statics, [0.0, 0.01], [0, 0, 0], [0, 0, 0], atol=1e-300, rtol=1e-12)
    assert sim.status == 0 and sim.t[-1] == pytest.approx(0.01) and np.isfinite(sim.q).all()


def test_mujoco_tracking_refuses_nan_gains_and_stops_where_the_robot_leaves_the_strokes():
    for name in ("kp", "kd"):
        with pytest.raises(ValueError, match=f"track: {name} must be finite, got nan"):
            pm.track(R, LIFT, 0.01, timestep=1e-4, every=10, **{name: math.nan})
    # no control at all: the platform falls (the central configuration is unstable) and
    # leaves the workspace; MuJoCo's robot is stopped there, with the time and the leg
    with pytest.raises(WorkspaceError) as info:
        pm.track(R, LIFT, 1.0, feedforward=False, timestep=1e-3, every=10)
    err = info.value
    lo, hi = -0.3 / S3, 0.6 / S3                     # the strokes of l0 = 0.3 m
    assert err.leg in LEGS
    assert f"leg {err.leg}" in str(err) and f"t = {err.time:.6g} s" in str(err)
    assert 0.0 < err.time < 1.0
    assert not lo <= err.value <= hi                 # the joint named is out of its stroke
    assert err.limit == pytest.approx((lo, hi))
    # what was recorded before is inside the workspace (the library's own checks pass)
    rec = err.result
    assert rec.t.size >= 1 and rec.t[-1] <= err.time
    inverse_kinematics(R, PoseTrajectory(rec.q[-1]), [0.0])
    # a rotation planned to pi/3 - 0.03 rad (the plan clear of both singularities), with the
    # feedforward of a model ten times too light and a soft PD loop: MuJoCo's platform turns
    # past the plan into the type II tolerance, and is stopped there
    turn = CosineTrajectory(phi_amp=(math.pi / 3 - 0.03) / 2, duration=1.0)
    inverse_kinematics(R, turn, np.linspace(0.0, 1.0, 1001))
    light = R.replace(m3=0.1 * R.m3, J2=0.1 * R.J2, J3=0.1 * R.J3)
    with pytest.raises(SingularityError) as info:
        pm.track(R, turn, 1.0, kp=300.0, kd=10.0, timestep=1e-4, every=100, model=light)
    err = info.value
    assert err.kind in ("type I", "type II") and 0.0 < err.time < 1.0
    assert abs(err.value) < err.limit and f"t = {err.time:.6g} s" in str(err)
    inverse_kinematics(R, PoseTrajectory(err.result.q[-1]), [0.0])      # the last record passes
    # gains far too large for the step: MuJoCo flags its state; track says so
    with pytest.raises(PRP3Error, match="unstable"):
        pm.track(R, LIFT, 0.01, kp=1e30, timestep=1e-4, every=10)


def test_newton_euler_refuses_leg_kinematics_of_another_motion_and_non_real_values():
    own = newton_euler(R, LIFT, T)
    other = leg_kinematics(R, *CosineTrajectory(y_amp=0.02).evaluate(T))
    with pytest.raises(ValueError, match="another motion"):
        newton_euler(R, LIFT, T, kin=other)
    same = leg_kinematics(R, *LIFT.evaluate(T))
    np.testing.assert_array_equal(newton_euler(R, LIFT, T, kin=same).f10, own.f10)
    for bad in (own.kin.v10 + 1e-3j, own.kin.v10.astype(str)):
        with pytest.raises(TypeError, match="kin.v10 must be an array of real numbers"):
            newton_euler(R, LIFT, T, kin=types.SimpleNamespace(v10=bad, gamma10=own.kin.gamma10))


def test_times_out_of_order_are_refused_naming_the_sample():
    traj = CosineTrajectory(x_amp=0.1, phi_amp=np.pi / 6)
    t = np.linspace(0.0, 3.0, 301)[::-1]
    for fn in (inverse_kinematics, inverse_dynamics, newton_euler):
        with pytest.raises(ValueError, match=r"t must be sorted .*t\[1\] = 2.99 s comes after "
                                             r"t\[0\] = 3.0 s"):
            fn(R, traj, t)
    # repeated times are in order
    assert inverse_kinematics(R, LIFT, [0.0, 1.0, 1.0]).t.tolist() == [0.0, 1.0, 1.0]


def test_degenerate_steps_gains_and_times_raise_instead_of_returning_nan():
    with pytest.raises(TypeError, match="unexpected keyword argument 'h'"):   # exact: no step
        state_matrix(R, [0, 0, 0], h=1e-6)
    with pytest.raises(ValueError, match="kp = inf"):        # 1e300 squared overflows
        gains(1e300)
    with pytest.raises(ValueError, match="kp = inf"):
        ComputedForce(R, LIFT, wn=1e300)
    with pytest.raises(ValueError, match="ComputedForce: t must be finite, got nan"):
        ComputedForce(R, LIFT, wn=20.0)(math.nan, [0, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="JointPD: kp must be finite, got nan"):
        JointPD(R, LIFT, math.nan, 1.0)
    with pytest.raises(ValueError, match="JointPD: kd must be >= 0"):
        JointPD(R, LIFT, 1.0, -1.0)


def test_controllers_refuse_singular_and_out_of_stroke_poses():
    cf, pd = ComputedForce(R, LIFT, wn=20.0), JointPD(R, LIFT, 1e4, 100.0)
    for ctl, who in ((cf, "ComputedForce"), (pd, "JointPD")):
        # phi = pi/3: every rail parallel to its platform edge, sin(phi - pi/3) = 0
        with pytest.raises(SingularityError, match=f"{who}: measured pose") as info:
            ctl(0.5, [0.0, 0.0, math.pi / 3], [0, 0, 0])
        assert info.value.kind == "type I" and info.value.time == 0.5
        # xG = 0.5 m: leg B's slider, at lam10 = -xG on its horizontal rail (e_B = (-1, 0)),
        # is 0.5 m from its place, beyond -l0/sqrt3 = -0.1732 m
        with pytest.raises(WorkspaceError, match=f"{who}: measured pose") as info:
            ctl(0.5, [0.5, 0.0, 0.0], [0, 0, 0])
        assert info.value.leg == "B" and info.value.value == pytest.approx(-0.5)
        assert info.value.time == 0.5
        # just inside, a finite answer
        assert np.isfinite(ctl(0.5, [0.1, 0.0, 0.0], [0, 0, 0])).all()


def test_complex_numbers_strings_and_booleans_are_refused_not_converted():
    with pytest.raises(TypeError, match="JointPD: kp must be a real number, got the string '1e4'"):
        JointPD(R, LIFT, "1e4", 1.0)
    with pytest.raises(TypeError, match="gains: wn must be a real number"):
        gains(True)
    for bad in ([0, 0, 1e-3j], ["0", "0", "0"], [True, False, False]):
        with pytest.raises(TypeError, match="q must be an array of real numbers"):
            bias_forces(R, bad, [0, 0, 0])
        with pytest.raises(TypeError, match="q0 must be an array of real numbers"):
            simulate(R, held_statics, [0.0, 0.1], bad, [0, 0, 0])
    with pytest.raises(TypeError, match="must return 3 real forces"):
        simulate(R, lambda t, q, qd: held_statics(t, q, qd) + 1j, [0.0, 0.1], [0, 0, 0], [0, 0, 0])
    with pytest.raises(TypeError, match="Disturbed: force must be an array of real numbers"):
        Disturbed(held_statics, [1j, 0, 0])
    with pytest.raises(TypeError, match="ComputedForce: q must be an array of real numbers"):
        ComputedForce(R, LIFT, wn=20.0)(0.0, [0, 0, 1j], [0, 0, 0])


def test_track_refuses_empty_durations_and_step_counts():
    for duration in (0.0, -0.01):
        with pytest.raises(ValueError, match=f"track: duration must be > 0, got {duration}"):
            pm.track(R, LIFT, duration, timestep=1e-4)
    with pytest.raises(ValueError, match="shorter than half a step"):
        pm.track(R, LIFT, 1e-5, timestep=1e-4)
    for every in (-5, 0):
        with pytest.raises(ValueError, match=f"track: every must be >= 1, got {every}"):
            pm.track(R, LIFT, 0.001, timestep=1e-4, every=every)
    for every in (2.5, True):
        with pytest.raises(TypeError, match="track: every must be an integer"):
            pm.track(R, LIFT, 0.001, timestep=1e-4, every=every)


def test_infinite_orientation_bounds_are_refused_clearly():
    class Unbounded:
        def evaluate(self, t):
            return PoseTrajectory([0, 0, 0]).evaluate(t)

        def phi_bounds(self, t, phi):
            n = len(t) - 1
            return np.full(n, -np.inf), np.full(n, np.inf)

    with pytest.raises(ValueError, match=r"phi_bounds\(t, phi\)'s lower bounds must be finite"):
        inverse_kinematics(R, Unbounded(), [0.0, 1.0])


def test_replace_keeps_an_inertia_that_was_given():
    # the plate's inertia m3 l^2 / 12 with l^2 = 3 l0^2 = 0.27 m^2: 0.0675 for m3 = 3 kg
    given = Robot(J3=0.0675)
    assert given.replace(m3=6.0).J3 == 0.0675
    assert given.replace(m3=6.0) == Robot(m3=6.0, J3=0.0675)
    assert Robot().replace(m3=6.0).J3 == pytest.approx(6.0 * 0.27 / 12.0, rel=1e-15)
    assert Robot(J3=0.1).replace(J3=None, m3=6.0).J3 == pytest.approx(0.135, rel=1e-15)


def test_messages_name_the_argument_and_the_real_cause():
    # strokes of a tiny robot: -l0/sqrt3 = -5.774e-07 m, 2 l0/sqrt3 = 1.155e-06 m (not "0.0000")
    with pytest.raises(WorkspaceError, match=r"stroke \[-5.774e-07, 1.155e-06\] m"):
        inverse_kinematics(Robot(l0=1e-6), PoseTrajectory([1e-5, 0, 0]), [0.0])

    class FourSamples:                          # a law that only knows its own four times
        def evaluate(self, t):
            z = np.zeros((3, 4))
            return z, z, z

    with pytest.raises(ValueError, match=r"48 extra times .* phi_bounds method .* shape \(3, 48\)"):
        inverse_kinematics(R, FourSamples(), [0.0, 1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="qdd is not finite at sample 0, column 1: nan"):
        state_matrix(R, [0, 0, 0], qdd=[0, math.nan, 0])
    xml = pm.model_xml(R, impedance=np.float32(0.9))          # a float32 is a real number
    assert repr(float(np.float32(0.9))) in xml
    with pytest.raises(TypeError, match="model_xml: timestep must be a real number, got True"):
        pm.model_xml(R, timestep=True)
    with pytest.raises(ValueError, match="model_xml: timeconst must be finite, got nan"):
        pm.model_xml(R, timeconst=math.nan)
    with pytest.raises(ValueError, match=r"Disturbed: force must have shape \(3,\), got shape \(2,\)"):
        Disturbed(held_statics, [1.0, 2.0])


def test_a_double_crossing_between_two_samples_of_a_user_trajectory_is_found():
    class Bump:
        """phi = c s^3 (1 - s)^3: zero, with its rate and acceleration, at s = 0 and 1."""

        def evaluate(self, t):
            s = np.asarray(t, dtype=float)
            z, c = np.zeros_like(s), 80.0
            phi = c * s**3 * (1 - s)**3
            d1 = c * (3 * s**2 * (1 - s)**3 - 3 * s**3 * (1 - s)**2)
            d2 = c * (6 * s * (1 - s)**3 - 18 * s**2 * (1 - s)**2 + 6 * s**3 * (1 - s))
            return np.array([z, z, phi]), np.array([z, z, d1]), np.array([z, z, d2])

    # the peak, at s = 1/2, is 80/64 = 1.25 rad > pi/3: out past the type I orientation and back
    with pytest.raises(SingularityError, match="crossed between t = 0 s and t = 1 s") as info:
        inverse_kinematics(R, Bump(), [0.0, 1.0])
    assert info.value.kind == "type I"


def test_reuse_tolerance_is_relative_to_each_value_not_to_the_largest():
    t = [0.0, 1.0]
    # a large linear acceleration beside an angular one of 1e-7 rad/s^2 that differs
    kin = inverse_kinematics(R, PoseTrajectory([0, 0, 0], [0, 0, 0], [1e6, 0, 0]), t, check=False)
    with pytest.raises(ValueError, match="another motion: its acceleration phi"):
        check_reused(R, PoseTrajectory([0, 0, 0], [0, 0, 0], [1e6, 0, 1e-7]), t, kin)
    # a small motion: 1e-14 m against 2e-14 m is a factor two, whatever the unit
    kin = inverse_kinematics(R, PoseTrajectory([1e-14, 0, 0]), t)
    with pytest.raises(ValueError, match="another motion: its pose xG"):
        check_reused(R, PoseTrajectory([2e-14, 0, 0]), t, kin)
    check_reused(R, PoseTrajectory([1e-14, 0, 0]), t, kin)        # its own motion: accepted


def test_sizes_are_bounded_with_a_clear_error():
    with time_limit(20.0):
        with pytest.raises(ValueError, match="Explorer: n must be <= 100000"):
            Explorer(n=10**7)
        with pytest.raises(TypeError, match="Explorer: n must be an integer, got 10000000.0"):
            Explorer(n=1e7)
        with pytest.raises(ValueError, match="more than 10000000 steps"):
            pm.track(R, LIFT, 1e4, timestep=1e-4)
        with pytest.raises(ValueError, match="more than 10000000 steps"):
            simulate(R, held_statics, [0.0, 1.0], [0, 0, 0], [0, 0, 0], max_step=1e-12)


# ---------------------------------------------------------------------------
# a real robot's forces: the new parameters and the applied wrench
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, exc, words", [
    (dict(coulomb=-1.0), ValueError, "coulomb of leg A must be >= 0, got -1.0"),
    (dict(viscous=(1.0, 2.0, -0.5)), ValueError, "viscous of leg C must be >= 0, got -0.5"),
    (dict(viscous=(1.0, 2.0)), ValueError, "viscous must be a number or 3 numbers"),
    (dict(coulomb="2"), TypeError, "coulomb must be a number or 3 numbers"),
    (dict(force_limit=float("nan")), ValueError, "force_limit of leg A must be finite, got nan"),
    (dict(force_limit=(10.0, 0.0, 10.0)), ValueError, "force_limit of leg B must be > 0, got 0.0"),
    (dict(force_limit=-5.0), ValueError, "force_limit of leg A must be > 0, got -5.0"),
    (dict(friction_speed=0.0), ValueError, "friction_speed must be > 0, got 0.0"),
    (dict(payload_mass=-0.5), ValueError, "payload_mass must be >= 0, got -0.5"),
    (dict(payload_inertia=0.01), ValueError, "needs a payload_mass > 0"),
    (dict(payload_offset=(0.1, 0.0)), ValueError, "needs a payload_mass > 0"),
    (dict(payload_mass=1.0, payload_inertia=-0.01), ValueError, "payload_inertia must be >= 0"),
    (dict(payload_mass=1.0, payload_offset=(0.1,)), ValueError, "payload_offset must be 2 numbers"),
    (dict(payload_mass=1.0, payload_offset=(0.1, math.inf)), ValueError,
     "payload_offset y must be finite, got inf"),
    (dict(payload_mass=1.0, payload_offset=0.1), TypeError, "payload_offset must be 2 numbers"),
])
def test_bad_real_force_parameters_are_refused_with_their_name_and_value(kwargs, exc, words):
    with pytest.raises(exc, match="^Robot: ") as info:
        Robot(**kwargs)
    assert words in str(info.value)


def test_an_infinite_limit_is_no_limit_and_replace_keeps_the_new_parameters():
    r = Robot(force_limit=(math.inf, 40.0, math.inf), coulomb=(1.0, 0.0, 2.0), payload_mass=0.5,
              payload_offset=(0.02, 0.01))
    assert r.force_limit == (math.inf, 40.0, math.inf) and r.has_limit
    s = r.replace(m3=4.0)
    assert (s.force_limit, s.coulomb, s.payload_mass, s.payload_offset) == (
        r.force_limit, r.coulomb, r.payload_mass, r.payload_offset)
    assert "payload_mass=0.5" in repr(r) and "coulomb" not in repr(Robot())


@pytest.mark.parametrize("call", ["simulate", "inverse_dynamics", "newton_euler", "run"])
def test_a_wrench_that_is_not_a_function_of_time_is_refused(call):
    fn = {"simulate": lambda w: simulate(R, lambda t, q, qd: np.zeros(3), [0.0, 0.01], [0, 0, 0],
                                         [0, 0, 0], wrench=w),
          "inverse_dynamics": lambda w: inverse_dynamics(R, LIFT, T, wrench=w),
          "newton_euler": lambda w: newton_euler(R, LIFT, T, wrench=w),
          "run": lambda w: pm.run(R, lambda t, q, qd: np.zeros(3), [0.0, 0.001], [0, 0, 0],
                                  [0, 0, 0], timestep=1e-4, wrench=w)}[call]
    with pytest.raises(TypeError, match=f"{call}: wrench must be a function of time"):
        fn((0.0, 1.0, 0.0))


@pytest.mark.parametrize("value, exc, words", [
    ((0.0, math.nan, 0.0), ValueError, "(0.0, nan, 0.0); it must be 3 finite numbers"),
    ((0.0, 1.0), ValueError, "it must be 3 finite numbers"),
    (5.0, TypeError, "is 5.0; it must be 3 finite numbers"),
    (("a", 0.0, 0.0), TypeError, "3 finite real numbers"),
])
def test_a_wrench_returning_a_bad_value_names_the_time_and_the_value(value, exc, words):
    # good until t = 0.05 s, then the bad value: the error names the first time it is seen
    def w(t):
        return (0.0, 0.0, 0.0) if t < 0.05 else value
    with pytest.raises(exc, match="simulate: the wrench at t = 0.0[5-9]") as info:
        simulate(R.replace(m1=1.0), lambda t, q, qd: bias_forces(R, [0, 0, 0], [0, 0, 0]),
                 np.linspace(0.0, 0.1, 3), [0, 0, 0], [0, 0, 0], wrench=w)
    assert words in str(info.value)
    with pytest.raises(exc, match=r"inverse_dynamics: the wrench at t = 0.1 s"):
        inverse_dynamics(R, LIFT, [0.0, 0.1], wrench=w)


def test_wrench_values_at_states_are_checked():
    with pytest.raises(ValueError, match="bias_forces: wrench must be finite, got nan"):
        bias_forces(R, [0, 0, 0], [0, 0, 0], wrench=[0.0, math.nan, 0.0])
    with pytest.raises(ValueError, match=r"wrench must have shape \(3,\) or \(2, 3\)"):
        bias_forces(R, np.zeros((2, 3)), np.zeros((2, 3)), wrench=np.zeros((3, 3)))


def test_the_matrix_route_refuses_what_it_does_not_model():
    with pytest.raises(ValueError, match="method='matrix' is the paper's robot"):
        inverse_dynamics(Robot(coulomb=1.0), LIFT, T, method="matrix")


def test_the_sampled_loop_refuses_bad_periods_times_and_controllers():
    from prp3lib.control import sampling_study
    from prp3lib.linearisation import (closed_loop_matrix, sampled_loop_matrix, sampling_stability,
                                       spectral_radius, stable_period_limit, zoh)
    ctl = ComputedForce(R, PoseTrajectory([0, 0, 0]), wn=20.0)
    with pytest.raises(ValueError, match="sampled_loop_matrix: period must be > 0, got 0.0"):
        sampled_loop_matrix(R, ctl, 0.0)
    with pytest.raises(ValueError, match="sampled_loop_matrix: period must be > 0, got -0.01"):
        sampled_loop_matrix(R, ctl, -0.01)
    with pytest.raises(ValueError, match="sampled_loop_matrix: period must be finite, got nan"):
        sampled_loop_matrix(R, ctl, math.nan)
    with pytest.raises(TypeError, match="sampled_loop_matrix: period must be a real number, got "
                                        "the string"):
        sampled_loop_matrix(R, ctl, "0.01")
    with pytest.raises(ValueError, match=r"spectral_radius: periods\[1\] must be finite, got inf"):
        spectral_radius(R, ctl, [0.01, math.inf])
    with pytest.raises(ValueError, match=r"sampling_stability: periods\[0\] must be > 0"):
        sampling_stability(R, LIFT, [0.0])
    with pytest.raises(ValueError, match="spectral_radius: periods is empty"):
        spectral_radius(R, ctl, [])
    with pytest.raises(ValueError, match="closed_loop_matrix: t must be finite, got nan"):
        closed_loop_matrix(R, ctl, t=math.nan)
    with pytest.raises(TypeError, match="stable_period_limit: controller must be a "
                                        "prp3lib.control.ComputedForce or JointPD, got function"):
        stable_period_limit(R, lambda t, q, qd: np.zeros(3))
    with pytest.raises(TypeError, match="robot must be a prp3lib.Robot"):
        spectral_radius(None, ctl, 0.01)
    with pytest.raises(PRP3Error, match="the continuous closed loop is not stable"):
        stable_period_limit(R, JointPD(R, PoseTrajectory([0, 0, 0]), 100.0, 0.0))   # no damping
    with pytest.raises(ValueError, match="stable_period_limit: rtol must be below 0.1"):
        stable_period_limit(R, ctl, rtol=0.5)
    with pytest.raises(ValueError, match="zoh: period must be > 0"):
        zoh([[0.0]], [[1.0]], 0.0)
    with pytest.raises(ValueError, match=r"zoh: H must be square \(n, n\) and B \(n, m\)"):
        zoh([[0.0, 1.0]], [[1.0]], 0.1)
    with pytest.raises(ValueError, match="zoh: H and B must be finite"):
        zoh([[math.nan]], [[1.0]], 0.1)
    with pytest.raises(TypeError, match="sampling_study: law must be a callable"):
        sampling_study(R, LIFT, [0.01], law=3)


@pytest.mark.parametrize("bad", ["no", 2, None, 0.0])
def test_check_flag_is_a_bool(bad):
    """``check=`` of the state calls is True or False; anything else is refused by name."""
    from prp3lib.dynamics import actuator_forces, forward_dynamics, slider_states
    from prp3lib.geometry import leg_geometry
    from prp3lib.kinematics import inverse_kinematics
    from prp3lib.newton_euler import leg_kinematics
    from prp3lib.trajectory import PoseTrajectory
    robot, q, z = Robot(), [0.0, 0.0, 0.2], [0.0, 0.0, 0.0]
    calls = {
        "actuator_forces": lambda: actuator_forces(robot, q, z, z, check=bad),
        "forward_dynamics": lambda: forward_dynamics(robot, q, z, z, check=bad),
        "slider_states": lambda: slider_states(robot, q, z, check=bad),
        "leg_geometry": lambda: leg_geometry(robot, np.array([q]).T, check=bad),
        "inverse_kinematics": lambda: inverse_kinematics(robot, PoseTrajectory(q), [0.0], check=bad),
        "leg_kinematics": lambda: leg_kinematics(robot, np.array([q]).T, np.array([z]).T, np.array([z]).T, check=bad),
    }
    for name, call in calls.items():
        with pytest.raises(TypeError, match=f"{name}: check must be True or False"):
            call()
