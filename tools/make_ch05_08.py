#!/usr/bin/env python3
"""Write the chapter notebooks 05-08 (accelerations, virtual velocities, wrenches, virtual work).

Usage: .venv/bin/python tools/make_ch05_08.py [05 06 07 08]

The notebooks are written without outputs (the book build and nbval execute
them). Edit the text here, not in the notebooks, then run this script.
"""
from __future__ import annotations

import sys

from nbgen import code, exercise, md, notebook, selfcheck, setup, write_chapters


# ===========================================================================
# Chapter 5: accelerations, eq. (17)-(18)
# ===========================================================================
def ch05():
    c = []
    c.append(md(r"""
# Accelerations

:::{admonition} Learning objectives
:class: tip
After this chapter you can

- obtain the acceleration-level connectivity condition, eq. (17) of {cite:t}`staicu2012`, by
  differentiating the velocity condition of eq. (14);
- name the four terms on its right side and explain where the factor 2 of the Coriolis term comes from;
- compute and plot the slider and collar accelerations $\gamma_{10}$, $\gamma_{32}$ along the
  paper's two motions with prp3lib;
- check accelerations against finite differences of velocities and against the matrix
  recursion of eq. (18).
:::
"""))
    c.append(setup(r"""
import numpy as np
import matplotlib.pyplot as plt

from prp3lib import Robot, CosineTrajectory, inverse_kinematics
from prp3lib.accelerations import joint_accelerations
from prp3lib.plotting import plot_legs
from prp3lib.teaching_dynamics import (ACCELERATION_TERMS, acceleration_terms,
                                       plot_acceleration_terms,
                                       joint_accelerations_base,
                                       platform_point_acceleration)
from prp3lib.exercises import check

robot = Robot()                   # the paper's data (chapter 1)
t = np.linspace(0.0, 3.0, 121)    # s, the paper's 3 s motions
"""))
    c.append(md(r"""
## What moves, and how fast it changes

Recall the three joints of a leg ([chapter 1](01-robot.ipynb)). The slider runs along
its fixed rail, direction $\vec e_i$, with the displacement $\lambda_{10}$; the collar is pinned
to the slider at $A_2 = A_1$ and turns with the platform, $\varphi_{21} = \phi$ (eq. 7); the
platform's edge $i$, direction $\vec d_i$, slides through the collar with $\lambda_{32}$.
[Chapter 4](04-velocities.ipynb) turned this into one vector condition per leg
(eq. 14): the point of the platform that is at $A_2$ at this instant moves with the slider
plus a slip along the edge,

$$
v_{10}\,\vec e_i + v_{32}\,\vec d_i = \dot{\vec r}^{\,G}_0 + \dot\phi\,\vec k\times\vec r_i,
\qquad \vec r_i = A_1 - G, \qquad \omega_{21} = \dot\phi .
$$

To differentiate it we need the rates of the three vectors in it:

- the rail is fixed, so $\dot{\vec e}_i = 0$;
- the edge belongs to the platform, so it turns with it: $\dot{\vec d}_i = \dot\phi\,\vec k\times\vec d_i$;
- $A_1$ moves along the rail and $G$ with the platform: $\dot{\vec r}_i = v_{10}\,\vec e_i - \dot{\vec r}^{\,G}_0$.
"""))
    c.append(md(r"""
## Differentiating the velocity condition

The left side gives the two relative accelerations plus a term from the turning edge:

$$
\frac{d}{dt}\left(v_{10}\vec e_i + v_{32}\vec d_i\right)
= \gamma_{10}\,\vec e_i + \gamma_{32}\,\vec d_i + v_{32}\dot\phi\,\vec k\times\vec d_i .
$$

The right side gives

$$
\ddot{\vec r}^{\,G}_0 + \ddot\phi\,\vec k\times\vec r_i + \dot\phi\,\vec k\times\left(v_{10}\vec e_i - \dot{\vec r}^{\,G}_0\right).
$$

In the last bracket we use eq. (14) once more, $v_{10}\vec e_i - \dot{\vec r}^{\,G}_0 = \dot\phi\,\vec k\times\vec r_i - v_{32}\vec d_i$,
and $\vec k\times(\vec k\times\vec r) = -\vec r$ for a vector of the plane:

$$
\dot\phi\,\vec k\times\left(v_{10}\vec e_i - \dot{\vec r}^{\,G}_0\right) = -\dot\phi^2\,\vec r_i - v_{32}\dot\phi\,\vec k\times\vec d_i .
$$

Moving the edge term of the left side to the right, the two $v_{32}\dot\phi\,\vec k\times\vec d_i$
add up:

$$
\gamma_{10}\,\vec e_i + \gamma_{32}\,\vec d_i =
\underbrace{\ddot{\vec r}^{\,G}_0}_{\text{translation}}
\;+\; \underbrace{\ddot\phi\,\vec k\times\vec r_i}_{\text{tangential}}
\;\underbrace{-\,\dot\phi^2\,\vec r_i}_{\text{centripetal}}
\;\underbrace{-\,2\,v_{32}\,\dot\phi\,\vec k\times\vec d_i}_{\text{Coriolis}},
\qquad \varepsilon_{21} = \ddot\phi .
$$

This is the planar content of eq. (17) of {cite:t}`staicu2012`, which writes the same thing with
the $3\times3$ matrices $a_{k0}$ and the unit vectors $\vec u_j$ (as printed, a vector stands where
the skew matrix $\tilde u_3$ is needed; see the [errata](errata.md)); $\varepsilon_{21} = \ddot\phi$
follows from eq. (7) differentiated twice.

The first three terms are the acceleration of the platform point at $A_2$, as for any point of
a rigid body. The last one is the **Coriolis term**, and each half of it has its own origin: one
comes from the direction of sliding $\vec d_i$ turning while the collar slides (the left side), the
other from the slip carrying the contact to platform points with a different velocity (the right
side). It vanishes when the platform does not turn ($\dot\phi = 0$) or the collar does not slide
($v_{32} = 0$); forgetting it is the classic mistake.

The left side has the same $2\times2$ matrix $[\vec e_i\ \vec d_i]$ as positions (eq. 10) and
velocities (eq. 14). Its determinant is $\vec e_i\times\vec d_i = \sin(\phi-\pi/3)$, so the
accelerations exist wherever the velocities do, away from the type I singularity. With
$\vec b_i$ for the right side and $\vec a\times\vec b = a_x b_y - a_y b_x$ (Cramer's rule),

$$
\gamma_{10} = \frac{\vec b_i\times\vec d_i}{\vec e_i\times\vec d_i}, \qquad
\gamma_{32} = \frac{\vec e_i\times\vec b_i}{\vec e_i\times\vec d_i} .
$$
"""))
    c.append(md(r"""
## The matrix recursion of eq. (18)

The paper also carries the accelerations from body to body along a leg, with the matrices
$a_{k,k-1}$ of [chapter 2](02-frames.ipynb), in the same way as it did for velocities
(eq. 11, 13). For body $k$, knowing body $k-1$, the angular acceleration is that of body
$k-1$ plus the relative one, $\varepsilon_{k,k-1}$ about $z_k$ (for our legs $0$, $\ddot\phi$,
$0$, so $\vec\varepsilon_{20} = \vec\varepsilon_{30}$ is $\ddot\phi$ about the normal of the plane;
the third term of eq. 18, a product of two angular velocities, vanishes in the plane, where all
rotation axes are parallel).
The acceleration of the joint $A_k$, in the frame $T_k$, is built from four pieces:

1. the acceleration of the previous joint, brought into the new frame by $a_{k,k-1}$;
2. the rigid-body step from $A_{k-1}$ to $A_k$ on body $k-1$, $a_{k,k-1}(\tilde\omega^2_{k-1,0} + \tilde\varepsilon_{k-1,0})\,\vec r_{k,k-1}$;
3. a Coriolis term $2 v_{k,k-1}\, a_{k,k-1}\tilde\omega_{k-1,0}a^T_{k,k-1}\vec u_3$ when joint $k$ slides on a turning body;
4. the relative acceleration $\gamma_{k,k-1}\vec u_3$ along the joint axis $z_k$.

For our legs: the slider (k = 1) only slides, $\vec\gamma_{10} = \gamma_{10}\vec u_3$ along its
$z_1$, the rail; the collar (k = 2) sits at the same point, $\vec r_{21} = 0$, and the slider does
not turn, so $A_2$ has the slider's acceleration; the platform (k = 3) adds the step
$\vec r_{32}$, of length $\lambda_{32}$ along the edge, the Coriolis term with $v_{32}$ and $\gamma_{32}$
along $z_3$. The recursion therefore ends at the acceleration of $A_3$, a point of the platform,
which rigid-body kinematics gives independently:
$\vec a_{A_3} = \ddot{\vec r}^{\,G}_0 + \ddot\phi\,\vec k\times\vec\rho - \dot\phi^2\vec\rho$ with
$\vec\rho = A_3 - G$. We use that as a check below.
"""))
    c.append(md(r"""
## The paper's two motions

Both follow the cosine law of eq. (4) for 3 s: a vertical translation of $G$ by $2y^* = 50$ mm
without rotation, and a rotation of the platform by $2\phi^* = 30°$ about $O$.
"""))
    c.append(code(r"""
vertical = CosineTrajectory(y_amp=0.025)          # y* = 25 mm
rotation = CosineTrajectory(phi_amp=np.pi / 12)   # phi* = 15 deg, in rad
kin_v = inverse_kinematics(robot, vertical, t)
kin_r = inverse_kinematics(robot, rotation, t)
"""))
    c.append(code(r"""
fig, axs = plt.subplots(1, 2, figsize=(9, 3.6), layout="constrained")
plot_legs(t, kin_v.gamma10, axs[0], symbol=r"\gamma_{10}", unit="m/s$^2$",
          title="Vertical motion: sliders")
plot_legs(t, kin_v.gamma32, axs[1], symbol=r"\gamma_{32}", unit="m/s$^2$",
          title="Vertical motion: collars");
"""))
    c.append(md(r"""
In the vertical motion the platform does not turn, so only the translation term is left, and
the $2\times2$ matrix depends on $\phi$ alone: every acceleration is a fixed multiple of
$\ddot y^G_0 = y^*(\pi/3)^2\cos(\pi t/3)$, a cosine that changes sign at $t = 1.5$ s. At
$\phi = 0$ the multiples are $(2, -1, -1)/\sqrt3$ for the sliders: slider A accelerates twice as
much as B and C, in the opposite direction. For the collars it is leg B's that takes the double
share.
"""))
    c.append(code(r"""
fig, axs = plt.subplots(1, 2, figsize=(9, 3.6), layout="constrained")
plot_legs(t, kin_r.gamma10, axs[0], symbol=r"\gamma_{10}", unit="m/s$^2$",
          title="Rotation motion: sliders")
plot_legs(t, kin_r.gamma32, axs[1], symbol=r"\gamma_{32}", unit="m/s$^2$",
          title="Rotation motion: collars");
"""))
    c.append(md(r"""
In the rotation the three curves coincide: turning about $O$ keeps the threefold symmetry of
the robot, so each leg sees the same motion. The curves are *not* a scaled copy of
$\ddot\phi$: they cross zero before $t = 1.5$ s, where $\ddot\phi$ does. The centripetal and
Coriolis terms grow with $\dot\phi^2$, largest near mid-motion, and they do not cancel, as the next
section shows.
"""))
    c.append(md(r"""
## How large is the Coriolis term?

`prp3lib.teaching_dynamics.acceleration_terms` solves the $2\times2$ system once for each
term of eq. (17); the four shares add up to the accelerations.
"""))
    c.append(code(r"""
fig, axs = plt.subplots(1, 2, figsize=(9, 4.0), layout="constrained")
plot_acceleration_terms(kin_r, "A", axs[0], which="gamma10")
plot_acceleration_terms(kin_r, "A", axs[1], which="gamma32")
axs[0].set_title("Rotation motion, slider A")
axs[1].set_title("Rotation motion, collar A")
for ax in axs:                                   # one legend, below the panels
    ax.get_legend().remove()
handles, labels = axs[0].get_legend_handles_labels()
fig.legend(handles, labels, loc="outside lower center", ncol=5);
"""))
    c.append(code(r"""
parts = acceleration_terms(kin_r)
k = int(np.argmin(np.abs(t - 1.5)))        # mid-motion: phi'' = 0, phi' largest
for name in ACCELERATION_TERMS:
    share = parts[name][0][k, 0] + 0.0           # leg A is column 0
    print(f"{name:12s} share of gamma10^A: {share: .5f} m/s^2")
print(f"{'total':12s}          gamma10^A: {kin_r.gamma10[k, 0]: .5f} m/s^2")
"""))
    c.append(md(r"""
At mid-motion the tangential term vanishes ($\ddot\phi = 0$) and the sign of $\gamma_{10}$ is
decided by the other two; the Coriolis share is larger than the centripetal one, and
leaving it out would even give the wrong sign. At the start and at the end of the motion
$\dot\phi = v_{32} = 0$ and only the tangential term remains.
"""))
    c.append(md(r"""
## Self-checks

Two checks run with the chapter (click to show their code). First, the accelerations of eq. (17)
must be the time derivatives of the velocities of eq. (14): a central difference of
`v10` and `v32`, computed by prp3lib at $t \pm h$, must reproduce `gamma10` and `gamma32`.
"""))
    c.append(selfcheck(r"""
h = 1e-5
inner = t[1:-1]
worst = 0.0
for motion, kin in ((vertical, kin_v), (rotation, kin_r)):
    kp = inverse_kinematics(robot, motion, inner + h)
    km = inverse_kinematics(robot, motion, inner - h)
    for rate_p, rate_m, acc in ((kp.v10, km.v10, kin.gamma10),
                                (kp.v32, km.v32, kin.gamma32)):
        worst = max(worst, np.abs((rate_p - rate_m) / (2 * h) - acc[1:-1]).max())
assert worst < 1e-8, worst
print(f"eq. (17) vs finite differences of eq. (14): {worst:.1e} m/s^2")
"""))
    c.append(md(r"""
Second, the matrix recursion of eq. (18), `prp3lib.accelerations.joint_accelerations`,
on a motion where all four terms are present (translation and rotation together): its first
step must give the slider acceleration $\gamma_{10}$ along $z_1$, and its last step, mapped to
the base frame, the rigid-body acceleration of the platform point $A_3$.
"""))
    c.append(selfcheck(r"""
combo = CosineTrajectory(x_amp=0.01, y_amp=-0.01, phi_amp=0.2)
kin_c = inverse_kinematics(robot, combo, t)
# the Coriolis term is present on this motion
assert np.abs(acceleration_terms(kin_c)["coriolis"][0]).max() > 1e-3
worst = 0.0
for j, leg in enumerate("ABC"):
    gam1 = joint_accelerations(robot, kin_c, leg)[0]                    # frame T1
    assert np.allclose(gam1[:, 2], kin_c.gamma10[:, j], rtol=0, atol=1e-15)
    assert np.allclose(gam1[:, :2], 0.0, atol=1e-15)
    a3_recursion = joint_accelerations_base(robot, kin_c, leg)[2][:, :2]
    a3_rigid = platform_point_acceleration(robot, kin_c, leg)
    worst = max(worst, np.abs(a3_recursion - a3_rigid).max())
assert worst < 1e-12, worst
print(f"eq. (18) at A3 vs rigid-body kinematics: {worst:.1e} m/s^2")
"""))
    c.append(md(r"""
## Exercises
"""))
    c += exercise("accelerations-1", r"""
At $t = 0$ the vertical motion starts from rest at the central configuration, with
$\ddot y^G_0 = y^*(\pi/3)^2$ and $y^* = 0.025$ m. Using eq. (17) and the central geometry of leg A,
$\vec e_A = (1/2,\ \sqrt3/2)$ and $\vec d_A = (1,\ 0)$, find $\gamma_{10}^A$ by hand, then confirm it
with prp3lib. Give `answer` in m/s² and check it with `check("accelerations-1", answer)`.
""", [r"""
# At rest phi' = v32 = 0, and phi'' = 0: only the translation term is left.
# The y row of eq. (17): gamma10 * sqrt(3)/2 + gamma32 * 0 = y''(0)
# (the x row gives gamma32).
ydd0 = 0.025 * (np.pi / 3) ** 2
by_hand = ydd0 / (np.sqrt(3) / 2)
answer = inverse_kinematics(robot, vertical, [0.0]).gamma10[0, 0]
print(f"by hand {by_hand:.6f} m/s^2, prp3lib {answer:.6f} m/s^2")
"""])
    c += exercise("accelerations-2", r"""
With prp3lib, compute the slider acceleration $\gamma_{10}^A$ of leg A at $t = 1.5$ s of the
rotation motion, and the share of the Coriolis term in it. Give `answer` (the whole
$\gamma_{10}^A$) in m/s² and check it with `check("accelerations-2", answer)`.
""", [r"""
kin = inverse_kinematics(robot, rotation, [1.5])
answer = kin.gamma10[0, 0]
coriolis = acceleration_terms(kin)["coriolis"][0][0, 0]
print(f"gamma10^A = {answer:.5f} m/s^2; the Coriolis share is {coriolis:.5f} m/s^2,")
print(f"so without it one would find {answer - coriolis:.5f} m/s^2, "
      "of the other sign.")
"""])
    c += exercise("accelerations-3", r"""
At $t = 0$ of the rotation motion ($\phi^* = 15°$) the platform is at rest at the central
configuration. Which terms of eq. (17) vanish? Derive $\gamma_{10}^A$ by hand from the remaining
one, using $A_1 - G = (l_0/(2\sqrt3),\ -l_0/2)$ for leg A, and show that it equals
$(l_0/3)\,\ddot\phi(0)$. Give `answer` in m/s² and check it with `check("accelerations-3", answer)`.
""", [r"""
# phi' = 0 and v32 = 0 at rest: translation (G does not move), centripetal
# and Coriolis vanish.
phidd0 = (np.pi / 12) * (np.pi / 3) ** 2            # rad/s^2, with phi* in radians
r_A = np.array([robot.l0 / (2 * np.sqrt(3)), -robot.l0 / 2])
b = phidd0 * np.array([-r_A[1], r_A[0]])            # phi'' k x r_A
by_hand = b[1] / (np.sqrt(3) / 2)                   # y row, since d_A = (1, 0)
answer = inverse_kinematics(robot, rotation, [0.0]).gamma10[0, 0]
print(f"by hand {by_hand:.6f}, (l0/3) phi''(0) = {robot.l0 / 3 * phidd0:.6f}, "
      f"prp3lib {answer:.6f} m/s^2")
"""])
    c.append(md(r"""
## Summary

Differentiating the velocity condition once more gives eq. (17): the same $2\times2$ system per
leg, now with the acceleration of the platform point at $A_2$ and a Coriolis term
$-2v_{32}\dot\phi\,\vec k\times\vec d_i$ on the right. The recursion of eq. (18) carries the same
information body by body and is what the wrenches of [chapter 7](07-wrenches.ipynb)
are built on; before that, [chapter 6](06-virtual-velocities.ipynb) prepares the
virtual motions that the principle of virtual work needs.
"""))
    return notebook(c)


