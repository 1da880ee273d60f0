"""Commands of thesis Chapter 5: a GCS curve object, and resampling a selected edge.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

import nurbs_wb
from nurbs_wb.errors import NurbsError

#: default spiral of the GCS command: the inflecting GCS of thesis Table 5.2
DEFAULT_GCS = (24.0, -0.58, 0.16, -0.65)


def _report(message, title):
    try:
        from nurbs_wb.gui.curve_commands import report_error
    except ImportError:                      # pragma: no cover - owner module missing
        FreeCAD.Console.PrintError("%s: %s\n" % (title, message))
        return
    report_error(message, title)


def selected_edge_link():
    """``(obj, [sub])`` of the selected edge, ``(obj, [])`` for an object with one edge,
    or None.  Only the first selected object counts."""
    import FreeCADGui
    sel = FreeCADGui.Selection.getSelectionEx()
    if not sel:
        return None
    s = sel[0]
    edges = [n for n in s.SubElementNames if n.startswith("Edge")]
    if edges:
        return s.Object, [edges[0]]
    return s.Object, []


class GCSCurveCommand:
    """A parametric Generalised Cornu Spiral (edit S, r, Kappa0, Kappa1 in the
    property editor)."""

    def GetResources(self):
        return {"Pixmap": nurbs_wb.icon_path("NurbsWB_GCSCurve"),
                "MenuText": "Cornu spiral (GCS)",
                "ToolTip": "Generalised Cornu Spiral (arc length S, shape factor r, end "
                           "curvatures) as a native B-spline within a stated tolerance; "
                           "use it as a source for resampling"}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None

    def Activated(self):
        from nurbs_wb.features.gcs_curve import make_gcs_curve
        doc = FreeCAD.ActiveDocument
        doc.openTransaction("Cornu spiral")
        try:
            obj = make_gcs_curve(*DEFAULT_GCS, doc=doc)
            doc.recompute()
        except NurbsError as exc:
            doc.abortTransaction()
            _report(str(exc), "Cornu spiral")
            return None
        except Exception:
            doc.abortTransaction()
            raise
        doc.commitTransaction()
        return obj


class ResampleCurveCommand:
    """Place data points on the selected edge by a spacing method and interpolate them."""

    last_panel = None       # the panel of the last run (scripts and tests)

    def GetResources(self):
        return {"Pixmap": nurbs_wb.icon_path("NurbsWB_ResampleCurve"),
                "MenuText": "Resample curve",
                "ToolTip": "Space points on the selected edge (distance, angle, weighted, MIA, "
                           "CPD, ICPD — thesis Ch.5), choose their number (fixed, winding rule "
                           "or tolerance), interpolate and show the errors"}

    def IsActive(self):
        if FreeCAD.ActiveDocument is None:
            return False
        import FreeCADGui
        return bool(FreeCADGui.Selection.getSelection())

    def Activated(self):
        import FreeCADGui
        from nurbs_wb.features.resampled_curve import make_resampled_curve
        from nurbs_wb.gui.spacing_taskpanel import ResampleTaskPanel
        doc = FreeCAD.ActiveDocument
        self.last_panel = None
        link = selected_edge_link()
        if link is None:
            _report("select an edge (or an object with one edge) first", "Resample curve")
            return None
        doc.openTransaction("Resample curve")
        try:
            obj = make_resampled_curve(link, doc=doc)
            doc.recompute()
        except NurbsError as exc:
            doc.abortTransaction()
            _report(str(exc), "Resample curve")
            return None
        except Exception:
            doc.abortTransaction()
            raise
        FreeCADGui.Selection.clearSelection()
        if FreeCADGui.Control.activeDialog():
            doc.commitTransaction()
            return obj
        self.last_panel = ResampleTaskPanel(obj, new=True)
        FreeCADGui.Control.showDialog(self.last_panel)
        return obj


COMMANDS = {
    "NurbsWB_GCSCurve": GCSCurveCommand(),
    "NurbsWB_ResampleCurve": ResampleCurveCommand(),
}
TOOLBAR = ["NurbsWB_GCSCurve", "NurbsWB_ResampleCurve"]
