"""Commands for interpolated curves: create one from the selection (or a file), and
show its data parameters as a table.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import (OPEN_DIALOGS, Command, ask_open_file, create_and_edit,
                                      create_by_factory, report_error, selection_links,
                                      selection_or_file)
from nurbs_wb.gui.translation import tr

FILE_FILTER = "Points files (*.csv *.txt *.xyz);;All files (*)"   # as File > Import offers them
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


def chosen_points_source(ask_file, title):
    """``(links, path)`` of the points to use: the selection, or a file chosen with
    ``ask_file()`` when nothing is selected; None (reported) for a cancelled dialog, an
    unusable selection or picks inside a sketch in edit mode."""
    chosen = selection_or_file(ask_file, title)
    if chosen is None:
        return None
    links, path = chosen
    sketch = sketch_in_edit_mode(links)
    if sketch is not None:
        report_error(tr("%s is open in edit mode, where EdgeN/VertexN number the sketch's "
                        "geometry, not its shape: close the sketch and pick the vertices in "
                        "the 3D view, or select the whole sketch") % sketch.Label, title)
        return None
    return links, path


def ask_points_file():
    """Path chosen in a file dialog, or '' if cancelled."""
    return ask_open_file("Points file to interpolate", FILE_FILTER)


class InterpolateCurveCommand(Command):
    """Interpolated curve from the selected sketch / vertices / Points object / wire,
    or from a points file when nothing is selected."""

    name = "NurbsWB_InterpolateCurve"
    menu = "Interpolate curve"
    tip = ("B-spline through the selected sketch, vertices, Points object or wire (or a "
           "CSV/TXT/XYZ file if nothing is selected), with the chosen parameterisation, "
           "magnitude and knot methods")
    ask_file = staticmethod(ask_points_file)   # replaceable in tests
    last_panel = None                          # the task panel of the last run
    options = {}                               # factory options of new curves (strict=...)

    def Activated(self):
        from nurbs_wb.gui.curve_taskpanel import CurveTaskPanel
        return create_from_points(self, "make_interpolated_curve", CurveTaskPanel,
                                  lambda _links, _path: dict(self.options))


def create_from_points(command, function, panel_class, options):
    """What a command making a curve or a surface from points does: the selection (or,
    with nothing selected, a file asked with ``command.ask_file``) as the source of
    ``nurbs_wb.<function>``, made as a draft in one transaction and handed to
    ``panel_class`` (:func:`~nurbs_wb.gui.command_base.create_and_edit`).  ``options(links,
    path)`` gives the factory's options.  Sets ``command.last_panel``; returns the object or
    None (cancelled, refused, reported)."""
    doc = FreeCAD.ActiveDocument
    command.last_panel = None
    chosen = chosen_points_source(command.ask_file, command.menu)
    if chosen is None:
        return None
    links, path = chosen
    keywords = options(links, path)
    obj, command.last_panel = create_and_edit(doc, command.menu, lambda: create_by_factory(
        function, links, file=path, draft=True, **keywords), panel_class)
    return obj


def selected_curves():
    """The selected objects that have a curve (an edge), in selection order."""
    import FreeCADGui
    return [o for o in FreeCADGui.Selection.getSelection()
            if getattr(o, "Shape", None) is not None and not o.Shape.isNull()
            and o.Shape.Edges]


def parameter_rows(obj):
    """``(rows [(s_k, x, y, z)], note)`` of a curve object: its data points and their
    parameters (interpolated, least-squares and resampled curves; a closed curve has the
    return to the first point as its last row), else -- a curve without data points -- its
    B-spline form at its distinct knots, normalised to [0, 1] (``note`` says which).
    :class:`InputError` for an object with several edges."""
    from nurbs_wb.errors import InputError
    params = list(getattr(obj, "DataParameters", []) or [])
    pts = list(getattr(obj, "DataPoints", []) or getattr(obj, "Points", []) or [])
    if params and pts:
        rows = [(float(s), p.x, p.y, p.z)
                for s, p in zip(params, (pts[k % len(pts)] for k in range(len(params))))]
        return rows, "data points and their parameters"
    edges = obj.Shape.Edges
    if len(edges) != 1:
        raise InputError("%s has %d edges and no data points: select a curve object"
                         % (obj.Label, len(edges)))
    from nurbs_wb.fc.edge_analysis import part_bspline
    bs = part_bspline(edges[0])
    knots = list(bs.getKnots())
    lo, hi = knots[0], knots[-1]
    rows = []
    for u in knots:
        p = bs.value(u)
        rows.append(((u - lo) / (hi - lo) if hi > lo else 0.0, p.x, p.y, p.z))
    return rows, "no data points: the curve's knots (normalised) and the points there"


def parameters_info(obj):
    """The text under the table: the panel's summary of an interpolated curve, else the
    object's own summary and warnings."""
    from nurbs_wb.features.interpolated_curve import is_interpolated_curve
    if is_interpolated_curve(obj):
        from nurbs_wb.gui.curve_taskpanel import summary_text
        return "\n".join(line for line in summary_text(obj).split("\n")
                         if not line.startswith("Parameters:"))
    lines = [str(getattr(obj, "Summary", "") or "")]
    lines += ["Warning: %s" % w for w in getattr(obj, "Warnings", []) or []]
    return "\n".join(line for line in lines if line)


class ShowParametersCommand(Command):
    """Table of the data parameters (and magnitudes, cross-check) of a curve."""

    name = "NurbsWB_ShowParameters"
    menu = "Show data parameters"
    tip = ("Table of the data points of the selected curve and their parameters s_k, counted "
           "from 1 (curves without data points: the points at the knots), with the end "
           "magnitudes and the OCC cross-check of interpolated curves")
    needs_selection = True

    def Activated(self):
        from nurbs_wb.errors import NurbsError
        curves = selected_curves()
        if not curves:
            report_error(tr("select a curve first (an interpolated, least-squares or resampled "
                            "curve, or any object with one edge)"), self.menu)
            return None
        dialogs = []
        for obj in curves:
            try:
                dialogs.append(self.show_table(obj))
            except NurbsError as exc:
                report_error(str(exc), self.menu)
        return dialogs

    @staticmethod
    def show_table(obj):
        """A non-modal dialog with the parameter table; returns it."""
        from PySide import QtCore, QtGui
        import FreeCADGui
        rows, note = parameter_rows(obj)
        dlg = QtGui.QDialog(FreeCADGui.getMainWindow())
        dlg.setWindowTitle(tr("Data parameters: %s") % obj.Label)
        layout = QtGui.QVBoxLayout(dlg)
        layout.addWidget(QtGui.QLabel("%s (%s)" % (obj.Label, note)))
        table = QtGui.QTableWidget(len(rows), 4, dlg)
        table.setHorizontalHeaderLabels(["s_k", "x", "y", "z"])
        table.setVerticalHeaderLabels([str(k + 1) for k in range(len(rows))])  # k from 1
        for r, row in enumerate(rows):
            for c, value in enumerate(row):
                item = QtGui.QTableWidgetItem("%.10g" % value)
                item.setFlags(item.flags() & ~QtCore.Qt.ItemIsEditable)
                table.setItem(r, c, item)
        table.resizeColumnsToContents()
        layout.addWidget(table)
        info = QtGui.QLabel(parameters_info(obj))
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
