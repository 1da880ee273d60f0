"""Command for interpolated surfaces: create one from the selection (sketches, wires or
edges as rows, or a Points object) or from a CSV grid file, then edit it in the task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

import nurbs_wb
from nurbs_wb.errors import NurbsError

GRID_FILE_FILTER = "Grid files (*.csv *.txt *.xyz *.dat);;All files (*)"


def links_from_selection():
    """``PropertyLinkSubList`` value of the selection, in selection order (one per row)."""
    import FreeCADGui
    links = []
    for sel in FreeCADGui.Selection.getSelectionEx():
        subs = [s for s in sel.SubElementNames if s.startswith(("Vertex", "Edge"))]
        links.append((sel.Object, subs if subs else ""))
    return links


def ask_grid_file():
    """Path chosen in a file dialog, or '' if cancelled."""
    from PySide import QtGui
    import FreeCADGui
    result = QtGui.QFileDialog.getOpenFileName(FreeCADGui.getMainWindow(),
                                               "Grid file to interpolate", "", GRID_FILE_FILTER)
    return result[0] if isinstance(result, tuple) else result


def report_error(message, title="Interpolate surface"):
    from nurbs_wb.gui.curve_commands import report_error as _report
    _report(message, title)


class InterpolateSurfaceCommand:
    """Interpolated surface from the selected rows / Points object, or a grid file."""

    ask_file = staticmethod(ask_grid_file)   # replaceable in tests

    def GetResources(self):
        return {"Pixmap": nurbs_wb.icon_path("NurbsWB_InterpolateSurface"),
                "MenuText": "Interpolate surface",
                "ToolTip": "B-spline surface through a point grid: the selected sketches, "
                           "wires or edges (one per row) or a Points object, or a CSV grid "
                           "file if nothing is selected; twist methods zero, Adini, Bessel "
                           "and the thesis's improved twist"}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None

    def Activated(self):
        import FreeCADGui
        from nurbs_wb.features.interpolated_surface import make_interpolated_surface
        from nurbs_wb.gui.surface_taskpanel import SurfaceTaskPanel
        doc = FreeCAD.ActiveDocument
        links = links_from_selection()
        path = None
        if not links:
            path = self.ask_file()
            if not path:
                return None
        doc.openTransaction("Interpolate surface")
        try:
            obj = make_interpolated_surface(source=links or None, file=path, doc=doc)
            doc.recompute()
        except NurbsError as exc:
            doc.abortTransaction()
            report_error(str(exc))
            return None
        except Exception:
            doc.abortTransaction()
            raise
        FreeCADGui.Selection.clearSelection()
        if FreeCADGui.Control.activeDialog():
            doc.commitTransaction()      # another task panel is open: no live editing
            return obj
        FreeCADGui.Control.showDialog(SurfaceTaskPanel(obj, new=True))
        return obj


COMMANDS = {"NurbsWB_InterpolateSurface": InterpolateSurfaceCommand()}
TOOLBAR = ["NurbsWB_InterpolateSurface"]
