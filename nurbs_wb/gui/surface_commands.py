"""Command for interpolated surfaces: create one from the selection (sketches, wires or
edges as rows, or a Points object) or from a CSV grid file, then edit it in the task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import (Command, ask_open_file, create_by_factory,
                                      create_in_transaction, edit_new_object, selection_links,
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
           "methods zero, Adini, Bessel and the improved twist")
    ask_file = staticmethod(ask_grid_file)   # replaceable in tests

    def Activated(self):
        from nurbs_wb.gui.surface_taskpanel import SurfaceTaskPanel
        doc = FreeCAD.ActiveDocument
        chosen = selection_or_file(self.ask_file, self.menu)
        if chosen is None:
            return None
        links, path = chosen
        obj = create_in_transaction(doc, self.menu, lambda: create_by_factory(
            "make_interpolated_surface", links, file=path))
        if obj is not None:
            edit_new_object(doc, obj, SurfaceTaskPanel)
        return obj


COMMANDS = {"NurbsWB_InterpolateSurface": InterpolateSurfaceCommand()}
TOOLBAR = ["NurbsWB_InterpolateSurface"]
