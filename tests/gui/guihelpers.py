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
    left open, clears the selection and closes the document, and fails if a Python
    traceback appeared in the Report view during the test (bad input is reported as one
    line; a traceback means a bug).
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
        self.report_start = len(report_view_text())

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
        from nurbs_wb.tempdirs import temporary_folder
        import FreeCAD
        path = os.path.join(temporary_folder("gui"), file_name)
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
        shown = tracebacks_since(self.report_start)
        self.assertFalse(shown, "a traceback in the Report view:\n" + shown)


def report_view_text():
    """The text of FreeCAD's Report view ('' if it is not there)."""
    from PySide import QtGui
    import FreeCADGui
    view = FreeCADGui.getMainWindow().findChild(QtGui.QTextEdit, "Report view")
    return view.toPlainText() if view is not None else ""


def tracebacks_since(start):
    """The Report view's text after position ``start`` if it holds a Python traceback,
    else ''."""
    text = report_view_text()[start:]
    return text if "Traceback" in text else ""


class expected_errors:
    """A block that feeds deliberately bad input: the Report view may show the error
    (one line naming the object and the problem) but never a Python traceback - checked
    on leaving the block (every :class:`GuiTestCase` checks its whole test the same way)."""

    def __enter__(self):
        self.start = len(report_view_text())
        return self

    def __exit__(self, kind, *exc):
        if kind is None:
            shown = tracebacks_since(self.start)
            assert not shown, "a traceback in the Report view:\n" + shown
        return False
