"""GUI: Fit curve and Fair curve on a prepared selection, their task panels (tolerance,
energy, degree, live preview, deviation plot, OCC on demand, accept, undo/redo, edit +
cancel), the coloured data points, a points file, bad selections, and a screenshot in
out/screenshots/fit.png."""
import os
import tempfile

import FreeCAD
import FreeCADGui
import Part

import guihelpers

from nurbs_wb.core.fit_samples import naca4

POINTS = naca4("2412", 121, noise=1e-4)


def point_sketch(doc, name="AirfoilPoints", points=POINTS):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", name)
    for p in points:
        sk.addGeometry(Part.Point(FreeCAD.Vector(*p)))
    doc.recompute()
    return sk


def wiggly_edge(doc):
    """A Part feature whose B-spline edge wiggles about a parabola (to be faired)."""
    pts = [FreeCAD.Vector(x, 0.3 * (x - 0.5) ** 2 + 0.004 * ((-1) ** i), 0)
           for i, x in enumerate([k / 20 for k in range(21)])]
    bs = Part.BSplineCurve()
    bs.interpolate(pts)
    obj = doc.addObject("Part::Feature", "Wiggly")
    obj.Shape = bs.toShape()
    doc.recompute()
    return obj


class FitGui(guihelpers.GuiTestCase):

    document_name = "FitGui"
    command_module = "nurbs_wb.gui.fit_commands"

    def _run(self, name):
        cmd = self.commands[name]
        self.assertTrue(cmd.IsActive())
        FreeCADGui.runCommand(name)
        guihelpers.process_events()
        panel = cmd.last_panel
        return (panel.obj if panel else None), panel

    def test_fit_curve_panel_accept_undo_redo_and_screenshot(self):
        sk = point_sketch(self.doc)
        FreeCADGui.Selection.addSelection(sk)
        obj, panel = self._run("NurbsWB_FitCurve")
        self.assertIsNotNone(obj)
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(obj.NumberOfDataPoints, len(POINTS))
        self.assertLessEqual(obj.MaxDeviation, obj.Tolerance)
        self.assertIn("poles", panel.info.toPlainText())
        self.assertIn("OCC approximate", panel.info.toPlainText())
        # tolerance typed in the panel: fewer poles for a larger tolerance
        poles = obj.NumberOfPoles
        panel.tolerance.setText("0.004")
        panel.tolerance_changed()
        guihelpers.process_events()
        self.assertAlmostEqual(obj.Tolerance, 0.004)
        self.assertLessEqual(obj.NumberOfPoles, poles)
        self.assertEqual(len(panel.plot.deviations), len(POINTS))
        # energy and degree from the panel
        box = panel.combos["Energy"]
        box.setCurrentIndex(box.findText("curvature"))
        panel.spins["Degree"].setValue(4)
        guihelpers.process_events()
        self.assertEqual((obj.Energy, obj.Degree), ("curvature", 4))
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertLessEqual(obj.MaxDeviation, obj.Tolerance)
        # OCC on demand
        panel.combos["CrossCheck"].setCurrentIndex(panel.combos["CrossCheck"].findText("Off"))
        guihelpers.process_events()
        self.assertEqual(obj.OCCPoles, -1)
        panel.occ_button.click()
        guihelpers.process_events()
        self.assertEqual(obj.CrossCheck, "On")
        self.assertGreater(obj.OCCPoles, 0)
        self.assertTrue(panel.accept())
        guihelpers.process_events()
        obj = self.undo_redo(obj.Name)
        self.assertEqual(obj.Energy, "curvature")
        self.assertTrue(obj.isValid(), obj.getStatusString())
        # the data points are drawn, coloured by deviation
        vp = obj.ViewObject.Proxy
        self.assertEqual(vp.points_coords.point.getNum(), len(POINTS))
        self.assertEqual(vp.points_material.diffuseColor.getNum(), len(POINTS))
        sk.ViewObject.Visibility = False
        FreeCADGui.ActiveDocument.ActiveView.viewTop()
        FreeCADGui.ActiveDocument.ActiveView.fitAll()
        path = guihelpers.save_screenshot("fit.png")
        self.assertGreater(os.path.getsize(path), 1000)
        # edit + cancel restores every property
        FreeCADGui.ActiveDocument.setEdit(obj.Name)
        guihelpers.process_events()
        from nurbs_wb.gui.fit_taskpanel import FitTaskPanel
        edit = FitTaskPanel.last_instance
        edit.combos["Energy"].setCurrentIndex(edit.combos["Energy"].findText("none"))
        guihelpers.process_events()
        self.assertEqual(obj.Energy, "none")
        edit.reject()
        guihelpers.process_events()
        self.assertEqual(obj.Energy, "curvature")

    def test_typed_end_vectors_in_the_panel(self):
        import math
        sk = point_sketch(self.doc)
        FreeCADGui.Selection.addSelection(sk)
        obj, panel = self._run("NurbsWB_FitCurve")
        self.assertTrue(obj.isValid(), obj.getStatusString())
        rows = panel.end_vectors
        self.assertFalse(any(row.isVisibleTo(panel.form) for _, row, _ in rows.values()))
        edge = obj.Shape.Edges[0]
        before = edge.tangentAt(edge.LastParameter)
        box = panel.combos["EndCondition"]
        self.assertEqual(box.itemText(box.findData("G1")), "Tangent (G1)")   # as Interpolate
        box.setCurrentIndex(box.findData("G1"))        # starts from the curve's own tangent
        guihelpers.process_events()
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertTrue(rows["EndTangent"][1].isVisibleTo(panel.form))
        self.assertFalse(rows["EndCurvature"][1].isVisibleTo(panel.form))
        self.assertLess((obj.EndTangent - before).Length, 1e-9)
        self.assertAlmostEqual(rows["EndTangent"][2][0].value(), round(before.x, 6), places=6)
        # a typed direction 20 degrees off: the fitted curve ends along it
        a = math.atan2(before.y, before.x) + math.radians(20)
        typed = (math.cos(a), math.sin(a), 0.0)
        spins = rows["EndTangent"][2]
        for spin, x in zip(spins, typed):
            spin.setValue(x)
        spins[0].editingFinished.emit()
        guihelpers.process_events()
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertLessEqual(obj.MaxDeviation, obj.Tolerance)
        edge = obj.Shape.Edges[0]
        t = edge.tangentAt(edge.LastParameter)
        self.assertLess(abs(t.x * typed[1] - t.y * typed[0]), 1e-4)   # parallel (to 4 digits)
        self.assertGreater(t.x * typed[0] + t.y * typed[1], 0.99)
        # G2: a typed curvature vector at the end is met
        box.setCurrentIndex(box.findData("G2"))
        guihelpers.process_events()
        self.assertTrue(rows["EndCurvature"][1].isVisibleTo(panel.form))
        self.assertTrue(obj.isValid(), obj.getStatusString())
        normal = (-typed[1], typed[0], 0.0)
        spins = rows["EndCurvature"][2]
        for spin, x in zip(spins, normal):
            spin.setValue(0.05 * x)                     # radius 20 mm
        spins[0].editingFinished.emit()
        guihelpers.process_events()
        self.assertTrue(obj.isValid(), obj.getStatusString())
        edge = obj.Shape.Edges[0]
        self.assertAlmostEqual(edge.curvatureAt(edge.LastParameter), 0.05, places=5)
        # a closed curve has no ends: the end choices are disabled, the vectors hidden
        panel.checks["Closed"].setChecked(True)
        guihelpers.process_events()
        self.assertFalse(box.isEnabled())
        self.assertFalse(any(row.isVisibleTo(panel.form) for _, row, _ in rows.values()))
        panel.checks["Closed"].setChecked(False)
        guihelpers.process_events()
        self.assertTrue(box.isEnabled())
        self.assertTrue(panel.accept())
        obj = self.undo_redo(obj.Name)
        self.assertEqual(obj.EndCondition, "G2")
        self.assertTrue(obj.isValid(), obj.getStatusString())

    def test_three_points_fit_at_degree_2(self):
        sk = point_sketch(self.doc, "Three", ((0, 0, 0), (10, 4, 0), (20, 0, 0)))
        FreeCADGui.Selection.addSelection(sk)
        obj, panel = self._run("NurbsWB_FitCurve")
        self.assertIsNotNone(obj, "three points: no curve and no panel")
        self.assertEqual(obj.Degree, 2)
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertTrue(panel.reject())

    def test_fit_curve_from_a_file(self):
        path = os.path.join(tempfile.mkdtemp(), "airfoil.csv")
        with open(path, "w") as f:
            f.write("x,y,z\n" + "\n".join("%.9g,%.9g,0" % (x, y) for x, y, _ in POINTS))
        cmd = self.commands["NurbsWB_FitCurve"]
        cmd.ask_file = staticmethod(lambda: path)
        try:
            obj, panel = self._run("NurbsWB_FitCurve")
        finally:
            del cmd.ask_file
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(obj.PointsFile, path)
        self.assertTrue(panel.accept())

    def test_fair_curve_panel(self):
        src = wiggly_edge(self.doc)
        FreeCADGui.Selection.addSelection(src, "Edge1")
        obj, panel = self._run("NurbsWB_FairCurve")
        self.assertIsNotNone(obj)
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertLess(obj.VariationAfter, obj.VariationBefore)
        panel.tolerance.setText("0.01")
        panel.tolerance_changed()
        box = panel.combos["StartContinuity"]
        box.setCurrentIndex(box.findData("G1"))
        guihelpers.process_events()
        self.assertEqual(obj.StartContinuity, "G1")
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertIn("->", panel.info.toPlainText())
        self.assertTrue(panel.accept())
        obj = self.undo_redo(obj.Name)
        self.assertTrue(obj.isValid())
        restored = self.save_and_reopen(obj.Name, "fair.FCStd")
        self.assertEqual(type(restored.Proxy).__name__, "FairedCurve")

    def test_fair_curve_panel_of_a_polyline(self):
        """A polyline edge has no energies before (its corner): the panel says why
        instead of showing 0."""
        bs = Part.BSplineCurve()
        bs.buildFromPolesMultsKnots([FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(10, 0, 0),
                                     FreeCAD.Vector(10, 10, 0)], [2, 1, 2], [0.0, 1.0, 2.0],
                                    False, 1)
        src = self.doc.addObject("Part::Feature", "Polyline")
        src.Shape = bs.toShape()
        self.doc.recompute()
        FreeCADGui.Selection.addSelection(src, "Edge1")
        obj, panel = self._run("NurbsWB_FairCurve")
        self.assertTrue(obj.isValid(), obj.getStatusString())
        text = panel.info.toPlainText()
        self.assertIn("bending energy not defined (corners: the curvature is concentrated "
                      "there) -> ", text)
        self.assertNotIn("inf", text)
        self.assertTrue(panel.accept())

    def test_fair_curve_needs_one_edge(self):
        circle = self.doc.addObject("Part::Circle", "Circle")
        self.doc.recompute()
        FreeCADGui.Selection.addSelection(circle)
        with guihelpers.expected_errors():
            obj, panel = self._run("NurbsWB_FairCurve")
        self.assertIsNone(obj)
        self.assertEqual([o.Name for o in self.doc.Objects], ["Circle"])

    def test_fair_curve_on_a_sketch_of_points_says_it_has_no_edge(self):
        sk = point_sketch(self.doc, "Dots", ((0, 0, 0), (5, 2, 0), (9, 0, 0)))
        FreeCADGui.Selection.addSelection(sk)
        with guihelpers.expected_errors():            # before: a traceback (no bounding box)
            obj, panel = self._run("NurbsWB_FairCurve")
        self.assertIsNone(obj)
        self.assertIn("Dots has no edge", guihelpers.report_view_text())
        self.assertEqual([o.Name for o in self.doc.Objects], ["Dots"])
