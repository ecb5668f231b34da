# Kept whole (over 600 lines): the MJCF model and the checks that run it change together.
r"""The robot as a MuJoCo model: an independent check of the dynamics (beyond the paper).

:func:`model_xml` writes an MJCF model of a :class:`~prp3lib.robot.Robot`:

* the world frame is the base frame :math:`Ox_0y_0z_0` (:math:`z_0` out of the
  plane), gravity is :math:`-g\,y_0`;
* leg A's chain is a kinematic tree: ``slider_A`` (slide joint ``lam10_A``
  along :math:`e_A`), ``collar_A`` (hinge ``phi21_A`` about :math:`z_0` at
  :math:`A_2`), ``platform`` (slide joint ``lam32_A`` along edge A; its frame
  is the platform's, at G, aligned with the base frame at the central
  configuration; site ``G``), then ``collar_B`` and ``collar_C`` on the
  platform (slide joints ``lam32_B``, ``lam32_C`` along their edges);
  ``slider_B`` and ``slider_C`` slide on their rails;
* legs B and C are closed by ``connect`` equality constraints ``pin_B``,
  ``pin_C`` at their revolute joints :math:`A_2` (collar to slider);
* actuators ``slider_A``, ``slider_B``, ``slider_C`` apply a force (N) along
  each rail :math:`e_i`;
* the masses and inertias are the Robot's (a plate's inertia tensor
  ``(J/2, J/2, J)`` about its centre, which MuJoCo's triangle inequality
  accepts); the initial state is the central configuration at rest.

Every joint coordinate equals the library's: ``lam10_i`` is
:math:`\lambda_{10}^i`, ``phi21_A`` is :math:`\phi`, ``lam32_i`` is
:math:`\lambda_{32}^i`. MuJoCo's constraints are soft: ``solref`` gives
them a time constant and ``solimp`` an impedance (at most 0.9999); with
``refsafe`` on, MuJoCo raises a time constant below two timesteps to two
timesteps, so the model turns it off and uses one timestep.

A real robot's forces (past the paper) in the model, each the library's law:

* a payload is a body ``payload`` welded to the platform (no joint) at its
  offset from G, with its mass and its inertia about its own centre;
* viscous rail friction is the ``damping`` of the joints ``lam10_i``
  (MuJoCo's passive force :math:`-c_v\dot\lambda_{10}`, in every stage of
  its integrator); the smoothed Coulomb force
  :math:`-F_c\tanh(\dot\lambda_{10}/v_\epsilon)` is added to the passive
  forces by a ``mjcb_passive`` callback, installed only while :func:`run` or
  :func:`track` steps a robot with Coulomb friction (MuJoCo's own
  ``frictionloss`` is a dry-friction constraint, not this smooth law);
* a force limit is the motors' ``ctrlrange`` (MuJoCo clamps the control),
  and :func:`run` records the clipped forces, as ``simulate`` does;
* a wrench applied to the platform (:func:`run`'s ``wrench``) is
  ``xfrc_applied`` on the body ``platform`` (at its centre G), evaluated at
  the middle of each time step.
"""

from __future__ import annotations

import contextlib
import math

import numpy as np

from .checks import MAX_SAMPLES, count, positive, real_number
from .errors import PRP3Error, SingularityError, WorkspaceError
from .geometry import TOL_TYPE_I, leg_geometry
from .robot import ALPHA, LEGS, SQRT3, Robot
from .trajectory import PoseTrajectory
from .velocities import TOL_TYPE_II

__all__ = ["model_xml", "load", "joint_dofs", "joint_state", "set_pose", "platform_pose", "pin_forces",
           "rigid_forces", "Tracking", "track", "run", "coulomb_friction"]

#: Joints in the order of the model's degrees of freedom (the tree's order).
JOINTS = ("lam10_A", "phi21_A", "lam32_A", "lam32_B", "lam32_C", "lam10_B", "lam10_C")

#: MuJoCo's integrators (the ``integrator`` option of :func:`model_xml`).
INTEGRATORS = ("Euler", "RK4", "implicit", "implicitfast")


def _mujoco():
    try:
        import mujoco
    except ImportError as exc:      # pragma: no cover - the package is a pinned requirement
        raise ImportError("prp3lib.mujoco needs the 'mujoco' package (see requirements.txt)") from exc
    return mujoco


def _v(*xs):
    return " ".join(repr(float(x)) for x in xs)


