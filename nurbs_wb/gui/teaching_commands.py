"""Commands of the fundamentals (teaching) toolbar: control-polygon curve, NURBS curve,
conics, exact circle, least-squares curve, .bpt import and the Utah teapot.

Each ``Activated`` is one undo step (``openTransaction``/``commitTransaction``; aborted on
error).  Objects are built by the ``make_*`` factories of ``nurbs_wb.features``.
"""
import FreeCAD

from nurbs_wb.errors import NurbsError
from nurbs_wb.gui.command_base import (Command, ask_open_file, create_in_transaction,
                                      report_error, selection_links)

#: the course report's local-control example (docs/methods.md#control-polygon)
DEFAULT_POLYGON = [(3, 4, 0), (5, 3, 0), (7, 2, 0), (4, -5, 0), (-3, 3, 0), (1, 1, 0)]


def _run(title, build):
    """Build in one transaction (one undo step); a failure or an invalid result leaves
    nothing behind (a document opened for it is closed again) and is reported."""
    new_doc = FreeCAD.ActiveDocument is None
    doc = FreeCAD.ActiveDocument or FreeCAD.newDocument()
    result = create_in_transaction(doc, title, lambda: build(doc))
    if result is None:
        if new_doc:
            FreeCAD.closeDocument(doc.Name)
        return None
    doc.commitTransaction()
    return result


def _selected(title, prefixes):
    """The selection's links (``[]`` if nothing is selected), or None after reporting a
    selection that cannot be used."""
    try:
        return selection_links(prefixes=prefixes)
    except NurbsError as exc:
        report_error(str(exc), title)
        return None


class ControlPolygonCurveCommand(Command):
    name = "NurbsWB_ControlPolygonCurve"
    menu = "Control-polygon curve"
    tip = ("Bézier / B-spline / NURBS curve on control points: select a sketch or vertices "
           "(else the report's example polygon is used); switch CurveType to compare")

    def Activated(self):
        from nurbs_wb.features.control_polygon_curve import make_control_polygon_curve
        links = _selected(self.menu, ("Vertex", "Edge"))
        if links is None:
            return
        src = links if links else DEFAULT_POLYGON
        _run(self.menu, lambda doc: make_control_polygon_curve(src, "Bezier",
                                                               show_de_casteljau=True,
                                                               doc=doc))


class NurbsCurveCommand(Command):
    name = "NurbsWB_NurbsCurve"
    menu = "NURBS curve from data"
    tip = ("NURBS curve from poles, weights and a flat knot vector (starts with the report's "
           "exact circle; edit the data in the property editor)")

    def Activated(self):
        from nurbs_wb.features.nurbs_curve import make_report_circle
        _run(self.menu, make_report_circle)


class ConicCommand(Command):
    name = "NurbsWB_Conic"
    menu = "Conics from one weight"
    tip = ("The report's four conics on P=(0,1),(2,3),(4,1): weight 0 line, 0.5 ellipse, "
           "1 parabola, 2 hyperbola (edit Weight)")

    def Activated(self):
        from nurbs_wb.features.nurbs_curve import make_report_conics
        _run(self.menu, make_report_conics)


class CircleCommand(Command):
    name = "NurbsWB_Circle"
    menu = "Exact NURBS circle"
    tip = "Exact circle or arc as a rational quadratic B-spline (edit centre, radius, angles)"

    def Activated(self):
        from nurbs_wb.features.nurbs_curve import make_circle
        _run(self.menu, lambda doc: make_circle(doc=doc))


class ApproximateCurveCommand(Command):
    name = "NurbsWB_ApproximateCurve"
    menu = "Least-squares curve"
    tip = ("Least-squares B-spline through the selected sketch / vertices / Points object "
           "(nothing selected: choose a CSV/TXT/XYZ points file)")

    def Activated(self):
        from nurbs_wb.features.approximated_curve import make_approximated_curve
        links = _selected(self.menu, ("Vertex", "Edge"))
        if links is None:
            return
        if links:
            _run(self.menu, lambda doc: make_approximated_curve(links, doc=doc))
            return
        path = ask_open_file("Points file", "Point files (*.csv *.txt *.xyz);;All files (*)")
        if path:
            _run(self.menu, lambda doc: make_approximated_curve(str(path), doc=doc))


class ImportBptCommand(Command):
    name = "NurbsWB_ImportBPT"
    menu = "Import Bézier patches (.bpt)"
    tip = "Newell .bpt file as native Bézier faces with a patch-continuity report"
    needs_document = False

    def Activated(self):
        from nurbs_wb.features.bezier_patches import make_bezier_patches
        path = ask_open_file("Bézier patch file", "Bezier patches (*.bpt);;All files (*)")
        if path:
            _run(self.menu, lambda doc: make_bezier_patches(str(path), doc))


class TeapotCommand(Command):
    name = "NurbsWB_Teapot"
    menu = "Utah teapot"
    tip = "The Utah teapot: 32 bicubic Bézier patches, with the continuity of its patch edges"
    needs_document = False

    def Activated(self):
        from nurbs_wb.features.bezier_patches import make_teapot
        obj = _run(self.menu, make_teapot)
        if obj is not None and FreeCAD.GuiUp:
            import FreeCADGui
            FreeCADGui.SendMsgToActiveView("ViewFit")


COMMANDS = {
    "NurbsWB_ControlPolygonCurve": ControlPolygonCurveCommand(),
    "NurbsWB_NurbsCurve": NurbsCurveCommand(),
    "NurbsWB_Conic": ConicCommand(),
    "NurbsWB_Circle": CircleCommand(),
    "NurbsWB_ApproximateCurve": ApproximateCurveCommand(),
    "NurbsWB_ImportBPT": ImportBptCommand(),
    "NurbsWB_Teapot": TeapotCommand(),
}

TOOLBAR = ["NurbsWB_ControlPolygonCurve", "NurbsWB_NurbsCurve", "NurbsWB_Conic",
           "NurbsWB_Circle", "Separator", "NurbsWB_ApproximateCurve", "Separator",
           "NurbsWB_ImportBPT", "NurbsWB_Teapot"]
