r"""The robot's data: lengths, masses, inertias, gravity and derived geometry.

Model and conventions (used by the whole library and by the book)
------------------------------------------------------------------
* The robot is planar. The base frame :math:`Ox_0y_0z_0` has its origin at the
  centre O of the base triangle, :math:`x_0` along :math:`C_0B_0`, :math:`y_0`
  pointing up, so gravity is :math:`-g\,y_0`.
* Base vertices: :math:`A_0 = (0, -l_0)`,
  :math:`B_0 = (l_0\sqrt3/2,\ l_0/2)`, :math:`C_0 = (-l_0\sqrt3/2,\ l_0/2)`;
  the rail of leg *i* is the base edge leaving :math:`i_0` with direction angle
  :math:`\alpha_A = \pi/3`, :math:`\alpha_B = \pi`, :math:`\alpha_C = -\pi/3`
  (eq. 1) and unit vector :math:`e_i = (\cos\alpha_i, \sin\alpha_i)`.
* Body 1 of a leg, the slider, sits at
  :math:`A_1 = A_0 + (l_0/\sqrt3 + \lambda_{10}) e_i`; body 2, the collar, turns
  on the revolute joint at :math:`A_2 = A_1` by :math:`\varphi_{21} = \phi`
  (eq. 7); body 3, the platform (an equilateral plate of edge
  :math:`l = l_0\sqrt3`), has its edge *i* through :math:`A_2` with direction
  angle :math:`\alpha_i + \phi - \pi/3` and the point :math:`A_3` of that edge at
  :math:`A_3 = A_1 + \lambda_{32} d_i` (eq. 8-10).
* Mass centres: the slider's at :math:`A_1`, the collar's at :math:`A_2`, the
  platform's at G. ``J2`` is the collar's moment of inertia about
  :math:`A_2`, ``J3`` the platform's about G. (The paper's :math:`\hat J_3` is
  taken about :math:`A_3`; the library converts with the parallel-axis theorem,
  :math:`J_{3,A_3} = J_3 + m_3 l_0^2/3`, since :math:`|GA_3| = l_0/\sqrt3`.)
* Defaults are the paper's data (after Fig. 4-5): :math:`l_0 = 0.3` m,
  :math:`m_1 = 1` kg, :math:`m_2 = 0.75` kg, :math:`m_3 = 3` kg, g = 9.81 m/s^2.
  The paper gives no inertias. Assumed here: :math:`J_3 = m_3 l^2/12 =
  0.0675` kg m^2 (a uniform equilateral plate of edge :math:`l`) and
  :math:`J_2 = 6.25\times10^{-4}` kg m^2 (the collar as a uniform bar of
  0.1 m and 0.75 kg, :math:`m_2 (0.1)^2/12`).
* Stroke limits: a slider stays on its base edge,
  :math:`0 \le l_0/\sqrt3 + \lambda_{10} \le l`, and a collar on its platform
  edge; both give :math:`-l_0/\sqrt3 \le \lambda \le 2 l_0/\sqrt3`.
* Past the paper, a real robot's forces (all off by default, so that the
  paper's robot and its figures are unchanged): a force limit
  :math:`\bar f_i` per actuator (the force it delivers is
  :math:`\mathrm{clip}(f_{10}, -\bar f_i, \bar f_i)`), rail friction on each
  slider, the force :math:`F_{c,i}\tanh(v_{10}/v_\epsilon) + c_{v,i} v_{10}`
  against its motion (Coulomb's law smoothed over the speed
  :math:`v_\epsilon`, plus viscous), and a payload fixed to the platform: a
  mass :math:`m_p` with the inertia :math:`J_p` about its own centre P, at
  the offset :math:`\rho^0 = (\rho_x, \rho_y)` from G in the platform frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

__all__ = ["Robot", "LEGS", "mobility_planar", "leg_index"]

#: Leg names, in the column order of every (N, 3) result array.
LEGS = ("A", "B", "C")

SQRT3 = math.sqrt(3.0)

#: Rail direction angles of eq. (1), the same for every robot.
ALPHA = np.array([math.pi / 3.0, math.pi, -math.pi / 3.0])
#: Unit rail directions e_i = (cos alpha_i, sin alpha_i), a (3, 2) array.
E_RAIL = np.array([[0.5, 0.5 * SQRT3], [-1.0, 0.0], [0.5, -0.5 * SQRT3]])


def _check_positive(name, value, allow_zero=False):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"Robot: {name} must be a real number, got {type(value).__name__}")
    try:
        value = float(value)
    except OverflowError:
        raise ValueError(f"Robot: {name} is too large for a float (above 1.8e308), "
                         f"got an integer of {len(str(abs(int(value))))} digits") from None
    if not math.isfinite(value):
        raise ValueError(f"Robot: {name} must be finite, got {value}")
    if allow_zero:
        if value < 0.0:
            raise ValueError(f"Robot: {name} must be >= 0, got {value}")
    elif value <= 0.0:
        raise ValueError(f"Robot: {name} must be > 0, got {value}")
    return value


def _per_slider(name, value, *, allow_inf=False):
    """A value per slider (legs A, B, C) from one number or three: a tuple of 3 floats >= 0."""
    if value is None and allow_inf:
        return (math.inf,) * 3
    if isinstance(value, (bool, np.bool_, int, float, np.integer, np.floating)):
        values = [value] * 3
    elif isinstance(value, (str, bytes)):
        raise TypeError(f"Robot: {name} must be a number or 3 numbers (legs A, B, C), "
                        f"got the string {value!r}")
    else:
        try:
            values = list(value)
        except TypeError:
            raise TypeError(f"Robot: {name} must be a number or 3 numbers (legs A, B, C), "
                            f"got {type(value).__name__}") from None
        if len(values) != 3:
            raise ValueError(f"Robot: {name} must be a number or 3 numbers (legs A, B, C), "
                             f"got {len(values)} values")
    out = []
    for leg, v in zip(LEGS, values):
        if allow_inf and isinstance(v, (float, np.floating)) and v == math.inf:
            out.append(math.inf)
            continue
        v = _check_positive(f"{name} of leg {leg}", v, allow_zero=not allow_inf)
        out.append(v)
    return tuple(out)


def _offset(value):
    """The payload's offset from G in the platform frame: a tuple of 2 finite floats."""
    try:
        values = list(value)
    except TypeError:
        raise TypeError("Robot: payload_offset must be 2 numbers (x, y in the platform frame, m), "
                        f"got {type(value).__name__}") from None
    if len(values) != 2:
        raise ValueError("Robot: payload_offset must be 2 numbers (x, y in the platform frame, m), "
                         f"got {len(values)} values")
    out = []
    for axis, v in zip("xy", values):
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, float, np.integer, np.floating)):
            raise TypeError(f"Robot: payload_offset {axis} must be a real number, got {type(v).__name__}")
        v = float(v)
        if not math.isfinite(v):
            raise ValueError(f"Robot: payload_offset {axis} must be finite, got {v}")
        out.append(v)
    return tuple(out)


