"""The named drawings of prp3lib.plotting: the free-body diagrams balance, labels are readable.

The free-body test reads the forces back from the drawn arrows (tip minus tail,
over the drawing's scale) and checks Newton's and Euler's laws for each body
against accelerations found by finite differences of the drawn points: an
independent route (neither virtual work nor the Newton-Euler solver differentiates
positions numerically).
"""

import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from prp3lib import CosineTrajectory, Robot, plotting  # noqa: E402

ROBOT = Robot()
MOTIONS = {"vertical": CosineTrajectory(y_amp=0.025), "rotation": CosineTrajectory(phi_amp=math.pi / 12),
           "mixed": CosineTrajectory(x_amp=0.01, y_amp=0.02, phi_amp=0.15)}
H = 1e-3


def _points(traj, t):
    q = plotting.pose_at(ROBOT, traj, t)
    return q, plotting.robot_points(ROBOT, q)


def _second_difference(traj, t, pick):
    a, b, c = (pick(*_points(traj, s)) for s in (t - H, t, t + H))
    return (a - 2 * b + c) / H ** 2


def _drawn(traj, t, body, leg="A"):
    fig, ax = plt.subplots()
    fb = plotting.draw_free_body(ROBOT, traj, t, body, leg, ax)
    forces = [((np.array(a.xy) - np.array(a.xyann)) / fb["scale"], np.asarray(L["point"]))
              for a, L in fb["arrows"]]
    moments = [L["moment"] for L in fb["loads"] if L["moment"] is not None]
    plt.close(fig)
    return forces, moments


def _cross(r, f):
    return r[0] * f[1] - r[1] * f[0]


@pytest.mark.parametrize("motion", sorted(MOTIONS))
@pytest.mark.parametrize("t", [0.6, 1.0, 2.2])
@pytest.mark.parametrize("leg", [0, 1, 2])
def test_slider_and_collar_diagrams_balance(motion, t, leg):
    traj = MOTIONS[motion]
    acc = _second_difference(traj, t, lambda q, P: P["joints"][leg])
    phi_dd = _second_difference(traj, t, lambda q, P: q[2])
    for body, m, J in (("slider", ROBOT.m1, 0.0), ("collar", ROBOT.m2, ROBOT.J2)):
        forces, moments = _drawn(traj, t, body, leg)
        total = sum(f for f, _ in forces)
        assert np.allclose(total, m * acc, atol=2e-4 * max(1.0, np.abs(total).max())), body
        # every force acts at the joint, the mass centre: only the couples turn the body
        assert math.isclose(sum(moments), J * phi_dd, abs_tol=1e-6), body


@pytest.mark.parametrize("motion", sorted(MOTIONS))
@pytest.mark.parametrize("t", [0.6, 1.0, 2.2])
def test_platform_diagram_balances(motion, t):
    traj = MOTIONS[motion]
    aG = _second_difference(traj, t, lambda q, P: P["G"])
    phi_dd = _second_difference(traj, t, lambda q, P: q[2])
    G = _points(traj, t)[1]["G"]
    forces, moments = _drawn(traj, t, "platform")
    assert np.allclose(sum(f for f, _ in forces), ROBOT.m3 * aG, atol=1e-4)
    about_G = sum(_cross(p - G, f) for f, p in forces) + sum(moments)
    assert math.isclose(about_G, ROBOT.J3 * phi_dd, abs_tol=1e-5)


def test_a_wrong_force_breaks_the_balance():
    """The check can fail: a force 3 % off leaves the collar out of balance."""
    traj = MOTIONS["mixed"]
    forces, _ = _drawn(traj, 1.0, "collar", 0)
    acc = _second_difference(traj, 1.0, lambda q, P: P["joints"][0])
    forces[1] = (1.03 * forces[1][0], forces[1][1])
    assert not np.allclose(sum(f for f, _ in forces), ROBOT.m2 * acc, atol=1e-2)


def _texts(fig):
    return [t for t in fig.findobj(matplotlib.text.Text) if t.get_text().strip()]


@pytest.mark.parametrize("make", [
    lambda: plotting.leg_figure(ROBOT)[0],
    lambda: plotting.draw_free_body(ROBOT, MOTIONS["vertical"], 1.0, "platform",
                                    ax=plotting.book_figure(1, 4.0)[1])["loads"] and plt.gcf(),
    lambda: (lambda f, ax: [plotting.draw_virtual_displacement(ROBOT, (0, 0, 0), k, ax=a)
                            for k, a in zip("ayz", ax)] and f)(*plotting.book_figure(3, 3.0)),
])
def test_labels_read_at_least_9_pt(make):
    fig = make()
    assert fig.get_size_inches()[0] <= plotting.BOOK_WIDTH
    sizes = [t.get_fontsize() for t in _texts(fig)]
    assert sizes and min(sizes) >= 9
    plt.close(fig)


