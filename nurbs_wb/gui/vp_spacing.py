"""View providers of the GCS curve and the resampled curve (icons, edit panel, point size).

The resampled curve's shape holds its data points as vertices; the view provider
makes them visible (point size and colour) and opens
:class:`nurbs_wb.gui.spacing_taskpanel.ResampleTaskPanel` on edit.
"""
import nurbs_wb


class _BaseViewProvider:
    icon = "NurbsWB"

    def __init__(self, vobj):
        vobj.Proxy = self
        self._style(vobj)

    def _style(self, vobj):
        pass

    def attach(self, vobj):
        self.Object = vobj.Object
        self.ViewObject = vobj

    def getIcon(self):
        return nurbs_wb.icon_path(self.icon)

    def dumps(self):
        return None

    def loads(self, state):
        return None

    __getstate__ = dumps
    __setstate__ = loads


class ViewProviderGCSCurve(_BaseViewProvider):
    """View provider of :class:`nurbs_wb.features.gcs_curve.GCSCurve` (never rename)."""
    icon = "NurbsWB_GCSCurve"

    def _style(self, vobj):
        if hasattr(vobj, "LineWidth"):
            vobj.LineWidth = 2.0


class ViewProviderResampledCurve(_BaseViewProvider):
    """View provider of :class:`nurbs_wb.features.resampled_curve.ResampledCurve`."""
    icon = "NurbsWB_ResampledCurve"

    def _style(self, vobj):
        if hasattr(vobj, "PointSize"):
            vobj.PointSize = 7.0
        if hasattr(vobj, "PointColor"):
            vobj.PointColor = (0.85, 0.1, 0.1)
        if hasattr(vobj, "LineColor"):
            vobj.LineColor = (0.1, 0.25, 0.85)
        if hasattr(vobj, "LineWidth"):
            vobj.LineWidth = 2.0

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        import FreeCADGui
        from nurbs_wb.gui.spacing_taskpanel import ResampleTaskPanel
        FreeCADGui.Control.showDialog(ResampleTaskPanel(vobj.Object, via_edit=True))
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
        action = QtGui.QAction("Edit resampled curve", menu)
        action.triggered.connect(lambda: self.doubleClicked(vobj))
        menu.addAction(action)

    def claimChildren(self):
        return []
