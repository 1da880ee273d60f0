"""Command for interpolated surfaces: create one from the selection (sketches, wires or
edges as rows, or a Points object) or from a CSV grid file, then edit it in the task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import (Command, ask_open_file, create_and_edit, selection_links,
                                      selection_or_file)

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
           "methods zero, Adini, Bessel and the thesis's improved twist")
    ask_file = staticmethod(ask_grid_file)   # replaceable in tests
    last_panel = None                        # the task panel of the last run
    options = {}                             # factory options of new surfaces (strict=...)

    def Activated(self):
        from nurbs_wb.features.interpolated_surface import make_interpolated_surface
        from nurbs_wb.gui.surface_taskpanel import SurfaceTaskPanel
        doc = FreeCAD.ActiveDocument
        self.last_panel = None
        chosen = selection_or_file(self.ask_file, self.menu)
        if chosen is None:
            return None
        links, path = chosen
        obj, self.last_panel = create_and_edit(
            doc, self.menu, lambda: make_interpolated_surface(
                source=links, file=path, doc=doc, draft=True, **self.options), SurfaceTaskPanel)
        return obj


COMMANDS = {"NurbsWB_InterpolateSurface": InterpolateSurfaceCommand()}
TOOLBAR = ["NurbsWB_InterpolateSurface"]
