"""End conditions, point constraints, the seam and the continuity report of the interpolated
curve object (docs/methods.md#constraints): its property rows, their migration from the
first release's end tangents, and the core keywords they describe.

Each end of an open curve has ``<End>Condition`` (``Free``, ``Tangent``, ``Curvature``) and
``<End>From`` (``Estimated`` from the points, ``Typed`` in ``<End>Tangent``/``<End>Curvature``,
``Edge``: matched to ``<End>Edge`` where it touches the curve's end: position, tangent and,
for ``Curvature``, curvature).  ``Constrained`` off makes both ends free (the thesis's
unconstrained curve).  Point constraints: typed (``TangentPoints`` with ``PointTangents``,
``PointMagnitudes``, ``CurvaturePoints`` with ``PointCurvatures``), construction lines of the
source sketch touching a data point (``SketchTangents``), and edges through data points
(``TangentEdges``, with their curvature if ``TangentEdgesCurvature``).  Point numbers in
properties count from 1.

The first release's ``EndTangentMode`` (Estimated / Typed / FromAdjacentEdges) migrates on
restore (:func:`migrate`): every end becomes a ``Tangent`` end with ``From`` = ``Estimated``,
``Typed`` (where its typed vector is not zero) or ``Edge`` (where an edge is linked); the
curve is the same.
"""
import numpy as np

from nurbs_wb.core.constraints import EndCondition, PointConstraint
from nurbs_wb.core.point_numbers import PointNumbering
from nurbs_wb.core.scale import box_diagonal
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import to_vectors

CONDITIONS = ("Free", "Tangent", "Curvature")
SOURCES = ("Estimated", "Typed", "Edge")
ENDS = ("Start", "End")
_ORDER = {"Free": 0, "Tangent": 1, "Curvature": 2}
_WHERE = {"Start": "start", "End": "end"}


def _end_rows(end):
    where = _WHERE[end]
    return (
        ("App::PropertyEnumeration", end + "Condition", "End conditions",
         "The curve's %s: Free (no derivative imposed), Tangent (G1: a tangent direction), "
         "Curvature (G2: tangent and curvature); Constrained off makes both ends free" % where),
        ("App::PropertyEnumeration", end + "From", "End conditions",
         "Where the %s's tangent and curvature come from: Estimated from the points, Typed "
         "(%sTangent, %sCurvature), Edge (%sEdge: matched to that edge where it touches the "
         "curve)" % (where, end, end, end)),
        ("App::PropertyVector", end + "Tangent", "End conditions",
         "Typed tangent direction at the %s (From = Typed)" % where),
        ("App::PropertyVector", end + "Curvature", "End conditions",
         "Typed curvature vector at the %s (towards the centre, length 1/radius; Condition "
         "= Curvature, From = Typed)" % where),
        ("App::PropertyLinkSub", end + "Edge", "End conditions",
         "Adjacent edge the %s is matched to (From = Edge)" % where),
    )


#: the end-condition rows, in the order of the property editor
END_PROPERTIES = _end_rows("Start") + _end_rows("End")

POINT_PROPERTIES = (
    ("App::PropertyIntegerList", "TangentPoints", "Point constraints",
     "Data point numbers (1 = the first) with a typed tangent, one per PointTangents entry"),
    ("App::PropertyVectorList", "PointTangents", "Point constraints",
     "Tangent directions at TangentPoints"),
    ("App::PropertyFloatList", "PointMagnitudes", "Point constraints",
     "Derivative magnitudes at TangentPoints (empty or 0: chosen by the parameterisation)"),
    ("App::PropertyIntegerList", "CurvaturePoints", "Point constraints",
     "Those of TangentPoints that also get a curvature, one per PointCurvatures entry"),
    ("App::PropertyVectorList", "PointCurvatures", "Point constraints",
     "Curvature vectors at CurvaturePoints (a zero vector: straight there)"),
    ("App::PropertyBool", "SketchTangents", "Point constraints",
     "Construction lines of a linked sketch that touch a data point set the tangent "
     "direction there"),
    ("App::PropertyLinkSubList", "TangentEdges", "Point constraints",
     "Edges through data points: each sets the tangent where it passes through one"),
    ("App::PropertyBool", "TangentEdgesCurvature", "Point constraints",
     "TangentEdges set the curvature there too (G2)"),
    ("App::PropertyIntegerConstraint", "Seam", "Interpolation",
     "Closed curves: the data point (1 = the first) at parameter 0 (Loft and Sweep start "
     "there); the shape does not depend on it"),
)

