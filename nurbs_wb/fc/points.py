"""Data points and end tangents read from FreeCAD document objects (global coordinates).

Supported sources (``points_from_object``):

* a sketch (``Sketcher::SketchObject``) -- without sub-elements: the vertices of its
  geometry in geometry order: ``Part.Point`` geometries, and the two end points of
  every open curve (line segments, arcs, open B-splines), chained so that connected
  segments drawn in either direction give each shared point once.  **Construction
  curves are skipped** (the sketcher's helper geometry, not in the sketch's Shape
  either), and so are internal-alignment geometry (B-spline poles, ellipse foci)
  and full circles/ellipses (they have no end points).  Sketch **points are always
  data points**: Sketcher 0.20 flags every ``Part.Point`` as construction, so the
  flag says nothing about them.  ``include_construction=True`` keeps construction
  curves too.
  With sub-elements (``"Vertex3"``, ``"Edge2"``): those elements of the sketch's
  Shape, in the given order;
* any object with a Shape: the selected ``VertexN`` (a point) / ``EdgeN`` (its end
  points) in the given order; without sub-elements the ordered vertices of its single
  wire or edge, else all its vertices;
* a Points object (``Points::Feature``): ``obj.Points.Points``;
* a Draft wire / B-spline / Bezier curve (any object with a vector-list ``Points``
  property and a ``Placement``): its points.

Global placement is applied everywhere, including the placement of containers
(``App::Part``): ``getSubObject``/``Points`` only apply the object's own placement.
"""
import numpy as np

import FreeCAD
import Part

from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import to_array
from nurbs_wb.fc.links import link_entries, link_sub
from nurbs_wb.fc.property_io import points_object_array

#: two points closer than this (model units) are the same vertex (OCC's Confusion)
COINCIDENT = 1e-7


# -- public API -----------------------------------------------------------------

def points_from_object(obj, subelements=None, include_construction=False):
    """(N, 3) array of the data points of one document object, in global coordinates.

    ``subelements``: optional list of sub-element names (``"Vertex1"``, ``"Edge2"``)
    read in the given order.  Raises :class:`InputError` for objects holding no
    points or for unknown sub-elements.
    """
    subs = [s for s in (subelements or []) if s]
    if subs:
        return _points_from_subelements(obj, subs)
    if obj.isDerivedFrom("Sketcher::SketchObject"):
        return sketch_points(obj, include_construction)
    if obj.isDerivedFrom("Points::Feature"):
        return _points_feature_points(obj)
    if _is_draft_points_object(obj):
        return _draft_points(obj)
    shape = getattr(obj, "Shape", None)
    if shape is not None and not shape.isNull():
        return _container(obj, shape_points(shape))
    raise InputError("%s (%s) holds no points: select a sketch, vertices, a Points object, "
                     "a wire or a Draft wire/B-spline" % (obj.Label, obj.TypeId))


def points_from_links(links, include_construction=False):
    """Concatenated points of a ``PropertyLinkSubList`` value ``[(obj, [subs]), ...]``."""
    chunks = []
    for obj, subs in link_entries(links):
        chunks.append(points_from_object(obj, subs, include_construction))
    if not chunks:
        raise InputError("no source objects: link a sketch, vertices, a Points object or a "
                         "wire, or give a points file or typed points")
    return drop_consecutive_duplicates(np.vstack(chunks))


def sketch_points(sketch, include_construction=False):
    """Vertices of a sketch's geometry in geometry order (see module docstring)."""
    pieces = []  # each an (k, 3) array: a point, or a segment's (start, end)
    flags = _sketch_flags(sketch)
    for geo_id, geo in enumerate(sketch.Geometry):
        construction, internal = flags[geo_id]
        if internal:
            continue
        if isinstance(geo, Part.Point):
            pieces.append(np.array([[geo.X, geo.Y, geo.Z]]))
        elif construction and not include_construction:
            continue
        elif hasattr(geo, "StartPoint") and not _geo_closed(geo):
            pieces.append(to_array([geo.StartPoint, geo.EndPoint]))
    if not pieces:
        raise InputError("sketch %s has no vertices (construction curves and full circles "
                         "are skipped): draw points or line segments in it" % sketch.Label)
    local = _chain(pieces)
    return apply_placement(sketch.getGlobalPlacement(), local)


def shape_points(shape):
    """Vertices of a shape: a single wire's or edge's in order, else all of them."""
    wires, edges = shape.Wires, shape.Edges
    if len(wires) == 1 and len(edges) == len(wires[0].Edges):
        return to_array([v.Point for v in wires[0].OrderedVertexes])
    if len(edges) == 1:
        return to_array(_edge_ends(edges[0]))
    if not shape.Vertexes:
        raise InputError("the shape has no vertices")
    return to_array([v.Point for v in shape.Vertexes])


