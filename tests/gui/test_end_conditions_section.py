"""GUI: the end-condition section of the curve panel (docs/methods.md#constraints): typed
tangents, an adjacent edge picked in the 3D view for a G2 join (the continuity measured and
shown), the seam of a closed curve, tangent edges, the 264 px width, and the handles."""
import FreeCAD
import FreeCADGui
import Part

import guihelpers

V = FreeCAD.Vector
POINTS = ((0, 0), (12, 9), (25, 13), (38, 9), (50, 0))


def point_sketch(doc, pts=POINTS):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", "Points")
    for x, y in pts:
        sk.addGeometry(Part.Point(V(x, y, 0)))
    doc.recompute()
    return sk


def arc_ending_at_first_point(doc):
    """An arc of radius 20 whose last point is the curve's first point (0, 0)."""
    arc = doc.addObject("Part::Feature", "Lead")
    circle = Part.Circle(V(0, -20, 0), V(0, 0, 1), 20)      # (0, 0) at angle pi/2
    arc.Shape = Part.Edge(Part.ArcOfCircle(circle, 0.9, 1.5707963267948966))
    doc.recompute()
    return arc


class EndConditionsGui(guihelpers.GuiTestCase):

    document_name = "EndConditionsGui"
    command_module = "nurbs_wb.gui.curve_commands"

    def _panel(self):
        sk = point_sketch(self.doc)
        FreeCADGui.Selection.addSelection(sk)
        FreeCADGui.runCommand("NurbsWB_InterpolateCurve")
        guihelpers.process_events()
        panel = self.commands["NurbsWB_InterpolateCurve"].last_panel
        self.assertIsNotNone(panel)
        return panel.obj, panel

    def test_pick_adjacent_edge_in_the_3d_view_gives_a_g2_join(self):
        lead = arc_ending_at_first_point(self.doc)
        obj, panel = self._panel()
        start = panel.ends.ends[0]
        start.condition.setCurrentIndex(start.condition.findData("Curvature"))
        FreeCADGui.Selection.clearSelection()
        start.source.setCurrentIndex(start.source.findData("Edge"))
        guihelpers.process_events()
        self.assertTrue(start.rows["edge"][1].isVisibleTo(panel.form))
        self.assertFalse(start.rows["tangent"][1].isVisibleTo(panel.form))
        self.assertTrue(start.pick.isChecked())   # waits for a pick in the 3D view ...
        self.assertTrue(start.picker.active)
        self.assertEqual(obj.StartFrom, "Estimated")   # ... and sets nothing before it
        self.assertTrue(obj.isValid(), obj.getStatusString())
        FreeCADGui.Selection.addSelection(self.doc.Name, lead.Name, "Edge1")
        guihelpers.process_events()
        self.assertFalse(start.picker.active)
        self.assertFalse(start.pick.isChecked())
        self.assertEqual(obj.StartEdge[0].Name, lead.Name)
        self.assertEqual((obj.StartCondition, obj.StartFrom), ("Curvature", "Edge"))
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertIn("Lead.Edge1", start.edge.text())
        self.assertLess(obj.JoinGaps[0], 1e-12 * obj.Shape.Length)
        self.assertLess(obj.JoinAngles[0], 1e-8)                    # degrees
        self.assertLess(obj.JoinCurvatureDifferences[0], 1e-9)
        self.assertTrue(start.join.text().startswith("start: G2"), start.join.text())
        self.assertIn("Join start: G2", panel.info.toPlainText())
        self.assertTrue(panel.accept())
        guihelpers.process_events()
        obj = self.undo_redo(obj.Name)
        self.assertEqual(obj.StartFrom, "Edge")

    def test_typed_tangent_fields_and_a_far_edge_refused(self):
        far = self.doc.addObject("Part::Feature", "Far")
        far.Shape = Part.makeLine(V(200, 0, 0), V(300, 0, 0))
        self.doc.recompute()
        obj, panel = self._panel()
        end = panel.ends.ends[1]
        end.source.setCurrentIndex(end.source.findData("Typed"))
        guihelpers.process_events()
        self.assertTrue(end.rows["tangent"][1].isVisibleTo(panel.form))
        self.assertTrue(obj.isValid(), obj.getStatusString())     # starts from the curve's
        self.assertGreater(obj.EndTangent.Length, 0.99)             # own end tangent
        for spin, value in zip(end.tangent, (1.0, -1.0, 0.0)):
            spin.setValue(value)
        end.tangent[2].editingFinished.emit()
        guihelpers.process_events()
        self.assertEqual(obj.EndFrom, "Typed")
        self.assertEqual((obj.EndTangent.x, obj.EndTangent.y), (1.0, -1.0))
        self.assertTrue(obj.isValid(), obj.getStatusString())
        t = obj.Shape.Edges[0].tangentAt(obj.Shape.Edges[0].LastParameter)
        self.assertLess((t - V(1, -1, 0).normalize()).Length, 1e-9)
        # an edge that does not touch the end: a clear message, the last good curve kept
        end.condition.setCurrentIndex(end.condition.findData("Curvature"))
        with guihelpers.expected_errors():
            end.picked((far, ["Edge1"]))
        self.assertFalse(obj.isValid())
        self.assertIn("does not touch", obj.getStatusString())
        self.assertIn("does not touch", panel.info.toPlainText())
        panel.reject()
        guihelpers.process_events()
        self.assertEqual([o for o in self.doc.Objects if o.Name.startswith("Interpolated")],
                         [])

    def test_section_fits_the_combo_view_and_follows_closed(self):
        obj, panel = self._panel()
        self.assertLessEqual(panel.ends.widget.minimumSizeHint().width(), 264 - 24)
        self.assertTrue(panel.ends.ends[0].box.isEnabled())
        self.assertFalse(panel.ends.seam_row.isVisibleTo(panel.form))
        box = panel.combos["Parameterisation"]     # the loop closes with a sharp turn
        box.setCurrentIndex(box.findText("CL"))
        panel.checks["Closed"].setChecked(True)
        guihelpers.process_events()
        self.assertFalse(panel.ends.ends[0].box.isEnabled())
        self.assertTrue(panel.ends.seam_row.isVisibleTo(panel.form))
        panel.ends.seam.setValue(3)
        panel.ends.seam.editingFinished.emit()
        guihelpers.process_events()
        self.assertEqual(obj.Seam, 3)
        self.assertTrue(obj.isValid(), obj.getStatusString())
        p0 = obj.Shape.Edges[0].valueAt(obj.Shape.Edges[0].FirstParameter)
        self.assertLess((p0 - V(25, 13, 0)).Length, 1e-9)

    def test_tangent_edges_picked_show_handles(self):
        obj, panel = self._panel()
        guide = self.doc.addObject("Part::Feature", "Guide")
        guide.Shape = Part.makeLine(V(20, 13, 0), V(30, 13, 0))     # through point 3
        self.doc.recompute()
        sec = panel.ends
        sec.pick_tangent.setChecked(True)
        FreeCADGui.Selection.addSelection(self.doc.Name, guide.Name, "Edge1")
        guihelpers.process_events()
        sec.pick_tangent.setChecked(False)
        self.assertEqual(len(obj.TangentEdges), 1)
        self.assertTrue(obj.isValid(), obj.getStatusString())
        e = obj.Shape.Edges[0]
        u = e.Curve.parameter(V(25, 13, 0))
        self.assertLess((e.tangentAt(u) - V(1, 0, 0)).Length, 1e-9)
        vp = obj.ViewObject.Proxy
        self.assertEqual(vp.handles_coords.point.getNum(), 2 * len(obj.HandleBases))
        self.assertGreaterEqual(len(obj.HandleBases), 1)
        self.assertIn("1 tangent edge", sec.points_info.text())
        sec.clear_tangents.click()
        guihelpers.process_events()
        self.assertEqual(len(obj.TangentEdges), 0)