# ===========================================================================
# Chapter 6: virtual velocities, eq. (15)-(16)
# ===========================================================================
def ch06():
    c = []
    c.append(md(r"""
# Virtual velocities

:::{admonition} Learning objectives
:class: tip
After this chapter you can

- say what a virtual motion is and why a unit one is enough;
- describe the three sets of eq. (16) of {cite:t}`staicu2012` for each leg: a slider moving
  alone, and fictitious translations of the joint $A_2$ across and along the rail;
- explain why, with the sliders locked, a $3\times3$ matrix $K$ fixes the platform's motion,
  and solve it;
- compute the virtual velocities with prp3lib and check them with the inverse Jacobian.
:::
"""))
    c.append(setup(r"""
import numpy as np
import matplotlib.pyplot as plt

from prp3lib import Robot, CosineTrajectory, PoseTrajectory, inverse_kinematics
from prp3lib.robot import E_RAIL
from prp3lib.velocities import inverse_jacobian, type_ii_matrix, virtual_velocities
from prp3lib.teaching_dynamics import (draw_virtual_motion, virtual_twist,
                                       virtual_velocity_table)
from prp3lib.exercises import check

robot = Robot()
"""))
    c.append(md(r"""
## What is a virtual motion?

Freeze the robot at one instant, in the pose $\vec q = (x^G_0, y^G_0, \phi)$. A *virtual motion* is
a set of velocities that we imagine for all the bodies at that pose. It must be compatible with
the joints we keep, but it has nothing to do with the velocities the robot actually has; in
particular the virtual motion of a robot at rest need not be zero.

The use of such motions is the principle of virtual work {cite}`tsai1999`: the virtual power
of all forces, inertia forces included, vanishes for every compatible virtual motion. An ideal
(frictionless) joint does no work in any motion it allows, so its reaction drops out. That is
a blessing, since we do not have to compute all the internal forces, and a difficulty when we
*want* one of them. The remedy is to allow, in imagination, a motion that the joint forbids:
then its reaction works and appears in the balance.

The virtual power of a force is linear in the velocities, so the size of a virtual motion does
not matter: we give one input the value 1 (m/s or rad/s) and derive everything else from it.
"""))
    c.append(md(r"""
## Three sets for each leg (eq. 16)

For each leg $j$ the paper uses three virtual motions; all other inputs are zero.

| set | what is given a unit velocity | the other legs | the force that works |
|---|---|---|---|
| a | slider $j$ along its rail, $\vec e_j$ (the collar's joint $A_2 = A_1$ goes with it) | sliders locked | actuator force $f_{10}^j$ |
| y | the joint $A_2$ of leg $j$, across the rail, $\vec y_1 = \vec k\times\vec e_j$; slider $j$ locked | sliders locked | $f_{21y}^j$, slider on collar across the rail |
| z | the joint $A_2$ of leg $j$, along the rail, $\vec z_1 = \vec e_j$; slider $j$ locked | sliders locked | $f_{21z}^j$, slider on collar along the rail |

In sets y and z the collar leaves its slider, which the real revolute joint forbids: this
fictitious translation is what lets the joint force at $A_2$ do work. In the paper, eq. (15) is
eq. (14) once more, now for virtual velocities and with extra terms for the imagined translations
of $A_2$ (two of its terms are misprinted, see the [errata](errata.md)); eq. (16) lists the unit
inputs of the three sets.

In every set the collars keep turning with the platform (eq. 7), so one virtual angular velocity
$\omega^v$ serves for the platform and the three collars, and each collar may slide along its
edge with a virtual $v^v_{32}$.
"""))
    c.append(md(r"""
## How the platform must move: the matrix $K$

Give the joint $A_2$ of leg $j$ the velocity $\vec u_j$ ($\vec e_j$ in sets a and z, $\vec y_1$ in
set y) and keep the joints $A_2$ of the other two legs still. Which platform twist
$(\vec v^{\,v}_G, \omega^v)$ is possible?

A collar holds its platform edge so that the edge can slide through it but not move across it.
The platform point at $A_2$ of leg $i$ may therefore differ from the joint's velocity $\vec u_i$
only along $\vec d_i$; across the edge, along the normal $\vec n_i = \vec k\times\vec d_i$,
both must agree:

$$
\vec n_i\cdot\left(\vec v^{\,v}_G + \omega^v\,\vec k\times\vec r_i\right) = \vec n_i\cdot\vec u_i ,
\qquad \vec r_i = A_1 - G, \qquad \vec u_i = \vec 0 \text{ for } i \ne j .
$$

Since $\vec n_i\cdot(\vec k\times\vec r_i) = \vec d_i\cdot\vec r_i$, the three legs give three
linear equations,

$$
K\begin{bmatrix}\vec v^{\,v}_G\\ \omega^v\end{bmatrix} = (\vec n_j\cdot\vec u_j)\,\hat{\mathbf e}_j,
\qquad
K = \begin{bmatrix}
\vec n_A^T & \vec r_A\cdot\vec d_A\\
\vec n_B^T & \vec r_B\cdot\vec d_B\\
\vec n_C^T & \vec r_C\cdot\vec d_C
\end{bmatrix},
$$

with $\hat{\mathbf e}_j$ the $j$-th unit column. Locking the two other inputs leaves the platform
exactly one degree of freedom, driven by the input: three equations for three unknowns. $K$ is
the type II matrix of [chapter 4](04-velocities.ipynb); where the three normals through
the collars meet in one point it is singular {cite:p}`bonev2003` and the virtual motion is no
longer determined.

The right sides are $\vec n_j\cdot\vec e_j = -\sin(\phi-\pi/3)$ and
$\vec n_j\cdot\vec y_1 = \cos(\phi-\pi/3)$. Two consequences:

1. Sets a and z move the platform in the same way (in both, $A_2$ of leg $j$ moves along the
   rail at unit speed). What differs is whether the slider moves with it, which matters for the
   work, not for the velocities.
2. Set y's twist is set a's multiplied by $\cos(\phi-\pi/3)/(-\sin(\phi-\pi/3))$.

Finally each collar slides along its edge by the difference of the two velocities at $A_2$:

$$
v^v_{32,i} = \vec d_i\cdot\left(\vec v^{\,v}_G + \omega^v\,\vec k\times\vec r_i - \vec u_i\right).
$$
"""))
    c.append(md(r"""
## Computing them

`prp3lib.velocities.virtual_velocities` takes the leg geometry of a pose and returns all
nine motions (three sets times three input legs); `prp3lib.teaching_dynamics.virtual_velocity_table`
lays them out, one row per motion.
"""))
    c.append(code(r"""
q0 = (0.01, 0.02, 0.1)              # xG, yG in m, phi in rad
kin0 = inverse_kinematics(robot, PoseTrajectory(q0), [0.0])
vv = virtual_velocities(kin0.geom)
virtual_velocity_table(robot, q0)
"""))
    c.append(md(r"""
Read the table by blocks. The rows of sets a and z are identical, as predicted. In each row of
set y the platform twist (the first three numbers) is that of the matching row of set a times one
and the same factor, and so are the slips of the two other legs' collars; only the slip of the
input leg's own collar is not scaled, because there the input itself, subtracted in the sliding
formula, points another way. The collar columns also show that an input at one leg makes
the platform slide through the collars of the other legs.

Within a set, $\omega^v$ is the same for the three input legs. This holds at every pose: the three
normals $\vec n_i$ are those of an equilateral triangle's edges and add up to zero, so the sum of
the three rows of $K$ gives $\omega^v\sum_i\vec r_i\cdot\vec d_i = \vec n_j\cdot\vec u_j$, whose
right side does not depend on $j$.

The arrows below show two of these motions: the unit input at $A_2$ of leg A (coloured) and the
resulting virtual velocities of $G$ and of the platform's corners (grey), drawn at 80 mm per m/s.
"""))
    c.append(code(r"""
fig, axs = plt.subplots(1, 2, figsize=(9.4, 4.9), layout="constrained")
draw_virtual_motion(robot, q0, "a", "A", axs[0])
draw_virtual_motion(robot, q0, "y", "A", axs[1]);
"""))
    c.append(md(r"""
## Self-checks

First, the library's closed form (cofactors of $K$) against a direct solution of
$K\,[\vec v^{\,v}_G;\ \omega^v] = (\vec n_j\cdot\vec u_j)\,\hat{\mathbf e}_j$ with
`np.linalg.solve`, using the matrix from `prp3lib.velocities.type_ii_matrix`, and the
collar velocities from the sliding formula above.
"""))
    c.append(selfcheck(r"""
K = type_ii_matrix(robot, np.reshape(q0, (3, 1)))[0]
g = kin0.geom
d = np.stack([g.dx[0], g.dy[0]], axis=1)             # edge directions d_i
r = np.stack([g.rx[0], g.ry[0]], axis=1)             # r_i = A1 - G
for key in "ayz":
    for j in range(3):
        e = E_RAIL[j]
        u = e if key in "az" else np.array([-e[1], e[0]])
        twist = np.linalg.solve(K, K[j, :2] @ u * np.eye(3)[j])     # K[j, :2] is n_j
        assert np.allclose(virtual_twist(vv, key, j)[0], twist, rtol=0, atol=1e-12)
        vP = twist[:2] + twist[2] * np.stack([-r[:, 1], r[:, 0]], axis=1)
        slide = np.einsum("ij,ij->i", d, vP - np.outer(np.eye(3)[j], u))
        assert np.allclose(vv.v32[key][0, j], slide, rtol=0, atol=1e-12)
print("virtual_velocities = direct solution of K, for all 9 motions")
"""))
    c.append(md(r"""
Second, an independent route through the inverse Jacobian of
[chapter 4](04-velocities.ipynb), whose rows come from eq. (14) leg by leg: it maps a platform
twist to the slider rates that produce it. Set a of leg $j$ is by definition "slider $j$ at unit
speed, the others still", so the inverse Jacobian applied to its twist must give the unit vector
$\hat{\mathbf e}_j$. We test it along a motion that translates and turns the platform.
"""))
    c.append(selfcheck(r"""
tt = np.linspace(0.0, 3.0, 31)
combo = CosineTrajectory(x_amp=0.01, y_amp=-0.01, phi_amp=0.2)
kin_c = inverse_kinematics(robot, combo, tt)
vv_c = virtual_velocities(kin_c.geom)
Jinv = inverse_jacobian(robot, kin_c.q)
worst = 0.0
for j in range(3):
    rates = np.einsum("nij,nj->ni", Jinv, virtual_twist(vv_c, "a", j))
    worst = max(worst, np.abs(rates - np.eye(3)[j]).max())
assert worst < 1e-12, worst
print(f"J^-1 (set a twist of leg j) = e_j to {worst:.1e}")
"""))
    c.append(md(r"""
## Exercises
"""))
    c += exercise("virtual-velocities-1", r"""
At the central configuration, show by hand that set a of leg A turns the platform with
$\omega^v = 1/l_0$ per m/s of slider speed. Hints: there, $\vec r_i\cdot\vec d_i$ has the same
value for the three legs, and $\vec n_A + \vec n_B + \vec n_C = \vec 0$; add the three rows of $K$.
Then compute $\omega^v$ with prp3lib. Give `answer` in rad/s (per m/s) and check it with
`check("virtual-velocities-1", answer)`.
""", [r"""
kc = inverse_kinematics(robot, PoseTrajectory((0.0, 0.0, 0.0)), [0.0])
g = kc.geom
rd = g.rx[0] * g.dx[0] + g.ry[0] * g.dy[0]        # r_i . d_i for i = A, B, C
print("r_i . d_i =", rd.round(5), " and l0 / (2 sqrt3) =",
      round(robot.l0 / (2 * np.sqrt(3)), 5))
# Sum of the rows: (n_A + n_B + n_C) . vG + 3 (r . d) omega = n_A . e_A
#                                                         = -sin(-pi/3) = sqrt(3)/2
by_hand = (np.sqrt(3) / 2) / (3 * rd[0])           # = 1 / l0
answer = virtual_velocities(kc.geom).omega["a"][0, 0]
print(f"by hand {by_hand:.5f}, 1/l0 = {1 / robot.l0:.5f}, "
      f"prp3lib {answer:.5f} rad/s per m/s")
"""])
    c += exercise("virtual-velocities-2", r"""
At the pose $\vec q_0 = (0.01\ \text{m},\ 0.02\ \text{m},\ 0.1\ \text{rad})$ used above, compute with
prp3lib the virtual velocity $\vec v^{\,v}_G$ of $G$ (its two components) for set y of leg B (a unit translation
of the joint $B_2$ across its rail). Give `answer` as two numbers in m/s and check it with
`check("virtual-velocities-2", answer)`.
""", [r"""
answer = virtual_twist(vv, "y", "B")[0, :2]        # vv was computed at q0 above
print("set y, leg B: vG =", answer.round(5), "m/s;  set a, leg B: vG =",
      virtual_twist(vv, "a", "B")[0, :2].round(5), "m/s")
"""])
    c += exercise("virtual-velocities-3", r"""
Show from the equations of $K$ that the ratio $\omega^v_y/\omega^v_a$ of the platform's virtual
angular velocities in sets y and a is the same for the three input legs and depends on $\phi$
only. Compute it with prp3lib for leg C at $\vec q_0$ and compare with your formula. Give `answer`
(dimensionless) and check it with `check("virtual-velocities-3", answer)`.
""", [r"""
# Both twists solve K x = (n_j . u_j) e_j with the same K: only the scalar
# n_j . u_j differs,
# n_j . y1 = cos(phi - pi/3) and n_j . e_j = -sin(phi - pi/3), the same for every leg.
phi = q0[2]
formula = np.cos(phi - np.pi / 3) / (-np.sin(phi - np.pi / 3))
ratios = vv.omega["y"][0] / vv.omega["a"][0]
answer = ratios[2]
print("ratios for legs A, B, C:", ratios.round(6), " formula:", round(formula, 6))
"""])
    c.append(md(r"""
## Summary

A virtual motion is a velocity field we choose at a frozen pose. Eq. (16) chooses nine per pose:
a unit slider speed (set a) or a unit fictitious translation of a joint $A_2$ across or along its
rail (sets y, z), with all other inputs locked. The platform's twist then follows from the
$3\times3$ system $K$, and the collars' slips from it. [Chapter 8](08-virtual-work.ipynb) weighs the wrenches of [chapter 7](07-wrenches.ipynb)
with these velocities.
"""))
    return notebook(c)


