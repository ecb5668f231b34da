#!/usr/bin/env python3
"""Generate the notebooks of chapters 1-4 (book/01-robot ... book/04-velocities), without outputs.

Usage: python tools/make_ch01_04.py [01 02 03 04]

Each notebook is built from markdown and code cells (nbformat v4) with the
cell tags of CONTRIBUTING.md: ``hide-cell`` (setup), ``hide-input``
(self-checks), ``solution`` and ``check`` (exercises). Edit this script, not
the notebooks, then re-run it.
"""
from __future__ import annotations

import functools
import sys

from nbgen import code, md, notebook, selfcheck, setup, write_chapters
from nbgen import exercise as _exercise

SETUP = r"""
import math

import numpy as np
import matplotlib.pyplot as plt

from prp3lib import CosineTrajectory, Robot, inverse_kinematics
from prp3lib import frames, geometry, plotting, singularities, teaching, velocities
from prp3lib.exercises import check

robot = Robot()          # the paper's data (chapter 1)
"""


#: The check cells of chapters 1-4 import ``check`` themselves.
exercise = functools.partial(_exercise, import_check=True)


# =============================================================================
# Chapter 1
# =============================================================================
def chapter_01():
    c = []
    c.append(md(r"""
# The 3-PRP planar parallel robot

:::{admonition} Learning objectives
:class: tip
After this chapter you can

* name the seven moving bodies and the nine joints of the 3-PRP robot, and say which joints are driven;
* compute its mobility with Grübler's formula and say what the number does and does not tell;
* describe the base frame, the platform pose $(x_0^G, y_0^G, \phi)$ and the central configuration;
* draw the robot at any pose with `prp3lib.plotting.draw_robot`;
* list the robot's data and tell which values come from the paper and which are our assumptions.
:::

The whole book studies one mechanism, the planar parallel robot analysed by
{cite:t}`staicu2012`. This first chapter fixes the vocabulary: bodies, joints,
frames and numbers. The equations start in [the next chapter](02-frames.ipynb).
"""))
    c.append(setup(SETUP))
    c.append(md(r"""
## The mechanism in words

In a *parallel* robot the end-effector is held by several chains at once, each
of them running from the fixed base to the moving part. Here the moving part is
a triangular plate, the **platform**, and there are three chains, the **legs**.

The base is an equilateral triangle $A_0B_0C_0$ standing in a vertical plane.
Each of its sides is a straight guide, a **rail**. A leg is made of two bodies,
joined to the base, to each other and to the platform by three joints:

1. a **slider** (body 1) that runs along one rail. The base–slider joint is
   prismatic (P), and it is the only *driven* joint of the leg: a linear
   actuator fixed to the base pushes the slider;
2. a **collar** (body 2), pinned to the slider by a revolute joint (R) whose
   axis is normal to the plane. The pin is at the point $A_1$ of the slider,
   which is also the point $A_2$ of the collar;
3. the collar is threaded on one edge of the platform (body 3): a second
   prismatic joint (P), passive, lets the collar slide along that edge.

From the base to the platform every leg is therefore P–R–P with the first joint
actuated, and three identical legs give the name 3-PRP (often written
3-<u>P</u>RP, the underline marking the driven joint). The platform is an
equilateral triangle as large as the base: both have the edge
$l = \sqrt3\,l_0$, where $l_0 = OA_0 = OB_0 = OC_0$ is the distance from the
centre $O$ of the base to its vertices.

| body | paper's index | how many | motion in the plane |
|---|---|---|---|
| slider | 1 | 3 | translation along its rail |
| collar | 2 | 3 | the slider's translation plus a rotation about $A_2$ |
| platform | 3 | 1 | any planar motion |

| joint | type | connects | driven? | joint variable |
|---|---|---|---|---|
| at the rail (×3) | prismatic | base – slider | **yes** | $\lambda_{10}^i$ (m) |
| $A_1 = A_2$ (×3) | revolute | slider – collar | no | $\varphi_{21}^i$ (rad) |
| on the edge (×3) | prismatic | collar – platform | no | $\lambda_{32}^i$ (m) |

The superscript $i \in \{A, B, C\}$ names the leg. Because all three motors sit
on the base, none of them has to be carried by the moving chain: the moving mass
stays small, one of the classic arguments for parallel architectures
{cite}`tsai1999`.
"""))
    c.append(md(r"""
## How many degrees of freedom?

A rigid body moving in a plane has three freedoms (two translations, one
rotation). A revolute or prismatic joint leaves one relative freedom between the
two bodies it connects, so it removes two. With $n$ links *including the fixed
base* and $j$ such one-freedom joints, Grübler's count {cite}`lynch2017` is

$$
M = 3\,(n - 1) - 2\,j .
$$

For the 3-PRP robot $n = 1 + 7 = 8$ (the base, three sliders, three collars,
the platform) and $j = 3 + 6 = 9$ (three revolute and six prismatic joints):
$M = 3 \cdot 7 - 2 \cdot 9 = 3$.
"""))
    c.append(code(r"""
teaching.mobility_planar(8, [1] * 9)
"""))
    c.append(md(r"""
Three freedoms are exactly the freedoms of the platform in its plane,
$(x_0^G, y_0^G, \phi)$, and there are three actuators: the robot is a *fully
parallel*, non-redundant mechanism. Another way to read the count: the nine
joints and eight links close $j - n + 1 = 2$ independent loops (leg A with leg B,
leg A with leg C), each loop imposes three scalar conditions, and
$9 - 2 \cdot 3 = 3$ joint variables remain free.

Grübler's formula only counts. It cannot see special geometry: in
[chapter 4](04-velocities.ipynb) we meet poses, the *singularities*, where the
robot locally gains or loses a freedom although the count is still 3.
"""))
    c.append(md(r"""
## Frames, pose and the central configuration

**Base frame** $Ox_0y_0z_0$. The origin is the centre $O$ of the base triangle,
$x_0$ is parallel to the side $C_0B_0$ (horizontal), $y_0$ points up in the
vertical plane (gravity acts along $-y_0$) and $z_0$ is normal to the plane. The
vertices are

$$
A_0 = (0,\ -l_0), \qquad B_0 = \left(\tfrac{\sqrt3}{2}l_0,\ \tfrac12 l_0\right), \qquad
C_0 = \left(-\tfrac{\sqrt3}{2}l_0,\ \tfrac12 l_0\right).
$$

The rail of leg $i$ starts at $i_0$ and runs along a side of the base, with the
direction angle $\alpha_i$ measured from $x_0$ (eq. 1 of {cite:t}`staicu2012`):
$\alpha_A = \pi/3$ (from $A_0$ towards $B_0$), $\alpha_B = \pi$ (from $B_0$
towards $C_0$), $\alpha_C = -\pi/3$ (from $C_0$ towards $A_0$). We write
$e_i = (\cos\alpha_i, \sin\alpha_i)$ for the unit vector of rail $i$.

**Platform frame** $Gx_Gy_G$, attached to the platform at its centre $G$. The
**pose** of the platform is the position $(x_0^G, y_0^G)$ of $G$ and the angle
$\phi$ from $x_0$ to $x_G$. This is the task the robot is asked to perform.

**Central configuration**: $G = O$ and $\phi = 0$. All joint variables are
counted from it, so there $\lambda_{10}^i = \lambda_{32}^i = 0$ and
$\varphi_{21}^i = 0$. In that configuration every slider stands a third of the
way along its rail, at $l_0/\sqrt3 = l/3$ from $i_0$, and the platform is the
base triangle turned by $60^\circ$: together they draw a six-pointed star.
The point of the platform edge where the collar of leg $i$ sits at the central
configuration is called $i_3$ ($A_3$, $B_3$, $C_3$); $\lambda_{32}^i$ measures
how far the collar has slid from it.
"""))
    c.append(code(r"""
q_central = (0.0, 0.0, 0.0)
q_other = (0.04, 0.03, 0.25)          # x0G (m), y0G (m), phi (rad)

fig, axes = plt.subplots(1, 2, figsize=(8.6, 4.6), layout="constrained")
plotting.draw_robot(robot, q_central, axes[0])
teaching.draw_platform_frame(robot, q_central, axes[0], points=False)
axes[0].set_title("central configuration: $G = O$, $\\phi = 0$")
plotting.draw_robot(robot, q_other, axes[1])
teaching.draw_platform_frame(robot, q_other, axes[1])
axes[1].set_title("$x_0^G$ = 40 mm, $y_0^G$ = 30 mm, $\\phi$ = 0.25 rad");
"""))
    c.append(md(r"""
How to read the drawing: the grey triangle is the base with its three rails;
the coloured rectangles are the sliders (blue leg A, orange leg B, green leg C,
the same colours throughout the book); the white circles are the revolute joints
$A_1 = A_2$, where the collars sit; the yellow triangle is the platform, whose
frame $Gx_Gy_G$ is drawn in pink. At the central configuration the platform frame
coincides with the base frame and the points $i_3$ coincide with the collars; at
the other pose (right) the diamonds mark $A_3$, $B_3$, $C_3$, and the distance
from a diamond to its collar is $|\lambda_{32}^i|$.

Each collar must lie at the same time on its rail (it rides on the slider) and
on its platform edge (it is threaded on it). This double condition is the whole
geometry of the robot; the next cell checks it on the drawing's points.
"""))
    c.append(selfcheck(r"""
# Self-check: every collar lies on its rail and on its platform edge, and the
# sliders of the central configuration stand l0/sqrt(3) from their base vertex.
# The rails are rebuilt here from the base vertices alone.
def cross2(a, b):
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]

base = robot.r00
rails = np.roll(base, -1, axis=0) - base
rails /= np.linalg.norm(rails, axis=1)[:, None]
for q in (q_central, q_other):
    P = plotting.robot_points(robot, q)
    # on the rail, on the edge, and the platform's size
    assert np.allclose(cross2(P["joints"] - base, rails), 0.0, atol=1e-12)
    assert np.allclose(cross2(P["joints"] - P["A3"], P["d"]), 0.0, atol=1e-12)
    assert np.allclose(np.linalg.norm(P["platform"] - P["G"], axis=1), robot.l0)
P0 = plotting.robot_points(robot, q_central)
dist = np.linalg.norm(P0["joints"] - base, axis=1)
assert np.allclose(dist, robot.l0 / math.sqrt(3))
assert np.allclose(rails, robot.e)      # the angles of eq. (1)
print("collars on rails and edges: OK")
"""))
    c.append(md(r"""
## The robot's data

The paper's numerical example gives the lengths and the masses. It also lists
inertia tensors $\hat J_2$ and $\hat J_3$ among the data of the dynamic model,
but gives no values for them. The library therefore *assumes* two values, and
the book says so wherever they matter:

* $J_3 = m_3 l^2/12$, the moment of inertia about $G$ of a uniform equilateral
  plate of edge $l$;
* $J_2 = m_2\,(0.1\ \text{m})^2/12$, the collar taken as a uniform bar 0.1 m long.

The other numbers, and the motions used throughout the book, are those of the
paper. Every value can be changed, e.g. `Robot(m3=5.0)` or `robot.replace(J2=0.0)`.
"""))
    c.append(code(r"""
rows = [
    ("l0", robot.l0, "m", "paper: OA0 = OB0 = OC0"),
    ("l", robot.l, "m", "paper: edge l = sqrt(3) l0"),
    ("m1", robot.m1, "kg", "paper: slider"),
    ("m2", robot.m2, "kg", "paper: collar"),
    ("m3", robot.m3, "kg", "paper: platform"),
    ("J2", robot.J2, "kg m^2", "ASSUMED: collar about A2, bar of 0.1 m"),
    ("J3", robot.J3, "kg m^2", "ASSUMED: platform about G, uniform plate"),
    ("g", robot.g, "m/s^2", "gravity along -y0"),
    ("lam_min", robot.lam_min, "m", "stroke: -l0/sqrt(3)"),
    ("lam_max", robot.lam_max, "m", "stroke: 2 l0/sqrt(3)"),
    ("mass", robot.mass, "kg", "3 m1 + 3 m2 + m3"),
]
for name, value, unit, note in rows:
    print(f"{name:<8}{value:>10.5g}  {unit:<7} {note}")
"""))
    c.append(md(r"""
The stroke limits say that a slider stays on its side of the base (from $i_0$,
at $\lambda_{10} = -l_0/\sqrt3$, to the next vertex, at $\lambda_{10} = 2l_0/\sqrt3$)
and that a collar stays on its edge of the platform (the same interval for
$\lambda_{32}$). They shape the workspace in [chapter 3](03-geometry.ipynb).

The paper's motions start at rest in the central configuration and last
$\Delta t = 3$ s: a vertical translation of $G$ with amplitude $y^* = 0.025$ m,
and a rotation of the platform with amplitude $\phi^* = \pi/12$
(`CosineTrajectory(y_amp=0.025)` and `CosineTrajectory(phi_amp=np.pi/12)`).
"""))
    c.append(selfcheck(r"""
# Self-check: the assumed plate inertia against the triangle formula
# J_G = (m/12) (|v1|^2 + |v2|^2 + |v3|^2), v_k the vertices seen from the centroid,
# and the total moving mass counted body by body.
V = plotting.robot_points(robot, q_central)["platform"]
J3_vertices = robot.m3 / 12.0 * np.sum(V ** 2)
assert math.isclose(J3_vertices, robot.J3, rel_tol=1e-12)
assert math.isclose(robot.mass, 3 * 1.0 + 3 * 0.75 + 3.0)
assert math.isclose(robot.J2, 0.75 * 0.1 ** 2 / 12)
print(f"J3 = {robot.J3:.4f} kg m^2 from the vertices: OK")
"""))
    c.append(md(r"""
## Exercises
"""))
    c += exercise("robot-1", r"""
Count the links (the base included) and the one-freedom joints of the 3-PRP
robot yourself, and compute its mobility with Grübler's formula. Give the
integer `answer` and check it with `check("robot-1", answer)`.

*To think about (not checked):* what would the mobility be if the three
revolute joints were welded solid?
""", [r"""
n_links = 1 + 3 + 3 + 1     # base, sliders, collars, platform
n_joints = 3 + 3 + 3        # base prismatic, revolute, platform prismatic
answer = 3 * (n_links - 1) - 2 * n_joints
print("M =", answer)
print("prp3lib:", teaching.mobility_planar(n_links, [1] * n_joints))
"""], after=r"""
With the revolute joints welded, slider and collar become one body:
$n = 1 + 3 + 1 = 5$, $j = 6$, and $M = 3 \cdot 4 - 2 \cdot 6 = 0$. The platform
could no longer move: the three revolute joints are what lets the collars
follow the platform's rotation.
""")
    c += exercise("robot-2", r"""
The paper takes the inertia of the platform about the point $A_3$ rather than
about $G$. Compute $J_{3,A_3}$ (kg m²) from `robot.J3`, `robot.m3` and the
distance $|GA_3|$ (the length of a row of `robot.rG3`) with the parallel-axis
theorem. Compare with `robot.J3_A3`, then check with `check("robot-2", answer)`.
""", [r"""
GA3 = np.linalg.norm(robot.rG3[0])          # l0 / sqrt(3)
answer = robot.J3 + robot.m3 * GA3 ** 2
print(f"|GA3| = {GA3:.4f} m (l0/sqrt3 = {robot.l0 / math.sqrt(3):.4f} m)")
print(f"J3 about A3 = {answer:.4f} kg m^2 (robot.J3_A3 = {robot.J3_A3:.4f})")
"""])
    c += exercise("robot-3", r"""
At the central configuration the three collars form a triangle. Use
`plotting.robot_points(robot, (0, 0, 0))["joints"]` (rows $A_1, B_1, C_1$) to
compute its side $|A_1B_1|$ in m, and check it with `check("robot-3", answer)`.
Can you explain the value without a computer?
""", [r"""
J = plotting.robot_points(robot, (0.0, 0.0, 0.0))["joints"]
sides = [np.linalg.norm(J[k] - J[(k + 1) % 3]) for k in range(3)]
answer = sides[0]
print("sides:", np.round(sides, 4), "m")
print("distances from O:", np.linalg.norm(J, axis=1).round(4), "m")
"""], after=r"""
Each collar is $l_0/\sqrt3$ from $O$ (the slider is a third of the way along a
side whose midpoint is $l_0/2$ from $O$: $\sqrt{(l_0/2)^2 + (l/2 - l/3)^2} = l_0/\sqrt3$).
By symmetry the collars form an equilateral triangle of circumradius $l_0/\sqrt3$,
whose side is $\sqrt3 \cdot l_0/\sqrt3 = l_0$.
""")
    return notebook(c)


