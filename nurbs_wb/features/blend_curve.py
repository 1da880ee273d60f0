"""Blend curve: a parametric ``Part::FeaturePython`` joining the ends of two edges with G1,
G2 or G3 at each end (docs/methods.md#blend).

``StartEdge`` and ``EndEdge`` (``App::PropertyLinkSub``) are the two edges; ``StartVertex``/
``EndVertex`` say which end of each is joined (``Auto``: the two ends nearest each other).
The blend leaves the first edge continuing it and enters the second; ``StartContinuity``/
``EndContinuity`` (G1, G2, G3), ``Degree`` (0: the lowest that holds them) and
``Magnitudes`` (the registry's kind ``blend``: FO, Own, MinVariation, Custom with
``CustomMagnitudes``) choose the curve (:func:`nurbs_wb.core.blend.blend_curve`).  The
continuity reached at each join is measured on the Part edges with OCC
(:mod:`nurbs_wb.fc.joins`) and stored with the curvature variation and the length.
"""
import numpy as np

from nurbs_wb.core import methods
from nurbs_wb.core.blend import BlendEnd, blend_curve
from nurbs_wb.core.quality import curvature_variation
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory, has_proxy_type
from nurbs_wb.fc.convert import curve_to_part
from nurbs_wb.fc.links import link_sub

TYPE = "NurbsWB::BlendCurve"
CONTINUITIES = ("G1", "G2", "G3")
VERTICES = ("Auto", "First", "Last")

PROPERTIES = (
    ("App::PropertyLinkSub", "StartEdge", "Blend", "Edge the blend leaves (continuing it)"),
    ("App::PropertyLinkSub", "EndEdge", "Blend", "Edge the blend enters"),
    ("App::PropertyEnumeration", "StartVertex", "Blend",
     "Which end of StartEdge the blend leaves from: Auto (the ends of the two edges nearest "
     "each other), First, Last"),
    ("App::PropertyEnumeration", "EndVertex", "Blend", "Which end of EndEdge the blend enters"),
    ("App::PropertyEnumeration", "StartContinuity", "Blend",
     "Continuity with StartEdge: G1 tangent, G2 curvature, G3 curvature derivative"),
    ("App::PropertyEnumeration", "EndContinuity", "Blend", "Continuity with EndEdge"),
    ("App::PropertyEnumeration", "Magnitudes", "Blend",
     "End speeds: " + methods.choices_text("blend")),
    ("App::PropertyFloatList", "CustomMagnitudes", "Blend",
     "tau_0, tau_1 for Magnitudes = Custom (the lengths of the end derivatives)"),
    ("App::PropertyIntegerConstraint", "Degree", "Blend",
     "Degree of the Bézier (0: the lowest that holds both ends, G1+G1 -> 3 ... G3+G3 -> 7)"),
    ("App::PropertyInteger", "DegreeUsed", "Results", "Degree of the blend built"),
    ("App::PropertyFloatList", "EndSpeeds", "Results", "tau_0, tau_1 used"),
    ("App::PropertyFloat", "CurvatureVariation", "Results",
     "Integral of (dkappa/ds)^2 ds over the blend"),
    ("App::PropertyFloat", "BlendLength", "Results", "Arc length of the blend"),
    ("App::PropertyStringList", "Continuity", "Results",
     "Measured continuity at each join (OCC evaluation of both edges)"),
    ("App::PropertyFloatList", "JoinGaps", "Results", "Gap at the start and end joins, mm"),
    ("App::PropertyFloatList", "JoinAngles", "Results",
     "Tangent angle at the joins, degrees (atan2 of cross and dot)"),
    ("App::PropertyFloatList", "JoinCurvatureDifferences", "Results",
     "Relative curvature difference at the joins"),
    ("App::PropertyFloatList", "JoinG3Differences", "Results",
     "Relative difference of dK/ds at the joins (-1: not measured below G3)"),
    ("App::PropertyStringList", "Warnings", "Results", "Warnings of the last build"),
)
OUTPUTS = ("DegreeUsed", "EndSpeeds", "CurvatureVariation", "BlendLength", "Continuity",
           "JoinGaps", "JoinAngles", "JoinCurvatureDifferences", "JoinG3Differences",
           "Warnings")