def end_tangents_from_edges(points, start_edge=None, end_edge=None):
    """Unit end tangents ``(t0, t1)`` (arrays, or None where no edge is given).

    ``t0`` continues ``start_edge`` into the curve at the first data point: the
    edge's tangent where the edge ends at that point, reversed where it starts
    there; ``t1`` is the direction in which ``end_edge`` leaves the last point.  A
    point inside an edge takes the tangent there, oriented along the first/last chord.
    Raises :class:`InputError` when the point is not on the edge or the tangent is zero.
    """
    pts = np.asarray(points, dtype=float)
    t0 = t1 = None
    if start_edge is not None:
        t0 = _edge_tangent(start_edge, pts[0], pts[1] - pts[0], at_start=True)
    if end_edge is not None:
        t1 = _edge_tangent(end_edge, pts[-1], pts[-1] - pts[-2], at_start=False)
    return t0, t1


def edge_from_link(link):
    """Global ``Part.Edge`` of a ``PropertyLinkSub`` value ``(obj, ["EdgeN"])``."""
    entry = link_sub(link, "adjacent edge") if link else None
    if entry is None:
        return None
    obj, subs = entry
    if subs:
        shape = _sub_shape(obj, subs[0])
    else:
        shape = obj.Shape
        if len(shape.Edges) != 1:
            raise InputError("%s has %d edges: pick one edge (EdgeN) as adjacent edge"
                             % (obj.Label, len(shape.Edges)))
        shape = container_shape(obj, shape)
    if shape.ShapeType != "Edge":
        raise InputError("%s.%s is a %s, not an edge" % (obj.Label, subs[0] if subs else "",
                                                         shape.ShapeType))
    return shape


def face_from_link(obj, sub):
    """Global ``Part.Face`` ``sub`` (``"FaceN"``) of ``obj``."""
    shape = _sub_shape(obj, sub)
    if shape.ShapeType != "Face":
        raise InputError("%s.%s is a %s, not a face" % (obj.Label, sub, shape.ShapeType))
    return shape.Faces[0]


