"""GUI: the Interpolate surface command from selected sketches, its task panel (live preview,
OK / Cancel as one undo step), the view provider's control net, and a screenshot."""
import os
import unittest

import FreeCAD
import FreeCADGui
import Part

import guihelpers


def row_sketch(doc, z, name):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.Placement = FreeCAD.Placement(FreeCAD.Vector(0, 0, z), FreeCAD.Rotation())
    pts = [FreeCAD.Vector(x, 0.3 * ((x - 2) ** 2) * (1 + 0.2 * z), 0) for x in range(5)]
    for a, b in zip(pts[:-1], pts[1:]):
        sk.addGeometry(Part.LineSegment(a, b), False)
    return sk


class SurfaceGui(unittest.TestCase):

    def setUp(self):
        guihelpers.activate_workbench()
        self.doc = FreeCAD.newDocument("SurfaceGui")
        self.doc.UndoMode = 1
        FreeCADGui.Selection.clearSelection()
        self.sketches = [row_sketch(self.doc, z, "Row%d" % i)
                         for i, z in enumerate((0.0, 1.0, 2.0, 3.5))]
        self.doc.recompute()

    def tearDown(self):
        if FreeCADGui.Control.activeDialog():
            FreeCADGui.Control.closeDialog()
        FreeCADGui.Selection.clearSelection()
        FreeCAD.closeDocument(self.doc.Name)

    def _surfaces(self):
        from nurbs_wb.features.interpolated_surface import is_interpolated_surface
        return [o for o in self.doc.Objects if is_interpolated_surface(o)]

    def _run_command(self):
        from nurbs_wb.gui.surface_commands import COMMANDS
        for sk in self.sketches:
            FreeCADGui.Selection.addSelection(sk)
        obj = COMMANDS["NurbsWB_InterpolateSurface"].Activated()
        self.assertIsNotNone(obj)
        return obj

    def test_command_panel_accept_is_one_undo_step(self):
        from nurbs_wb.gui.vp_interpolated_surface import ViewProviderInterpolatedSurface
        obj = self._run_command()
        self.assertTrue(obj.isValid(), obj.State)
        self.assertIsInstance(obj.ViewObject.Proxy, ViewProviderInterpolatedSurface)
        self.assertTrue(FreeCADGui.Control.activeDialog())
        dialog = _active_panel()
        dialog.combos["Twist"].setCurrentIndex(dialog.combos["Twist"].findText("adini"))
        self.assertEqual(obj.Twist, "adini")
        self.assertTrue(obj.isValid())
        self.assertIn("adini", dialog.info.toPlainText())
        dialog.net.setChecked(True)
        self.assertTrue(obj.ViewObject.ShowControlNet)
        self.assertGreater(obj.ViewObject.Proxy.poles_coords.point.getNum(), 0)
        self.assertTrue(dialog.accept())
        self.assertEqual(len(self._surfaces()), 1)
        self.doc.undo()
        self.assertEqual(len(self._surfaces()), 0)
        self.doc.redo()
        self.assertEqual(len(self._surfaces()), 1)

    def test_cancel_removes_the_new_surface(self):
        self._run_command()
        dialog = _active_panel()
        dialog.spins["DegreeU"].setValue(2)
        self.assertTrue(dialog.reject())
        self.assertEqual(len(self._surfaces()), 0)

    def test_edit_existing_and_screenshot(self):
        from nurbs_wb.features.interpolated_surface import make_interpolated_surface
        obj = make_interpolated_surface(source=self.sketches, doc=self.doc, twist="zero")
        self.doc.recompute()
        FreeCADGui.ActiveDocument.setEdit(obj.Name, 0)
        dialog = _active_panel()
        dialog.combos["Twist"].setCurrentIndex(dialog.combos["Twist"].findText("improved"))
        self.assertEqual(obj.Twist, "improved")
        self.assertTrue(dialog.reject())       # restores the property
        self.assertEqual(obj.Twist, "zero")
        guihelpers.process_events()
        path = guihelpers.save_screenshot("surface.png")
        self.assertGreater(os.path.getsize(path), 1000)


def _active_panel():
    """The SurfaceTaskPanel currently shown (registered by the command / setEdit)."""
    from nurbs_wb.gui import surface_taskpanel
    panel = surface_taskpanel.active_panel()
    assert panel is not None, "no surface task panel is open"
    return panel


if __name__ == "__main__":
    unittest.main()