OUTPUT_PROPERTIES = (
    ("App::PropertyStringList", "Continuity", "Results",
     "Measured continuity at each join with an adjacent edge (OCC evaluation of both edges): "
     "G0 gap, tangent angle, curvature difference"),
    ("App::PropertyFloatList", "JoinGaps", "Results",
     "Gap at the start and end joins, mm (-1: no adjacent edge)"),
    ("App::PropertyFloatList", "JoinAngles", "Results",
     "Tangent angle at the joins, degrees, by atan2 of cross and dot (-1: none)"),
    ("App::PropertyFloatList", "JoinCurvatureDifferences", "Results",
     "Relative curvature difference at the joins (-1: none)"),
    ("App::PropertyVectorList", "HandleBases", "Results",
     "Data points with an imposed tangent (drawn as handles)"),
    ("App::PropertyVectorList", "HandleTips", "Results",
     "Handle tips: point + tangent x magnitude x mean parameter interval / 3 (the edit mode's "
     "tangent handles)"),
)
OUTPUTS = ("Continuity", "JoinGaps", "JoinAngles", "JoinCurvatureDifferences",
           "HandleBases", "HandleTips")
HIDDEN = ("HandleBases", "HandleTips")

DEFAULTS = dict(StartCondition="Tangent", EndCondition="Tangent", StartFrom="Estimated",
                EndFrom="Estimated", Seam=(1, 1, 1000000, 1))
ENUMERATIONS = dict(StartCondition=CONDITIONS, EndCondition=CONDITIONS, StartFrom=SOURCES,
                    EndFrom=SOURCES)
RENAMED_PROPERTIES = {"StartTangentEdge": "StartEdge", "EndTangentEdge": "EndEdge"}
#: properties of the first release that :func:`migrate` turns into the new ones
REMOVED_PROPERTIES = ("EndTangentMode",)
#: first-release console keywords -> what they set now (see the option handlers)
KEYWORDS = {"start_condition": "StartCondition", "end_condition": "EndCondition",
            "sketch_tangents": "SketchTangents"}


# -- migration ------------------------------------------------------------------------

def _nonzero(v):
    return v is not None and (v.x, v.y, v.z) != (0.0, 0.0, 0.0)


def migrate(obj):
    """Turn the first release's ``EndTangentMode`` into Start/End conditions (the same curve)
    and remove it; called on restore after the new properties were added."""
    if "EndTangentMode" not in obj.PropertiesList:
        return
    mode = str(obj.EndTangentMode)
    for end in ENDS:
        source = "Estimated"
        if mode == "Typed" and _nonzero(getattr(obj, end + "Tangent")):
            source = "Typed"
        elif mode == "FromAdjacentEdges" and getattr(obj, end + "Edge") is not None:
            source = "Edge"
        setattr(obj, end + "Condition", "Tangent")
        setattr(obj, end + "From", source)
    obj.removeProperty("EndTangentMode")


# -- options --------------------------------------------------------------------------

def _vectors(value, rows, what):
    try:
        t = np.asarray(value, dtype=float).reshape(rows, -1)
    except (TypeError, ValueError):
        raise InputError("%s must be %d (x, y, z) vectors, got %r" % (what, rows, value))
    if t.shape[1] == 2:
        t = np.hstack([t, np.zeros((rows, 1))])
    if t.shape[1] != 3:
        raise InputError("%s must be %d (x, y, z) vectors, got %r" % (what, rows, value))
    return t


def set_end_tangents(obj, value):
    """``end_tangents=[(t0), (t1)]``: typed directions (a zero or NaN row: estimated, when
    the other row is not zero too)."""
    t = np.nan_to_num(_vectors(value, 2, "end_tangents"))
    obj.StartTangent, obj.EndTangent = to_vectors(t)
    for end, row in zip(ENDS, t):
        setattr(obj, end + "From", "Typed" if np.any(row) or not np.any(t) else "Estimated")


def set_end_edge(obj, end, value):
    """``start_edge=``/``end_edge=``: match that end to an edge."""
    setattr(obj, end + "Edge", value)
    setattr(obj, end + "From", "Edge")
    if getattr(obj, end + "Condition") == "Free":
        setattr(obj, end + "Condition", "Tangent")


