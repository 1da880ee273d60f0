"""The OCC side of fitting and fairing: an edge's B-spline for *Fair*, and OCC's own
``approximate`` at the same tolerance as a cross-check (docs/methods.md#fit-tolerance).

:func:`occ_approximate` calls ``Part.BSplineCurve.approximate`` with ``DegMin = DegMax =``
the degree, continuity C2 (C1 for degree 2), chord-length parameters and the tolerance, and
measures the result the way our fits are measured: the true distance of every point to the
curve (:func:`nurbs_wb.core.foot_points.nearest_points` on the same geometry).  OCC's time
grows quadratically with the number of points, so features run it on demand for large
inputs.
"""
import time
from dataclasses import dataclass

import numpy as np

from nurbs_wb.errors import InputError, NurbsError
from nurbs_wb.fc.convert import curve_from_part, to_vectors


@dataclass
class OccApproximationRecord:
    """OCC's ``approximate`` at a tolerance: poles, true max deviation, seconds."""
    n_poles: int
    max_deviation: float
    seconds: float
    degree: int


def occ_approximate(points, tolerance, degree=3):
    """``(Part.BSplineCurve, OccApproximationRecord)`` of OCC's tolerance approximation."""
    import Part
    from nurbs_wb.core.foot_points import nearest_points
    Q = np.asarray(points, dtype=float)
    bs = Part.BSplineCurve()
    t0 = time.perf_counter()
    try:
        bs.approximate(Points=to_vectors(Q), DegMin=int(degree), DegMax=int(degree),
                       Tolerance=float(tolerance), Continuity="C2" if degree >= 3 else "C1",
                       ParamType="ChordLength")
    except Exception as exc:          # OCC reports failures as bare Part.OCCError
        raise NurbsError("OCC's approximate failed at tolerance %g: %s" % (tolerance, exc))
    seconds = time.perf_counter() - t0
    _, d = nearest_points(Q, curve_from_part(bs))
    return bs, OccApproximationRecord(n_poles=bs.NbPoles, max_deviation=float(d.max()),
                                      seconds=seconds, degree=bs.Degree)


def bspline_to_fair(obj, subs=None):
    """The core B-spline *Fair* works on, from its link ``(obj, subs)``: the linked edge
    (:func:`bspline_of_edge`), or, for an object whose shape is one wire of several edges
    (a Draft wire, a polygon, a sketch), those edges joined end to end
    (:func:`nurbs_wb.fc.curve_inputs.wire_curve`: a polyline is a degree-1 B-spline with
    its corners)."""
    from nurbs_wb.fc.edge_source import linked_edge
    subs = [s for s in (subs or []) if s]
    shape = getattr(obj, "Shape", None) if obj is not None else None
    if not subs and shape is not None and not shape.isNull() and len(shape.Edges) > 1 \
            and len(shape.Wires) == 1:
        from nurbs_wb.fc.curve_inputs import wire_curve
        curve = wire_curve(shape.Wires[0].OrderedEdges, obj.Label)
        if curve.is_rational:
            raise InputError("%s has arcs or conics (rational curves); Fair needs a "
                             "non-rational B-spline: make one with Fit curve first" % obj.Label)
        return curve
    return bspline_of_edge(linked_edge(obj, subs))


def bspline_of_edge(edge):
    """The core :class:`~nurbs_wb.core.bspline.BSplineCurve` of ``edge`` (its trimmed
    range), for *Fair*; a rational curve (circle, ellipse, NURBS) is an :class:`InputError`
    naming the fix."""
    import Part
    curve = edge.Curve
    if not isinstance(curve, Part.BSplineCurve):
        try:
            curve = edge.toNurbs().Edges[0].Curve
        except Exception as exc:
            raise InputError("the edge cannot be converted to a B-spline: %s" % exc)
    else:
        curve = curve.copy()
        first, last = edge.FirstParameter, edge.LastParameter
        lo, hi = curve.FirstParameter, curve.LastParameter
        if not curve.isPeriodic() and (first > lo + 1e-12 or last < hi - 1e-12):
            curve.segment(first, last)
    if curve.isRational():
        raise InputError("the edge is a rational curve (a conic or a weighted NURBS); Fair "
                         "needs a non-rational B-spline: make one with Fit curve first")
    return curve_from_part(curve)