DEFAULTS = dict(StartVertex="Auto", EndVertex="Auto", StartContinuity="G2",
                EndContinuity="G2", Magnitudes="FO", Degree=(0, 0, 25, 1))
METHOD_PROPERTIES = {"Magnitudes": "blend"}
ENUMERATIONS = dict(StartVertex=VERTICES, EndVertex=VERTICES, StartContinuity=CONTINUITIES,
                    EndContinuity=CONTINUITIES, Magnitudes=methods.ids("blend"))
KEYWORDS = {"start_vertex": "StartVertex", "end_vertex": "EndVertex",
            "start_continuity": "StartContinuity", "end_continuity": "EndContinuity",
            "magnitudes": "Magnitudes", "degree": "Degree"}


class BlendResult:
    """What one recompute produces."""

    def __init__(self, edge, record, joins, variation, length):
        self.edge, self.record, self.joins = edge, record, joins
        self.variation, self.length = variation, length


def _edge(obj, prop):
    from nurbs_wb.fc.points import edge_from_link
    edge = edge_from_link(getattr(obj, prop))
    if edge is None:
        raise InputError("the blend has no %s: pick the edge to %s" % (
            prop, "leave from" if prop == "StartEdge" else "arrive at"))
    return edge


def _ends(edge):
    u0, u1 = edge.FirstParameter, edge.LastParameter
    return {"First": (u0, edge.valueAt(u0)), "Last": (u1, edge.valueAt(u1))}


def chosen_ends(e0, e1, start="Auto", end="Auto", same=False):
    """``(start vertex, end vertex)`` names: the ones given, ``Auto`` the nearest pair (for
    one edge blended to itself, its two different ends)."""
    a, b = _ends(e0), _ends(e1)
    pairs = [(i, j) for i in ("First", "Last") for j in ("First", "Last")
             if start in ("Auto", i) and end in ("Auto", j) and not (same and i == j)]
    if not pairs:
        raise InputError("the blend would start and end at the same vertex of one edge: "
                         "choose different StartVertex and EndVertex")
    return min(pairs, key=lambda ij: ((a[ij[0]][1] - b[ij[1]][1]).Length,
                                      ("Last", "First") != ij))


def blend_ends(e0, e1, start="Auto", end="Auto", same=False, order=3):
    """The two :class:`~nurbs_wb.core.blend.BlendEnd` of a blend from ``e0`` to ``e1``: the
    start continues ``e0`` beyond its end, the end enters ``e1``."""
    from nurbs_wb.core.join_continuity import reversed_jet
    from nurbs_wb.fc.joins import edge_jet
    i, j = chosen_ends(e0, e1, start, end, same)
    p0, jet0 = edge_jet(e0, _ends(e0)[i][0], order)
    p1, jet1 = edge_jet(e1, _ends(e1)[j][0], order)
    if i == "First":
        jet0 = reversed_jet(jet0)          # leave the edge backwards, away from it
    if j == "Last":
        jet1 = reversed_jet(jet1)          # enter the edge against its direction
    return BlendEnd(p0, *jet0), BlendEnd(p1, *jet1)


def build_blend(obj):
    """The blend of ``obj``'s properties -> :class:`BlendResult` (no side effect)."""
    from nurbs_wb.fc.joins import join_record
    e0, e1 = _edge(obj, "StartEdge"), _edge(obj, "EndEdge")
    same = tuple(obj.StartEdge[0:1]) == tuple(obj.EndEdge[0:1]) and \
        list(obj.StartEdge[1]) == list(obj.EndEdge[1])
    k = (CONTINUITIES.index(obj.StartContinuity) + 1, CONTINUITIES.index(obj.EndContinuity) + 1)
    start, end = blend_ends(e0, e1, str(obj.StartVertex), str(obj.EndVertex), same)
    custom = list(obj.CustomMagnitudes) if obj.Magnitudes == "Custom" else None
    if obj.Magnitudes == "Custom" and len(custom) != 2:
        raise InputError("Magnitudes is Custom but CustomMagnitudes has %d values: give the "
                         "two end speeds" % len(custom))
    curve, record = blend_curve(start, end, continuity=k, degree=int(obj.Degree) or None,
                                magnitudes=str(obj.Magnitudes), end_magnitudes=custom)
    edge = curve_to_part(curve).toShape()
    joins = [join_record(edge, False, e0, order=3), join_record(edge, True, e1, order=3)]
    return BlendResult(edge, record, joins, curvature_variation(curve), edge.Length)


