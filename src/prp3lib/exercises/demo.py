"""A demonstration exercise used by the checker's own doctests."""

from ..robot import Robot
from . import Exercise, register

register(Exercise(
    label="demo-total-mass",
    reference=lambda: Robot().mass,
    unit="kg",
    rtol=1e-6,
    hint="Count all seven moving bodies: three sliders, three collars and the platform.",
    mistakes=[(lambda: Robot().m1 + Robot().m2 + Robot().m3, "That is one leg plus the platform; there are three legs.")],
))
