"""View provider of the N-sided fill: icon, task panel on edit (double click)."""
import nurbs_wb


class ViewProviderNSidedFill:
    """View provider proxy (never rename: files store this class path)."""

    def __init__(self, vobj):
        vobj.Proxy = self

    def attach(self, vobj):
        self.Object = vobj.Object
        self.ViewObject = vobj

    def getIcon(self):
        return nurbs_wb.icon_path("NurbsWB_NSidedFill")

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        import FreeCADGui
        from nurbs_wb.gui.fill_taskpanel import FillTaskPanel
        FreeCADGui.Control.showDialog(FillTaskPanel(vobj.Object, via_edit=True))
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
        action = QtGui.QAction("Edit N-sided fill", menu)
        action.triggered.connect(lambda: self.doubleClicked(vobj))
        menu.addAction(action)

    def dumps(self):
        return None

    def loads(self, state):
        return None

    __getstate__ = dumps
    __setstate__ = loads
