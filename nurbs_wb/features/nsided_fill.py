"""Parametric N-sided fill: N G1-joined patches in an N-sided hole (thesis Ch. 7;
docs/methods.md#fill-nsided).

Two schemes: ``Bicubic`` — N bicubic Bézier patches, one cubic per side
(:func:`nurbs_wb.core.nsided.fill_nsided`); ``Multi-span`` — N B-spline patches that keep
the sides (docs/methods.md#fill-multispan) and are G1 to the neighbour faces given in
``Faces`` (docs/methods.md#fill-neighbours; core
:func:`nurbs_wb.core.nsided_bspline.fill_nsided_bspline`).

Input: N boundary edges forming a closed loop (any order and orientation), optionally the
faces around the hole.  Options: a custom centre, split parameters (one per edge, along the
edge's own direction; empty = 0.5), tolerances of the multi-span scheme.
Output: a sewn shell of N ``Part.BezierSurface`` faces and read-only measurements: α_k, β_k,
the determinant of the cyclic system, C0 gap / G1 angle / normal-curvature mismatch on every
internal (spoke) edge, the deviation of every boundary edge of the fill from its source edge
(cubic approximation + construction, measured by OCC), and the G2 diagnostic
(docs/methods.md#fill-g2-diagnostic).
"""
import numpy as np
import Part

from nurbs_wb.core.nsided import fill_nsided, g2_diagnostic
from nurbs_wb.core.nsided_bspline import fill_nsided_bspline
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory
from nurbs_wb.fc.bpt_import import patches_shape, sewn_shape
from nurbs_wb.fc.convert import bezier_curve_to_part, surface_to_part, to_array, to_vector
from nurbs_wb.fc.fill_measure import boundary_angles
from nurbs_wb.fc.fill_neighbours import fill_inputs, linked_faces
from nurbs_wb.fc.fill_sources import boundary_sides, edges_from_links
from nurbs_wb.fc.links import grouped_links, link_entries, link_sub_list

OUTPUTS = ("NumberOfSides", "Alphas", "Betas", "Determinant", "InternalC0Gaps",
           "InternalG1AnglesDeg", "InternalCurvatureMismatch", "MaxInternalC0Gap",
           "MaxInternalG1AngleDeg", "InitialMaxG1AngleDeg", "BoundaryDeviations",
           "BoundaryApproximation", "MaxBoundaryDeviation", "UsedSplitParameters",
           "UsedCentre", "G2Diagnostic", "Warnings", "Degree", "PatchPoles",
           "NeighbourFaces", "NeighbourG1AnglesDeg", "MaxNeighbourG1AngleDeg")

#: the patch schemes (docs/methods.md#fill-nsided, docs/methods.md#fill-multispan)
SCHEMES = ("Bicubic", "Multi-span")

#: samples per source edge for the OCC boundary check
BOUNDARY_SAMPLES = 17


def outer_edges_compound(nets):
    """Compound of the fill's outer patch edges (u = 1 and v = 1 of every patch)."""
    edges = []
    for net in nets:
        edges.append(bezier_curve_to_part(net[3, :]).toShape())
        edges.append(bezier_curve_to_part(net[:, 3]).toShape())
    return Part.Compound(edges)


def boundary_deviations(links, nets, samples=BOUNDARY_SAMPLES):
    """Per source edge: max distance (OCC) from points of the edge to the fill's outer edges."""
    outer = outer_edges_compound(nets)
    out = []
    for _, edge in edges_from_links(links):
        a, b = edge.FirstParameter, edge.LastParameter
        d = 0.0
        for t in np.linspace(a, b, samples):
            d = max(d, outer.distToShape(Part.Vertex(edge.valueAt(float(t))))[0])
        out.append(float(d))
    return out


def build_fill(links, centre=None, split=None, samples=33):
    """``(shape, nets, record, extra)`` for the linked edges (pure function of its inputs)."""
    names, sides, fit_dev, exact = boundary_sides(links)
    nets, rec = fill_nsided(sides, centre=centre, split=split, samples=samples)
    shape = patches_shape(nets, sew=True)
    if shape.ShapeType != "Shell" or len(shape.Faces) != len(nets):
        raise InputError("the %d patches did not sew into one shell (got %s)"
                         % (len(nets), shape.ShapeType))
    extra = {"names": names, "fit_deviation": fit_dev, "exact": exact,
             "boundary": boundary_deviations(links, nets),
             "g2": g2_diagnostic(nets, rec.alphas, rec.betas)}
    return shape, nets, rec, extra