#: The parameters past the paper and their defaults (no limit, no friction, no payload).
REAL_FORCES = dict(force_limit=(math.inf,) * 3, coulomb=(0.0,) * 3, viscous=(0.0,) * 3,
                   friction_speed=1e-3, payload_mass=0.0, payload_inertia=0.0,
                   payload_offset=(0.0, 0.0))


@dataclass(frozen=True)
class Robot:
    r"""Lengths, masses, inertias and gravity of a 3-PRP robot.

    Parameters
    ----------
    l0 : float
        Circumradius of the base triangle, OA0 = OB0 = OC0 (m). The platform
        edge is ``l = l0 * sqrt(3)``.
    m1, m2, m3 : float
        Masses of a slider, a collar and the platform (kg).
    J2 : float
        Moment of inertia of a collar about its joint A2 (kg m^2), >= 0.
    J3 : float or None
        Moment of inertia of the platform about its centre G (kg m^2), >= 0.
        ``None`` (the default) means the uniform plate, ``m3 * l**2 / 12``.
    g : float
        Gravitational acceleration (m/s^2), >= 0, acting along ``-y0``.
    force_limit : float, 3 floats or None
        The largest force each actuator delivers (N), > 0; ``None`` (the
        default) or ``inf``: no limit. Stored as 3 floats.
    coulomb, viscous : float or 3 floats
        Rail friction on each slider: the Coulomb force :math:`F_c` (N) and
        the viscous coefficient :math:`c_v` (N s/m), >= 0; default 0.
    friction_speed : float
        The speed :math:`v_\epsilon` (m/s) over which Coulomb's force is
        smoothed, :math:`F_c\tanh(v_{10}/v_\epsilon)`; > 0, default 1e-3.
    payload_mass : float
        A payload fixed to the platform (kg), >= 0; default 0 (none).
    payload_inertia : float
        Its moment of inertia about its own centre P (kg m^2), >= 0.
    payload_offset : 2 floats
        P - G in the platform frame (m), at phi = 0 the base frame.

    Notes
    -----
    The data follow the application after Fig. 4-5 of the paper; the
    angles are those of eq. (1). All arguments are keyword-only. The
    parameters from ``force_limit`` on are past the paper; at their
    defaults every result is the paper's robot's, bit for bit.

    Examples
    --------
    >>> r = Robot()
    >>> r.l0, r.m3, round(r.J3, 6)
    (0.3, 3.0, 0.0675)
    >>> round(r.lam_max, 4), round(r.lam_min, 4)
    (0.3464, -0.1732)
    >>> Robot(m1=-1.0)
    Traceback (most recent call last):
    ...
    ValueError: Robot: m1 must be > 0, got -1.0
    >>> Robot(coulomb=(2.0, 2.0, -1.0))
    Traceback (most recent call last):
    ...
    ValueError: Robot: coulomb of leg C must be >= 0, got -1.0
    >>> Robot(payload_mass=0.5, payload_offset=(0.05, 0.0)).has_payload
    True
    """

    l0: float = 0.3
    m1: float = 1.0
    m2: float = 0.75
    m3: float = 3.0
    J2: float = 6.25e-4
    J3: float | None = None
    g: float = 9.81
    #: Whether ``J3`` was given (kept by :meth:`replace`) or is the plate's ``m3 l**2 / 12``.
    J3_given: bool = field(default=False, compare=False, repr=False)
    force_limit: tuple = field(default=REAL_FORCES["force_limit"], repr=False)
    coulomb: tuple = field(default=REAL_FORCES["coulomb"], repr=False)
    viscous: tuple = field(default=REAL_FORCES["viscous"], repr=False)
    friction_speed: float = field(default=1e-3, repr=False)
    payload_mass: float = field(default=0.0, repr=False)
    payload_inertia: float = field(default=0.0, repr=False)
    payload_offset: tuple = field(default=(0.0, 0.0), repr=False)

    def __init__(self, *, l0=0.3, m1=1.0, m2=0.75, m3=3.0, J2=6.25e-4, J3=None, g=9.81,
                 force_limit=None, coulomb=0.0, viscous=0.0, friction_speed=1e-3,
                 payload_mass=0.0, payload_inertia=0.0, payload_offset=(0.0, 0.0)):
        l0 = _check_positive("l0", l0)
        m1 = _check_positive("m1", m1)
        m2 = _check_positive("m2", m2)
        m3 = _check_positive("m3", m3)
        J2 = _check_positive("J2", J2, allow_zero=True)
        J3_plate = J3 is None
        J3 = m3 * 3.0 * l0 * l0 / 12.0 if J3_plate else _check_positive("J3", J3, allow_zero=True)
        g = _check_positive("g", g, allow_zero=True)
        real = dict(force_limit=_per_slider("force_limit", force_limit, allow_inf=True),
                    coulomb=_per_slider("coulomb", coulomb),
                    viscous=_per_slider("viscous", viscous),
                    friction_speed=_check_positive("friction_speed", friction_speed),
                    payload_mass=_check_positive("payload_mass", payload_mass, allow_zero=True),
                    payload_inertia=_check_positive("payload_inertia", payload_inertia,
                                                    allow_zero=True),
                    payload_offset=_offset(payload_offset))
        if real["payload_mass"] == 0.0 and (real["payload_inertia"] > 0.0
                                            or real["payload_offset"] != (0.0, 0.0)):
            raise ValueError("Robot: a payload_inertia or a payload_offset needs a payload_mass "
                             f"> 0, got payload_mass = 0 with payload_inertia = "
                             f"{real['payload_inertia']!r} and payload_offset = "
                             f"{real['payload_offset']!r}")
        for name, value in dict(l0=l0, m1=m1, m2=m2, m3=m3, J2=J2, J3=J3, g=g,
                                J3_given=not J3_plate, **real).items():
            object.__setattr__(self, name, value)
        self._check_derived(J3_plate)

    def __hash__(self):
        # the hash of the compared fields, computed once: a Robot keys the engine's caches, and
        # the single-state calls look it up every call
        h = self.__dict__.get("_hash")
        if h is None:
            h = hash(tuple(getattr(self, f.name) for f in fields(self) if f.compare))
            object.__setattr__(self, "_hash", h)
        return h

    def __repr__(self):
        head = (f"Robot(l0={self.l0!r}, m1={self.m1!r}, m2={self.m2!r}, m3={self.m3!r}, "
                f"J2={self.J2!r}, J3={self.J3!r}, g={self.g!r}")
        extra = "".join(f", {k}={getattr(self, k)!r}" for k, v in REAL_FORCES.items()
                        if getattr(self, k) != v)
        return head + extra + ")"

    # --- past the paper ---------------------------------------------------
    @property
    def has_friction(self):
        """Whether any rail has friction (a Coulomb or a viscous coefficient > 0)."""
        return any(self.coulomb) or any(self.viscous)

    @property
    def has_payload(self):
        """Whether the platform carries a payload (``payload_mass > 0``)."""
        return self.payload_mass > 0.0

    @property
    def has_limit(self):
        """Whether any actuator has a finite force limit."""
        return any(math.isfinite(f) for f in self.force_limit)

    @property
    def ideal(self):
        """The paper's robot: no force limit, no friction, no payload (``self`` if it is one)."""
        if not (self.has_friction or self.has_payload or self.has_limit):
            return self
        return self.replace(**REAL_FORCES)

    def saturate(self, f10):
        r"""The forces the actuators deliver for the commanded ``f10``: :math:`\mathrm{clip}(f_{10}, -\bar f, \bar f)`.

        Parameters
        ----------
        f10 : array_like, shape (..., 3)
            Commanded forces (N), columns legs A, B, C.

        Notes
        -----
        Past the paper. Without a limit (the default) the forces are returned
        unchanged, bit for bit.

        Examples
        --------
        >>> Robot(force_limit=(40.0, 40.0, 10.0)).saturate([50.0, -20.0, -25.0]).tolist()
        [40.0, -20.0, -10.0]
        """
        f = np.asarray(f10, dtype=float)
        if not self.has_limit:
            return f
        lim = np.asarray(self.force_limit)
        return np.clip(f, -lim, lim)

    def friction(self, v10):
        r"""The rail friction force each slider's actuator must overcome (N), against its rate.

        :math:`F_{c,i}\tanh(v_{10,i}/v_\epsilon) + c_{v,i}\,v_{10,i}`: the
        force of the rail on slider *i* is minus this, along :math:`e_i`;
        its power :math:`-\sum_i F_i v_{10,i} \le 0` is dissipated.

        Parameters
        ----------
        v10 : array_like, shape (..., 3)
            Slider rates (m/s), columns legs A, B, C.

        Notes
        -----
        Past the paper: it adds to :math:`f_{10}` of eq. (23).

        Examples
        --------
        >>> Robot(coulomb=2.0, viscous=10.0).friction([0.1, 0.0, -0.1]).round(6).tolist()
        [3.0, 0.0, -3.0]
        """
        v = np.asarray(v10, dtype=float)
        return (np.asarray(self.coulomb) * np.tanh(v / self.friction_speed)
                + np.asarray(self.viscous) * v)

    def _check_derived(self, J3_plate):
        """Refuse parameters whose derived constants are not finite, or vanish, in float64.

        The constants the models multiply by: the edge, ``l0**2``, ``1/l0``
        (the type II measure), the inertias, the total mass and the weights.
        """
        l0, m1, m2, m3, J2, J3, g = self.l0, self.m1, self.m2, self.m3, self.J2, self.J3, self.g
        derived = (("l = sqrt(3) l0", self.l, True), ("l0**2", l0 * l0, True),
                   ("1 / l0", 1.0 / l0, True), ("J3 (about G)", J3, J3_plate),
                   ("J3 + m3 l0**2 / 3 (about A3)", self.J3_A3, True),
                   ("3 J2 + J3", 3.0 * J2 + J3, J2 > 0.0 or J3_plate),
                   ("the moving mass 3 (m1 + m2) + m3", self.mass, True),
                   ("the total weight", self.mass * g, g > 0.0),
                   ("the platform's weight m3 g", m3 * g, g > 0.0),
                   ("the slider's weight m1 g", m1 * g, g > 0.0),
                   ("the collar's weight m2 g", m2 * g, g > 0.0),
                   ("m3 l0**2", m3 * l0 * l0, True))
        for what, value, positive in derived:
            if not math.isfinite(value):
                raise ValueError(f"Robot: {what} is not finite ({value}) for {self}; "
                                 "the parameters are beyond the range of float64 arithmetic")
            if positive and value == 0.0:
                raise ValueError(f"Robot: {what} underflows to 0 for {self}; "
                                 "the parameters are beyond the range of float64 arithmetic")

    # --- derived geometry -------------------------------------------------
    @property
    def l(self):
        """Edge of the base and of the platform triangle, ``l0 * sqrt(3)`` (m)."""
        return self.l0 * SQRT3

    @property
    def alpha(self):
        """Rail direction angles (alpha_A, alpha_B, alpha_C) of eq. (1), rad."""
        return ALPHA.copy()

    @property
    def r00(self):
        """Base vertices A0, B0, C0 as rows of a (3, 2) array (m), eq. (9)."""
        l0 = self.l0
        return np.array([[0.0, -l0], [0.5 * SQRT3 * l0, 0.5 * l0], [-0.5 * SQRT3 * l0, 0.5 * l0]])

    @property
    def e(self):
        """Unit rail directions e_i = (cos alpha_i, sin alpha_i), a (3, 2) array."""
        return E_RAIL.copy()

    @property
    def rG3(self):
        """Vectors G -> A3, B3, C3 in the platform at phi = 0, a (3, 2) array (m).

        Their length is ``l0 / sqrt(3)`` and their angles ``alpha_i - 2 pi / 3``;
        this is ``-a30^T r3^G`` of eq. (9) at the central configuration.
        """
        ang = self.alpha - 2.0 * math.pi / 3.0
        return (self.l0 / SQRT3) * np.stack([np.cos(ang), np.sin(ang)], axis=1)

    @property
    def lam_min(self):
        """Lower stroke limit of lam10 and lam32, ``-l0 / sqrt(3)`` (m)."""
        return -self.l0 / SQRT3

    @property
    def lam_max(self):
        """Upper stroke limit of lam10 and lam32, ``2 l0 / sqrt(3)`` (m)."""
        return 2.0 * self.l0 / SQRT3

    @property
    def J3_A3(self):
        """Platform inertia about A3, the paper's J3: ``J3 + m3 l0^2 / 3`` (kg m^2)."""
        return self.J3 + self.m3 * self.l0 * self.l0 / 3.0

    @property
    def mass(self):
        """Total moving mass, 3 m1 + 3 m2 + m3 (kg)."""
        return 3.0 * (self.m1 + self.m2) + self.m3

    def replace(self, **changes):
        """A copy with some parameters changed.

        A ``J3`` that was given is kept as given; the plate's (``J3`` not given)
        follows ``m3`` and ``l0``.

        Examples
        --------
        >>> Robot().replace(m3=6.0).J3                 # the plate's, for the new mass
        0.135
        >>> Robot(J3=0.0675).replace(m3=6.0).J3        # given: kept
        0.0675
        """
        kw = dict(l0=self.l0, m1=self.m1, m2=self.m2, m3=self.m3, J2=self.J2,
                  J3=self.J3 if self.J3_given else None, g=self.g,
                  **{k: getattr(self, k) for k in REAL_FORCES})
        kw.update(changes)
        return Robot(**kw)


