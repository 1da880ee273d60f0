"""View provider of the interpolated curve: icon, task panel on edit, control polygon.

The control polygon (poles joined by lines, poles as markers) and the data points are
overlays driven by the view properties ``ShowControlPolygon`` and ``ShowDataPoints``
(:class:`nurbs_wb.gui.vp_base.PolesAndPointsViewProvider`); the imposed tangents (end
conditions and point constraints, docs/methods.md#constraints) are drawn as handles from
the data point to its Hermite control point (``HandleBases`` -> ``HandleTips``), driven by
``ShowHandles``.
"""
from nurbs_wb.gui.vp_base import (PolesAndPointsViewProvider, polyline_switch, set_polylines,
                                  show)

HANDLE_STYLE = {"rgb": (0.1, 0.65, 0.2), "line_width": 2.5, "marker": "DIAMOND_FILLED_7_7"}


def handle_polylines(obj):
    """``(points, counts)``: one two-point polyline per handle."""
    xyz = []
    for a, b in zip(getattr(obj, "HandleBases", []), getattr(obj, "HandleTips", [])):
        xyz += [(a.x, a.y, a.z), (b.x, b.y, b.z)]
    return xyz, [2] * (len(xyz) // 2)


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


class ViewProviderInterpolatedCurve(PolesAndPointsViewProvider):
    """View provider proxy (never rename: files store this class path)."""

    icon = "NurbsWB_InterpolatedCurve"
    edit_text = "Edit interpolated curve"
    poles_property = "ShowControlPolygon"
    points_property = "DataPoints"
    poles_style = {"rgb": (0.9, 0.35, 0.0), "line_width": 1.5, "pattern": 0xF0F0,
                   "marker": "SQUARE_FILLED_7_7"}
    view_properties = (
        ("App::PropertyBool", "ShowControlPolygon", "Interpolated curve",
         "Show the poles and the control polygon"),
        ("App::PropertyBool", "ShowDataPoints", "Interpolated curve",
         "Show the data points the curve interpolates"),
        ("App::PropertyBool", "ShowHandles", "Interpolated curve",
         "Show the imposed tangents as handles (to the Hermite control point)"),
    )
    shown_by_default = ("ShowControlPolygon", "ShowDataPoints", "ShowHandles")

    def attach(self, vobj):
        from pivy import coin
        self.handles_switch, self.handles_coords, self.handles_lines = polyline_switch(
            coin, **HANDLE_STYLE)
        vobj.RootNode.addChild(self.handles_switch)
        super().attach(vobj)

    def _refresh(self, obj):
        super()._refresh(obj)
        if hasattr(self, "handles_coords"):
            set_polylines(self.handles_coords, self.handles_lines, *handle_polylines(obj))

    def _apply_switches(self, vobj):
        super()._apply_switches(vobj)
        if hasattr(self, "handles_switch"):
            show(self.handles_switch, bool(getattr(vobj, "Visibility", True))
                 and bool(getattr(vobj, "ShowHandles", False)))

    def updateData(self, obj, prop):
        super().updateData(obj, prop)
        if prop in ("HandleBases", "HandleTips"):
            self._refresh(obj)

    def onChanged(self, vobj, prop):
        super().onChanged(vobj, prop)
        if prop == "ShowHandles":
            self._apply_switches(vobj)

    def pole_polylines(self, obj):
        poles = polygon_coordinates(obj)
        return poles, ([len(poles)] if len(poles) > 1 else [])

    def task_panel(self, obj):
        from nurbs_wb.gui.curve_taskpanel import CurveTaskPanel
        return CurveTaskPanel(obj, via_edit=True)
