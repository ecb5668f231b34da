"""Sampled-data control: simulate(..., control_period=T), prp3lib.mujoco.run and track with a
zero-order hold, the law's call count, and the slider-only SliderFeedback controller."""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, Robot
from prp3lib import mujoco as pm
from prp3lib.control import ComputedForce, SliderFeedback, tracking_error
from prp3lib.dynamics import bias_forces, sample_times, simulate
from prp3lib.geometry import leg_geometry

ROBOT = Robot()
PERIOD = 0.002                         # 500 Hz
LIFT = CosineTrajectory(y_amp=0.025)
TURN = CosineTrajectory(phi_amp=math.pi / 12)


class Counting:
    """A law that records the times it is called at."""

    def __init__(self, law):
        self.law, self.times = law, []

    def __call__(self, t, q, qd):
        self.times.append(t)
        return self.law(t, q, qd)


def test_sample_times_by_hand():
    assert np.allclose(sample_times(0.0, 0.01, 0.002), [0.0, 0.002, 0.004, 0.006, 0.008])
    assert np.allclose(sample_times(1.0, 1.005, 0.002), [1.0, 1.002, 1.004])
    assert len(sample_times(0.0, 3.0, 0.002)) == 1500
    for bad, exc in ((0.0, ValueError), (-0.1, ValueError), (math.nan, ValueError),
                     ("0.002", TypeError), (True, TypeError)):
        with pytest.raises(exc, match="control_period"):
            sample_times(0.0, 1.0, bad)


def test_the_law_is_called_once_per_control_instant_and_held():
    law = Counting(ComputedForce(ROBOT, LIFT, wn=20.0))
    t = np.linspace(0.0, 0.05, 11)              # outputs every 5 ms, instants every 2 ms
    sim = simulate(ROBOT, law, t, [0, 0, 0], [0, 0, 0], control_period=PERIOD)
    assert len(law.times) == 25 == sim.stats["law_calls"]
    assert np.allclose(law.times, PERIOD * np.arange(25), atol=1e-15)
    # the held force at an output time is the one computed at the last instant before it
    again = ComputedForce(ROBOT, LIFT, wn=20.0)
    for k in (2, 5, 10):
        tk = max(s for s in law.times if s <= t[k] + 1e-12)   # at the end: the last instant, 0.048 s
        j = int(round(tk / PERIOD))
        # the state at t_k is not an output: recompute the law's value there from a run to t_k
        sub = simulate(ROBOT, again, [0.0, tk], [0, 0, 0], [0, 0, 0], control_period=PERIOD) if j else None
        q, qd = (sub.q[-1], sub.qd[-1]) if j else (np.zeros(3), np.zeros(3))
        assert np.allclose(sim.f10[k], again(tk, q, qd), rtol=1e-9, atol=1e-9)


def test_none_keeps_the_continuous_law():
    law = Counting(ComputedForce(ROBOT, LIFT, wn=20.0))
    t = np.linspace(0.0, 0.05, 6)
    a = simulate(ROBOT, law, t, [0, 0, 0], [0, 0, 0])
    b = simulate(ROBOT, ComputedForce(ROBOT, LIFT, wn=20.0), t, [0, 0, 0], [0, 0, 0], control_period=None)
    assert np.array_equal(a.q, b.q) and len(law.times) > 6 * 10     # every integrator stage
    held = simulate(ROBOT, ComputedForce(ROBOT, LIFT, wn=20.0), t, [0, 0, 0], [0, 0, 0],
                    control_period=0.01)
    assert np.abs(held.q - a.q).max() > 1e-9          # holding changes the motion


def test_a_constant_law_is_the_same_held_or_not():
    f = bias_forces(ROBOT, [0.01, 0, 0], [0, 0, 0]) + 0.5
    t = np.linspace(0.0, 0.1, 11)
    a = simulate(ROBOT, lambda s, q, qd: f, t, [0.01, 0, 0], [0, 0, 0])
    b = simulate(ROBOT, lambda s, q, qd: f, t, [0.01, 0, 0], [0, 0, 0], control_period=0.003)
    assert np.abs(a.q - b.q).max() < 1e-9


@pytest.mark.parametrize("traj", [LIFT, TURN], ids=["lift", "rotation"])
def test_simulate_and_mujoco_agree_under_the_same_sampled_controller(traj):
    t = np.linspace(0.0, 3.0, 301)
    law_s, law_m = Counting(ComputedForce(ROBOT, traj, wn=20.0)), Counting(ComputedForce(ROBOT, traj, wn=20.0))
    sim = simulate(ROBOT, law_s, t, [0, 0, 0], [0, 0, 0], control_period=PERIOD)
    mj = pm.run(ROBOT, law_m, t, [0, 0, 0], [0, 0, 0], control_period=PERIOD, timestep=1e-4)
    assert len(law_s.times) == len(law_m.times) == 1500
    assert np.allclose(law_s.times, law_m.times, rtol=0, atol=1e-12)
    diff = np.abs(sim.q - mj.q).max(axis=0)
    assert diff[:2].max() < 1e-8 and diff[2] < 1e-8, diff
    # and the hold is visible: the sampled loop tracks worse than the continuous one
    err = np.abs(tracking_error(sim, traj)).max(axis=0)
    assert err.max() > 1e-8


