"""The explorer's state: its parameters, the cached solution, the messages; one ``update``.

:class:`Explorer` keeps the parameters and the last :class:`~prp3lib.virtual_work.Dynamics`,
solves again (``compute.solve``) only when a parameter other than the time cursor changes,
and hands the result to its two halves, the figure (``ExplorerFigure``) and the widget
(``ExplorerWidget``).
"""

from __future__ import annotations

import time

import numpy as np

from ..checks import MAX_PLOT_SAMPLES, count
from ..robot import Robot
from .compute import DEFAULTS, SOLVE_KEYS, accept, assignments, real, solution_messages, solve
from .figure import DPI, ExplorerFigure
from .ui import ExplorerWidget

__all__ = ["Explorer", "explorer"]


class Explorer(ExplorerFigure, ExplorerWidget):
    r"""Robot drawing, time histories and readouts that follow a set of parameters.

    Parameters
    ----------
    robot : Robot, optional
        The robot whose geometry (``l0``) and gravity are used; the masses and
        inertias start from it and follow the sliders. Default ``Robot()``.
    n : int
        Number of time samples over the motion (default 301), at most
        ``prp3lib.checks.MAX_PLOT_SAMPLES``.
    dpi : float
        Resolution of the PNG shown by the widget, in [10, 600] (default 96,
        at which JupyterLab shows the figure at the size it is drawn).
    **params
        Initial values of the parameters of :meth:`update` (default
        :data:`~prp3lib.explorer.compute.DEFAULTS`, with the robot's masses and inertias).

    Raises
    ------
    TypeError, ValueError
        For a bad ``robot``, ``n`` or ``dpi``, an unknown parameter, or an
        initial value that :meth:`update` would refuse (there is no earlier
        value to keep): construction is code, not a slider.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure (a plain figure: display it for a static view).
    axes : dict
        ``robot``, ``p10``, ``f21y``, ``f21z`` axes.
    params : dict
        The current parameters.
    dyn : Dynamics or None
        The cached dynamics of the valid part of the motion.
    error : PRP3Error or None
        The first failure along the motion (a singularity, a stroke limit).
    message : str
        Empty when all is well, else what went wrong (also drawn in the figure).
    refused : str
        What the last update refused and why (empty if nothing); it starts
        ``message``.
    readouts : dict
        ``t`` (s), ``index`` and, for each leg, ``lam10`` (m), ``v10`` (m/s),
        ``f10`` (N), ``p10`` (W), ``f21y``, ``f21z`` (N) as arrays of 3
        (NaN where undefined).
    n_solves : int
        How many times the motion and dynamics were solved (the cache at work).
    png : bytes
        The last PNG rendered (empty until the first render).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> ex = Explorer()
    >>> ex.message
    ''
    >>> ex.update(t=0.75).readouts["t"], ex.n_solves         # the cursor alone: no new solve
    (0.75, 1)
    >>> ex.update(y_amp=0.0, phi_amp=np.pi / 6).error.kind    # phi reaches pi/3 at the end
    'type II'
    >>> ex.message[:60]
    'Type II singularity (all legs) at t = 2.94 s (sample 294): n'
    >>> "type I singularity (all legs) at t = 2.95 s" in ex.message
    True
    """

    def __init__(self, robot=None, *, n=301, dpi=DPI, **params):
        if robot is None:
            robot = Robot()
        if not isinstance(robot, Robot):
            raise TypeError(f"robot must be a prp3lib.Robot, got {type(robot).__name__}")
        n = count(n, "n", "Explorer", minimum=2, maximum=MAX_PLOT_SAMPLES)
        d = real(dpi)
        if d is None or not 10.0 <= d <= 600.0:
            raise ValueError(f"dpi must be a number of dots per inch in [10, 600], got {dpi!r}")
        self.base_robot = robot
        self.n = int(n)
        self.dpi = d
        start = dict(DEFAULTS, m1=robot.m1, m2=robot.m2, m3=robot.m3, J2=robot.J2, J3=robot.J3)
        self._check_keys(params)
        values, refused = accept(params, start)
        if refused:
            raise ValueError("invalid initial parameter: " + " ".join(refused))
        start.update(values)
        self.params = start
        self.dyn = None
        self.kin = None
        self.error = None
        self.message = ""
        self.short_message = ""
        self.refused = ""
        self.readouts = {}
        self.index = 0
        self.n_solves = 0
        self.png = b""
        self.last_update_ms = {}
        self._key = None
        self._sol = None
        self._sol_message = self._sol_short = ""
        self._widget = None
        self._controls = {}
        self._syncing = False
        self._build_figure()
        self.update(render=False)
        if self._sol.invalid:           # no earlier parameters to fall back on
            raise ValueError(f"invalid initial parameters: {self._sol.invalid}")

    @staticmethod
    def _check_keys(params):
        unknown = set(params) - set(DEFAULTS)
        if unknown:
            raise TypeError(f"unknown explorer parameter(s): {', '.join(sorted(unknown))}; "
                            f"known: {', '.join(DEFAULTS)}")

    def update(self, *, render=True, **params):
        """Set some parameters and refresh the view; never raises for a parameter's value.

        A value that cannot be used (see the module's notes) is refused: the
        previous value is kept, and ``refused`` and ``message`` say
        which value and why, until the next update.

        Parameters
        ----------
        render : bool
            Also render the PNG shown by the widget (default True).
        **params
            Any of ``x_amp``, ``y_amp`` (m), ``phi_amp`` (rad), ``duration``
            (s), ``law`` (``"cosine"`` or ``"quintic"``), ``m1``, ``m2``,
            ``m3`` (kg), ``J2``, ``J3`` (kg m^2), ``t`` (s, the time cursor).

        Returns
        -------
        Explorer
            ``self``, so that calls chain.

        Raises
        ------
        TypeError
            For an unknown parameter name (a programming error, not a value).

        Examples
        --------
        >>> import matplotlib
        >>> matplotlib.use("Agg")
        >>> ex = Explorer()
        >>> print(ex.update(x_amp=None).refused)
        Refused x_amp = None: not a finite real number. Kept x_amp = 0 m.
        >>> ex.update(m1=1e308).params["m1"], ex.refused[:49]
        (1.0, 'Refused m1 = 1e+308 kg: the robot is not valid (R')
        >>> ex.update(y_amp=0.03).message, ex.params["y_amp"]     # nothing stays behind
        ('', 0.03)
        """
        self._check_keys(params)
        t0 = time.perf_counter()
        with np.errstate(all="ignore"):
            values, refused = accept(params, self.params)
            old = dict(self.params)
            self.params.update(values)
            self._clamp_cursor()
            key = tuple(self.params[k] for k in SOLVE_KEYS)
            solved = key != self._key
            if solved:
                sol = self._solve()
                if sol.invalid and self._sol is not None:
                    # refuse the values that make the robot or the motion invalid; keep the last valid ones
                    changed = [k for k in SOLVE_KEYS if self.params[k] != old[k]]
                    refused.append(f"Refused {assignments(changed, self.params)}: {sol.invalid}. "
                                   f"Kept {assignments(changed, old)}.")
                    self.params = dict(old, **{k: v for k, v in values.items() if k not in changed})
                    self._clamp_cursor()
                    solved = False
                else:
                    self._sol, self._key = sol, key
                    self.dyn, self.kin, self.error = sol.dyn, sol.kin, sol.error
                    self._sol_message, self._sol_short = solution_messages(sol)
                    self._apply_solution()
                    self._bg_full = None
            self.refused = " ".join(refused)
            self._apply_messages()
            self._apply_cursor()
            t1 = time.perf_counter()
            if render:
                self.png = self.render_png()
        t2 = time.perf_counter()
        self.last_update_ms = dict(solve=solved, compute=1e3 * (t1 - t0), render=1e3 * (t2 - t1),
                                   total=1e3 * (t2 - t0))
        if self._widget is not None:
            self._sync_widget()
        return self

    def _clamp_cursor(self):
        """Keep the time cursor on the motion: 0 <= t <= duration."""
        d, tc = self.params["duration"], self.params["t"]
        if d > 0:
            self.params["t"] = min(max(tc, 0.0), d)

    def _solve(self):
        """The solution for the current parameters (``compute.solve``), counted in ``n_solves``."""
        self.n_solves += 1
        return solve(self.base_robot, self.params, self.n)

    def _apply_messages(self):
        """The message of this update: what was refused, then what the motion meets."""
        self.message = " ".join(m for m in (self.refused, self._sol_message) if m)
        self.short_message = " ".join(m for m in (self.refused, self._sol_short) if m)
        self._draw_message()

    def __repr__(self):
        state = "ok" if not self.message else "message: " + self.message[:60]
        return f"Explorer({state})"


def explorer(robot=None, **kwargs):
    r"""The interactive explorer of the book's last chapter: sliders, robot, forces, readouts.

    Parameters
    ----------
    robot : Robot, optional
        Geometry and starting masses (default ``Robot()``).
    **kwargs
        Passed to :class:`Explorer` (``n``, ``dpi`` and initial parameters).

    Returns
    -------
    Explorer
        Displaying it (the last line of a cell) shows its ipywidgets
        container; ``.update(...)`` changes the parameters from code.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> ex = explorer(y_amp=0.03)
    >>> type(ex.widget).__name__
    'HBox'
    """
    ex = Explorer(robot, **kwargs)
    if not ex.png:
        ex.png = ex.render_png()
    return ex