# =============================================================================
# Chapter 2
# =============================================================================
def chapter_02():
    c = []
    c.append(md(r"""
# Frames and rotation matrices

:::{admonition} Learning objectives
:class: tip
After this chapter you can

* read the paper's matrices $\mathrm{rot}$, $\theta_\alpha$, $\theta_1$, $\theta_2$ as changes of coordinates, and tell their rows from their columns;
* build the chain $a_{10}$, $a_{21}$, $a_{32}$ and the products $a_{k0}$ of eq. (2)–(3) with `prp3lib.frames`;
* find each joint axis from the matrices: $z_1$ along the rail, $z_2$ normal to the plane, $z_3$ along the platform edge;
* show with eq. (5)–(6) that every collar turns exactly as the platform does, eq. (7).
:::

The method of {cite:t}`staicu2012` is *recursive*: quantities are passed from
body to body along each leg, from the base to the platform. This chapter sets up
the frames and matrices that carry them. It uses the robot of
[chapter 1](01-robot.ipynb).
"""))
    c.append(setup(SETUP))
    c.append(md(r"""
## One frame per body, with $z$ along the joint

Each body $k$ of a leg ($k = 1$ slider, $2$ collar, $3$ platform) carries a
frame $T_k$, and the frames are chosen by one rule: *the joint between body
$k-1$ and body $k$ acts along, or about, the local axis $z_k$*. The slider
slides along $z_1$, the collar turns about $z_2$, the platform slides through
the collar along $z_3$. Thanks to this rule, one formula serves every joint in
the recursions of [chapter 4](04-velocities.ipynb): the relative motion of body
$k$ is always a rate times $\vec u_3 = (0, 0, 1)^T$ in its own frame.

A matrix $a_{k,k-1}$ converts coordinates: if $\vec v^{(k-1)}$ are the
components of a vector in $T_{k-1}$, then its components in $T_k$ are

$$
\vec v^{(k)} = a_{k,k-1}\,\vec v^{(k-1)} .
$$

So the *rows* of $a_{k,k-1}$ are the axes of $T_k$ written in $T_{k-1}$, and
the transpose $a_{k,k-1}^T$ converts back. Chaining gives
$a_{k0} = a_{k,k-1}\cdots a_{21}\,a_{10}$ (eq. 3): it converts base components
into $T_k$ components, its rows are the axes of $T_k$ in the base, and in
particular $a_{k0}^T\vec u_3$ is the joint axis $z_k$ in base coordinates.
"""))
    c.append(md(r"""
## The building blocks (eq. 2–3)

The elementary matrix of the paper is

$$
\mathrm{rot}(\varphi) = \begin{bmatrix} \cos\varphi & \sin\varphi & 0 \\ -\sin\varphi & \cos\varphi & 0 \\ 0 & 0 & 1 \end{bmatrix},
$$

the change of coordinates *to* a frame turned by $+\varphi$ about $z$. Note
the sign: it is the transpose of the matrix that turns a vector by $+\varphi$.
Mixing the two up is the most common slip when reading the paper; the cell below
shows it on the base axis $x_0$, which a frame turned by $90^\circ$ sees along its
own $-y$.

Three particular matrices build the legs:

* $\theta_\alpha^i = \mathrm{rot}(\alpha_i)$, the turn from $x_0$ to the rail of leg $i$;
* $\theta_1$, a constant quarter turn about $y$: its new $z$ is the old $x$ and its
  new $x$ is the old $-z$. It brings a direction lying in the plane into the
  $z$ position, as the rule above requires for a prismatic joint;
* $\theta_2 = \mathrm{rot}(-\pi/3)$, which turns from the collar to the platform edge.
"""))
    c.append(code(r"""
print("theta_1 =\n", frames.theta_1())
print("theta_2 =\n", frames.theta_2().round(4))
x0_seen = frames.rot(np.pi / 2) @ frames.u1      # x0 in a frame turned by 90 deg
print("rot(pi/2) @ x0 =", x0_seen.round(12) + 0.0)
"""))
    c.append(md(r"""
## The chain of one leg

With these blocks the three relative matrices of leg $i$ are (eq. 2)

$$
a_{10} = \theta_1\,\theta^i_\alpha, \qquad
a_{21} = \mathrm{rot}(\varphi^i_{21})\,\theta_1^T, \qquad
a_{32} = \theta_1\,\theta_2 .
$$

Read them from right to left. Base to slider: turn to the rail, then bring the
rail direction to $z_1$. Slider to collar: undo $\theta_1$ (the revolute axis,
normal to the plane, becomes $z$ again) and turn by the collar angle
$\varphi_{21}$. Collar to platform: turn by $-\pi/3$ to the edge and bring the
edge to $z_3$. Multiplying, the $\theta_1$ factors cancel in pairs:

$$
a_{20} = a_{21}a_{10} = \mathrm{rot}(\alpha_i + \varphi_{21}), \qquad
a_{30} = a_{32}a_{21}a_{10} = \theta_1\,\mathrm{rot}(\alpha_i + \varphi_{21} - \pi/3).
$$

The cell lists the three joint axes $z_k = a_{k0}^T\vec u_3$ of each leg at an
arbitrary angle ($\varphi_{21} = \phi = 0.25$ rad, anticipating eq. 7).
"""))
    c.append(code(r"""
phi = 0.25
u3 = frames.u3

def fmt(v):
    return "({:+.2f}, {:+.2f}, {:.0f})".format(*(v + 0.0))

for i, leg in enumerate("ABC"):
    al = robot.alpha[i]                     # eq. (1)
    z1 = frames.a10(al).T @ u3
    z2 = frames.a20(al, phi).T @ u3
    z3 = frames.a30(al, phi).T @ u3
    print(f"{leg}:  z1 = {fmt(z1)}   z2 = {fmt(z2)}   z3 = {fmt(z3)}")
"""))
    c.append(md(r"""
As announced, $z_1 = (\cos\alpha_i, \sin\alpha_i, 0)$ is the rail,
$z_2 = (0, 0, 1)$ is the normal to the plane for every leg (the revolute axis),
and $z_3 = (\cos(\alpha_i + \phi - \pi/3), \sin(\alpha_i + \phi - \pi/3), 0)$
lies in the plane along the platform edge. A side effect of $\theta_1$ is that
$x_1$ and $x_3$ are normal to the plane, pointing into the page ($-z_0$), while
$y_1$ and $y_3$ are the in-plane normals of the rail and of the edge. The figure
draws the in-plane axes of leg A: $T_1$ in blue at the pin, $T_2$ dashed at the
same point, $T_3$ in black at the platform point $A_3$; the axes pointing into
the page are drawn as circled crosses.
"""))
    c.append(code(r"""
q = (0.03, 0.02, 0.25)
fig, ax = plt.subplots(figsize=(6.5, 6.0), layout="constrained")
plotting.draw_robot(robot, q, ax, labels=False, frames=False)
teaching.draw_leg_frames(robot, q, ax, "A", length=0.35 * robot.l0)
ax.set_xlim(-0.08, 0.32)
ax.set_ylim(-0.3, 0.08)
ax.set_title(r"Frames of leg A at $\phi$ = 0.25 rad");
"""))
    c.append(selfcheck(r"""
# Self-check: every a_k0 is a proper rotation, and the joint axes agree with the
# geometry computed independently from eq. (10) (edge directions of leg_geometry)
# and with the rail directions rebuilt from the base vertices.
phis = np.array([-0.7, -0.2, 0.0, 0.25, 0.9])
g = geometry.leg_geometry(robot, np.vstack([np.zeros((2, 5)), phis]), check=False)
rails = np.roll(robot.r00, -1, axis=0) - robot.r00
rails /= np.linalg.norm(rails, axis=1)[:, None]
for i in range(3):
    al = robot.alpha[i]
    for k, ph in enumerate(phis):
        for M in (frames.a10(al), frames.a20(al, ph), frames.a30(al, ph)):
            assert np.allclose(M @ M.T, np.eye(3))
            assert math.isclose(np.linalg.det(M), 1.0)
        assert np.allclose(frames.a10(al).T @ u3, [*rails[i], 0.0])
        assert np.allclose(frames.a20(al, ph).T @ u3, [0.0, 0.0, 1.0])
        assert np.allclose(frames.a30(al, ph).T @ u3, [g.dx[k, i], g.dy[k, i], 0.0])
        assert np.allclose(frames.a30(al, ph).T @ frames.u1, [0.0, 0.0, -1.0])
        assert np.allclose(frames.a20(al, ph), frames.rot(al + ph))
print("rails, revolute axes and platform edges: OK")
"""))
    c.append(md(r"""
## The platform's orientation (eq. 5–7)

The platform frame $Gx_Gy_G$ is the base frame turned by $\phi$, so the change
of coordinates from base to platform is $R = \mathrm{rot}(\phi)$. The paper
also needs $\mathring a_{30} = \theta_1\theta_2\theta^i_\alpha$, the frame $T_3$
of leg $i$ at the central configuration (eq. 6). Frame $T_3$ is fixed to the
platform, so going from where $T_3$ was at the central configuration to where it
is now must be the platform's own turn. That is eq. (5):

$$
\mathring a_{30}^T\, a_{30} = R .
$$

Work out the left side with the expressions above. Rotations about one and the
same axis commute, and $\theta_1^T\theta_1 = \theta_2^T\theta_2 = I$:

$$
\mathring a_{30}^T a_{30}
= \theta_\alpha^T\theta_2^T\theta_1^T\;\theta_1\theta_2\,\mathrm{rot}(\varphi_{21})\,\theta_\alpha
= \theta_\alpha^T\,\mathrm{rot}(\varphi_{21})\,\theta_\alpha
= \mathrm{rot}(\varphi_{21}).
$$

Eq. (5) therefore says $\mathrm{rot}(\varphi^i_{21}) = \mathrm{rot}(\phi)$ for
every leg, that is $\varphi^A_{21} = \varphi^B_{21} = \varphi^C_{21} = \phi$
(eq. 7). Physically: a collar cannot turn relative to the edge it slides on, so
it turns with the platform. The three revolute angles are thus known as soon as
the platform's orientation is, and only the six displacements $\lambda$ remain
for [the inverse geometry](03-geometry.ipynb).
"""))
    c.append(code(r"""
phi = 0.3
R = frames.rot(phi)
for i, leg in enumerate("ABC"):
    al = robot.alpha[i]
    right = np.allclose(frames.a30_central(al).T @ frames.a30(al, phi), R)
    wrong = np.allclose(frames.a30_central(al).T @ frames.a30(al, phi + 0.1), R)
    print(f"leg {leg}: eq. (5) with phi21 = phi: {right};"
          f" with phi + 0.1: {wrong}")
"""))
    c.append(selfcheck(r"""
# Self-check: eq. (5) over many orientations for the three legs, and the product
# a30_central^T a30 is the rotation by the collar angle whatever that angle is.
for ph in np.linspace(-np.pi, np.pi, 13):
    for al in robot.alpha:
        A0T = frames.a30_central(al).T
        assert np.allclose(A0T @ frames.a30(al, ph), frames.rot(ph))
        assert np.allclose(A0T @ frames.a30(al, ph + 0.4), frames.rot(ph + 0.4))
        assert not np.allclose(A0T @ frames.a30(al, ph + 0.4), frames.rot(ph))
print("eq. (5) forces phi21 = phi: OK")
"""))
    c.append(md(r"""
## Exercises
"""))
    c += exercise("frames-1", r"""
For leg C ($\alpha_C = -\pi/3$) at $\phi = \pi/12$, compute the direction of the
platform edge, the axis $z_3$, in base coordinates with `prp3lib.frames`. Give
`answer` as a 3-vector and check it with `check("frames-1", answer)`. Which
angle does it make with $x_0$?
""", [r"""
answer = frames.a30(robot.alpha[2], np.pi / 12).T @ frames.u3
angle = math.atan2(answer[1], answer[0])
print("z3 =", answer.round(4))
print(f"angle = {angle:.4f} rad;  -7 pi/12 = {-7 * np.pi / 12:.4f} rad")
"""], after=r"""
The angle is $\alpha_C + \phi - \pi/3 = -7\pi/12$. Using `a30 @ u3` instead (a
column instead of a row) gives the base axis $z_0$ seen from $T_3$, a different
vector: the checker recognises this slip.
""")
    c += exercise("frames-2", r"""
In which direction does the slider frame's $x_1$ axis of leg A point, in base
coordinates? Compute it with `frames.a10` and `frames.u1`, give the 3-vector
`answer` and check it with `check("frames-2", answer)`.
""", [r"""
answer = frames.a10(robot.alpha[0]).T @ frames.u1
print("x1 =", answer)
"""], after=r"""
$x_1 = -z_0$: the first row of $a_{10} = \theta_1\theta_\alpha$ is minus the
third row of $\theta_\alpha$, which is $(0, 0, 1)$ whatever $\alpha$ is. The
same holds for $x_3$. This is why, in $T_3$, the
platform's angular velocity has components $(-\dot\phi, 0, 0)$
([chapter 4](04-velocities.ipynb)).
""")
    c += exercise("frames-3", r"""
For leg B at $\phi = 0.2$ rad, compute the cosine of the angle between the rail
($z_1$) and the platform edge ($z_3$) as the dot product of the two unit vectors
obtained from `prp3lib.frames`. Check it with `check("frames-3", answer)`, and
compare with a formula in $\phi$.
""", [r"""
al = robot.alpha[1]
z1 = frames.a10(al).T @ frames.u3
z3 = frames.a30(al, 0.2).T @ frames.u3
answer = float(z1 @ z3)
print(f"z1 . z3 = {answer:.5f}")
print(f"cos(phi - pi/3) = {math.cos(0.2 - math.pi / 3):.5f}")
"""], after=r"""
The edge is turned by $\phi - \pi/3$ from the rail for every leg, so the cosine
is $\cos(\phi - \pi/3)$ and the sine (the 2-D cross product $z_1\times z_3$) is
$\sin(\phi - \pi/3)$: the determinant that governs the whole of
[chapter 3](03-geometry.ipynb).
""")
    return notebook(c)


