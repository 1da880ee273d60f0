"""View provider of the blend curve: icon, task panel on double click, thicker line."""
from nurbs_wb.gui.vp_base import EditableViewProvider


class ViewProviderBlendCurve(EditableViewProvider):
    """View provider proxy (never rename: files store this class path)."""

    icon = "NurbsWB_BlendCurve"
    edit_text = "Edit blend curve"

    def __init__(self, vobj):
        super().__init__(vobj)
        try:
            vobj.LineWidth = 3.0
        except Exception:  # a display property missing on some versions: keep the default
            pass

    def task_panel(self, obj):
        from nurbs_wb.gui.blend_taskpanel import BlendTaskPanel
        return BlendTaskPanel(obj, via_edit=True)
