"""Demo part: a Generalised Cornu Spiral resampled by every spacing method, side by side.

The non-inflecting GCS of thesis Table 5.1 (8 points, so MIA applies too) is
created once per method, each copy shifted along x (all in the group "SpacingDemo",
around y = 150); each copy gets a resampled
curve (W1 + FO) whose label carries the measured maximum positional error.  The
inflecting spiral of Table 5.2 follows with CPD and ICPD (10 points).
"""
import FreeCAD

from nurbs_wb.core.methods import ids as method_ids
from nurbs_wb.features.gcs_curve import make_gcs_curve
from nurbs_wb.features.resampled_curve import make_resampled_curve

TABLE_5_1 = (1.393465, -0.952602, 0.000002, 20.587628)
TABLE_5_2 = (24.0, -0.58, 0.16, -0.65)


def _check(obj):
    if not obj.isValid():
        raise RuntimeError("%s is invalid: %s" % (obj.Label, obj.getStatusString()))


#: where the showcase sits in the shared demo document (away from the other parts)
ORIGIN = (0.0, 150.0)


def _row(doc, group, params, methods, n, offset, scale_label):
    lines = []
    for i, m in enumerate(methods):
        g = make_gcs_curve(doc=doc, **dict(zip(("S", "r", "k0", "k1"), params)))
        g.Placement = FreeCAD.Placement(
            FreeCAD.Vector(ORIGIN[0] + offset[0] * i, ORIGIN[1] + offset[1], 0),
            FreeCAD.Rotation())
        g.Label = "GCS_%s_%s" % (scale_label, m)
        doc.recompute()
        _check(g)
        r = make_resampled_curve((g, "Edge1"), spacing=m, count=n, doc=doc)
        doc.recompute()
        _check(r)
        r.Label = "%s_%s_%d_pts_err_%.2e" % (scale_label, m, n, r.MaxPositionalError)
        group.addObject(g)
        group.addObject(r)
        lines.append("%-10s %-9s N=%2d  max positional error %.4e  curvature %.2f %%  "
                     "condition %.1e" % (scale_label, m, r.PointCount, r.MaxPositionalError,
                                         r.MaxCurvatureError, r.Condition))
    return lines


def build(doc, out_dir):
    """Build the spacing showcase in ``doc``; returns printable lines."""
    lines = ["Spacing methods on the Table 5.1 GCS (8 points) and the Table 5.2 GCS "
             "(10 points), W1 + FO:"]
    group = doc.addObject("App::DocumentObjectGroup", "SpacingDemo")
    group.Label = "Spacing demo (thesis Ch.5)"
    lines += _row(doc, group, TABLE_5_1, method_ids("spacing"), 8, (1.5, 0.0), "T5.1")
    lines += _row(doc, group, TABLE_5_2, ("distance", "weighted", "cpd", "icpd"), 10,
                  (20.0, -20.0), "T5.2")
    doc.recompute()
    return lines
