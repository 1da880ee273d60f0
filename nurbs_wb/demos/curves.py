"""Demo part: interpolated curves from a sample sketch and sample files, several methods
side by side (overlaid on the same data, one colour each), with their OCC cross-checks."""
import os
import shutil

import FreeCAD
import Part
import Sketcher  # noqa: F401

from nurbs_wb.features.interpolated_curve import make_interpolated_curve

DATA_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
SKETCH_POINTS = ((0, 0), (12, 9), (25, 13), (38, 9), (50, 0), (62, -9), (75, -13), (88, -9),
                 (100, 0))
#: (label, options) of the curves built through the sketch
SKETCH_METHODS = (
    ("W1 + FO (thesis default)", dict()),
    ("CL + TCL", dict(parameterisation="CL", magnitudes="TCL")),
    ("Cent + TCL", dict(parameterisation="Cent", magnitudes="TCL")),
    ("CA + TAL", dict(parameterisation="CA", magnitudes="TAL")),
    ("ES + TCL", dict(parameterisation="ES", magnitudes="TCL")),
    ("FSimp + FSimp", dict(parameterisation="FSimp", magnitudes="FSimp")),
    ("W0 + Own", dict(parameterisation="W0", magnitudes="Own")),
    ("CL unconstrained", dict(parameterisation="CL", constrained=False)),
)
FILE_METHODS = (
    ("W1 + FO", dict()),
    ("W2c + FO", dict(parameterisation="W2c")),
    ("Cent + TCL, averaged knots", dict(parameterisation="Cent", magnitudes="TCL",
                                        knots="averaged")),
)
COLOURS = ((0.1, 0.2, 0.8), (0.8, 0.1, 0.1), (0.1, 0.6, 0.1), (0.8, 0.5, 0.0),
           (0.5, 0.1, 0.6), (0.0, 0.6, 0.6), (0.4, 0.4, 0.4), (0.9, 0.2, 0.6))


def sample_sketch(doc, name="SampleSketch"):
    """A sketch of 9 points on an S-shaped path (sketch points are data points)."""
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.Placement = FreeCAD.Placement(FreeCAD.Vector(0, -60, 0), FreeCAD.Rotation())
    for x, y in SKETCH_POINTS:
        sk.addGeometry(Part.Point(FreeCAD.Vector(x, y, 0)))
    return sk


def _line(obj, label):
    mag = ("tau0=%.4g tauM=%.4g" % tuple(obj.EndMagnitudes)) if len(obj.EndMagnitudes) \
        else "no end magnitudes"
    pole = ("pole diff %.2e" % obj.CrossCheckPoleDifference) \
        if obj.CrossCheckPoleDifference >= 0 else "shape only"
    return "  %-28s %2d poles, %s; OCC %s: max dev %.3e (rel %.2e), %s" % (
        label, obj.Shape.Edges[0].Curve.NbPoles, mag, obj.CrossCheckMode.split(" ")[0],
        obj.CrossCheckDeviation, obj.CrossCheckRelative, pole)


def _colour(obj, k):
    if FreeCAD.GuiUp and obj.ViewObject is not None:
        obj.ViewObject.LineColor = COLOURS[k % len(COLOURS)]
        obj.ViewObject.LineWidth = 2.0


def build(doc, out_dir):
    lines = []
    sk = sample_sketch(doc)
    doc.recompute()
    lines.append("Interpolated curves through sketch %s (%d points):" % (sk.Label,
                                                                     len(SKETCH_POINTS)))
    made = []
    for k, (label, options) in enumerate(SKETCH_METHODS):
        obj = make_interpolated_curve(sk, doc=doc, name="SketchCurve", **options)
        obj.Label = "Sketch curve: %s" % label
        _colour(obj, k)
        made.append((obj, label))

    data_dir = os.path.join(out_dir, "curve_data")   # the document links these copies
    os.makedirs(data_dir, exist_ok=True)
    csv_path = shutil.copy(os.path.join(DATA_DIR, "curve_points.csv"), data_dir)
    loop_path = shutil.copy(os.path.join(DATA_DIR, "closed_loop.txt"), data_dir)
    file_made = []
    for k, (label, options) in enumerate(FILE_METHODS):
        obj = make_interpolated_curve(file=csv_path, doc=doc, name="FileCurve", **options)
        obj.Label = "CSV curve: %s" % label
        _colour(obj, k)
        file_made.append((obj, label))
    loop = make_interpolated_curve(file=loop_path, doc=doc, name="ClosedCurve", closed=True,
                                   parameterisation="CL")
    loop.Label = "Closed curve (periodic, CL) from closed_loop.txt"
    doc.recompute()
    for obj, _ in made + file_made + [(loop, "")]:
        if not obj.isValid():
            raise RuntimeError("%s is invalid: %s" % (obj.Label, obj.getStatusString()))
    lines += [_line(obj, label) for obj, label in made]
    lines.append("Interpolated curves through %s (%d points, 3-D):"
                 % (os.path.basename(csv_path), file_made[0][0].NumberOfPoints))
    lines += [_line(obj, label) for obj, label in file_made]
    lines.append("Closed curve through %s:" % os.path.basename(loop_path))
    lines.append(_line(loop, "CL periodic"))
    return lines