def _plate(m, J):
    """MJCF inertial of a planar body: mass m, J about z, (J/2, J/2, J) (at least a tiny J)."""
    J = max(J, 1e-9)
    return f'<inertial pos="0 0 0" mass="{_v(m)}" diaginertia="{_v(J / 2, J / 2, J)}"/>'


def model_xml(robot: Robot, *, timestep=2e-5, integrator="RK4", timeconst=None, impedance=0.9999):
    r"""MJCF text of the robot (see the module's description).

    Parameters
    ----------
    robot : Robot
    timestep : float
        MuJoCo's time step (s).
    integrator : str
        MuJoCo's integrator (``"RK4"``, ``"Euler"``, ``"implicit"``, ...).
    timeconst : float, optional
        Time constant of the constraints (s), default one timestep (with
        ``refsafe`` off), critically damped.
    impedance : float
        Constraint impedance, ``solimp = (impedance, impedance, ...)``, < 1.

    Notes
    -----
    Beyond the paper: the geometry of eq. (1), (8)-(10) at the central
    configuration.

    Examples
    --------
    >>> xml = model_xml(Robot())
    >>> xml.count("<body "), 'gravity="0.0 -9.81 0.0"' in xml
    (7, True)
    """
    if not isinstance(robot, Robot):
        raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")
    timestep = positive(timestep, "timestep", "model_xml")
    impedance = positive(impedance, "impedance", "model_xml")
    if impedance >= 1.0:
        raise ValueError(f"model_xml: impedance must be < 1 (MuJoCo's limit 0.9999), got {impedance}")
    if integrator not in INTEGRATORS:
        raise ValueError(f"model_xml: integrator must be one of {', '.join(INTEGRATORS)}, "
                         f"got {integrator!r}")
    tc = timestep if timeconst is None else positive(timeconst, "timeconst", "model_xml")
    g0 = leg_geometry(robot, np.zeros((3, 1)))
    A1 = np.stack([g0.rx[0], g0.ry[0]], axis=1)          # A1 - G with G = O at the centre
    d0 = np.stack([g0.dx[0], g0.dy[0]], axis=1)
    e = robot.e
    J1 = robot.m1 * 1e-4                                   # a slider never turns: any valid inertia
    solref, solimp = _v(tc, 1.0), _v(impedance, impedance, 0.001, 0.5, 2)

    def collar(i):
        return (f'<body name="collar_{LEGS[i]}" pos="{_v(*A1[i], 0)}">'
                f'<joint name="lam32_{LEGS[i]}" type="slide" axis="{_v(*(-d0[i]), 0)}"/>'
                f'{_plate(robot.m2, robot.J2)}<site name="A2_{LEGS[i]}"/></body>')

    def slider(i, inner=""):
        return (f'<body name="slider_{LEGS[i]}" pos="{_v(*A1[i], 0)}">'
                f'<joint name="lam10_{LEGS[i]}" type="slide" axis="{_v(*e[i], 0)}"'
                f' damping="{_v(robot.viscous[i])}"/>'
                f'{_plate(robot.m1, J1)}{inner}</body>')

    payload = (f'<body name="payload" pos="{_v(*robot.payload_offset, 0)}">'
               f'{_plate(robot.payload_mass, robot.payload_inertia)}<site name="P"/></body>'
               if robot.has_payload else "")
    platform = (f'<body name="platform" pos="{_v(*(-A1[0]), 0)}">'
                f'<joint name="lam32_A" type="slide" axis="{_v(*d0[0], 0)}"/>'
                f'{_plate(robot.m3, robot.J3)}<site name="G"/>{collar(1)}{collar(2)}'
                f'{payload}</body>')

    def motor(i):
        lim = robot.force_limit[i]
        rng = (f' ctrllimited="true" ctrlrange="{_v(-lim, lim)}"' if math.isfinite(lim) else "")
        return f'<motor name="slider_{LEGS[i]}" joint="lam10_{LEGS[i]}"{rng}/>'

    collar_a = (f'<body name="collar_A"><joint name="phi21_A" type="hinge" axis="0 0 1"/>'
                f'{_plate(robot.m2, robot.J2)}<site name="A2_A"/>{platform}</body>')
    return f"""<mujoco model="prp3">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="{_v(timestep)}" gravity="{_v(0, -robot.g, 0)}" integrator="{integrator}"
          tolerance="1e-14" iterations="200">
    <flag contact="disable" refsafe="disable"/>
  </option>
  <worldbody>
    {slider(0, collar_a)}
    {slider(1)}
    {slider(2)}
  </worldbody>
  <equality>
    <connect name="pin_B" body1="collar_B" body2="slider_B" anchor="0 0 0" solref="{solref}" solimp="{solimp}"/>
    <connect name="pin_C" body1="collar_C" body2="slider_C" anchor="0 0 0" solref="{solref}" solimp="{solimp}"/>
  </equality>
  <actuator>
    {motor(0)}
    {motor(1)}
    {motor(2)}
  </actuator>
</mujoco>
"""


