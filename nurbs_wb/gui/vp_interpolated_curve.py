"""View provider of the interpolated curve: icon, task panel on edit, control polygon.

The control polygon (poles joined by lines, poles as markers) and the data points are
Coin nodes added under the object's root node, each behind an ``SoSwitch`` driven by
the view properties ``ShowControlPolygon`` and ``ShowDataPoints``; ``updateData``
refreshes them whenever the Shape or the data points change.
"""
import nurbs_wb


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


class ViewProviderInterpolatedCurve:
    """View provider proxy (never rename: files store this class path)."""

    def __init__(self, vobj):
        _add_view_properties(vobj)
        vobj.Proxy = self

    # -- set-up ------------------------------------------------------------------------
    def attach(self, vobj):
        from pivy import coin
        self.Object = vobj.Object
        self.ViewObject = vobj
        _add_view_properties(vobj)
        self.polygon_switch = coin.SoSwitch()
        sep = coin.SoSeparator()
        self.polygon_color = coin.SoBaseColor()
        self.polygon_color.rgb.setValue(0.9, 0.35, 0.0)
        style = coin.SoDrawStyle()
        style.lineWidth = 1.5
        style.linePattern = 0xF0F0
        self.polygon_coords = coin.SoCoordinate3()
        self.polygon_lines = coin.SoLineSet()
        markers = coin.SoMarkerSet()
        markers.markerIndex = coin.SoMarkerSet.SQUARE_FILLED_7_7 \
            if hasattr(coin.SoMarkerSet, "SQUARE_FILLED_7_7") else 0
        for node in (self.polygon_color, style, self.polygon_coords, self.polygon_lines,
                     markers):
            sep.addChild(node)
        self.polygon_switch.addChild(sep)

        self.points_switch = coin.SoSwitch()
        psep = coin.SoSeparator()
        pcolor = coin.SoBaseColor()
        pcolor.rgb.setValue(0.1, 0.2, 0.9)
        self.points_coords = coin.SoCoordinate3()
        pmarkers = coin.SoMarkerSet()
        pmarkers.markerIndex = coin.SoMarkerSet.CIRCLE_FILLED_7_7 \
            if hasattr(coin.SoMarkerSet, "CIRCLE_FILLED_7_7") else 0
        for node in (pcolor, self.points_coords, pmarkers):
            psep.addChild(node)
        self.points_switch.addChild(psep)

        vobj.RootNode.addChild(self.polygon_switch)
        vobj.RootNode.addChild(self.points_switch)
        self._refresh(vobj.Object)
        self._apply_switches(vobj)

    def _apply_switches(self, vobj):
        if not hasattr(self, "polygon_switch"):
            return
        self.polygon_switch.whichChild = 0 if getattr(vobj, "ShowControlPolygon", False) else -1
        self.points_switch.whichChild = 0 if getattr(vobj, "ShowDataPoints", False) else -1

    def _refresh(self, obj):
        if not hasattr(self, "polygon_coords"):
            return
        poles = polygon_coordinates(obj)
        self.polygon_coords.point.deleteValues(0)
        if poles:
            self.polygon_coords.point.setValues(0, len(poles), poles)
        self.polygon_lines.numVertices.deleteValues(0)
        if len(poles) > 1:
            self.polygon_lines.numVertices.setValues(0, 1, [len(poles)])
        pts = [(v.x, v.y, v.z) for v in getattr(obj, "DataPoints", [])]
        self.points_coords.point.deleteValues(0)
        if pts:
            self.points_coords.point.setValues(0, len(pts), pts)

    # -- FreeCAD hooks -----------------------------------------------------------------
    def updateData(self, obj, prop):
        if prop in ("Shape", "DataPoints"):
            self._refresh(obj)

    def onChanged(self, vobj, prop):
        if prop in ("ShowControlPolygon", "ShowDataPoints"):
            self._apply_switches(vobj)

    def getIcon(self):
        return nurbs_wb.icon_path("NurbsWB_InterpolatedCurve")

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        import FreeCADGui
        from nurbs_wb.gui.curve_taskpanel import CurveTaskPanel
        FreeCADGui.Control.showDialog(CurveTaskPanel(vobj.Object, via_edit=True))
        return True

    def unsetEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        import FreeCADGui
        FreeCADGui.Control.closeDialog()
        return True

    def doubleClicked(self, vobj):
        import FreeCADGui
        if FreeCADGui.Control.activeDialog():
            return False
        FreeCADGui.ActiveDocument.setEdit(vobj.Object.Name, 0)
        return True

    def setupContextMenu(self, vobj, menu):
        from PySide import QtGui
        action = QtGui.QAction("Edit interpolated curve", menu)
        action.triggered.connect(lambda: self.doubleClicked(vobj))
        menu.addAction(action)

    def dumps(self):
        return None

    def loads(self, state):
        return None

    __getstate__ = dumps
    __setstate__ = loads


def _add_view_properties(vobj):
    if "ShowControlPolygon" not in vobj.PropertiesList:
        vobj.addProperty("App::PropertyBool", "ShowControlPolygon", "Interpolated curve",
                         "Show the poles and the control polygon")
        vobj.ShowControlPolygon = True
    if "ShowDataPoints" not in vobj.PropertiesList:
        vobj.addProperty("App::PropertyBool", "ShowDataPoints", "Interpolated curve",
                         "Show the data points the curve interpolates")
        vobj.ShowDataPoints = True
