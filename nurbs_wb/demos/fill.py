"""N-sided fill demo: G1 fills of a 3-, 5- and 7-sided hole bounded by B-spline edges."""
from nurbs_wb.studies.chapter7 import boundary_feature


def build(doc, out_dir):
    from nurbs_wb.features.nsided_fill import make_nsided_fill
    lines = ["N-sided G1 fills (thesis §7.5, Kahmann's re-oriented G1):"]
    group = doc.addObject("App::DocumentObjectGroup", "NSidedFillDemo")
    for i, n in enumerate((3, 5, 7)):
        boundary = boundary_feature(doc, n, name="FillBoundary%d" % n)
        boundary.Placement.Base.x = 30.0 * i
        doc.recompute()
        edges = [(boundary, "Edge%d" % (k + 1)) for k in range(n)]
        fill = make_nsided_fill(edges, doc=doc, name="Fill%d" % n)
        group.addObject(boundary)
        group.addObject(fill)
        if not fill.isValid():
            raise RuntimeError("Fill%d is invalid" % n)
        lines.append(
            "  N=%d: %d faces; G1 angle across spokes %.2e deg (before %.1f deg); C0 gap %.1e; "
            "boundary kept to %.1e; det %.0f; %s"
            % (n, len(fill.Shape.Faces), fill.MaxInternalG1AngleDeg, fill.InitialMaxG1AngleDeg,
               fill.MaxInternalC0Gap, fill.MaxBoundaryDeviation, fill.Determinant,
               fill.G2Diagnostic.split(":")[0]))
    return lines
