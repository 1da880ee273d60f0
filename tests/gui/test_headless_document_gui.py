"""A document built headless (no view providers saved) gets its view providers in the GUI."""
import os
import subprocess
import tempfile
import unittest

import FreeCAD

import nurbs_wb

SCRIPT = r"""
import sys
sys.path.append({lib!r}); sys.path.insert(0, {root!r})
import FreeCAD
import nurbs_wb
doc = FreeCAD.newDocument("Headless")
pts = [(0, 0, 0), (10, 5, 0), (20, 7, 0), (30, 5, 0), (40, 0, 0)]
curve = nurbs_wb.make_interpolated_curve(points=pts, doc=doc)
comb = nurbs_wb.make_curvature_comb(curve, doc=doc)
spiral = nurbs_wb.make_gcs_curve(S=10.0, r=2.0, k0=0.4, k1=-0.4, doc=doc)
doc.recompute()
assert all(o.isValid() for o in doc.Objects)
doc.saveAs({path!r})
"""


class HeadlessDocumentGui(unittest.TestCase):

    def test_view_providers_attached_on_open(self):
        import FreeCADGui
        path = os.path.join(tempfile.mkdtemp(prefix="nurbswb-headless-"), "headless.FCStd")
        lib = "/usr/lib/freecad-python3/lib"
        code = SCRIPT.format(lib=lib, root=nurbs_wb.ROOT_DIR, path=path)
        env = dict(os.environ)
        env.pop("DISPLAY", None)
        res = subprocess.run(["/usr/bin/python3", "-c", code], capture_output=True, text=True,
                             env=env, timeout=300)
        self.assertEqual(res.returncode, 0, res.stderr[-2000:])
        doc = FreeCAD.openDocument(path)
        try:
            for name, vp in (("InterpolatedCurve", "ViewProviderInterpolatedCurve"),
                             ("CurvatureComb", "ViewProviderCurvatureComb"),
                             ("GCSCurve", "ViewProviderGCSCurve")):
                obj = doc.getObject(name)
                self.assertIsNotNone(obj, name)
                proxy = obj.ViewObject.Proxy
                self.assertEqual(type(proxy).__name__, vp, name)
            comb = doc.getObject("CurvatureComb").ViewObject
            self.assertEqual(comb.DisplayMode, "Comb")
            self.assertGreater(comb.Proxy.teeth_coords.point.getNum(), 10)
            curve = doc.getObject("InterpolatedCurve").ViewObject
            curve.Visibility = False
            self.assertEqual(curve.Proxy.poles_switch.whichChild.getValue(), -1)
            curve.Visibility = True
            self.assertEqual(curve.Proxy.poles_switch.whichChild.getValue(), 0)
            FreeCADGui.getDocument(doc.Name).ActiveView.fitAll()
        finally:
            FreeCAD.closeDocument(doc.Name)


if __name__ == "__main__":
    unittest.main()
