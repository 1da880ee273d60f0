"""Parametric N-sided fill: N G1-joined bicubic Bézier patches in an N-sided hole
(thesis Ch. 7; docs/methods.md#fill-nsided; core :func:`nurbs_wb.core.nsided.fill_nsided`).

Input: N boundary edges forming a closed loop (any order and orientation).  Options: a
custom centre, split parameters (one per edge, along the edge's own direction; empty = 0.5).
Output: a sewn shell of N ``Part.BezierSurface`` faces and read-only measurements: α_k, β_k,
the determinant of the cyclic system, C0 gap / G1 angle / normal-curvature mismatch on every
internal (spoke) edge, the deviation of every boundary edge of the fill from its source edge
(cubic approximation + construction, measured by OCC), and the G2 diagnostic
(docs/methods.md#fill-g2-diagnostic).
"""
import numpy as np
import Part

from nurbs_wb.core.nsided import fill_nsided, g2_diagnostic
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory
from nurbs_wb.fc.bpt_import import patches_shape
from nurbs_wb.fc.convert import bezier_curve_to_part, to_array, to_vector
from nurbs_wb.fc.fill_sources import boundary_sides, edges_from_links
from nurbs_wb.fc.links import grouped_links, link_entries

OUTPUTS = ("NumberOfSides", "Alphas", "Betas", "Determinant", "InternalC0Gaps",
           "InternalG1AnglesDeg", "InternalCurvatureMismatch", "MaxInternalC0Gap",
           "MaxInternalG1AngleDeg", "InitialMaxG1AngleDeg", "BoundaryDeviations",
           "BoundaryApproximation", "MaxBoundaryDeviation", "UsedSplitParameters",
           "UsedCentre", "G2Diagnostic", "Warnings")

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


PROPERTIES = (
    ("App::PropertyLinkSubList", "Edges", "Boundary",
     "The N boundary edges of the hole (a closed loop, any order)"),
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
     "alpha_k of the G1 conditions, per patch (their product is 1)"),
    ("App::PropertyFloatList", "Betas", "Result",
     "beta_k of the G1 conditions, per patch"),
    ("App::PropertyFloat", "Determinant", "Result",
     "det of the cyclic P11 system, 1 - (-1)^N prod(alpha)"),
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
)


DEFAULTS = dict(Samples=33)


class NSidedFill(FeatureProxy):
    """Proxy of the N-sided fill (never rename: files store this class path)."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_nsided_fill", "ViewProviderNSidedFill", ())
    PROPERTIES, OUTPUTS, DEFAULTS = PROPERTIES, OUTPUTS, DEFAULTS

    def build(self, obj):
        centre = to_array([obj.Centre])[0] if obj.UseCentre else None
        split = list(obj.SplitParameters) or None
        return build_fill(obj.Edges, centre, split, max(3, int(obj.Samples)))

    def assign(self, obj, result):
        shape, nets, rec, extra = result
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


@factory(legacy=("source", "centre", "split", "doc", "name"))
def make_nsided_fill(source=None, *, doc=None, name="NSidedFill", centre=None, split=None,
                     **options):
    """N-sided fill of the hole bounded by the edges ``source`` = ``[(obj, "EdgeN"), ...]``.

    ``centre``: optional common corner (3-sequence or ``FreeCAD.Vector``); ``split``: optional
    list of one parameter per edge in the order given.  A boundary that cannot be filled
    raises a ``NurbsError`` and leaves no object.
    """
    def inputs(obj):
        obj.Edges = grouped_links(source)
        if split is not None:
            # split follows the given edge order; the link list groups per object, so reorder
            order = [(o.Name, s) for o, subs in link_entries(source) for s in subs]
            stored = [(o.Name, s) for o, subs in obj.Edges for s in subs]
            obj.SplitParameters = [float(split[order.index(k)]) for k in stored]
        if centre is not None:
            obj.UseCentre = True
            obj.Centre = to_vector(centre)
    return NSidedFill.create(doc, name, inputs, options)
