"""GUI: long jobs show a progress dialog, keep the GUI responsive (worker thread) and can be
cancelled from the dialog; a cancelled edit in a task panel restores the property."""
import threading
import time

import FreeCAD
import Part

import guihelpers

V = FreeCAD.Vector


def _slow_work(seconds, seen):
    """A pure job: ``seconds`` of short sleeps, reporting its progress."""
    def work(progress):
        seen["thread"] = threading.current_thread() is not threading.main_thread()
        start = time.monotonic()
        while time.monotonic() - start < seconds:
            time.sleep(0.01)
            progress.update((time.monotonic() - start) / seconds, "working")
        return 42
    return work


class ProgressGui(guihelpers.GuiTestCase):

    document_name = "ProgressGui"

    def _ticker(self):
        from PySide import QtCore
        ticks = []
        timer = QtCore.QTimer()
        timer.timeout.connect(lambda: ticks.append(time.monotonic()))
        timer.start(20)
        return timer, ticks

    def test_threaded_job_keeps_the_gui_alive_and_shows_a_dialog(self):
        from nurbs_wb.fc import jobs
        from nurbs_wb.gui.progress import DialogPresenter
        self.assertIsInstance(jobs.presenter(), DialogPresenter)
        seen, dialogs = {}, []
        timer, ticks = self._ticker()

        def watch():                      # runs in the GUI during the job
            if jobs.presenter().dialog is not None:
                dialogs.append(jobs.presenter().dialog.labelText())
        timer.timeout.connect(watch)
        t0 = time.monotonic()
        self.assertEqual(jobs.run_job(_slow_work(1.2, seen), "Slow job", threadsafe=True), 42)
        elapsed = time.monotonic() - t0
        timer.stop()
        self.assertTrue(seen["thread"])
        self.assertLess(elapsed, 10.0)
        during = [t for t in ticks if t0 <= t <= t0 + elapsed]
        self.assertGreater(len(during), 15)                 # events ran during the job
        self.assertTrue(dialogs and dialogs[-1].startswith("Slow job"))
        self.assertIsNone(jobs.presenter().dialog)          # closed at the end
        self.assertFalse(jobs.busy())

    def test_cancel_in_the_dialog_stops_the_job(self):
        from PySide import QtCore, QtGui
        from nurbs_wb.errors import Cancelled
        from nurbs_wb.fc import jobs

        def press_cancel():               # click the dialog's Cancel button
            dialog = jobs.presenter().dialog
            buttons = dialog.findChildren(QtGui.QPushButton) if dialog is not None else []
            if buttons:
                buttons[0].click()
            else:
                QtCore.QTimer.singleShot(50, press_cancel)
        QtCore.QTimer.singleShot(700, press_cancel)
        with self.assertRaises(Cancelled):
            jobs.run_job(_slow_work(20.0, {}), "Cancel me", threadsafe=True)
        self.assertFalse(jobs.busy())

    def test_cancelled_panel_edit_restores_the_property(self):
        from PySide import QtCore
        from nurbs_wb.fc import jobs
        from nurbs_wb.features.resampled_curve import make_resampled_curve
        from nurbs_wb.gui.spacing_taskpanel import ResampleTaskPanel
        b = Part.BSplineCurve()
        b.buildFromPoles([V(0, 0, 0), V(18, 24, 0), V(36, -10, 0), V(54, 26, 0), V(70, 4, 0)])
        edge = self.doc.addObject("Part::Feature", "Edge5")
        edge.Shape = b.toShape()
        self.doc.recompute()
        obj = make_resampled_curve(edge, doc=self.doc, spacing="distance", count=8)
        guihelpers.process_events()
        poles = obj.Shape.Edges[0].Curve.getPoles()
        panel = ResampleTaskPanel(obj)
        presenter = jobs.presenter()
        original = presenter.cancelled
        presenter.cancelled = lambda: True          # the user pressed Cancel at once
        try:
            panel.set_property("CountMode", "tolerance")
            panel.flush_preview()
        finally:
            presenter.cancelled = original
        self.assertEqual(obj.CountMode, "fixed")
        self.assertEqual(panel.combos["CountMode"].currentText(), "fixed")
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(obj.Shape.Edges[0].Curve.getPoles(), poles)
        panel.reject()
        guihelpers.process_events()
        QtCore.QCoreApplication.processEvents()

    def test_large_objects_start_with_their_overlays_hidden(self):
        import numpy as np
        import nurbs_wb as nw
        from nurbs_wb.gui.vp_base import OVERLAY_LIMIT
        t = np.linspace(0, 6 * np.pi, OVERLAY_LIMIT + 1)
        big = nw.make_interpolated_curve(points=[V(np.cos(a), np.sin(a), 0.1 * a) for a in t],
                                         doc=self.doc)
        small = nw.make_interpolated_curve(points=[V(0, 0, 0), V(1, 2, 0), V(3, 1, 1), V(4, 3, 0)],
                                           doc=self.doc)
        guihelpers.process_events()
        self.assertFalse(big.ViewObject.ShowDataPoints or big.ViewObject.ShowControlPolygon)
        self.assertTrue(big.ViewObject.ShowHandles)
        self.assertTrue(small.ViewObject.ShowDataPoints and small.ViewObject.ShowControlPolygon)
