r"""Plots and sliders of the control chapter (beyond the paper).

* :func:`plot_growth`: an open-loop error on a log scale against the
  exponential of the linearisation's eigenvalue;
* :func:`plot_errors`: the position error of several simulations;
* :func:`plot_forces`: actuator forces with the actuators' limit;
* :func:`control_figure` and :func:`control_interact`: the four controllers of
  :func:`~prp3lib.control.compare_controllers` for chosen gains and model
  error, as a figure and with sliders.

ipywidgets is imported only by :func:`control_interact`.
"""

from __future__ import annotations

import numpy as np

from ..control import compare_controllers, tracking_error
from ..errors import PRP3Error
from .common import BOOK_WIDTH, axes as _axes, show_message
from .motion import plot_legs
from ..robot import Robot
from ..trajectory import CosineTrajectory

__all__ = ["F_LIMIT", "plot_growth", "plot_errors", "plot_forces", "control_figure",
           "control_interact", "plot_sampling_study", "plot_sampling_errors", "plot_spectral_radius",
           "plot_payload_study", "plot_saturation"]

#: The actuator force limit assumed in the book (N), per slider.
F_LIMIT = 40.0

#: Size (inches) of :func:`control_figure`: the book column's width, so that the page shows
#: it at the size it is drawn and its labels read at 9 pt or more.
_FIGSIZE = (BOOK_WIDTH, 4.4)
_COLORS = ("#0072B2", "#E69F00", "#009E73", "#CC79A7", "#D55E00")


