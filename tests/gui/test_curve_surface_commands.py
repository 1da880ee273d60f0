"""GUI: the Section surface and Network surface commands, their task panels (live preview,
OK / Cancel as one undo step), icons, refused selections, screenshots."""
import math
import unittest

import FreeCAD
import FreeCADGui
import Part

import guihelpers

V = FreeCAD.Vector


def circle_sketch(doc, name, z, r, angle=0.0):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.Placement = FreeCAD.Placement(V(0, 0, z), FreeCAD.Rotation(V(0, 0, 1), angle))
    sk.addGeometry(Part.Circle(V(0, 0, 0), V(0, 0, 1), r), False)
    return sk


def height(x, y):
    return 2 * math.sin(.3 * x) * math.cos(.25 * y)


def network_curve(doc, name, pts):
    c = Part.BSplineCurve()
    c.interpolate([V(*p) for p in pts])
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = c.toShape()
    return obj


def of_type(doc, check):
    return [o for o in doc.Objects if check(o)]


class CurveSurfaceGui(guihelpers.GuiTestCase):

    document_name = "CurveSurfaceGui"
    command_module = "nurbs_wb.gui.surface_commands"

    def setUp(self):
        super().setUp()
        self.doc.UndoMode = 1

    def _sections(self):
        sk = [circle_sketch(self.doc, "C%d" % k, z, r, 35.0 * k)
              for k, (z, r) in enumerate(((0, 2.0), (1.5, 1.3), (3.0, 2.2), (4.0, 1.0)))]
        self.doc.recompute()
        return sk

    def _network(self):
        xs, ys = (0, 5, 10), (0, 4, 10)
        grid = [float(t) for t in range(11)]
        u = [network_curve(self.doc, "U%d" % i, [(x, y, height(x, y)) for y in grid])
             for i, x in enumerate(xs)]
        v = [network_curve(self.doc, "V%d" % j, [(x, y, height(x, y)) for x in grid])
             for j, y in enumerate(ys)]
        self.doc.recompute()
        return u, v

    def test_section_surface_command_panel_undo_and_screenshot(self):
        from nurbs_wb.features.section_surface import is_section_surface
        from nurbs_wb.gui.curve_surface_taskpanels import SectionSurfaceTaskPanel
        from nurbs_wb.gui.vp_curve_surfaces import ViewProviderSectionSurface
        for sk in self._sections():
            FreeCADGui.Selection.addSelection(sk)
        obj = self.commands["NurbsWB_SectionSurface"].Activated()
        self.assertIsNotNone(obj)
        self.assertTrue(obj.isValid())
        self.assertIsInstance(obj.ViewObject.Proxy, ViewProviderSectionSurface)
        self.assertEqual(obj.ViewObject.Proxy.getIcon().split("/")[-1],
                         "NurbsWB_SectionSurface.svg")
        panel = SectionSurfaceTaskPanel.last_instance
        self.assertIn("Sections to surface (OCC)", panel.info.toPlainText())
        panel.checks["Ruled"].setChecked(True)
        guihelpers.process_events()                 # the debounced preview
        self.assertTrue(obj.Ruled and obj.isValid() and obj.DegreeUsed == 1)
        panel.checks["Ruled"].setChecked(False)
        panel.checks["Solid"].setChecked(True)
        guihelpers.process_events()
        self.assertEqual(obj.Shape.ShapeType, "Solid")
        panel.combos["Parameterisation"].setCurrentIndex(
            panel.combos["Parameterisation"].findText("CL"))
        guihelpers.process_events()
        self.assertEqual(obj.Parameterisation, "CL")
        self.assertLess(obj.SectionRelative, 1e-9)
        self.assertTrue(panel.accept())
        guihelpers.save_screenshot("section_surface.png")
        self.assertEqual(len(of_type(self.doc, is_section_surface)), 1)
        self.undo_redo(obj.Name)

    def test_cancel_removes_the_new_section_surface(self):
        from nurbs_wb.features.section_surface import is_section_surface
        from nurbs_wb.gui.curve_surface_taskpanels import SectionSurfaceTaskPanel
        for sk in self._sections():
            FreeCADGui.Selection.addSelection(sk)
        self.commands["NurbsWB_SectionSurface"].Activated()
        panel = SectionSurfaceTaskPanel.last_instance
        panel.spins["Degree"].setValue(2)
        self.assertTrue(panel.reject())
        guihelpers.process_events()
        self.assertEqual(of_type(self.doc, is_section_surface), [])

    def test_network_command_splits_the_selection_and_opens_the_panel(self):
        from nurbs_wb.features.network_surface import is_network_surface
        from nurbs_wb.gui.curve_surface_taskpanels import NetworkSurfaceTaskPanel
        u, v = self._network()
        for o in (v[1], u[0], v[0], u[2], u[1], v[2]):       # any order
            FreeCADGui.Selection.addSelection(o)
        obj = self.commands["NurbsWB_NetworkSurface"].Activated()
        self.assertIsNotNone(obj)
        self.assertTrue(obj.isValid())
        self.assertEqual(len(obj.UCurves) + len(obj.VCurves), 6)
        self.assertLess(obj.CurveRelative, 1e-9)
        panel = NetworkSurfaceTaskPanel.last_instance
        panel.combos["Reparameterisation"].setCurrentIndex(
            panel.combos["Reparameterisation"].findText("linear"))
        self.assertEqual(obj.Reparameterisation, "linear")
        self.assertTrue(obj.isValid())
        self.assertIn("Curves to surface (OCC)", panel.info.toPlainText())
        self.assertTrue(panel.accept())
        guihelpers.save_screenshot("network_surface.png")
        self.assertEqual(len(of_type(self.doc, is_network_surface)), 1)
        again = self.save_and_reopen(obj.Name)
        again.touch()
        self.doc.recompute()
        self.assertTrue(again.isValid())

    def test_refused_selections_create_nothing(self):
        from nurbs_wb.features.network_surface import is_network_surface
        from nurbs_wb.features.section_surface import is_section_surface
        u, v = self._network()
        v[1].Placement = FreeCAD.Placement(V(0, 0, 0.5), FreeCAD.Rotation())
        self.doc.recompute()
        for o in u + v:
            FreeCADGui.Selection.addSelection(o)
        with guihelpers.expected_errors():
            self.commands["NurbsWB_NetworkSurface"].Activated()
        guihelpers.process_events()
        self.assertEqual(of_type(self.doc, is_network_surface), [])
        self.assertFalse(FreeCADGui.Control.activeDialog())
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(u[0])
        with guihelpers.expected_errors():
            self.commands["NurbsWB_SectionSurface"].Activated()
        self.assertEqual(of_type(self.doc, is_section_surface), [])
        self.assertGreaterEqual(guihelpers.close_message_boxes(), 1)


if __name__ == "__main__":
    unittest.main()
