"""Quality analysis of an interpolated edge against a reference edge (docs/methods.md#quality).

``analyse_edge`` measures any edge with the thesis measures of
:mod:`nurbs_wb.core.quality` ((4.1)-(4.9)) against a reference curve, which is either a
chosen edge or, by default, OCC's interpolant through the same data points
(``Part.BSplineCurve.interpolate``).  Lines, arcs and conics (and Bézier curves) are
measured on their exact (rational) B-spline form (:func:`edge_bspline`), so their curvature
is exact; other curves (offsets, ...) on OCC's NURBS form of the edge.  No GUI.

* Data points: the source object's ``DataPoints``/``Points`` property when it has one
  (tried in global and in the object's local coordinates, whichever lies on the edge),
  else a B-spline edge at its knots (natural knots: knots = data parameters, thesis
  (2.45)), else :data:`SAMPLE_POINTS` points equally spaced in the edge's parameter.
* Data parameters ``s_k``: foot points of the data points on the analysed curve.
* True arc lengths ``xi_k``: arc length of the foot points on the reference curve
  (the reference is reversed if it runs the other way).
"""
from dataclasses import dataclass

import numpy as np

from nurbs_wb.core import quality
from nurbs_wb.core.curve_source import SplineSource
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_from_part, to_array
from nurbs_wb.fc.crosscheck import occ_interpolant


@dataclass
class EdgeAnalysis:
    """Result of :func:`analyse_edge`."""
    positional: quality.PositionalErrorRecord
    curvature: quality.CurvatureErrorRecord
    deviation: quality.DeviationRecord
    params: np.ndarray
    data_lengths: np.ndarray
    data_points: np.ndarray
    reference_name: str
    data_source: str

    def summary_lines(self):
        return [
            "reference: %s" % self.reference_name,
            "data points: %d (%s)" % (len(self.data_points), self.data_source),
            "max positional error: %.6g" % self.positional.max,
        ] + self.curvature_lines() + [
            "max curve-to-curve distance: %.6g" % self.deviation.max,
            "data parameters: " + ", ".join("%.5f" % s for s in self.params),
        ]

    def curvature_lines(self):
        """The curvature error in words: undefined against a straight reference."""
        if self.curvature.straight:
            return ["the reference is straight: the relative curvature error is undefined"]
        return ["max curvature error: %.4g %%" % self.curvature.max_percent,
                "curvature error: %s" % quality.curvature_error_in_words(self.curvature)]


#: data points of an edge that has neither data points nor knots of its own (a line, an arc)
SAMPLE_POINTS = 9


def part_bspline(edge):
    """``Part.BSplineCurve`` of any edge, on the edge's range: a B-spline as it is, a Bézier
    curve by its exact B-spline form; lines, circles, ellipses, parabolas and hyperbolas
    exactly (OCC's ``Edge.toNurbs``: rational quadratic conics); other curves as OCC
    converts them."""
    import Part
    if not isinstance(edge, Part.Edge) or edge.isNull():
        raise InputError("select an edge")
    geom = getattr(edge, "Curve", None)
    if isinstance(geom, Part.BSplineCurve):
        return geom
    if isinstance(geom, Part.BezierCurve):
        return geom.toBSpline()
    first, last = edge.FirstParameter, edge.LastParameter
    attempts = (lambda: edge.toNurbs().Edges[0].Curve,       # exact conics
                lambda: geom.toNurbs(first, last),
                lambda: geom.toBSpline(first, last))
    failure = None
    for attempt in attempts:
        try:
            out = attempt()
        except Exception as exc:           # this FreeCAD cannot convert it that way
            failure = exc
            continue
        if isinstance(out, Part.BezierCurve):
            out = out.toBSpline()
        if isinstance(out, Part.BSplineCurve):
            return out
    raise InputError("this %s edge cannot be converted to a B-spline (%s): select a curve "
                     "edge" % (type(geom).__name__, failure))


def edge_bspline(edge):
    """Core curve of any edge (see :func:`part_bspline`; exact for lines and conics)."""
    return curve_from_part(part_bspline(edge))


def object_data_points(obj, curve, tol=1e-6):
    """Data points of ``obj`` (``DataPoints``/``Points`` property) in global coordinates,
    or None.  Tries the values as stored and transformed by the object's placement."""
    for name in ("DataPoints", "Points"):
        vals = getattr(obj, name, None)
        if not vals or len(vals) < 2:
            continue
        candidates = [to_array(vals)]
        pl = getattr(obj, "Placement", None)
        if pl is not None and not pl.isIdentity():
            candidates.append(to_array([pl.multVec(v) for v in vals]))
        best = min(candidates,
                   key=lambda p: quality.points_to_curve_distance(p, curve).max)
        scale = max(1.0, float(column_ranges(best).max()))
        if quality.points_to_curve_distance(best, curve).max <= tol * scale:
            return best
    return None


