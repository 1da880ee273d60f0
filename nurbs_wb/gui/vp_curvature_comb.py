"""View provider of the curvature comb: teeth and envelope drawn with Coin nodes.

The comb object stores ``CombPoints``/``CombTips``/``CombCounts``; ``updateData`` rebuilds
two ``SoCoordinate3`` + ``SoLineSet`` pairs (teeth: point -> tip; envelope: the tips of each
curve joined) whenever they change, so the display follows its source on recompute.
"""
import FreeCAD

from nurbs_wb.gui.vp_base import ViewProviderBase, set_polylines


def comb_line_data(points, tips, counts):
    """Coordinates and ``numVertices`` for the teeth and the envelope polylines.

    Returns ``(teeth_xyz, teeth_counts, env_xyz, env_counts)`` as plain lists.
    """
    pts = [(v.x, v.y, v.z) for v in points]
    tps = [(v.x, v.y, v.z) for v in tips]
    teeth = [c for pair in zip(pts, tps) for c in pair]
    counts = [int(n) for n in counts if int(n) > 0]
    if sum(counts) != len(tps):
        counts = [len(tps)] if tps else []
    return teeth, [2] * len(pts), tps, counts


class ViewProviderCurvatureComb(ViewProviderBase):
    """Coin display of a :class:`nurbs_wb.features.curvature_comb.CurvatureComb`."""

    icon = "NurbsWB_CurvatureComb"

    def __init__(self, vobj):
        vobj.addProperty("App::PropertyColor", "CombColor", "Comb", "Colour of the teeth")
        vobj.addProperty("App::PropertyColor", "EnvelopeColor", "Comb",
                         "Colour of the line joining the tooth tips")
        vobj.addProperty("App::PropertyFloat", "LineWidth", "Comb", "Line width in pixels")
        vobj.CombColor = (0.2, 0.4, 1.0)
        vobj.EnvelopeColor = (0.9, 0.1, 0.1)
        vobj.LineWidth = 1.0
        vobj.Proxy = self

    def attach(self, vobj):
        from pivy import coin
        super().attach(vobj)
        self.root = coin.SoSeparator()
        self.style = coin.SoDrawStyle()
        self.root.addChild(self.style)
        self.teeth_color = coin.SoBaseColor()
        self.teeth_coords, self.teeth_lines = coin.SoCoordinate3(), coin.SoLineSet()
        self.env_color = coin.SoBaseColor()
        self.env_coords, self.env_lines = coin.SoCoordinate3(), coin.SoLineSet()
        for node in (self.teeth_color, self.teeth_coords, self.teeth_lines,
                     self.env_color, self.env_coords, self.env_lines):
            self.root.addChild(node)
        vobj.addDisplayMode(self.root, "Comb")
        self._apply_style(vobj)
        self.rebuild(vobj.Object)

    def _apply_style(self, vobj):
        if not hasattr(self, "root"):
            return
        c = getattr(vobj, "CombColor", (0.2, 0.4, 1.0))
        e = getattr(vobj, "EnvelopeColor", (0.9, 0.1, 0.1))
        self.teeth_color.rgb.setValue(c[0], c[1], c[2])
        self.env_color.rgb.setValue(e[0], e[1], e[2])
        self.style.lineWidth = float(getattr(vobj, "LineWidth", 1.0) or 1.0)

    def rebuild(self, obj):
        """Refill the Coin nodes from the object's comb properties."""
        if not hasattr(self, "root") or not hasattr(obj, "CombTips"):
            return
        teeth, tcounts, env, ecounts = comb_line_data(obj.CombPoints, obj.CombTips,
                                                      obj.CombCounts)
        set_polylines(self.teeth_coords, self.teeth_lines, teeth, tcounts)
        set_polylines(self.env_coords, self.env_lines, env, ecounts)

    def updateData(self, obj, prop):
        if prop in ("CombTips", "CombPoints", "CombCounts"):
            self.rebuild(obj)

    def onChanged(self, vobj, prop):
        if prop in ("CombColor", "EnvelopeColor", "LineWidth"):
            self._apply_style(vobj)

    def getDisplayModes(self, vobj):
        return ["Comb"]

    def getDefaultDisplayMode(self):
        return "Comb"

    def setDisplayMode(self, mode):
        return mode


def attach_view_provider(obj):
    """Attach the comb view provider (GUI only); used after opening old documents."""
    if FreeCAD.GuiUp and obj.ViewObject is not None:
        ViewProviderCurvatureComb(obj.ViewObject)
