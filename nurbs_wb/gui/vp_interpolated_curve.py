"""View provider of the interpolated curve: icon, task panel on edit, control polygon.

The control polygon (poles joined by lines, poles as markers) and the data points are
overlays driven by the view properties ``ShowControlPolygon`` and ``ShowDataPoints``
(:class:`nurbs_wb.gui.vp_base.PolesAndPointsViewProvider`).
"""
from nurbs_wb.gui.vp_base import PolesAndPointsViewProvider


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
    )
    shown_by_default = ("ShowControlPolygon", "ShowDataPoints")

    def pole_polylines(self, obj):
        poles = polygon_coordinates(obj)
        return poles, ([len(poles)] if len(poles) > 1 else [])

    def task_panel(self, obj):
        from nurbs_wb.gui.curve_taskpanel import CurveTaskPanel
        return CurveTaskPanel(obj, via_edit=True)
