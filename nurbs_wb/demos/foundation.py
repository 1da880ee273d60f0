"""Foundation demo: curves through embedded sample points with FreeCAD's own interpolator.

Kept as the OCC baseline that the workbench's own methods are compared with.
"""
import math

SAMPLES = {
    "semicircle": [(math.cos(math.pi * k / 5), math.sin(math.pi * k / 5), 0.0) for k in range(6)],
    "wave": [(x * 0.5, math.sin(x * 0.5), 0.0) for x in range(13)],
    "helix": [(math.cos(t * 0.6), math.sin(t * 0.6), 0.15 * t) for t in range(12)],
}


def build(doc, out_dir):
    import FreeCAD
    import Part
    lines = []
    group = doc.addObject("App::DocumentObjectGroup", "OCC_Interpolation")
    for name, pts in SAMPLES.items():
        vecs = [FreeCAD.Vector(*p) for p in pts]
        curve = Part.BSplineCurve()
        curve.interpolate(Points=vecs)
        obj = doc.addObject("Part::Feature", "OCC_" + name)
        obj.Shape = curve.toShape()
        group.addObject(obj)
        lines.append("OCC interpolate %-10s %2d points -> %d poles, length %.4f"
                     % (name, len(pts), curve.NbPoles, obj.Shape.Length))
    return lines
