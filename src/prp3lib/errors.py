"""Exception hierarchy of prp3lib.

Every error raised for a physically impossible request derives from
:class:`PRP3Error`, so a caller (a widget, say) can catch one class and show
its message. Malformed arguments raise the built-in :class:`ValueError` or
:class:`TypeError` instead.

Each message names what is wrong: the leg (``A``, ``B`` or ``C``), the time
sample, the offending value and the limit it violates. The same facts are kept
as attributes, so that a program can point at the failing sample.
"""

from __future__ import annotations

__all__ = ["PRP3Error", "SingularityError", "WorkspaceError"]


class PRP3Error(Exception):
    """Base class of the robot-specific errors.

    Parameters
    ----------
    message : str
        Human readable explanation.
    leg : str or None
        ``"A"``, ``"B"`` or ``"C"`` when one leg is at fault.
    time : float or None
        First time sample (s) at which the problem occurs.
    index : int or None
        Index of that sample in the time array.
    value : float or None
        The offending value.
    limit : float or tuple or None
        The limit it violates.
    also : tuple of PRP3Error
        The other checks that fail at the same sample (the message names them too).
    later : tuple of Exception
        The first failures of the other checks later along the motion, by sample.

    Examples
    --------
    >>> err = PRP3Error("boom", leg="B", time=1.5, value=2.0, limit=1.0)
    >>> err.leg, err.time
    ('B', 1.5)
    """

    def __init__(self, message, *, leg=None, time=None, index=None, value=None, limit=None,
                 also=()):
        super().__init__(message)
        self.also = tuple(also)
        self.later = ()
        self.leg = leg
        self.time = time
        self.index = index
        self.value = value
        self.limit = limit


class SingularityError(PRP3Error):
    """The pose is at (or within the tolerance of) a singular configuration.

    ``kind`` is ``"type I"`` (a slider rail parallel to its platform edge, the
    legs' 2x2 systems of eq. (14) degenerate) or ``"type II"`` (the platform's
    3x3 force system degenerate: the lines through the collars normal to the
    platform edges are concurrent or parallel).

    Examples
    --------
    >>> SingularityError("x", kind="type II").kind
    'type II'
    """

    def __init__(self, message, *, kind=None, **kw):
        super().__init__(message, **kw)
        self.kind = kind


class WorkspaceError(PRP3Error):
    """A slider leaves its base edge or a collar leaves its platform edge.

    Examples
    --------
    >>> issubclass(WorkspaceError, PRP3Error)
    True
    """
