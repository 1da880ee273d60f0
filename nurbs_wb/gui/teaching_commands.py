"""Commands of the fundamentals (teaching) toolbar: control-polygon curve, NURBS curve,
conics, exact circle, least-squares curve, .bpt import and the Utah teapot.

Each ``Activated`` is one undo step (``openTransaction``/``commitTransaction``; aborted on
error).  Objects are built by the ``make_*`` factories of ``nurbs_wb.features``.
"""
import FreeCAD

from nurbs_wb.errors import NurbsError
from nurbs_wb.gui.command_base import (Command, ask_open_file, create_by_factory,
                                      create_in_transaction, report_error, selection_links)
from nurbs_wb.gui.echo import run_command

#: the course report's local-control example (docs/methods.md#control-polygon)
DEFAULT_POLYGON = [(3, 4, 0), (5, 3, 0), (7, 2, 0), (4, -5, 0), (-3, 3, 0), (1, 1, 0)]


def _run(title, build):
    """Build in one transaction (one undo step); a failure or an invalid result leaves
    nothing behind (a document opened for it is closed again) and is reported."""
    new_doc = FreeCAD.ActiveDocument is None
    if new_doc:
        run_command("App.newDocument()")
    doc = FreeCAD.ActiveDocument
    result = create_in_transaction(doc, title, build)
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


class FactoryCommand(Command):
    """Runs the factory ``make = (module of nurbs_wb.features, function)`` with ``options``
    on the source :meth:`source` gives (``()``: none; None: cancelled), in one undo step,
    through the Python console as ``nurbs_wb.<function>(...)`` (echoed).

    The source is the selection (sub-elements named ``prefixes``), else a file chosen in
    ``file_dialog = (caption, filter)``, else ``default_source``, else none.
    """

    make = None
    options = {}
    prefixes = None
    file_dialog = None
    default_source = None

    def __init__(self, name=None, menu=None, tip=None, make=None, **attributes):
        attributes.update(name=name, menu=menu, tip=tip, make=make)
        for key, value in attributes.items():
            if value is not None:
                setattr(self, key, value)

    def source(self):
        links = _selected(self.menu, self.prefixes) if self.prefixes else []
        if links is None:
            return None                         # a selection that cannot be used: reported
        if links:
            return (links,)
        if self.file_dialog:
            return self.asked_file()
        return () if self.default_source is None else (self.default_source,)

    def asked_file(self):
        """``(path,)`` of the file chosen in ``file_dialog``, None if cancelled."""
        path = ask_open_file(*self.file_dialog)
        return (str(path),) if path else None

    def Activated(self):
        source = self.source()
        if source is None:
            return None
        return _run(self.menu, lambda: create_by_factory(self.make[1], *source, **self.options))


class TeapotCommand(FactoryCommand):
    name = "NurbsWB_Teapot"
    menu = "Utah teapot"
    tip = "The Utah teapot: 32 bicubic Bézier patches, with the continuity of its patch edges"
    needs_document = False
    make = ("bezier_patches", "make_teapot")

    def Activated(self):
        obj = super().Activated()
        if obj is not None and FreeCAD.GuiUp:
            import FreeCADGui
            FreeCADGui.SendMsgToActiveView("ViewFit")


#: the commands that run a factory: name, menu text, tip, factory, and how each finds its
#: source (see :class:`FactoryCommand`)
FACTORY_COMMANDS = (
    FactoryCommand(
        "NurbsWB_ControlPolygonCurve", "Control-polygon curve",
        "Bézier / B-spline / NURBS curve on control points: select a sketch or vertices "
        "(else the report's example polygon is used); switch CurveType to compare",
        ("control_polygon_curve", "make_control_polygon_curve"),
        options=dict(curve_type="Bezier", show_de_casteljau=True), prefixes=("Vertex", "Edge"),
        default_source=DEFAULT_POLYGON),
    FactoryCommand(
        "NurbsWB_NurbsCurve", "NURBS curve from data",
        "NURBS curve from poles, weights and a flat knot vector (starts with the report's "
        "exact circle; edit the data in the property editor)",
        ("nurbs_curve", "make_report_circle")),
    FactoryCommand(
        "NurbsWB_Conic", "Conics from one weight",
        "The report's four conics on P=(0,1),(2,3),(4,1): weight 0 line, 0.5 ellipse, "
        "1 parabola, 2 hyperbola (edit Weight)", ("nurbs_curve", "make_report_conics")),
    FactoryCommand(
        "NurbsWB_Circle", "Exact NURBS circle",
        "Exact circle or arc as a rational quadratic B-spline (edit centre, radius, angles)",
        ("nurbs_curve", "make_circle")),
    FactoryCommand(
        "NurbsWB_ApproximateCurve", "Least-squares curve",
        "Least-squares B-spline through the selected sketch / vertices / Points object "
        "(nothing selected: choose a CSV/TXT/XYZ points file)",
        ("approximated_curve", "make_approximated_curve"), prefixes=("Vertex", "Edge"),
        file_dialog=("Points file", "Point files (*.csv *.txt *.xyz);;All files (*)")),
    FactoryCommand(
        "NurbsWB_ImportBPT", "Import Bézier patches (.bpt)",
        "Newell .bpt file as native Bézier faces with a patch-continuity report",
        ("bezier_patches", "make_bezier_patches"), needs_document=False,
        file_dialog=("Bézier patch file", "Bezier patches (*.bpt);;All files (*)")),
    TeapotCommand(),
)

COMMANDS = {c.name: c for c in FACTORY_COMMANDS}

TOOLBAR = ["NurbsWB_ControlPolygonCurve", "NurbsWB_NurbsCurve", "NurbsWB_Conic",
           "NurbsWB_Circle", "Separator", "NurbsWB_ApproximateCurve", "Separator",
           "NurbsWB_ImportBPT", "NurbsWB_Teapot"]
