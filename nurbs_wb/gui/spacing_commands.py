"""Commands of thesis Chapter 5: a GCS curve object, and resampling a selected edge.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import (Command, create_and_edit, create_by_factory,
                                      create_in_transaction, report_error)
from nurbs_wb.gui.translation import tr

#: default spiral of the GCS command: the inflecting GCS of thesis Table 5.2
DEFAULT_GCS = dict(S=24.0, r=-0.58, k0=0.16, k1=-0.65)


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


class GCSCurveCommand(Command):
    """A parametric Generalised Cornu Spiral (edit S, r, Kappa0, Kappa1 in the
    property editor)."""

    name = "NurbsWB_GCSCurve"
    menu = "Cornu spiral (GCS)"
    tip = ("Generalised Cornu Spiral (arc length S, shape factor r, end curvatures) as a "
           "native B-spline within a stated tolerance; use it as a source for resampling")

    def Activated(self):
        doc = FreeCAD.ActiveDocument
        obj = create_in_transaction(doc, "Cornu spiral",
                                    lambda: create_by_factory("make_gcs_curve", **DEFAULT_GCS))
        if obj is not None:
            doc.commitTransaction()
        return obj


class ResampleCurveCommand(Command):
    """Place data points on the selected edge by a spacing method and interpolate them."""

    name = "NurbsWB_ResampleCurve"
    menu = "Resample curve"
    tip = ("Space points on the selected edge (distance, angle, weighted, MIA, CPD, ICPD), "
           "choose their number (fixed, winding rule or tolerance), interpolate "
           "and show the errors")
    needs_selection = True
    last_panel = None       # the panel of the last run (scripts and tests)

    def Activated(self):
        from nurbs_wb.gui.spacing_taskpanel import ResampleTaskPanel
        doc = FreeCAD.ActiveDocument
        self.last_panel = None
        link = selected_edge_link()
        if link is None:
            report_error(tr("select an edge (or an object with one edge) first"),
                         tr("Resample curve"))
            return None
        obj, self.last_panel = create_and_edit(
            doc, "Resample curve", lambda: create_by_factory("make_resampled_curve", link,
                                                             draft=True),
            ResampleTaskPanel)
        return obj


COMMANDS = {
    "NurbsWB_GCSCurve": GCSCurveCommand(),
    "NurbsWB_ResampleCurve": ResampleCurveCommand(),
}
TOOLBAR = ["NurbsWB_GCSCurve", "NurbsWB_ResampleCurve"]