def _assign(obj, r):
    obj.Shape = r.edge
    obj.DegreeUsed = r.record.degree
    obj.EndSpeeds = [r.record.tau0, r.record.tau1]
    obj.CurvatureVariation = r.variation
    obj.BlendLength = r.length
    obj.Continuity = ["%s: %s" % (w, j.text()) for w, j in zip(("start", "end"), r.joins)]
    obj.JoinGaps = [j.gap for j in r.joins]
    obj.JoinAngles = [float(np.degrees(j.angle)) for j in r.joins]
    obj.JoinCurvatureDifferences = [j.curvature for j in r.joins]
    obj.JoinG3Differences = [j.g3 if k >= 3 else -1.0
                             for j, k in zip(r.joins, r.record.continuity)]
    obj.Warnings = [str(w) for w in r.record.warnings]


class BlendCurve(FeatureProxy):
    """Proxy of the blend curve (never rename: files store this class path)."""

    Type = TYPE
    VIEW_PROVIDER = ("nurbs_wb.gui.vp_blend_curve", "ViewProviderBlendCurve", ())
    PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS = PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS
    KEYWORDS = KEYWORDS
    build = staticmethod(build_blend)

    def assign(self, obj, result):
        _assign(obj, result)

    def option_start_edge(self, obj, value):
        obj.StartEdge = link_sub(value, "blend's start edge")

    def option_end_edge(self, obj, value):
        obj.EndEdge = link_sub(value, "blend's end edge")

    def option_end_magnitudes(self, obj, value):
        obj.CustomMagnitudes = [float(v) for v in value]
        obj.Magnitudes = "Custom"

    def option_continuity(self, obj, value):
        """``continuity=(2, 3)`` or ``"G2"`` for both ends."""
        values = (value, value) if isinstance(value, (str, int)) else tuple(value)
        names = []
        for v in values:
            name = v if isinstance(v, str) else "G%d" % int(v)
            if name not in CONTINUITIES:
                raise InputError("continuity must be G1, G2 or G3 (or 1, 2, 3), got %r" % (v,))
            names.append(name)
        obj.StartContinuity, obj.EndContinuity = names


@factory()
def make_blend_curve(source=None, *, doc=None, name="BlendCurve", **options):
    """Create a blend curve; returns it, built and valid.

    ``source``: the two edges as a link list (``[(a, ["Edge1"]), (b, ["Edge3"])]``, in order:
    leave the first, enter the second), or use ``start_edge=``/``end_edge=``.  ``options``:
    ``continuity`` (``(k0, k1)`` or ``"G2"``), ``start_continuity``/``end_continuity``,
    ``magnitudes`` (FO, Own, MinVariation, Custom), ``end_magnitudes`` (Custom),
    ``degree``, ``start_vertex``/``end_vertex`` (Auto, First, Last), or property names.
    Bad input raises a ``NurbsError`` and leaves no object.
    """
    from nurbs_wb.fc.links import sub_element_links
    edges = sub_element_links(source) if source is not None else []
    if source is not None and len(edges) != 2:
        raise InputError("a blend joins two edges: give two (object, 'EdgeN') links, got %d"
                         % len(edges))
    doc = doc or (edges[0][0].Document if edges else None)

    def inputs(obj):
        if edges:
            obj.StartEdge = (edges[0][0], [edges[0][1]] if edges[0][1] else [])
            obj.EndEdge = (edges[1][0], [edges[1][1]] if edges[1][1] else [])
    return BlendCurve.create(doc, name, inputs, options)


def is_blend_curve(obj):
    """True for an object made by :func:`make_blend_curve`."""
    return has_proxy_type(obj, TYPE)