# =============================================================================
# Chapter 3
# =============================================================================
def chapter_03():
    c = []
    c.append(md(r"""
# Inverse geometry

:::{admonition} Learning objectives
:class: tip
After this chapter you can

* write the loop closure of a leg, eq. (8)–(9), as a chain of vectors with the matrices of chapter 2;
* reduce it to the two scalar equations (10) and solve them by Cramer's rule, whose determinant is $\sin(\phi - \pi/3)$;
* compute the joint values along the paper's two motions with `prp3lib` and check them against the matrix form of the loop;
* test the stroke limits and draw the constant-orientation workspace of the platform.
:::

The **inverse geometric problem**: given the pose $(x_0^G, y_0^G, \phi)$ of
the platform, find every joint variable. For a parallel robot this is the easy
direction. Once the platform is placed, each leg is a separate problem; the
forward problem (from the actuators to the pose) couples the three legs and is
not needed for the inverse dynamics the book is heading to. By eq. (7) of
[chapter 2](02-frames.ipynb) the collar angles are $\varphi^i_{21} = \phi$; two
unknowns per leg are left, $\lambda_{10}^i$ and $\lambda_{32}^i$.
"""))
    c.append(setup(SETUP))
    c.append(md(r"""
## The loop of one leg (eq. 8–9)

Walk along leg $i$: from $O$ to the rail's start $i_0$, along the rail to the
slider's pin $A_1$ (which is $A_2$), along the platform edge to the platform
point $A_3$, and from there to $G$. The walk must end at $G$, whatever route
it took:

$$
\vec r^{\,i}_{10} + a_{10}^T\,\vec r^{\,i}_{21} + a_{20}^T\,\vec r^{\,i}_{32} + a_{30}^T\,\vec r^{\,Gi}_3 = \vec r^{\,G}_0 \qquad \text{(eq. 8)}.
$$

Every step is written in the frame where it is simplest and brought back to
the base by the transpose of the accumulated matrix (eq. 9):

* $\vec r^{\,i}_{10} = \vec r^{\,i}_{00} + (l_0/\sqrt3 + \lambda^i_{10})\,a_{10}^T\vec u_3$:
  from the vertex $\vec r^{\,i}_{00}$ along the rail $z_1$; at $\lambda^i_{10} = 0$
  the slider stands a third of the way along, $l_0/\sqrt3$ from the vertex;
* $\vec r^{\,i}_{21} = \vec 0$: the pin joins the slider and the collar at one point;
* $\vec r^{\,i}_{32} = \lambda^i_{32}\,a_{32}^T\vec u_3$, in collar coordinates: a
  slide of $\lambda_{32}$ along the edge $z_3$;
* $\vec r^{\,Gi}_3 = \tfrac12 l_0\,[0,\ 1,\ -1/\sqrt3]^T$, in platform coordinates:
  the fixed arm from $A_3$ to $G$, of length $l_0/\sqrt3$.
"""))
    c.append(md(r"""
## In the plane: eq. (10)

The loop has only two non-trivial components. Write $e_i$ for the rail direction,
$d_i = (\cos(\alpha_i + \phi - \pi/3), \sin(\alpha_i + \phi - \pi/3))$ for the edge
direction ($z_3$ in the base, chapter 2), and $p_i(\phi)$ for the vector from $G$
to $A_3$: length $l_0/\sqrt3$, direction angle $\alpha_i - 2\pi/3 + \phi$. Then
eq. (8) reads

$$
\left(\frac{l_0}{\sqrt3} + \lambda^i_{10}\right) e_i + \lambda^i_{32}\, d_i = w_i,
\qquad w_i = \vec r^{\,G}_0 + p_i(\phi) - \vec r^{\,i}_{00},
$$

which, written component by component with the cosines and sines of
$\phi + \alpha_i$, is eq. (10) of {cite:t}`staicu2012`. It is a $2\times 2$
*linear* system for $s_i = l_0/\sqrt3 + \lambda^i_{10}$ and $\lambda^i_{32}$, with
the columns $e_i$ and $d_i$. Its determinant is the 2-D cross product

$$
e_i \times d_i = \sin(\phi - \pi/3),
$$

the same for the three legs, because every edge makes the angle $\phi - \pi/3$
with its rail. With $a \times b = a_x b_y - a_y b_x$, Cramer's rule gives

$$
s_i = \frac{w_i \times d_i}{\sin(\phi - \pi/3)}, \qquad
\lambda^i_{32} = \frac{e_i \times w_i}{\sin(\phi - \pi/3)} .
$$

The solution fails when $\sin(\phi - \pi/3) = 0$, i.e. $\phi = \pi/3$ or
$\phi = -2\pi/3$: every rail is then parallel to its edge. This is the
*type I singularity* of [chapter 4](04-velocities.ipynb); the library refuses
such poses with a `SingularityError`.
"""))
    c.append(code(r"""
# one pose, shape (3, 1): x0G, y0G (m), phi (rad)
q = np.array([[0.02], [-0.01], [0.2]])
g = geometry.leg_geometry(robot, q)
print("lam10 =", g.lam10.round(5), "m")
print("lam32 =", g.lam32.round(5), "m")
print("determinant sin(phi - pi/3) =", g.D.round(5))
"""))
    c.append(md(r"""
The closed form is only one route. The matrix loop of eq. (8), built from the
$3\times3$ matrices of chapter 2, shares nothing with it but the unknowns, so
its residual is an independent check: it must vanish to rounding error. A
second check uses a hand value: for a vertical translation by $y$ at
$\phi = 0$ the solution is $\lambda_{10} = \tfrac{y}{\sqrt3}(2, -1, -1)$ and
$\lambda_{32} = \tfrac{y}{\sqrt3}(-1, 2, -1)$.
"""))
    c.append(selfcheck(r"""
# Self-check: the matrix loop closure of eq. (8) vanishes at the closed-form solution,
# not at a perturbed one, and a vertical translation gives the hand values.
rng = np.random.default_rng(1)
Q = np.vstack([rng.uniform(-0.05, 0.05, (2, 50)), rng.uniform(-0.4, 0.4, (1, 50))])
G = geometry.leg_geometry(robot, Q)
res = geometry.loop_closure_residual(robot, Q, G.lam10, G.lam32)
assert np.abs(res).max() < 1e-15
res_off = geometry.loop_closure_residual(robot, Q, G.lam10 + 1e-4, G.lam32)
assert np.abs(res_off).max() > 5e-5
y = 0.04
Gv = geometry.leg_geometry(robot, np.array([[0.0], [y], [0.0]]))
assert np.allclose(Gv.lam10[0], y / math.sqrt(3) * np.array([2, -1, -1]))
assert np.allclose(Gv.lam32[0], y / math.sqrt(3) * np.array([-1, 2, -1]))
print(f"largest loop-closure residual over 50 poses: {np.abs(res).max():.1e} m")
"""))
    c.append(md(r"""
## Along the paper's two motions

The paper moves the platform with the law of eq. (4),
$q(t) = q^*\,(1 - \cos(\pi t/\Delta t))$ with $\Delta t = 3$ s: the platform starts
at rest in the central configuration and stops at rest at $2q^*$. The two
examples are a vertical translation ($y^* = 0.025$ m) and a rotation about $G$
($\phi^* = \pi/12$). `inverse_kinematics` solves eq. (10) at every sample.
"""))
    c.append(code(r"""
t = np.linspace(0.0, 3.0, 301)
kin_y = inverse_kinematics(robot, CosineTrajectory(y_amp=0.025), t)
kin_phi = inverse_kinematics(robot, CosineTrajectory(phi_amp=np.pi / 12), t)

fig, axes = plt.subplots(2, 2, figsize=(9, 6.5), layout="constrained",
                         sharex=True)
panels = [(kin_y.lam10, r"\lambda_{10}", "vertical motion: sliders"),
          (kin_phi.lam10, r"\lambda_{10}", "rotation: sliders"),
          (kin_y.lam32, r"\lambda_{32}", "vertical motion: collars"),
          (kin_phi.lam32, r"\lambda_{32}", "rotation: collars")]
for ax, (values, symbol, title) in zip(axes.flat, panels):
    plotting.plot_legs(t, 1e3 * values, ax, symbol=symbol, unit="mm",
                       title=title);
"""))
    c.append(md(r"""
The curves have the cosine shape of the motion law, scaled leg by leg. In the
vertical motion leg A's slider travels twice as far as B's and C's, in the
opposite direction, and B and C move alike. Cramer's rule explains it: at
$\phi = 0$ a vertical shift $\Delta y$ changes $\lambda^i_{10}$ by
$-\Delta y\, d_{ix}/\sin(\phi - \pi/3)$, and the edges of legs B and C have the
same horizontal component, $d_x = -1/2$, against $d_x = 1$ for leg A (likewise
$\lambda^i_{32}$ changes by $\Delta y\, e_{ix}/\sin(\phi - \pi/3)$, with
$e_x = 1/2, -1, 1/2$: collar B moves twice as far as A and C, and the other way). In the rotation, all three legs
coincide, since turning about $O$ respects the $120^\circ$ symmetry of the
robot. For the rotation the joint values are not proportional to $\phi$:
eq. (10) is linear in the position of $G$ but not in $\phi$.
"""))
    c.append(selfcheck(r"""
# Self-check: the end values of the vertical motion are the hand values
# (y = 2 y* = 0.05 m), and the rotation keeps the three legs equal.
assert np.allclose(kin_y.lam10[-1], 0.05 / math.sqrt(3) * np.array([2, -1, -1]))
assert np.allclose(kin_phi.lam10, kin_phi.lam10[:, [0]])
assert np.allclose(kin_phi.lam32, kin_phi.lam32[:, [0]])
assert np.allclose(kin_y.lam10[:, 1], kin_y.lam10[:, 2])
print("end of the vertical motion, lam10 =", kin_y.lam10[-1].round(5), "m: OK")
"""))
    c.append(md(r"""
## Stroke limits and the workspace

A slider must stay on its side of the base and a collar on its edge of the
platform. Since the central positions are a third of the way along sides of
length $l = \sqrt3\,l_0$, both strokes are
$-l_0/\sqrt3 \le \lambda \le 2l_0/\sqrt3$. `geometry.check_strokes` (called by
`leg_geometry` and `inverse_kinematics`) raises a `WorkspaceError` naming the
leg and the joint that leaves its stroke:
"""))
    c.append(code(r"""
import textwrap

from prp3lib import WorkspaceError

try:
    geometry.leg_geometry(robot, np.array([[0.0], [-0.2], [0.0]]))
except WorkspaceError as err:
    print(textwrap.fill(str(err), 72))     # the message, wrapped
"""))
    c.append(md(r"""
The **constant-orientation workspace** is the set of positions of $G$ that
keep all six joints within their strokes, for a given $\phi$. At fixed $\phi$
the solution of eq. (10) is affine in $(x_0^G, y_0^G)$, so each stroke limit is
a straight line in the plane of $G$ and the workspace is a convex polygon, the
intersection of twelve half-planes. At $\phi = 0$ it is exactly the platform's
own triangle. The figure shades it for three orientations (`plot_workspace`
samples the strokes on a grid; the platform is drawn at $G = O$) and, in the
last panel, plots its area against $\phi$ (`teaching.workspace_area`
intersects the half-planes exactly).
"""))
    c.append(code(r"""
fig, axes = plt.subplots(2, 2, figsize=(9.5, 9.0), layout="constrained")
for ax, deg in zip(axes.flat, (0, -35, 120)):
    plotting.plot_workspace(robot, math.radians(deg), ax, n=201)
    ax.set_xlabel("$x_0^G$ (m)")
    ax.set_ylabel("$y_0^G$ (m)")

phis = np.radians(np.linspace(-179.75, 179.75, 720))   # avoids 60 and -120
area = [1e4 * teaching.workspace_area(robot, ph) for ph in phis]      # cm^2
ax = axes[1, 1]
ax.plot(np.degrees(phis), area, color="k", lw=2, label="area")
for v in (-60, 60, 180):
    label = "closes" if v == -60 else None
    ax.axvline(v, color="0.5", ls=":", lw=1, label=label)
ax.set_xlim(-180, 180)
ax.set_xticks(range(-180, 181, 60))
ax.set_xlabel(r"$\phi$ (deg)")
ax.set_ylabel("area (cm$^2$)")
ax.set_title("Workspace area")
ax.grid(True, alpha=0.3)
ax.legend(loc="center left", fontsize=9);
"""))
    c.append(md(r"""
Turning the platform away from $\phi = 0$ shrinks the workspace: the sliders
and collars are pushed towards the ends of their strokes. The area curve has two
lobes.

* The first, $-60^\circ < \phi < 60^\circ$, contains the central configuration.
  At both ends the workspace closes to the single point $G = O$, where the
  platform triangle lies on the base triangle: at $-60^\circ$ every slider and
  collar stands at the start of its stroke, at $+60^\circ$ every platform edge
  lies on its own rail, which is the type I singularity of
  [chapter 4](04-velocities.ipynb).
* A second lobe opens beyond $60^\circ$ and closes at $180^\circ$ (all joints at
  the other end of their strokes). At $\phi = 120^\circ$ the workspace is again
  the whole triangle (third panel): the robot looks like its central
  configuration, with the sliders two thirds of the way along their rails.
* No orientation between $-180^\circ$ and $-60^\circ$ can be reached.

The only passage between the two lobes is the singular pose $G = O$,
$\phi = 60^\circ$; in practice the robot works in the first lobe, where all the
paper's motions stay.
"""))
    c.append(selfcheck(r"""
# Self-check: at phi = 0 the exact workspace is the platform triangle, of area
# sqrt(3)/4 l^2, and the grid of workspace_map (an independent route) agrees with
# the polygons.
area0 = teaching.workspace_area(robot, 0.0)
assert math.isclose(area0, math.sqrt(3) / 4 * robot.l ** 2, rel_tol=1e-12)
area120 = teaching.workspace_area(robot, 2 * math.pi / 3)
assert math.isclose(area120, area0, rel_tol=1e-12)
assert teaching.workspace_area(robot, math.radians(-90)) == 0.0
for deg in (0, -35, 120):
    m = singularities.workspace_map(robot, math.radians(deg), n=301)
    h = m.x[0, 1] - m.x[0, 0]
    exact = teaching.workspace_area(robot, math.radians(deg))
    assert math.isclose(m.inside.sum() * h * h, exact, rel_tol=0.02)
print(f"workspace area at phi = 0: {area0:.5f} m^2 = sqrt(3)/4 l^2: OK")
"""))
    c.append(md(r"""
## Exercises
"""))
    c += exercise("geometry-1", r"""
The paper's vertical motion, `CosineTrajectory(y_amp=0.025)`, ends at
$t = 3$ s. Compute the three slider displacements $\lambda_{10}$ (m) at that
instant with `prp3lib`, give them as `answer` (legs A, B, C) and check with
`check("geometry-1", answer)`. Compare with the hand value of the text.
""", [r"""
q_end, _, _ = CosineTrajectory(y_amp=0.025).evaluate([3.0])
answer = geometry.lam10(robot, q_end)[0]
hand = q_end[1, 0] / math.sqrt(3) * np.array([2, -1, -1])
print("lam10 =", answer.round(5), "m")
print("hand value:", hand.round(5), "m")
"""])
    c += exercise("geometry-2", r"""
Keep $\phi = 0$ and $x_0^G = 0$, and move $G$ straight down from $O$. At which
height $y_0^G$ (m, negative) does the first joint reach the end of its stroke?
Find it with prp3lib (for instance from `geometry.leg_geometry` at a few heights,
using that the joint values are linear in $y$, or with `teaching.reach`), and
check it with `check("geometry-2", answer)`. Which joints are at their limit?
""", [r"""
# The joint values are linear in y: get the slope from one evaluation.
g1 = geometry.leg_geometry(robot, np.array([[0.0], [-0.01], [0.0]]))
slope10, slope32 = g1.lam10[0] / -0.01, g1.lam32[0] / -0.01     # m per m of y
lo, hi = robot.lam_min, robot.lam_max
candidates = []
for k in np.concatenate([slope10, slope32]):
    if k > 0:
        candidates.append(lo / k)      # decreasing y lowers this joint to lo
    elif k < 0:
        candidates.append(hi / k)
answer = max(candidates)               # the first limit met on the way down
print(f"y_min = {answer:.4f} m")
print(f"teaching.reach: {-teaching.reach(robot, (0.0, -1.0)):.4f} m")
""", r"""
q_lim = np.array([[0.0], [answer], [0.0]])
g_lim = geometry.leg_geometry(robot, q_lim, check=False)
print("lam10 =", g_lim.lam10.round(4), "m")
print("lam32 =", g_lim.lam32.round(4), "m")
print("stroke:", round(lo, 4), "to", round(hi, 4), "m")
"""], after=r"""
$y_0^G = -l_0/2 = -0.15$ m: slider A reaches $i_0$ ($\lambda^A_{10} = -l_0/\sqrt3$)
and, at the same moment, collar B reaches the start of its edge
($\lambda^B_{32} = -l_0/\sqrt3$). $G$ is then on the bottom edge of the
triangular workspace of the figure above.
""")
    c += exercise("geometry-3", r"""
The paper's rotation, `CosineTrajectory(phi_amp=np.pi/12)`, ends at $t = 3$ s
with $\phi = \pi/6$ and $G = O$. Compute the collar displacements
$\lambda_{32}$ (m, legs A, B, C), check them with `check("geometry-3", answer)`,
and explain why the three values are equal.
""", [r"""
q_end, _, _ = CosineTrajectory(phi_amp=np.pi / 12).evaluate([3.0])
answer = geometry.lam32(robot, q_end)[0]
print("pose:", q_end[:, 0].round(4), "; lam32 =", answer.round(5), "m")
"""], after=r"""
A rotation about $O$ maps the robot onto itself after a turn of $120^\circ$ (leg
A onto leg B, B onto C), so the three legs see the same problem. By hand: at
$G = O$, $e_i \times w_i = l_0/2 + (l_0/\sqrt3)\sin(\phi - 2\pi/3)$, so at
$\phi = \pi/6$, $\lambda_{32} = (l_0/2 - l_0/\sqrt3)/\sin(-\pi/6) = 2l_0(1/\sqrt3 - 1/2) \approx 0.0464$ m.
""")
    return notebook(c)