def multispan_shape(patches):
    """Sewn shell of the multi-span patches (``Part.BSplineSurface`` faces)."""
    faces = [surface_to_part(p).toShape() for p in patches]
    shape = sewn_shape(faces)
    if shape.ShapeType != "Shell" or len(shape.Faces) != len(patches):
        raise InputError("the %d patches did not sew into one shell (got %s)"
                         % (len(patches), shape.ShapeType))
    return shape


def build_multispan(links, face_links=None, centre=None, split=None, samples=33,
                    tolerance=1e-10, angle_tolerance=1e-10, progress=None):
    """``(shape, patches, record, extra)`` of the multi-span fill of the linked edges, G1 to
    the linked faces (each edge's neighbour: the linked face that owns or contains it)."""
    names, edges, sides, planes, fnames = fill_inputs(links, face_links)
    patches, rec = fill_nsided_bspline(sides, neighbours=planes, centre=centre, split=split,
                                       tolerance=tolerance, angle_tolerance=angle_tolerance,
                                       samples=max(20, samples), progress=progress)
    shape = multispan_shape(patches)
    faces = dict(linked_faces(face_links))
    angles, gaps = boundary_angles(shape, edges, [faces.get(n) for n in fnames],
                                   max(20, samples))
    extra = {"names": names, "faces": fnames, "angles": angles, "boundary": gaps}
    return shape, patches, rec, extra


PROPERTIES = (
    ("App::PropertyLinkSubList", "Edges", "Boundary",
     "The N boundary edges of the hole (a closed loop, any order)"),
    ("App::PropertyLinkSubList", "Faces", "Boundary",
     "Faces around the hole (optional, Multi-span): the fill is G1 to the face that owns "
     "or contains each edge"),
    ("App::PropertyEnumeration", "Scheme", "Options",
     "Bicubic: one bicubic Bezier patch per corner, one cubic per side; Multi-span: "
     "B-spline patches that keep the sides and meet the Faces G1"),
    ("App::PropertyFloat", "Tolerance", "Options",
     "Multi-span: distance within which a side that is not a polynomial B-spline is "
     "approximated, relative to the model size"),
    ("App::PropertyFloat", "AngleToleranceDeg", "Options",
     "Multi-span: largest normal angle to the neighbour faces the fit may leave (deg)"),
    ("App::PropertyBool", "UseCentre", "Options",
     "Use Centre as the common corner (else the centroid of the split "
     "points; for N = 4 the crossing of the diagonals)"),
    ("App::PropertyVector", "Centre", "Options",
     "Common corner of the N patches (when UseCentre)"),
    ("App::PropertyFloatList", "SplitParameters", "Options",
     "One split parameter in (0, 1) per edge, along the edge's direction "
     "(empty: 0.5 each)"),
    ("App::PropertyInteger", "Samples", "Options",
     "Samples per edge for the continuity measurements"),
    ("App::PropertyInteger", "NumberOfSides", "Result",
     "N"),
    ("App::PropertyFloatList", "Alphas", "Result",
     "First factor of each patch's G1 condition at the centre: how the neighbouring spokes "
     "combine (their product is 1; docs/methods.md#fill-nsided-g1)"),
    ("App::PropertyFloatList", "Betas", "Result",
     "Second factor of each patch's G1 condition at the centre "
     "(docs/methods.md#fill-nsided-g1)"),
    ("App::PropertyFloat", "Determinant", "Result",
     "Determinant of the system coupling the patches at the centre: 2 for an odd number "
     "of sides (always solvable), 0 for an even number (solved where the spokes allow it)"),
    ("App::PropertyFloatList", "InternalC0Gaps", "Result",
     "Max positional gap along each internal (spoke) edge"),
    ("App::PropertyFloatList", "InternalG1AnglesDeg", "Result",
     "Max angle between the normals across each internal edge (deg)"),
    ("App::PropertyFloatList", "InternalCurvatureMismatch", "Result",
     "Max normal-curvature difference across each internal edge (G2 check)"),
    ("App::PropertyDistance", "MaxInternalC0Gap", "Result",
     "Largest gap on the internal edges"),
    ("App::PropertyAngle", "MaxInternalG1AngleDeg", "Result",
     "Largest normal angle on the internal edges (deg)"),
    ("App::PropertyAngle", "InitialMaxG1AngleDeg", "Result",
     "Largest normal angle of the initial (Coons) patches, before the G1 step"),
    ("App::PropertyFloatList", "BoundaryDeviations", "Result",
     "Per boundary edge: max distance from the source edge to the fill (OCC)"),
    ("App::PropertyFloatList", "BoundaryApproximation", "Result",
     "Per boundary edge: deviation of its cubic Bézier (0 = exact)"),
    ("App::PropertyDistance", "MaxBoundaryDeviation", "Result",
     "Largest boundary deviation"),
    ("App::PropertyFloatList", "UsedSplitParameters", "Result",
     "Split parameters used (per edge; sigma = 1/(1+alpha))"),
    ("App::PropertyVector", "UsedCentre", "Result",
     "Centre used"),
    ("App::PropertyString", "G2Diagnostic", "Result",
     "Whether a curvature-continuous (G2) assembly exists"),
    ("App::PropertyStringList", "Warnings", "Result",
     "Notes from the fill"),
    ("App::PropertyInteger", "Degree", "Result",
     "Degree of the patches"),
    ("App::PropertyIntegerList", "PatchPoles", "Result",
     "Poles per patch (u x v, flattened: nu0, nv0, nu1, nv1, ...)"),
    ("App::PropertyStringList", "NeighbourFaces", "Result",
     "Per boundary edge: the neighbour face used (empty: none)"),
    ("App::PropertyFloatList", "NeighbourG1AnglesDeg", "Result",
     "Per boundary edge: max normal angle between the fill and its neighbour face "
     "(OCC; -1 without a neighbour)"),
    ("App::PropertyAngle", "MaxNeighbourG1AngleDeg", "Result",
     "Largest normal angle to the neighbour faces (deg; -1 without neighbours)"),
)


