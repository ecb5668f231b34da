"""The earliest failing sample is reported, whatever the check, and every crossing is found."""

import math

import numpy as np
import pytest

from prp3lib import (CosineTrajectory, PRP3Error, QuinticTrajectory, Robot, SingularityError,
                     WorkspaceError, inverse_dynamics, inverse_kinematics)
from prp3lib.newton_euler import leg_kinematics, newton_euler
from prp3lib.trajectory import evaluate_motion

R = Robot()


def _independent_first_failures(traj, t):
    """First sample out of stroke and first singular sample, from newton_euler's own leg kinematics."""
    _, q, qd, qdd = evaluate_motion(traj, t)
    lk = leg_kinematics(R, q[:, :1], qd[:, :1], qdd[:, :1])       # sample 0 is regular
    assert lk.lam10.shape == (1, 3)
    lo, hi = -R.l0 / math.sqrt(3), 2 * R.l0 / math.sqrt(3)
    out = np.zeros(t.size, bool)
    for k in range(t.size):
        u = q[2, k] - math.pi / 3
        if abs(math.sin(u)) < 1e-3 or abs(math.sqrt(3) * math.tan(u / 2)) < 1e-3:
            break
        lk = leg_kinematics(R, q[:, k:k + 1], qd[:, k:k + 1], qdd[:, k:k + 1])
        lam = np.concatenate([lk.lam10[0], lk.lam32[0]])
        out[k] = (lam < lo).any() or (lam > hi).any()
    return int(np.argmax(out)) if out.any() else None


@pytest.mark.parametrize("call", [inverse_kinematics, inverse_dynamics, newton_euler])
def test_workspace_before_the_singularity(call):
    """x* = 0.1, phi* = pi/6 on 301 samples: the strokes are left long before phi reaches pi/3."""
    traj, t = CosineTrajectory(x_amp=0.1, phi_amp=np.pi / 6), np.linspace(0.0, 3.0, 301)
    k = _independent_first_failures(traj, t)
    assert k is not None and 1.6 < t[k] < 1.7
    with pytest.raises(WorkspaceError) as info:
        call(R, traj, t)
    err = info.value
    assert err.index == k and err.time == pytest.approx(t[k])
    assert f"at t = {t[k]:.3g} s (sample {k})" in str(err)
    # the later singularities are kept, by sample
    kinds = [getattr(e, "kind", None) for e in err.later]
    assert kinds[-2:] == ["type II", "type I"] and err.later[-1].time == pytest.approx(2.95)
    # every sample before passes every check
    call(R, traj, t[:k])


def test_all_failing_at_the_sample_are_named():
    """y* = -0.2: at the first failing sample two collars leave their edges at once (by symmetry)."""
    traj, t = CosineTrajectory(y_amp=-0.2), np.linspace(0.0, 3.0, 301)
    with pytest.raises(WorkspaceError) as info:
        inverse_kinematics(R, traj, t)
    err = info.value
    legs = {err.leg} | {e.leg for e in err.also}
    text = str(err)
    assert len(legs) >= 2 and "at the same sample also" in text
    for e in err.also:
        assert e.index == err.index and f"leg {e.leg}" in text


@pytest.mark.parametrize("amp, t", [(np.pi, [0.0, 3.0]), (0.6, [0.0, 6.0]), (0.6, [0.0, 4.0, 6.0]),
                                    (-np.pi, [0.0, 3.0]), (2.0, [0.0, 1.0, 6.0])])
def test_crossings_between_two_samples_whatever_their_count(amp, t):
    """phi passes pi/3 + k pi an even number of times between two samples: still refused."""
    traj = CosineTrajectory(phi_amp=amp)
    t = np.array(t)
    phi = traj.evaluate(t)[0][2]
    assert np.all(np.abs(np.sin(phi - np.pi / 3)) > 1e-3)       # no sample near a singular pose
    fine = traj.evaluate(np.linspace(t[0], t[-1], 100001))[0][2]
    s = np.sin(fine - np.pi / 3)
    assert (np.signbit(s[1:]) != np.signbit(s[:-1])).sum() >= 2  # the premise, sampled finely
    for call in (inverse_kinematics, inverse_dynamics, newton_euler):
        with pytest.raises(SingularityError, match="crossed between") as info:
            call(R, traj, t)
        assert info.value.kind == "type I"


def test_the_reported_crossing_is_the_first_step():
    traj, t = CosineTrajectory(phi_amp=0.6), np.array([0.0, 1.0, 4.0, 6.0])
    with pytest.raises(SingularityError) as info:
        inverse_kinematics(R, traj, t)
    # phi(1) = 0.3 < pi/3 < phi(3) = 1.2: the step [1, 4] holds the turn at t = 3
    assert info.value.index == 2 and "between t = 1 s and t = 4 s" in str(info.value)


def test_quintic_law_crossing():
    traj = QuinticTrajectory(phi_amp=np.pi)     # 0 -> 2 pi, monotone
    with pytest.raises(SingularityError, match="2 of them"):
        inverse_kinematics(R, traj, [0.0, 3.0])


class _OutAndBack:
    """A user trajectory (no phi_bounds): phi = a sin(pi t / T), out to a and back to 0."""

    def __init__(self, a, T=2.0):
        self.a, self.T = a, T

    def evaluate(self, t):
        t = np.asarray(t, float)
        w = np.pi / self.T
        z = np.zeros_like(t)
        phi = self.a * np.sin(w * t)
        return (np.stack([z, z, phi]), np.stack([z, z, self.a * w * np.cos(w * t)]),
                np.stack([z, z, -self.a * w * w * np.sin(w * t)]))


def test_user_trajectory_out_and_back_is_found_by_refinement():
    traj = _OutAndBack(1.2)                     # passes pi/3 twice between t = 0 and t = 2
    with pytest.raises(SingularityError, match="crossed between t = 0 s and t = 2 s"):
        inverse_kinematics(R, traj, [0.0, 2.0])
    with pytest.raises(SingularityError):
        newton_euler(R, traj, [0.0, 2.0])
    # far from any singular orientation there is nothing to refine and nothing refused
    kin = inverse_kinematics(R, _OutAndBack(0.3), [0.0, 2.0])
    assert kin.checked


def test_no_false_alarm_near_but_not_at_the_singular_orientation():
    traj = CosineTrajectory(phi_amp=0.5)        # phi up to 1.0 rad < pi/3
    for t in ([0.0, 3.0], np.linspace(0.0, 6.0, 7), np.linspace(0.0, 3.0, 301)):
        inverse_dynamics(R, traj, t)
    inverse_kinematics(R, _OutAndBack(1.0), np.linspace(0.0, 2.0, 5))


def test_error_attributes_are_documented_types():
    with pytest.raises(PRP3Error) as info:
        inverse_kinematics(R, CosineTrajectory(x_amp=0.1, phi_amp=np.pi / 6), np.linspace(0, 3, 301))
    assert isinstance(info.value.also, tuple) and isinstance(info.value.later, tuple)
