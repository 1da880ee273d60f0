"""GUI: the N-sided fill command on a prepared edge selection, the task panel (live split
change, accept, undo, redo, edit + cancel), a refused selection, and a screenshot in
out/screenshots/nsided_fill.png."""
import math
import unittest

import FreeCAD
import FreeCADGui
import Part

import guihelpers


def boundary(doc, N=5, name="Boundary"):
    """Part::Feature with N single-span cubic B-spline edges around a lifted N-gon."""
    edges = []
    for k in range(N):
        pts = []
        for t in (0, 1 / 3, 2 / 3, 1):
            a = 2 * math.pi * (k + t) / N
            r = 10 * (1 + 0.08 * math.sin(math.pi * t))
            x, y = r * math.cos(a), r * math.sin(a)
            pts.append(FreeCAD.Vector(x, y, 0.03 * x * x - 0.02 * y * y + 0.1 * x))
        bs = Part.BSplineCurve()
        bs.buildFromPolesMultsKnots(pts, [4, 4], [0.0, 1.0], False, 3)
        edges.append(bs.toShape())
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = Part.Compound(edges)
    doc.recompute()
    return obj


def fills(doc):
    return [o for o in doc.Objects if "MaxInternalG1AngleDeg" in o.PropertiesList]


class FillGui(guihelpers.GuiTestCase):

    document_name = "FillGui"
    command_module = "nurbs_wb.gui.fill_commands"

    def _select_edges(self, obj, count):
        FreeCADGui.Selection.clearSelection()
        for i in range(count):
            FreeCADGui.Selection.addSelection(obj, "Edge%d" % (i + 1))

    def test_command_panel_accept_undo_redo_edit_cancel(self):
        from nurbs_wb.gui.fill_taskpanel import FillTaskPanel
        src = boundary(self.doc)
        self._select_edges(src, 5)
        cmd = self.commands["NurbsWB_NSidedFill"]
        self.assertTrue(cmd.IsActive())
        FreeCADGui.runCommand("NurbsWB_NSidedFill")
        guihelpers.process_events()
        objs = fills(self.doc)
        self.assertEqual(len(objs), 1)
        obj = objs[0]
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertTrue(FreeCADGui.Control.activeDialog())
        panel = FillTaskPanel.last_instance
        self.assertIs(panel.obj, obj)
        self.assertLess(obj.MaxInternalG1AngleDeg, 1e-5)
        self.assertIn("alpha", panel.info.toPlainText())
        # live change of the split parameters (consistent set: prod((1-s)/s) = 1)
        panel.splits.setText("0.4, 0.6, 0.5, 0.5, 0.5")
        panel._splits_changed()
        self.assertEqual(list(obj.SplitParameters), [0.4, 0.6, 0.5, 0.5, 0.5])
        self.assertTrue(obj.isValid())
        self.assertTrue(panel.accept())
        guihelpers.process_events()
        self.assertFalse(FreeCADGui.Control.activeDialog())
        guihelpers.save_screenshot("nsided_fill.png")
        # one undo step removes the fill, redo restores it with the split
        name = obj.Name
        obj = self.undo_redo(name)
        self.assertEqual(list(obj.SplitParameters), [0.4, 0.6, 0.5, 0.5, 0.5])
        # edit + cancel restores the properties
        FreeCADGui.ActiveDocument.setEdit(name, 0)
        guihelpers.process_events()
        panel = FillTaskPanel.last_instance
        panel.custom_centre.setChecked(True)
        for box, v in zip(panel.centre, (0.5, 0.2, 0.3)):
            box.setValue(v)
        self.assertTrue(obj.UseCentre)
        self.assertTrue(panel.reject())
        guihelpers.process_events()
        self.assertFalse(obj.UseCentre)
        self.assertTrue(obj.isValid())
        self.assertEqual(obj.ViewObject.Proxy.getIcon().split("/")[-1], "NurbsWB_NSidedFill.svg")

    def test_refused_selection_creates_nothing(self):
        src = boundary(self.doc)
        self._select_edges(src, 2)
        FreeCADGui.runCommand("NurbsWB_NSidedFill")
        guihelpers.process_events()
        self.assertEqual(fills(self.doc), [])
        self.assertFalse(FreeCADGui.Control.activeDialog())
        self._select_edges(src, 4)                 # open chain: refused, nothing left
        FreeCADGui.runCommand("NurbsWB_NSidedFill")
        guihelpers.process_events()
        self.assertEqual(fills(self.doc), [])
        self.assertFalse(FreeCADGui.Control.activeDialog())

    def test_invalid_settings_are_refused_in_the_panel(self):
        from nurbs_wb.gui.fill_taskpanel import FillTaskPanel
        src = boundary(self.doc)
        self._select_edges(src, 5)
        FreeCADGui.runCommand("NurbsWB_NSidedFill")
        guihelpers.process_events()
        panel = FillTaskPanel.last_instance
        panel.splits.setText("0.5, 0.5")          # wrong count: shown, not applied
        panel._splits_changed()
        self.assertTrue(panel.obj.isValid())
        self.assertEqual(list(panel.obj.SplitParameters), [])
        self.assertIn("ERROR", panel.info.toPlainText())
        self.assertIn("one split parameter per boundary curve", panel.info.toPlainText())
        panel.custom_centre.setChecked(True)      # centre outside the hole: refused too
        for box, v in zip(panel.centre, (30.0, 0.0, 0.0)):
            box.setValue(v)
        self.assertNotEqual(panel.obj.Centre.x, 30.0)
        self.assertTrue(panel.obj.isValid())
        self.assertIn("corner angle", panel.info.toPlainText())
        self.assertTrue(FreeCADGui.Control.activeDialog())
        panel.reject()
        guihelpers.process_events()
        self.assertEqual(fills(self.doc), [])

if __name__ == "__main__":
    unittest.main()
