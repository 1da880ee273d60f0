"""View provider of the interpolated surface: icon, task panel on edit, control net and
data points (Coin nodes behind ``SoSwitch``es driven by ``ShowControlNet`` and
``ShowDataPoints``; refreshed by ``updateData`` when the Shape or the grid changes)."""
import FreeCAD

import nurbs_wb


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


class ViewProviderInterpolatedSurface:
    """View provider proxy (never rename: files store this class path)."""

    def __init__(self, vobj):
        _add_view_properties(vobj)
        vobj.Proxy = self

    def attach(self, vobj):
        from pivy import coin
        self.Object = vobj.Object
        self.ViewObject = vobj
        _add_view_properties(vobj)
        self.net_switch = coin.SoSwitch()
        sep = coin.SoSeparator()
        color = coin.SoBaseColor()
        color.rgb.setValue(0.85, 0.3, 0.1)
        style = coin.SoDrawStyle()
        style.lineWidth = 1.0
        self.net_coords = coin.SoCoordinate3()
        self.net_lines = coin.SoLineSet()
        for node in (color, style, self.net_coords, self.net_lines):
            sep.addChild(node)
        self.net_switch.addChild(sep)
        self.points_switch = coin.SoSwitch()
        psep = coin.SoSeparator()
        pcolor = coin.SoBaseColor()
        pcolor.rgb.setValue(0.1, 0.2, 0.9)
        self.points_coords = coin.SoCoordinate3()
        markers = coin.SoMarkerSet()
        markers.markerIndex = coin.SoMarkerSet.CIRCLE_FILLED_7_7 \
            if hasattr(coin.SoMarkerSet, "CIRCLE_FILLED_7_7") else 0
        for node in (pcolor, self.points_coords, markers):
            psep.addChild(node)
        self.points_switch.addChild(psep)
        vobj.RootNode.addChild(self.net_switch)
        vobj.RootNode.addChild(self.points_switch)
        self._refresh(vobj.Object)
        self._apply_switches(vobj)

    def _apply_switches(self, vobj):
        if not hasattr(self, "net_switch"):
            return
        self.net_switch.whichChild = 0 if getattr(vobj, "ShowControlNet", False) else -1
        self.points_switch.whichChild = 0 if getattr(vobj, "ShowDataPoints", False) else -1

    def _refresh(self, obj):
        if not hasattr(self, "net_coords"):
            return
        pts, lengths = control_net(obj)
        self.net_coords.point.deleteValues(0)
        self.net_lines.numVertices.deleteValues(0)
        if pts:
            self.net_coords.point.setValues(0, len(pts), pts)
            self.net_lines.numVertices.setValues(0, len(lengths), lengths)
        grid = [(v.x, v.y, v.z) for v in getattr(obj, "GridPoints", [])]
        self.points_coords.point.deleteValues(0)
        if grid:
            self.points_coords.point.setValues(0, len(grid), grid)

    def updateData(self, obj, prop):
        if prop in ("Shape", "GridPoints"):
            self._refresh(obj)

    def onChanged(self, vobj, prop):
        if prop in ("ShowControlNet", "ShowDataPoints"):
            self._apply_switches(vobj)

    def getIcon(self):
        return nurbs_wb.icon_path("NurbsWB_InterpolatedSurface")

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        import FreeCADGui
        from nurbs_wb.gui.surface_taskpanel import SurfaceTaskPanel
        FreeCADGui.Control.showDialog(SurfaceTaskPanel(vobj.Object, via_edit=True))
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
        action = QtGui.QAction("Edit interpolated surface", menu)
        action.triggered.connect(lambda: self.doubleClicked(vobj))
        menu.addAction(action)

    def claimChildren(self):
        obj = getattr(self, "Object", None)
        if obj is None:
            return []
        return [o for o, _ in (obj.Source or []) if o is not None]

    def dumps(self):
        return None

    def loads(self, state):
        return None

    __getstate__ = dumps
    __setstate__ = loads


def _add_view_properties(vobj):
    if "ShowControlNet" not in vobj.PropertiesList:
        vobj.addProperty("App::PropertyBool", "ShowControlNet", "Interpolated surface",
                         "Show the poles' control net")
        vobj.ShowControlNet = False
    if "ShowDataPoints" not in vobj.PropertiesList:
        vobj.addProperty("App::PropertyBool", "ShowDataPoints", "Interpolated surface",
                         "Show the grid points the surface interpolates")
        vobj.ShowDataPoints = True
