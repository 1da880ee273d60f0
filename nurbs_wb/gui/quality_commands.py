"""Quality commands: toggle a curvature comb on the selection, analyse a curve.

Exposes ``COMMANDS`` and ``TOOLBAR`` for :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.errors import InputError, NurbsError
from nurbs_wb.gui.command_base import Command, create_by_factory, element_kinds, report_error
from nurbs_wb.gui.echo import remove_object
from nurbs_wb.gui.translation import tr


def _selected_items(kinds=("Edge", "Face")):
    """``[(obj, [sub, ...])]`` of the selection; an object without sub-elements gives [].

    A picked sub-element of another kind (a vertex for a comb, say) is an
    :class:`InputError` naming it, rather than being dropped silently."""
    import FreeCADGui
    out = []
    for sel in FreeCADGui.Selection.getSelectionEx():
        wrong = [s for s in sel.SubElementNames if s.rstrip("0123456789") not in kinds]
        if wrong:
            raise InputError("%s.%s cannot be used here: select %s (or the whole object)"
                             % (sel.Object.Label, wrong[0], element_kinds(kinds)))
        out.append((sel.Object, list(sel.SubElementNames)))
    return out


def _is_comb(obj):
    from nurbs_wb.features.curvature_comb import CurvatureComb
    return isinstance(getattr(obj, "Proxy", None), CurvatureComb)


def toggle_combs(items, doc):
    """Create a comb for each ``(obj, subs)``, or remove existing ones (also a selected comb
    itself), through the Python console (echoed).  Returns ``(created, removed)`` lists of
    names."""
    from nurbs_wb.features.curvature_comb import find_combs

    def remove(comb):
        removed.append(comb.Name)
        remove_object(comb)

    created, removed = [], []
    for obj, subs in items:
        if _is_comb(obj):
            remove(obj)
            continue
        if not hasattr(obj, "Shape"):
            continue
        targets = [[s] for s in subs] or [[]]
        for target in targets:
            existing = find_combs(obj, target, doc)
            if existing:
                for c in existing:
                    remove(c)
            else:
                created.append(create_by_factory("make_curvature_comb", (obj, target)).Name)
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
            bad = [doc.getObject(n) for n in created if not doc.getObject(n).isValid()]
            if bad:
                raise InputError(bad[0].getStatusString())
        except NurbsError as exc:
            doc.abortTransaction()
            doc.recompute()
            report_error(str(exc), self.menu)
            return
        except Exception:
            doc.abortTransaction()
            raise
        doc.commitTransaction()
        FreeCAD.Console.PrintMessage("Curvature comb: %d created, %d removed\n"
                                     % (len(created), len(removed)))


def analysis_picks(items):
    """``[(obj, "EdgeN")]`` of the selection for *Analyse curve*: picked edges, or the edge of
    a whole object that has exactly one; :class:`InputError` naming what cannot be used."""
    picks = []
    for obj, subs in items:
        shape = getattr(obj, "Shape", None)
        edges = shape.Edges if shape is not None and not shape.isNull() else []
        if subs:
            picks.extend((obj, s) for s in subs)
        elif len(edges) == 1:
            picks.append((obj, "Edge1"))
        elif edges:
            raise InputError("%s has %d edges: select the edge to analyse in the 3D view"
                             % (obj.Label, len(edges)))
        else:
            raise InputError("%s has no edge to analyse: select a curve or an edge" % obj.Label)
    return picks


class AnalyseCurveCommand(Command):
    """Open the analysis panel for the selected edge (a second selected edge is preselected
    as the reference); anything that cannot be analysed is refused with a message."""

    name = "NurbsWB_AnalyseCurve"
    menu = "Analyse curve"
    tip = ("Positional and curvature error of the selected edge (any curve: B-splines, lines, "
           "arcs, conics) against a reference edge or OCC's interpolant, with a curvature plot "
           "and the data parameters")
    needs_selection = True

    def Activated(self):
        from nurbs_wb.gui.analysis_panel import AnalysisPanel
        from nurbs_wb.gui.taskpanel_base import show_panel
        try:
            picks = analysis_picks(_selected_items(("Edge",)))
            if not picks:
                raise InputError("select the edge to analyse")
            panel = AnalysisPanel(picks[0][0], picks[0][1], picks[1] if len(picks) > 1
                                  else None)
        except NurbsError as exc:
            report_error(str(exc), self.menu)
            return None
        if panel.result is None:            # the chosen reference cannot be used
            report_error(panel.text.toPlainText(), self.menu)
            return None
        return show_panel(panel)


COMMANDS = {
    "NurbsWB_ToggleCurvatureComb": ToggleCurvatureCombCommand(),
    "NurbsWB_AnalyseCurve": AnalyseCurveCommand(),
}
TOOLBAR = ["NurbsWB_ToggleCurvatureComb", "NurbsWB_AnalyseCurve"]
