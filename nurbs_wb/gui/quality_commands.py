"""Quality commands: toggle a curvature comb on the selection, analyse a curve.

Exposes ``COMMANDS`` and ``TOOLBAR`` for :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import Command


def _selected_items(kinds=("Edge", "Face")):
    """``[(obj, [sub, ...])]`` of the selection; an object without sub-elements gives []."""
    import FreeCADGui
    out = []
    for sel in FreeCADGui.Selection.getSelectionEx():
        subs = [s for s in sel.SubElementNames if s.rstrip("0123456789") in kinds]
        out.append((sel.Object, subs))
    return out


def _is_comb(obj):
    from nurbs_wb.features.curvature_comb import CurvatureComb
    return isinstance(getattr(obj, "Proxy", None), CurvatureComb)


def toggle_combs(items, doc):
    """Create a comb for each ``(obj, subs)``, or remove existing ones (also a selected comb
    itself).  Returns ``(created, removed)`` lists of names."""
    from nurbs_wb.features.curvature_comb import find_combs, make_curvature_comb
    created, removed = [], []
    for obj, subs in items:
        if _is_comb(obj):
            removed.append(obj.Name)
            doc.removeObject(obj.Name)
            continue
        if not hasattr(obj, "Shape"):
            continue
        targets = [[s] for s in subs] or [[]]
        for target in targets:
            existing = find_combs(obj, target, doc)
            if existing:
                for c in existing:
                    removed.append(c.Name)
                    doc.removeObject(c.Name)
            else:
                created.append(make_curvature_comb(obj, target, doc=doc).Name)
    return created, removed


class ToggleCurvatureCombCommand(Command):
    """Create (or remove) curvature combs on the selected edges/faces."""

    name = "NurbsWB_ToggleCurvatureComb"
    menu = "Toggle curvature comb"
    tip = ("Show a curvature comb on the selected edges (iso-curves for faces); run again on "
           "the same selection to remove it")
    needs_selection = True

    def Activated(self):
        doc = FreeCAD.ActiveDocument
        doc.openTransaction("Toggle curvature comb")
        try:
            created, removed = toggle_combs(_selected_items(), doc)
            doc.recompute()
        except Exception as exc:
            doc.abortTransaction()
            FreeCAD.Console.PrintError("Curvature comb: %s\n" % exc)
            return
        doc.commitTransaction()
        FreeCAD.Console.PrintMessage("Curvature comb: %d created, %d removed\n"
                                     % (len(created), len(removed)))


class AnalyseCurveCommand(Command):
    """Open the analysis panel for the selected B-spline edge (a second selected edge is
    preselected as the reference)."""

    name = "NurbsWB_AnalyseCurve"
    menu = "Analyse curve"
    tip = ("Positional and curvature error (thesis 4.1-4.9) of the selected B-spline edge "
           "against a reference edge or OCC's interpolant, with a curvature plot and the data "
           "parameters")
    needs_selection = True

    def Activated(self):
        from nurbs_wb.gui.analysis_panel import show_panel
        picks = []
        for obj, subs in _selected_items(("Edge",)):
            if hasattr(obj, "Shape") and obj.Shape.Edges:
                picks.extend((obj, s) for s in (subs or ["Edge1"]))
        if not picks:
            FreeCAD.Console.PrintError("Analyse curve: select an edge with a B-spline curve\n")
            return
        show_panel(picks[0][0], picks[0][1], picks[1] if len(picks) > 1 else None)


COMMANDS = {
    "NurbsWB_ToggleCurvatureComb": ToggleCurvatureCombCommand(),
    "NurbsWB_AnalyseCurve": AnalyseCurveCommand(),
}
TOOLBAR = ["NurbsWB_ToggleCurvatureComb", "NurbsWB_AnalyseCurve"]
