"""Neighbouring faces of a section surface: their tangent planes as cross directions, and
the normal angle measured across the shared section (docs/methods.md#surface-sections).
"""
import numpy as np
from nurbs_wb.errors import InputError
from nurbs_wb.fc.links import link_entries
from nurbs_wb.fc.points import container_shape
from nurbs_wb.fc.surface_projection import SurfaceProjector


def linked_face(link, what):
    """The face named by a link ``(obj, ["FaceN"])`` (or the only face of ``obj``), in
    global coordinates; None for no link."""
    entries = link_entries(link)
    if not entries:
        return None
    obj, subs = entries[0]
    if len(entries) > 1 or len(subs) > 1:
        raise InputError("the %s face: link one face (object + FaceN)" % what)
    if subs:
        if not subs[0].startswith("Face"):
            raise InputError("%s.%s is not a face: link a FaceN as the %s face"
                             % (obj.Label, subs[0], what))
        try:
            face = obj.getSubObject(subs[0])
        except Exception:
            face = None
        if face is None or face.isNull():
            raise InputError("%s has no %s (the shape changed?): link the %s face again"
                             % (obj.Label, subs[0], what))
    else:
        faces = getattr(getattr(obj, "Shape", None), "Faces", [])
        if len(faces) != 1:
            raise InputError("%s has %d faces: link one of them (object + FaceN) as the %s "
                             "face" % (obj.Label, len(faces), what))
        face = faces[0]
    return container_shape(obj, face)


def _normals(face, points, projector=None):
    """Unit normals of ``face``'s surface at the foot points of ``points`` (sign free),
    projected by :class:`~nurbs_wb.fc.surface_projection.SurfaceProjector`."""
    proj = projector or SurfaceProjector(face.Surface)
    return np.array([proj.normal(p) for p in np.asarray(points, float)]).reshape(-1, 3)


def cross_tangents(face):
    """``f(points, tangents) -> directions``: at each point (projected onto ``face`` by OCC)
    the direction in the face's tangent plane perpendicular to the section's tangent."""
    proj = SurfaceProjector(face.Surface)

    def directions(points, tangents):
        d = np.cross(np.asarray(tangents, float), _normals(face, points, proj))
        if np.any(np.linalg.norm(d, axis=1) <= 1e-12):
            raise InputError("the section is perpendicular to the neighbouring face's tangent "
                             "plane somewhere: it cannot be continued tangentially")
        return d
    return directions


def normal_angles(face, neighbour, points):
    """Angle (deg) between the two faces' normals at each point (unsigned: 0 = tangent),
    from atan2 of the cross and dot products."""
    a, b = _normals(face, points), _normals(neighbour, points)
    cross = np.linalg.norm(np.cross(a, b), axis=1)
    dot = np.abs(np.einsum("ij,ij->i", a, b))
    return np.degrees(np.arctan2(cross, dot))


def face_along(face, curves, names, samples=7):
    """Index of the curve (core curves) that lies on ``face``'s boundary region: the one
    whose points are nearest to it; refused if none is within 1e-6 of the face's size
    (the message names the nearest of ``names``)."""
    from nurbs_wb.fc.curve_checks import distances_to_surface, edge_samples
    gaps = [distances_to_surface(face.Surface, edge_samples(c, samples)).max() for c in curves]
    k = int(np.argmin(gaps))
    if gaps[k] > 1e-6 * face.BoundBox.DiagonalLength:
        raise InputError("the boundary face is %.3g away from the nearest u-curve or v-curve "
                         "(%s): link a face that has a boundary curve of the network on its "
                         "edge" % (gaps[k], names[k]))
    return k
