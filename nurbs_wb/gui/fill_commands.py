"""Command ``NurbsWB_NSidedFill``: fill the hole bounded by the selected edges with N
G1-joined bicubic patches (thesis Ch. 7), then edit centre/splits in the task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.errors import NurbsError
from nurbs_wb.gui.command_base import (Command, create_in_transaction, edit_new_object,
                                      report_error)


class NSidedFillCommand(Command):
    """N-sided fill from the selected boundary edges (any order and orientation)."""

    name = "NurbsWB_NSidedFill"
    menu = "N-sided fill"
    tip = ("Fill the hole bounded by the selected edges (a closed loop of N edges, N odd) with "
           "N patches joined with G1 continuity (Lockyer 2006, ch. 7), and report the measured "
           "C0/G1 deviations; with faces selected too, the fill keeps the edges exactly "
           "(multi-span B-spline patches) and is G1 to those faces")

    def Activated(self):
        from nurbs_wb.features.nsided_fill import make_nsided_fill
        from nurbs_wb.gui.fill_taskpanel import FillTaskPanel, selected_edge_links
        doc = FreeCAD.ActiveDocument
        links = selected_edge_links()
        count = sum(len(s) for _, s in links)
        if count < 3:
            report_error("Select the boundary edges of the hole first (3 or more edges forming "
                         "a closed loop; %d selected)" % count, self.menu)
            return None
        edges = [(o, s) for o, subs in links for s in subs]
        from nurbs_wb.features.nsided_fill import build_fill, build_multispan
        from nurbs_wb.gui.fill_taskpanel import selected_face_links
        faces = selected_face_links()
        try:             # validate first: nothing is created for a bad loop
            build_multispan(links, faces) if faces else build_fill(links)
        except NurbsError as exc:
            report_error(str(exc), self.menu)
            return None
        obj = create_in_transaction(doc, "N-sided fill", lambda: make_nsided_fill(
            edges, faces=faces or None, doc=doc))
        if obj is None:
            return None
        if not obj.isValid():
            # nothing half-created: the message goes to the report view / a message box
            msg = obj.getStatusString() or "the N-sided fill could not be built"
            doc.abortTransaction()
            doc.recompute()
            report_error(msg, self.menu)
            return None
        edit_new_object(doc, obj, FillTaskPanel)
        return obj


COMMANDS = {"NurbsWB_NSidedFill": NSidedFillCommand()}
TOOLBAR = ["NurbsWB_NSidedFill"]
