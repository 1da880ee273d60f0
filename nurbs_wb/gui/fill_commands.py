"""Command ``NurbsWB_NSidedFill``: fill the hole bounded by the selected edges with N
G1-joined bicubic patches (thesis Ch. 7), then edit centre/splits in the task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import Command, create_and_edit, create_by_factory, report_error
from nurbs_wb.gui.translation import tr


class NSidedFillCommand(Command):
    """N-sided fill from the selected boundary edges (any order and orientation)."""

    name = "NurbsWB_NSidedFill"
    menu = "N-sided fill"
    tip = ("Fill the hole bounded by the selected edges (a closed loop of N edges, N odd) with "
           "N patches joined with G1 continuity (Lockyer 2006, ch. 7), and report the measured "
           "C0/G1 deviations; with faces selected too, the fill keeps the edges exactly "
           "(multi-span B-spline patches) and is G1 to those faces")
    last_panel = None       # the task panel of the last run

    def Activated(self):
        from nurbs_wb.gui.fill_taskpanel import FillTaskPanel, selected_edge_links
        doc = FreeCAD.ActiveDocument
        links = selected_edge_links()
        count = sum(len(s) for _, s in links)
        if count < 3:
            report_error(tr("Select the boundary edges of the hole first (3 or more edges forming "
                            "a closed loop; %d selected)") % count, self.menu)
            return None
        edges = [(o, s) for o, subs in links for s in subs]
        from nurbs_wb.gui.fill_taskpanel import selected_face_links
        faces = selected_face_links()
        # a loop that is no boundary is refused (nothing created); one the defaults cannot
        # fill opens the panel on the problem
        obj, self.last_panel = create_and_edit(doc, self.menu, lambda: create_by_factory(
            "make_nsided_fill", edges, faces=faces or None, draft=True), FillTaskPanel)
        return obj


COMMANDS = {"NurbsWB_NSidedFill": NSidedFillCommand()}
TOOLBAR = ["NurbsWB_NSidedFill"]
