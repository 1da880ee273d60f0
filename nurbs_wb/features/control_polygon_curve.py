"""Control-polygon curve: one set of control points, a Bézier / B-spline / NURBS switch.

The teaching object of the course report (docs/methods.md#control-polygon): the same control
points give a native ``Part.BezierCurve`` (degree = points - 1, global control), a clamped or
unclamped ``Part.BSplineCurve`` of any degree (local control) or a rational
``Part.BSplineCurve`` (weights), so editing one point shows local versus global behaviour.
Optionally the de Casteljau construction at a parameter ``t`` (Bézier type; de Boor's
construction for the B-spline and NURBS types, ``t`` scaled to the domain) or the control
polygon is shown with the curve.  The constructions are display-only: the ``Shape`` is the
curve alone (Part tools receive just the curve); the construction is stored in the read-only
``ConstructionPoints`` / ``ConstructionCounts`` (one polyline per level) and
``PointAtParameter``, which the view provider draws.  The Bézier type also outputs the
subdivision at ``t`` (``LeftPoles``, ``RightPoles``).

Control points come from the ``Points`` vector list or, when ``Source`` links objects, from
those (sketch vertices, Points objects, wires -- :func:`nurbs_wb.fc.points.points_from_links`).
"""
import numpy as np

from nurbs_wb.core.bezier import bezier_split, de_boor, de_casteljau
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, all_or_nothing, factory, teaching_view
from nurbs_wb.fc.convert import bezier_curve_to_part, curve_to_part, to_array, to_vector
from nurbs_wb.fc.links import is_link, link_sub_list

CURVE_TYPES = ("Bezier", "BSpline", "NURBS")
#: ClampedUniform: end knots of multiplicity p+1 (the curve touches the end points);
#: Uniform: equally spaced, unclamped (the curve starts inside the polygon);
#: Custom: the flat knot vector in ``Knots``.
KNOT_STYLES = ("ClampedUniform", "Uniform", "Custom")
#: OCC's Bézier limit (Geom_BezierCurve::MaxDegree)
MAX_BEZIER_DEGREE = 25


def control_polygon_knots(n_poles, degree, style="ClampedUniform", custom=None):
    """Flat knot vector of ``n_poles + degree + 1`` values on [0, 1] for ``style``."""
    n, p = int(n_poles), int(degree)
    if style == "ClampedUniform":
        inner = np.arange(1, n - p) / float(n - p)
        return np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
    if style == "Uniform":
        return np.arange(n + p + 1) / float(n + p)
    if style == "Custom":
        k = np.asarray(custom if custom is not None else [], dtype=float).ravel()
        if k.size != n + p + 1:
            raise InputError("custom knots: a degree-%d curve with %d control points needs "
                             "%d knots, %d given" % (p, n, n + p + 1, k.size))
        return k
    raise InputError("unknown knot style %r; use one of %s" % (style, ", ".join(KNOT_STYLES)))


def _check_points(points):
    P = np.asarray(points, dtype=float)
    if P.ndim != 2 or P.shape[0] < 2:
        raise InputError("a control polygon needs at least 2 points")
    if P.shape[1] == 2:
        P = np.hstack([P, np.zeros((len(P), 1))])
    if not np.all(np.isfinite(P)):
        raise InputError("control points contain NaN or inf")
    return P


def control_polygon_core(points, curve_type="Bezier", degree=3, knot_style="ClampedUniform",
                         knots=None, weights=None):
    """Core description: ``("Bezier", poles)`` or ``(type, BSplineCurve)`` (pure, testable)."""
    P = _check_points(points)
    n = len(P)
    if curve_type == "Bezier":
        if n - 1 > MAX_BEZIER_DEGREE:
            raise InputError("a Bézier curve of %d points has degree %d; FreeCAD allows at "
                             "most %d: use the BSpline type" % (n, n - 1, MAX_BEZIER_DEGREE))
        return "Bezier", P
    if curve_type not in CURVE_TYPES:
        raise InputError("unknown curve type %r; use one of %s"
                         % (curve_type, ", ".join(CURVE_TYPES)))
    p = int(degree)
    if p < 1 or p > n - 1:
        raise InputError("degree %d is impossible with %d control points: use 1 .. %d"
                         % (p, n, n - 1))
    U = control_polygon_knots(n, p, knot_style, knots)
    w = None
    if curve_type == "NURBS":
        w = np.ones(n) if weights is None or len(weights) == 0 else np.asarray(weights, float)
        if w.shape != (n,):
            raise InputError("NURBS needs one weight per control point (%d), %d given"
                             % (n, w.size))
        if np.any(w <= 0) or not np.all(np.isfinite(w)):
            raise InputError("weights must be positive numbers")
    return curve_type, BSplineCurve(p, U, P, w)