def set_end_curvature(obj, end, value):
    """``start_curvature=``/``end_curvature=``: a typed curvature vector at that end."""
    setattr(obj, end + "Curvature", to_vectors(_vectors(value, 1, end.lower() + "_curvature"))[0])
    setattr(obj, end + "Condition", "Curvature")
    setattr(obj, end + "From", "Typed")


def set_point_constraints(obj, value):
    """``point_constraints=[(index, tangent[, magnitude[, curvature]])]`` with the core's
    0-based indices (:class:`nurbs_wb.core.constraints.PointConstraint`)."""
    items = [v if isinstance(v, PointConstraint) else PointConstraint(*v) for v in value]
    obj.TangentPoints = [int(c.index) + 1 for c in items]
    obj.PointTangents = to_vectors(_vectors([c.tangent for c in items], len(items),
                                            "point tangents")) if items else []
    obj.PointMagnitudes = [float(c.magnitude or 0.0) for c in items]
    curved = [c for c in items if c.curvature is not None]
    obj.CurvaturePoints = [int(c.index) + 1 for c in curved]
    obj.PointCurvatures = to_vectors(_vectors([c.curvature for c in curved], len(curved),
                                              "point curvatures")) if curved else []


# -- the keywords of a build ------------------------------------------------------------

def _vec(v):
    return np.array([v.x, v.y, v.z], dtype=float)


class ConditionInputs:
    """What the conditions add to a build: the (possibly snapped) points, the core keywords
    and the adjacent edges of each end (for the continuity report)."""

    def __init__(self, points):
        self.points = np.array(points, dtype=float)
        self.keywords = {}
        self.edges = [None, None]


def condition_inputs(obj, points, closed, constrained, numbering=None):
    """:class:`ConditionInputs` of ``obj``'s condition properties for ``points``
    (``numbering``: the :class:`~nurbs_wb.core.point_numbers.PointNumbering` of ``points``
    among the source's points when repeated points were dropped; the properties count the
    source's points)."""
    from nurbs_wb.fc.points import edge_from_link, end_tangents_from_edges
    out = ConditionInputs(points)
    P = out.points
    numbering = numbering or PointNumbering.unchanged(len(P))
    if closed:
        seam = numbering.kept_number(obj.Seam)
        if not 1 <= seam <= len(P):
            raise InputError("Seam is %d but the curve has %d data points: give a point "
                             "number from 1 to %d" % (obj.Seam, numbering.given,
                                                      numbering.given))
        if seam > 1:
            out.keywords["seam"] = seam - 1
    elif constrained:
        conditions = []
        for end in ENDS:
            if getattr(obj, end + "From") == "Typed" and \
                    getattr(obj, end + "Condition") == "Curvature" and \
                    not _nonzero(getattr(obj, end + "Tangent")):
                raise InputError("%sCondition is Curvature but %sTangent is zero: a curvature "
                                 "needs a tangent direction; type it" % (end, end))
        typed = [end for end in ENDS if getattr(obj, end + "From") == "Typed"
                 and getattr(obj, end + "Condition") == "Tangent"]
        if typed and not any(_nonzero(getattr(obj, e + "Tangent")) for e in typed):
            verb = "are" if len(typed) > 1 else "is"
            raise InputError("%s %s Typed but %s %s zero: type the direction (a zero tangent "
                             "is estimated only when the other end has a typed one)"
                             % (" and ".join(e + "From" for e in typed), verb,
                                " and ".join(e + "Tangent" for e in typed), verb))
        linked = [e for e in ENDS if getattr(obj, e + "From") == "Edge"
                  and getattr(obj, e + "Condition") != "Free"]
        if len(linked) == 2 and all(getattr(obj, e + "Edge") is None for e in linked):
            raise InputError("StartFrom and EndFrom are Edge but neither StartEdge nor EndEdge "
                             "is linked: pick the adjacent edges")
        for i, end in enumerate(ENDS):
            order = _ORDER[str(getattr(obj, end + "Condition"))]
            source = str(getattr(obj, end + "From"))
            if order == 0:
                conditions.append(EndCondition(0))
            elif source == "Estimated":
                conditions.append(EndCondition(order))
            elif source == "Typed":
                t = _vec(getattr(obj, end + "Tangent"))
                if not np.any(t):             # (a curvature end has one: checked above)
                    conditions.append(EndCondition(1))
                    continue
                kappa = _vec(getattr(obj, end + "Curvature")) if order == 2 else None
                conditions.append(EndCondition(order, tangent=t, curvature=kappa))
            else:
                edge = edge_from_link(getattr(obj, end + "Edge"))
                if edge is None:
                    raise InputError("%sFrom is Edge but no %sEdge is linked: pick the "
                                     "adjacent edge" % (end, end))
                out.edges[i] = edge
                conditions.append(_edge_condition(edge, P, i, order, end_tangents_from_edges))
        out.keywords["start_condition"], out.keywords["end_condition"] = conditions
    pcs = point_constraints(obj, P, closed, numbering)
    if pcs:
        out.keywords["point_constraints"] = pcs
    return out