@contextlib.contextmanager
def coulomb_friction(robot: Robot, m):
    r"""While in the block, MuJoCo adds the rails' smoothed Coulomb force to the passive forces.

    :math:`-F_{c,i}\tanh(\dot\lambda_{10,i}/v_\epsilon)` on the joint
    ``lam10_i`` at every evaluation of the model (every stage of its
    integrator), through ``mujoco.set_mjcb_passive``; the callback in place
    before is restored at the end. Nothing is installed for a robot without
    Coulomb friction.

    Notes
    -----
    Past the paper: the friction law of :meth:`Robot.friction
    <prp3lib.robot.Robot.friction>` (its viscous part is the joints' ``damping``).

    Examples
    --------
    >>> r = Robot(coulomb=2.0)
    >>> m, d = load(r)
    >>> d.qvel[joint_dofs(m)[0]] = 0.1
    >>> with coulomb_friction(r, m):
    ...     _mujoco().mj_forward(m, d)
    >>> round(float(d.qfrc_passive[joint_dofs(m)[0]]), 6)
    -2.0
    """
    mujoco = _mujoco()
    if not any(robot.coulomb):
        yield
        return
    dof = joint_dofs(m)[[0, 5, 6]]
    Fc, ive = np.asarray(robot.coulomb), 1.0 / robot.friction_speed

    def passive(model, data):
        data.qfrc_passive[dof] -= Fc * np.tanh(data.qvel[dof] * ive)

    before = mujoco.get_mjcb_passive()
    mujoco.set_mjcb_passive(passive)
    try:
        yield
    finally:
        mujoco.set_mjcb_passive(before)


def load(robot: Robot, **options):
    """An ``MjModel`` and an ``MjData`` of :func:`model_xml` (same options).

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> m, d = load(Robot())
    >>> m.nv, m.nu, m.neq
    (7, 3, 2)
    """
    mujoco = _mujoco()
    m = mujoco.MjModel.from_xml_string(model_xml(robot, **options))
    return m, mujoco.MjData(m)


def joint_dofs(m):
    """Velocity addresses of ``JOINTS`` (the three slider joints first) in the model ``m``.

    Examples
    --------
    >>> m, d = load(Robot())
    >>> len(joint_dofs(m)) == len(JOINTS)
    True
    """
    mujoco = _mujoco()
    return np.array([m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)]
                     for j in JOINTS])


def joint_state(kin):
    r"""The model's (qpos, qvel, qacc), each (N, 7), from a :class:`~prp3lib.kinematics.Kinematics`.

    In the order of ``JOINTS``; every joint of this model has one
    coordinate, so positions and velocities share the addresses.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> qpos, qvel, qacc = joint_state(inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0.1]), [0.0]))
    >>> round(float(qpos[0, 1]), 3)
    0.1
    """
    def cols(lam10, phi, lam32):
        lam10, lam32 = np.asarray(lam10), np.asarray(lam32)
        return np.column_stack([lam10[:, 0], np.asarray(phi)[:, 0], lam32[:, 0], lam32[:, 1],
                                lam32[:, 2], lam10[:, 1], lam10[:, 2]])
    return (cols(kin.lam10, kin.phi21, kin.lam32), cols(kin.v10, kin.omega21, kin.v32),
            cols(kin.gamma10, kin.eps21, kin.gamma32))


