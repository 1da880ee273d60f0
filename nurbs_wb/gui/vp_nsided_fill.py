"""View provider of the N-sided fill: icon, task panel on edit (double click)."""
from nurbs_wb.gui.vp_base import EditableViewProvider


class ViewProviderNSidedFill(EditableViewProvider):
    """View provider proxy (never rename: files store this class path)."""

    icon = "NurbsWB_NSidedFill"
    edit_text = "Edit N-sided fill"

    def task_panel(self, obj):
        from nurbs_wb.gui.fill_taskpanel import FillTaskPanel
        return FillTaskPanel(obj, via_edit=True)
