"""Face analysis commands: curvature / deviation map and zebra stripes on the selected faces
(docs/methods.md#analysis), each opening the analysis task panel.

Exposes ``COMMANDS`` and ``TOOLBAR`` for :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.errors import InputError
from nurbs_wb.gui.command_base import Command, create_in_transaction, edit_new_object, report_error


class AnalysisCommand(Command):
    """New face analysis in ``mode`` on the selected faces (or objects with faces)."""

    mode = "Gaussian curvature"
    needs_selection = True

    def Activated(self):
        from nurbs_wb.features.face_analysis import make_face_analysis
        from nurbs_wb.gui.analysis_taskpanel import AnalysisTaskPanel, selected_links
        doc = FreeCAD.ActiveDocument
        try:
            links = selected_links(("Face",))
            if not links:
                raise InputError("select faces (FaceN) or objects with faces first")
        except InputError as exc:
            report_error(str(exc), self.menu)
            return None
        obj = create_in_transaction(doc, self.menu, lambda: make_face_analysis(
            links, doc=doc, mode=self.mode))
        if obj is None:
            return None
        for src, _ in links:                  # the map is drawn over the source faces
            vobj = getattr(src, "ViewObject", None)
            if vobj is not None:
                vobj.Visibility = False
        edit_new_object(doc, obj, AnalysisTaskPanel)
        return obj


class FaceAnalysisCommand(AnalysisCommand):
    name = "NurbsWB_FaceAnalysis"
    menu = "Curvature map"
    tip = ("Colour the selected faces by their Gaussian, mean or largest curvature, or by "
           "their deviation from a reference, with a legend and range controls")


class ZebraCommand(AnalysisCommand):
    name = "NurbsWB_Zebra"
    menu = "Zebra stripes"
    mode = "Zebra"
    tip = ("Reflection stripes on the selected faces: continuous across G1 joins, without "
           "kinks across G2 joins")


COMMANDS = {"NurbsWB_FaceAnalysis": FaceAnalysisCommand(), "NurbsWB_Zebra": ZebraCommand()}
TOOLBAR = ["NurbsWB_FaceAnalysis", "NurbsWB_Zebra"]
