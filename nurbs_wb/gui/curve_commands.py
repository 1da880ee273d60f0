"""Commands for interpolated curves: create one from the selection (or a file), and
show its data parameters as a table.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

import nurbs_wb
from nurbs_wb.errors import NurbsError

FILE_FILTER = "Points files (*.csv *.txt *.xyz *.asc *.dat);;All files (*)"
_open_dialogs = []  # keep non-modal dialogs alive


def links_from_selection():
    """``PropertyLinkSubList`` value of the current selection, in selection order.

    Whole objects (sketch, Points object, wire) give ``(obj, "")``; picked vertices
    or edges give ``(obj, ("Vertex3", "Vertex1", ...))`` in pick order.  FreeCAD groups
    the sub-elements of one object together (its selection API reports per object).
    """
    import FreeCADGui
    links = []
    for sel in FreeCADGui.Selection.getSelectionEx():
        subs = [s for s in sel.SubElementNames if s.startswith(("Vertex", "Edge"))]
        links.append((sel.Object, subs if subs else ""))
    return links


def points_from_selection():
    """(N, 3) data points of the current selection (global coordinates, pick order)."""
    from nurbs_wb.fc.points import points_from_links
    return points_from_links(links_from_selection())


def report_error(message, title="NURBS workbench"):
    """Report view + a non-modal message box (never blocks a script or a test)."""
    FreeCAD.Console.PrintError("%s: %s\n" % (title, message))
    if FreeCAD.GuiUp:
        from PySide import QtGui
        import FreeCADGui
        box = QtGui.QMessageBox(QtGui.QMessageBox.Warning, title, str(message),
                                QtGui.QMessageBox.Ok, FreeCADGui.getMainWindow())
        box.setModal(False)
        box.show()
        _open_dialogs.append(box)


def ask_points_file():
    """Path chosen in a file dialog, or '' if cancelled."""
    from PySide import QtGui
    import FreeCADGui
    result = QtGui.QFileDialog.getOpenFileName(FreeCADGui.getMainWindow(),
                                               "Points file to interpolate", "", FILE_FILTER)
    return result[0] if isinstance(result, tuple) else result


class InterpolateCurveCommand:
    """Interpolated curve from the selected sketch / vertices / Points object / wire,
    or from a points file when nothing is selected."""

    ask_file = staticmethod(ask_points_file)   # replaceable in tests
    last_panel = None                          # the task panel of the last run

    def GetResources(self):
        return {"Pixmap": nurbs_wb.icon_path("NurbsWB_InterpolateCurve"),
                "MenuText": "Interpolate curve",
                "ToolTip": "B-spline through the selected sketch, vertices, Points object or "
                           "wire (or a CSV/TXT/XYZ file if nothing is selected), with the "
                           "thesis's parameterisation, magnitude and knot methods"}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None

    def Activated(self):
        import FreeCADGui
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        from nurbs_wb.gui.curve_taskpanel import CurveTaskPanel
        doc = FreeCAD.ActiveDocument
        self.last_panel = None
        links = links_from_selection()
        path = None
        if not links:
            path = self.ask_file()
            if not path:
                return None
        doc.openTransaction("Interpolate curve")
        try:
            obj = make_interpolated_curve(source=links or None, file=path, doc=doc)
            doc.recompute()
        except NurbsError as exc:
            doc.abortTransaction()
            report_error(str(exc), "Interpolate curve")
            return None
        except Exception:
            doc.abortTransaction()
            raise
        FreeCADGui.Selection.clearSelection()
        if FreeCADGui.Control.activeDialog():
            doc.commitTransaction()      # another task panel is open: no live editing
            return obj
        self.last_panel = CurveTaskPanel(obj, new=True)
        FreeCADGui.Control.showDialog(self.last_panel)
        return obj


def selected_curves():
    """Selected objects that carry data parameters (interpolated curves)."""
    import FreeCADGui
    return [o for o in FreeCADGui.Selection.getSelection()
            if "DataParameters" in o.PropertiesList and "DataPoints" in o.PropertiesList]


def parameter_rows(obj):
    """``[(k, s_k, x, y, z)]`` of an interpolated curve (closed: the return row too)."""
    pts = list(obj.DataPoints)
    rows = []
    for k, s in enumerate(obj.DataParameters):
        p = pts[k % len(pts)] if pts else FreeCAD.Vector()
        rows.append((k, float(s), p.x, p.y, p.z))
    return rows


class ShowParametersCommand:
    """Table of the data parameters (and magnitudes, cross-check) of a curve."""

    def GetResources(self):
        return {"Pixmap": nurbs_wb.icon_path("NurbsWB_ShowParameters"),
                "MenuText": "Show data parameters",
                "ToolTip": "Table of the data points, their parameters s_k, the end "
                           "magnitudes and the OCC cross-check of the selected curve"}

    def IsActive(self):
        if FreeCAD.ActiveDocument is None:
            return False
        import FreeCADGui
        return bool(FreeCADGui.Selection.getSelection())

    def Activated(self):
        curves = selected_curves()
        if not curves:
            report_error("select an interpolated curve first", "Show data parameters")
            return None
        dialogs = [self.show_table(obj) for obj in curves]
        return dialogs

    @staticmethod
    def show_table(obj):
        """A non-modal dialog with the parameter table; returns it."""
        from PySide import QtCore, QtGui
        import FreeCADGui
        from nurbs_wb.gui.curve_taskpanel import summary_text
        dlg = QtGui.QDialog(FreeCADGui.getMainWindow())
        dlg.setWindowTitle("Data parameters: %s" % obj.Label)
        layout = QtGui.QVBoxLayout(dlg)
        rows = parameter_rows(obj)
        table = QtGui.QTableWidget(len(rows), 5, dlg)
        table.setHorizontalHeaderLabels(["k", "s_k", "x", "y", "z"])
        for r, row in enumerate(rows):
            for c, value in enumerate(row):
                text = str(value) if c == 0 else "%.10g" % value
                item = QtGui.QTableWidgetItem(text)
                item.setFlags(item.flags() & ~QtCore.Qt.ItemIsEditable)
                table.setItem(r, c, item)
        table.resizeColumnsToContents()
        layout.addWidget(table)
        info = QtGui.QLabel("\n".join(line for line in summary_text(obj).split("\n")
                                      if not line.startswith("Parameters:")))
        info.setWordWrap(True)
        layout.addWidget(info)
        buttons = QtGui.QDialogButtonBox(QtGui.QDialogButtonBox.Close)
        buttons.rejected.connect(dlg.close)
        layout.addWidget(buttons)
        dlg.setModal(False)
        dlg.resize(520, 420)
        dlg.show()
        _open_dialogs.append(dlg)
        dlg.table = table
        return dlg


COMMANDS = {
    "NurbsWB_InterpolateCurve": InterpolateCurveCommand(),
    "NurbsWB_ShowParameters": ShowParametersCommand(),
}
TOOLBAR = ["NurbsWB_InterpolateCurve", "NurbsWB_ShowParameters"]
