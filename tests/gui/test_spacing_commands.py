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

    def _resample_panel(self):
        FreeCADGui.runCommand("NurbsWB_GCSCurve")
        guihelpers.process_events()
        g = [o for o in self.doc.Objects if o.Name.startswith("GCSCurve")][0]
        FreeCADGui.Selection.addSelection(g, "Edge1")
        cmd = self.commands["NurbsWB_ResampleCurve"]
        FreeCADGui.runCommand("NurbsWB_ResampleCurve")
        guihelpers.process_events()
        self.assertIsNotNone(cmd.last_panel)
        return cmd.last_panel

    def _enabled(self, panel):
        return {p: w.isEnabled() for p, w in panel.fields.items()}

    def test_panel_enables_the_fields_of_the_count_mode(self):
        from PySide import QtGui
        panel = self._resample_panel()
        obj = panel.obj
        self.assertEqual(obj.CountMode, "fixed")
        self.assertEqual((obj.PositionalTolerance, obj.CurvatureTolerance), (0.0, 0.0))
        self.assertEqual(self._enabled(panel), {"Count": True, "ExtraPerSection": False,
                                                "PositionalTolerance": False,
                                                "CurvatureTolerance": False})
        # 0 ("not used") is shown as a usable default, not 0.00000000
        shown = {p: box.value() for p, box in panel.tols.items()}
        self.assertGreater(shown["PositionalTolerance"], 0.0)
        self.assertGreater(shown["CurvatureTolerance"], 0.0)
        box = panel.combos["CountMode"]
        box.setCurrentIndex(box.findText("winding"))
        guihelpers.process_events()
        self.assertEqual(obj.CountMode, "winding")
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(self._enabled(panel), {"Count": False, "ExtraPerSection": True,
                                                "PositionalTolerance": False,
                                                "CurvatureTolerance": False})
        # tolerance mode with both tolerances 0: the shown defaults are applied
        box.setCurrentIndex(box.findText("tolerance"))
        guihelpers.process_events()
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(self._enabled(panel), {"Count": False, "ExtraPerSection": False,
                                                "PositionalTolerance": True,
                                                "CurvatureTolerance": True})
        self.assertAlmostEqual(obj.PositionalTolerance, shown["PositionalTolerance"])
        self.assertAlmostEqual(obj.CurvatureTolerance, shown["CurvatureTolerance"])
        self.assertIsNone(QtGui.QApplication.overrideCursor())   # busy cursor restored
        # "not used" curvature: the field shows 0 as "not used" and the property follows
        tol = panel.tols["CurvatureTolerance"]
        tol.setValue(0.0)
        tol.editingFinished.emit()
        guihelpers.process_events()
        self.assertEqual(obj.CurvatureTolerance, 0.0)
        self.assertEqual(tol.text(), "not used")
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertTrue(panel.accept())
        self.assertIsNone(QtGui.QApplication.overrideCursor())
        # reopened in tolerance mode: the fields show the values in use
        FreeCADGui.ActiveDocument.setEdit(obj.Name, 0)
        guihelpers.process_events()
        from nurbs_wb.gui.spacing_taskpanel import ResampleTaskPanel
        panel = ResampleTaskPanel.last_instance
        self.assertIs(panel.obj, obj)
        self.assertEqual(panel.tols["CurvatureTolerance"].value(), 0.0)
        self.assertAlmostEqual(panel.tols["PositionalTolerance"].value(),
                               obj.PositionalTolerance)
        self.assertTrue(panel.fields["PositionalTolerance"].isEnabled())
        panel.reject()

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
