#!/usr/bin/env python3
"""Generate book/09-simulations.ipynb and book/10-validation.ipynb (without outputs).

Usage: .venv/bin/python tools/make_ch09_10.py [09 10]

The notebooks are written from the cell lists below with nbformat, so that the
structure required by CONTRIBUTING.md (tags, exercise blocks) is kept in one
place. Edit this file, not the notebooks, then run it again.
"""
from __future__ import annotations

import sys

from nbgen import code, exercise, md, notebook, selfcheck, setup, write_chapters


# ---------------------------------------------------------------------------
# Chapter 9
# ---------------------------------------------------------------------------
CH09 = [
    md(r"""
# Simulations: the paper's two motions

:::{admonition} Learning objectives
:class: tip
- Run the complete inverse dynamics along the two motions of {cite:t}`staicu2012` and
  regenerate the curves of their Fig. 3-8 with `prp3lib`.
- Read actuator powers and joint forces: tell the share of gravity from that of inertia,
  and explain why the three legs behave differently.
- Check a simulation against an independent quantity: the work done by the actuators
  against the change of potential energy of the seven bodies.
- Explore other motions with sliders and recognise when a motion leaves the workspace
  or meets a singularity.
:::
"""),
    setup(r"""
import math

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import HTML

from prp3lib import CosineTrajectory, Robot
from prp3lib import inverse_dynamics, inverse_kinematics
from prp3lib import plotting, validation
from prp3lib.exercises import check
from prp3lib.widgets import (html_table, simulation_figure,
                             simulation_interact)


def legend_above(ax):
    # the legend in one row above the curves, where it hides no data
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.3 * (hi - lo))
    ax.legend(loc="upper center", ncols=3)
"""),
    md(r"""
## Two rest-to-rest motions

The paper ends with two numerical examples. In both, the platform starts at rest in the
central configuration and each pose coordinate follows the cosine law of eq. (4),
$q(t) = q^*\,(1 - \cos(\pi t/\Delta t))$ with $\Delta t = 3$ s. The coordinate thus travels
$2q^*$ and stops again: its rate $q^*(\pi/\Delta t)\sin(\pi t/\Delta t)$ peaks at mid-motion,
while its acceleration $q^*(\pi/\Delta t)^2\cos(\pi t/\Delta t)$ is largest in magnitude at the
two ends.

* **Vertical translation** (the paper's Fig. 3-5): $y^* = 0.025$ m, $x^* = \phi^* = 0$.
  The centre G rises by 5 cm and the platform does not turn.
* **Rotation** (Fig. 6-8): $\phi^* = \pi/12$, $x^* = y^* = 0$. The platform turns by
  $\pi/6 = 30^\circ$ about G, which stays at O.

The robot carries the paper's data ($l_0 = 0.3$ m, $m_1 = 1$ kg, $m_2 = 0.75$ kg,
$m_3 = 3$ kg); the inertias $J_2, J_3$, which the paper does not give, are the library's
assumptions (chapter 1). Every curve below is computed by `inverse_dynamics`, that is by
the virtual-work relations eq. (23)-(25), on 301 samples.
"""),
    code(r"""
robot = Robot()
t = np.linspace(0.0, 3.0, 301)
vertical = CosineTrajectory(y_amp=0.025, duration=3.0)
rotation = CosineTrajectory(phi_amp=math.pi / 12, duration=3.0)
dyn_v = inverse_dynamics(robot, vertical, t)
dyn_r = inverse_dynamics(robot, rotation, t)
"""),
    md(r"""
## Vertical translation

Before looking at forces, look at what the sliders do. To lift G without turning the
platform, each leg must move its joint $A_2$ so that the platform edge through it rises by
5 cm. Leg A's platform edge is horizontal, so its collar can only slide sideways: the whole
rise must come from slider A, which climbs its rail (inclined at $60^\circ$) by
$0.05/\sin 60^\circ \approx 5.8$ cm. Sliders B and C both move back by half as much.
"""),
    code(r"""
plotting.plot_legs(t, dyn_v.kin.lam10, symbol=r"\lambda_{10}", unit="m",
                   title="Slider displacements, vertical translation");
"""),
    md(r"""
Equal displacements do not mean equal rises: rail B is horizontal, so slider B (and its
collar) stays at the same height, while rail C descends at $60^\circ$ from $C_0$ and
slider C, moving back up it, rises by 2.5 cm. These heights matter for the energy check
below.

### Powers of the actuators

The power of actuator *i* is $p_{10}^i = f_{10}^i\,v_{10}^i$, the force along the rail times
the slider's speed (compare the paper's Fig. 3).
"""),
    code(r"""
plotting.plot_powers(dyn_v, title="Actuator powers, vertical translation");
"""),
    md(r"""
All three powers are positive: every actuator delivers energy while the robot is lifted.
Their shape follows the speeds, zero at both ends and largest near mid-motion. Actuator A
works hardest: it pushes with the largest force (about 30 N, against about 10 N for B and
24 N for C) and its slider moves twice as fast as the other two. The curves are not exactly
symmetric about $t = 1.5$ s because the forces themselves drift as the pose changes (next
plots).

### Joint forces at the revolute joints

$f_{21y}^i$ is the force of slider *i* on its collar across the rail, $f_{21z}^i$ the
component along the rail (the paper's Fig. 4 and 5).
"""),
    code(r"""
lines = plotting.plot_f21y(
    dyn_v, title="Joint forces across the rails, vertical translation")
legend_above(lines[0].axes)
"""),
    code(r"""
plotting.plot_f21z(
    dyn_v, title="Joint forces along the rails, vertical translation");
"""),
    md(r"""
These forces hardly look dynamic: they are almost straight lines. The motion is slow, its
largest acceleration $y^*(\pi/3)^2 \approx 0.027$ m/s$^2$ is less than 0.3 % of $g$, so the
joint forces are essentially those that hold the weights. What changes along the motion is
the pose: the collars slide along the platform edges ($\lambda_{32}$ changes), and with them
the lever arms through which the platform's weight is shared among the three legs. The
next cell separates the two effects by comparing with the *quasi-static* forces, those that
would hold the robot still at each pose.
"""),
    code(r"""
static_v = inverse_dynamics(robot, validation.QuasiStatic(vertical), t)
for name in ("f10", "f21y", "f21z"):
    inertia = np.abs(getattr(dyn_v, name) - getattr(static_v, name)).max()
    quasi = getattr(static_v, name)
    drift = np.abs(quasi - quasi[0]).max()
    print(f"{name}: inertial part up to {inertia:.3f} N,"
          f" drift with the pose up to {drift:.2f} N")
"""),
    md(r"""
Are legs B and C mirror images of each other? The robot has a three-fold rotational
symmetry, but no mirror symmetry about the vertical axis: the rails run head to tail
around the base ($A_0 \to B_0 \to C_0 \to A_0$), and rails B and C have different
inclinations. The numbers show it: the curves of B and C have the same shape (the two
sliders move identically, and their forces change by the same amount) but are shifted by
a constant, static offset. Their powers therefore differ too. The self-check at the end of
the chapter verifies this.

## Rotation about G

The same three plots for the rotation (compare the paper's Fig. 6-8).
"""),
    code(r"""
plotting.plot_powers(dyn_r, title="Actuator powers, rotation");
"""),
    code(r"""
lines = plotting.plot_f21y(dyn_r,
                           title="Joint forces across the rails, rotation")
legend_above(lines[0].axes)
"""),
    code(r"""
plotting.plot_f21z(dyn_r, title="Joint forces along the rails, rotation");
"""),
    md(r"""
A rotation about the centre of the base commutes with the robot's three-fold symmetry, so
the three sliders move exactly alike ($\lambda_{10}^A = \lambda_{10}^B = \lambda_{10}^C$
throughout). Without gravity the three legs would carry identical forces: the inertial
parts are the same for every leg (exercise 3 below). Gravity, fixed in the base frame,
breaks the symmetry: the forces are dominated by their static values, which differ from
leg to leg.

The powers tell an instructive story. All sliders move at the same speed $v_{10} > 0$ (they
advance along their rails), so $p_{10}^i = f_{10}^i v_{10}$ takes the sign of $f_{10}^i$:
actuator A delivers power while B and C absorb it. Their sum is tiny, since the rotation does not change the potential
energy at all: the three sliders move by the same amount along rails whose vertical
components add up to zero, and G stays put. The actuators merely pass the weights' work
from one to another through the platform; only the small kinetic energy of the motion is
really supplied.

## The robot in motion

An animation of the rotation (40 frames; the buttons below play it in the page).
"""),
    code(r"""
kin_r = inverse_kinematics(robot, rotation, t)
anim = plotting.animate_motion(robot, kin_r, frames=40)
page = HTML(anim.to_jshtml())
plt.close(anim._fig)   # no duplicate static image
page
"""),
    md(r"""
## Peak values

The largest magnitudes over each motion, per leg.
"""),
    code(r"""
rows = []
for name, dyn in (("vertical translation", dyn_v), ("rotation", dyn_r)):
    peak = validation.peak_values(dyn)
    for i, leg in enumerate("ABC"):
        rows.append([name, leg, f"{peak['p10'][i]:.3f}",
                     f"{peak['f21y'][i]:.2f}", f"{peak['f21z'][i]:.2f}"])
html_table(["motion", "leg", "peak |p10| (W)", "peak |f21y| (N)",
            "peak |f21z| (N)"], rows)
"""),
    md(r"""
## An energy check

The joints are frictionless and the only external forces are the weights, so the work
done by the three actuators over a motion equals the change of the robot's energy. Both
motions start and end at rest, hence the work equals the change of potential energy,
$W = \int_0^{\Delta t} \sum_i p_{10}^i\,dt = \Delta V$. The left side comes from the forces of
eq. (23); the right side only from the heights of the bodies, which the kinematics gives:
this is an independent check.

It is tempting to write $\Delta V = m_{\rm total}\,g\,\Delta y$, but the bodies do not all
rise by $\Delta y = 5$ cm. Slider and collar of a leg sit at $A_1$, whose height changes
by $\Delta\lambda_{10}\sin\alpha_i$.
"""),
    code(r"""
h = validation.heights(robot, dyn_v.kin)    # heights of A1, B1, C1 and G
rise = h[-1] - h[0]
potential = validation.potential_energy(robot, dyn_v.kin)
print("rise of A1, B1, C1, G (cm):", np.round(100 * rise, 4))
print(f"work of the actuators   W = {validation.work_done(dyn_v):.5f} J")
print(f"change of potential    dV = {potential[-1] - potential[0]:.5f} J")
print(f"(naive m_total g dy       = {robot.mass * robot.g * 0.05:.5f} J)")
"""),
    selfcheck(r"""
# Self-check: work of the actuators = change of potential energy
# (rest to rest).
W_v = validation.work_done(dyn_v)
for dyn in (dyn_v, dyn_r):
    V = validation.potential_energy(robot, dyn.kin)
    W = validation.work_done(dyn)
    assert abs(W - (V[-1] - V[0])) < 1e-6, W
# the rises by hand: A1 by dy, B1 not at all, C1 by dy / 2, the platform
# by dy
assert np.allclose(rise, [0.05, 0.0, 0.025, 0.05], atol=1e-12)
m12 = robot.m1 + robot.m2
dV_hand = robot.g * (m12 * (0.05 + 0.0 + 0.025) + robot.m3 * 0.05)
assert abs(validation.work_done(dyn_v) - dV_hand) < 1e-6 * dV_hand
# a rotation about O lifts nothing
assert abs(validation.work_done(dyn_r)) < 1e-9
# the claims of the text: in the vertical motion every actuator delivers
assert (dyn_v.p10 >= -1e-12).all()
assert np.allclose(dyn_r.kin.lam10, dyn_r.kin.lam10[:, :1], atol=1e-12)
# B and C: shifted by a constant
for name in ("f10", "f21y", "f21z"):
    off = getattr(dyn_v, name)[:, 1] - getattr(dyn_v, name)[:, 2]
    assert abs(off[0]) > 1.0 and np.ptp(off) < 1e-9, name
inertial = np.abs(dyn_v.f10 - static_v.f10).max()
assert inertial < 0.01 * np.abs(dyn_v.f10).max()
# no gravity
dyn_r0 = inverse_dynamics(robot.replace(g=0.0), rotation, t)
for name in ("f10", "f21y", "f21z"):      # ... the three legs alike
    f = getattr(dyn_r0, name)
    assert np.allclose(f, f[:, :1], rtol=1e-9, atol=1e-12), name
assert (dyn_r.kin.v10[1:-1] > 0).all()
assert (dyn_r.p10[1:-1, 0] > 0).all() and (dyn_r.p10[1:-1, 1:] < 0).all()
print(f"work of the actuators = change of potential energy = {W_v:.5f} J,"
      "\nas by hand from the heights; the signs and symmetries hold")
"""),
    md(r"""
## Other motions: try the sliders

The callback `simulation_figure` draws the same three plots for any amplitudes
$x^*, y^*, \phi^*$ and duration $\Delta t$ of the law of eq. (4). At its default values it shows
the vertical translation:
"""),
    code(r"""
fig, art = simulation_figure()
"""),
    md(r"""
When a motion cannot be performed, the figure says why instead of showing curves. With
$\phi^* = \pi/6$ the platform reaches $\phi = \pi/3$ at the end of the motion, where every rail
is parallel to its platform edge (a type I singularity, chapter 4):
"""),
    code(r"""
fig, art = simulation_figure(y_amp=0.0, phi_amp=math.pi / 6)
"""),
    md(r"""
In JupyterLab (`make lab`) the next cell shows sliders for $x^*$, $y^*$, $\phi^*$ and $\Delta t$;
the figure updates when a slider is released. The ranges are wide enough to leave the
workspace (try $\phi^* = -0.55$ rad, or $x^* = y^* = 0.06$ m) and to reach the singularity
($\phi^* = 0.524$ rad $= \pi/6$). In the static book the sliders are not shown.
"""),
    code(r"""
simulation_interact()
""", "remove-output", "nbval-ignore-output"),
    md(r"""
## Exercises
"""),
    *exercise("simulations-1", r"""
**Work of the actuators.** Over the vertical translation, how much energy do the three
actuators deliver in total? Compute $W = \int_0^{3} \sum_i p_{10}^i\,dt$ from `dyn_v` (for
instance with `np.trapezoid`), then explain the value body by body. Give `answer` in J and
check it with `check("simulations-1", answer)`.
""", r"""
total_power = dyn_v.p10.sum(axis=1)              # W, one value per sample
answer = np.trapezoid(total_power, dyn_v.t)      # J
# Body by body: sliders and collars A and C rise by 5 and 2.5 cm, B's
# do not rise, the platform rises by 5 cm.
m12, m3, g = robot.m1 + robot.m2, robot.m3, robot.g
by_body = g * (m12 * (0.05 + 0.0 + 0.025) + m3 * 0.05)
print(f"W = {answer:.5f} J")
print(f"body by body, g [(m1 + m2) 0.075 + m3 0.05] = {by_body:.5f} J")
"""),
    *exercise("simulations-2", r"""
**A faster lift.** Repeat the vertical translation in $\Delta t = 0.5$ s instead of 3 s
(301 samples on $[0, 0.5]$ s). What is the peak power of actuator A, $\max_t |p_{10}^A|$, in W?
Is it six times the 3 s value, as the speeds (which scale as $1/\Delta t$) would suggest? Give
`answer` in W and check it with `check("simulations-2", answer)`.
""", r"""
fast = CosineTrajectory(y_amp=0.025, duration=0.5)
dyn_fast = inverse_dynamics(robot, fast, np.linspace(0.0, 0.5, 301))
ratio = np.abs(dyn_fast.p10[:, 0]).max() / np.abs(dyn_v.p10[:, 0]).max()
answer = np.abs(dyn_fast.p10[:, 0]).max()
print(f"peak p10^A = {answer:.3f} W, {ratio:.3f} times the 3 s peak")
# Slightly above 6: the speeds grow as 1/dt, while the small inertial
# part of the forces grows as 1/dt^2 (36 times); the weights, which
# dominate, do not change.
"""),
    *exercise("simulations-3", r"""
**Legs alike without gravity.** Switch gravity off (`robot.replace(g=0.0)`) and run the
rotation again. Give the peak actuator forces $\max_t |f_{10}^i|$ of legs A, B, C as an array
of three values, in N, and check it with `check("simulations-3", answer)`. What do they show,
and how large are they compared with the forces of the rotation with gravity?
""", r"""
weightless = robot.replace(g=0.0)
dyn_r0 = inverse_dynamics(weightless, rotation, t)
answer = np.abs(dyn_r0.f10).max(axis=0)
print("without gravity:", answer.round(4), "N")   # three equal values
print("with gravity:   ", np.abs(dyn_r.f10).max(axis=0).round(2), "N")
"""),
]