def test_book_figure_refuses_a_wide_figure():
    with pytest.raises(ValueError, match="BOOK_WIDTH"):
        plotting.book_figure(1, width=9.0)


def test_leg_dimensions_match_the_drawn_points():
    q = (0.06, 0.04, 0.3)
    fig, out = plotting.leg_figure(ROBOT, q)
    lam10, phi21, lam32 = out["values"]
    P = plotting.robot_points(ROBOT, q)
    A0, A1, A3 = ROBOT.r00[0], P["joints"][0], P["A3"][0]
    assert math.isclose(np.linalg.norm(A1 - A0), ROBOT.l0 / math.sqrt(3) + lam10, rel_tol=1e-12)
    assert math.isclose(abs(lam32), np.linalg.norm(A3 - A1), rel_tol=1e-12)
    assert phi21 == q[2]
    plt.close(fig)


@pytest.mark.parametrize("key", ["a", "y", "z"])
def test_displaced_collars_stay_on_the_displaced_edges(key):
    """To first order in the step, every collar of the displaced drawing lies on its displaced edge."""
    q = (0.02, -0.01, 0.2)
    P = plotting.robot_points(ROBOT, q)
    errors = []
    for step in (1e-3, 2e-3):
        fig, ax = plt.subplots()
        out = plotting.draw_virtual_displacement(ROBOT, q, key, "A", ax, step=step)
        plt.close(fig)
        V = out["platform"]
        collars = P["joints"].copy()
        collars[0] = out["A2"]
        if key == "a":
            assert not out["cut"]
        # edge i ends at vertex i and starts at vertex i-1
        err = [abs(_cross(V[i] - V[i - 1], collars[i] - V[i - 1])) / np.linalg.norm(V[i] - V[i - 1])
               for i in range(3)]
        errors.append(max(err))
    assert errors[1] / errors[0] == pytest.approx(4.0, rel=0.05) or errors[1] < 1e-12


@pytest.mark.slow
def test_animation_html_has_alt_and_a_labelled_slider():
    from prp3lib import inverse_kinematics
    kin = inverse_kinematics(ROBOT, MOTIONS["rotation"], np.linspace(0, 3, 5))
    html = plotting.animation_html(plotting.animate_motion(ROBOT, kin, frames=2), 'the "platform" turns')
    assert 'alt="the &quot;platform&quot; turns" id="_anim_img' in html
    assert html.count('aria-label="frame of the animation"') == 1
    with pytest.raises(ValueError, match="alt"):
        plotting.animation_html(plotting.animate_motion(ROBOT, kin, frames=2), " ")
    framed = plotting.animation_html(plotting.animate_motion(ROBOT, kin, frames=2), "turns",
                                     caption="The platform <turns>.")
    assert framed.startswith('<figure class="prp3-animation">')
    assert framed.endswith("<figcaption>The platform &lt;turns&gt;.</figcaption></figure>")
    with pytest.raises(ValueError, match="caption"):
        plotting.animation_html(plotting.animate_motion(ROBOT, kin, frames=2), "turns", caption="")
    plt.close("all")


