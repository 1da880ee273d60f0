"""View provider of the interpolated surface: icon, task panel on edit, control net and
data points (Coin nodes behind ``SoSwitch``es driven by ``ShowControlNet`` and
``ShowDataPoints``; refreshed by ``updateData`` when the Shape or the grid changes)."""
from nurbs_wb.features.base import add_properties
from nurbs_wb.gui.vp_base import (EditableViewProvider, markers_switch, polyline_switch,
                                 set_points, set_polylines, show)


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


class ViewProviderInterpolatedSurface(EditableViewProvider):
    """View provider proxy (never rename: files store this class path)."""

    icon = "NurbsWB_InterpolatedSurface"
    edit_text = "Edit interpolated surface"

    def __init__(self, vobj):
        _add_view_properties(vobj)
        vobj.Proxy = self

    def attach(self, vobj):
        from pivy import coin
        super().attach(vobj)
        _add_view_properties(vobj)
        self.net_switch, self.net_coords, self.net_lines = polyline_switch(coin,
                                                                           (0.85, 0.3, 0.1))
        self.points_switch, self.points_coords = markers_switch(coin, (0.1, 0.2, 0.9))
        vobj.RootNode.addChild(self.net_switch)
        vobj.RootNode.addChild(self.points_switch)
        self._refresh(vobj.Object)
        self._apply_switches(vobj)

    def _apply_switches(self, vobj):
        if not hasattr(self, "net_switch"):
            return
        # the overlays hang under RootNode, so they follow the object's visibility here
        visible = bool(getattr(vobj, "Visibility", True))
        show(self.net_switch, visible and getattr(vobj, "ShowControlNet", False))
        show(self.points_switch, visible and getattr(vobj, "ShowDataPoints", False))

    def _refresh(self, obj):
        if not hasattr(self, "net_coords"):
            return
        set_polylines(self.net_coords, self.net_lines, *control_net(obj))
        set_points(self.points_coords, [(v.x, v.y, v.z) for v in getattr(obj, "GridPoints", [])])

    def updateData(self, obj, prop):
        if prop in ("Shape", "GridPoints"):
            self._refresh(obj)

    def onChanged(self, vobj, prop):
        if prop in ("ShowControlNet", "ShowDataPoints", "Visibility"):
            self._apply_switches(vobj)

    def task_panel(self, obj):
        from nurbs_wb.gui.surface_taskpanel import SurfaceTaskPanel
        return SurfaceTaskPanel(obj, via_edit=True)

    def claimChildren(self):
        obj = getattr(self, "Object", None)
        if obj is None:
            return []
        return [o for o, _ in (obj.Source or []) if o is not None]


VIEW_PROPERTIES = (
    ("App::PropertyBool", "ShowControlNet", "Interpolated surface", "Show the poles' control net"),
    ("App::PropertyBool", "ShowDataPoints", "Interpolated surface",
     "Show the grid points the surface interpolates"),
)


def _add_view_properties(vobj):
    if "ShowDataPoints" in add_properties(vobj, VIEW_PROPERTIES):   # the net stays hidden
        vobj.ShowDataPoints = True
