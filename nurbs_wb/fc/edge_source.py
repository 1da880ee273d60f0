"""Any FreeCAD edge as a :class:`~nurbs_wb.core.curve_source.CurveSource`.

``edge_source(edge)`` reads ``Edge.Curve`` (which carries the edge's placement)
and the edge's parameter range and builds a vectorised source on the *same*
parameter:

* lines, circles and ellipses: exact numpy formulas from the geometry's axes;
* B-spline and Bézier curves: the exact core :class:`BSplineCurve`
  (:func:`~nurbs_wb.fc.convert.curve_from_part`), quadrature panels per knot span;
* anything else (offset curves, parabolas, hyperbolas, …): the edge's own
  ``valueAt`` / ``derivative1At`` / ``derivative2At`` evaluated point by point.

Every fast form is checked against ``Edge.valueAt`` at a few parameters; on a
mismatch the point-by-point form is used.  The result implements the ``CurveSource``
protocol (see :mod:`nurbs_wb.core.curve_source`) on the edge parameter.  Arc length comes from the source's
Gauss–Legendre quadrature (compare ``Edge.Length``).  The source follows the
curve's parameter direction (the edge orientation flag is ignored).
"""
import numpy as np

import Part

from nurbs_wb.core.curve_source import AnalyticCurve
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_from_part

#: kinds reported by :func:`edge_kind`
KINDS = ("line", "circle", "ellipse", "bspline", "bezier", "generic")


def edge_kind(edge):
    """The geometry kind of an edge's curve (see :data:`KINDS`)."""
    c = edge.Curve
    if isinstance(c, (Part.Line, Part.LineSegment)):
        return "line"
    if isinstance(c, Part.Circle):
        return "circle"
    if isinstance(c, Part.Ellipse):
        return "ellipse"
    if isinstance(c, Part.BSplineCurve):
        return "bspline"
    if isinstance(c, Part.BezierCurve):
        return "bezier"
    return "generic"


def _vec(v):
    return np.array([v.x, v.y, v.z], dtype=float)


def _conic(centre, X, Y, a, b):
    def f(t):
        return centre + a * np.cos(t)[:, None] * X + b * np.sin(t)[:, None] * Y

    def d1(t):
        return -a * np.sin(t)[:, None] * X + b * np.cos(t)[:, None] * Y

    def d2(t):
        return -a * np.cos(t)[:, None] * X - b * np.sin(t)[:, None] * Y
    return f, d1, d2


def _functions(edge, kind):
    """(point, first, second derivative) functions of the edge parameter."""
    c = edge.Curve
    t0, t1 = edge.FirstParameter, edge.LastParameter
    if kind == "line":
        A, B = _vec(c.value(t0)), _vec(c.value(t1))
        d = (B - A) / (t1 - t0)
        return (lambda t: A + (np.asarray(t) - t0)[:, None] * d,
                lambda t: np.repeat(d[None, :], np.size(t), 0),
                lambda t: np.zeros((np.size(t), 3))), None
    if kind in ("circle", "ellipse"):
        centre, axis, X = _vec(c.Center), _vec(c.Axis), _vec(c.XAxis)
        Y = np.cross(axis, X)
        if kind == "circle":
            a = b = float(c.Radius)
        else:
            a, b = float(c.MajorRadius), float(c.MinorRadius)
        return _conic(centre, X, Y, a, b), None
    if kind in ("bspline", "bezier"):
        bs = c if kind == "bspline" else c.toBSpline()
        core = curve_from_part(bs)
        spans = core.span_parameters()
        inner = spans[(spans > t0) & (spans < t1)]
        edges = np.concatenate([[t0], inner, [t1]])
        breaks = np.concatenate([np.linspace(x, y, 5)[:-1] for x, y in
                                 zip(edges[:-1], edges[1:])] + [[t1]])
        return (core.evaluate, lambda t: core.derivative(t, 1),
                lambda t: core.derivative(t, 2), core.point_and_derivative), breaks
    return _generic(edge), None


def _generic(edge):
    def loop(method):
        def fn(t):
            return np.array([[v.x, v.y, v.z] for v in map(method, np.ravel(t))],
                            dtype=float).reshape(-1, 3)
        return fn
    return loop(edge.valueAt), loop(edge.derivative1At), loop(edge.derivative2At)


def _matches(edge, f, tol):
    t = np.linspace(edge.FirstParameter, edge.LastParameter, 9)
    ref = np.array([_vec(edge.valueAt(float(x))) for x in t])
    return np.max(np.linalg.norm(f(t) - ref, axis=1)) <= tol


def edge_source(edge, panels=256):
    """A curve source for a ``Part.Edge`` (see the module docstring).

    The returned source has extra attributes ``kind`` and ``edge_length``
    (``Edge.Length``, for comparison).
    """
    if not isinstance(edge, Part.Edge):
        raise InputError("a curve source needs an edge, got %s" % type(edge).__name__)
    if edge.isNull() or edge.Length <= 0:
        raise InputError("the edge has zero length; pick a proper curve edge")
    kind = edge_kind(edge)
    t0, t1 = float(edge.FirstParameter), float(edge.LastParameter)
    if not (np.isfinite(t0) and np.isfinite(t1)):
        raise InputError("the edge is unbounded (infinite parameter range); trim it first")
    tol = 1e-9 * max(1.0, edge.BoundBox.DiagonalLength)
    try:
        fns, breaks = _functions(edge, kind)
        if not _matches(edge, fns[0], tol):
            raise ValueError("fast form does not match the edge")
    except Exception:
        kind = kind + "(generic)" if kind != "generic" else kind
        fns, breaks = _generic(edge), None
    src = AnalyticCurve(fns[0], fns[1], fns[2], t0, t1, panels=panels, breaks=breaks,
                        point_and_derivative_fn=fns[3] if len(fns) > 3 else None)
    src.kind = kind
    src.edge_length = float(edge.Length)
    return src


def linked_edge(obj, subs=None):
    """The edge named by a link ``(obj, ["EdgeN"])`` or the only edge of ``obj``.

    Global placement is applied (``getSubObject``).  Raises :class:`InputError`
    with the fix when the link does not name exactly one edge.
    """
    if obj is None:
        raise InputError("no source curve: link an edge (object + EdgeN)")
    subs = [s for s in (subs or []) if s]
    if subs:
        if len(subs) > 1:
            raise InputError("link one edge only, got %s" % ", ".join(subs))
        if not subs[0].startswith("Edge"):
            raise InputError("%s.%s is not an edge: link an EdgeN" % (obj.Label, subs[0]))
        shape = obj.getSubObject(subs[0])
        if shape is None or shape.isNull():
            raise InputError("%s has no %s" % (obj.Label, subs[0]))
        return shape
    shape = getattr(obj, "Shape", None)
    if shape is None or shape.isNull():
        raise InputError("the source %s has no shape" % obj.Label)
    edges = shape.Edges
    if len(edges) != 1:
        raise InputError("the source %s has %d edges: select one of them (link object + "
                         "EdgeN)" % (obj.Label, len(edges)))
    return edges[0]