# ---------------------------------------------------------------------------
# Chapter 10
# ---------------------------------------------------------------------------
CH10 = [
    md(r"""
# Validation: why the numbers can be trusted

:::{admonition} Learning objectives
:class: tip
- Explain what a residual is, and read a residual plot on a log scale against the double
  precision round-off.
- Compare the virtual-work forces with an independent Newton-Euler solution, and the
  powers with the energy balance of the seven bodies.
- Test velocities and accelerations by central finite differences and recognise their
  $h^2$ error law.
- Compare the two implementations of eq. (19)-(25) in `prp3lib`.
:::
"""),
    setup(r"""
import math

import matplotlib.pyplot as plt
import numpy as np
from prp3lib import CosineTrajectory, Robot
from prp3lib import inverse_dynamics, inverse_kinematics
from prp3lib import plotting, validation
from prp3lib.exercises import check
from prp3lib.widgets import html_table


def legend_above(ax):
    # the legend in one row above the curves, where it hides no data
    lo, hi = ax.get_ylim()
    if ax.get_yscale() == "log":
        ax.set_ylim(lo, hi * (hi / lo) ** 0.35)
    else:
        ax.set_ylim(lo, hi + 0.3 * (hi - lo))
    ax.legend(loc="upper center", ncols=3)
"""),
    md(r"""
## Residuals

{cite:t}`staicu2012` publish curves, not tables, so there is nothing to compare our numbers
with digit by digit. Instead, we compute each quantity a second time along a route that
shares as little as possible with the first, and look at the difference, the *residual*.
Double precision numbers carry about 16 significant digits (unit round-off
$\epsilon \approx 1.1\times10^{-16}$), so two exact routes to a force of 30 N can only agree to
about $10^{-14}$ N; a mistake (a sign, a lever arm, an inertia about the wrong point) shows
up as a residual of the size of the term it spoils, many orders of magnitude larger. On
a log scale the two cases cannot be confused.

| check | compares | would catch |
|:--|:--|:--|
| Newton-Euler | eq. (23)-(25) with the force and moment balance of all seven bodies | any error in the forces |
| power balance | $\sum_i p_{10}^i$ with $\dot E$, kinetic plus potential energy | errors in $f_{10}$ (not in $f_{21}$, which does no work) |
| finite differences | positions, velocities and accelerations with each other | errors in eq. (14) and (17) |
| two routes | the planar and the matrix form of eq. (19)-(25) | a slip in the planar reduction |

The checks use a general motion in which every term is active: a translation and a
rotation at once.
"""),
    code(r"""
robot = Robot()
t = np.linspace(0.0, 3.0, 301)
motion = CosineTrajectory(x_amp=0.02, y_amp=0.025, phi_amp=math.pi / 12,
                          duration=3.0)
rotation = CosineTrajectory(phi_amp=math.pi / 12, duration=3.0)
dyn = inverse_dynamics(robot, motion, t)
"""),
    md(r"""
## Virtual work against Newton-Euler

The module `prp3lib.newton_euler` solves the same mechanical problem in the most
pedestrian way: it writes Newton's and Euler's equations for each of the seven bodies (two
force components and one moment each, 21 equations), with all 21 joint reactions as
unknowns, and solves the linear system at every sample. It computes its own leg
kinematics from the loop closure and uses nothing from the virtual-work modules. The
residual is the virtual-work result minus the Newton-Euler one.
"""),
    code(r"""
ne = validation.newton_euler_residual(robot, motion, t, dyn=dyn)
fig, axes = plt.subplots(3, 1, figsize=(7.5, 8.0), layout="constrained",
                         sharey=True)
for ax, name in zip(axes, ("f10", "f21y", "f21z")):
    shown = validation.with_floor(ne[name], 1e-17)  # zeros drawn at 1e-17
    plotting.plot_residual(t, shown, ax,
                           ylabel="|virtual work - Newton-Euler| (N)")
    ax.set_title(f"${name[0]}_{{{name[1:]}}}$")
legend_above(axes[0])
for ax in axes[1:]:
    ax.legend(loc="upper center", ncols=3)
"""),
    md(r"""
The residuals never exceed about $10^{-13}$ N, for forces of tens of newtons: the two
solvers agree to round-off. Many samples agree to the last bit; these exact zeros, which
a log axis cannot show, are drawn at $10^{-17}$ N.

## The power balance

The actuators are the only sources of energy, and the joints are frictionless, so at every
instant $\sum_i p_{10}^i = \dot E$, where $E = T + V$ sums over the seven bodies:

* slider and collar of leg *i* translate together with $A_1$, at speed $v_{10}^i$ along the
  rail, and sit at the height of $A_1$;
* the collars also turn with $\dot\phi$ (inertia $J_2$ about $A_2$);
* the platform moves with $\vec v_G$ and turns with $\dot\phi$ (inertia $J_3$ about G).

$$
\begin{aligned}
T &= \tfrac12 (m_1 + m_2)\sum_i (v_{10}^i)^2 + \tfrac12 (3J_2 + J_3)\,\dot\phi^2
     + \tfrac12 m_3 |\vec v_G|^2, \\
V &= g\,\Big[(m_1 + m_2)\sum_i y_{A_1^i} + m_3\, y_G\Big].
\end{aligned}
$$

We compute $\dot E$ twice: from the velocities and accelerations of eq. (14) and (17)
(`energy_rate`), and by a central difference of $E(t)$ with $h = 10^{-4}$ s, which needs
only positions and velocities.
"""),
    code(r"""
pb = validation.power_balance_residual(robot, dyn)
t_in = t[1:-1]                # keep t - h and t + h inside the motion
pb_fd = validation.energy_fd_residual(robot, motion, t_in, h=1e-4)
fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.8), layout="constrained")
balance = r"$|\Sigma_i\, p_{10}^i - \dot E|$ (W)"
plotting.plot_residual(t, validation.with_floor(pb, 1e-18), axes[0],
                       label=r"$\dot E$ analytic", ylabel=balance)
fd_label = r"$\dot E$ by a central difference, $h = 10^{-4}$ s"
plotting.plot_residual(t_in, pb_fd, axes[1], ylabel=balance, label=fd_label)
for ax in axes:
    legend_above(ax)
"""),
    md(r"""
Against the analytic rate the balance holds to round-off (below $10^{-15}$ W for powers of
about 1 W; exact zeros drawn at $10^{-18}$ W). Against the finite difference the residual is near $10^{-9}$ W: this is the
difference's own error (truncation $\propto h^2$ plus round-off $\propto \epsilon E/h$), not the
forces'. Note what the balance cannot see: the joint forces $f_{21y}, f_{21z}$ do no work,
so only the Newton-Euler comparison checks them.

## Finite differences of the kinematics

A central difference $D_h x = [x(t+h) - x(t-h)]/2h$ differs from $\dot x(t)$ by about
$h^2\,\dddot x/6$. If the velocities of eq. (14) are right, the residual of the joint
positions' differences against them must therefore fall as $h^2$; if they are wrong, it
stops at the size of the mistake. The same holds one level up for the accelerations of
eq. (17).
"""),
    code(r"""
t_fd = np.linspace(0.05, 2.95, 59)
rv = validation.fd_velocity_residual(robot, motion, t_fd, h=1e-5)
ra = validation.fd_acceleration_residual(robot, motion, t_fd, h=1e-5)
fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.8), layout="constrained")
plotting.plot_residual(t_fd, rv["v10"], axes[0],
                       ylabel=r"$|D_h\lambda_{10} - v_{10}|$ (m/s)")
plotting.plot_residual(t_fd, ra["gamma10"], axes[1],
                       ylabel=r"$|D_h v_{10} - \gamma_{10}|$ (m/s$^2$)")
for ax in axes:
    legend_above(ax)
"""),
    md(r"""
How small is small enough? The step study below repeats the comparison for steps from
$10^{-7}$ to $10^{-1}$ s and keeps the largest residual over the motion. On log-log axes the
truncation error is a line of slope 2 on the right; on the left, round-off
($\approx \epsilon\,\lambda/h$) grows again as $h$ shrinks. The best step is where the two meet,
near $h \approx 10^{-5}$ s.
"""),
    code(r"""
steps = np.logspace(-7, -1, 13)
study_v = validation.fd_step_study(robot, motion, t_fd, steps,
                                   quantity="v10")
study_a = validation.fd_step_study(robot, motion, t_fd, steps,
                                   quantity="gamma10")
fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.8), layout="constrained")
plotting.plot_residual(
    steps, study_v, axes[0],
    ylabel=r"max$_t\, |D_h\lambda_{10} - v_{10}|$ (m/s)")
plotting.plot_residual(
    steps, study_a, axes[1],
    ylabel=r"max$_t\, |D_h v_{10} - \gamma_{10}|$ (m/s$^2$)")
for ax in axes:
    ax.set_xscale("log")
    ax.set_xlabel("step $h$ (s)")
"""),
    md(r"""
## Two implementations of the virtual work

`inverse_dynamics(..., method="matrix")` evaluates eq. (19)-(25) literally, with the paper's
3x3 rotation matrices and the recursion of eq. (21) in every body frame;
the default `method="planar"` reduces the same relations to components in the base frame,
which is much faster. They share the kinematics and the virtual velocities, so this check is
weaker than the others, but it guards the reduction.
"""),
    code(r"""
routes = validation.route_residual(robot, motion, t)
fig, axes = plt.subplots(3, 1, figsize=(7.5, 8.0), layout="constrained",
                         sharey=True)
for ax, name in zip(axes, ("f10", "f21y", "f21z")):
    shown = validation.with_floor(routes[name], 1e-17)
    plotting.plot_residual(t, shown, ax, ylabel="|planar - matrix| (N)")
    ax.set_title(f"${name[0]}_{{{name[1:]}}}$")
legend_above(axes[0])
for ax in axes[1:]:
    ax.legend(loc="upper center", ncols=3)
"""),
    md(r"""
## Summary

The largest residual of each check, for the paper's two motions and for the general one,
next to the size of the quantity checked.
"""),
    code(r"""
motions = {"vertical translation": CosineTrajectory(y_amp=0.025),
           "rotation": rotation, "general": motion}
rows, summary = [], {}
for name, traj in motions.items():
    d = inverse_dynamics(robot, traj, t)
    forces = ("f10", "f21y", "f21z")
    ne_d = validation.max_abs(
        validation.newton_euler_residual(robot, traj, t, dyn=d))
    ro_d = validation.max_abs(validation.route_residual(robot, traj, t))
    fv_d = validation.max_abs(
        validation.fd_velocity_residual(robot, traj, t_fd))
    fa_d = validation.max_abs(
        validation.fd_acceleration_residual(robot, traj, t_fd))
    s = {"ne": max(ne_d[k] for k in forces),
         "pb": validation.max_abs(
             validation.power_balance_residual(robot, d)),
         "fv": max(fv_d.values()), "fa": max(fa_d.values()),
         "ro": max(ro_d[k] for k in forces),
         "scale": max(np.abs(getattr(d, k)).max() for k in forces)}
    summary[name] = s
    cols = ("ne", "pb", "fv", "fa", "ro")
    rows.append([name] + [f"{s[k]:.1e}" for k in cols]
                + [f"{s['scale']:.1f}"])
html_table(["motion", "Newton-Euler (N)", "power balance (W)",
            "FD velocity (m/s)", "FD acceleration (m/s²)",
            "planar vs matrix (N)", "largest force (N)"], rows)
"""),
    selfcheck(r"""
# Self-check: every residual at round-off (or at the finite difference's
# own error).
eps = np.finfo(float).eps
for name, s in summary.items():
    assert s["ne"] < 1e3 * eps * s["scale"], (name, s)
    assert s["ro"] < 1e3 * eps * s["scale"], (name, s)
    assert s["pb"] < 1e-12, (name, s)
    assert s["fv"] < 1e-9 and s["fa"] < 1e-8, (name, s)
assert np.abs(pb_fd).max() < 1e-6 * np.abs(dyn.p10.sum(axis=1)).max()
# the h^2 law: a step sqrt(10) times larger gives an error 10 times larger
assert np.allclose(study_v[-1] / study_v[-2], 10.0, rtol=0.05)
assert np.allclose(study_a[-1] / study_a[-2], 10.0, rtol=0.05)
assert study_v.min() < 1e-10
print("every residual is at round-off, or at the finite difference's own"
      " error;\nthe truncation error falls as h^2")
"""),
    md(r"""
## Exercises
"""),
    *exercise("validation-1", r"""
**The energy rate by hand.** For the general motion `motion`, evaluate the energy
$E$ at $t = 1 \pm h$ s with $h = 10^{-3}$ s (`validation.energy` applied to
`inverse_kinematics(robot, motion, [1 - h, 1 + h])`) and form the central difference
$[E(1+h) - E(1-h)]/2h$. Give `answer` in W and check it with `check("validation-1", answer)`:
the checker compares it with $\sum_i p_{10}^i$ at 1 s from the virtual work.
""", r"""
h = 1e-3
kin_h = inverse_kinematics(robot, motion, [1.0 - h, 1.0 + h])
E = validation.energy(robot, kin_h)
answer = (E[1] - E[0]) / (2 * h)     # W
print(f"central difference of E at 1 s: {answer:.6f} W")
"""),
    *exercise("validation-2", r"""
**The order of a difference.** For the rotation `rotation`, on the times
`np.linspace(0.1, 2.9, 29)`, compute the largest finite-difference residual of $v_{10}$ for
$h = 10^{-2}$ s and for $h = 5\times10^{-3}$ s with `validation.fd_step_study`. By what factor does
leg A's residual fall when the step is halved? Give the ratio (no unit) and check it with
`check("validation-2", answer)`.
""", r"""
times = np.linspace(0.1, 2.9, 29)
err = validation.fd_step_study(robot, rotation, times, [1e-2, 5e-3])
answer = err[0, 0] / err[1, 0]
print(f"halving h divides leg A's error by {answer:.3f}:"
      " the error is O(h^2)")
"""),
    *exercise("validation-3", r"""
**A missing term.** Suppose the energy had forgotten the rotation of the three collars,
the term $\tfrac12\cdot 3J_2\dot\phi^2$. How large would the power-balance residual become over
the rotation (301 samples on $[0, 3]$ s)? Give $\max_t |\sum_i p_{10}^i - (\dot E - 3J_2\dot\phi\ddot\phi)|$
in W, compare it with the residual of the correct balance, and check it with
`check("validation-3", answer)`.
""", r"""
dyn_rot = inverse_dynamics(robot, rotation, t)
k = dyn_rot.kin
right = validation.power_balance_residual(robot, dyn_rot)
wrong = right + 3 * robot.J2 * k.qd[2] * k.qdd[2]
answer = np.abs(wrong).max()         # W
print(f"without the collars' rotation: {answer:.2e} W")
print(f"correct balance:               {np.abs(right).max():.1e} W")
"""),
]


CHAPTERS = {
    "09": ("09-simulations.ipynb", lambda: notebook(CH09)),
    "10": ("10-validation.ipynb", lambda: notebook(CH10)),
}


if __name__ == "__main__":
    sys.exit(write_chapters(CHAPTERS, sys.argv[1:]))