def apply_placement(placement, points):
    """Points (N, 3) mapped by a ``FreeCAD.Placement`` (vectorised via its matrix)."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    m = placement.toMatrix()
    a = np.array([[m.A11, m.A12, m.A13], [m.A21, m.A22, m.A23], [m.A31, m.A32, m.A33]])
    return pts @ a.T + np.array([m.A14, m.A24, m.A34])


def drop_consecutive_duplicates(points, tol=COINCIDENT):
    """Points without repeats of the previous point (shared segment ends).

    Several points that all coincide are an :class:`InputError` (merging them would
    leave one point and a misleading "too few points" later)."""
    pts = np.asarray(points, dtype=float)
    if len(pts) < 2:
        return pts
    keep = np.ones(len(pts), dtype=bool)
    keep[1:] = np.linalg.norm(np.diff(pts, axis=0), axis=1) > tol
    if keep.sum() < 2:
        raise InputError("the %d source points all coincide (repeats of the previous point "
                         "are merged): give at least 2 distinct points" % len(pts))
    return pts[keep]


# -- helpers --------------------------------------------------------------------

def _sketch_flags(sketch):
    """[(construction, internal alignment)] per geometry of a sketch."""
    facades = getattr(sketch, "GeometryFacadeList", None)
    if facades is not None and len(facades) == len(sketch.Geometry):
        return [(bool(f.Construction), str(f.InternalType) not in ("None", ""))
                for f in facades]
    return [(bool(sketch.getConstruction(i)), False) for i in range(len(sketch.Geometry))]


def _geo_closed(geo):
    try:
        return bool(geo.isClosed())
    except Exception:
        return False


def _chain(pieces):
    """Concatenate points/segments so connected segments share their common point.

    A segment whose end (not start) meets the previous point is reversed; the first
    segment is reversed when only its start meets the second piece.
    """
    out = [np.array(p, dtype=float) for p in pieces]
    close = lambda a, b: np.linalg.norm(a - b) <= COINCIDENT  # noqa: E731
    if len(out) > 1 and len(out[0]) == 2:
        a, b = out[0][0], out[0][-1]
        nxt = out[1]
        if not (close(b, nxt[0]) or close(b, nxt[-1])) and (close(a, nxt[0]) or
                                                           close(a, nxt[-1])):
            out[0] = out[0][::-1]
    for k in range(1, len(out)):
        seg, prev = out[k], out[k - 1][-1]
        if len(seg) == 2 and close(seg[-1], prev) and not close(seg[0], prev):
            out[k] = seg[::-1]
    return drop_consecutive_duplicates(np.vstack(out))


def _edge_ends(edge):
    """Start and end point of an edge in its orientation."""
    first, last = edge.valueAt(edge.FirstParameter), edge.valueAt(edge.LastParameter)
    if edge.Orientation == "Reversed":
        first, last = last, first
    return [first, last]


def _container_placement(obj):
    """Placement of the containers of ``obj`` (global placement without its own)."""
    try:
        glob = obj.getGlobalPlacement()
    except Exception:
        return FreeCAD.Placement()
    own = getattr(obj, "Placement", None)
    if own is None:
        return glob
    return glob.multiply(own.inverse())


def _container(obj, points):
    pl = _container_placement(obj)
    if pl.isIdentity():
        return np.asarray(points, dtype=float)
    return apply_placement(pl, points)


def container_shape(obj, shape):
    """``shape`` of ``obj`` moved by the placements of the containers holding ``obj``."""
    pl = _container_placement(obj)
    if pl.isIdentity():
        return shape
    # ``transformed`` behaves the same on 0.20 and 1.0 (``copy().transformShape``
    # and setting ``Placement`` do not: 1.0 applies the own placement twice)
    moved = shape.transformed(pl.toMatrix())
    kind = shape.ShapeType
    typed = {"Vertex": moved.Vertexes, "Edge": moved.Edges, "Wire": moved.Wires}.get(kind)
    return typed[0] if typed and len(typed) == 1 else moved


def _sub_shape(obj, sub):
    try:
        shape = obj.getSubObject(sub)
    except Exception:
        shape = None
    if shape is None or not isinstance(shape, Part.Shape) or shape.isNull():
        raise InputError("%s has no sub-element %r (the shape changed?): re-select the "
                         "vertices/edges" % (obj.Label, sub))
    return container_shape(obj, shape)


def _points_from_subelements(obj, subs):
    pieces = []
    for sub in subs:
        shape = _sub_shape(obj, sub)
        if shape.ShapeType == "Vertex":
            pieces.append(to_array([shape.Point]))
        elif shape.ShapeType == "Edge":
            pieces.append(to_array(_edge_ends(shape)))
        elif shape.ShapeType == "Wire":
            pieces.append(to_array([v.Point for v in shape.OrderedVertexes]))
        else:
            raise InputError("%s.%s is a %s: select vertices or edges" % (obj.Label, sub,
                                                                          shape.ShapeType))
    return _chain(pieces)


def _points_feature_points(obj):
    pts = points_object_array(obj)            # the kernel's points include obj.Placement
    if not len(pts):
        raise InputError("Points object %s is empty" % obj.Label)
    return _container(obj, pts)


def _is_draft_points_object(obj):
    """Draft Wire/BSpline/BezCurve style: a vector-list ``Points`` in local coordinates."""
    return ("Points" in obj.PropertiesList
            and obj.getTypeIdOfProperty("Points") == "App::PropertyVectorList")


def _draft_points(obj):
    pts = to_array(obj.Points)
    if not len(pts):
        raise InputError("%s has no points" % obj.Label)
    return apply_placement(obj.getGlobalPlacement(), pts)


def _edge_tangent(edge, point, chord, at_start):
    """Unit tangent of ``edge`` at a curve end ``point`` (see end_tangents_from_edges)."""
    p = FreeCAD.Vector(*[float(x) for x in point])
    limit = max(1e-9 * edge.BoundBox.DiagonalLength, COINCIDENT)
    u0, u1 = edge.FirstParameter, edge.LastParameter
    start, end = edge.valueAt(u0), edge.valueAt(u1)
    if (end - p).Length <= limit:        # the edge arrives at the point along +d
        u, sign = u1, 1.0 if at_start else -1.0
    elif (start - p).Length <= limit:    # the edge leaves the point along +d
        u, sign = u0, -1.0 if at_start else 1.0
    else:
        dist = edge.distToShape(Part.Vertex(p))[0]
        if dist > limit:
            raise InputError("the curve's %s point is %.6g away from the adjacent edge: "
                             "tangents from adjacent edges need the curve to %s on that edge"
                             % ("first" if at_start else "last", dist,
                                "start" if at_start else "end"))
        u, sign = edge.Curve.parameter(p), None
    d = edge.derivative1At(u)
    t = np.array([d.x, d.y, d.z], dtype=float)
    norm = np.linalg.norm(t)
    if not np.isfinite(norm) or norm < 1e-14:
        raise InputError("the adjacent edge has a zero tangent at the curve's %s point"
                         % ("first" if at_start else "last"))
    t /= norm
    if sign is None:
        sign = 1.0 if float(np.dot(t, chord)) >= 0.0 else -1.0
    return sign * t


def sketch_construction_lines(sketch):
    """``[(a, b)]``: the end points (global) of the construction line segments of a sketch
    (the tangent handles of docs/methods.md#constraints-edges)."""
    flags = _sketch_flags(sketch)
    local = [to_array([geo.StartPoint, geo.EndPoint]) for geo_id, geo in
             enumerate(sketch.Geometry)
             if flags[geo_id][0] and not flags[geo_id][1] and isinstance(geo, Part.LineSegment)]
    pl = sketch.getGlobalPlacement()
    return [tuple(apply_placement(pl, ab)) for ab in local]
