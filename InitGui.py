# SPDX-License-Identifier: LGPL-2.1-or-later
# NURBS Interpolation Workbench: GUI start-up.  FreeCAD exec()s this file, so it defines
# the Workbench class only; every other import happens inside its methods.
import FreeCAD
import FreeCADGui


class NurbsWorkbench(FreeCADGui.Workbench):
    """Interpolated B-spline curves and surfaces with control over their quality."""

    MenuText = "NURBS Interpolation"
    ToolTip = ("Interpolated B-spline curves and surfaces through points: parameterisation, "
               "derivative magnitudes, knots, spacing, twists and continuity")

    def __init__(self):
        import nurbs_wb
        self.__class__.Icon = nurbs_wb.icon_path("NurbsWB")

    def Initialize(self):
        from nurbs_wb.gui import workbench
        workbench.initialize(self)

    def Activated(self):
        pass

    def Deactivated(self):
        pass

    def ContextMenu(self, recipient):
        from nurbs_wb.gui import workbench
        workbench.context_menu(self, recipient)

    def GetClassName(self):
        return "Gui::PythonWorkbench"


FreeCADGui.addWorkbench(NurbsWorkbench())
FreeCAD.__unit_test__ += ["nurbs_wb.gui_test_suite"]
