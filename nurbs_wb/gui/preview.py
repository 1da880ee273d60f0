"""Task-panel previews off the keystroke path (docs/design.md#preview).

A panel edit sets its property at once (cheap: the panel reads it back) and asks its
:class:`Preview` for a recompute; the preview runs from a Qt timer, after the edits have
paused for a delay that follows the cost of the last preview (none while previews are
cheap, up to :data:`MAX_DELAY_MS` when they are not), so a burst of edits costs one
recompute.  An edit made while a preview runs (its progress dialog keeps the GUI alive)
waits for it, and the next preview takes the newest values only: older previews are
dropped.  The summary is refreshed after each preview and when a check queued by the
recompute (:mod:`nurbs_wb.features.deferred`) has finished.  Widgets follow the
properties afterwards (a cancelled recompute sets its inputs back).
"""
import time
import weakref

from nurbs_wb.features import deferred
from nurbs_wb.fc import jobs

#: a preview cheaper than this (seconds) runs on the next pass of the event loop
FAST = 0.05
#: longest wait for the edits to pause (milliseconds)
MAX_DELAY_MS = 400

_OPEN = weakref.WeakSet()          # previews of open panels


def pending():
    """True while an open panel has a preview to run."""
    return any(p.wanted for p in _OPEN)


class Preview:
    """The debounced recompute of one panel's object (see the module docstring).

    ``panel`` provides ``obj``, ``update_info()`` and ``sync_widgets()``.
    """

    def __init__(self, panel):
        from PySide import QtCore
        self.panel = weakref.proxy(panel)
        self.obj = panel.obj
        self.wanted, self.running, self.cost = False, False, 0.0
        self.timer = QtCore.QTimer()
        self.timer.setSingleShot(True)
        self.timer.timeout.connect(self.run)
        _OPEN.add(self)
        deferred.add_listener(self._checked)

    def delay_ms(self):
        """How long the edits must pause before the next preview."""
        return 0 if self.cost < FAST else int(min(MAX_DELAY_MS, 1000 * self.cost))

    def request(self):
        """An edit: preview once the edits pause."""
        self.wanted = True
        if not self.running:
            self.timer.start(self.delay_ms())

    def run(self):
        """Recompute the object once for all the edits so far, refresh the panel."""
        if not self.wanted:
            return
        if self.running or jobs.busy():     # inside another job: later
            self.timer.start(100)
            return
        from nurbs_wb.gui.command_base import busy_cursor
        self.wanted, self.running = False, True
        t0 = time.perf_counter()
        try:
            if "Touched" in self.obj.State:
                with busy_cursor():
                    self.obj.recompute()
            self.panel.sync_widgets()
            self.panel.update_info()
        except (ReferenceError, RuntimeError):   # the panel or its widgets are gone
            self.close()
            return
        finally:
            self.running = False
            self.cost = time.perf_counter() - t0
        if self.wanted:                     # edits made meanwhile: their newest values
            self.timer.start(self.delay_ms())

    def flush(self):
        """Run a wanted preview now (OK, scripts)."""
        self.timer.stop()
        if self.wanted:
            self.run()

    def close(self):
        """The panel closes: nothing more to preview."""
        self.timer.stop()
        self.wanted = False
        _OPEN.discard(self)
        deferred.remove_listener(self._checked)

    def _checked(self, obj):
        """A check queued by a recompute finished: show its values."""
        try:
            if (obj.Document.Name, obj.Name) == (self.obj.Document.Name, self.obj.Name):
                self.panel.update_summary()      # the text only: the widgets are the user's
        except (ReferenceError, RuntimeError):
            self.close()
