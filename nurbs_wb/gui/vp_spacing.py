"""View providers of the GCS curve and the resampled curve (icons, edit panel, point size).

The resampled curve's shape holds its data points as vertices; the view provider
makes them visible (point size and colour) and opens
:class:`nurbs_wb.gui.spacing_taskpanel.ResampleTaskPanel` on edit.
"""
from nurbs_wb.gui.vp_base import EditableViewProvider, ViewProviderBase


class ViewProviderGCSCurve(ViewProviderBase):
    """View provider of :class:`nurbs_wb.features.gcs_curve.GCSCurve` (never rename)."""
    icon = "NurbsWB_GCSCurve"

    def __init__(self, vobj):
        super().__init__(vobj)
        if hasattr(vobj, "LineWidth"):
            vobj.LineWidth = 2.0


class ViewProviderResampledCurve(EditableViewProvider):
    """View provider of :class:`nurbs_wb.features.resampled_curve.ResampledCurve`."""
    icon = "NurbsWB_ResampledCurve"
    edit_text = "Edit resampled curve"

    def __init__(self, vobj):
        super().__init__(vobj)
        for prop, value in (("PointSize", 7.0), ("PointColor", (0.85, 0.1, 0.1)),
                            ("LineColor", (0.1, 0.25, 0.85)), ("LineWidth", 2.0)):
            if hasattr(vobj, prop):
                setattr(vobj, prop, value)

    def task_panel(self, obj):
        from nurbs_wb.gui.spacing_taskpanel import ResampleTaskPanel
        return ResampleTaskPanel(obj, via_edit=True)

    def claimChildren(self):
        return []
