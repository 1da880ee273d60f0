"""GUI: curvature, deviation and zebra maps on a neighbour-aware fill (docs/methods.md#analysis)
-- the commands, the task panel (map, range, reference, legend), the Coin nodes (per-vertex
colours, stripe texture, legend labels), screenshots under out/screenshots/analysis_*.png,
and a refused selection; the fill command with neighbour faces selected."""
import os
import unittest

import FreeCAD
import FreeCADGui

import guihelpers


def analyses(doc):
    return [o for o in doc.Objects if "ZebraCoordinates" in o.PropertiesList]


def _nodes(root, type_name):
    """Every node of Coin type ``type_name`` under ``root``."""
    from pivy import coin
    sa = coin.SoSearchAction()
    sa.setType(coin.SoType.fromName(type_name))
    sa.setInterest(coin.SoSearchAction.ALL)
    sa.apply(root)
    return [p.getTail() for p in sa.getPaths()]


class AnalysisGui(guihelpers.GuiTestCase):

    document_name = "AnalysisGui"
    command_module = "nurbs_wb.gui.analysis_commands"

    def _fill(self):
        from nurbs_wb.features.nsided_fill import make_nsided_fill
        from nurbs_wb.studies.fill_neighbours import hole, neighbour_object
        obj, names, fname, _ = neighbour_object(self.doc, hole("sphere", 5), "Around")
        fill = make_nsided_fill([(obj, n) for n in names], faces=[(obj, fname)], doc=self.doc)
        self.doc.recompute()
        return obj, fill

    def _shot(self, name):
        path = guihelpers.save_screenshot(name)
        self.assertTrue(os.path.isfile(path) and os.path.getsize(path) > 5000, path)

    def test_maps_zebra_legend_and_screenshots(self):
        from nurbs_wb.gui.analysis_taskpanel import AnalysisTaskPanel
        around, fill = self._fill()
        around.ViewObject.Visibility = False
        FreeCADGui.Selection.clearSelection()
        for i in range(len(fill.Shape.Faces)):
            FreeCADGui.Selection.addSelection(fill, "Face%d" % (i + 1))
        FreeCADGui.runCommand("NurbsWB_FaceAnalysis")
        guihelpers.process_events()
        objs = analyses(self.doc)
        self.assertEqual(len(objs), 1)
        ana = objs[0]
        self.assertTrue(ana.isValid(), ana.getStatusString())
        self.assertFalse(fill.ViewObject.Visibility)            # drawn over its source
        panel = AnalysisTaskPanel.last_instance
        root = ana.ViewObject.RootNode
        for mode, shot in (("Gaussian curvature", "analysis_gaussian.png"),
                           ("Mean curvature", "analysis_mean.png"),
                           ("Max abs curvature", "analysis_maxabs.png")):
            panel.combos["Mode"].setCurrentIndex(panel.combos["Mode"].findText(mode))
            guihelpers.process_events()
            self.assertEqual(ana.Mode, mode)
            mats = [m for m in _nodes(root, "SoMaterial") if m.diffuseColor.getNum() > 1]
            self.assertEqual(mats[0].diffuseColor.getNum(), ana.Vertices)
            colours = {tuple(round(c, 3) for c in mats[0].diffuseColor[i].getValue())
                       for i in range(0, ana.Vertices, 7)}
            self.assertGreater(len(colours), 10)                # a map, not one colour
            labels = [t.string.getValues()[0] for t in _nodes(root, "SoText2")]
            self.assertTrue(any(mode in t for t in labels), labels)
            self.assertTrue(any(t.startswith("%.4g" % ana.UsedMax) for t in labels), labels)
            self.assertEqual(len(labels), 5)
            self._shot(shot)
        # range controls: a given range clips the colours and the legend follows
        panel.range_edits["RangeMin"].setText("0")
        panel.set_float("RangeMin", panel.range_edits["RangeMin"])
        panel.range_edits["RangeMax"].setText("0.2")
        panel.set_float("RangeMax", panel.range_edits["RangeMax"])
        guihelpers.process_events()                 # the debounced preview
        self.assertFalse(ana.AutoRange)
        self.assertEqual((ana.UsedMin, ana.UsedMax), (0.0, 0.2))
        self.assertTrue(any(t.string.getValues()[0].startswith("0.2")
                            for t in _nodes(root, "SoText2")))
        self.assertFalse(panel.legend.pixmap().isNull())
        # deviation from the sphere the hole was cut from
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(around, "Face1")
        panel.checks["AutoRange"].setChecked(True)
        panel.take_selected_reference()
        guihelpers.process_events()
        self.assertEqual(ana.Mode, "Deviation")
        self.assertTrue(ana.isValid(), ana.getStatusString())
        self.assertLess(abs(ana.Minimum), 0.5)
        self._shot("analysis_deviation.png")
        self.assertTrue(panel.accept())
        guihelpers.process_events()
        # zebra stripes: a texture and one texture coordinate per vertex, no legend
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(fill)
        FreeCADGui.runCommand("NurbsWB_Zebra")
        guihelpers.process_events()
        zebra = [o for o in analyses(self.doc) if o.Mode == "Zebra"][0]
        self.assertTrue(zebra.isValid(), zebra.getStatusString())
        zroot = zebra.ViewObject.RootNode
        self.assertEqual(len(_nodes(zroot, "SoTexture2")), 1)
        tc = _nodes(zroot, "SoTextureCoordinate2")[0]
        self.assertEqual(tc.point.getNum(), zebra.Vertices)
        self.assertEqual([t for t in _nodes(zroot, "SoText2")], [])
        ana.ViewObject.Visibility = False
        self._shot("analysis_zebra.png")
        AnalysisTaskPanel.last_instance.accept()
        self.assertEqual(zebra.ViewObject.Proxy.getIcon().split("/")[-1],
                         "NurbsWB_FaceAnalysis.svg")
        self.undo_redo(zebra.Name)

    def test_commands_on_a_part_cylinder(self):
        """Zebra on the side of a ``Part::Cylinder`` (an indirect frame), then the curvature
        map on the whole object: both build, no message box; K = 0, H = -1/(2r) on the side."""
        from nurbs_wb.gui.analysis_taskpanel import AnalysisTaskPanel
        cyl = self.doc.addObject("Part::Cylinder", "Cylinder")
        self.doc.recompute()
        for sub, command in (("Face1", "NurbsWB_Zebra"), (None, "NurbsWB_FaceAnalysis")):
            FreeCADGui.Selection.clearSelection()
            if sub:
                FreeCADGui.Selection.addSelection(cyl, sub)
            else:
                FreeCADGui.Selection.addSelection(cyl)
            FreeCADGui.runCommand(command)
            guihelpers.process_events()
            self.assertEqual(guihelpers.close_message_boxes(), 0, command)
            obj = analyses(self.doc)[-1]
            self.assertTrue(obj.isValid(), obj.getStatusString())
            self.assertGreater(obj.Vertices, 50)
            AnalysisTaskPanel.last_instance.accept()
            guihelpers.process_events()
        obj.Mode = "Mean curvature"
        self.doc.recompute()
        self.assertAlmostEqual(obj.Minimum, -0.5 / cyl.Radius.Value, places=12)
        self.assertAlmostEqual(obj.Maximum, 0.0, places=12)

    def test_refused_selection_creates_nothing(self):
        around, fill = self._fill()
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(fill, "Edge1")
        FreeCADGui.runCommand("NurbsWB_FaceAnalysis")
        guihelpers.process_events()
        self.assertEqual(analyses(self.doc), [])
        self.assertFalse(FreeCADGui.Control.activeDialog())

    def test_fill_command_with_neighbour_faces(self):
        from nurbs_wb.studies.fill_neighbours import hole, neighbour_object
        obj, names, fname, _ = neighbour_object(self.doc, hole("torus outer", 3), "Around")
        FreeCADGui.Selection.clearSelection()
        for n in names:
            FreeCADGui.Selection.addSelection(obj, n)
        FreeCADGui.Selection.addSelection(obj, fname)
        FreeCADGui.runCommand("NurbsWB_NSidedFill")
        guihelpers.process_events()
        fills = [o for o in self.doc.Objects if "NeighbourG1AnglesDeg" in o.PropertiesList]
        self.assertEqual(len(fills), 1)
        fill = fills[0]
        self.assertTrue(fill.isValid(), fill.getStatusString())
        self.assertEqual(fill.Scheme, "Multi-span")
        self.assertLess(fill.MaxNeighbourG1AngleDeg, 1e-6)
        from nurbs_wb.gui.fill_taskpanel import FillTaskPanel
        panel = FillTaskPanel.last_instance
        self.assertIn("neighbour faces: max normal angle", panel.info.toPlainText())
        panel.no_faces.click()                   # multi-span without faces: still a fill
        guihelpers.process_events()
        self.assertEqual(list(fill.Faces), [])
        self.assertEqual(fill.MaxNeighbourG1AngleDeg, -1.0)
        self.assertTrue(panel.accept())


if __name__ == "__main__":
    unittest.main()
