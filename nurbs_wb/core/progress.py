"""Progress and cancel for long computations (pure Python; FreeCAD shows it in ``gui``).

A long core routine takes ``progress=None`` and calls ``progress.update(fraction, text)``
now and then; the caller's :class:`Progress` forwards the fraction to whatever shows it
(status bar, progress dialog, a test's list) at most every ``interval`` seconds, and raises
:class:`nurbs_wb.errors.Cancelled` as soon as its ``cancelled()`` callback says the user
asked to stop.  Nested work reports through :meth:`Progress.span`, which maps its own
[0, 1] onto a sub-range of the parent's.

>>> seen = []
>>> p = Progress(report=lambda f, t: seen.append(round(f, 2)), interval=0)
>>> half = p.span(0.5, 1.0)
>>> half.update(0.5); p.done()
>>> seen
[0.75, 1.0]
"""
import time

from nurbs_wb.errors import Cancelled

__all__ = ["Progress", "as_progress", "NO_PROGRESS", "Cancelled"]


class Progress:
    """Reports a fraction in [0, 1] of a computation and stops it on request.

    ``report(fraction, text)``: called with the overall fraction (throttled to one call
    per ``interval`` seconds, except the final 1.0); ``cancelled()``: polled on every
    :meth:`update` / :meth:`check`, True raises :class:`Cancelled`.
    """

    def __init__(self, report=None, cancelled=None, interval=0.1, clock=time.monotonic):
        self._report = report
        self._cancelled = cancelled
        self._interval = float(interval)
        self._clock = clock
        self._last = None
        self._start, self._stop = 0.0, 1.0
        self._root = self
        self.fraction = 0.0

    def span(self, start, stop):
        """A child whose [0, 1] is this progress's [start, stop]."""
        child = Progress.__new__(Progress)
        child.__dict__.update(self.__dict__)
        a, b = self._start, self._stop
        child._start, child._stop = a + (b - a) * float(start), a + (b - a) * float(stop)
        child._root = self._root
        return child

    def check(self):
        """Raise :class:`Cancelled` if the user asked to stop."""
        root = self._root
        if root._cancelled is not None and root._cancelled():
            raise Cancelled("cancelled by the user; nothing was changed")

    def update(self, fraction, text=None):
        """Report ``fraction`` of this (sub-)computation; may raise :class:`Cancelled`."""
        self.check()
        root = self._root
        if root._report is None:
            return
        f = self._start + (self._stop - self._start) * min(max(float(fraction), 0.0), 1.0)
        root.fraction = max(root.fraction, f)
        now = root._clock()
        final = root.fraction >= 1.0
        if final or root._last is None or now - root._last >= root._interval:
            root._last = now
            root._report(root.fraction, text)

    def done(self, text=None):
        """Report the end of this (sub-)computation."""
        self.update(1.0, text)


#: the progress of a caller that wants none (never reports, never cancels)
NO_PROGRESS = Progress()


def as_progress(progress):
    """``progress`` itself, or :data:`NO_PROGRESS` for None."""
    return NO_PROGRESS if progress is None else progress