def plot_growth(t, error, rate, ax=None, *, label="simulated error"):
    r"""An error norm on a log scale and the growth :math:`e^{\sigma t}` that the eigenvalue predicts.

    Parameters
    ----------
    t : (N,) array
    error : (N,) array
        Positive error norm (m).
    rate : float
        The eigenvalue :math:`\sigma` (1/s); the reference line passes through
        the last sample.

    Returns
    -------
    list of two Line2D

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> t = np.linspace(0, 1, 11)
    >>> [l.get_label() for l in plot_growth(t, 1e-8 * np.exp(6 * t), 6.0)]
    ['simulated error', '$e^{\\sigma t}$, $\\sigma$ = 6 1/s']
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    ax = _axes(ax)
    t, error = np.asarray(t), np.asarray(error)
    (a,) = ax.semilogy(t, error, color=_COLORS[0], lw=2, label=label)
    ref = error[-1] * np.exp(rate * (t - t[-1]))
    (b,) = ax.semilogy(t, ref, "--", color=_COLORS[4], lw=1.5,
                       label=rf"$e^{{\sigma t}}$, $\sigma$ = {rate:.3g} 1/s")
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel("error (m)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="upper left")
    return [a, b]


def plot_errors(t, errors, ax=None, *, floor=1e-12, first_color=0):
    r"""Norm of the position error :math:`|(e_x, e_y)|` (m) of several simulations, log scale.

    Parameters
    ----------
    t : (N,) array
    errors : dict
        label -> (N, 3) pose errors (xG, yG, phi).
    floor : float
        Values below it are drawn at it (a log scale has no zero).
    first_color : int
        Index of the first line's colour, to add curves to an axes without repeating colours.

    Returns
    -------
    list of Line2D

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> lines = plot_errors([0.0, 1.0], {"a": np.zeros((2, 3)), "b": np.ones((2, 3))})
    >>> len(lines), lines[0].get_ydata().tolist()
    (2, [1e-12, 1e-12])
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    ax = _axes(ax)
    lines = []
    for k, (label, e) in enumerate(errors.items()):
        e = np.asarray(e)
        (ln,) = ax.semilogy(t, np.maximum(np.hypot(e[:, 0], e[:, 1]), floor),
                            color=_COLORS[(k + first_color) % len(_COLORS)], lw=2,
                            label=label)
        lines.append(ln)
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel("position error of G (m)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="lower right", fontsize=9)
    return lines


def plot_forces(t, f10, ax=None, *, limit=F_LIMIT, title=None):
    r"""Actuator forces :math:`f_{10}^i` (N) of the three legs and the limit :math:`\pm` ``limit``.

    Returns
    -------
    list of Line2D
        The three legs' lines, then the two limit lines.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> len(plot_forces(np.linspace(0, 1, 3), np.zeros((3, 3))))
    5
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    ax = _axes(ax)
    lines = plot_legs(t, f10, ax, symbol="f_{10}", unit="N", title=title)
    for s in (1.0, -1.0):
        lines.append(ax.axhline(s * limit, color="0.4", lw=1, ls=":"))
    return lines


def control_figure(wn=20.0, mass_error=0.2, disturbance=2.0, duration=3.0, *, robot=None,
                   traj=None, fig=None):
    r"""The four controllers of :func:`~prp3lib.control.compare_controllers` on the vertical lift.

    Left: the position error of each; right: the actuator forces of the
    computed-force controller with the wrong mass, with the limit
    :data:`F_LIMIT`. Never raises: a library error is drawn as a message.

    Parameters
    ----------
    wn : float
        Bandwidth (rad/s).
    mass_error : float
        Relative error of the model's platform mass (0.2: 20 % low).
    disturbance : float
        Constant force against each slider (N).
    duration : float
        :math:`\Delta t` of the lift ``CosineTrajectory(y_amp=0.025)``.
    traj : trajectory, optional
        Another planned motion (``duration`` is then ignored).

    Returns
    -------
    fig : matplotlib Figure
    art : dict
        ``"axes"``, ``"errors"`` and ``"forces"`` (Line2D lists), ``"sims"``
        (the simulations) and ``"message"`` (a Text, or None).

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig, art = control_figure(duration=0.3)
    >>> len(art["errors"]), art["message"] is None
    (4, True)
    >>> print(control_figure(wn=-1.0)[1]["message"].get_text())
    gains: wn must be > 0, got -1.0
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    import matplotlib.pyplot as plt
    if fig is None:
        fig = plt.figure(figsize=_FIGSIZE, layout="constrained")
    else:
        fig.clear()
        fig.set_layout_engine("constrained")
    axes = fig.subplots(1, 2)
    art = {"axes": list(axes), "errors": [], "forces": [], "sims": None, "message": None}
    try:
        robot = Robot() if robot is None else robot
        traj = CosineTrajectory(y_amp=0.025, duration=duration) if traj is None else traj
        sims = compare_controllers(robot, traj, wn, mass_error=mass_error, disturbance=disturbance)
    except (PRP3Error, ValueError, TypeError) as err:
        for ax in axes:
            ax.set_visible(False)
        over = fig.add_axes((0.0, 0.0, 1.0, 1.0))
        over.set_axis_off()
        art["message"] = show_message(over, str(err))
        return fig, art
    art["sims"] = sims
    first = next(iter(sims.values()))
    art["errors"] = plot_errors(first.t, {k: tracking_error(s, traj) for k, s in sims.items()},
                                axes[0])
    axes[0].get_legend().remove()          # four long labels: below both panels, off the curves
    fig.legend(handles=art["errors"], loc="outside lower center", ncols=2, fontsize=9,
               frameon=False)
    label = list(sims)[1]
    art["forces"] = plot_forces(first.t, sims[label].f10, axes[1], title=label)
    fig.suptitle(rf"$\omega_n$ = {wn:.3g} rad/s, model error {100 * mass_error:.3g} %, "
                 f"disturbance {disturbance:.3g} N", fontsize=11)
    return fig, art


def control_interact(robot=None):
    r"""Sliders for the bandwidth, the model's mass error and the disturbance, drawing :func:`control_figure`.

    Built with :func:`prp3lib.widgets.live_figure`: one figure, redrawn at
    every change and shown as a PNG.

    Returns
    -------
    ipywidgets.VBox
        The three sliders, the figure's ``Image`` and a message line.

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> box = control_interact()
    >>> [c.description for c in box.children[:3]]
    ['ωn (rad/s)', 'm3 error', 'disturbance (N)']
    """
    import ipywidgets as widgets

    from ..widgets import live_figure

    def slider(desc, value, lo, hi, step, fmt):
        return widgets.FloatSlider(value=value, min=lo, max=hi, step=step, description=desc,
                                   readout_format=fmt, continuous_update=False,
                                   style={"description_width": "initial"})

    controls = {"wn": slider("ωn (rad/s)", 20.0, 5.0, 60.0, 1.0, ".0f"),
                "mass_error": slider("m3 error", 0.2, -0.5, 0.5, 0.05, ".2f"),
                "disturbance": slider("disturbance (N)", 2.0, 0.0, 10.0, 0.5, ".1f")}

    def draw(fig, wn, mass_error, disturbance):
        control_figure(wn, mass_error, disturbance, robot=robot, fig=fig)

    return live_figure(draw, controls, figsize=_FIGSIZE)


def plot_sampling_study(study, ax=None):
    r"""Tracking error of G against the sampling period, from :func:`~prp3lib.control.sampling_study`.

    Log-log; the continuous law as a dotted line, the periods whose simulation
    stopped as crosses at the top, and the one-axis stability limit
    :math:`T_{\max}` as a vertical dashed line.

    Returns
    -------
    list of artists

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from types import SimpleNamespace
    >>> st = SimpleNamespace(periods=np.array([0.01, 0.1]), error_G=np.array([1e-6, np.inf]),
    ...                      continuous=(1e-11, 0.0), t_max=0.05)
    >>> len(plot_sampling_study(st))
    4
    """
    ax = _axes(ax, (6.0, 3.6))
    T = 1e3 * np.asarray(study.periods, dtype=float)
    e = np.asarray(study.error_G, dtype=float)
    ok = np.isfinite(e)
    art = ax.loglog(T[ok], e[ok], "o-", color=_COLORS[0], label="sampled, held forces")
    top = (e[ok].max() if ok.any() else 1e-6) * 10.0
    art.append(ax.plot(T[~ok], np.full((~ok).sum(), top), "x", color=_COLORS[4], ms=9, mew=2,
                       label="simulation stopped (diverged)")[0])
    art.append(ax.axhline(max(study.continuous[0], 1e-14), color="0.4", ls=":",
                          label="continuous law"))
    art.append(ax.axvline(1e3 * study.t_max, color="k", ls="--", lw=1,
                          label=r"$T_{\max}$ of one axis"))
    _period_axis(ax, T)
    ax.legend(fontsize=8, loc="lower right")
    return art


def _period_axis(ax, T):
    """The axes of an error against the sampling period: a tick at each period T (ms), labelled where it clears the last."""
    from matplotlib.ticker import NullFormatter
    labels, last = [], -np.inf
    for v in T:
        far = np.log10(v) - last > 0.15
        labels.append(f"{v:g}" if far else "")
        last = np.log10(v) if far else last
    ax.set_xticks(T, labels)
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("sampling period T (ms)")
    ax.set_ylabel("max error of G (m)")


_LAW_STYLES = ("o-", "s--")


def _laws(st):
    """(label, colour, style) of each law of a :class:`~prp3lib.linearisation.SamplingStability`."""
    return [(label, _COLORS[k % len(_COLORS)], _LAW_STYLES[k % len(_LAW_STYLES)])
            for k, label in enumerate(st.t_max)]


def plot_sampling_errors(st, ax=None):
    r"""Largest tracking error of G against the sampling period for each law, log-log.

    From :func:`~prp3lib.linearisation.sampling_stability`: one line per law, a cross
    at the top for a period whose simulation stopped, and each law's largest stable
    period :math:`T_{\max}` as a vertical dotted line of its colour.

    Returns
    -------
    list of artists

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from types import SimpleNamespace
    >>> err = SimpleNamespace(error_G=np.array([1e-6, np.inf]))
    >>> st = SimpleNamespace(periods=np.array([0.01, 0.1]), t_max={"a": 0.05},
    ...                      study={"a": err})
    >>> len(plot_sampling_errors(st))
    3
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    ax = _axes(ax, (6.0, 3.6))
    T = 1e3 * np.asarray(st.periods, dtype=float)
    finite = [np.asarray(st.study[k].error_G, dtype=float) for k in st.t_max]
    tops = [e[np.isfinite(e)].max() for e in finite if np.isfinite(e).any()]
    top = 10.0 * max(tops) if tops else 1e-6
    art = []
    for (label, color, style), e in zip(_laws(st), finite):
        ok = np.isfinite(e)
        art += ax.loglog(T[ok], e[ok], style, color=color, lw=1.8, label=label)
        if (~ok).any():
            art += ax.plot(T[~ok], np.full((~ok).sum(), top), "x", color=color, ms=9, mew=2)
        art.append(ax.axvline(1e3 * st.t_max[label], color=color, ls=":", lw=1.5))
    _period_axis(ax, T)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    return art


def plot_spectral_radius(st, ax=None):
    r"""Spectral radius of the sampled loop's one-step matrix against the period, for each law.

    From :func:`~prp3lib.linearisation.sampling_stability`: the radius on its grid of
    periods (drawn up to 2), the stability boundary 1 (dashed), and each law's
    :math:`T_{\max}` marked where its curve crosses it.

    Returns
    -------
    list of artists

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from types import SimpleNamespace
    >>> st = SimpleNamespace(grid=np.array([0.01, 0.1]), radius={"a": np.array([0.8, 1.3])},
    ...                      t_max={"a": 0.05})
    >>> len(plot_spectral_radius(st))
    3
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    ax = _axes(ax, (6.0, 3.6))
    T = 1e3 * np.asarray(st.grid, dtype=float)
    art = [ax.axhline(1.0, color="0.3", ls="--", lw=1, label="stability boundary")]
    for label, color, style in _laws(st):
        art += ax.plot(T, st.radius[label], style[1:], color=color, lw=1.8, label=label)
        tm = 1e3 * st.t_max[label]
        art += ax.plot([tm], [1.0], style[0], color=color, ms=8, mfc="white", mew=2,
                       label=f"$T_{{\\max}}$ = {tm:.2f} ms")
    ax.set_xscale("log")
    ax.set_ylim(0.0, 2.0)
    ax.set_xlabel("sampling period T (ms)")
    ax.set_ylabel(r"spectral radius of $\Phi$")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    return art


def plot_payload_study(study, ax=None):
    r"""Tracking error of G against the mass of a payload the model does not know.

    From :func:`~prp3lib.control.payload_study`: the simulated largest error
    (dots) and the linear estimate at rest :math:`|M_q^{-1}\Delta Q|/\omega_n^2`
    (dashed), both in mm.

    Returns
    -------
    list of Line2D

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from types import SimpleNamespace
    >>> st = SimpleNamespace(masses=np.array([0.5, 1.0]), error_G=np.array([1e-3, 2e-3]),
    ...                      estimate_G=np.array([1e-3, 2e-3]))
    >>> [ln.get_label() for ln in plot_payload_study(st)]
    ['simulated, largest error', 'linear estimate at rest']
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    ax = _axes(ax, (6.0, 3.4))
    m = np.asarray(study.masses, dtype=float)
    (a,) = ax.plot(m, 1e3 * np.asarray(study.error_G), "o-", color=_COLORS[0], lw=2,
                   label="simulated, largest error")
    (b,) = ax.plot(m, 1e3 * np.asarray(study.estimate_G), "--", color=_COLORS[4], lw=1.5,
                   label="linear estimate at rest")
    ax.set_xlabel("payload mass $m_p$ (kg)")
    ax.set_ylabel("max error of G (mm)")
    ax.set_xlim(0.0, None)
    ax.set_ylim(0.0, None)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=9)
    return [a, b]


def plot_saturation(sim, limit, ax=None, *, title=None):
    r"""The forces the actuators delivered in a simulation, their limits, and the spans at a limit.

    Parameters
    ----------
    sim : Simulation
        From :func:`~prp3lib.dynamics.simulate` (its ``t``, ``f10``).
    limit : float or 3 floats
        The force limits (N) per slider (``Robot.force_limit``); infinite ones are not drawn.

    Returns
    -------
    list of artists
        The three legs' lines, the finite limit lines and one shaded span per
        run of output samples at a limit (within 0.1 % of it: the output
        forces are a spline through the integrator's steps).

    Notes
    -----
    Beyond the paper.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from types import SimpleNamespace
    >>> sim = SimpleNamespace(t=np.linspace(0, 1, 5), f10=np.array([[1.0, 0, 0], [2, 0, 0],
    ...                       [2, 0, 0], [1, 0, 0], [0, 0, 0]]))
    >>> len(plot_saturation(sim, (2.0, np.inf, np.inf)))
    6
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    ax = _axes(ax)
    t, f = np.asarray(sim.t), np.asarray(sim.f10)
    lim = np.broadcast_to(np.asarray(limit, dtype=float), (3,))
    art = plot_legs(t, f, ax, symbol="f_{10}", unit="N", title=title)
    at = np.zeros(t.shape[0], dtype=bool)
    for j in range(3):
        if np.isfinite(lim[j]):
            for s in (1.0, -1.0):
                art.append(ax.axhline(s * lim[j], color=_COLORS[j], lw=1, ls=":"))
            at |= np.abs(f[:, j]) >= lim[j] * (1 - 1e-3)      # (the output spline's ripple)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], at.astype(int), [0]])))
    for a, b in zip(edges[::2], edges[1::2]):
        art.append(ax.axvspan(t[a], t[min(b, t.shape[0]) - 1], color="0.85", zorder=0))
    return art
