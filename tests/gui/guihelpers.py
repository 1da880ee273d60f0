"""Helpers shared by the GUI tests (run inside FreeCAD under Xvfb)."""
import os

import nurbs_wb


def out_dir(*parts):
    """Artefact folder (``$NURBS_WB_OUT`` or ``<repo>/out``), created on demand."""
    base = os.environ.get("NURBS_WB_OUT") or os.path.join(nurbs_wb.ROOT_DIR, "out")
    path = os.path.join(base, *parts)
    os.makedirs(path, exist_ok=True)
    return path


def activate_workbench():
    """Activate the NURBS workbench (runs Initialize the first time)."""
    import FreeCADGui
    FreeCADGui.activateWorkbench("NurbsWorkbench")
    return FreeCADGui.activeWorkbench()


def process_events(timeout=60.0):
    """Process the GUI events until no task-panel preview and no check queued after a
    recompute is left (they run from Qt timers)."""
    import time
    from PySide import QtGui
    from nurbs_wb.features import deferred
    from nurbs_wb.gui import preview
    QtGui.QApplication.processEvents()
    end = time.monotonic() + timeout
    while (preview.pending() or deferred.has_pending()) and time.monotonic() < end:
        time.sleep(0.002)
        QtGui.QApplication.processEvents()


def save_screenshot(name, width=800, height=600):
    """Fit the active 3D view and save it as ``out/screenshots/<name>``; returns the path."""
    import FreeCADGui
    view = FreeCADGui.ActiveDocument.ActiveView
    view.viewIsometric()
    view.fitAll()
    process_events()
    path = os.path.join(out_dir("screenshots"), name)
    view.saveImage(path, width, height, "White")
    return path


def close_message_boxes():
    """Close message boxes that earlier steps left open (non-blocking error boxes)."""
    from PySide import QtGui
    closed = 0
    for widget in QtGui.QApplication.topLevelWidgets():
        if isinstance(widget, QtGui.QMessageBox) and widget.isVisible():
            widget.close()
            closed += 1
    process_events()
    return closed


class GuiTestCase(__import__("unittest").TestCase):
    """A test with the workbench active, a fresh document ``self.doc`` and an empty selection.

    ``command_module`` (e.g. ``"nurbs_wb.gui.curve_commands"``) puts that module's
    ``COMMANDS`` in ``self.commands``.  ``tearDown`` closes any task dialog and message box
    left open, clears the selection and closes the document.
    """

    document_name = "GuiTest"
    command_module = None

    def setUp(self):
        import importlib
        import FreeCAD
        import FreeCADGui
        activate_workbench()
        if self.command_module:
            self.commands = importlib.import_module(self.command_module).COMMANDS
        self.doc = FreeCAD.newDocument(self.document_name)
        FreeCADGui.Selection.clearSelection()

    def run_command_panel(self, name):
        """Run the (active) command ``name`` as the toolbar does; returns its task panel."""
        import FreeCADGui
        cmd = self.commands[name]
        self.assertTrue(cmd.IsActive())
        FreeCADGui.runCommand(name)
        process_events()
        self.assertIsNotNone(cmd.last_panel)
        return cmd.last_panel

    def undo_redo(self, name):
        """One undo step removes the object ``name``, redo brings it back: returns it."""
        self.doc.undo()
        self.doc.recompute()
        self.assertIsNone(self.doc.getObject(name))
        self.doc.redo()
        self.doc.recompute()
        obj = self.doc.getObject(name)
        self.assertIsNotNone(obj)
        return obj

    def save_and_reopen(self, name, file_name="reopened.FCStd"):
        """Save ``self.doc`` in a temporary folder, close it and open it again: returns the
        restored object ``name``."""
        import os
        import tempfile
        import FreeCAD
        path = os.path.join(tempfile.mkdtemp(), file_name)
        self.doc.saveAs(path)
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.openDocument(path)
        return self.doc.getObject(name)

    def tearDown(self):
        import FreeCAD
        import FreeCADGui
        if FreeCADGui.Control.activeDialog():
            FreeCADGui.Control.closeDialog()
        close_message_boxes()
        FreeCADGui.Selection.clearSelection()
        FreeCAD.closeDocument(self.doc.Name)


class expected_errors:
    """Mute FreeCAD's console error channel while a test feeds deliberately bad input.

    FreeCAD prints a Python traceback for every exception raised in a feature's
    ``execute`` (that is how an object is marked invalid); the GUI level fails on any
    Traceback in FreeCAD's output, so the tests that provoke such errors on purpose mute
    the channel around that step only.  Returns the number of observers muted.
    """

    OBSERVERS = ("Console", "Report", "ReportOutput")

    def __enter__(self):
        import FreeCAD
        self.muted = []
        for name in self.OBSERVERS:
            try:
                if FreeCAD.Console.GetStatus(name, "Err"):
                    FreeCAD.Console.SetStatus(name, "Err", False)
                    self.muted.append(name)
            except Exception:   # observer not present in this FreeCAD
                pass
        return len(self.muted)

    def __exit__(self, *exc):
        import FreeCAD
        for name in self.muted:
            FreeCAD.Console.SetStatus(name, "Err", True)
        return False
