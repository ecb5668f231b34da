"""A motion that steps over a singularity between two samples is refused, not computed."""

import math

import numpy as np
import pytest

from prp3lib import CosineTrajectory, Robot, SingularityError, inverse_dynamics, inverse_kinematics


def test_type_i_stepped_over_is_caught():
    # phi = 0.6 (1 - cos(pi t / 3)) passes pi/3 near t = 2.30 s; with 301 samples no
    # sample lies within the type I tolerance (|sin(phi - pi/3)| >= 1.3e-3 at the two
    # neighbours), yet the motion goes through the singular orientation.
    traj = CosineTrajectory(phi_amp=0.6)
    t = np.linspace(0.0, 3.0, 301)
    phi = traj.evaluate(t)[0][2]
    D = np.sin(phi - math.pi / 3)
    assert np.abs(D).min() > 1e-3                       # the premise: no sample in the band
    with pytest.raises(SingularityError) as info:
        inverse_dynamics(Robot(), traj, t)
    err = info.value
    assert err.kind == "type I"
    k = err.index
    assert D[k - 1] * D[k] < 0                          # the first sample past the crossing
    assert "crossed between t = 2.3 s and t = 2.31 s" in str(err)


def test_fine_sampling_finds_the_singularity_itself():
    t = np.linspace(2.29, 2.31, 2001)
    phi = CosineTrajectory(phi_amp=0.6).evaluate(t)[0][2]
    k1 = int(np.argmax(np.abs(np.sin(phi - math.pi / 3)) < 1e-3))        # type I band
    k2 = int(np.argmax(np.abs(3 ** 0.5 * np.tan((phi - math.pi / 3) / 2)) < 1e-3))  # type II band
    assert k2 < k1                     # det K enters its (wider) band first: reported first
    with pytest.raises(SingularityError, match="type II singularity at t = 2.30") as info:
        inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.6), t)
    assert info.value.index == k2
    with pytest.raises(SingularityError, match="type I singularity at t = 2.30") as info:
        inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.6), t[k1:])
    assert info.value.index == 0 and info.value.kind == "type I"


def test_no_crossing_no_error():
    kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.5), np.linspace(0, 3, 301))
    assert kin.lam10.shape == (301, 3)                   # phi stays below 1 rad < pi/3
    assert np.all(np.sin(kin.q[2] - math.pi / 3) < 0)


def test_grid_of_poses_is_not_a_motion():
    # without times (a grid), the order of the samples means nothing: no crossing check
    from prp3lib.geometry import leg_geometry
    q = np.array([[0.0, 0.0], [0.0, 0.0], [0.9, 1.2]])   # on both sides of pi/3
    g = leg_geometry(Robot(), q)
    assert g.lam10.shape == (2, 3)
