"""The blend-curve command: a G1/G2/G3 blend between the two selected edges, with a
curvature comb, edited in its task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.errors import InputError
from nurbs_wb.gui.command_base import (Command, create_in_transaction, edit_new_object,
                                      report_error, selection_links)


def selected_edges():
    """``[(obj, "EdgeN")]`` of the selection in pick order; :class:`InputError` unless it is
    exactly two edges (or two one-edge objects)."""
    from nurbs_wb.fc.links import sub_element_links
    edges = sub_element_links(selection_links(("Edge",)))
    if len(edges) != 2:
        raise InputError("select two edges, in order: the blend leaves the first and enters "
                         "the second (%d selected)" % len(edges))
    return edges


def make_blend_with_comb(edges, doc):
    """The blend of ``edges`` and a curvature comb on it -> ``[blend, comb]``."""
    from nurbs_wb.features.blend_curve import make_blend_curve
    from nurbs_wb.features.curvature_comb import make_curvature_comb
    blend = make_blend_curve(edges, doc=doc)
    return [blend, make_curvature_comb(blend, doc=doc)]


class BlendCurveCommand(Command):
    """Blend curve between the ends of two selected edges."""

    name = "NurbsWB_BlendCurve"
    menu = "Blend curve"
    tip = ("Curve joining the nearest ends of the two selected edges with G1, G2 or G3 at "
           "each end (end speeds by the thesis's FO, Own, least curvature variation or typed), "
           "with its curvature comb")
    needs_selection = True
    last_panel = None

    def Activated(self):
        from nurbs_wb.gui.blend_taskpanel import BlendTaskPanel
        doc = FreeCAD.ActiveDocument
        self.last_panel = None
        try:
            edges = selected_edges()
        except InputError as exc:
            report_error(str(exc), self.menu)
            return None
        made = create_in_transaction(doc, self.menu, lambda: make_blend_with_comb(edges, doc))
        if made is None:
            return None
        self.last_panel = edit_new_object(doc, made[0], BlendTaskPanel)
        return made[0]


COMMANDS = {"NurbsWB_BlendCurve": BlendCurveCommand()}
TOOLBAR = ["NurbsWB_BlendCurve"]
