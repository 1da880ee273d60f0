"""Commands for surfaces: the interpolated surface (from the selection -- sketches, wires or
edges as rows, or a Points object -- or a CSV grid file), the section surface (through the
selected sections, tangent to selected faces) and the network surface (through the selected
curves, split into their two directions); each is edited in its task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.errors import NurbsError
from nurbs_wb.gui.command_base import (Command, ask_open_file, create_and_edit,
                                      create_by_factory, report_error, selection_links)
from nurbs_wb.gui.translation import tr

GRID_FILE_FILTER = "Grid files (*.csv *.txt *.xyz *.dat);;All files (*)"


#: ``PropertyLinkSubList`` value of the selection, in selection order (one per row)
links_from_selection = selection_links


def ask_grid_file():
    """Path chosen in a file dialog, or '' if cancelled."""
    return ask_open_file("Grid file to interpolate", GRID_FILE_FILTER)


class InterpolateSurfaceCommand(Command):
    """Interpolated surface from the selected rows / Points object, or a grid file."""

    name = "NurbsWB_InterpolateSurface"
    menu = "Interpolate surface"
    tip = ("B-spline surface through a point grid: the selected sketches, wires or edges (one "
           "per row) or a Points object, or a CSV grid file if nothing is selected; twist "
           "methods zero, Adini, Bessel and the improved twist")
    ask_file = staticmethod(ask_grid_file)   # replaceable in tests
    last_panel = None                        # the task panel of the last run
    options = {}                             # factory options of new surfaces (strict=...)

    def Activated(self):
        from nurbs_wb.gui.curve_commands import create_from_points
        from nurbs_wb.gui.surface_taskpanel import SurfaceTaskPanel
        return create_from_points(self, "make_interpolated_surface", SurfaceTaskPanel,
                                  lambda _links, _path: dict(self.options))


def curves_and_faces():
    """``(curve links, face links)`` of the selection in pick order (faces: ``FaceN``)."""
    links = selection_links(("Edge", "Face"))
    faces = [(o, [s for s in subs if s.startswith("Face")]) for o, subs in links
             if subs and any(s.startswith("Face") for s in subs)]
    curves = [(o, subs if not subs else [s for s in subs if s.startswith("Edge")])
              for o, subs in links if not subs or any(s.startswith("Edge") for s in subs)]
    return curves, faces


class SectionSurfaceCommand(Command):
    """Section surface (skinning) through the selected sections, in pick order."""

    name = "NurbsWB_SectionSurface"
    menu = "Section surface"
    tip = ("Surface through the selected sections in pick order (sketches, wires, edges; "
           "open or closed): every section lies on it exactly. Optional: select a face "
           "(FaceN) to start tangent to it, a second one to end tangent to it. Loft options "
           "(closed, ruled, solid, seams) and the thesis's parameterisations across")
    needs_selection = True
    last_panel = None       # the task panel of the last run

    def Activated(self):
        from nurbs_wb.gui.curve_surface_taskpanels import SectionSurfaceTaskPanel
        doc = FreeCAD.ActiveDocument
        try:
            curves, faces = curves_and_faces()
        except NurbsError as exc:
            report_error(str(exc), self.menu)
            return None
        if len(curves) < 2 and sum(len(s) for _, s in curves) < 2:
            report_error(tr("Select at least 2 sections (sketches, wires or edges) in order"),
                         self.menu)
            return None
        if len(faces) > 2:
            report_error(tr("Select at most 2 faces: the neighbours along the first and the "
                            "last section"), self.menu)
            return None
        ends = dict(zip(("start_face", "end_face"), faces))
        obj, self.last_panel = create_and_edit(doc, self.menu, lambda: create_by_factory(
            "make_section_surface", curves, draft=True, **ends), SectionSurfaceTaskPanel)
        return obj


class NetworkSurfaceCommand(Command):
    """Network (Gordon) surface through the selected curves."""

    name = "NurbsWB_NetworkSurface"
    menu = "Network surface"
    tip = ("Surface through a network of curves (sketches, wires, edges; any order and "
           "direction): the curves are split into two directions by where they cross, and "
           "every curve lies on the surface exactly (Gordon's Boolean sum). Optional: select "
           "faces (FaceN) along a boundary curve to meet them tangentially")
    needs_selection = True
    last_panel = None       # the task panel of the last run

    def Activated(self):
        from nurbs_wb.core.network import split_families
        from nurbs_wb.fc.curve_inputs import curves_from_links
        from nurbs_wb.gui.curve_surface_taskpanels import NetworkSurfaceTaskPanel
        doc = FreeCAD.ActiveDocument
        try:
            picked, faces = curves_and_faces()
            links = [(o, s) for o, subs in picked for s in (subs if subs else [""])]
            curves = curves_from_links(links, "curve")
            u, v = split_families([c for c, _ in curves], names=[n for _, n in curves])
        except NurbsError as exc:
            report_error(str(exc), self.menu)
            return None
        obj, self.last_panel = create_and_edit(doc, self.menu, lambda: create_by_factory(
            "make_network_surface", [links[k] for k in u], v_curves=[links[k] for k in v],
            boundary_faces=faces, draft=True), NetworkSurfaceTaskPanel)
        return obj


COMMANDS = {"NurbsWB_InterpolateSurface": InterpolateSurfaceCommand(),
            "NurbsWB_SectionSurface": SectionSurfaceCommand(),
            "NurbsWB_NetworkSurface": NetworkSurfaceCommand()}
TOOLBAR = ["NurbsWB_InterpolateSurface", "NurbsWB_SectionSurface", "NurbsWB_NetworkSurface"]
