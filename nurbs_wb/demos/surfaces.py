"""Surfaces demo: one sample grid (a skewed 6 x 6 torus patch, written as a CSV grid file)
interpolated with each twist method side by side, plus a surface whose rows are sketches.

Printed: the twists of each method, the corner mid-point errors against the Chapter 6
"true" surface of the same data, and the OCC cross-check deviations.
"""
import os

import numpy as np

from nurbs_wb.core.twist import CORNER_LABELS, TWIST_METHODS

SPACING = 7.0     # x offset between the side-by-side surfaces


def sample_grid():
    """6 x 6 points on a torus patch (R = 2, r = 0.5), skewed in the parameters."""
    from nurbs_wb.studies.chapter6 import demo_torus_grid
    return demo_torus_grid()


def deviation_maps(doc, surfaces):
    """One deviation map per twist surface against the true torus (shifted with it), all in
    one colour range; returns the report lines."""
    import FreeCAD
    import Part
    from nurbs_wb.features.face_analysis import make_face_analysis
    group = doc.addObject("App::DocumentObjectGroup", "Surfaces_TwistDeviation")
    maps = []
    for i, obj in enumerate(surfaces):
        ref = doc.addObject("Part::Feature", "TrueTorus_%d" % i)
        ref.Shape = Part.makeTorus(2.0, 0.5)
        ref.Placement = FreeCAD.Placement(FreeCAD.Vector(SPACING * i, 0, 0), FreeCAD.Rotation())
        m = make_face_analysis([obj], reference=[ref], mode="Deviation", doc=doc,
                               name="TwistDeviation_%s" % obj.Twist)
        maps.append(m)
        group.addObject(m)
    lo, hi = min(m.Minimum for m in maps), max(m.Maximum for m in maps)
    for m in maps:
        m.AutoRange, m.RangeMin, m.RangeMax = False, lo, hi
    doc.recompute()
    return ["  deviation from the true torus (maps Surfaces_TwistDeviation, one range "
            "%.3g..%.3g): %s" % (lo, hi, ", ".join(
                "%s %.3g..%.3g" % (m.Name.split("_")[-1], m.Minimum, m.Maximum) for m in maps))]


def _row_sketches(doc, group):
    import FreeCAD
    import Part
    import Sketcher  # noqa: F401
    sketches = []
    for i, z in enumerate((0.0, 0.8, 1.5, 2.5)):
        sk = doc.addObject("Sketcher::SketchObject", "SurfaceRow%d" % i)
        sk.Placement = FreeCAD.Placement(FreeCAD.Vector(0, -6.0, z), FreeCAD.Rotation())
        xs = np.linspace(0, 4, 6)
        ys = 0.4 * np.sin(xs + 0.7 * z)
        for k in range(5):
            sk.addGeometry(Part.LineSegment(FreeCAD.Vector(xs[k], ys[k], 0),
                                            FreeCAD.Vector(xs[k + 1], ys[k + 1], 0)), False)
        group.addObject(sk)
        sketches.append(sk)
    return sketches


def build(doc, out_dir):
    from nurbs_wb.io.grid_file import write_grid
    from nurbs_wb.features.interpolated_surface import make_interpolated_surface
    from nurbs_wb.studies import chapter6
    os.makedirs(out_dir, exist_ok=True)
    grid = sample_grid()
    path = os.path.join(out_dir, "torus_grid.csv")
    write_grid(path, grid)
    lines = ["Interpolated surfaces: skewed torus grid 6x6 (%s), W1 + FO, natural knots"
             % os.path.basename(path)]
    # the Chapter 6 errors of the same configuration (chord-length parameters there)
    errors = chapter6.corner_errors(chapter6.torus, "b")
    group = doc.addObject("App::DocumentObjectGroup", "Surfaces_TwistMethods")
    surfaces = []
    for i, method in enumerate(TWIST_METHODS):
        shifted = grid + np.array([SPACING * i, 0.0, 0.0])
        if i == 0:
            obj = make_interpolated_surface(file=path, doc=doc, twist=method,
                                            name="Surface_%s" % method)
        else:
            obj = make_interpolated_surface(grid=shifted, doc=doc, twist=method,
                                            name="Surface_%s" % method)
        doc.recompute()
        if not obj.isValid():
            raise RuntimeError("%s did not recompute: %s" % (obj.Name, obj.getStatusString()))
        group.addObject(obj)
        surfaces.append(obj)
        lines.append("  %-8s twists: %s" % (method, "; ".join(
            "%s (%.4g, %.4g, %.4g)" % (lab, t.x, t.y, t.z)
            for lab, t in zip(CORNER_LABELS, obj.Twists))))
        lines.append("  %-8s OCC cross-check max deviation %.3e (relative %.3e); Chapter 6 "
                     "corner errors (torus b, CL): %s"
                     % (method, obj.CrossCheckDeviation, obj.CrossCheckRelative,
                        ", ".join("%.2e" % e for e in errors[method])))
    lines.extend(deviation_maps(doc, surfaces))
    rows_group = doc.addObject("App::DocumentObjectGroup", "Surface_FromSketches")
    sketches = _row_sketches(doc, rows_group)
    doc.recompute()
    obj = make_interpolated_surface(source=sketches, doc=doc, row_mode="Resample",
                                    points_per_row=9, name="Surface_from_sketches")
    doc.recompute()
    if not obj.isValid():
        raise RuntimeError("%s did not recompute: %s" % (obj.Name, obj.getStatusString()))
    rows_group.addObject(obj)
    lines.append("  sketch rows: %d x %d grid, improved twists, OCC cross-check %.3e"
                 % (obj.Rows, obj.Columns, obj.CrossCheckDeviation))
    return lines
