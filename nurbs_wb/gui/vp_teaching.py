"""View provider of the teaching objects (control-polygon curve, NURBS curve, conic,
circle, approximated curve, Bézier patches): the standard Part display plus the object's
own icon, thicker lines for curves, and the display-only construction of an object that
has one (``ConstructionPoints``/``ConstructionCounts`` polylines and the point
``PointAtParameter``: the de Casteljau / de Boor levels or the control polygon), drawn as
Coin overlays -- never part of the Shape.
"""
import nurbs_wb
from nurbs_wb.gui.vp_base import (ViewProviderBase, markers_switch, polyline_switch, set_points,
                                  set_polylines, show)

#: the object properties the construction overlay follows
CONSTRUCTION = ("ConstructionPoints", "ConstructionCounts", "PointAtParameter")


class TeachingViewProvider(ViewProviderBase):
    """Part view provider with an icon chosen per object kind (stored as a property)."""

    def __init__(self, vobj, icon="NurbsWB_ControlPolygonCurve"):
        vobj.addProperty("App::PropertyString", "IconName", "Teaching",
                         "Icon of the object in the tree")
        vobj.IconName = icon
        vobj.setEditorMode("IconName", 2)
        vobj.Proxy = self
        try:
            obj = vobj.Object
            if obj.isDerivedFrom("Part::Feature") and not icon.endswith(("Patches", "BPT",
                                                                          "Teapot")):
                vobj.LineWidth = 2.0
                vobj.PointSize = 5.0
        except Exception:  # a display property missing on some versions: keep defaults
            pass

    def attach(self, vobj):
        super().attach(vobj)
        if "ConstructionPoints" not in vobj.Object.PropertiesList:
            return
        from pivy import coin
        self.construction_switch, self.construction_coords, self.construction_lines = \
            polyline_switch(coin, (0.35, 0.35, 0.45), line_width=1.0, pattern=0xCCCC,
                            marker="CIRCLE_FILLED_5_5")
        self.point_switch, self.point_coords = markers_switch(coin, (0.85, 0.1, 0.1),
                                                              "CIRCLE_FILLED_9_9")
        vobj.RootNode.addChild(self.construction_switch)
        vobj.RootNode.addChild(self.point_switch)
        self._refresh(vobj.Object)

    def _refresh(self, obj):
        if not hasattr(self, "construction_coords"):
            return
        counts = list(obj.ConstructionCounts)
        pts = [(v.x, v.y, v.z) for v in obj.ConstructionPoints]
        if sum(counts) != len(pts):
            counts, pts = [], []
        set_polylines(self.construction_coords, self.construction_lines, pts, counts)
        p = obj.PointAtParameter
        set_points(self.point_coords, [(p.x, p.y, p.z)] if counts and
                   getattr(obj, "ShowDeCasteljau", False) else [])
        self._apply_visibility(obj.ViewObject)

    def _apply_visibility(self, vobj):
        if hasattr(self, "construction_switch"):
            visible = bool(getattr(vobj, "Visibility", True))
            show(self.construction_switch, visible)
            show(self.point_switch, visible)

    def updateData(self, obj, prop):
        if prop in CONSTRUCTION:
            self._refresh(obj)

    def onChanged(self, vobj, prop):
        if prop == "Visibility":
            self._apply_visibility(vobj)

    def getIcon(self):
        vobj = getattr(getattr(self, "Object", None), "ViewObject", None)
        name = getattr(vobj, "IconName", "") if vobj is not None else ""
        return nurbs_wb.icon_path(name or "NurbsWB_ControlPolygonCurve")

    def claimChildren(self):
        obj = getattr(self, "Object", None)
        links = getattr(obj, "Source", None) or []
        out = []
        for entry in links:
            target = entry[0] if isinstance(entry, tuple) else entry
            if target is not None and target.isDerivedFrom("Sketcher::SketchObject"):
                out.append(target)
        return out
