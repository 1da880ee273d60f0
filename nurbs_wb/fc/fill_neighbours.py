"""Boundary edges and neighbour faces of a hole -> sides and tangent planes for the
multi-span fill (:mod:`nurbs_wb.core.nsided_bspline`, docs/methods.md#fill-neighbours).

* :func:`edge_side` — an :class:`~nurbs_wb.core.fill_sides.ExactSide` for a line or a
  non-rational Bézier / B-spline edge (trimmed to the edge; kept exactly), else a
  :class:`~nurbs_wb.core.fill_sides.SampledSide` from OCC's derivatives along the edge
  (circles, ellipses, rational and periodic curves: approximated by the fill).
* :func:`face_planes` — the neighbour's unit normals along an edge: through the edge's
  curve on the face when the face owns the edge, else by projecting the edge's points.
* :func:`fill_inputs` — both for linked edges and faces, pairing each edge with the linked
  face that owns it (or on which it lies).
"""
import numpy as np

import Part

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.fill_sides import ExactSide, SampledSide, TangentPlanes
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_from_part, to_array
from nurbs_wb.fc.fill_sources import edges_from_links
from nurbs_wb.fc.links import link_entries
from nurbs_wb.fc.points import face_from_link
from nurbs_wb.fc.surface_projection import SurfaceProjector

#: an edge lies on a face if its points are this close to it (relative to the model size)
ON_FACE = 1e-6


def _vec(v):
    return np.array([v.x, v.y, v.z], dtype=float)


def edge_side(edge, label=""):
    """The side standing for ``edge`` (its own direction, parameter mapped onto [0, 1])."""
    if edge.isClosed() or edge.Length <= 0:
        raise InputError("%s is closed or has zero length: each side of the hole must run "
                         "between two different corners" % (label or "a boundary edge"))
    c = edge.Curve
    a, b = edge.FirstParameter, edge.LastParameter
    name = type(c).__name__
    if name in ("Line", "LineSegment"):
        P = to_array([edge.valueAt(a), edge.valueAt(b)])
        return ExactSide(BSplineCurve(1, clamped_knots(1, []), P), label)
    if name in ("BezierCurve", "BSplineCurve") and not c.isRational() and not (
            name == "BSplineCurve" and c.isPeriodic()):
        cc = c.copy()
        if abs(a - cc.FirstParameter) > 1e-12 or abs(b - cc.LastParameter) > 1e-12:
            cc.segment(a, b)
        if name == "BezierCurve":
            P = to_array(cc.getPoles())
            p = len(P) - 1
            return ExactSide(BSplineCurve(p, clamped_knots(p, []), P), label)
        return ExactSide(curve_from_part(cc), label)
    h = b - a

    def jets(s, order=1):
        if order > 2:
            raise InputError("edge sides provide derivatives up to order 2")
        out = np.empty((len(s), order + 1, 3))
        for i, t in enumerate(a + h * np.asarray(s, dtype=float)):
            t = float(t)
            out[i, 0] = _vec(edge.valueAt(t))
            if order >= 1:
                out[i, 1] = h * _vec(edge.derivative1At(t))
            if order >= 2:
                out[i, 2] = h * h * _vec(edge.derivative2At(t))
        return out
    return SampledSide(jets, label)


def _owns(face, edge):
    return any(e.isSame(edge) for e in face.Edges)


def lies_on(face, edge, size):
    """True if 9 points of ``edge`` are within ``ON_FACE * size`` of ``face``'s surface."""
    proj = SurfaceProjector(face.Surface)
    return all(proj.distance(edge.valueAt(float(t))) <= ON_FACE * size
               for t in np.linspace(edge.FirstParameter, edge.LastParameter, 9))


def face_planes(edge, face, label=""):
    """:class:`TangentPlanes` of ``face`` along ``edge`` (``s`` in [0, 1] along the edge):
    the normal at the foot point of each edge point, found from the edge's curve on the
    face (when the face owns the edge) and refined by :class:`SurfaceProjector`."""
    s = face.Surface
    proj = SurfaceProjector(s)
    a, b = edge.FirstParameter, edge.LastParameter
    pcurve = None
    if _owns(face, edge):
        try:
            pcurve = face.curveOnSurface(edge)
        except Exception:
            pcurve = None
    if pcurve is not None and pcurve[0] is None:
        pcurve = None

    def normals(w):
        out = np.empty((len(w), 3))
        for i, t in enumerate(a + (b - a) * np.asarray(w, dtype=float)):
            guess = None
            if pcurve is not None:
                uv = pcurve[0].value(float(t))
                guess = (uv.x, uv.y)
            out[i] = _vec(s.normal(*proj.uv(edge.valueAt(float(t)), guess)))
        return out
    return TangentPlanes(normals, label)


def linked_faces(links):
    """``[(name, Part.Face)]`` of ``(obj, "FaceN")`` links."""
    out = []
    for obj, subs in link_entries(links or []):
        subs = subs or ["Face%d" % (i + 1) for i in range(len(obj.Shape.Faces))]
        for sub in subs:
            if not sub.startswith("Face"):
                raise InputError("%s.%s is not a face: neighbours are faces" % (obj.Label, sub))
            out.append(("%s.%s" % (obj.Label, sub), face_from_link(obj, sub)))
    return out


def fill_inputs(edge_links, face_links=None):
    """``(names, edges, sides, planes, face_names)`` for the linked boundary edges; each
    edge's neighbour is the first linked face that owns it, else one it lies on, else None
    (``face_names`` per edge, "" for none).  A linked face next to no edge is an error."""
    named = edges_from_links(edge_links)
    if len(named) < 3:
        raise InputError("an N-sided fill needs at least 3 boundary edges forming a closed "
                         "loop (got %d): select the edges around the hole" % len(named))
    names = [n for n, _ in named]
    edges = [e for _, e in named]
    faces = linked_faces(face_links)
    size = max(1.0, Part.Compound(edges).BoundBox.DiagonalLength)
    sides, planes, used, fnames = [], [], set(), []
    for name, e in named:
        sides.append(edge_side(e, name))
        match = next((i for i, (_, f) in enumerate(faces) if _owns(f, e)), None)
        if match is None:
            match = next((i for i, (_, f) in enumerate(faces) if lies_on(f, e, size)), None)
        if match is None:
            planes.append(None)
            fnames.append("")
        else:
            used.add(match)
            planes.append(face_planes(e, faces[match][1], name))
            fnames.append(faces[match][0])
    unused = [faces[i][0] for i in range(len(faces)) if i not in used]
    if unused:
        raise InputError("%s is next to none of the boundary edges: pick the faces around "
                         "the hole (each must own or contain a boundary edge)"
                         % ", ".join(unused))
    return names, edges, sides, planes, fnames
