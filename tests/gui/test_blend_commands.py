"""GUI: the Blend-curve command on two selected edges (blend + comb, panel, continuity
change, accept, undo), edges re-picked in the panel, a bad selection, and a screenshot."""
import FreeCAD
import FreeCADGui
import Part

import guihelpers

V = FreeCAD.Vector


def two_edges(doc):
    arc = doc.addObject("Part::Feature", "Arc")
    arc.Shape = Part.Edge(Part.ArcOfCircle(Part.Circle(V(0, 0, 0), V(0, 0, 1), 10), -1.0, 0.0))
    bs = Part.BSplineCurve()
    bs.interpolate([V(30, 15, 0), V(45, 22, 0), V(60, 20, 5), V(75, 25, 5)])
    spline = doc.addObject("Part::Feature", "Spline")
    spline.Shape = bs.toShape()
    doc.recompute()
    return arc, spline


class BlendGui(guihelpers.GuiTestCase):

    document_name = "BlendGui"
    command_module = "nurbs_wb.gui.blend_commands"

    def test_blend_command_panel_accept_undo_and_screenshot(self):
        arc, spline = two_edges(self.doc)
        FreeCADGui.Selection.addSelection(self.doc.Name, arc.Name, "Edge1")
        FreeCADGui.Selection.addSelection(self.doc.Name, spline.Name, "Edge1")
        panel = self.run_command_panel("NurbsWB_BlendCurve")
        obj = panel.obj
        self.assertTrue(obj.isValid(), obj.getStatusString())
        combs = [o for o in self.doc.Objects if o.Name.startswith("CurvatureComb")]
        self.assertEqual(len(combs), 1)
        self.assertEqual(combs[0].Source[0].Name, obj.Name)
        self.assertEqual(obj.DegreeUsed, 5)
        box = panel.combos["EndContinuity"]
        box.setCurrentIndex(box.findText("G3"))
        guihelpers.process_events()
        self.assertEqual(obj.DegreeUsed, 6)
        self.assertIn("end: G3", panel.info.toPlainText())
        self.assertLess(obj.JoinG3Differences[1], 1e-9)
        self.assertLess(obj.JoinCurvatureDifferences[0], 1e-9)
        self.assertTrue(panel.accept())
        guihelpers.process_events()
        FreeCADGui.Selection.clearSelection()
        path = guihelpers.save_screenshot("blend.png")
        self.assertTrue(path)
        name = obj.Name
        self.doc.undo()
        self.doc.recompute()
        self.assertIsNone(self.doc.getObject(name))
        self.assertEqual([o for o in self.doc.Objects if o.Name.startswith("CurvatureComb")], [])

    def test_repick_an_edge_in_the_panel(self):
        arc, spline = two_edges(self.doc)
        line = self.doc.addObject("Part::Feature", "Line")
        line.Shape = Part.makeLine(V(40, -20, 0), V(60, -30, 0))
        self.doc.recompute()
        FreeCADGui.Selection.addSelection(self.doc.Name, arc.Name, "Edge1")
        FreeCADGui.Selection.addSelection(self.doc.Name, spline.Name, "Edge1")
        FreeCADGui.runCommand("NurbsWB_BlendCurve")
        guihelpers.process_events()
        panel = self.commands["NurbsWB_BlendCurve"].last_panel
        FreeCADGui.Selection.clearSelection()
        panel.pick_buttons["EndEdge"].setChecked(True)
        FreeCADGui.Selection.addSelection(self.doc.Name, line.Name, "Edge1")
        guihelpers.process_events()
        self.assertEqual(panel.obj.EndEdge[0].Name, line.Name)
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        self.assertIn("Line.Edge1", panel.edge_labels["EndEdge"].text())
        self.assertLessEqual(panel.form.minimumSizeHint().width(), 264)
        panel.reject()

    def test_one_edge_selected_reports_and_creates_nothing(self):
        arc, _ = two_edges(self.doc)
        FreeCADGui.Selection.addSelection(self.doc.Name, arc.Name, "Edge1")
        n = len(self.doc.Objects)
        with guihelpers.expected_errors():
            FreeCADGui.runCommand("NurbsWB_BlendCurve")
        guihelpers.process_events()
        self.assertEqual(len(self.doc.Objects), n)
        self.assertGreaterEqual(guihelpers.close_message_boxes(), 1)
