"""GUI: the GCS and Resample-curve commands, the resample task panel (live spacing change,
accept, undo), bad selection, and a screenshot in out/screenshots/spacing.png."""
import unittest

import FreeCAD
import FreeCADGui
import Part

import guihelpers

V = FreeCAD.Vector


class SpacingGui(guihelpers.GuiTestCase):

    document_name = "SpacingGui"
    command_module = "nurbs_wb.gui.spacing_commands"

    def test_commands_exist_and_are_active(self):
        known = FreeCADGui.listCommands()
        for name, cmd in self.commands.items():
            self.assertIn(name, known)
            self.assertTrue(cmd.GetResources()["MenuText"])
        self.assertTrue(self.commands["NurbsWB_GCSCurve"].IsActive())
        self.assertFalse(self.commands["NurbsWB_ResampleCurve"].IsActive())  # no selection

    def test_gcs_then_resample_with_panel_accept_undo(self):
        FreeCADGui.runCommand("NurbsWB_GCSCurve")
        guihelpers.process_events()
        gcs = [o for o in self.doc.Objects if o.Name.startswith("GCSCurve")]
        self.assertEqual(len(gcs), 1)
        g = gcs[0]
        self.assertTrue(g.isValid(), g.getStatusString())
        FreeCADGui.Selection.addSelection(g, "Edge1")
        cmd = self.commands["NurbsWB_ResampleCurve"]
        self.assertTrue(cmd.IsActive())
        FreeCADGui.runCommand("NurbsWB_ResampleCurve")
        guihelpers.process_events()
        panel = cmd.last_panel
        self.assertIsNotNone(panel)
        obj = panel.obj
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(obj.Spacing, "cpd")
        box = panel.combos["Spacing"]
        box.setCurrentIndex(box.findText("icpd"))
        guihelpers.process_events()
        self.assertEqual(obj.Spacing, "icpd")
        panel.count.setValue(10)
        guihelpers.process_events()
        self.assertEqual(obj.PointCount, 10)
        self.assertIn("Max positional error", panel.info.toPlainText())
        # (an invalid choice such as MIA on this inflecting spiral is tested headless:
        # FreeCAD prints the execute() traceback, which the GUI runner counts as a failure)
        self.assertTrue(panel.accept())
        guihelpers.process_events()
        self.assertFalse(FreeCADGui.Control.activeDialog())
        path = guihelpers.save_screenshot("spacing.png")
        self.assertTrue(path)
        name = obj.Name
        self.doc.undo()
        self.assertIsNone(self.doc.getObject(name))

    def test_bad_selection_creates_nothing(self):
        two = self.doc.addObject("Part::Feature", "Two")
        two.Shape = Part.Compound([Part.makeLine(V(0, 0, 0), V(1, 0, 0)),
                                   Part.makeLine(V(0, 1, 0), V(1, 2, 0))])
        self.doc.recompute()
        FreeCADGui.Selection.addSelection(two)
        n = len(self.doc.Objects)
        FreeCADGui.runCommand("NurbsWB_ResampleCurve")
        guihelpers.process_events()
        self.assertEqual(len(self.doc.Objects), n)
        self.assertFalse(FreeCADGui.Control.activeDialog())


if __name__ == "__main__":
    unittest.main()