def set_pose(robot: Robot, m, d, q, qd=(0.0, 0.0, 0.0)):
    """Put the model in the platform pose ``q`` with rates ``qd`` (each 3 values) and run mj_forward.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> m, d = load(Robot())
    >>> set_pose(Robot(), m, d, [0.01, 0.0, 0.0])
    >>> round(float(platform_pose(m, d)[0][0]), 6)
    0.01
    """
    from .kinematics import inverse_kinematics
    kin = inverse_kinematics(robot, PoseTrajectory(q, qd), [0.0])
    qpos, qvel, _ = joint_state(kin)
    dof = joint_dofs(m)
    d.qpos[dof], d.qvel[dof] = qpos[0], qvel[0]
    _mujoco().mj_forward(m, d)


def platform_pose(m, d):
    """Pose (xG, yG, phi) from site G and the hinge, and its rates, each (3,); runs mj_kinematics.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> m, d = load(Robot())
    >>> platform_pose(m, d)[0].tolist()
    [0.0, 0.0, 0.0]
    """
    mujoco = _mujoco()
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    sid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "G")
    jac = np.zeros((3, m.nv))
    mujoco.mj_jacSite(m, d, jac, None, sid)
    dof = joint_dofs(m)
    q = np.array([d.site_xpos[sid, 0], d.site_xpos[sid, 1], d.qpos[dof[1]]])
    v = jac @ d.qvel
    return q, np.array([v[0], v[1], d.qvel[dof[1]]])


def pin_forces(m, d):
    r"""Forces of the sliders on the collars at :math:`A_2` of legs B and C from MuJoCo's solver; (2, 2).

    Rows legs B, C; columns :math:`f_{21y}` (along :math:`y_1 = k\times e_i`)
    and :math:`f_{21z}` (along :math:`e_i`), N. Read from ``efc_force``: each
    ``connect`` has three rows (x, y, z of the force on ``body1``, the collar),
    found through ``efc_type`` and ``efc_id``. Call after ``mj_forward``.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> m, d = load(Robot())
    >>> mujoco = _mujoco()
    >>> mujoco.mj_forward(m, d)
    >>> pin_forces(m, d).shape
    (2, 2)
    """
    mujoco = _mujoco()
    out = np.zeros((2, 2))
    for r, name in enumerate(("pin_B", "pin_C")):
        eq = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, name)
        rows = np.flatnonzero((d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
                              & (d.efc_id[:d.nefc] == eq))
        F = d.efc_force[rows[:2]]
        a = ALPHA[r + 1]
        out[r] = (-math.sin(a) * F[0] + math.cos(a) * F[1], math.cos(a) * F[0] + math.sin(a) * F[1])
    return out


def rigid_forces(robot: Robot, kin):
    r"""f10, f21y, f21z (N), each (N, 3), by MuJoCo's inverse dynamics of the rigid tree.

    With MuJoCo's constraints off, ``mj_inverse`` gives the generalised forces
    that the tree needs for the planned joint accelerations; they are the
    actuator forces plus the pin forces of legs B and C through the pins'
    Jacobians (7 equations, 7 unknowns, solved per sample). Leg A's joint
    force at :math:`A_2` is the force that ``collar_A``'s subtree receives
    from its parent (``cfrc_int`` of ``mj_rnePostConstraint``) less the pin
    forces of legs B and C.

    Notes
    -----
    Beyond the paper: the quantities of eq. (23)-(25) by another solver.

    Examples
    --------
    >>> from prp3lib import Robot, PoseTrajectory, inverse_kinematics
    >>> f10, f21y, f21z = rigid_forces(Robot(), inverse_kinematics(Robot(), PoseTrajectory([0, 0, 0]), [0.0]))
    >>> f10.round(3).tolist()
    [[31.859, -8.496, -23.363]]
    """
    mujoco = _mujoco()
    m, d = load(robot)
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    dof = joint_dofs(m)
    qpos, qvel, qacc = joint_state(kin)
    body = {n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n)
            for n in ("collar_A", "collar_B", "collar_C", "slider_B", "slider_C")}
    e = robot.e
    y1 = np.stack([-e[:, 1], e[:, 0]], axis=1)
    n = qpos.shape[0]
    f10, f21y, f21z = np.zeros((3, n, 3))
    jp1, jp2 = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    A = np.zeros((m.nv, 7))
    for k in range(n):
        d.qpos[dof], d.qvel[dof], d.qacc[dof] = qpos[k], qvel[k], qacc[k]
        mujoco.mj_inverse(m, d)
        mujoco.mj_rnePostConstraint(m, d)
        A[:] = 0.0
        for j, name in enumerate(("lam10_A", "lam10_B", "lam10_C")):
            A[dof[JOINTS.index(name)], j] = 1.0
        for r, leg in enumerate("BC"):
            point = d.xpos[body[f"collar_{leg}"]]
            mujoco.mj_jac(m, d, jp1, None, point, body[f"collar_{leg}"])
            mujoco.mj_jac(m, d, jp2, None, point, body[f"slider_{leg}"])
            A[:, 3 + 2 * r:5 + 2 * r] = (jp1 - jp2)[:2].T
        x = np.linalg.solve(A, d.qfrc_inverse)
        F = np.array([d.cfrc_int[body["collar_A"], 3:5] - x[3:5] - x[5:7], x[3:5], x[5:7]])
        f10[k] = x[:3]
        f21y[k] = (F * y1).sum(axis=1)
        f21z[k] = (F * e).sum(axis=1)
    return f10, f21y, f21z