def _edge_condition(edge, P, i, order, tangents_from_edges):
    """The end condition matched to ``edge``: tangent (as the first release computed it) or
    position, tangent and curvature of the edge's touching end (the data point snaps to it)."""
    if order == 1:
        t = tangents_from_edges(P, edge if i == 0 else None, edge if i == 1 else None)[i]
        return EndCondition(1, tangent=t)
    from nurbs_wb.fc.joins import continuing_jet
    size = box_diagonal(P)
    row = 0 if i == 0 else len(P) - 1
    end, jet = continuing_jet(edge, P[row], leaving=(i == 0),
                              what="curve's %s point" % ("first", "last")[i], order=2,
                              size=size)
    P[row] = end
    return EndCondition(2, tangent=jet[0], curvature=jet[1])


def point_constraints(obj, points, closed, numbering=None):
    """The point constraints of the object's typed rows, sketch construction lines and
    tangent edges -> ``[PointConstraint]`` (0-based indices among ``points``; a later source
    replaces an earlier one at the same point: typed, then sketch lines, then edges;
    ``numbering``: as for :func:`condition_inputs`)."""
    n = len(points)
    found = {}
    for c in _typed_constraints(obj, numbering or PointNumbering.unchanged(n)):
        found[c.index] = c
    if bool(getattr(obj, "SketchTangents", False)):
        for c in _sketch_constraints(obj, points, closed):
            found[c.index] = c
    for c in _edge_constraints(obj, points, closed):
        found[c.index] = c
    return [found[k] for k in sorted(found)]


def _typed_constraints(obj, numbering):
    """The typed point constraints; the properties count the points as given."""
    n = numbering.given - numbering.dropped
    idx = [numbering.kept_number(k) for k in obj.TangentPoints]
    tangents = list(obj.PointTangents)
    if len(idx) != len(tangents):
        raise InputError("TangentPoints has %d entries but PointTangents %d: give one "
                         "direction per point" % (len(idx), len(tangents)))
    mags = list(obj.PointMagnitudes)
    if mags and len(mags) != len(idx):
        raise InputError("PointMagnitudes has %d entries for %d TangentPoints: give one per "
                         "point (0 = chosen by the method) or none" % (len(mags), len(idx)))
    curv_idx, curvs = [numbering.kept_number(k) for k in obj.CurvaturePoints], \
        list(obj.PointCurvatures)
    if len(curv_idx) != len(curvs):
        raise InputError("CurvaturePoints has %d entries but PointCurvatures %d"
                         % (len(curv_idx), len(curvs)))
    extra = sorted({int(g) for g, k in zip(obj.CurvaturePoints, curv_idx) if k not in idx})
    if extra:
        raise InputError("CurvaturePoints %s have no tangent: add them to TangentPoints (a "
                         "curvature needs a tangent direction)" % extra)
    curvature = dict(zip(curv_idx, curvs))
    out = []
    for j, (k, t) in enumerate(zip(idx, tangents)):
        if not 1 <= k <= n:
            raise InputError("TangentPoints has point %d but the curve has %d data points"
                             % (obj.TangentPoints[j], numbering.given))
        m = float(mags[j]) if mags else 0.0
        kappa = curvature.get(k)
        out.append(PointConstraint(k - 1, _vec(t), m if m > 0 else None,
                                   None if kappa is None else _vec(kappa)))
    return out


