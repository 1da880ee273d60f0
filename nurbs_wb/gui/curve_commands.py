"""Commands for interpolated curves: create one from the selection (or a file), and
show its data parameters as a table.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import (OPEN_DIALOGS, Command, ask_open_file, create_and_edit,
                                      report_error, selection_links, selection_or_file)

FILE_FILTER = "Points files (*.csv *.txt *.xyz *.asc *.dat);;All files (*)"
_open_dialogs = OPEN_DIALOGS  # keep non-modal dialogs alive (report_error's too)

#: ``PropertyLinkSubList`` value of the selection (whole objects, picked vertices/edges)
links_from_selection = selection_links


def points_from_selection():
    """(N, 3) data points of the current selection (global coordinates, pick order)."""
    from nurbs_wb.fc.points import points_from_links
    return points_from_links(links_from_selection())


def sketch_in_edit_mode(links):
    """The linked sketch that is open in edit mode with sub-elements picked, or None.

    Inside Sketcher edit mode ``EdgeN``/``VertexN`` number the sketch's geometry and its
    vertex list (``getGeoVertexIndex(N - 1)``), not the elements of its Shape, so such
    picks would name the wrong points.
    """
    import FreeCADGui
    gdoc = FreeCADGui.ActiveDocument
    vp = gdoc.getInEdit() if gdoc is not None else None
    sketch = getattr(vp, "Object", None)
    if sketch is None or not sketch.isDerivedFrom("Sketcher::SketchObject"):
        return None
    for obj, subs in links or []:
        if obj.Name == sketch.Name and subs:
            return sketch
    return None


def ask_points_file():
    """Path chosen in a file dialog, or '' if cancelled."""
    return ask_open_file("Points file to interpolate", FILE_FILTER)


class InterpolateCurveCommand(Command):
    """Interpolated curve from the selected sketch / vertices / Points object / wire,
    or from a points file when nothing is selected."""

    name = "NurbsWB_InterpolateCurve"
    menu = "Interpolate curve"
    tip = ("B-spline through the selected sketch, vertices, Points object or wire (or a "
           "CSV/TXT/XYZ file if nothing is selected), with the thesis's parameterisation, "
           "magnitude and knot methods")
    ask_file = staticmethod(ask_points_file)   # replaceable in tests
    last_panel = None                          # the task panel of the last run
    options = {}                               # factory options of new curves (strict=...)

    def Activated(self):
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        from nurbs_wb.gui.curve_taskpanel import CurveTaskPanel
        doc = FreeCAD.ActiveDocument
        self.last_panel = None
        chosen = selection_or_file(self.ask_file, self.menu)
        if chosen is None:
            return None
        links, path = chosen
        sketch = sketch_in_edit_mode(links)
        if sketch is not None:
            report_error("%s is open in edit mode, where EdgeN/VertexN number the sketch's "
                         "geometry, not its shape: close the sketch and pick the vertices in "
                         "the 3D view, or select the whole sketch" % sketch.Label, self.menu)
            return None
        obj, self.last_panel = create_and_edit(doc, self.menu, lambda: make_interpolated_curve(
            source=links, file=path, doc=doc, draft=True, **self.options), CurveTaskPanel)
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


class ShowParametersCommand(Command):
    """Table of the data parameters (and magnitudes, cross-check) of a curve."""

    name = "NurbsWB_ShowParameters"
    menu = "Show data parameters"
    tip = ("Table of the data points, their parameters s_k, the end magnitudes and the OCC "
           "cross-check of the selected curve")
    needs_selection = True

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