# ---------------------------------------------------------------------------
# counting
# ---------------------------------------------------------------------------
def mobility_planar(n_links, joint_freedoms):
    r"""Mobility of a planar linkage by Gruebler's formula.

    Parameters
    ----------
    n_links : int
        Number of links, the fixed base included.
    joint_freedoms : sequence of int
        Freedom of each joint (1 for a revolute or a prismatic joint).

    Returns
    -------
    int
        :math:`\mathrm{dof} = 3(n - 1) - \sum_j (3 - f_j)`, which is
        :math:`3(n-1) - 2j` when every joint has one freedom.

    Notes
    -----
    Sect. 2 of the paper: seven moving bodies (three sliders, three collars,
    the platform), three revolute and six prismatic joints. The formula only
    counts; special geometries (the singularities of eq. 14) can change the
    actual mobility locally.

    Examples
    --------
    >>> mobility_planar(8, [1] * 9)     # 3-PRP: base + 7 bodies, 9 one-freedom joints
    3
    >>> mobility_planar(4, [1] * 4)     # a four-bar linkage
    1
    """
    if isinstance(n_links, (bool, np.bool_)) or not isinstance(n_links, (int, np.integer)):
        raise TypeError(f"n_links must be an integer, got {type(n_links).__name__}")
    try:
        freedoms = list(joint_freedoms)
    except TypeError:
        raise TypeError("joint_freedoms must be a sequence of integers, got "
                        f"{type(joint_freedoms).__name__}") from None
    if not all(isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_))
               for x in freedoms):
        raise TypeError(f"joint_freedoms must be a sequence of integers, got {joint_freedoms!r}")
    n = int(n_links)
    if n < 1:
        raise ValueError(f"n_links must be >= 1 (the base counts), got {n_links!r}")
    f = [int(x) for x in joint_freedoms]
    if any(x < 1 or x > 2 for x in f):
        raise ValueError(f"a planar joint has 1 or 2 freedoms, got {joint_freedoms!r}")
    return 3 * (n - 1) - sum(3 - x for x in f)


def leg_index(leg):
    """The column of a leg: 0, 1, 2 for ``"A"``, ``"B"``, ``"C"`` (or for 0, 1, 2 themselves).

    Raises
    ------
    ValueError
        For any other value, naming it and the legs there are.

    Examples
    --------
    >>> leg_index("B"), leg_index(2)
    (1, 2)
    """
    if isinstance(leg, str) and leg in LEGS:
        return LEGS.index(leg)
    if isinstance(leg, (int, np.integer)) and not isinstance(leg, bool) and 0 <= int(leg) < len(LEGS):
        return int(leg)
    raise ValueError(f"leg must be one of 'A', 'B', 'C' (or 0, 1, 2), got {leg!r}")
