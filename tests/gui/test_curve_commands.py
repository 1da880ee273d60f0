"""GUI: the Interpolate-curve command on a prepared selection, the task panel (live method
change, accept, undo, redo, edit + cancel), the parameter table, the file path, bad input,
and a screenshot with the control polygon in out/screenshots/curve.png."""
import os
from nurbs_wb.tempdirs import temporary_folder

import FreeCAD
import FreeCADGui
import Part

import guihelpers

V = FreeCAD.Vector
POINTS = ((0, 0), (12, 9), (25, 13), (38, 9), (50, 0), (62, -9), (75, -13))


def point_sketch(doc, pts=POINTS, name="PointSketch"):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", name)
    for x, y in pts:
        sk.addGeometry(Part.Point(V(x, y, 0)))
    doc.recompute()
    return sk


def curves(doc):
    return [o for o in doc.Objects if getattr(getattr(o, "Proxy", None), "Type", "")
            == "NurbsWB::InterpolatedCurve"]


class CurveGui(guihelpers.GuiTestCase):

    document_name = "CurveGui"
    command_module = "nurbs_wb.gui.curve_commands"

    def _run_interpolate(self):
        """Run the command as the toolbar does; returns (new curve or None, its panel)."""
        cmd = self.commands["NurbsWB_InterpolateCurve"]
        self.assertTrue(cmd.IsActive())
        FreeCADGui.runCommand("NurbsWB_InterpolateCurve")
        guihelpers.process_events()
        panel = cmd.last_panel
        return (panel.obj if panel else None), panel

    def test_command_taskpanel_accept_undo_redo_and_screenshot(self):
        sk = point_sketch(self.doc)
        FreeCADGui.Selection.addSelection(sk)
        obj, panel = self._run_interpolate()
        self.assertIsNotNone(obj)
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertTrue(FreeCADGui.Control.activeDialog())
        self.assertEqual(obj.NumberOfPoints, len(POINTS))
        self.assertEqual(obj.Parameterisation, "W1")
        # live method change in the panel
        box = panel.combos["Parameterisation"]
        box.setCurrentIndex(box.findText("CL"))
        box = panel.combos["Magnitudes"]
        box.setCurrentIndex(box.findText("TCL"))
        guihelpers.process_events()
        self.assertEqual((obj.Parameterisation, obj.Magnitudes), ("CL", "TCL"))
        self.assertTrue(obj.isValid())
        self.assertIn("same-system", panel.info.toPlainText())
        self.assertTrue(panel.accept())
        guihelpers.process_events()
        self.assertFalse(FreeCADGui.Control.activeDialog())
        # one undo step removes the curve, redo brings it back with the panel's choice
        obj = self.undo_redo(obj.Name)
        self.assertEqual(obj.Parameterisation, "CL")
        self.assertTrue(obj.isValid(), obj.getStatusString())
        # the control polygon is drawn with the curve's poles
        vp = obj.ViewObject.Proxy
        obj.ViewObject.ShowControlPolygon = True
        self.assertEqual(vp.poles_coords.point.getNum(), obj.Shape.Edges[0].Curve.NbPoles)
        self.assertEqual(vp.poles_switch.whichChild.getValue(), 0)
        self.assertEqual(vp.points_coords.point.getNum(), len(POINTS))
        FreeCADGui.Selection.clearSelection()
        path = guihelpers.save_screenshot("curve.png")
        self.assertGreater(os.path.getsize(path), 1000)
        obj.ViewObject.ShowControlPolygon = False
        self.assertEqual(vp.poles_switch.whichChild.getValue(), -1)

    def test_edit_reopens_panel_and_cancel_restores(self):
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        obj = make_interpolated_curve(point_sketch(self.doc), doc=self.doc)
        self.doc.recompute()
        poles = [tuple(p) for p in obj.Shape.Edges[0].Curve.getPoles()]
        FreeCADGui.ActiveDocument.setEdit(obj.Name, 0)
        guihelpers.process_events()
        self.assertTrue(FreeCADGui.Control.activeDialog())
        from nurbs_wb.gui import curve_taskpanel
        panel = curve_taskpanel.CurveTaskPanel.last_instance
        box = panel.combos["Knots"]
        box.setCurrentIndex(box.findText("averaged"))
        guihelpers.process_events()
        self.assertEqual(obj.Knots, "averaged")
        self.assertNotEqual([tuple(p) for p in obj.Shape.Edges[0].Curve.getPoles()], poles)
        panel.reject()
        guihelpers.process_events()
        self.assertFalse(FreeCADGui.Control.activeDialog())
        self.assertEqual(obj.Knots, "natural")
        self.assertEqual([tuple(p) for p in obj.Shape.Edges[0].Curve.getPoles()], poles)

    def test_selected_vertices_file_fallback_and_parameter_table(self):
        import Sketcher  # noqa: F401
        sk = self.doc.addObject("Sketcher::SketchObject", "Poly")
        corners = [V(0, 0, 0), V(10, 4, 0), V(20, 3, 0), V(30, 8, 0), V(40, 0, 0)]
        for a, b in zip(corners[:-1], corners[1:]):
            sk.addGeometry(Part.LineSegment(a, b))
        self.doc.recompute()
        for sub in ("Vertex1", "Vertex3", "Vertex5"):
            FreeCADGui.Selection.addSelection(self.doc.Name, sk.Name, sub)
        from nurbs_wb.gui.curve_commands import links_from_selection, points_from_selection
        self.assertEqual(len(links_from_selection()), 1)
        self.assertEqual(len(points_from_selection()), 3)
        obj, panel = self._run_interpolate()
        self.assertEqual(obj.NumberOfPoints, 3)
        self.assertTrue(panel.accept())
        # the data-parameter table
        FreeCADGui.Selection.addSelection(obj)
        show = self.commands["NurbsWB_ShowParameters"]
        self.assertTrue(show.IsActive())
        dialogs = show.Activated()
        self.assertEqual(dialogs[0].table.rowCount(), len(obj.DataParameters))
        self.assertEqual(float(dialogs[0].table.item(2, 0).text()), 1.0)     # s_k column
        dialogs[0].close()
        FreeCADGui.Selection.clearSelection()
        # nothing selected: the command asks for a file; Cancel removes the new curve
        path = os.path.join(temporary_folder("gui"), "pts.csv")
        with open(path, "w") as fh:
            fh.write("x,y,z\n0,0,0\n10,5,1\n20,0,2\n30,-4,3\n")
        cmd = self.commands["NurbsWB_InterpolateCurve"]
        cmd.ask_file = lambda: path
        try:
            n = len(curves(self.doc))
            obj2, panel2 = self._run_interpolate()
            self.assertEqual(obj2.NumberOfPoints, 4)
            self.assertEqual(len(curves(self.doc)), n + 1)
            panel2.reject()
            guihelpers.process_events()
            self.assertEqual(len(curves(self.doc)), n)
        finally:
            del cmd.ask_file

    def test_vertices_picked_alternately_on_two_objects_keep_pick_order(self):
        """Vertices picked A, B, A, B, A: the curve passes them in that order, also after
        save and reopen (getSelectionEx would group them per object)."""
        a = self.doc.addObject("Part::Feature", "RowA")
        a.Shape = Part.makePolygon([V(0, 0, 0), V(10, 0, 0), V(20, 0, 0)])
        b = self.doc.addObject("Part::Feature", "RowB")
        b.Shape = Part.makePolygon([V(5, 6, 0), V(15, 6, 0)])
        self.doc.recompute()
        picks = ((a, "Vertex1"), (b, "Vertex1"), (a, "Vertex2"), (b, "Vertex2"),
                 (a, "Vertex3"))
        for o, sub in picks:
            FreeCADGui.Selection.addSelection(self.doc.Name, o.Name, sub)
        expected = [o.Shape.getElement(sub).Point for o, sub in picks]
        obj, panel = self._run_interpolate()
        self.assertIsNotNone(obj)
        self.assertTrue(panel.accept())
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual([(o.Name, tuple(s)) for o, s in obj.Source],
                         [(o.Name, (sub,)) for o, sub in picks])
        got = list(obj.DataPoints)
        self.assertEqual(len(got), len(expected))
        for p, q in zip(got, expected):
            self.assertLess((p - q).Length, 1e-12)
        # a removed pick drops out, the rest keeps its order
        FreeCADGui.Selection.clearSelection()
        for o, sub in picks:
            FreeCADGui.Selection.addSelection(self.doc.Name, o.Name, sub)
        FreeCADGui.Selection.removeSelection(self.doc.Name, b.Name, "Vertex1")
        from nurbs_wb.gui.curve_commands import links_from_selection
        self.assertEqual([(o.Name, list(s)) for o, s in links_from_selection()],
                         [("RowA", ["Vertex1", "Vertex2"]), ("RowB", ["Vertex2"]),
                          ("RowA", ["Vertex3"])])
        FreeCADGui.Selection.clearSelection()
        obj = self.save_and_reopen(obj.Name, "pick_order.FCStd")
        obj.touch()
        self.doc.recompute()
        self.assertTrue(obj.isValid(), obj.getStatusString())
        for p, q in zip(obj.DataPoints, expected):
            self.assertLess((p - q).Length, 1e-12)

    def test_picks_inside_sketch_edit_mode_are_refused(self):
        """Edit-mode names number the sketch geometry: refused with the fix, nothing made."""
        sk = point_sketch(self.doc)
        FreeCADGui.ActiveDocument.setEdit(sk.Name, 0)
        guihelpers.process_events()
        try:
            FreeCADGui.Selection.clearSelection()
            for sub in ("Vertex2", "Vertex4"):
                FreeCADGui.Selection.addSelection(self.doc.Name, sk.Name, sub)
            n = len(self.doc.Objects)
            FreeCADGui.runCommand("NurbsWB_InterpolateCurve")
            guihelpers.process_events()
            self.assertEqual(len(self.doc.Objects), n)
            from nurbs_wb.gui import curve_commands
            box = curve_commands._open_dialogs[-1]
            self.assertIn("edit mode", box.text())
            box.close()
        finally:
            FreeCADGui.Selection.clearSelection()
            FreeCADGui.ActiveDocument.resetEdit()
            guihelpers.process_events()

    def test_bad_selection_reports_and_creates_nothing(self):
        sk = point_sketch(self.doc, pts=((0, 0),), name="OnePoint")
        FreeCADGui.Selection.addSelection(sk)
        n = len(self.doc.Objects)
        obj, _ = self._run_interpolate()
        self.assertIsNone(obj)
        self.assertEqual(len(self.doc.Objects), n)
        self.assertFalse(FreeCADGui.Control.activeDialog())
        from nurbs_wb.gui import curve_commands
        box = curve_commands._open_dialogs[-1]
        self.assertIn("at least 2 points", box.text())
        box.close()

    def test_draft_wire_and_bspline_sources(self):
        import Draft
        pts = [V(x, y, 0) for x, y in POINTS]
        wire = Draft.make_wire(pts)
        wire.Placement = FreeCAD.Placement(V(0, 0, 7), FreeCAD.Rotation(V(0, 0, 1), 90))
        spline = Draft.make_bspline(pts)
        self.doc.recompute()
        for src in (wire, spline):
            FreeCADGui.Selection.clearSelection()
            FreeCADGui.Selection.addSelection(src)
            obj, panel = self._run_interpolate()
            self.assertIsNotNone(obj, src.Name)
            self.assertTrue(panel.accept())
            self.assertTrue(obj.isValid(), obj.getStatusString())
            self.assertEqual(obj.NumberOfPoints, len(POINTS))
            glob = src.getGlobalPlacement().multVec(pts[2])
            self.assertLess((obj.DataPoints[2] - glob).Length, 1e-9)
        # the curve follows an edited Draft wire
        wire.Points = [V(x, y + 1.0, 0) for x, y in POINTS]
        self.doc.recompute()
        follower = [o for o in curves(self.doc) if o.Source[0][0] == wire][0]
        self.assertTrue(follower.isValid())
        self.assertLess((follower.DataPoints[0] - wire.getGlobalPlacement().multVec(
            V(0, 1, 0))).Length, 1e-9)

    def test_save_reopen_restores_view_provider(self):
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        from nurbs_wb.gui.vp_interpolated_curve import ViewProviderInterpolatedCurve
        obj = make_interpolated_curve(point_sketch(self.doc), doc=self.doc)
        obj.ViewObject.ShowControlPolygon = False
        self.doc.recompute()
        obj = self.save_and_reopen(obj.Name, "curve_gui.FCStd")
        vp = obj.ViewObject.Proxy
        self.assertIsInstance(vp, ViewProviderInterpolatedCurve)
        self.assertFalse(obj.ViewObject.ShowControlPolygon)
        self.assertTrue(os.path.isfile(vp.getIcon()))
        obj.touch()
        self.doc.recompute()
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(vp.poles_coords.point.getNum(), obj.Shape.Edges[0].Curve.NbPoles)
