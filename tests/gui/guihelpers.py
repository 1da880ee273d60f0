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


# -- task panels at the Combo View's width ----------------------------------------------------

#: the controls a user fills in or reads (every one must be visible and inside the pane)
FIELD_TYPES = ("QComboBox", "QAbstractSpinBox", "QCheckBox", "QLineEdit", "QPushButton",
               "QPlainTextEdit", "QTableWidget", "QLabel", "QGroupBox")


def panel_dock(form):
    """The dock widget (FreeCAD's Combo View, or the Tasks panel) showing ``form``."""
    from PySide import QtGui
    w = form
    while w is not None and not isinstance(w, QtGui.QDockWidget):
        w = w.parentWidget()
    return w


def set_dock_width(dock, width):
    """Resize ``dock`` to ``width`` px as a user dragging its edge would."""
    from PySide import QtCore
    import FreeCADGui
    mw = FreeCADGui.getMainWindow()
    for _ in range(3):
        mw.resizeDocks([dock], [int(width)], QtCore.Qt.Horizontal)
        process_events()
        if dock.width() == int(width):
            break
    return dock.width()


def _scroll_area(form):
    from PySide import QtGui
    w = form.parentWidget()
    while w is not None and not isinstance(w, QtGui.QScrollArea):
        w = w.parentWidget()
    return w


def fit_problems(form):
    """What does not fit the task pane showing ``form``: ``[text]`` naming each visible field
    cut off at the pane's right edge (or left of it), squeezed below its minimum width, and
    a horizontal overflow of the pane; empty if everything fits."""
    from PySide import QtCore, QtGui
    process_events()
    area = _scroll_area(form)
    view = area.viewport() if area is not None else panel_dock(form)
    problems = []
    kinds = tuple(getattr(QtGui, name) for name in FIELD_TYPES)
    if area is not None and area.widget() is not None:
        need = area.widget().minimumSizeHint().width()
        if need > view.width():
            widest = sorted(((w.mapTo(form, QtCore.QPoint(0, 0)).x()
                              + w.minimumSizeHint().width(), type(w).__name__,
                              (w.text() if callable(getattr(w, "text", None)) else "")[:30])
                             for w in form.findChildren(QtGui.QWidget)
                             if isinstance(w, kinds) and w.isVisible()), reverse=True)[:3]
            problems.append("the pane needs %d px, has %d (widest: %s)"
                            % (need, view.width(), widest))
    content = area.widget() if area is not None else None
    if content is not None and content.height() > view.height() and \
            area.verticalScrollBarPolicy() == QtCore.Qt.ScrollBarAlwaysOff:
        problems.append("the pane's content is %d px high, %d shown, and it cannot scroll"
                        % (content.height(), view.height()))
    for w in form.findChildren(QtGui.QWidget):
        if not isinstance(w, kinds) or not w.isVisible():
            continue
        if content is not None:           # reachable by scrolling: inside the content
            y = w.mapTo(content, QtCore.QPoint(0, 0)).y()
            if y < 0 or y + w.height() > content.height():
                problems.append("%s %r below the scrolled content: y %d..%d of %d" % (
                    type(w).__name__, w.objectName(), y, y + w.height(), content.height()))
        if isinstance(w, QtGui.QLineEdit) and isinstance(w.parentWidget(), QtGui.QAbstractSpinBox):
            continue                      # the editor inside a spin box
        x = w.mapTo(view, QtCore.QPoint(0, 0)).x()
        text = w.title() if isinstance(w, QtGui.QGroupBox) else (
            w.text() if callable(getattr(w, "text", None)) else "")
        name = "%s %r" % (type(w).__name__, text[:30])
        if x < 0 or x + w.width() > view.width():
            problems.append("%s cut off: x %d..%d of %d" % (name, x, x + w.width(), view.width()))
        elif w.width() < min(w.minimumSizeHint().width(), w.maximumWidth(), view.width()) - 1:
            # (a maximum width below the style's minimum is the panel's own choice)
            problems.append("%s squeezed to %d px (needs %d)" % (name, w.width(),
                                                                 w.minimumSizeHint().width()))
        elif isinstance(w, QtGui.QPushButton) and \
                w.fontMetrics().boundingRect(w.text()).width() + 6 > w.width():
            problems.append("%s: its text does not fit its %d px" % (name, w.width()))
    return problems


def combo_text_clipped(combo):
    """Whether ``combo``'s current text is wider than the field it is drawn in (Qt then
    cuts it off at the right edge)."""
    from PySide import QtGui
    opt = QtGui.QStyleOptionComboBox()
    combo.initStyleOption(opt)
    field = combo.style().subControlRect(QtGui.QStyle.CC_ComboBox, opt,
                                         QtGui.QStyle.SC_ComboBoxEditField, combo)
    return combo.fontMetrics().boundingRect(combo.currentText()).width() > field.width()


def dialog_buttons(form):
    """The visible buttons of the task dialog showing ``form`` (OK, Cancel, Close...)."""
    from PySide import QtGui
    dock = panel_dock(form)
    boxes = [b for b in dock.findChildren(QtGui.QDialogButtonBox) if b.isVisible()]
    return [btn for b in boxes for btn in b.buttons() if btn.isVisible()]


def save_panel_content_screenshot(form, name):
    """The whole scrolled content of the pane showing ``form`` (what scrolling reaches) as
    ``out/screenshots/<name>_full.png``; returns the path."""
    process_events()
    area = _scroll_area(form)
    widget = area.widget() if area is not None else form
    path = os.path.join(out_dir("screenshots"), name.replace(".png", "_full.png"))
    widget.grab().save(path)
    return path


def save_panel_screenshot(form, name):
    """The pane showing ``form`` as ``out/screenshots/<name>``; returns the path."""
    process_events()
    dock = panel_dock(form)
    path = os.path.join(out_dir("screenshots"), name)
    dock.grab().save(path)
    return path
