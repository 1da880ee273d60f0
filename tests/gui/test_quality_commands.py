"""GUI: curvature comb (Coin display) on an interpolated curve and a sketch B-spline, the
toggle command, the analysis panel, and a screenshot in out/screenshots/comb.png."""
import os
import unittest

import FreeCAD
import FreeCADGui
import Part

import guihelpers


def interpolated_curve(doc):
    """The workbench's interpolated curve (W1 + FO) if available, else OCC's interpolant."""
    pts = [(x, 0.4 * (x - 2.5) ** 2 - 1.0, 0) for x in range(6)]
    try:
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
    except ImportError:
        bs = Part.BSplineCurve()
        bs.interpolate(Points=[FreeCAD.Vector(*p) for p in pts])
        obj = doc.addObject("Part::Feature", "Interpolated")
        obj.Shape = bs.toShape()
        return obj
    return make_interpolated_curve(points=pts, doc=doc)


def sketch_bspline(doc):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", "Sketch")
    sk.Placement = FreeCAD.Placement(FreeCAD.Vector(0, 3, 0), FreeCAD.Rotation())
    poles = [FreeCAD.Vector(*p) for p in ((0, 0, 0), (1, 2, 0), (3, -1, 0), (4, 1, 0), (6, 0, 0))]
    bs = Part.BSplineCurve()
    bs.buildFromPoles(poles, False, 3)
    sk.addGeometry(bs, False)
    return sk


class QualityGui(guihelpers.GuiTestCase):

    document_name = "QualityGui"

    def _teeth(self, comb):
        vp = comb.ViewObject.Proxy
        return vp.teeth_coords.point.getNum(), vp.env_lines.numVertices.getNum()

    def test_comb_on_interpolated_curve_and_sketch_with_screenshot(self):
        from nurbs_wb.features.curvature_comb import make_curvature_comb
        from nurbs_wb.gui.vp_curvature_comb import ViewProviderCurvatureComb
        curve = interpolated_curve(self.doc)
        sk = sketch_bspline(self.doc)
        self.doc.recompute()
        c1 = make_curvature_comb((curve, ["Edge1"]), density=60, doc=self.doc)
        c2 = make_curvature_comb((sk, ["Edge1"]), density=80, doc=self.doc)
        self.doc.recompute()
        for comb, n in ((c1, 60), (c2, 80)):
            self.assertTrue(comb.isValid(), comb.State)
            self.assertIsInstance(comb.ViewObject.Proxy, ViewProviderCurvatureComb)
            self.assertEqual(self._teeth(comb), (2 * n, 1))
        # follows its source: more samples, and a moved sketch moves the Coin points
        c2.Density = 40
        sk.Placement = FreeCAD.Placement(FreeCAD.Vector(0, 5, 0), FreeCAD.Rotation())
        self.doc.recompute()
        self.assertEqual(self._teeth(c2), (80, 1))
        y0 = c2.ViewObject.Proxy.teeth_coords.point.getValues()[0][1]
        self.assertAlmostEqual(y0, 5.0, places=6)
        guihelpers.process_events()
        path = guihelpers.save_screenshot("comb.png")
        self.assertGreater(os.path.getsize(path), 1000)

    def test_toggle_command_creates_and_removes(self):
        from nurbs_wb.features.curvature_comb import find_combs
        curve = interpolated_curve(self.doc)
        self.doc.recompute()
        FreeCADGui.Selection.addSelection(curve, "Edge1")
        FreeCADGui.runCommand("NurbsWB_ToggleCurvatureComb")
        combs = find_combs(curve, ["Edge1"], self.doc)
        self.assertEqual(len(combs), 1)
        self.assertTrue(combs[0].isValid())
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(curve, "Edge1")
        FreeCADGui.runCommand("NurbsWB_ToggleCurvatureComb")
        self.assertEqual(find_combs(curve, ["Edge1"], self.doc), [])
        self.doc.undo()                                 # one undo step restores the comb
        self.assertEqual(len(find_combs(curve, ["Edge1"], self.doc)), 1)

    def test_analysis_panel(self):
        from nurbs_wb.gui.analysis_panel import AnalysisPanel, OCC_CHOICE
        curve = interpolated_curve(self.doc)
        shifted = self.doc.addObject("Part::Feature", "Shifted")
        shifted.Shape = curve.Shape.translated(FreeCAD.Vector(0, 0, 0.2))
        self.doc.recompute()
        panel = AnalysisPanel(curve, "Edge1")
        self.assertEqual(panel.combo.currentText(), OCC_CHOICE)
        text = panel.text.toPlainText()
        self.assertIn("max positional error", text)
        self.assertIn("data parameters", text)
        pos = panel.result.positional
        self.assertLess(pos.max, 0.2)                   # vs OCC's interpolant: close
        self.assertLess(pos.errors[:, 0].max(), 1e-7)   # zero at the data points
        self.assertFalse(panel.plot.pixmap().isNull())
        idx = [i for i, (_, ref) in enumerate(panel.choices) if ref and ref[0] == shifted]
        panel.combo.setCurrentIndex(idx[0])             # reference offset by 0.2
        self.assertAlmostEqual(panel.result.positional.max, 0.2, places=4)
        FreeCADGui.Control.showDialog(panel)
        guihelpers.process_events()
        self.assertTrue(panel.reject())


if __name__ == "__main__":
    unittest.main()
