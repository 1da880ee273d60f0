"""View providers of the fitted and the faired curve: icon, task panel on edit, control
polygon, and (fitted curve) the data points coloured by their deviation: green at zero,
yellow at half the tolerance, red at the tolerance.
"""
from nurbs_wb.gui.vp_base import PolesAndPointsViewProvider, set_points
from nurbs_wb.gui.vp_interpolated_curve import polygon_coordinates


def deviation_colours(deviations, tolerance):
    """``[(r, g, b)]`` per point: green (0) -> yellow (tolerance/2) -> red (tolerance)."""
    out = []
    for d in deviations:
        f = min(max(d / tolerance, 0.0), 1.0) if tolerance > 0 else 0.0
        out.append((min(1.0, 2.0 * f), min(1.0, 2.0 * (1.0 - f)), 0.1))
    return out


class ViewProviderFairedCurve(PolesAndPointsViewProvider):
    """View provider proxy of the faired curve (never rename: files store this path)."""

    icon = "NurbsWB_FairedCurve"
    edit_text = "Edit faired curve"
    poles_property = "ShowControlPolygon"
    points_property = "DataPoints"
    poles_style = {"rgb": (0.9, 0.35, 0.0), "line_width": 1.5, "pattern": 0xF0F0,
                   "marker": "SQUARE_FILLED_7_7"}
    view_properties = (
        ("App::PropertyBool", "ShowControlPolygon", "Faired curve",
         "Show the poles and the control polygon"),
    )
    shown_by_default = ("ShowControlPolygon",)

    def pole_polylines(self, obj):
        poles = polygon_coordinates(obj)
        return poles, ([len(poles)] if len(poles) > 1 else [])

    def task_panel(self, obj):
        from nurbs_wb.gui.fit_taskpanel import FairTaskPanel
        return FairTaskPanel(obj, via_edit=True)


class ViewProviderFittedCurve(ViewProviderFairedCurve):
    """View provider proxy of the fitted curve (never rename: files store this path)."""

    icon = "NurbsWB_FittedCurve"
    edit_text = "Edit fitted curve"
    view_properties = (
        ("App::PropertyBool", "ShowControlPolygon", "Fitted curve",
         "Show the poles and the control polygon"),
        ("App::PropertyBool", "ShowDataPoints", "Fitted curve",
         "Show the data points coloured by their deviation (green 0, red the tolerance)"),
    )
    shown_by_default = ("ShowDataPoints",)

    def attach(self, vobj):
        from pivy import coin
        super().attach(vobj)
        # per-point colours on the data-point markers
        sep = self.points_switch.getChild(0)
        self.points_material = coin.SoMaterial()
        binding = coin.SoMaterialBinding()
        binding.value = coin.SoMaterialBinding.PER_VERTEX
        sep.insertChild(binding, 1)
        sep.insertChild(self.points_material, 1)
        self._refresh(vobj.Object)

    def _refresh(self, obj):
        super()._refresh(obj)
        material = getattr(self, "points_material", None)
        if material is None:
            return
        colours = deviation_colours(list(getattr(obj, "Deviations", [])),
                                    float(getattr(obj, "Tolerance", 0.0)))
        material.diffuseColor.deleteValues(0)
        if colours:
            material.diffuseColor.setValues(0, len(colours), colours)

    def updateData(self, obj, prop):
        if prop in ("Shape", "DataPoints", "Deviations"):
            self._refresh(obj)

    def task_panel(self, obj):
        from nurbs_wb.gui.fit_taskpanel import FitTaskPanel
        return FitTaskPanel(obj, via_edit=True)


__all__ = ["ViewProviderFittedCurve", "ViewProviderFairedCurve", "deviation_colours",
           "set_points"]