def _along_data(t, points, k, closed):
    """``t`` oriented along the data at point ``k``."""
    n = len(points)
    a = points[(k - 1) % n] if (closed or k > 0) else points[k]
    b = points[(k + 1) % n] if (closed or k < n - 1) else points[k]
    return t if float(np.dot(t, b - a)) >= 0.0 else -t


def _interior(k, n, closed):
    return closed or 0 < k < n - 1


def _sketch_constraints(obj, points, closed):
    from nurbs_wb.fc.points import COINCIDENT, sketch_construction_lines
    n = len(points)
    tol = max(1e-9 * max(box_diagonal(points), 1.0), COINCIDENT)
    out = []
    for src, _subs in (obj.Source or []):
        if src is None or not src.isDerivedFrom("Sketcher::SketchObject"):
            continue
        for a, b in sketch_construction_lines(src):
            for p, q in ((a, b), (b, a)):
                d = np.linalg.norm(points - p, axis=1)
                k = int(np.argmin(d))
                if d[k] <= tol and _interior(k, n, closed) and np.linalg.norm(q - p) > tol:
                    out.append(PointConstraint(k, _along_data(q - p, points, k, closed)))
    return out


def _edge_constraints(obj, points, closed):
    """Tangent (and curvature) of each ``TangentEdges`` edge at the data points on it."""
    import FreeCAD
    from nurbs_wb.fc.joins import edge_jet, points_near_edge, touch_limit
    from nurbs_wb.fc.links import link_entries
    from nurbs_wb.fc.points import edge_from_link
    entries = link_entries(obj.TangentEdges)
    if not entries:
        return []
    n = len(points)
    size = box_diagonal(points)
    curvature = bool(getattr(obj, "TangentEdgesCurvature", False))
    out = []
    for src, subs in entries:
        for sub in subs or [""]:
            edge = edge_from_link((src, [sub] if sub else []))
            limit = touch_limit(edge, size)
            hits = [k for k in points_near_edge(edge, points, limit) if _interior(k, n, closed)]
            if not hits:
                raise InputError("the tangent edge %s%s passes through no data point inside "
                                 "the curve: pick an edge through one of its points"
                                 % (src.Label, "." + sub if sub else ""))
            for k in hits:
                u = edge.Curve.parameter(FreeCAD.Vector(*points[k]))
                _, (T, K, _) = edge_jet(edge, u, 2)
                sign = 1.0 if np.dot(_along_data(T, points, k, closed), T) > 0 else -1.0
                out.append(PointConstraint(k, sign * T, None, K if curvature else None))
    return out


# -- results ------------------------------------------------------------------------------

def continuity_outputs(edge, joins):
    """``(Continuity lines, gaps, angles (deg), curvature differences)`` of our curve's
    ``edge`` at each end with its adjacent edge (``joins``: the edges or None)."""
    from nurbs_wb.fc.joins import join_record
    lines, gaps, angles, curvs = [], [], [], []
    for i, neighbour in enumerate(joins):
        if neighbour is None:
            gaps.append(-1.0)
            angles.append(-1.0)
            curvs.append(-1.0)
            continue
        where = ("start", "end")[i]
        try:
            rec = join_record(edge, bool(i), neighbour, order=2)
        except InputError as exc:
            lines.append("%s: not measured (%s)" % (where, exc))
            gaps.append(-1.0)
            angles.append(-1.0)
            curvs.append(-1.0)
            continue
        lines.append("%s: %s" % (where, rec.text()))
        gaps.append(rec.gap)
        angles.append(float(np.degrees(rec.angle)))
        curvs.append(rec.curvature)
    return lines, gaps, angles, curvs


def handle_vectors(points, record):
    """``(bases, tips)`` of the imposed tangents (ends and points): the data point and the
    tip of its tangent handle, ``Q + C' * mean interval / 3`` -- the edit mode's handle
    (docs/methods.md#decision-handle-scales)."""
    from nurbs_wb.core.editing import tangent_handle
    cons = getattr(record, "constraints", None)
    if cons is None:
        return [], []
    n = len(points)
    items = [(c.index, c) for c in cons.points]
    if cons.start is not None:
        items.append((0, cons.start))
    if cons.end is not None:
        items.append((n - 1, cons.end))
    bases, tips = [], []
    for k, c in items:
        bases.append(points[k])
        tips.append(points[k] + tangent_handle(c.magnitude * np.asarray(c.tangent),
                                               record.parameters))
    return bases, tips
