"""View provider of the teaching objects (control-polygon curve, NURBS curve, conic,
circle, approximated curve, Bézier patches): the standard Part display plus the object's
own icon, thicker lines for curves and the data points of approximations as markers.
"""
import nurbs_wb
from nurbs_wb.gui.vp_base import ViewProviderBase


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
