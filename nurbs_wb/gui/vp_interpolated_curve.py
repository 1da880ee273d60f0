"""View provider of the interpolated curve: icon, task panel on edit, control polygon.

The control polygon (poles joined by lines, poles as markers) and the data points are
Coin nodes added under the object's root node, each behind an ``SoSwitch`` driven by
the view properties ``ShowControlPolygon`` and ``ShowDataPoints``; ``updateData``
refreshes them whenever the Shape or the data points change.
"""
from nurbs_wb.features.base import add_properties
from nurbs_wb.gui.vp_base import (EditableViewProvider, markers_switch, polyline_switch,
                                 set_points, set_polylines, show)


def polygon_coordinates(obj):
    """Pole coordinates ``[(x, y, z)]`` of the object's curve (closed: first repeated)."""
    shape = getattr(obj, "Shape", None)
    if shape is None or shape.isNull() or not shape.Edges:
        return []
    curve = shape.Edges[0].Curve
    if not hasattr(curve, "getPoles"):
        return []
    poles = [(p.x, p.y, p.z) for p in curve.getPoles()]
    if curve.isPeriodic() and poles:
        poles.append(poles[0])
    return poles


class ViewProviderInterpolatedCurve(EditableViewProvider):
    """View provider proxy (never rename: files store this class path)."""

    icon = "NurbsWB_InterpolatedCurve"
    edit_text = "Edit interpolated curve"

    def __init__(self, vobj):
        _add_view_properties(vobj)
        vobj.Proxy = self

    # -- set-up ------------------------------------------------------------------------
    def attach(self, vobj):
        from pivy import coin
        super().attach(vobj)
        _add_view_properties(vobj)
        self.polygon_switch, self.polygon_coords, self.polygon_lines = polyline_switch(
            coin, (0.9, 0.35, 0.0), 1.5, pattern=0xF0F0, marker="SQUARE_FILLED_7_7")
        self.points_switch, self.points_coords = markers_switch(coin, (0.1, 0.2, 0.9))
        vobj.RootNode.addChild(self.polygon_switch)
        vobj.RootNode.addChild(self.points_switch)
        self._refresh(vobj.Object)
        self._apply_switches(vobj)

    def _apply_switches(self, vobj):
        if not hasattr(self, "polygon_switch"):
            return
        # the overlays hang under RootNode, so they follow the object's visibility here
        visible = bool(getattr(vobj, "Visibility", True))
        show(self.polygon_switch, visible and getattr(vobj, "ShowControlPolygon", False))
        show(self.points_switch, visible and getattr(vobj, "ShowDataPoints", False))

    def _refresh(self, obj):
        if not hasattr(self, "polygon_coords"):
            return
        poles = polygon_coordinates(obj)
        set_polylines(self.polygon_coords, self.polygon_lines, poles,
                      [len(poles)] if len(poles) > 1 else [])
        set_points(self.points_coords, [(v.x, v.y, v.z) for v in getattr(obj, "DataPoints", [])])

    # -- FreeCAD hooks -----------------------------------------------------------------
    def updateData(self, obj, prop):
        if prop in ("Shape", "DataPoints"):
            self._refresh(obj)

    def onChanged(self, vobj, prop):
        if prop in ("ShowControlPolygon", "ShowDataPoints", "Visibility"):
            self._apply_switches(vobj)

    def task_panel(self, obj):
        from nurbs_wb.gui.curve_taskpanel import CurveTaskPanel
        return CurveTaskPanel(obj, via_edit=True)


VIEW_PROPERTIES = (
    ("App::PropertyBool", "ShowControlPolygon", "Interpolated curve",
     "Show the poles and the control polygon"),
    ("App::PropertyBool", "ShowDataPoints", "Interpolated curve",
     "Show the data points the curve interpolates"),
)


def _add_view_properties(vobj):
    for name in add_properties(vobj, VIEW_PROPERTIES):   # both shown by default
        setattr(vobj, name, True)