class Tracking:
    """Result of :func:`track`, sampled every ``every`` steps.

    Attributes
    ----------
    t : ndarray (N,)
    q : ndarray (N, 3)
        Platform pose from MuJoCo (xG, yG, phi).
    f10 : ndarray (N, 3)
        Forces applied in the step that starts at ``t`` (N).
    pd : ndarray (N, 3)
        Their PD part (N).
    pins : ndarray (N, 2, 2)
        :func:`pin_forces` at ``t``: legs B, C; f21y, f21z.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> tr = track(Robot(), PoseTrajectory([0, 0, 0]), 0.001, timestep=1e-4, every=5)
    >>> tr.t.tolist(), tr.pins.shape
    ([0.0, 0.0005, 0.001], (3, 2, 2))
    """

    __slots__ = ("t", "q", "f10", "pd", "pins")


def track(robot: Robot, traj, duration, *, kp=0.0, kd=0.0, every=100, model=None, feedforward=True,
          control_period=None, **options):
    r"""Drive MuJoCo with inverse-dynamics feedforward and a PD loop on the sliders.

    In the step from :math:`t_k` to :math:`t_k + h` the sliders receive
    :math:`f_{10}` of :func:`~prp3lib.virtual_work.inverse_dynamics` at the
    middle of the step (a force held from the start would lag by half a step,
    which the open-loop instability amplifies) plus
    :math:`k_p(\lambda_{10,d} - \lambda_{10}) + k_d(v_{10,d} - v_{10})` with
    the plan at :math:`t_k`.

    Parameters
    ----------
    robot : Robot
        The robot simulated and planned for.
    traj : trajectory
    duration : float
        Simulated time (s).
    kp, kd : float
        PD gains on the slider positions (N/m, N s/m).
    every : int
        Record every ``every`` steps.
    model : Robot, optional
        The robot whose inverse dynamics gives the feedforward (default
        ``robot``), to show a model error.
    feedforward : bool
        False leaves the PD loop alone.
    control_period : float, optional
        A sampled controller (s), a whole number of time steps: the forces
        (feedforward at the instant and PD on the state measured then) are
        computed at :math:`t_k = kT` and held until :math:`t_{k+1}`. ``None``:
        every step, with the mid-step feedforward.
    **options
        Passed to :func:`model_xml`.

    Returns
    -------
    Tracking

    Raises
    ------
    WorkspaceError, SingularityError
        When MuJoCo's robot leaves a stroke or comes within the tolerance of a
        type I or type II singularity (the library's tolerances), checked at
        every step: the error names the time, the step and the leg; its
        ``result`` is the :class:`Tracking` recorded up to there.
    PRP3Error
        When MuJoCo reports its simulation unstable.
    ValueError, TypeError
        For a duration or gains that are not finite and positive (gains >= 0),
        ``every`` not a positive integer, or more than ``MAX_SAMPLES`` steps.

    Notes
    -----
    Beyond the paper: the forces of eq. (23) applied to an independent model.
    The type II measure at each step is :math:`1 - \tfrac{2}{\sqrt3 l_0}\sum_i\lambda_{32}^i`
    (:func:`~prp3lib.velocities.type_ii_measure`) of MuJoCo's joints.

    Examples
    --------
    >>> from prp3lib import Robot, CosineTrajectory
    >>> tr = track(Robot(), CosineTrajectory(y_amp=0.025), 0.01, kp=1e4, kd=200.0, timestep=1e-4, every=10)
    >>> tr.q.shape, bool(abs(tr.q[:, 1] - CosineTrajectory(y_amp=0.025).evaluate(tr.t)[0][1]).max() < 1e-6)
    ((11, 3), True)
    """
    from .kinematics import inverse_kinematics
    from .virtual_work import inverse_dynamics
    mujoco = _mujoco()
    if not isinstance(robot, Robot):
        raise TypeError(f"track: robot must be a prp3lib.Robot, got {type(robot).__name__}")
    if model is not None and not isinstance(model, Robot):
        raise TypeError(f"track: model must be a prp3lib.Robot or None, got {type(model).__name__}")
    if not isinstance(feedforward, (bool, np.bool_)):
        raise TypeError(f"track: feedforward must be True or False, got {feedforward!r}")
    duration = positive(duration, "duration", "track")
    kp = real_number(kp, "kp", "track", minimum=0.0)
    kd = real_number(kd, "kd", "track", minimum=0.0)
    every = count(every, "every", "track")
    m, d = load(robot, **options)
    h = m.opt.timestep
    if duration / h > MAX_SAMPLES:
        raise ValueError(f"track: duration = {duration:g} s is more than {MAX_SAMPLES} steps of "
                         f"timestep = {h:g} s")
    nsteps = int(round(duration / h))
    if nsteps < 1:
        raise ValueError(f"track: duration = {duration:g} s is shorter than half a step "
                         f"(timestep = {h:g} s)")
    ts = np.arange(nsteps + 1) * h
    hold = 1 if control_period is None else _steps(control_period, h, "control_period", "track")
    ff = inverse_dynamics(robot if model is None else model, traj,
                          ts[:-1] + 0.5 * h if hold == 1 else ts[:-1]).f10
    if not feedforward:
        ff[:] = 0.0
    plan = inverse_kinematics(robot, traj, ts)
    qpos, qvel, _ = joint_state(plan)
    dof = joint_dofs(m)
    sl = dof[[0, 5, 6]]
    d.qpos[dof], d.qvel[dof] = qpos[0], qvel[0]
    lam_d, v_d = np.asarray(plan.lam10), np.asarray(plan.v10)
    rec = list(range(0, nsteps + 1, every))
    out = Tracking()
    out.t = ts[rec]
    out.q, out.f10, out.pd = np.zeros((3, len(rec), 3))
    out.pins = np.zeros((len(rec), 2, 2))
    watch = _Watch(robot, dof)
    with coulomb_friction(robot, m):
        return _track_steps(robot, m, d, nsteps, ts, every, hold, kp, kd, lam_d, v_d, ff, sl, out,
                            watch)


