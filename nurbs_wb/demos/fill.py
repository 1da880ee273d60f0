"""N-sided fill demo: G1 fills of a 3-, 5- and 7-sided hole bounded by B-spline edges, and a
multi-span fill G1 to the sphere around a 5-sided hole with its curvature map and zebra
stripes."""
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
    lines.extend(build_neighbour_fill(doc))
    return lines


def build_neighbour_fill(doc):
    """The 5-sided sphere hole of the fill-neighbours study, filled G1 to the sphere, with
    its Gaussian curvature map and zebra stripes over fill and sphere; report lines."""
    from nurbs_wb.features.face_analysis import make_face_analysis
    from nurbs_wb.features.nsided_fill import make_nsided_fill
    from nurbs_wb.studies.fill_neighbours import hole, neighbour_object
    group = doc.addObject("App::DocumentObjectGroup", "FillNeighbourDemo")
    around, names, face, _ = neighbour_object(doc, hole("sphere", 5), "SphereAroundHole")
    fill = make_nsided_fill([(around, n) for n in names], faces=[(around, face)], doc=doc,
                            name="FillNeighbours")
    group.addObject(around)
    group.addObject(fill)
    gauss = make_face_analysis([fill], mode="Gaussian curvature", doc=doc,
                               name="FillGaussianMap")
    zebra = make_face_analysis([fill, (around, face)], mode="Zebra", stripes=10, doc=doc,
                               EyeDirection=(-0.3, -0.5, 0.2), StripeAxis=(0.6, -0.5, -0.3),
                               name="FillZebra")
    for obj in (fill, gauss, zebra):
        if not obj.isValid():
            raise RuntimeError("%s is invalid: %s" % (obj.Name, obj.getStatusString()))
    return ["  neighbour-aware fill of a 5-sided hole in a sphere (R = 10): degree %d, "
            "%d poles; normal angle to the sphere %.2e deg (OCC), across spokes %.2e deg; "
            "sides kept to %.1e; Gaussian curvature %.4g..%.4g (sphere 0.01)"
            % (fill.Degree, sum(a * b for a, b in zip(fill.PatchPoles[::2], fill.PatchPoles[1::2])),
               fill.MaxNeighbourG1AngleDeg, fill.MaxInternalG1AngleDeg,
               max(fill.BoundaryApproximation), gauss.Minimum, gauss.Maximum)]
