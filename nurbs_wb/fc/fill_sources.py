"""Boundary edges of an N-sided hole -> cubic Bézier sides for :mod:`nurbs_wb.core.nsided`.

* :func:`edges_from_links` resolves ``PropertyLinkSubList`` values (``(obj, "EdgeN")`` or
  ``(obj, ("Edge1", "Edge2"))``) into global ``Part.Edge`` objects with readable names.
* :func:`edge_to_cubic` turns one edge into a cubic Bézier control polygon: exactly when the
  edge is a line, a Bézier curve of degree <= 3 or a single-span non-rational B-spline of
  degree <= 3 (trimmed with ``segment`` and degree-elevated); otherwise by a least-squares
  cubic through samples of the edge (:func:`nurbs_wb.core.nsided.fit_cubic_bezier`), with
  the deviation measured by OCC (distance of points of the cubic to the edge).
* :func:`boundary_sides` does both for a list of links and checks that the edges form one
  closed loop (any order, any orientation), naming the offending edges otherwise.
"""
import numpy as np

import Part

from nurbs_wb.core.nsided import fit_cubic_bezier, order_boundary_loop
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import bezier_curve_to_part, to_array
from nurbs_wb.fc.links import sub_element_links
from nurbs_wb.fc.points import edge_from_link

#: number of edge samples used when an edge must be approximated by a cubic
FIT_SAMPLES = 41
#: points of the fitted cubic checked against the edge
CHECK_SAMPLES = 25


def _normalise(links):
    """``[(obj, sub)]`` with one sub-element name per entry (a whole object: its one edge)."""
    out = []
    for obj, sub in sub_element_links(links):
        if not sub:
            edges = obj.Shape.Edges if hasattr(obj, "Shape") else []
            if len(edges) != 1:
                raise InputError("%s has %d edges: select the boundary edges themselves "
                                 "(EdgeN), not the whole object" % (obj.Label, len(edges)))
            sub = "Edge1"
        out.append((obj, sub))
    return out


def edges_from_links(links):
    """``[(name, Part.Edge)]`` in global coordinates, e.g. ``("Sketch.Edge2", edge)``."""
    out = []
    for obj, sub in _normalise(links):
        if not sub.startswith("Edge"):
            raise InputError("%s.%s is not an edge: the N-sided fill takes boundary edges"
                             % (obj.Label, sub))
        out.append(("%s.%s" % (obj.Label, sub), edge_from_link((obj, [sub]))))
    return out


def _exact_cubic(edge):
    """Control polygon (4, 3) if the edge is exactly a cubic Bézier, else None."""
    c = edge.Curve
    a, b = edge.FirstParameter, edge.LastParameter
    name = type(c).__name__
    if name in ("Line", "LineSegment"):
        p0, p1 = to_array([edge.valueAt(a), edge.valueAt(b)])
        return p0 + np.outer(np.arange(4) / 3.0, p1 - p0)
    if name == "BezierCurve":
        bc = c.copy()
        if bc.isRational() or bc.Degree > 3:
            return None
        if abs(a - bc.FirstParameter) > 1e-12 or abs(b - bc.LastParameter) > 1e-12:
            bc.segment(a, b)
        if bc.Degree < 3:
            bc.increase(3)
        return to_array(bc.getPoles())
    if name == "BSplineCurve":
        bs = c.copy()
        if bs.isRational() or bs.Degree > 3 or bs.isPeriodic():
            return None
        if abs(a - bs.FirstParameter) > 1e-12 or abs(b - bs.LastParameter) > 1e-12:
            bs.segment(a, b)
        if bs.NbKnots != 2:
            return None
        if bs.Degree < 3:
            bs.increaseDegree(3)
        return to_array(bs.getPoles())
    return None


def fitted_deviation(edge, poles, samples=CHECK_SAMPLES):
    """Max distance from points of the cubic ``poles`` to ``edge`` (OCC ``distToShape``)."""
    bc = bezier_curve_to_part(poles)
    dev = 0.0
    for t in np.linspace(0.0, 1.0, samples):
        d = edge.distToShape(Part.Vertex(bc.value(float(t))))[0]
        dev = max(dev, d)
    return float(dev)


def edge_to_cubic(edge, samples=FIT_SAMPLES):
    """``(poles (4, 3), deviation, exact)`` of the cubic Bézier standing for ``edge``.

    The cubic runs in the edge's parametric direction.  ``deviation`` is 0 when exact.
    """
    if edge.isClosed() or edge.Length <= 0:
        raise InputError("a boundary edge is closed or has zero length: each side of the hole "
                         "must run between two different corners")
    poles = _exact_cubic(edge)
    if poles is not None:
        return poles, 0.0, True
    a = edge.FirstParameter
    pts = to_array(edge.discretize(Number=int(samples)))
    p0 = to_array([edge.valueAt(a)])[0]
    if np.linalg.norm(pts[0] - p0) > np.linalg.norm(pts[-1] - p0):
        pts = pts[::-1]
    poles, _ = fit_cubic_bezier(pts)
    return poles, fitted_deviation(edge, poles), False


def boundary_sides(links, tol=1e-7):
    """Cubic sides for the linked edges, checked to form one closed loop.

    Returns ``(names, sides (N, 4, 3), fit_deviations, exact_flags)`` in the links' order.
    """
    named = edges_from_links(links)
    if len(named) < 3:
        raise InputError("an N-sided fill needs at least 3 boundary edges forming a closed loop "
                         "(got %d): select the edges around the hole" % len(named))
    names = [n for n, _ in named]
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise InputError("edge %s is selected twice: each boundary edge once" % ", ".join(dup))
    ends = []
    for name, e in named:
        ends.append(to_array([e.valueAt(e.FirstParameter), e.valueAt(e.LastParameter)]))
    try:
        order_boundary_loop(ends, tol)
    except InputError as exc:
        legend = "; ".join("edge %d = %s" % (i, n) for i, n in enumerate(names, 1))
        raise InputError("%s (%s)" % (exc, legend)) from None
    sides, devs, exact = [], [], []
    for name, e in named:
        try:
            p, d, x = edge_to_cubic(e)
        except InputError as exc:
            raise InputError("%s: %s" % (name, exc)) from None
        sides.append(p)
        devs.append(d)
        exact.append(x)
    return names, np.array(sides), devs, exact
