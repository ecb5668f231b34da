"""Interact-ready callbacks for the book's sliders, and the explorer.

The callbacks never raise: a :class:`~prp3lib.errors.PRP3Error` (a
singularity, a pose outside the strokes) becomes a short message drawn in the
figure, so a reader moving a slider sees what went wrong, not a traceback.
"""

from __future__ import annotations
