"""Where a curve meets an edge: the edge's end jet (OCC evaluation) and the continuity
report of a join (docs/methods.md#constraints-edges, docs/methods.md#continuity-report).

* :func:`edge_jet` -- point, unit tangent, curvature vector and its arc-length derivative of
  a ``Part.Edge`` at a parameter, from OCC's ``derivative1At`` .. ``derivative3At``;
* :func:`touching_end` -- which end of an edge touches a point (or an :class:`InputError`
  naming the distance);
* :func:`continuing_jet` -- the jet a curve end must match to continue an edge there
  (oriented along the curve: leaving the edge at the curve's start, entering it at its end);
* :func:`join_record` -- the measured continuity of a curve edge's end with a neighbour edge
  (:class:`nurbs_wb.core.join_continuity.JoinRecord`).
"""
import numpy as np

import FreeCAD
import Part

from nurbs_wb.core.join_continuity import arc_length_jet, join_measures, reversed_jet
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import to_array
from nurbs_wb.fc.points import COINCIDENT

END_NAMES = ("start", "end")


def _xyz(v):
    return np.array([v.x, v.y, v.z], dtype=float)


def edge_jet(edge, u, order=3):
    """``(point, (T, K, K'))`` of ``edge`` at parameter ``u`` (entries beyond ``order`` are
    None), in the edge's own direction."""
    d = [_xyz(edge.derivative1At(u))]
    if order >= 2:
        d.append(_xyz(edge.derivative2At(u)))
    if order >= 3:
        d.append(_xyz(edge.derivative3At(u)))
    try:
        jet = arc_length_jet(*d)
    except InputError:
        raise InputError("the edge has a zero tangent at its end (a degenerate edge): pick "
                         "another edge")
    return _xyz(edge.valueAt(u)), jet


def touch_limit(edge, size=0.0):
    """How close a point must be to an edge end to touch it: ``1e-9`` of the larger of the
    edge's and the data's size (at least OCC's confusion distance)."""
    return max(1e-9 * max(edge.BoundBox.DiagonalLength, float(size)), COINCIDENT)


def points_near_edge(edge, points, limit, samples=2001):
    """Indices of the rows of ``points`` (``(n, 3)``) within ``limit`` of ``edge``.

    Candidates are the points within ``limit + h`` of ``samples`` points spaced ``h`` along
    the edge (a point within ``limit`` of the edge is within ``limit + h/2`` of a sample);
    each candidate is confirmed by OCC's distance, so there is one OCC call per point near
    the edge, not per data point."""
    from scipy.spatial import cKDTree
    P = np.asarray(points, dtype=float).reshape(-1, 3)
    if not len(P):
        return []
    at = to_array(edge.discretize(Number=int(samples)))
    h = edge.Length / (int(samples) - 1)
    d, _ = cKDTree(at).query(P, distance_upper_bound=float(limit) + h)
    return [int(k) for k in np.nonzero(np.isfinite(d))[0]
            if edge.distToShape(Part.Vertex(FreeCAD.Vector(*P[k])))[0] <= limit]


def touching_end(edge, point, what, size=0.0):
    """``(u, at_last)`` of the end of ``edge`` at ``point``; :class:`InputError` when neither
    end touches it (``what`` names the curve end in the message)."""
    p = FreeCAD.Vector(*[float(x) for x in point])
    u0, u1 = edge.FirstParameter, edge.LastParameter
    d0, d1 = (edge.valueAt(u0) - p).Length, (edge.valueAt(u1) - p).Length
    limit = touch_limit(edge, size)
    if min(d0, d1) > limit:
        raise InputError("the edge does not touch the %s (its nearest end is %.6g away): "
                         "pick an edge that ends at that point, or move the point onto the "
                         "edge's end" % (what, min(d0, d1)))
    return (u1, True) if d1 <= d0 else (u0, False)


def continuing_jet(edge, point, leaving, what, order=3, size=0.0):
    """``(edge end point, jet)`` that a curve end at ``point`` matches to continue ``edge``:
    ``leaving=True`` (the curve starts there) orients the jet away from the edge,
    ``leaving=False`` (the curve ends there) into it."""
    u, at_last = touching_end(edge, point, what, size)
    end, jet = edge_jet(edge, u, order)
    # the edge's own direction points away from it at its last vertex, into it at its first
    if at_last != leaving:
        jet = reversed_jet(jet)
    return end, jet


def curve_end_jet(curve_edge, at_end, order=3):
    """``(point, jet)`` of our curve's edge at its start or end, in its own direction."""
    u = curve_edge.LastParameter if at_end else curve_edge.FirstParameter
    return edge_jet(curve_edge, u, order)


def join_record(curve_edge, at_end, neighbour, order=2, size=0.0):
    """The continuity of ``curve_edge``'s start (``at_end=False``) or end with the edge
    ``neighbour`` touching it, measured on both Part edges
    (:func:`nurbs_wb.core.join_continuity.join_measures`; ``order`` 3 adds the G3 measure)."""
    p, jet = curve_end_jet(curve_edge, at_end, order)
    q, njet = continuing_jet(neighbour, p, leaving=not at_end,
                             what="curve's %s" % END_NAMES[at_end], order=order,
                             size=max(size, curve_edge.Length))
    length = curve_edge.Length
    if at_end:                       # travel: our curve, then into the neighbour
        return join_measures(p, jet, q, njet, length)
    return join_measures(q, njet, p, jet, length)
