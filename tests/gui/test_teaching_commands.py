"""GUI: teaching commands (control polygon, NURBS, conics, circle, least squares, teapot),
their view providers and icons, and screenshots of the teapot, conics and circle."""
import os
import unittest

import FreeCAD
import FreeCADGui

import guihelpers


class TeachingGui(guihelpers.GuiTestCase):

    document_name = "TeachingGui"

    def _new_objects(self, before):
        return [o for o in self.doc.Objects if o.Name not in before]

    def test_commands_registered_with_icons(self):
        from nurbs_wb.gui.teaching_commands import COMMANDS
        names = FreeCADGui.listCommands()
        for name, cmd in COMMANDS.items():
            self.assertIn(name, names)
            self.assertTrue(os.path.isfile(cmd.GetResources()["Pixmap"]), name)

    def test_bpt_import_type_registered(self):
        mods = FreeCAD.getImportType("bpt")
        mods = [mods] if isinstance(mods, str) else list(mods or [])
        self.assertIn("nurbs_wb.fc.bpt_import", mods)
        import importlib
        from nurbs_wb.features.bezier_patches import teapot_path
        importer = importlib.import_module("nurbs_wb.fc.bpt_import")
        obj = importer.insert(teapot_path(), self.doc.Name)
        guihelpers.process_events()
        self.assertEqual(len(obj.Shape.Faces), 32)

    def test_commands_create_valid_objects_one_undo_step_each(self):
        for name, count in (("NurbsWB_ControlPolygonCurve", 1), ("NurbsWB_NurbsCurve", 1),
                            ("NurbsWB_Conic", 4), ("NurbsWB_Circle", 1),
                            ("NurbsWB_Teapot", 1)):
            before = {o.Name for o in self.doc.Objects}
            FreeCADGui.runCommand(name)
            guihelpers.process_events()
            new = self._new_objects(before)
            self.assertEqual(len(new), count, name)
            for o in new:
                self.assertTrue(o.isValid(), "%s: %s" % (name, o.State))
                self.assertTrue(o.ViewObject.Proxy.getIcon().endswith(".svg"))
            self.doc.undo()
            self.assertEqual({o.Name for o in self.doc.Objects}, before, name)

    def test_control_polygon_from_selected_sketch_and_approximation(self):
        import Part
        import Sketcher  # noqa: F401
        sk = self.doc.addObject("Sketcher::SketchObject", "Sketch")
        pts = [(0, 0), (1, 2), (3, 3), (5, 2), (6, 0), (8, -1), (9, 1)]
        for a, b in zip(pts[:-1], pts[1:]):
            sk.addGeometry(Part.LineSegment(FreeCAD.Vector(*a, 0), FreeCAD.Vector(*b, 0)))
        self.doc.recompute()
        FreeCADGui.Selection.addSelection(sk)
        FreeCADGui.runCommand("NurbsWB_ControlPolygonCurve")
        curve = self.doc.getObject("ControlPolygonCurve")
        self.assertTrue(curve.isValid())
        self.assertEqual(len(curve.Shape.Edges[0].Curve.getPoles()), 7)
        self.assertIn(sk, curve.ViewObject.Proxy.claimChildren())
        FreeCADGui.runCommand("NurbsWB_ApproximateCurve")
        approx = self.doc.getObject("ApproximatedCurve")
        self.assertTrue(approx.isValid())
        self.assertEqual(approx.NumberOfPoles, 7)  # all 7 points: interpolation
        self.assertLess(approx.MaxResidual, 1e-9)
        approx.NumberOfPoles = 5
        self.doc.recompute()
        self.assertTrue(approx.isValid())
        self.assertGreater(approx.MaxResidual, 1e-6)

    def test_screenshots(self):
        from nurbs_wb.demos import teaching
        lines = teaching.build(self.doc, guihelpers.out_dir("screenshots"))
        shots = [l for l in lines if l.startswith("screenshot ")]
        self.assertEqual(len(shots), 3, lines)
        for l in shots:
            self.assertGreater(os.path.getsize(l.split(" ", 1)[1]), 1000)


if __name__ == "__main__":
    unittest.main()