DEFAULTS = dict(Samples=33, Scheme="Bicubic", Tolerance=1e-10, AngleToleranceDeg=5e-9)


class NSidedFill(FeatureProxy):
    """Proxy of the N-sided fill (never rename: files store this class path)."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_nsided_fill", "ViewProviderNSidedFill", ())
    PROPERTIES, OUTPUTS, DEFAULTS = PROPERTIES, OUTPUTS, DEFAULTS
    ENUMERATIONS = {"Scheme": SCHEMES}

    def build(self, obj):
        centre = to_array([obj.Centre])[0] if obj.UseCentre else None
        split = list(obj.SplitParameters) or None
        if obj.Scheme == "Multi-span":
            if not obj.Tolerance > 0 or not obj.AngleToleranceDeg > 0:
                raise InputError("Tolerance and AngleToleranceDeg must be positive")
            return ("Multi-span",) + build_multispan(
                obj.Edges, obj.Faces, centre, split, int(obj.Samples), float(obj.Tolerance),
                float(np.radians(obj.AngleToleranceDeg)))
        if obj.Faces:
            raise InputError("neighbour faces need the Multi-span scheme: set Scheme to "
                             "Multi-span (the bicubic fill takes no faces)")
        return ("Bicubic",) + build_fill(obj.Edges, centre, split, max(3, int(obj.Samples)))

    def assign(self, obj, result):
        if result[0] == "Multi-span":
            return self.assign_multispan(obj, *result[1:])
        shape, nets, rec, extra = result[1:]
        self.assign_common(obj, shape, rec)
        obj.InitialMaxG1AngleDeg = float(max(m["g1_angle_deg"] for m in rec.internal_before))
        obj.BoundaryDeviations = extra["boundary"]
        obj.BoundaryApproximation = [float(d) for d in extra["fit_deviation"]]
        obj.MaxBoundaryDeviation = float(max(extra["boundary"]))
        obj.UsedSplitParameters = [float(s) for s in rec.split]
        obj.UsedCentre = to_vector(rec.centre)
        obj.G2Diagnostic = extra["g2"]["message"]
        obj.Warnings = list(rec.warnings) + [
            "%s approximated by a cubic (deviation %.3g)" % (n, d)
            for n, d, x in zip(extra["names"], extra["fit_deviation"], extra["exact"]) if not x]
        obj.Degree = 3
        obj.PatchPoles = [4] * (2 * rec.n_sides)
        obj.NeighbourFaces = [""] * rec.n_sides
        obj.NeighbourG1AnglesDeg = [-1.0] * rec.n_sides
        obj.MaxNeighbourG1AngleDeg = -1.0

    @staticmethod
    def assign_common(obj, shape, rec):
        """The outputs both schemes have: shape, α, β, determinant, spoke continuity."""
        obj.Shape = shape
        obj.NumberOfSides = rec.n_sides
        obj.Alphas = [float(a) for a in rec.alphas]
        obj.Betas = [float(b) for b in rec.betas]
        obj.Determinant = float(rec.det)
        obj.InternalC0Gaps = [m["c0_gap"] for m in rec.internal]
        obj.InternalG1AnglesDeg = [m["g1_angle_deg"] for m in rec.internal]
        obj.InternalCurvatureMismatch = [m["curvature_mismatch"] for m in rec.internal]
        obj.MaxInternalC0Gap = float(rec.max_gap)
        obj.MaxInternalG1AngleDeg = float(rec.max_angle_deg)

    def assign_multispan(self, obj, shape, patches, rec, extra):
        self.assign_common(obj, shape, rec)
        obj.InitialMaxG1AngleDeg = -1.0
        obj.BoundaryDeviations = [float(g) for g in extra["boundary"]]
        obj.BoundaryApproximation = [0.0 if a is None else float(a["deviation"])
                                     for a in rec.side_approximation]
        obj.MaxBoundaryDeviation = float(max(extra["boundary"]))
        obj.UsedSplitParameters = [float(s) for s in rec.split]
        obj.UsedCentre = to_vector(rec.centre)
        obj.G2Diagnostic = "not computed for the multi-span scheme"
        obj.Warnings = list(rec.warnings) + [
            "%s approximated within %.3g (not a polynomial B-spline)" % (n, a["deviation"])
            for n, a in zip(extra["names"], rec.side_approximation) if a is not None]
        obj.Degree = int(rec.degree)
        obj.PatchPoles = [int(x) for nu_nv in rec.poles for x in nu_nv]
        obj.NeighbourFaces = list(extra["faces"])
        obj.NeighbourG1AnglesDeg = [-1.0 if a is None else float(a) for a in extra["angles"]]
        measured = [a for a in extra["angles"] if a is not None]
        obj.MaxNeighbourG1AngleDeg = float(max(measured)) if measured else -1.0


@factory(legacy=("source", "centre", "split", "doc", "name"))
def make_nsided_fill(source=None, *, doc=None, name="NSidedFill", centre=None, split=None,
                     faces=None, **options):
    """N-sided fill of the hole bounded by the edges ``source`` = ``[(obj, "EdgeN"), ...]``.

    ``centre``: optional common corner (3-sequence or ``FreeCAD.Vector``); ``split``: optional
    list of one parameter per edge in the order given; ``faces``: optional neighbour faces
    ``[(obj, "FaceN"), ...]`` (selects the Multi-span scheme unless ``Scheme`` is given).
    A boundary that cannot be filled raises a ``NurbsError`` and leaves no object.
    """
    def inputs(obj):
        obj.Edges = grouped_links(source)
        if faces:
            obj.Faces = link_sub_list(grouped_links(faces))
            obj.Scheme = "Multi-span"
        if split is not None:
            # split follows the given edge order; the link list groups per object, so reorder
            order = [(o.Name, s) for o, subs in link_entries(source) for s in subs]
            stored = [(o.Name, s) for o, subs in obj.Edges for s in subs]
            obj.SplitParameters = [float(split[order.index(k)]) for k in stored]
        if centre is not None:
            obj.UseCentre = True
            obj.Centre = to_vector(centre)
    return NSidedFill.create(doc, name, inputs, options)
