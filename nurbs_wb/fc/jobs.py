"""Long computations with progress and cancel, in FreeCAD (docs/design.md#progress).

:func:`run_job` is the one way the workbench runs work that can take long:
``run_job(work, title)`` calls ``work(progress)`` with a
:class:`~nurbs_wb.core.progress.Progress` and returns its result.  What shows the progress
is the *presenter*: headless, :class:`ConsolePresenter` (FreeCAD's progress indicator, and a
line in the report view for jobs longer than :data:`LONG`); with the GUI up,
``nurbs_wb.gui.progress`` installs one with a status-bar message and a cancellable progress
dialog that appears after :data:`LONG` seconds (:func:`set_presenter`; tests install one
that simulates a cancel).  A cancel raises :class:`~nurbs_wb.errors.Cancelled` from the next
``progress.update`` inside ``work``; :func:`run_job` lets it propagate, and the caller leaves
the document as it was (see :meth:`nurbs_wb.features.base.FeatureProxy.execute`).

``work`` marked ``threadsafe=True`` only computes on plain arrays (the core): a GUI
presenter may run it in a worker thread and keep the GUI responsive; everything that reads
or writes the document stays outside ``work``, on the main thread.

:func:`busy` is True while a job runs, so that timers firing during the job (debounced
previews, checks run after a recompute) wait instead of recomputing re-entrantly.
"""
import time

import FreeCAD

from nurbs_wb.core.progress import Progress
from nurbs_wb.errors import Cancelled  # noqa: F401 (re-exported for callers)

#: seconds after which a job is shown as long (dialog, report-view line)
LONG = 0.5

_STATE = {"presenter": None, "depth": 0}    # the installed presenter, jobs running


class ConsolePresenter:
    """Headless: FreeCAD's ``Base.ProgressIndicator`` (percent steps) and, for a long job,
    one line in the report view; never cancels."""

    def begin(self, title):
        self.title, self.start, self.steps = title, time.monotonic(), 0
        self.indicator = None
        try:
            self.indicator = FreeCAD.Base.ProgressIndicator()
            self.indicator.start(title, 100)
        except Exception:       # no sequencer in this FreeCAD: report-view line only
            self.indicator = None

    def report(self, fraction, text):
        target = int(100 * fraction)
        while self.indicator is not None and self.steps < target:
            self.indicator.next()
            self.steps += 1

    def cancelled(self):
        return False

    def end(self, ok):
        if self.indicator is not None:
            self.indicator.stop()
        elapsed = time.monotonic() - self.start
        if elapsed >= LONG:
            FreeCAD.Console.PrintMessage("%s: %s in %.1f s\n" % (
                self.title, "done" if ok else "stopped", elapsed))

    def run(self, work, progress, threadsafe):
        return work(progress)


def set_presenter(presenter):
    """Install ``presenter`` (``begin(title)``, ``report(fraction, text)``,
    ``cancelled()``, ``end(ok)``, ``run(work, progress, threadsafe)``); None restores the
    default.  Returns the previous one."""
    old = _STATE["presenter"]
    _STATE["presenter"] = presenter
    return old


def presenter():
    """The presenter in use (:class:`ConsolePresenter` unless one was installed)."""
    if _STATE["presenter"] is None:
        _STATE["presenter"] = ConsolePresenter()
    return _STATE["presenter"]


def busy():
    """True while :func:`run_job` runs (nested jobs included)."""
    return _STATE["depth"] > 0


def run_job(work, title, threadsafe=False):
    """``work(progress)`` with progress shown and cancel offered by the presenter; returns
    its result.  A nested call (a job inside a job) reports into the running one's
    progress instead of opening a second display.  Raises
    :class:`~nurbs_wb.errors.Cancelled` when the user stops it."""
    shown = presenter()
    if busy():          # inside another job: its display; cancel still works
        return work(Progress(cancelled=shown.cancelled))
    _STATE["depth"] += 1
    progress = Progress(report=shown.report, cancelled=shown.cancelled)
    ok = False
    shown.begin(title)
    try:
        result = shown.run(work, progress, threadsafe)
        progress.done()
        ok = True
        return result
    finally:
        _STATE["depth"] -= 1
        shown.end(ok)
