"""The *Edit points* command: the 3D edit mode of the selected interpolated curve or
surface (docs/methods.md#editing).  It opens the object's task panel (as a double click
does) with its "Edit in 3D view" switch on, or switches it on in the panel already open.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import Command, report_error


def editable_object(obj):
    """True for the objects with an edit mode (interpolated curves and surfaces)."""
    from nurbs_wb.features.interpolated_curve import is_interpolated_curve
    from nurbs_wb.features.interpolated_surface import is_interpolated_surface
    return is_interpolated_curve(obj) or is_interpolated_surface(obj)


def _panel_of(obj):
    """The open task panel editing ``obj`` (its ``edit_section``), or None."""
    from nurbs_wb.gui.taskpanel_base import open_panel
    panel = open_panel()
    if panel is None or panel.obj is not obj:
        return None
    return panel if getattr(panel, "edit_section", None) is not None else None


def start_edit_mode(obj):
    """Open ``obj``'s task panel (unless it is open) and switch its edit mode on; returns
    the panel's :class:`~nurbs_wb.gui.edit_section.EditSection`."""
    import FreeCADGui
    panel = _panel_of(obj)
    if panel is None:
        if FreeCADGui.Control.activeDialog():
            raise RuntimeError("another task panel is open: close it first")
        FreeCADGui.getDocument(obj.Document.Name).setEdit(obj.Name, 0)
        panel = _panel_of(obj)
    if panel is None:
        raise RuntimeError("%s has no task panel with an edit mode" % obj.Label)
    panel.edit_section.set_active(True)
    return panel.edit_section


class EditPointsCommand(Command):
    """Drag the data points of the selected interpolated curve or surface in the 3D view."""

    name = "NurbsWB_EditPoints"
    menu = "Edit points"
    tip = ("Drag the data points (grid points) of the selected interpolated curve or surface "
           "in the 3D view; the curve, its control polygon and its curvature comb follow. "
           "Sketch points move through the sketch's solver.")

    def selected(self):
        import FreeCADGui
        sel = FreeCADGui.Selection.getSelection()
        return sel[0] if len(sel) == 1 and editable_object(sel[0]) else None

    def IsActive(self):
        if FreeCAD.ActiveDocument is None:
            return False
        obj = self.selected()
        if obj is None:
            return False
        import FreeCADGui
        return not FreeCADGui.Control.activeDialog() or _panel_of(obj) is not None

    def Activated(self):
        obj = self.selected()
        if obj is None:
            return
        try:
            start_edit_mode(obj)
        except RuntimeError as exc:
            report_error(str(exc), self.menu)


COMMANDS = {"NurbsWB_EditPoints": EditPointsCommand()}
TOOLBAR = ["NurbsWB_EditPoints"]
