"""Data points and segments named in messages, counted as the user gave them.

A curve object drops the data points that repeat the point before them before the core
builds (docs/design.md); the core then works on the points kept.  Every message of the
core that names a data point or a segment (warnings, their ``where``, errors) takes its
numbers from :func:`point_number` and :func:`segment_points`, never from ``k + 1``:

* without a numbering (every core caller) they are ``k + 1``, the texts as always;
* inside ``with numbered_as_given(PointNumbering(kept)):`` (the curve objects around
  their core build) they are the numbers of the points as given: kept point ``k`` is
  given point ``number(k)``, and the segment between kept points ``k`` and ``k + 1``
  runs from given point ``a`` to given point ``b`` (the dropped points between them
  repeat ``a``), named segment ``a``, as a segment is named by its first point.

Records (parameters, residuals, ``fallback_segments``) stay in the core's order (one
entry per point kept); a feature maps what it shows with the same :class:`PointNumbering`.
"""
from contextlib import contextmanager
from contextvars import ContextVar

import numpy as np

_CURRENT = ContextVar("nurbs_wb_point_numbering", default=None)


class PointNumbering:
    """The numbers (from 1) of the points kept (mask ``kept`` over the points as given)."""

    def __init__(self, kept):
        kept = np.asarray(kept, dtype=bool).ravel()
        self.given = int(kept.size)                        # points as given
        self._numbers = np.flatnonzero(kept) + 1           # kept (0-based) -> given number
        self._kept = np.cumsum(kept)                       # given number -> kept number

    @classmethod
    def unchanged(cls, n_points):
        """The numbering of ``n_points`` points none of which was dropped."""
        return cls(np.ones(int(n_points), dtype=bool))

    @property
    def dropped(self):
        """How many given points were dropped."""
        return self.given - int(self._numbers.size)

    def number(self, k):
        """The given number of kept point ``k`` (0-based; negative counts from the end);
        an index outside the kept points is shifted past the dropped ones."""
        k, n = int(k), int(self._numbers.size)
        if -n <= k < n:
            return int(self._numbers[k])
        return k + 1 + self.dropped

    def kept_number(self, number):
        """The number (from 1) among the kept points of given point ``number`` (a dropped
        point -> the kept one before it, at the same place); numbers outside the points as
        given pass unchanged (they are refused later, naming the given count)."""
        number = int(number)
        return int(self._kept[number - 1]) if 1 <= number <= self.given else number


class _FromSeam:
    """The numbering of a closed curve's points rolled to start at point ``seam`` of
    ``outer`` (None: as the core got them) - :func:`seam_numbering`."""

    def __init__(self, outer, seam, n_points):
        self.outer, self.seam, self.n = outer, int(seam), int(n_points)
        self.dropped = 0 if outer is None else outer.dropped

    def number(self, k):
        k = (int(k) + self.seam) % self.n
        return k + 1 if self.outer is None else self.outer.number(k)


def seam_numbering(numbering, seam, n_points):
    """``numbering`` (None: as the core got them) for the ``n_points`` points of a closed
    curve rolled to start at its point ``seam`` (0-based): what names the rolled points
    (messages, a record's ``fallback_segments``) still names the points as given."""
    return numbering if not seam else _FromSeam(numbering, seam, n_points)


def current_numbering():
    """The numbering messages are built with now (None: as the core got the points)."""
    return _CURRENT.get()


@contextmanager
def numbered_as_given(numbering):
    """Messages built inside name points and segments by ``numbering``
    (:class:`PointNumbering`; None: as the core got them)."""
    token = _CURRENT.set(numbering)
    try:
        yield numbering
    finally:
        _CURRENT.reset(token)


def point_number(k):
    """The number (from 1) to show for data point ``k`` (0-based, as the core got it)."""
    numbering = _CURRENT.get()
    return int(k) + 1 if numbering is None else numbering.number(k)


def segment_points(k, n_points):
    """``(a, b)``: the numbers of the first and last point of segment ``k`` (0-based,
    from point ``k`` to point ``(k + 1) % n_points``); the segment is named ``a``."""
    return point_number(k), point_number((int(k) + 1) % int(n_points))


def shown_numbers(indices, numbering=None):
    """The numbers (from 1) to show for 0-based points or segments ``indices`` of the core
    (e.g. a record's ``fallback_segments``) by ``numbering`` (None: ``k + 1``)."""
    return [int(k) + 1 if numbering is None else numbering.number(k) for k in indices]


def segment_count(m):
    """The number of segments to show for ``m`` segments of the core (one more per dropped
    point: the last segment's name is at most this)."""
    numbering = _CURRENT.get()
    return int(m) if numbering is None else int(m) + numbering.dropped