def analyse_edge(edge, reference_edge=None, data_points=None, samples=129,
                 variant=quality.CURVATURE_VARIANTS[0], data_source="given", tol=1e-9):
    """:class:`EdgeAnalysis` of ``edge`` against ``reference_edge`` (a ``Part.Edge``, a
    ``Part.BSplineCurve`` or None for the OCC interpolant through the data points).

    ``tol`` is the stop criterion of the (4.6) iteration; tighter than the thesis's 1e-4 so
    that nearly identical curves show errors near zero (with 1e-4 the floor is ~1e-5; the
    chord-based (4.5) sampling itself leaves ~1e-7 relative to the span length)."""
    import Part
    curve = edge_bspline(edge)
    if data_points is None:
        if isinstance(getattr(edge, "Curve", None), Part.BSplineCurve):
            params, data_source = curve.span_parameters(), "curve at its knots"
        else:
            lo, hi = curve.domain
            params = np.linspace(lo, hi, SAMPLE_POINTS)
            data_source = "%d points along the %s" % (SAMPLE_POINTS,
                                                      type(edge.Curve).__name__.lower())
        data_points = curve.evaluate(params)
    data_points = np.asarray(data_points, dtype=float)
    if len(data_points) < 2:
        raise InputError("need at least 2 data points to analyse a curve")
    params = foot_parameters(data_points, curve)
    closed = is_closed(curve)
    lo, hi = curve.domain
    if closed and len(params) > 2 and params[0] == lo and params[-1] < hi:
        # a closed curve through points that do not repeat the first: measure its last span
        data_points = np.vstack([data_points, data_points[:1]])
        params = np.append(params, hi)
        data_source += ", and back to the first"
    if np.any(np.diff(params) <= 0):
        raise InputError("the data points are not in order along the curve (or repeat): "
                         "cannot form spans for the error measures")
    ref, ref_name = reference_curve(reference_edge, data_points, closed=closed)
    ref_u = foot_parameters(data_points, ref)
    if np.sum(np.diff(ref_u) < 0) > np.sum(np.diff(ref_u) > 0):
        ref = ref.reversed()
        ref_u = foot_parameters(data_points, ref)
    source = SplineSource(ref)
    lengths = source.length_at_parameter(ref_u)
    if np.any(np.diff(lengths) < 0):
        raise InputError("the data points are not in order along the reference (%s): choose "
                         "a reference that runs along the analysed curve" % ref_name)
    pos = quality.positional_error(curve, source, params, lengths, samples=samples, tol=tol)
    curv = quality.curvature_error(curve, source, params, lengths, samples=samples,
                                   variant=variant, positional=pos)
    dev = quality.curve_to_curve_deviation(curve, ref)
    return EdgeAnalysis(pos, curv, dev, params, lengths, data_points, ref_name, data_source)


def is_closed(curve, tol=1e-9):
    """Whether the core ``curve`` ends where it starts (relative ``tol``)."""
    ends = curve.evaluate(np.array(curve.domain, dtype=float))
    scale = max(1.0, float(column_ranges(curve.evaluate(curve.span_parameters())).max()))
    return float(np.linalg.norm(ends[1] - ends[0])) <= tol * scale


def foot_parameters(points, curve, tol=1e-7):
    """Foot-point parameters of ``points`` on ``curve``.  On a closed curve a point whose
    foot is at the seam has two parameters: the first data point takes the start, the last
    the end (a full circle sampled from 0 to 360°, a closed interpolant at its knots)."""
    u, _ = quality.project_points_to_curve(points, curve)
    if len(u) > 2 and is_closed(curve):
        lo, hi = curve.domain
        feet = curve.evaluate(np.array([lo, u[0], u[-1]]))
        scale = max(1.0, float(column_ranges(points).max()))
        seam = np.linalg.norm(feet[1:] - feet[0], axis=1) <= tol * scale
        if seam[0]:
            u[0] = lo
        if seam[1]:
            u[-1] = hi
    return u


def reference_curve(reference_edge, data_points, closed=False):
    """``(core BSplineCurve, description)`` of the reference: ``reference_edge`` (a
    ``Part.Edge`` or ``Part.BSplineCurve``), or OCC's interpolant through ``data_points``
    (periodic if ``closed``)."""
    import Part
    if reference_edge is None:
        geom = occ_interpolant(data_points, closed=closed)
        name = "OCC interpolant through the data points"
    elif isinstance(reference_edge, Part.BSplineCurve):
        geom, name = reference_edge, "given B-spline"
    else:
        geom = part_bspline(reference_edge)
        name = "reference edge (%s)" % type(reference_edge.Curve).__name__
    return curve_from_part(geom), name


def analyse_object_edge(obj, sub=None, reference=None, samples=129):
    """:func:`analyse_edge` for ``obj``'s edge ``sub`` (default its first edge); the data
    points come from the object's properties when it has them.  ``reference``: None or an
    ``(object, "EdgeN")`` pair."""
    edge = obj.getSubObject(sub) if sub else obj.Shape.Edges[0]
    curve = edge_bspline(edge)
    pts = object_data_points(obj, curve)
    ref_edge = None
    if reference is not None:
        robj, rsub = reference
        ref_edge = robj.getSubObject(rsub) if rsub else robj.Shape.Edges[0]
    return analyse_edge(edge, ref_edge, pts, samples,
                        data_source="object property" if pts is not None else "given")
