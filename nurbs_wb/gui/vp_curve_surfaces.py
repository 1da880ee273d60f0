"""View providers of the surfaces through curves (section and network surfaces): icon,
task panel on edit, the control net as an overlay (``ShowControlNet``)."""
from nurbs_wb.gui.vp_base import PolesAndPointsViewProvider
from nurbs_wb.gui.vp_interpolated_surface import control_net

_NET = (("App::PropertyBool", "ShowControlNet", "Surface through curves",
         "Show the poles' control net"),)


class _CurveSurfaceViewProvider(PolesAndPointsViewProvider):
    poles_property = "ShowControlNet"
    points_property = "NoPoints"          # no data points: the curves are the input
    view_properties = _NET
    source_properties = ()
    overlays_on_top = True           # the surface never hides its own net

    def pole_polylines(self, obj):
        return control_net(obj)

    def claimChildren(self):
        obj = getattr(self, "Object", None)
        if obj is None:
            return []
        out = []
        for prop in self.source_properties:
            out += [o for o, _ in (getattr(obj, prop, None) or []) if o is not None]
        return out


class ViewProviderSectionSurface(_CurveSurfaceViewProvider):
    """View provider proxy (never rename: files store this class path)."""

    icon = "NurbsWB_SectionSurface"
    edit_text = "Edit section surface"
    source_properties = ("Sections",)

    def task_panel(self, obj):
        from nurbs_wb.gui.curve_surface_taskpanels import SectionSurfaceTaskPanel
        return SectionSurfaceTaskPanel(obj, via_edit=True)


class ViewProviderNetworkSurface(_CurveSurfaceViewProvider):
    """View provider proxy (never rename: files store this class path)."""

    icon = "NurbsWB_NetworkSurface"
    edit_text = "Edit network surface"
    source_properties = ("UCurves", "VCurves")

    def task_panel(self, obj):
        from nurbs_wb.gui.curve_surface_taskpanels import NetworkSurfaceTaskPanel
        return NetworkSurfaceTaskPanel(obj, via_edit=True)