def test_run_with_a_continuous_law_calls_it_every_step_and_refuses_bad_periods():
    f = bias_forces(ROBOT, [0, 0, 0], [0, 0, 0])
    law = Counting(lambda t, q, qd: f)
    res = pm.run(ROBOT, law, [0.0, 0.001], [0, 0, 0], [0, 0, 0], timestep=1e-4)
    assert len(law.times) == 10 and res.q.shape == (2, 3)
    with pytest.raises(ValueError, match="whole number of MuJoCo time steps"):
        pm.run(ROBOT, law, [0.0, 0.01], [0, 0, 0], [0, 0, 0], control_period=0.00015, timestep=1e-4)
    with pytest.raises(ValueError, match="control_period"):
        pm.run(ROBOT, law, [0.0, 0.01], [0, 0, 0], [0, 0, 0], control_period=-1.0, timestep=1e-4)
    with pytest.raises(TypeError, match="law must be a callable"):
        pm.run(ROBOT, None, [0.0, 0.01], [0, 0, 0], [0, 0, 0])


def test_track_holds_its_forces():
    tr = pm.track(ROBOT, LIFT, 0.02, kp=1e4, kd=200.0, timestep=1e-4, every=5, control_period=0.001)
    # records every 0.5 ms, instants every 1 ms: two records per instant share the force
    assert np.array_equal(tr.f10[0], tr.f10[1]) and not np.array_equal(tr.f10[1], tr.f10[2])
    cont = pm.track(ROBOT, LIFT, 0.02, kp=1e4, kd=200.0, timestep=1e-4, every=5)
    assert not np.array_equal(cont.f10[0], cont.f10[1])
    with pytest.raises(ValueError, match="track: control_period"):
        pm.track(ROBOT, LIFT, 0.02, timestep=1e-4, control_period=0.00015)


# ---------------------------------------------------------------- SliderFeedback
def test_slider_feedback_rebuilds_the_exact_state_without_noise():
    fb = SliderFeedback(ROBOT, ComputedForce(ROBOT, LIFT, wn=20.0))
    t = np.linspace(0.0, 0.5, 251)               # outputs at every instant
    sim = simulate(ROBOT, fb, t, [0, 0, 0], [0, 0, 0], control_period=PERIOD)
    q_hat, qd_hat = np.array(fb.log["q"]), np.array(fb.log["qd"])
    assert np.abs(q_hat - sim.q[:-1]).max() < 1e-13          # forward kinematics of exact readings
    diff = np.diff(sim.q[:-1], axis=0) / PERIOD                # the stated filter with tau = 0
    assert np.abs(qd_hat[1:] - diff).max() < 1e-10
    assert np.abs(qd_hat[0]).max() == 0.0                      # qd0: at rest


def test_slider_feedback_low_pass_by_hand():
    fb = SliderFeedback(ROBOT, lambda t, q, qd: np.asarray(qd), tau=0.004)
    y1 = 0.001
    fb(0.0, [0, 0, 0], None)
    out = fb(0.002, [0, y1, 0], None)
    # alpha = dt / (tau + dt) = 1/3 of the raw difference y1 / dt
    assert out[1] == pytest.approx(y1 / 0.002 / 3, rel=1e-9)
    with pytest.raises(ValueError, match="sampled controller"):
        fb(0.002, [0, y1, 0], None)


def test_slider_feedback_noise_and_quantisation():
    fb = SliderFeedback(ROBOT, lambda t, q, qd: np.zeros(3), noise=1e-5, seed=3)
    q = np.array([0.01, -0.02, 0.1])
    true = leg_geometry(ROBOT, q.reshape(3, 1)).lam10[0]
    dev = np.array([fb.measure(q) for _ in range(4000)]) - true
    assert dev.std() == pytest.approx(1e-5, rel=0.05) and abs(dev.mean()) < 1e-6
    fq = SliderFeedback(ROBOT, lambda t, q, qd: np.zeros(3), quantum=1e-4)
    lam = fq.measure(q)
    assert np.allclose(lam / 1e-4, np.round(lam / 1e-4), atol=1e-9)
    assert np.abs(lam - true).max() <= 0.5e-4 + 1e-15
    again = SliderFeedback(ROBOT, lambda t, q, qd: np.zeros(3), noise=1e-5, seed=3)
    fb.reset()
    assert np.array_equal(fb.measure(q), again.measure(q))


def test_slider_feedback_tracks_and_noise_costs_accuracy():
    t = np.linspace(0.0, 1.0, 101)
    errs = []
    for noise in (0.0, 1e-6, 1e-5):
        fb = SliderFeedback(ROBOT, ComputedForce(ROBOT, LIFT, wn=20.0), noise=noise, tau=0.004, seed=1)
        sim = simulate(ROBOT, fb, t, [0, 0, 0], [0, 0, 0], control_period=PERIOD)
        errs.append(np.abs(tracking_error(sim, LIFT)[:, :2]).max())
    assert errs[0] < 5e-5 and errs[0] < errs[1] < errs[2] < 1e-3, errs


@pytest.mark.parametrize("kw, exc", [(dict(noise=-1.0), ValueError), (dict(quantum=math.inf), ValueError),
                                     (dict(tau="1"), TypeError)])
def test_slider_feedback_refuses_bad_parameters(kw, exc):
    with pytest.raises(exc, match="SliderFeedback"):
        SliderFeedback(ROBOT, lambda t, q, qd: np.zeros(3), **kw)


def test_sampling_study_finds_the_limit_of_one_axis():
    from prp3lib.control import largest_stable_period, sampling_study
    st = sampling_study(ROBOT, LIFT, [0.02, 0.04, 0.06], n=31)
    assert st.t_max == largest_stable_period(400.0, 40.0) == 0.05
    assert st.failure[0] is None and st.failure[1] is None and "simulate" in st.failure[2]
    assert st.continuous[0] < st.error_G[0] < st.error_G[1] < 1e-5 and st.error_G[2] == math.inf
    with pytest.raises(ValueError, match="control_period"):
        sampling_study(ROBOT, LIFT, [0.0], n=3)