# =============================================================================
# Chapter 4
# =============================================================================
def chapter_04():
    c = []
    c.append(md(r"""
# Velocities and the Jacobian

:::{admonition} Learning objectives
:class: tip
After this chapter you can

* pass angular velocities and joint velocities along a leg with the recursions (11)–(13);
* obtain the connectivity conditions (14) by differentiating the loop closure, and solve them for $v_{10}$ and $v_{32}$;
* assemble the inverse Jacobian and check it against finite differences;
* recognise type I and type II singularities, and explain why, for this robot, both depend on $\phi$ only;
* read a map of the Jacobian's conditioning over the workspace.
:::

The positions of [chapter 3](03-geometry.ipynb) are now differentiated. As in
{cite:t}`staicu2012`, velocities are first propagated from body to body with the
frames of [chapter 2](02-frames.ipynb); then the time derivative of the loop
closure gives the joint rates; finally the matrix that maps the platform's
velocity to the actuators' rates tells us where the robot loses control.
"""))
    c.append(setup(SETUP))
    c.append(md(r"""
## Angular velocities (eq. 11–12)

The angular velocity of body $k$ is that of body $k-1$ plus its own relative
rate about its joint axis $z_k$. The paper writes angular velocities as skew
matrices ($\tilde\omega\,\vec v = \vec\omega\times\vec v$). A skew matrix
changes frame by a similarity, $\tilde\omega^{(k)} = a\,\tilde\omega^{(k-1)} a^T$,
so in the frame of body $k$ (eq. 11)

$$
\tilde\omega_{k0} = a_{k,k-1}\,\tilde\omega_{k-1,0}\,a_{k,k-1}^T + \omega_{k,k-1}\,\tilde u_3 .
$$

The relative rates of a leg are $\omega_{10} = 0$ (a slider only translates),
$\omega_{21} = \dot\phi$ (eq. 7 differentiated: the collar turns with the
platform) and $\omega_{32} = 0$ (the platform only slides through the collar).
Hence the slider never rotates, and the collar and the platform both rotate at
$\dot\phi$ about the normal of the plane (eq. 12).

One caution. In $T_3$ the normal of the plane is $-x_3$ (exercise 2 of
[chapter 2](02-frames.ipynb)), so the components of $\vec\omega_{30}$ *in the platform frame* are
$(-\dot\phi, 0, 0)$, not $\dot\phi\,\vec u_3$ as eq. (12) reads if taken
literally; see the [errata](errata.md). The cell uses the paper's rotation at
$t = 1.5$ s, when the platform turns fastest.
"""))
    c.append(code(r"""
t = np.linspace(0.0, 3.0, 301)
kin = inverse_kinematics(robot, CosineTrajectory(phi_amp=np.pi / 12), t)
k = 150                                   # t = 1.5 s

def vector_of(S):
    return np.array([S[2, 1], S[0, 2], S[1, 0]])

W = velocities.angular_velocities(robot, kin, "A")
for body, Wk in zip(("slider", "collar", "platform"), W):
    w = vector_of(Wk[k]).round(4) + 0.0
    print(f"{body:<9} omega in its own frame: {w} rad/s")
print("phi-dot =", kin.qd[2, k].round(4), "rad/s")
"""))
    c.append(md(r"""
## Velocities of the joints (eq. 13)

The velocity of joint $A_k$ is the velocity of the previous joint, plus the
effect of the previous body's rotation on the arm $\vec r_{k,k-1}$ between
them, plus the relative sliding along the new axis, all in the frame of body $k$:

$$
\vec v_{k0} = a_{k,k-1}\left(\vec v_{k-1,0} + \tilde\omega_{k-1,0}\,\vec r_{k,k-1}\right) + v_{k,k-1}\,\vec u_3,
$$

with $v_{10} = \dot\lambda_{10}$, $v_{21} = 0$ (revolute) and
$v_{32} = \dot\lambda_{32}$. The platform point $A_3$ is a point of a rigid
body, so once brought back to the base ($a_{30}^T\vec v_{30}$) its velocity must
also equal $\dot{\vec r}^{\,G}_0 + \dot\phi\,\vec k\times(A_3 - G)$, where $\vec k$
is the unit vector of $z_0$, normal to the plane: a check that uses only the motion
of the platform.
"""))
    c.append(selfcheck(r"""
# Self-check: eq. (13) against the rigid-body velocity of the platform point A3,
# for each leg, and eq. (11)-(12) brought back to the base: (0, phi-dot, phi-dot)
# about z0.
for i, leg in enumerate("ABC"):
    al = robot.alpha[i]
    V = velocities.joint_velocities(robot, kin, leg)
    Wl = velocities.angular_velocities(robot, kin, leg)
    for n in (40, 150, 260):
        ph, (vx, vy, wz) = kin.q[2, n], kin.qd[:, n]
        A3 = plotting.robot_points(robot, kin.q[:, n])["A3"][i]
        r = A3 - kin.q[:2, n]
        v_A3 = frames.a30(al, ph).T @ V[2][n]
        assert np.allclose(v_A3, [vx - wz * r[1], vy + wz * r[0], 0.0], atol=1e-14)
        rail = np.array([*robot.e[i], 0.0])
        assert np.allclose(frames.a10(al).T @ V[0][n], kin.v10[n, i] * rail)
        for M, Wk, expect in ((frames.a10(al), Wl[0][n], 0.0),
                              (frames.a20(al, ph), Wl[1][n], wz),
                              (frames.a30(al, ph), Wl[2][n], wz)):
            w_base = vector_of(M.T @ Wk @ M)
            assert np.allclose(w_base, [0.0, 0.0, expect], atol=1e-14)
print("eq. (11)-(13) agree with the rigid motion of the platform: OK")
"""))
    c.append(md(r"""
## The connectivity conditions (eq. 14)

Differentiating the loop closure (8) with respect to time, and projecting on
$x_0$ and $y_0$, gives the *connectivity conditions* (14). In plane vectors
they read

$$
v^i_{10}\,e_i + v^i_{32}\,d_i = \dot{\vec r}^{\,G}_0 + \dot\phi\;\vec k\times(A_2 - G) .
$$

On the left, the two sliding rates along their axes; on the right, the
velocity of the platform point that is at the collar. The matrix on the left is
the one of eq. (10), with the same determinant $\sin(\phi - \pi/3)$, so Cramer's
rule gives, with $b_i$ the right side,

$$
v^i_{10} = \frac{b_i \times d_i}{\sin(\phi - \pi/3)}, \qquad
v^i_{32} = \frac{e_i \times b_i}{\sin(\phi - \pi/3)}, \qquad
\omega^i_{21} = \dot\phi .
$$

As printed, eq. (14) carries a term in $v_{21}$, which is zero because joint 2 is
a revolute, and writes the edge direction as $a_{32}^T\vec u_3$, which is the
edge in *collar* coordinates; the condition holds with the edge in base
coordinates, $a_{30}^T\vec u_3$ ([errata](errata.md)).
`velocities.connectivity_residual` evaluates the corrected matrix form.
"""))
    c.append(code(r"""
kin_y = inverse_kinematics(robot, CosineTrajectory(y_amp=0.025), t)
for name, kk in (("vertical motion", kin_y), ("rotation", kin)):
    res = np.abs(velocities.connectivity_residual(robot, kk)).max()
    print(f"{name}: largest residual of eq. (14) = {res:.1e} m/s")

fig, axes = plt.subplots(2, 2, figsize=(9, 6.5), layout="constrained",
                         sharex=True)
panels = [(kin_y.v10, "v_{10}", "vertical motion: sliders"),
          (kin.v10, "v_{10}", "rotation: sliders"),
          (kin_y.v32, "v_{32}", "vertical motion: collars"),
          (kin.v32, "v_{32}", "rotation: collars")]
for ax, (values, symbol, title) in zip(axes.flat, panels):
    plotting.plot_legs(t, 1e3 * values, ax, symbol=symbol, unit="mm/s",
                       title=title);
"""))
    c.append(md(r"""
In the vertical motion the rates are proportional to $\dot y^G_0$, with the
leg ratios of chapter 3 ($2:-1:-1$ for the sliders), since at $\phi = 0$ the
matrix of eq. (14) does not change. In the rotation the three legs again move
alike, but the peak comes slightly before $t = 1.5$ s, where $\dot\phi$ peaks:
the factor between $\dot\phi$ and $v_{10}$ depends on $\phi$.

The rates are the time derivatives of the positions of chapter 3. A central
finite difference of $\lambda_{10}$ and $\lambda_{32}$ (`numpy.gradient`) is an
independent check that needs nothing but the positions.
"""))
    c.append(selfcheck(r"""
# Self-check: velocities = central finite differences of the positions (error O(h^2)).
pairs = ((kin.lam10, kin.v10), (kin.lam32, kin.v32),
         (kin_y.lam10, kin_y.v10), (kin_y.lam32, kin_y.v32))
for pos, vel in pairs:
    fd = np.gradient(pos, t, axis=0)
    err = np.abs(fd[1:-1] - vel[1:-1]).max()
    assert err < 1e-4 * np.abs(vel).max(), err
print(f"finite differences agree to {err:.1e} m/s (h = {t[1] - t[0]:.2f} s)")
"""))
    c.append(md(r"""
## The inverse Jacobian

Collecting the slider rates of the three legs gives a linear map from the
platform's velocity $\dot x = (\dot x^G_0, \dot y^G_0, \dot\phi)^T$ to the
actuators' rates, $v_{10} = J^{-1}\dot x$. It is called the *inverse* Jacobian
because it goes from the task to the joints. Expanding the cross products, row
$i$ is

$$
J^{-1}_{i} = \frac{1}{\sin(\phi - \pi/3)}\,\bigl[\,d_{iy},\ \ -d_{ix},\ \ -(A_1 - G)\cdot d_i\,\bigr].
$$

Equivalently $\sin(\phi - \pi/3)\,v_{10} = -K\dot x$, where row $i$ of $K$ is
$[\,n_i^T,\ (A_1 - G)\cdot d_i\,]$ and $n_i = \vec k\times d_i$ is the in-plane
normal of edge $i$. The two factors fail in different ways; this is the usual
split into two kinds of singularity {cite}`bonev2003`.
"""))
    c.append(code(r"""
qk, qdk = kin.q[:, [k]], kin.qd[:, [k]]
Jinv = velocities.inverse_jacobian(robot, qk)[0]
print("J^-1 at t = 1.5 s =\n", Jinv.round(4))
print("J^-1 @ qd =", (Jinv @ qdk[:, 0]).round(6))
print("v10      =", kin.v10[k].round(6))
"""))
    c.append(selfcheck(r"""
# Self-check: J^-1 qd = v10 along the motion, and J^-1 = -K / sin(phi - pi/3).
Jall = velocities.inverse_jacobian(robot, kin.q)
assert np.allclose(np.einsum("nij,jn->ni", Jall, kin.qd), kin.v10, atol=1e-15)
D = np.sin(kin.q[2] - np.pi / 3)
assert np.allclose(Jall, -velocities.type_ii_matrix(robot, kin.q) / D[:, None, None])
print("inverse Jacobian: OK")
"""))
    c.append(md(r"""
## Singularities

**Type I (serial).** When $\sin(\phi - \pi/3) = 0$, $J^{-1}$ blows up. Every
rail is then parallel to its platform edge, and the $2\times2$ systems of
eq. (10) and (14) are singular: a slider and its collar can run together along
the common direction while the platform stays put, so the joints are not
determined by the pose. For this robot it happens to the three legs at once, at
$\phi = \pi/3$ and $\phi = -2\pi/3$ (modulo $2\pi$).

**Type II (parallel).** When $\det K = 0$, some platform velocity $\dot x \neq 0$
gives $K\dot x = 0$: the platform can move with the actuators locked.
Mechanically, a frictionless collar sliding on its edge and pinned to its
slider can only push the platform along the edge's normal through $A_2$. If the
three *force lines* meet in one point (or are parallel), the collars cannot
resist a moment about that point. The figure draws the lines at the central
configuration, where they form a triangle through the collars, and at
$\phi = 50^\circ$, where they almost meet.
"""))
    c.append(code(r"""
fig, axes = plt.subplots(1, 2, figsize=(8.6, 4.6), layout="constrained")
for ax, deg in zip(axes, (0.0, 50.0)):
    q = (0.0, 0.0, math.radians(deg))
    plotting.draw_robot(robot, q, ax, labels=False, frames=False)
    teaching.draw_force_lines(robot, q, ax)
    mu = velocities.type_ii_measure(robot, np.reshape(q, (3, 1)))[0]
    ratio = r"$\det K/\det K_{\rm central}$"
    ax.set_title(rf"$\phi$ = {deg:.0f}$^\circ$: {ratio} = {mu:.2f}")
    ax.legend(loc="lower right", fontsize=9);
"""))
    c.append(md(r"""
### For this robot both measures depend on $\phi$ only

The type I measure $\sin(\phi - \pi/3)$ obviously does. For $\det K$, expand
along the last column. The cofactor of $(A_1 - G)\cdot d_i$ is the cross product
of the two other normals, $n_{i+1}\times n_{i+2} = \sin 120^\circ = \sqrt3/2$,
the same for each $i$ because the edges are $120^\circ$ apart. With
$A_1 = A_3 - \lambda^i_{32} d_i$ and $(A_3 - G)\cdot d_i = |p_i|\cos 60^\circ = l_0/(2\sqrt3)$,

$$
\det K = \frac{\sqrt3}{2}\sum_i (A_1 - G)\cdot d_i = \frac{\sqrt3}{2}\left(\frac{\sqrt3}{2}l_0 - \sum_i \lambda^i_{32}\right).
$$

Now translate the platform by $\Delta$ at fixed $\phi$. Every $w_i$ of eq. (10)
changes by $\Delta$, so by Cramer's rule each $\lambda^i_{32}$ changes by
$e_i\times\Delta/\sin(\phi - \pi/3)$. The three rail directions are unit vectors
$120^\circ$ apart, so $\sum_i e_i = 0$ and the changes add up to zero: *the sum
$\sum_i\lambda^i_{32}$, hence $\det K$, does not depend on the position of $G$*.
Evaluating at $G = O$ gives closed forms (`teaching.lam32_sum`,
`teaching.type_ii_measure_phi`):

$$
\sum_i\lambda^i_{32} = \frac{\sqrt3}{2}l_0 + \frac32 l_0\tan\frac{\phi - \pi/3}{2},
\qquad
\frac{\det K}{\det K_{\rm central}} = -\sqrt3\,\tan\frac{\phi - \pi/3}{2}.
$$
"""))
    c.append(selfcheck(r"""
# Self-check: at fixed phi the type II measure is the same at random positions of G,
# equal to the closed form; translations leave sum(lam32) unchanged.
rng = np.random.default_rng(7)
for ph in (-0.6, -0.1, 0.0, 0.4, 0.9):
    Q = np.vstack([rng.uniform(-0.06, 0.06, (2, 40)), np.full((1, 40), ph)])
    mu = velocities.type_ii_measure(robot, Q)
    assert np.allclose(mu, teaching.type_ii_measure_phi(ph), atol=1e-12)
    lam32 = geometry.leg_geometry(robot, Q, check=False).lam32
    assert np.allclose(lam32.sum(axis=1), teaching.lam32_sum(robot, ph), atol=1e-12)
    dl10, dl32 = teaching.translation_shift(ph, (0.03, -0.02))
    assert abs(dl32.sum()) < 1e-15
print("type II measure depends on phi only: OK")
"""))
    c.append(code(r"""
fig, ax = plt.subplots(figsize=(8, 4.4), layout="constrained")
plotting.plot_singularity_measures(robot, ax)
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2,
          fontsize=9);
"""))
    c.append(md(r"""
Reading the plot (the dotted verticals mark the type I orientations):

* the type II measure vanishes only at $\phi = \pi/3$ ($60^\circ$), where the
  type I measure vanishes too. At $G = O$ the platform triangle then lies exactly
  on the base triangle, every edge on its own rail: collars and sliders can slide
  together anywhere along the common lines (type I). Approached from the central
  configuration, the collars tend to the midpoints of the edges, where the three
  force lines meet at $O$ (type II). Away from $G = O$ that orientation cannot be reached at
  all, since the edges would be parallel to their rails but off them;
* at $\phi = -2\pi/3$ ($-120^\circ$) only type I occurs: the edges are parallel
  to the rails at a distance $l_0$, the sliders' positions run off to infinity and
  the normalised $\det K$ has a pole (the curve is clipped at $\pm3$);
* with the strokes of chapter 3 (see the workspace area there), the lobe that
  contains the central configuration is $-60^\circ < \phi < 60^\circ$, where the
  type I factor is negative and the type II measure lies between 0 and 3. The
  robot can meet a singularity only at the tip of that lobe, $\phi \to 60^\circ$,
  where the workspace shrinks to the point $G = O$. Beyond it, in the second
  lobe $60^\circ < \phi < 180^\circ$, both measures have changed sign. The pole
  at $-120^\circ$ lies among the orientations that the strokes forbid.
"""))
    c.append(md(r"""
## Conditioning over the workspace

A determinant tells *whether* the matrix is singular, not how close it is:
$\det J^{-1} = -\det K/\sin^3(\phi - \pi/3)$ is constant over the workspace at
a given $\phi$, yet the matrix itself changes from point to point. The
*condition number* $\kappa$, the ratio of the largest to the smallest singular
value, measures how unevenly $J^{-1}$ amplifies velocities (and, transposed,
forces) in different directions. Its columns must share units first: the
rotation column is divided by the length $l_0$, so that $l_0\dot\phi$ is a
speed. At the central configuration the singular values are $\sqrt2$, $\sqrt2$
and $1/\sqrt3$, so $\kappa = \sqrt6 \approx 2.45$ ($\log_{10}\kappa \approx 0.39$).
Unlike the determinant, $\kappa$ does vary with the position of $G$. (Each map
has its own colour scale: compare the numbers on the colour bars, not the colours.)
"""))
    c.append(code(r"""
fig, axes = plt.subplots(2, 2, figsize=(9.5, 8.5), layout="constrained")
for ax, deg in zip(axes.flat, (0, 20, 40, -30)):
    plotting.plot_condition_map(robot, math.radians(deg), ax, n=121)
    ax.set_xlim(-0.3, 0.3)
    ax.set_ylim(-0.2, 0.32)
"""))
    c.append(selfcheck(r"""
# Self-check: det J^-1 is the same over the workspace at fixed phi while kappa varies,
# and kappa = sqrt(6) at the centre.
for deg in (0, 20, -30):
    P = teaching.workspace_polygon(robot, math.radians(deg))
    pts = np.vstack([np.zeros((1, 2)), 0.8 * P])     # O and points near the corners
    Q = np.vstack([pts.T, np.full((1, len(pts)), math.radians(deg))])
    dets = np.linalg.det(velocities.inverse_jacobian(robot, Q))
    assert np.allclose(dets, dets[0])
    kap = teaching.condition_number(robot, Q)
    assert kap.max() - kap.min() > 0.1
    ang = np.linspace(0, 2 * np.pi, 7)     # kappa is constant on a circle about O
    circle = np.vstack([0.05 * np.cos(ang), 0.05 * np.sin(ang),
                        np.full(7, math.radians(deg))])
    kc = teaching.condition_number(robot, circle)
    assert np.allclose(kc, kc[0])
kap0 = teaching.condition_number(robot, np.zeros((3, 1)))[0]
assert math.isclose(kap0, math.sqrt(6))
q_turned = np.array([[0.0], [0.0], [-np.pi / 6]])
assert math.isclose(teaching.condition_number(robot, q_turned)[0], math.sqrt(2))
print("det J^-1 constant, kappa varying with |OG| only: OK")
"""))
    c.append(md(r"""
The level curves are circles about $O$. The reason is the one that made
$\det K$ independent of position: the translation columns of $J^{-1}$ depend on
$\phi$ only, and a translation by $\Delta$ adds to the rotation column a vector
with zero sum (the shifts of $\lambda_{32}$), of length proportional to
$|\Delta|$, lying in the span of the two translation columns. The singular
values then depend on $|OG|$ alone. At every orientation the robot is best
conditioned at $G = O$ and worst at the corners of the workspace, and turning
the platform towards negative $\phi$ improves the conditioning at the centre
($\kappa = \sqrt2$ at $\phi = -30^\circ$) while the workspace shrinks. With the velocities in hand,
the next step is to differentiate once more: [accelerations](05-accelerations.ipynb),
then the [virtual velocities](06-virtual-velocities.ipynb) that the dynamics
needs.

## Exercises
"""))
    c += exercise("velocities-1", r"""
At $t = 1.5$ s of the paper's rotation, `CosineTrajectory(phi_amp=np.pi/12)`,
the platform's angular velocity is largest. Compute the three slider velocities
$v_{10}$ (m/s) with `velocities.v10`, and check them with
`check("velocities-1", answer)`. Verify your value with a finite difference of
$\lambda_{10}$.
""", [r"""
traj = CosineTrajectory(phi_amp=np.pi / 12)
q15, qd15, _ = traj.evaluate([1.5])
answer = velocities.v10(robot, q15, qd15)[0]
h = 1e-5
lam_plus = geometry.lam10(robot, traj.evaluate([1.5 + h])[0])
lam_minus = geometry.lam10(robot, traj.evaluate([1.5 - h])[0])
fd = (lam_plus - lam_minus) / (2 * h)
print("v10 =", answer.round(6), "m/s")
print("finite difference:", fd[0].round(6), "m/s")
print(f"phi-dot = {qd15[2, 0]:.5f} rad/s = pi^2/36 = {np.pi ** 2 / 36:.5f}")
"""], after=r"""
At $t = 1.5$ s, $\phi = \pi/12$ and $\dot\phi = \phi^*\,(\pi/3)\sin(\pi/2) = \pi^2/36 \approx 0.274$ rad/s;
the three sliders move alike (rotation about $O$), at about 24 mm/s.
""")
    c += exercise("velocities-2", r"""
Compute the normalised type II measure `velocities.type_ii_measure` at the pose
$(x_0^G, y_0^G, \phi) = (0.05\ \text{m}, -0.03\ \text{m}, -\pi/6)$, check it
with `check("velocities-2", answer)`, and compare it with its value at $G = O$
for the same $\phi$ and with the closed form of the text.
""", [r"""
q2 = np.array([[0.05], [-0.03], [-np.pi / 6]])
answer = velocities.type_ii_measure(robot, q2)[0]
at_O = velocities.type_ii_measure(robot, np.array([[0.0], [0.0], [-np.pi / 6]]))[0]
closed = -math.sqrt(3) * math.tan((-np.pi / 6 - np.pi / 3) / 2)
print(f"at the pose: {answer:.5f}")
print(f"at G = O:    {at_O:.5f}")
print(f"closed form: {closed:.5f}")
"""], after=r"""
All three give $\sqrt3 \approx 1.732$: at $\phi = -\pi/6$,
$-\sqrt3\tan(-\pi/4) = \sqrt3$, whatever the position of $G$.
""")
    c += exercise("velocities-3", r"""
Build $J^{-1}$ at the central configuration with `velocities.inverse_jacobian`,
divide its third (rotation) column by $l_0$, and compute its condition number
with `np.linalg.cond`. Check it with `check("velocities-3", answer)`, and
compare with $\sqrt6$ and with the singular values quoted in the text.
""", [r"""
J0 = velocities.inverse_jacobian(robot, np.zeros((3, 1)))[0].copy()
J0[:, 2] /= robot.l0
answer = np.linalg.cond(J0)
print(f"kappa = {answer:.5f};  sqrt(6) = {math.sqrt(6):.5f};  singular values:",
      np.linalg.svd(J0, compute_uv=False).round(5))
"""])
    return notebook(c)


CHAPTERS = {
    "01": ("01-robot.ipynb", chapter_01),
    "02": ("02-frames.ipynb", chapter_02),
    "03": ("03-geometry.ipynb", chapter_03),
    "04": ("04-velocities.ipynb", chapter_04),
}


if __name__ == "__main__":
    sys.exit(write_chapters(CHAPTERS, sys.argv[1:]))