def control_polygon_geometry(points, curve_type="Bezier", degree=3,
                             knot_style="ClampedUniform", knots=None, weights=None):
    """Native ``Part.BezierCurve`` or ``Part.BSplineCurve`` for the control polygon."""
    kind, data = control_polygon_core(points, curve_type, degree, knot_style, knots, weights)
    if kind == "Bezier":
        return bezier_curve_to_part(data)
    return curve_to_part(data)


def de_casteljau_polylines(points, t):
    """The de Casteljau construction at ``t``: ``(polylines, C(t))``, one ``(k, 3)`` polyline
    per level with two points or more, level 0 (the control polygon) first."""
    P = _check_points(points)
    pt, levels = de_casteljau(P, float(t))
    return _levels(pt, levels)


def de_boor_polylines(curve, u):
    """De Boor's construction at ``u`` of a core B-spline/NURBS: ``(polylines, C(u))``.

    Level 0 is the part of the control polygon that acts on ``u`` (``p + 1`` poles).
    """
    pt, levels = de_boor(curve.degree, curve.knots, curve.poles, u, curve.weights)
    return _levels(pt, levels)


def _levels(pt, levels):
    return [np.asarray(lv, dtype=float) for lv in levels[:-1]], np.asarray(pt, dtype=float)


OUTPUTS = ("ActualDegree", "PointAtParameter", "Note", "LeftPoles", "RightPoles",
           "ConstructionPoints", "ConstructionCounts")
PROPERTIES = (
    ("App::PropertyVectorList", "Points", "ControlPolygon",
     "Control points (used when Source is empty)"),
    ("App::PropertyLinkSubList", "Source", "ControlPolygon",
     "Sketch, vertices or Points object giving the control points"),
    ("App::PropertyEnumeration", "CurveType", "Curve",
     "Bezier (degree = points - 1), BSpline (any degree) or NURBS (weights)"),
    ("App::PropertyIntegerConstraint", "Degree", "Curve",
     "B-spline/NURBS degree (ignored by the Bezier type)"),
    ("App::PropertyEnumeration", "KnotStyle", "Curve",
     "ClampedUniform (touches the end points), Uniform (unclamped) or "
     "Custom (Knots)"),
    ("App::PropertyFloatList", "Knots", "Curve",
     "Flat knot vector for the Custom knot style (points + degree + 1)"),
    ("App::PropertyFloatList", "Weights", "Curve",
     "NURBS weights, one per control point (empty: all 1)"),
    ("App::PropertyBool", "ShowDeCasteljau", "Construction",
     "Show the construction at Parameter: de Casteljau (Bezier type) or "
     "de Boor (BSpline, NURBS); display only, the Shape is the curve alone"),
    ("App::PropertyFloatConstraint", "Parameter", "Construction",
     "Parameter t of the de Casteljau construction"),
    ("App::PropertyBool", "ShowPolygon", "Construction",
     "Show the control polygon (display only)"),
    ("App::PropertyInteger", "ActualDegree", "Result",
     "Degree of the curve"),
    ("App::PropertyVector", "PointAtParameter", "Result",
     "Curve point at Parameter"),
    ("App::PropertyString", "Note", "Result",
     "What the shape holds"),
    ("App::PropertyVectorList", "LeftPoles", "Result",
     "Bezier type: control points of the part [0, t] (subdivision at t)"),
    ("App::PropertyVectorList", "RightPoles", "Result",
     "Bezier type: control points of the part [t, 1] (subdivision at t)"),
    ("App::PropertyVectorList", "ConstructionPoints", "Result",
     "The construction shown (not part of the Shape): its polylines' points, one after "
     "the other"),
    ("App::PropertyIntegerList", "ConstructionCounts", "Result",
     "Number of points of each construction polyline (level 0 first)"),
)


DEFAULTS = dict(CurveType=CURVE_TYPES[0], KnotStyle=KNOT_STYLES[0], Degree=(3, 1, 25, 1),
                Parameter=(0.5, 0.0, 1.0, 0.05))
ENUMERATIONS = {"CurveType": CURVE_TYPES, "KnotStyle": KNOT_STYLES}
KEYWORDS = {"curve_type": "CurveType", "degree": "Degree", "knot_style": "KnotStyle",
            "knots": "Knots", "weights": "Weights", "show_de_casteljau": "ShowDeCasteljau",
            "t": "Parameter", "show_polygon": "ShowPolygon"}


