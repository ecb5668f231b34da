"""Motion and force plots: per-leg time histories, the inverse dynamics' outputs (the paper's
Fig. 3-8), the terms of eq. (17), residuals on a log scale.
"""

from __future__ import annotations

import numpy as np

from ..accelerations import ACCELERATION_TERMS, acceleration_terms
from ..kinematics import Kinematics
from ..robot import LEGS, Robot, leg_index as _leg
from .common import BOOK_WIDTH, LEG_COLORS, LEG_MARKERS, LEG_STYLES, axes

__all__ = ["plot_legs", "legend_above", "plot_powers", "plot_f21y", "plot_f21z", "plot_dynamics",
           "plot_residual", "plot_force_residuals", "plot_acceleration_terms"]


def _legend_outside(ax):
    """One legend entry per leg, right of the axes, where it can never hide a curve."""
    return ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0,
                     frameon=False, handlelength=2.5)


def plot_legs(t, values, ax=None, *, ylabel="", title=None, symbol=None, unit=None):
    r"""Time histories of a per-leg quantity, one line per leg with a legend.

    Parameters
    ----------
    t : (N,) array
    values : (N, 3) array
    symbol : str, optional
        LaTeX symbol without the leg superscript, e.g. ``r"p_{10}"``; the
        legend reads :math:`p_{10}^A` etc.
    unit : str, optional
        Appended to the y label.

    Returns
    -------
    list of three Line2D

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> lines = plot_legs(np.linspace(0, 1, 5), np.zeros((5, 3)), symbol="f_{10}", unit="N")
    >>> [l.get_label() for l in lines]
    ['$f_{10}^A$', '$f_{10}^B$', '$f_{10}^C$']
    """
    ax = axes(ax)
    values = np.asarray(values)
    lines = []
    for i, name in enumerate(LEGS):
        lab = f"${symbol}^{name}$" if symbol else f"leg {name}"
        (ln,) = ax.plot(t, values[:, i], LEG_STYLES[i], color=LEG_COLORS[i], lw=2, label=lab,
                        marker=LEG_MARKERS[i], markevery=max(1, len(t) // 10), ms=5)
        lines.append(ln)
    yl = ylabel or (f"${symbol}$" if symbol else "")
    if unit:
        yl = f"{yl} ({unit})"
    ax.set_ylabel(yl)
    ax.set_xlabel("$t$ (s)")
    ax.grid(True, alpha=0.3)
    _legend_outside(ax)
    if title:
        ax.set_title(title)
    return lines


def legend_above(ax):
    """Put the legend of ``ax`` in one row above the curves, where it hides no data.

    Returns
    -------
    Legend

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> lines = plot_legs(np.linspace(0, 1, 5), np.ones((5, 3)), symbol="f")
    >>> legend_above(lines[0].axes)._ncols
    3
    """
    lo, hi = ax.get_ylim()
    if ax.get_yscale() == "log":
        ax.set_ylim(lo, hi * (hi / lo) ** 0.35)
    else:
        ax.set_ylim(lo, hi + 0.3 * (hi - lo))
    return ax.legend(loc="upper center", ncols=3)


def plot_powers(dyn, ax=None, title="Actuator powers"):
    r"""Powers :math:`p_{10}^i` of the three actuators (W) against time (the paper's Fig. 3, 6).

    Notes
    -----
    :math:`p_{10} = f_{10} v_{10}`, with :math:`f_{10}` from eq. (23).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import CosineTrajectory, inverse_dynamics
    >>> dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 31))
    >>> [line.get_label() for line in plot_powers(dyn)]
    ['$p_{10}^A$', '$p_{10}^B$', '$p_{10}^C$']
    """
    return plot_legs(dyn.kin.t, dyn.p10, ax, symbol="p_{10}", unit="W", title=title)


def plot_f21y(dyn, ax=None, title="Joint forces across the rails"):
    r"""Joint forces :math:`f_{21y}^i` (N) against time (the paper's Fig. 4, 7).

    Notes
    -----
    Eq. (24).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import CosineTrajectory, inverse_dynamics
    >>> turn = inverse_dynamics(Robot(), CosineTrajectory(phi_amp=np.pi / 12), np.linspace(0, 3, 7))
    >>> bool(np.array_equal(plot_f21y(turn)[1].get_ydata(), turn.f21y[:, 1]))   # leg B's line
    True
    """
    return plot_legs(dyn.kin.t, dyn.f21y, ax, symbol="f_{21y}", unit="N", title=title)


def plot_f21z(dyn, ax=None, title="Joint forces along the rails"):
    r"""Joint forces :math:`f_{21z}^i` (N) against time (the paper's Fig. 5, 8).

    Notes
    -----
    Eq. (25).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import PoseTrajectory, inverse_dynamics
    >>> rest = inverse_dynamics(Robot(), PoseTrajectory([0, 0, 0]), [0.0, 1.0])
    >>> plot_f21z(rest)[0].axes.get_ylabel()
    '$f_{21z}$ (N)'
    """
    return plot_legs(dyn.kin.t, dyn.f21z, ax, symbol="f_{21z}", unit="N", title=title)


def plot_dynamics(dyn, *, height=5.6):
    r"""The four outputs of the inverse dynamics on one figure: :math:`f_{10}`, :math:`p_{10}`, :math:`f_{21y}`, :math:`f_{21z}`.

    Returns
    -------
    (Figure, (2, 2) array of Axes)

    Notes
    -----
    Eq. (23)-(25) and :math:`p_{10} = f_{10}v_{10}`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from prp3lib import CosineTrajectory, inverse_dynamics
    >>> dyn = inverse_dynamics(Robot(), CosineTrajectory(y_amp=0.025), np.linspace(0, 3, 7))
    >>> fig, axs = plot_dynamics(dyn)
    >>> [ax.get_ylabel() for ax in axs.flat][:2]
    ['$f_{10}$ (N)', '$p_{10}$ (W)']
    """
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(2, 2, figsize=(BOOK_WIDTH, height), layout="constrained", sharex=True)
    plot_legs(dyn.kin.t, dyn.f10, axs[0, 0], symbol="f_{10}", unit="N", title="Actuator forces")
    plot_powers(dyn, axs[0, 1])
    plot_f21y(dyn, axs[1, 0])
    plot_f21z(dyn, axs[1, 1])
    for ax in axs.flat:
        ax.get_legend().remove()
        ax.title.set_fontsize(10)
    handles, labels = axs[0, 0].get_legend_handles_labels()
    fig.legend(handles, ["leg A", "leg B", "leg C"], loc="outside lower center", ncols=3)
    return fig, axs


def plot_residual(t, residual, ax=None, *, label="", ylabel="residual"):
    """Plot the absolute value of a residual on a log axis (validation chapter).

    Zeros are drawn at the smallest positive float so that the log axis stays defined.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> plot_residual(np.arange(3.0), np.zeros((3, 3)))[0].get_label()
    'leg A'
    """
    ax = axes(ax)
    r = np.abs(np.asarray(residual, dtype=float))
    r = np.maximum(r, np.finfo(float).tiny)
    if r.ndim == 1:
        r = r[:, None]
    lines = []
    for i in range(r.shape[1]):
        name = f"leg {LEGS[i]}" if r.shape[1] == 3 else label
        (ln,) = ax.semilogy(t, r[:, i], LEG_STYLES[i % 3], color=LEG_COLORS[i % 3], lw=1.5, label=name,
                            marker=LEG_MARKERS[i % 3], markevery=max(1, len(t) // 8), ms=5)
        lines.append(ln)
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    _legend_outside(ax)
    return lines


def plot_force_residuals(t, residuals, *, ylabel, floor=1e-17, height=6.6):
    r"""Three stacked log panels, one per force :math:`f_{10}, f_{21y}, f_{21z}`, of a residual.

    One y label for the three panels (a long label never runs into the next
    panel), the time axis labelled once at the bottom, one legend of the legs
    above the top panel; exact zeros drawn at ``floor``.

    Parameters
    ----------
    t : array (N,)
    residuals : dict
        ``"f10"``, ``"f21y"``, ``"f21z"`` -> array (N, 3), per leg.
    ylabel : str
        The quantity drawn, with its unit.
    floor : float
        Where exact zeros are drawn (a log axis cannot show 0).
    height : float
        Figure height (in); the width is :data:`~prp3lib.plotting.common.BOOK_WIDTH`.

    Returns
    -------
    (Figure, array of 3 Axes)

    Notes
    -----
    Beyond the paper: the residual figures of chapter 10.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> zero = np.zeros((4, 3))
    >>> fig, axes = plot_force_residuals(np.arange(4.0), dict(f10=zero, f21y=zero, f21z=zero),
    ...                                  ylabel="r (N)")
    >>> [ax.get_title() for ax in axes], fig.get_supylabel()
    (['$f_{10}$', '$f_{21y}$', '$f_{21z}$'], 'r (N)')
    """
    import matplotlib.pyplot as plt
    from ..crosschecks import with_floor
    fig, axes = plt.subplots(3, 1, figsize=(BOOK_WIDTH, height), layout="constrained",
                             sharex=True, sharey=True)
    for ax, name in zip(axes, ("f10", "f21y", "f21z")):
        shown = with_floor(residuals[name], floor)
        plot_residual(t, shown, ax, ylabel="")
        ax.get_legend().remove()
        ax.set_title(f"${name[0]}_{{{name[1:]}}}$", fontsize=10)
    for ax in axes[:-1]:
        ax.set_xlabel("")
    fig.supylabel(ylabel, fontsize=10)
    legend_above(axes[0])
    return fig, axes


def plot_acceleration_terms(kin: Kinematics, leg="A", ax=None, *, which="gamma10"):
    r"""Plot the four terms of eq. (17) in one leg's :math:`\gamma_{10}` (or :math:`\gamma_{32}`) and their sum.

    Parameters
    ----------
    kin : Kinematics
    leg : str or int
    ax : matplotlib Axes, optional
    which : {"gamma10", "gamma32"}

    Returns
    -------
    list of five Line2D (the four terms, then the total)

    Notes
    -----
    Eq. (17); the terms are those of :func:`~prp3lib.accelerations.acceleration_terms`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np
    >>> from prp3lib import Robot, CosineTrajectory, inverse_kinematics
    >>> kin = inverse_kinematics(Robot(), CosineTrajectory(phi_amp=0.2), np.linspace(0, 3, 11))
    >>> [l.get_label() for l in plot_acceleration_terms(kin, "A")][-1]
    'total'
    """
    if which not in ("gamma10", "gamma32"):
        raise ValueError(f"which must be 'gamma10' or 'gamma32', got {which!r}")
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots(figsize=(6.0, 4.0), layout="constrained")
    j = _leg(leg)
    col = 0 if which == "gamma10" else 1
    parts = acceleration_terms(kin)
    styles = {"translation": ("#56B4E9", "-"), "tangential": ("#E69F00", "--"),
              "centripetal": ("#CC79A7", "-."), "coriolis": ("#009E73", ":")}
    lines = []
    for name in ACCELERATION_TERMS:
        c, ls = styles[name]
        (ln,) = ax.plot(kin.t, parts[name][col][:, j], ls, color=c, lw=2, label=name.capitalize())
        lines.append(ln)
    total = kin.gamma10 if which == "gamma10" else kin.gamma32
    (ln,) = ax.plot(kin.t, total[:, j], "-", color="k", lw=1.2, label="total")
    lines.append(ln)
    sym = r"\gamma_{10}" if which == "gamma10" else r"\gamma_{32}"
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel(f"${sym}^{LEGS[j]}$ (m/s$^2$)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    return lines