def _track_steps(robot, m, d, nsteps, ts, every, hold, kp, kd, lam_d, v_d, ff, sl, out, watch):
    """The stepping loop of :func:`track`."""
    mujoco = _mujoco()
    r = 0
    for k in range(nsteps + 1):
        err = watch(d, ts[k], k)
        if err is not None:
            out.t, out.q, out.f10, out.pd, out.pins = (a[:r] for a in (out.t, out.q, out.f10,
                                                                        out.pd, out.pins))
            err.result = out
            raise err
        if hold == 1 or k == 0 or (k % hold == 0 and k < nsteps):     # a control instant
            pd = kp * (lam_d[k] - d.qpos[sl]) + kd * (v_d[k] - d.qvel[sl])
            f = robot.saturate(pd + ff[min(k, nsteps - 1)])
            d.ctrl[:] = f
        if k % every == 0:
            mujoco.mj_forward(m, d)
            out.q[r] = platform_pose(m, d)[0]
            out.f10[r], out.pd[r], out.pins[r] = f, pd, pin_forces(m, d)
            r += 1
        if k < nsteps:
            mujoco.mj_step(m, d)
    return out


# ---------------------------------------------------------------- any force law, sampled
def _steps(value, h, what, fn="run"):
    """``value`` (s) as a whole number of MuJoCo steps of ``h`` s; ValueError if it is not one."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)) \
            or not math.isfinite(value) or value < 0 or (what == "control_period" and value == 0):
        raise ValueError(f"{fn}: {what} must be a finite time > 0 (s), got {value!r}")
    n = value / h
    k = int(round(n))
    if abs(n - k) > 1e-6 or (what == "control_period" and k == 0):
        raise ValueError(f"{fn}: {what} = {value:.9g} s is not a whole number of MuJoCo time steps "
                         f"({h:g} s); choose the timestep to divide it")
    return k


def run(robot: Robot, law, t, q0, qd0, *, control_period=None, wrench=None, **options):
    r"""Drive the MuJoCo model with any force law that :func:`prp3lib.dynamics.simulate` takes.

    Parameters
    ----------
    robot : Robot
    law : callable
        ``law(t, q, qd) -> (3,)`` slider forces (N) for the pose and rates measured
        on the model (:func:`platform_pose`), the same callable as simulate's.
    t : array_like (N,)
        Increasing output times (s), each a whole number of time steps from ``t[0]``.
    q0, qd0 : sequence of 3 floats
        Initial pose and rates (:func:`set_pose`).
    control_period : float, optional
        Sampling period T (s), a whole number of time steps: the law is called at
        :math:`t_k = t_0 + kT` (:func:`prp3lib.dynamics.sample_times`) and its output
        held until :math:`t_{k+1}`, as ``simulate(..., control_period=T)`` does.
        ``None``: the law is called at the start of every time step.
    wrench : callable, optional
        ``wrench(t) -> (Fex, Fey, Me)`` applied to the platform at G, as
        ``simulate`` takes it (evaluated at the middle of each time step).
    **options
        Passed to :func:`model_xml` (``timestep``, ``integrator``, ...).

    Returns
    -------
    prp3lib.dynamics.Simulation
        ``t``, ``q``, ``qd``, ``f10`` (the forces held at ``t``, clipped at the
        robot's force limit), ``saturated_time`` (s per actuator, the held
        steps whose force the limit clipped), and ``stats`` with
        ``law_calls``, ``steps`` and ``control_period``.

    Raises
    ------
    WorkspaceError, SingularityError
        When MuJoCo's robot leaves a stroke or comes within the tolerance of a
        singularity (checked at every step, as :func:`track` does); ``result`` holds
        what was recorded up to there.

    Notes
    -----
    Beyond the paper: the forces of a controller applied to an independent model.

    Examples
    --------
    >>> from prp3lib.dynamics import bias_forces
    >>> f = bias_forces(Robot(), [0, 0, 0], [0, 0, 0])
    >>> res = run(Robot(), lambda t, q, qd: f, [0.0, 0.01], [0, 0, 0], [0, 0, 0],
    ...           control_period=0.002, timestep=1e-4)
    >>> res.stats["law_calls"], bool(abs(res.q).max() < 1e-9)
    (5, True)
    """
    from .checks import wrench_arg
    from .dynamics import Simulation, sample_times
    from .trajectory import as_time
    wrench = wrench_arg(wrench, "run")
    if not isinstance(robot, Robot):
        raise TypeError(f"run: robot must be a prp3lib.Robot, got {type(robot).__name__}")
    if not callable(law):
        raise TypeError(f"run: law must be a callable law(t, q, qd) -> (3,), got {type(law).__name__}")
    t = as_time(t)
    if t.shape[0] < 2 or not (np.diff(t) > 0).all():
        raise ValueError("run: t must hold at least 2 increasing times")
    mujoco = _mujoco()
    m, d = load(robot, **options)
    h = m.opt.timestep
    rec = [_steps(float(tj - t[0]), h, f"t[{j}] - t[0]") for j, tj in enumerate(t)]
    total = rec[-1]
    if control_period is None:
        hold, instants = 1, t[0] + h * np.arange(total)
    else:
        instants = sample_times(float(t[0]), float(t[-1]), control_period)
        hold = _steps(control_period, h, "control_period")
    set_pose(robot, m, d, q0, qd0)
    watch = _Watch(robot, joint_dofs(m), "run")
    out = Simulation()
    out.t = t.copy()
    out.q, out.qd, out.f10 = np.zeros((3, t.shape[0], 3))
    out.saturated_time = np.zeros(3)
    over = np.zeros(3)
    lim = np.asarray(robot.force_limit)
    platform = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "platform")
    with coulomb_friction(robot, m):
        _run_steps(robot, law, t, m, d, h, rec, total, hold, instants, watch, out, wrench, lim,
                   over, platform, control_period)
    return out


def _run_steps(robot, law, t, m, d, h, rec, total, hold, instants, watch, out, wrench, lim, over,
               platform, control_period):
    """The stepping loop of :func:`run` (the forces held, the wrench at mid-step)."""
    mujoco = _mujoco()
    calls, r = 0, 0
    for n in range(total + 1):
        err = watch(d, float(t[0] + n * h), n)
        if err is not None:
            out.t, out.q, out.qd, out.f10 = (a[:r] for a in (out.t, out.q, out.qd, out.f10))
            out.stats = dict(law_calls=calls, steps=n, timestep=h, control_period=control_period)
            err.result = out
            raise err
        if n < total and n % hold == 0:
            q, qd = platform_pose(m, d)
            f = np.asarray(law(float(instants[n // hold]), q, qd), dtype=float)
            if f.shape != (3,) or not np.isfinite(f).all():
                raise ValueError(f"run: the law must return 3 finite forces, got {f!r} at "
                                 f"t = {instants[n // hold]:.6g} s")
            over = np.abs(f) > lim
            d.ctrl[:] = robot.saturate(f)
            calls += 1
        while r < len(rec) and rec[r] == n:
            out.q[r], out.qd[r] = platform_pose(m, d)
            out.f10[r] = d.ctrl
            r += 1
        if n < total:
            out.saturated_time += h * over
            if wrench is not None:
                Fx, Fy, Mz = wrench(float(t[0] + (n + 0.5) * h))
                d.xfrc_applied[platform] = (Fx, Fy, 0.0, 0.0, 0.0, Mz)
            mujoco.mj_step(m, d)
    out.stats = dict(law_calls=calls, steps=total, timestep=h,
                     control_period=None if control_period is None else float(control_period))


class _Watch:
    """The library's checks on MuJoCo's state at one step: the strokes, type I and type II.

    Called with ``(d, t, k)``, it returns None, or the error of the first check
    that fails (a PRP3Error when MuJoCo flagged its state unstable and reset it).
    """

    def __init__(self, robot, dof, who="track"):
        self.dof, self.who = dof, who
        self.lo, self.hi = robot.lam_min, robot.lam_max
        self.k2 = 2.0 / (SQRT3 * robot.l0)
        self.robot = robot
        mujoco = _mujoco()
        self.bad = [int(w) for w in (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQVEL,
                                     mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADCTRL)]

    def __call__(self, d, t, k):
        x = d.qpos[self.dof].tolist()   # lam10_A, phi, lam32_A, lam32_B, lam32_C, lam10_B, lam10_C
        lam10, lam32 = (x[0], x[5], x[6]), (x[2], x[3], x[4])
        where = f"at t = {t:.6g} s (MuJoCo step {k})"
        for w in self.bad:
            if d.warning[w].number:
                return PRP3Error(f"{self.who}: MuJoCo's simulation became unstable {where} (a NaN, an "
                                 "infinity or a huge value in its state or its forces; the gains "
                                 "may be too large for the timestep)", time=t, index=k)
        lo, hi = self.lo, self.hi
        if not (lo <= min(lam10 + lam32) and max(lam10 + lam32) <= hi):
            dist = [min(v - lo, hi - v) for v in lam10 + lam32]
            j = dist.index(min(dist))
            name, what, v = (("lam10", "slider leaves its base edge", lam10[j]) if j < 3 else
                             ("lam32", "collar leaves its platform edge", lam32[j - 3]))
            leg = LEGS[j % 3]
            return WorkspaceError(f"{self.who}: leg {leg}: {what} {where}: {name} = {v:.4g} m, stroke "
                                  f"[{lo:.4g}, {hi:.4g}] m", leg=leg, time=t, index=k, value=v,
                                  limit=(lo, hi))
        s1 = math.sin(x[1] - math.pi / 3.0)
        if not abs(s1) >= TOL_TYPE_I:
            return SingularityError(f"{self.who}: type I singularity {where}: |sin(phi - pi/3)| = "
                                    f"{abs(s1):.3g} < {TOL_TYPE_I:g} (phi = {x[1]:.6g} rad)",
                                    kind="type I", time=t, index=k, value=s1, limit=TOL_TYPE_I)
        mu = 1.0 - self.k2 * (lam32[0] + lam32[1] + lam32[2])
        if not abs(mu) >= TOL_TYPE_II:
            return SingularityError(f"{self.who}: type II singularity {where}: |type_ii| = {abs(mu):.3g} "
                                    f"< {TOL_TYPE_II:g}", kind="type II", time=t, index=k,
                                    value=mu, limit=TOL_TYPE_II)
        return None
