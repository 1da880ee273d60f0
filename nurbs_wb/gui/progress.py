"""Progress and cancel in the GUI, and the idle-time scheduler (docs/design.md#progress).

Installed by :func:`install` (the workbench's set-up and every view provider call it):
:class:`DialogPresenter` shows every
:func:`nurbs_wb.fc.jobs.run_job` in the status bar and, once it has taken
:data:`nurbs_wb.fc.jobs.LONG` seconds, in an application-modal progress dialog with
*Cancel*.  Pure core work (``threadsafe=True``) runs in a worker thread while the main
thread keeps the GUI alive (after :data:`QUICK_S`, an event loop polled every
:data:`POLL_MS`); other work runs on
the main thread and its progress reports process the events.  :func:`schedule` runs a
callback when FreeCAD is idle (zero-delay Qt timer): the checks done after a recompute
(:mod:`nurbs_wb.features.deferred`).
"""
import threading
import time

from nurbs_wb.fc import jobs
from nurbs_wb.features import deferred

#: milliseconds between two looks at a worker thread
POLL_MS = 40
#: seconds a worker thread is waited for before the event loop runs (short jobs finish
#: without the loop's polling delay)
QUICK_S = 0.05


def _main_window():
    import FreeCADGui
    return FreeCADGui.getMainWindow()


class DialogPresenter:
    """Status bar + cancellable progress dialog (see the module docstring)."""

    def begin(self, title):
        self.title, self.start = title, time.monotonic()
        self.fraction, self.text, self.stop = 0.0, "", False
        self.dialog = None
        self._status(title + " ...")

    # -- called by the job (from the worker thread too: only plain fields here) ------------
    def report(self, fraction, text):
        self.fraction, self.text = float(fraction), text or ""
        if threading.current_thread() is threading.main_thread():
            self.refresh()

    def cancelled(self):
        return self.stop

    # -- main thread ---------------------------------------------------------------------
    def refresh(self):
        """Show the progress (the dialog once the job is long) and process the events."""
        from PySide import QtCore, QtGui
        if self.dialog is None and time.monotonic() - self.start >= jobs.LONG:
            self.dialog = QtGui.QProgressDialog(self.title, "Cancel", 0, 1000, _main_window())
            self.dialog.setWindowTitle("NURBS workbench")
            self.dialog.setWindowModality(QtCore.Qt.ApplicationModal)
            self.dialog.setMinimumDuration(0)
            self.dialog.canceled.connect(self._cancel)
            self.dialog.show()
        if self.dialog is not None:
            if self.dialog.wasCanceled() and not self.stop:
                self._cancel()
            label = self.title + ("\n" + self.text if self.text else "")
            if self.dialog.labelText() != label:
                self.dialog.setLabelText(label)
            self.dialog.setValue(int(1000 * min(max(self.fraction, 0.0), 0.999)))
        QtGui.QApplication.processEvents()

    def _cancel(self):
        self.stop = True
        self._status(self.title + ": stopping ...")

    def run(self, work, progress, threadsafe):
        if not threadsafe:
            return work(progress)
        out = {}

        def target():
            try:
                out["result"] = work(progress)
            except BaseException as exc:      # handed to the main thread
                out["error"] = exc
        worker = threading.Thread(target=target, name="nurbs_wb job", daemon=True)
        worker.start()
        worker.join(QUICK_S)            # a short job ends here, without an event loop
        if worker.is_alive():
            self._wait(worker)
        worker.join()
        if "error" in out:
            raise out["error"]
        return out["result"]

    def _wait(self, worker):
        """Keep the GUI alive (progress, Cancel) until ``worker`` has finished."""
        from PySide import QtCore
        loop = QtCore.QEventLoop()
        timer = QtCore.QTimer()
        timer.setInterval(POLL_MS)

        def poll():
            if not worker.is_alive():
                loop.quit()
            else:
                self.refresh()
        timer.timeout.connect(poll)
        timer.start()
        if worker.is_alive():
            loop.exec_()
        timer.stop()

    def end(self, ok):
        if self.dialog is not None:
            self.dialog.close()
            self.dialog.deleteLater()
            self.dialog = None
        elapsed = time.monotonic() - self.start
        self._status("%s: %s (%.1f s)" % (self.title, "done" if ok else "stopped", elapsed)
                     if elapsed >= jobs.LONG else "", 4000)

    def _status(self, text, timeout=0):
        try:
            _main_window().statusBar().showMessage(text, timeout)
        except Exception:       # no main window (closing): nothing to show
            pass


def schedule(callback, delay=0):
    """Call ``callback()`` from the Qt event loop after ``delay`` milliseconds."""
    from PySide import QtCore
    QtCore.QTimer.singleShot(int(delay), callback)


def install():
    """With the GUI up: show the jobs in the GUI and run the deferred checks when idle
    (idempotent)."""
    import FreeCAD
    if not FreeCAD.GuiUp:
        return
    if not isinstance(jobs.presenter(), DialogPresenter):
        jobs.set_presenter(DialogPresenter())
    deferred.set_scheduler(schedule)