# ===========================================================================
# Chapter 7: wrenches, eq. (19)-(22)
# ===========================================================================
def ch07():
    c = []
    c.append(md(r"""
# Weight and inertia wrenches

:::{admonition} Learning objectives
:class: tip
After this chapter you can

- write the inertia force and moment of a body about its first joint (eq. 20 of
  {cite:t}`staicu2012`), with the inertia taken about that joint;
- write the wrench of the weight with $y_0$ pointing up (eq. 19), and explain its sign;
- form the wrench that each body requires (eq. 22) and accumulate it down an open chain (eq. 21);
- compute all of them with prp3lib and check the matrix route against the component form.
:::
"""))
    c.append(setup(r"""
import numpy as np
import matplotlib.pyplot as plt

from prp3lib import Robot, CosineTrajectory, PoseTrajectory
from prp3lib import inverse_kinematics
from prp3lib.frames import a10, u3
from prp3lib.plotting import plot_legs
from prp3lib.wrenches import planar_wrenches, wrench_tree
from prp3lib.teaching_dynamics import (body_wrenches_base,
                                       tree_components, wrench_table)
from prp3lib.exercises import check

robot = Robot()
t = np.linspace(0.0, 3.0, 121)
vertical = CosineTrajectory(y_amp=0.025)
rotation = CosineTrajectory(phi_amp=np.pi / 12)
"""))
    c.append(md(r"""
## Cutting the robot into open trees

The principle of virtual work needs, for every body, the wrench that its motion and its weight
require. The paper organises this bookkeeping by cutting the closed robot into three open chains
that start at the base. The platform is attached to one of them, leg A's, which becomes a tree
slider A → collar A → platform; legs B and C end at their collars. The cut costs nothing: the
virtual velocities of chapter [virtual velocities](06-virtual-velocities.ipynb) already move the
platform consistently with all three collars.

| body | frame | reference point (first joint) | mass centre | inertia about the reference point |
|---|---|---|---|---|
| slider 1 | $T_1$, $z_1$ along the rail | $A_1$ | $A_1$ | none needed (it does not turn) |
| collar 2 | $T_2$, $z_2$ normal to the plane | $A_2 = A_1$ | $A_2$ | $J_2$ |
| platform 3 | $T_3$, $z_3$ along edge $i$ | $A_3$ | $G$, with $\lvert GA_3\rvert = l_0/\sqrt3$ | $J_3 + m_3 l_0^2/3$ |

In prp3lib `robot.J3` is the platform's inertia about $G$; the value about $A_3$ that the paper's
formulas need is `robot.J3_A3` (parallel-axis theorem).
"""))
    c.append(md(r"""
## The inertia wrench about a joint (eq. 20)

Take a body of mass $m$ with centre $C$, a reference point $A$ of the body (its first joint) and
$\vec r^{\,C}$ from $A$ to $C$. With $\vec\gamma$ the acceleration of $A$, the body's angular
velocity $\vec\omega$ and angular acceleration $\vec\varepsilon$, the mass centre accelerates with

$$
\vec a_C = \vec\gamma + \vec\varepsilon\times\vec r^{\,C} + \vec\omega\times(\vec\omega\times\vec r^{\,C})
= \vec\gamma + (\tilde\omega^2 + \tilde\varepsilon)\,\vec r^{\,C},
$$

where $\tilde{\ }$ is the matrix of the cross product. The inertia force is $-m\vec a_C$, and its
moment about $A$, together with the inertia couple $-J_C\vec\varepsilon$, is
$-\vec r^{\,C}\times m\vec a_C - J_C\vec\varepsilon$. In the plane
$\vec r\times(\vec\varepsilon\times\vec r) = \lvert\vec r\rvert^2\vec\varepsilon$ and
$\vec r\times(\vec\omega\times(\vec\omega\times\vec r)) = \vec 0$, so

$$
\begin{aligned}
\vec F^{in} &= -m\left[\vec\gamma + (\tilde\omega^2 + \tilde\varepsilon)\,\vec r^{\,C}\right],\\
\vec M^{in} &= -\left[m\,\tilde r^{\,C}\vec\gamma + \hat J\,\vec\varepsilon
+ \tilde\omega\,\hat J\,\vec\omega\right],
\qquad \hat J = J_C + m\lvert\vec r^{\,C}\rvert^2 ,
\end{aligned}
$$

which is eq. (20); the gyroscopic term $\tilde\omega\hat J\vec\omega$ belongs to the spatial
formula and vanishes in the plane. Two points deserve care:

- the mass multiplies only the $\tilde r^{\,C}\vec\gamma$ term (the printed eq. 20 puts $m_k$ in
  front of the whole bracket, which would give $m_k\hat J_k$ the units kg² m²; see the
  [errata](errata.md));
- $\hat J$ is the inertia about the reference point: about $A_3$ for the platform. Using $J_3$
  about $G$ in eq. (20) is wrong, since the $m\,\tilde r^{\,C}\vec\gamma$ term only accounts for the
  motion of $A_3$.
"""))
    c.append(md(r"""
## The weight wrench (eq. 19)

The weight of body $k$ points down. With $y_0$ up it is $-m_k g\,\vec y_0$, and in the body's frame
$\vec F^*_k = -m_k g\, a_{k0}\vec u_2$ (the matrix $a_{k0}$ converts base components into frame
$T_k$). Its moment about the reference point is $\vec M^*_k = \tilde r^{\,C}_k\vec F^*_k$. The
printed eq. (19) has $+9.81\,m_k a_{k0}\vec u_2$, an upward force with our $y_0$; prp3lib uses the
weight itself, so that eq. (22) below gives the force *required* to produce the motion. The
[errata](errata.md) record this.

## Required wrench (eq. 22) and accumulation (eq. 21)

Newton's law for body $k$: the force from its neighbours plus its weight equals
$m_k\vec a_C$. The force the neighbours must supply is therefore

$$
\vec F_{k0} = -\vec F^{in}_k - \vec F^*_k, \qquad \vec M_{k0} = -\vec M^{in}_k - \vec M^*_k ,
$$

eq. (22), the *required wrench* of the body about its first joint. At rest it is just $m_k g\,\vec y_0$
(plus its moment): what holds the body up.

Going down a tree from its tip, joint $k$ has to supply its own body and everything beyond it,
eq. (21):

$$
\vec F_k = \vec F_{k0} + a^T_{k+1,k}\vec F_{k+1}, \qquad
\vec M_k = \vec M_{k0} + a^T_{k+1,k}\vec M_{k+1} + \tilde r_{k+1,k}\,a^T_{k+1,k}\vec F_{k+1},
$$

where $a^T_{k+1,k}$ brings vectors from frame $T_{k+1}$ to $T_k$ and the last term moves the
moment of $\vec F_{k+1}$ from $A_{k+1}$ to $A_k$ ($\vec r_{k+1,k}$ runs from $A_k$ to $A_{k+1}$).
In leg A, $\vec F_3$ is the platform's requirement at $A_3$, $\vec F_2$ that of collar and
platform at $A_2$, and $\vec F_1$ that of slider, collar and platform at $A_1$; in legs B and C,
$\vec F_3 = \vec 0$.
"""))
    c.append(md(r"""
## The wrenches at one instant

`prp3lib.teaching_dynamics.wrench_table` lists the three wrenches of eq. (19), (20) and
(22) for the bodies of a leg, in base-frame components (moments counter-clockwise, each about the
body's own first joint). At the start of the vertical motion the robot is at rest but
accelerates upwards with $\ddot y_G = y^*(\pi/3)^2 \approx 0.027$ m/s², tiny next to $g$.
"""))
    c.append(code(r"""
start = inverse_kinematics(robot, vertical, [0.0])
wrench_table(robot, start, "A")
"""))
    c.append(md(r"""
The weights dominate: the inertia forces are smaller by the factor $g/\ddot y_G \approx 360$,
between two and three orders of magnitude. The platform's
required moment about $A_3$ is, up to the small inertia part, the opposite of the moment of its
weight about that point: $G$ is not above $A_3$.

The library returns each vector in its body's frame, as the paper does. Leg B at rest, whose rail
is horizontal: in $T_1$ the vertical is $-y_1$ (since $\vec e_B$ points along $-x_0$).
"""))
    c.append(code(r"""
rest = inverse_kinematics(robot, PoseTrajectory((0.0, 0.0, 0.0)), [0.0])
(F1, M1), (F2, M2), (F3, M3) = wrench_tree(robot, rest, "B")
print("leg B, F1 in frame T1:", F1[0].round(4), "N")
F1_base = a10(robot.alpha[1]).T @ F1[0]     # from frame T1 to the base
print("leg B, F1 in the base:", F1_base.round(4), "N")
print("leg B, F3:", F3[0], "(the platform is in leg A's tree)")
"""))
    c.append(md(r"""
## Along the motions

The rail component $u_3^T\vec F_1$ of the accumulated force at each slider, for the two motions of
the paper (`prp3lib.teaching_dynamics.tree_components`):
"""))
    c.append(code(r"""
kin_v = inverse_kinematics(robot, vertical, t)
kin_r = inverse_kinematics(robot, rotation, t)
tc_v, tc_r = tree_components(robot, kin_v), tree_components(robot, kin_r)
# leg A's tree also holds the platform
tree_mass = robot.m1 + robot.m2 + np.array([robot.m3, 0.0, 0.0])
weights = tree_mass * robot.g * np.sin(robot.alpha)     # N, along each rail
print("tree weights along the rails (N):", weights.round(4).tolist())
print("u3^T F1 at t = 0, vertical (N):  ", tc_v.F1z[0].round(4).tolist())
"""))
    c.append(md(r"""
Each $u_3^T\vec F_1$ is, to within a fraction of a newton, the weight of the tree projected on the
rail, the same at every pose: a force has no lever arm to change. Leg A carries the platform;
leg B's rail is horizontal, so the weights of its slider and collar have no component along it.
What is left once the weights are taken off is the dynamic part, $\sum m\,\vec a_C\cdot\vec e_i$
over the tree, written $\Delta F_{1z} = u_3^T\vec F_1 - W_z$ below, with $W_z$ the weight of the
tree along the rail (the array `weights` above):
"""))
    c.append(code(r"""
fig, axs = plt.subplots(1, 2, figsize=(10, 3.8), layout="constrained")
dF = dict(symbol=r"\Delta F_{1z}", unit="N")
plot_legs(t, tc_v.F1z - weights, axs[0], title="Vertical motion", **dF)
plot_legs(t, tc_r.F1z - weights, axs[1], title="Rotation motion", **dF);
"""))
    c.append(md(r"""
The dynamic parts are a few thousandths of the weights and follow the accelerations of
chapter [accelerations](05-accelerations.ipynb): in the rotation $G$ stays at $O$, so only the sliders
and collars accelerate along the rails. Which of these loads the actuators actually feel is
decided in chapter [virtual work](08-virtual-work.ipynb).
"""))
    c.append(md(r"""
## Self-checks

The component form `prp3lib.wrenches.planar_wrenches` (used by the fast route of
`prp3lib.virtual_work.inverse_dynamics`) must agree with the accumulation of eq. (21) done
with the $3\times3$ matrices, on a motion that translates and turns. Note that its `F10z` is the
slider's own term $u_3^T\vec F_{10}$, so the accumulated $u_3^T\vec F_1$ is `F10z + F2z`.
"""))
    c.append(selfcheck(r"""
general = CosineTrajectory(x_amp=0.01, y_amp=-0.01, phi_amp=0.2)
kin_c = inverse_kinematics(robot, general, t)
tree, comp = tree_components(robot, kin_c), planar_wrenches(robot, kin_c)
pairs = {"F1z": (tree.F1z, comp.F10z + comp.F2z),
         "F2y": (tree.F2y, comp.F2y), "F2z": (tree.F2z, comp.F2z),
         "M2sum": (tree.M2sum, comp.M2sum), "F3z": (tree.F3z, comp.F3z)}
for name, (a, b) in pairs.items():
    assert np.allclose(a, b, rtol=0, atol=1e-12), name
print("eq. (21), 3x3 matrices = component form:", ", ".join(pairs))
"""))
    c.append(md(r"""
Hand values: at rest the accumulated force at $A_1$ of leg B, in the base, must be the weight of
slider B and collar B turned upwards, $(m_1+m_2)g\,\vec y_0$, and leg A's $\vec F_3$ the platform's,
$m_3 g\,\vec y_0$; along any motion the platform's inertia force must be $-m_3\ddot{\vec r}_G$,
read directly from the trajectory.
"""))
    c.append(selfcheck(r"""
F1_B = a10(robot.alpha[1]).T @ wrench_tree(robot, rest, "B")[0][0][0]
m12g = (robot.m1 + robot.m2) * robot.g
assert np.allclose(F1_B, [0.0, m12g, 0.0], atol=1e-12)
F3_A = body_wrenches_base(robot, rest, "A", "required")[2][0][0]
assert np.allclose(F3_A, [0.0, robot.m3 * robot.g, 0.0], atol=1e-12)
F_in = body_wrenches_base(robot, kin_c, "A", "inertia")[2][0]
a_G = kin_c.qdd[:2].T                # the trajectory's acceleration of G
assert np.allclose(F_in[:, :2], -robot.m3 * a_G, rtol=0, atol=1e-12)
print(f"at rest F1 of leg B = (m1 + m2) g y0 = {F1_B[1]:.4f} N,"
      " and F3 of leg A = m3 g y0")
print("along the motion the platform's inertia force is -m3 a_G")
"""))
    c.append(md(r"""
## Exercises
"""))
    c += exercise("wrenches-1", r"""
At rest at the central configuration, find by hand the component along rail A ($z_1$) of the
accumulated force $\vec F_1$ of leg A, then read it from
`prp3lib.wrenches.wrench_tree`. Give `answer` in N and check it with `check("wrenches-1", answer)`.
""", [r"""
# At rest every required force is m g y0; leg A's tree holds slider A,
# collar A and the platform. Along rail A: y0 . e_A = sin(alpha_A).
by_hand = (robot.m1 + robot.m2 + robot.m3) * robot.g * np.sin(np.pi / 3)
answer = wrench_tree(robot, rest, "A")[0][0][0] @ u3
print(f"by hand {by_hand:.4f} N, prp3lib {answer:.4f} N")
"""])
    c += exercise("wrenches-2", r"""
At $t = 0$ of the rotation motion, compute with prp3lib the moment of the platform's inertia forces
about $A_3$ (eq. 20), as its $z_0$ component in the base frame (use
`prp3lib.teaching_dynamics.body_wrenches_base` with `kind="inertia"`). Explain why it equals
$-J_3\ddot\phi$ with $J_3$ taken about $G$, although eq. (20) uses the inertia about $A_3$. Give
`answer` in N m and check it with `check("wrenches-2", answer)`.
""", [r"""
k0 = inverse_kinematics(robot, rotation, [0.0])
answer = body_wrenches_base(robot, k0, "A", "inertia")[2][1][0, 2]
phidd0 = k0.qdd[2, 0]
# G is fixed and phi' = 0 at t = 0, so
#   gamma_A3 = phi'' k x (A3 - G) = -phi'' k x r^C,
#   m3 r^C x gamma_A3 = -m3 |r^C|^2 phi'' k.
# This cancels the transfer term of J3_A3 = J3 + m3 |r^C|^2 and leaves
# -J3 phi''.
print(f"prp3lib:                        {answer:.6f} N m")
print(f"-J3 phi'':                      {-robot.J3 * phidd0:.6f} N m")
print(f"-J3_A3 phi'' alone would give:  {-robot.J3_A3 * phidd0:.6f} N m")
"""])
    c += exercise("wrenches-3", r"""
At rest at the central configuration, compute the sum $\sum_i u_3^T\vec M_2^i$ of the accumulated
moments about the three joints $A_2$ by hand, and with prp3lib (`planar_wrenches(robot, rest).M2sum`).
Which body's weight produces it? Give `answer` in N m and check it with `check("wrenches-3", answer)`.
""", [r"""
# Sliders and collars have their mass centres on the joints: no moment
# about A2. The platform (only in leg A's tree) has its weight at G, and
# A2 of leg A is at (l0/(2 sqrt3), -l0/2) from G.
xA2 = robot.l0 / (2 * np.sqrt(3))
by_hand = (-xA2) * robot.m3 * robot.g      # z of (G - A2) x (m3 g y0)
answer = planar_wrenches(robot, rest).M2sum[0]
print(f"by hand {by_hand:.4f} N m, prp3lib {answer:.4f} N m")
"""])
    c.append(md(r"""
## Summary

For each body, eq. (20) gives its inertia wrench about its first joint, with the inertia about that
joint; eq. (19) its weight; eq. (22) their opposite, the wrench the body requires; eq. (21)
accumulates these requirements down leg A's tree (which carries the platform) and down the short
trees of legs B and C. The next chapter, [virtual work](08-virtual-work.ipynb), projects them on
the virtual motions of chapter [virtual velocities](06-virtual-velocities.ipynb).
"""))
    return notebook(c)


