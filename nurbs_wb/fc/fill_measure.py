"""Continuity of a fill measured with OCC, the same way for any result shape
(docs/methods.md#study-fill-neighbours): our shells and ``Surface::Filling`` faces alike.

* :func:`normal_angle_deg` — the angle between two lines of normals, from atan2 of the
  norm of the cross product and the absolute dot product (no acos: exact near 0).
* :func:`boundary_angles` — per boundary edge, the largest angle between the result's normal
  and the neighbour face's normal, and the largest distance of the edge from the result,
  at ``samples`` points of the edge (the result's normal from its nearest face; foot points
  by :class:`nurbs_wb.fc.surface_projection.SurfaceProjector`, on untrimmed surfaces).
* :func:`internal_angles` — per edge shared by two faces of the result, the largest angle
  between their normals.
"""
import numpy as np

import Part

from nurbs_wb.errors import InputError
from nurbs_wb.fc.surface_projection import SurfaceProjector

#: points per edge (at least 20)
SAMPLES = 41


def _vec(v):
    return np.array([v.x, v.y, v.z], dtype=float)


def normal_angle_deg(n1, n2):
    """Angle in degrees between the lines of ``n1`` and ``n2`` (arrays (..., 3))."""
    n1, n2 = np.asarray(n1, float), np.asarray(n2, float)
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(n1, n2), axis=-1),
                                 np.abs(np.sum(n1 * n2, axis=-1))))


def _projector(face, cache):
    key = face.hashCode()
    if key not in cache:
        cache[key] = SurfaceProjector(face.Surface)
    return cache[key]


def _check(samples):
    if int(samples) < 20:
        raise InputError("measure with at least 20 points per edge (got %d)" % samples)
    return int(samples)


def boundary_angles(result, edges, neighbours, samples=SAMPLES):
    """``(angles_deg, gaps)`` per edge; ``neighbours[i]`` is a ``Part.Face`` or None (angle
    then None)."""
    samples = _check(samples)
    cache = {}
    projs = [_projector(f, cache) for f in result.Faces]
    angles, gaps = [], []
    for edge, nb in zip(edges, neighbours):
        worst, gap = 0.0, 0.0
        for t in np.linspace(edge.FirstParameter, edge.LastParameter, samples):
            p = edge.valueAt(float(t))
            near = sorted(range(len(projs)), key=lambda i: projs[i].rough_distance(p))[:2]
            d, i = min((projs[i].distance(p), i) for i in near)
            gap = max(gap, d)
            if nb is not None:
                worst = max(worst, float(normal_angle_deg(projs[i].normal(p),
                                                          _projector(nb, cache).normal(p))))
        angles.append(None if nb is None else worst)
        gaps.append(gap)
    return angles, gaps


def internal_angles(result, samples=SAMPLES):
    """``[(edge_index, max_angle_deg)]`` for every edge shared by two faces of ``result``."""
    samples = _check(samples)
    cache = {}
    out = []
    for i, e in enumerate(result.Edges):
        faces = result.ancestorsOfType(e, Part.Face)
        if len(faces) != 2:
            continue
        worst = 0.0
        pa, pb = _projector(faces[0], cache), _projector(faces[1], cache)
        for t in np.linspace(e.FirstParameter, e.LastParameter, samples):
            p = e.valueAt(float(t))
            worst = max(worst, float(normal_angle_deg(pa.normal(p), pb.normal(p))))
        out.append((i, worst))
    return out
