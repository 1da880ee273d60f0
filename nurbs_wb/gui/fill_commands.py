"""Command ``NurbsWB_NSidedFill``: fill the hole bounded by the selected edges with N
G1-joined bicubic patches (thesis Ch. 7), then edit centre/splits in the task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

import nurbs_wb
from nurbs_wb.errors import NurbsError


def _report(message, title="N-sided fill"):
    from nurbs_wb.gui.curve_commands import report_error
    report_error(message, title)


class NSidedFillCommand:
    """N-sided fill from the selected boundary edges (any order and orientation)."""

    def GetResources(self):
        return {"Pixmap": nurbs_wb.icon_path("NurbsWB_NSidedFill"),
                "MenuText": "N-sided fill",
                "ToolTip": "Fill the hole bounded by the selected edges (a closed loop of N "
                           "edges, N odd) with N bicubic Bezier patches joined with G1 "
                           "continuity (Lockyer 2006, ch. 7), and report the measured "
                           "C0/G1 deviations"}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None

    def Activated(self):
        import FreeCADGui
        from nurbs_wb.features.nsided_fill import make_nsided_fill
        from nurbs_wb.gui.fill_taskpanel import FillTaskPanel, selected_edge_links
        doc = FreeCAD.ActiveDocument
        links = selected_edge_links()
        count = sum(len(s) for _, s in links)
        if count < 3:
            _report("Select the boundary edges of the hole first (3 or more edges forming a "
                    "closed loop; %d selected)" % count)
            return None
        edges = [(o, s) for o, subs in links for s in subs]
        from nurbs_wb.features.nsided_fill import build_fill
        try:
            build_fill(links)            # validate first: nothing is created for a bad loop
        except NurbsError as exc:
            _report(str(exc))
            return None
        doc.openTransaction("N-sided fill")
        try:
            obj = make_nsided_fill(edges, doc=doc)
        except NurbsError as exc:
            doc.abortTransaction()
            _report(str(exc))
            return None
        except Exception:
            doc.abortTransaction()
            raise
        if not obj.isValid():
            # nothing half-created: the message goes to the report view / a message box
            msg = obj.getStatusString() or "the N-sided fill could not be built"
            doc.abortTransaction()
            doc.recompute()
            _report(msg)
            return None
        FreeCADGui.Selection.clearSelection()
        if FreeCADGui.Control.activeDialog():
            doc.commitTransaction()      # another task panel is open: no live editing
            return obj
        FreeCADGui.Control.showDialog(FillTaskPanel(obj, new=True))
        return obj


COMMANDS = {"NurbsWB_NSidedFill": NSidedFillCommand()}
TOOLBAR = ["NurbsWB_NSidedFill"]