# ===========================================================================
# Chapter 8: virtual work, eq. (23)-(25)
# ===========================================================================
def ch08():
    c = []
    c.append(md(r"""
# Virtual work: actuator and joint forces

:::{admonition} Learning objectives
:class: tip
After this chapter you can

- state the principle of virtual work for a robot in motion, inertia forces included;
- explain how each virtual motion of eq. (16) exposes exactly one unknown force;
- derive eq. (23)-(25) of {cite:t}`staicu2012`, with the correction of eq. (24)-(25);
- compute the actuator forces and powers and the joint forces at $A_2$, at a pose and along the
  vertical motion;
- check them by a second route, by statics from the potential energy and by the balance of a slider.
:::
"""))
    c.append(setup(r"""
import numpy as np
import matplotlib.pyplot as plt

from prp3lib import Robot, CosineTrajectory, PoseTrajectory
from prp3lib import inverse_dynamics, inverse_kinematics
from prp3lib.velocities import inverse_jacobian
from prp3lib.plotting import plot_f21y, plot_f21z, plot_legs, plot_powers
from prp3lib.teaching_dynamics import (forces_table, printed_joint_forces,
                                       static_actuator_forces,
                                       virtual_work_table)
from prp3lib.exercises import check


def legend_above(ax):
    # the legend in one row above the curves, where it hides no data
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.3 * (hi - lo))
    ax.legend(loc="upper center", ncols=3)

robot = Robot()
t = np.linspace(0.0, 3.0, 121)
vertical = CosineTrajectory(y_amp=0.025)
"""))
    c.append(md(r"""
## The principle

Add to the real forces of every body its inertia force and moment (d'Alembert): the robot is then
in equilibrium at every instant. The principle of virtual work states that this equilibrium
holds if and only if the total virtual power of all these forces vanishes for every virtual motion
compatible with the constraints ({cite:t}`tsai1999`, {cite:t}`lynch2017`). Frictionless joints
contribute nothing as long as the virtual motion respects them.

With the required wrenches of chapter [wrenches](07-wrenches.ipynb),
$(\vec F_{k0}, \vec M_{k0}) = -(\text{inertia}) - (\text{weight})$ about the first joint $A_k$ of each
body, the principle reads: the virtual power of the forces that the virtual motion lets work equals

$$
\sum_{\text{bodies}}\left(\vec F_{k0}\cdot\vec v^{\,v}_{A_k} + \vec M_{k0}\cdot\vec\omega^{\,v}_k\right).
$$

## One unknown per virtual motion

The virtual motions of chapter [virtual velocities](06-virtual-velocities.ipynb) are built so that
the left side has a single term:

- **set a, leg $j$:** only slider $j$ moves along its rail, all joints intact. The locked actuators
  do not move, the ideal joints do no work; only the actuator force $f_{10}^j$ works, at unit speed.
- **set y, leg $j$:** all three sliders are locked and collar $j$ is moved across its rail, away
  from its slider: the slider's force on the collar does work through its component $f_{21y}^j$
  along $\vec y_1$.
- **set z, leg $j$:** the same along the rail, exposing $f_{21z}^j$.

So each unknown equals the virtual power of the required wrenches for its own set.
"""))
    c.append(md(r"""
## From body powers to eq. (23)-(25)

Group the bodies along the open trees of chapter [wrenches](07-wrenches.ipynb). In every set:

- the bodies of leg $j$ beyond the moving joint translate with the unit input. Their power is the
  component of the accumulated force along the input: $u_3^T\vec F^j_1$ in set a (slider, collar,
  and for leg A the platform), $u_2^T a^T_{21}\vec F^j_2$ or $u_3^T a^T_{21}\vec F^j_2$ in sets y
  and z (the collar and what it carries; the slider stays still);
- the three collars turn with $\omega^v$ about their joints $A_2$, and so does the platform, whose
  moment about $A_2$ of leg A is contained in $\vec M^A_2$: $\omega^v\sum_i u_3^T\vec M^i_2$;
- the platform slides along edge A through collar A: $v^{Av}_{32}\,u_3^T\vec F^A_3$.

The collars of B and C also slide along their edges, but their trees stop at the collars: the
platform's whole motion is already counted through leg A's tree. Hence, for an input at leg $j$,

$$
\begin{aligned}
f^j_{10} &= u_3^T\vec F^j_1 + \omega^v_{a}\sum_i u_3^T\vec M^i_2 + v^{Av}_{32,a}\,u_3^T\vec F^A_3, &&(23)\\
f^j_{21y} &= u_2^T a^T_{21}\vec F^j_2 + \omega^v_{y}\sum_i u_3^T\vec M^i_2 + v^{Av}_{32,y}\,u_3^T\vec F^A_3, &&(24)\\
f^j_{21z} &= u_3^T a^T_{21}\vec F^j_2 + \omega^v_{z}\sum_i u_3^T\vec M^i_2 + v^{Av}_{32,z}\,u_3^T\vec F^A_3, &&(25)
\end{aligned}
$$

where the subscript names the set of virtual velocities of the input leg $j$.

:::{note}
The printed eq. (24)-(25) reuse the virtual velocities of set a. Each force needs its own set.
Set z moves the platform exactly as set a, so eq. (25) gives the right numbers anyway; eq. (24) does
not (see the [errata](errata.md) and the figure below).
:::

Subtracting (25) from (23) for the same leg leaves only the difference of the direct terms,
$u_3^T\vec F_1 - u_3^T a^T_{21}\vec F_2 = u_3^T\vec F_{10} = m_1(\gamma_{10} + g\sin\alpha_i)$:

$$
f^i_{21z} = f^i_{10} - m_1\left(\gamma^i_{10} + g\sin\alpha_i\right),
$$

which is simply Newton's law for the slider along its rail.

Signs of the outputs: $f_{10}$ is the actuator's force on the slider along $\vec e_i$, and
$p_{10} = f_{10}v_{10}$ its power; $f_{21y}$ and $f_{21z}$ are the components of the force of the
slider on the collar along $\vec y_1 = \vec k\times\vec e_i$ and $\vec z_1 = \vec e_i$.
"""))
    c.append(md(r"""
## At a pose

`prp3lib.virtual_work.inverse_dynamics` returns all outputs; here at rest at the pose
$\vec q_0 = (0.01\ \text{m},\ 0.02\ \text{m},\ 0.1\ \text{rad})$.
"""))
    c.append(code(r"""
q0 = (0.01, 0.02, 0.1)
dyn0 = inverse_dynamics(robot, PoseTrajectory(q0), [0.0])
forces_table(dyn0)
"""))
    c.append(md(r"""
The three terms of each formula (`prp3lib.teaching_dynamics.virtual_work_table`) show how
the loads are shared: the direct term carries the leg's own tree, the rotation term distributes
the moment of the platform's weight about $A_2$ of leg A over the three legs, and the sliding term
the platform's force along edge A.
"""))
    c.append(code(r"""
virtual_work_table(robot, dyn0.kin)
"""))
    c.append(md(r"""
## Along the vertical motion
"""))
    c.append(code(r"""
dyn_v = inverse_dynamics(robot, vertical, t)
fig, axs = plt.subplots(2, 2, figsize=(10, 7), layout="constrained")
plot_legs(t, dyn_v.f10, axs[0, 0], symbol="f_{10}", unit="N",
          title="Actuator forces")
plot_powers(dyn_v, axs[0, 1])
plot_f21y(dyn_v, axs[1, 0])
plot_f21z(dyn_v, axs[1, 1])
legend_above(axs[1, 0])
"""))
    c.append(md(r"""
The weights dominate. As the platform rises, the geometry shares them out differently (leg A's
actuator force decreases by about 3 N over the motion), and a small dynamic part, shaped like
$\ddot y_G$, rides on top. The powers start and end at zero with the slider velocities and are
positive for all three legs: slider A moves along $+\vec e_A$ with a positive force, sliders B and
C move along $-\vec e_i$ with negative forces, so every actuator delivers energy, A the most.
Chapter [simulations](09-simulations.ipynb) redraws the paper's figures for both motions.

How much does the erratum of eq. (24) matter? The difference between the printed form (set a's
virtual velocities) and the corrected one is several newtons, even at rest, comparable with the
joint forces themselves:
"""))
    c.append(code(r"""
kin_r = inverse_kinematics(robot, CosineTrajectory(phi_amp=np.pi / 12), t)
dyn_r = inverse_dynamics(robot, None, t, kin=kin_r)
fig, axs = plt.subplots(1, 2, figsize=(10, 3.8), layout="constrained")
for ax, dyn, name in zip(axs, (dyn_v, dyn_r), ("Vertical", "Rotation")):
    delta = printed_joint_forces(robot, dyn.kin)[0] - dyn.f21y
    plot_legs(t, delta, ax, symbol=r"\Delta f_{21y}", unit="N",
              title=f"{name} motion: printed eq. (24) minus corrected")
"""))
    c.append(md(r"""
## Self-checks

**Two routes.** `method="planar"` evaluates eq. (19)-(25) with component arrays,
`method="matrix"` with the paper's $3\times3$ recursions; they must agree.
"""))
    c.append(selfcheck(r"""
motions = {"vertical": vertical,
           "rotation": CosineTrajectory(phi_amp=np.pi / 12),
           "translation and rotation":
               CosineTrajectory(x_amp=0.01, y_amp=-0.01, phi_amp=0.2)}
worst = 0.0
for name, motion in motions.items():
    kin = inverse_kinematics(robot, motion, t)
    fast = inverse_dynamics(robot, motion, t, kin=kin, method="planar")
    slow = inverse_dynamics(robot, motion, t, kin=kin, method="matrix")
    for out in ("f10", "f21y", "f21z", "p10"):
        diff = np.abs(getattr(fast, out) - getattr(slow, out)).max()
        worst = max(worst, diff)
assert worst < 1e-9, worst
print(f"planar = matrix route to {worst:.1e} N on {len(motions)} motions")
"""))
    c.append(md(r"""
**Statics from the potential energy.** At rest only gravity works. The potential energy is
$V = m_3 g\,y_G + (m_1+m_2)\,g\sum_i y_{A_1,i}$ (the collars sit on the sliders), and a slider
displacement raises its joint by $\sin\alpha_i\,\delta\lambda^i_{10}$. With $J = (J^{-1})^{-1}$ from
`prp3lib.velocities.inverse_jacobian`, $\delta y_G = \sum_i J_{2i}\,\delta\lambda^i_{10}$ (the
second row of $J$, the $y_G$ row, is `J[1]` in Python), and the actuator forces must be the
gradient of $V$:

$$
f^i_{10} = \frac{\partial V}{\partial\lambda^i_{10}} = m_3 g\,J_{2i} + (m_1+m_2)\,g\sin\alpha_i .
$$

This route uses no wrench at all (`prp3lib.teaching_dynamics.static_actuator_forces`).
"""))
    c.append(selfcheck(r"""
poses = [(0.0, 0.0, 0.0), q0, (-0.02, 0.01, -0.15), (0.015, -0.02, 0.25)]
worst = 0.0
for q in poses:
    f_vw = inverse_dynamics(robot, PoseTrajectory(q), [0.0]).f10[0]
    f_pe = static_actuator_forces(robot, q)
    worst = max(worst, np.abs(f_vw - f_pe).max())
assert worst < 1e-10, worst
print(f"eq. (23) at rest = grad V at {len(poses)} poses,"
      f" to {worst:.1e} N")
"""))
    c.append(md(r"""
**The slider's balance**, $f_{21z} = f_{10} - m_1(\gamma_{10} + g\sin\alpha_i)$, along a motion that
translates and turns:
"""))
    c.append(selfcheck(r"""
kin = inverse_kinematics(robot, motions["translation and rotation"], t)
dyn = inverse_dynamics(robot, None, t, kin=kin)
g_rail = robot.g * np.sin(robot.alpha)        # g along each rail
balance = dyn.f10 - robot.m1 * (kin.gamma10 + g_rail)
assert np.allclose(dyn.f21z, balance, rtol=0, atol=1e-10)
print("f21z = f10 - m1 (gamma10 + g sin alpha), legs A, B, C")
"""))
    c.append(md(r"""
## Exercises
"""))
    c += exercise("virtual-work-1", r"""
At rest at the central configuration, the $y_G$ row of the Jacobian is
$J_{2\cdot} = (1,\ -1/2,\ -1/2)/\sqrt3$. Use the statics formula above to find the three actuator
forces $(f^A_{10}, f^B_{10}, f^C_{10})$ by hand, and compare with
`prp3lib.virtual_work.inverse_dynamics`. Give `answer` as three numbers in N and check it with
`check("virtual-work-1", answer)`.
""", [r"""
m1, m2, m3, g = robot.m1, robot.m2, robot.m3, robot.g
J2 = np.array([1.0, -0.5, -0.5]) / np.sqrt(3)
by_hand = m3 * g * J2 + (m1 + m2) * g * np.sin(robot.alpha)
central = PoseTrajectory((0.0, 0.0, 0.0))
answer = inverse_dynamics(robot, central, [0.0]).f10[0]
print("by hand:", by_hand.round(4), "N")
print("prp3lib:", answer.round(4), "N")
"""])
    c += exercise("virtual-work-2", r"""
With prp3lib, compute the joint force $f^B_{21y}$ of leg B (slider B on collar B, across the rail)
at $t = 0.5$ s of the vertical motion. How large would the printed eq. (24), with set a's virtual
velocities, make it? Give `answer` (the corrected value) in N and check it with
`check("virtual-work-2", answer)`.
""", [r"""
kin05 = inverse_kinematics(robot, vertical, [0.5])
answer = inverse_dynamics(robot, vertical, [0.5], kin=kin05).f21y[0, 1]
printed = printed_joint_forces(robot, kin05)[0][0, 1]
print(f"f21y^B = {answer:.4f} N (set y)")
print(f"the printed eq. (24) would give {printed:.4f} N")
"""])
    c += exercise("virtual-work-3", r"""
At rest at the pose $x_G = 10$ mm, $y_G = 20$ mm, $\phi = 6°$, compute the three actuator forces
from the statics formula $f^i_{10} = m_3 g J_{2i} + (m_1+m_2)g\sin\alpha_i$, with $J$ the inverse
of `inverse_jacobian(robot, q)[0]` and `q` a (3, 1) array, and compare with
`prp3lib.virtual_work.inverse_dynamics`. Give `answer` as three numbers in N and check it
with `check("virtual-work-3", answer)`.
""", [r"""
q = np.array([[0.01], [0.02], [np.radians(6.0)]])        # m, m, rad
J = np.linalg.inv(inverse_jacobian(robot, q)[0])
m3g, m12g = robot.m3 * robot.g, (robot.m1 + robot.m2) * robot.g
answer = m3g * J[1] + m12g * np.sin(robot.alpha)
f_vw = inverse_dynamics(robot, PoseTrajectory(q.ravel()), [0.0]).f10[0]
print("statics: ", answer.round(4), "N")
print("eq. (23):", f_vw.round(4), "N")
"""])
    c.append(md(r"""
## Summary

The principle of virtual work turns each virtual motion of eq. (16) into one scalar equation for
one unknown: set a gives the actuator force (eq. 23), sets y and z the two components of the force
in the revolute joint $A_2$ (eq. 24-25, each with its own set). Every formula has three terms:
the leg's own tree along the input, the moments about the joints $A_2$ times $\omega^v$, and the
platform's force along edge A times $v^{Av}_{32}$. The results agree with the matrix recursions,
with statics from the potential energy and with Newton's law for the sliders; chapter
[validation](10-validation.ipynb) compares them with a Newton-Euler solution of the whole robot.
"""))
    return notebook(c)


CHAPTERS = {
    "05": ("05-accelerations.ipynb", ch05),
    "06": ("06-virtual-velocities.ipynb", ch06),
    "07": ("07-wrenches.ipynb", ch07),
    "08": ("08-virtual-work.ipynb", ch08),
}


if __name__ == "__main__":
    sys.exit(write_chapters(CHAPTERS, sys.argv[1:]))
