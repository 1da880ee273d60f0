"""View provider of the interpolated surface: icon, task panel on edit, control net and
data points (overlays driven by ``ShowControlNet`` and ``ShowDataPoints``,
:class:`nurbs_wb.gui.vp_base.PolesAndPointsViewProvider`), drawn on top of the surface so
that the surface never hides them."""
from nurbs_wb.gui.vp_base import PolesAndPointsViewProvider


def control_net(obj):
    """``(points [(x, y, z)], polyline lengths)`` of the poles' rows and columns."""
    shape = getattr(obj, "Shape", None)
    if shape is None or shape.isNull() or not shape.Faces:
        return [], []
    surf = shape.Faces[0].Surface
    if not hasattr(surf, "getPoles"):
        return [], []
    poles = [[(p.x, p.y, p.z) for p in row] for row in surf.getPoles()]
    pts, lengths = [], []
    for row in poles:
        pts.extend(row)
        lengths.append(len(row))
    for j in range(len(poles[0]) if poles else 0):
        pts.extend(row[j] for row in poles)
        lengths.append(len(poles))
    return pts, lengths


class ViewProviderInterpolatedSurface(PolesAndPointsViewProvider):
    """View provider proxy (never rename: files store this class path)."""

    icon = "NurbsWB_InterpolatedSurface"
    edit_text = "Edit interpolated surface"
    poles_property = "ShowControlNet"
    points_property = "GridPoints"
    view_properties = (
        ("App::PropertyBool", "ShowControlNet", "Interpolated surface",
         "Show the poles' control net"),
        ("App::PropertyBool", "ShowDataPoints", "Interpolated surface",
         "Show the grid points the surface interpolates"),
    )
    shown_by_default = ("ShowDataPoints",)          # the net stays hidden
    overlays_on_top = True

    def pole_polylines(self, obj):
        return control_net(obj)

    def task_panel(self, obj):
        from nurbs_wb.gui.surface_taskpanel import SurfaceTaskPanel
        return SurfaceTaskPanel(obj, via_edit=True)

    def claimChildren(self):
        obj = getattr(self, "Object", None)
        if obj is None:
            return []
        return [o for o, _ in (obj.Source or []) if o is not None]