class ControlPolygonCurve(FeatureProxy):
    """Proxy: Bézier / B-spline / NURBS curve on editable control points."""

    VIEW_PROVIDER = teaching_view("NurbsWB_ControlPolygonCurve")
    PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS = PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS
    KEYWORDS = KEYWORDS

    def control_points(self, obj):
        """(n, 3) control points from ``Source`` if linked, else ``Points``."""
        if obj.Source:
            from nurbs_wb.fc.points import points_from_links
            return points_from_links(obj.Source)
        if not obj.Points:
            raise InputError("no control points: fill Points or link a sketch in Source")
        return to_array(obj.Points)

    def build(self, obj):
        P = self.control_points(obj)
        geom = control_polygon_geometry(P, obj.CurveType, obj.Degree, obj.KnotStyle,
                                        list(obj.Knots), list(obj.Weights))
        t = float(obj.Parameter)
        a, b = geom.FirstParameter, geom.LastParameter
        polylines, notes = self.construction(obj, P, a + t * (b - a))
        notes.insert(0, "%s curve of degree %d on %d control points"
                     % (obj.CurveType, geom.Degree, len(P)))
        left, right = bezier_split(P, t) if obj.CurveType == "Bezier" else \
            (np.zeros((0, 3)), np.zeros((0, 3)))
        return (geom.toShape(), left, right, int(geom.Degree), geom.value(a + t * (b - a)),
                notes, polylines)

    def construction(self, obj, P, u):
        """``(polylines, notes)`` the options show with the curve at its parameter ``u``: the
        de Casteljau / de Boor construction, else the control polygon (display only)."""
        t = float(obj.Parameter)
        if obj.ShowDeCasteljau:
            if obj.CurveType == "Bezier":
                levels, _ = de_casteljau_polylines(P, t)
                return levels, ["de Casteljau construction at t = %g" % t]
            _, core = control_polygon_core(P, obj.CurveType, obj.Degree, obj.KnotStyle,
                                           list(obj.Knots), list(obj.Weights))
            levels, _ = de_boor_polylines(core, u)
            return levels, ["de Boor construction at t = %g (u = %g)" % (t, u)]
        if obj.ShowPolygon:
            return [P], ["control polygon"]
        return [], []

    def assign(self, obj, result):
        shape, left, right, degree, point, notes, polylines = result
        obj.Shape = shape
        obj.ConstructionPoints = [to_vector(p) for lv in polylines for p in lv]
        obj.ConstructionCounts = [len(lv) for lv in polylines]
        obj.LeftPoles = [to_vector(p) for p in left]
        obj.RightPoles = [to_vector(p) for p in right]
        obj.ActualDegree = degree
        obj.PointAtParameter = point
        obj.Note = "; ".join(notes)


@factory(legacy=("source", "curve_type", "degree", "knot_style", "weights",
                 "show_de_casteljau", "t", "knots", "doc", "name"))
def make_control_polygon_curve(source=None, *, doc=None, name="ControlPolygonCurve",
                               curve_type="Bezier", degree=3, knot_style="ClampedUniform",
                               weights=None, show_de_casteljau=False, t=0.5, knots=None,
                               **options):
    """Create a control-polygon curve on the control points ``source``: points, or a link to
    a document object such as a sketch.  ``options``: ``show_polygon`` or property names."""
    def inputs(obj):
        if is_link(source):
            obj.Source = link_sub_list(source)
        else:
            obj.Points = [to_vector(p) for p in np.asarray(source, dtype=float)]
        if knots is not None:
            obj.Knots = [float(k) for k in knots]
        if weights is not None:
            obj.Weights = [float(w) for w in weights]
    options.update(curve_type=curve_type, degree=int(degree), knot_style=knot_style,
                   show_de_casteljau=bool(show_de_casteljau), t=float(t))
    return ControlPolygonCurve.create(doc, name, inputs, options)


@factory(legacy=("source", "t", "doc"))
def make_subdivided_curves(source=None, *, doc=None, name=None, t=None, **options):
    """Subdivision at ``t`` (default: its Parameter) of the Bézier control-polygon curve
    ``source``: two new Bézier control-polygon curves on ``[0, t]`` and ``[t, 1]``, named
    ``name + "_left"`` / ``"_right"`` (default name: the source's)."""
    obj = source
    if getattr(obj, "CurveType", None) != "Bezier":
        raise InputError("subdivision by de Casteljau needs a control-polygon curve of the "
                         "Bezier curve type (got %s)" % getattr(obj, "Label", obj))
    t = float(obj.Parameter if t is None else t)
    left, right = bezier_split(obj.Proxy.control_points(obj), t)
    doc, name = doc or obj.Document, name or obj.Name
    with all_or_nothing(doc):
        return (make_control_polygon_curve(left, doc=doc, name=name + "_left", **options),
                make_control_polygon_curve(right, doc=doc, name=name + "_right", **options))