def _label_boxes(fig):
    """The window extents of every non-empty text of a drawn figure, slightly shrunk (ink, not padding)."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    boxes = []
    for t in _texts(fig):
        if not t.get_visible():
            continue
        bb = t.get_window_extent(renderer)
        boxes.append((t.get_text(), bb.expanded(0.92, 0.85)))
    return boxes


def _arrow_segments(fig, samples=40):
    """Points along every annotation arrow of a figure, in display coordinates, with its label."""
    out = []
    for ax in fig.axes:
        for child in ax.get_children():
            if isinstance(child, matplotlib.text.Annotation) and child.arrow_patch is not None:
                p = ax.transData.transform(np.asarray(child.xyann, float))
                q = ax.transData.transform(np.asarray(child.xy, float))
                out.append(p + np.linspace(0.0, 1.0, samples)[:, None] * (q - p))
    return out


def crowding(fig):
    """(label, label) pairs that overlap, and labels that an arrow runs through."""
    boxes = _label_boxes(fig)
    pairs = [(a, b) for i, (a, ba) in enumerate(boxes) for b, bb in boxes[i + 1:] if ba.overlaps(bb)]
    crossed = [name for name, bb in boxes for pts in _arrow_segments(fig)
               if any(bb.contains(*pt) for pt in pts)]
    return pairs, crossed


def test_crowding_detects_overlaps():
    """The check can fail: two labels on one spot, and an arrow through a label."""
    fig, ax = plt.subplots()
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.text(0.5, 0.5, "first label", fontsize=10)
    ax.text(0.52, 0.5, "second label", fontsize=10)
    ax.text(0.2, 0.2, "crossed", fontsize=10, ha="center", va="center")
    ax.annotate("", xy=(0.3, 0.2), xytext=(0.1, 0.2), arrowprops=dict(arrowstyle="-|>"))
    pairs, crossed = crowding(fig)
    assert ("first label", "second label") in pairs and crossed == ["crossed"]
    plt.close(fig)


SKETCHES = {
    "incline": lambda: plotting.draw_incline() and plt.gcf(),
    "incline steep": lambda: plotting.draw_incline(beta=math.radians(45)) and plt.gcf(),
    "incline flat": lambda: plotting.draw_incline(beta=math.radians(10)) and plt.gcf(),
    "trammel": lambda: (lambda f, ax: plotting.draw_trammel(ax=ax) and f)(
        *plt.subplots(figsize=(4.6, 4.0), layout="constrained")),
    "trammel 40": lambda: (lambda f, ax: plotting.draw_trammel(psi=math.radians(40), ax=ax) and f)(
        *plt.subplots(figsize=(4.6, 4.0), layout="constrained")),
    "trammel 70": lambda: (lambda f, ax: plotting.draw_trammel(psi=math.radians(70), ax=ax) and f)(
        *plt.subplots(figsize=(4.6, 4.0), layout="constrained")),
    "displaced robots": lambda: (lambda f, ax: [plotting.draw_virtual_displacement(ROBOT, (0, 0, 0), k, ax=a)
                                                for k, a in zip("ayz", ax)] and f)(*plotting.book_figure(3, 3.0)),
    "free bodies of leg A": lambda: (lambda f, ax: [plotting.draw_free_body(ROBOT, MOTIONS["vertical"], 1.0, b,
                                                                            "A", a)
                                                    for b, a in zip(("slider", "collar"), ax)] and f)(
        *plotting.book_figure(2, 3.6)),
    "free bodies, rotation": lambda: (lambda f, ax: [plotting.draw_free_body(ROBOT, MOTIONS["rotation"], 2.2, b,
                                                                             "B", a)
                                                     for b, a in zip(("slider", "collar"), ax)] and f)(
        *plotting.book_figure(2, 3.6)),
    "free body of the platform": lambda: plotting.draw_free_body(
        ROBOT, MOTIONS["vertical"], 1.0, "platform", ax=plotting.book_figure(1, 4.4, width=5.0)[1]) and plt.gcf(),
    "residual panels": lambda: plotting.plot_force_residuals(
        np.linspace(0, 3, 31), {k: np.full((31, 3), 1e-14) for k in ("f10", "f21y", "f21z")},
        ylabel="|virtual work - Newton-Euler| (N)")[0],
}


def test_free_body_labels_have_no_double_negative():
    fb = plotting.draw_free_body(ROBOT, MOTIONS["vertical"], 1.0, "slider", "A")
    texts = [t.get_text() for t in fb["labels"] if hasattr(t, "get_text")]
    assert texts and not any("= -" in t and t.startswith("$-") for t in texts)
    assert any("reaction" in t for t in texts)
    plt.close("all")


@pytest.mark.parametrize("name", sorted(SKETCHES))
def test_sketches_are_not_crowded(name):
    fig = SKETCHES[name]()
    pairs, crossed = crowding(fig)
    assert not pairs and not crossed, (name, pairs, crossed)
    assert min(t.get_fontsize() for t in _texts(fig)) >= 9
    plt.close(fig)


def test_the_sketches_say_which_forces_work():
    out = plotting.draw_incline()
    assert out["works"] == {"s": ["I", "Q", "W"], "n": ["N", "W"]}
    plt.close("all")
    # the drawn virtual displacements of the two blocks keep the ratio of the rod's kinematics
    out = plotting.draw_trammel(psi=math.radians(50))
    (dx_arrow, _), (dy_arrow, _) = out["arrows"]["dx"], out["arrows"]["dy"]
    dx = np.subtract(dx_arrow.xy, dx_arrow.xyann)[0]
    dy = np.subtract(dy_arrow.xy, dy_arrow.xyann)[1]
    assert dy / dx == pytest.approx(-1.0 / math.tan(math.radians(50)), rel=1e-12)
    plt.close("all")


def test_drawings_do_not_fail():
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots()
    for q in [(0, 0, 0), (0.03, -0.02, 0.3)]:
        assert plotting.draw_platform_frame(Robot(), q, ax)
        for leg in "ABC":
            assert plotting.draw_leg_frames(Robot(), q, ax, leg)
        assert len(plotting.draw_force_lines(Robot(), q, ax)) == 3
    plt.close(fig)
