"""Curves read from document objects for section and network surfaces.

A link ``(obj, [])`` (a sketch, a wire, a Draft object, any shape with one wire or one edge)
gives one curve: its edges in wire order, each turned into an exact B-spline
(``Edge.toNurbs``: lines, arcs, conics and B-splines all exactly; arcs rational) and joined
end to end (:func:`nurbs_wb.core.compatibility.joined`).  A link ``(obj, ["Edge3", "Edge1"])``
gives one curve per named edge.  Global placements (containers) are applied.
"""
import numpy as np
import Part

from nurbs_wb.core import compatibility as cp
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_from_part
from nurbs_wb.fc.links import link_entries
from nurbs_wb.fc.points import container_shape

#: edges closer than this (relative to the wire's size) are taken as joined
JOIN_TOLERANCE = 1e-7


def edge_curve(edge):
    """Exact core :class:`BSplineCurve` of an edge, in the edge's direction."""
    try:
        # a B-spline edge as it is; others through ``toNurbs()`` of a copy: in FreeCAD 1.0
        # the curve of ``toNurbs()`` of a document object's edge cannot be read
        nurbs = edge if isinstance(edge.Curve, Part.BSplineCurve) \
            else edge.copy().toNurbs().Edges[0]
        bs = nurbs.Curve
    except Exception as exc:                       # OCC refuses some degenerate edges
        raise InputError("an edge could not be converted to a B-spline (%s)" % exc)
    if not isinstance(bs, Part.BSplineCurve):
        raise InputError("an edge of type %s could not be converted to a B-spline"
                         % type(edge.Curve).__name__)
    c = cp.clamped(curve_from_part(bs))
    a, b = nurbs.FirstParameter, nurbs.LastParameter
    lo, hi = c.domain
    if a - lo > 1e-12 * (hi - lo) or hi - b > 1e-12 * (hi - lo):
        c = cp.segment(c, a, b)
    if nurbs.Orientation == "Reversed":
        c = c.reversed()
    return c


def _ends(c):
    a, b = c.domain
    return c.evaluate(a), c.evaluate(b)


def wire_curve(edges, label):
    """One curve from a chain of edges (any order and direction along the chain)."""
    curves = [edge_curve(e) for e in edges]
    if len(curves) == 1:
        return curves[0]
    size = max(column_ranges(np.vstack([c.poles for c in curves])).max(), 1e-300)
    tol = JOIN_TOLERANCE * size
    chain = [curves.pop(0)]
    while curves:
        end = _ends(chain[-1])[1]
        best = min(range(len(curves)), key=lambda k: min(
            np.linalg.norm(p - end) for p in _ends(curves[k])))
        c = curves.pop(best)
        s, e = _ends(c)
        if np.linalg.norm(e - end) < np.linalg.norm(s - end):
            c = c.reversed()
            s, e = e, s
        if np.linalg.norm(s - end) > tol:
            if len(chain) == 1 and np.linalg.norm(_ends(chain[0])[0] - s) <= tol:
                chain[0] = chain[0].reversed()        # the first edge ran the other way
            elif len(chain) == 1 and np.linalg.norm(_ends(chain[0])[0] - e) <= tol:
                chain[0] = chain[0].reversed()
                c = c.reversed()
            else:
                raise InputError("%s: its edges do not form one chain (gap %.3g); select a "
                                 "connected wire" % (label, np.linalg.norm(s - end)))
        chain.append(c)
    return cp.joined(chain)


def _shape_curve(obj, shape, label):
    wires = shape.Wires
    if len(wires) > 1:
        raise InputError("%s has %d wires: select one of them (or its edges)"
                         % (label, len(wires)))
    edges = wires[0].OrderedEdges if wires else shape.Edges
    if not edges:
        raise InputError("%s has no edges: select a sketch, a wire or edges" % label)
    return wire_curve(edges, label)


def curves_from_links(links, what="curve"):
    """``[(BSplineCurve, label)]`` from a link list (see the module docstring).

    Raises :class:`InputError` naming the object when it has no usable shape."""
    out = []
    for obj, subs in link_entries(links):
        shape = getattr(obj, "Shape", None)
        if shape is None or shape.isNull():
            raise InputError("the %s %s has no shape" % (what, obj.Label))
        if not subs:
            out.append((_shape_curve(obj, container_shape(obj, shape), obj.Label), obj.Label))
            continue
        for sub in subs:
            label = "%s.%s" % (obj.Label, sub)
            if not sub.startswith("Edge"):
                raise InputError("%s is not an edge: select edges, sketches or wires" % label)
            try:
                edge = obj.getSubObject(sub)
            except Exception:
                edge = None
            if edge is None or edge.isNull():
                raise InputError("%s does not exist (the shape changed?): select it again"
                                 % label)
            out.append((edge_curve(container_shape(obj, edge)), label))
    return out
