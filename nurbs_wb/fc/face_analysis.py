"""Face analysis on any ``Part`` face: its triangulation with exact values at the vertices
(docs/methods.md#analysis-curvature, docs/methods.md#analysis-maps,
docs/methods.md#analysis-zebra).

* :func:`face_mesh` — OCC's triangulation of a face (``tessellate``) with the surface
  parameters of every vertex (matched to OCC's parameter nodes, ``getUVNodes``).
* :func:`face_partials` — exact partial derivatives up to order 2 at parameters: B-spline
  and Bézier surfaces (rational, periodic) by the core's vectorised evaluation, planes,
  cylinders, cones, spheres and tori by their closed forms, other surfaces by OCC's
  ``getDN`` point by point.
* :func:`analyse_faces` — per-vertex values of a map (curvatures, deviation from a
  reference face or point set, zebra stripes), colours and the legend range.
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np

import FreeCAD
import Part

from nurbs_wb.core.analysis_maps import colours, value_range, zebra_coordinate
from nurbs_wb.core.surface_curvature import curvatures, elementary_derivatives
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import surface_from_part, to_array
from nurbs_wb.fc.surface_projection import SurfaceProjector

#: analysis modes -> what they show
MODES = ("Gaussian curvature", "Mean curvature", "Max abs curvature", "Deviation", "Zebra")
CURVATURE_KIND = {"Gaussian curvature": "gaussian", "Mean curvature": "mean",
                  "Max abs curvature": "max_abs"}
#: the most vertices a map may have (refuse finer tessellations)
MAX_VERTICES = 400000


def _vec(v):
    return np.array([v.x, v.y, v.z], dtype=float)


def _unit(v):
    return v / np.linalg.norm(v)


def _elementary_frame(s, name):
    """Keyword arguments of :func:`elementary_derivatives` for the elementary surface ``s``
    (``name``: its type), read from its own evaluation at ``(0, 0)``, not from its
    ``Rotation``: a face's surface carries the face's location and may have an indirect
    frame (the lateral face of ``Part::Cylinder``: axis −Z, ``YDirection = −axis × x``),
    which a rotation cannot represent."""
    P0 = _vec(s.value(0.0, 0.0))
    Su, Sv = _vec(s.getDN(0.0, 0.0, 1, 0)), _vec(s.getDN(0.0, 0.0, 0, 1))
    if name == "Plane":
        return dict(centre=P0, xdir=Su, ydir=Sv, axis=np.cross(Su, Sv))
    # surfaces of revolution at u = v = 0: S_u = rho Y, S_uu = -rho X, S_v = (a X +) b Z
    x = _unit(-_vec(s.getDN(0.0, 0.0, 2, 0)))
    along = Sv - (Sv @ x) * x
    kw = dict(centre=P0 - np.linalg.norm(Su) * x, xdir=x, ydir=Su, axis=_unit(along))
    if name == "Toroid":
        kw.update(radius=s.MajorRadius, minor_radius=s.MinorRadius)
    elif name == "Cone":
        kw.update(radius=s.Radius, semi_angle=float(np.arctan2(Sv @ x, np.linalg.norm(along))))
    else:
        kw.update(radius=s.Radius)
    return kw


def face_partials(face, u, v):
    """Partials ``(M, 3, 3, 3)`` of ``face``'s surface at ``(u, v)`` (see the module doc)."""
    s = face.Surface
    name = type(s).__name__
    u, v = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
    if name in ("BSplineSurface", "BezierSurface"):
        bs = s.toBSpline() if name == "BezierSurface" else s.copy()
        if bs.isUPeriodic():
            bs.setUNotPeriodic()
        if bs.isVPeriodic():
            bs.setVNotPeriodic()
        return surface_from_part(bs).derivatives(u, v, 2)
    kinds = {"Plane": "plane", "Cylinder": "cylinder", "Cone": "cone", "Sphere": "sphere",
             "Toroid": "torus"}
    if name in kinds:
        return elementary_derivatives(kinds[name], u, v, **_elementary_frame(s, name))
    D = np.zeros((len(u), 3, 3, 3))
    for i, (a, b) in enumerate(zip(u, v)):
        a, b = float(a), float(b)
        D[i, 0, 0] = _vec(s.value(a, b))
        for k, l in ((1, 0), (0, 1), (2, 0), (1, 1), (0, 2)):
            D[i, k, l] = _vec(s.getDN(a, b, k, l))
    return D


def face_mesh(face, deflection):
    """``(points (M, 3), triangles (T, 3), uv (M, 2))`` of OCC's triangulation of ``face``."""
    from scipy.spatial import cKDTree
    pts, tris = face.tessellate(float(deflection))
    if not tris:
        raise InputError("the face could not be triangulated (deflection %g)" % deflection)
    if len(pts) > MAX_VERTICES:
        raise InputError("the triangulation has %d vertices (at most %d): use a larger "
                         "deflection" % (len(pts), MAX_VERTICES))
    P = to_array(pts)
    nodes = np.array(face.getUVNodes(), dtype=float)
    at = face_partials(face, nodes[:, 0], nodes[:, 1])[:, 0, 0]
    d, idx = cKDTree(at).query(P)
    size = max(1.0, face.BoundBox.DiagonalLength)
    if np.max(d) > 1e-6 * size:
        raise InputError("the triangulation's parameter nodes do not match its vertices "
                         "(gap %.3g)" % float(np.max(d)))
    return P, np.array(tris, dtype=int), nodes[idx]


@dataclass
class FaceAnalysisRecord:
    """Per-vertex data of an analysis: ``points``, ``triangles`` (indices), unit
    ``normals``, ``values`` (NaN: none), ``colours`` (RGB) or ``zebra`` (texture
    coordinates), the range ``lo``..``hi`` and the finite ``minimum``/``maximum``;
    ``markers``/``marker_values`` for a point-set reference."""
    mode: str
    points: np.ndarray
    triangles: np.ndarray
    normals: np.ndarray
    values: np.ndarray
    lo: float
    hi: float
    minimum: float
    maximum: float
    colours: np.ndarray = None
    zebra: np.ndarray = None
    markers: np.ndarray = None
    marker_values: np.ndarray = None
    warnings: List[str] = field(default_factory=list)


def _deviation(points, normals, reference, progress):
    """Signed distance along ``normals`` from each point to the nearest reference face."""
    projs = [SurfaceProjector(f.Surface) for f in reference]
    out = np.empty(len(points))
    for i, (p, n) in enumerate(zip(points, normals)):
        if i % 256 == 0:
            progress.update(i / max(1, len(points)), "deviation")
        best = None
        for pr in projs:
            u, v = pr.uv(p)
            foot = _vec(pr.surface.value(u, v))
            d = float(np.linalg.norm(p - foot))
            if best is None or d < best[0]:
                best = (d, foot)
        out[i] = float((p - best[1]) @ n) if np.all(np.isfinite(n)) else np.nan
    return out


def _point_deviation(markers, faces):
    """Distance from each reference point to the nearest analysed face's surface."""
    projs = [SurfaceProjector(f.Surface) for f in faces]
    return np.array([min(pr.distance(p) for pr in projs) for p in markers])


def analyse_faces(faces, mode, *, reference_faces=(), reference_points=None, deflection=None,
                  scheme="rainbow", vmin=None, vmax=None, symmetric=None, clip=0.0,
                  stripes=12, axis=(1.0, 0.0, 0.0), eye=(0.0, 0.0, 1.0), progress=None):
    """:class:`FaceAnalysisRecord` of ``mode`` (one of :data:`MODES`) on ``faces``.

    ``deflection``: of the triangulation (default: 0.2 % of the faces' size); the
    deviation needs ``reference_faces`` or ``reference_points`` ((K, 3)); ``symmetric``
    (default: for the mean curvature and the deviation) centres an automatic range on 0;
    ``progress``: a :class:`nurbs_wb.core.progress.Progress` (cancellable).
    """
    from nurbs_wb.core.progress import as_progress
    prog = as_progress(progress)
    if mode not in MODES:
        raise InputError("unknown analysis %r: choose one of %s" % (mode, ", ".join(MODES)))
    if not faces:
        raise InputError("no face to analyse: select faces or objects with faces")
    size = max(1e-9, Part.Compound(list(faces)).BoundBox.DiagonalLength)
    defl = 2e-3 * size if deflection is None else float(deflection)
    if not defl > 0:
        raise InputError("the deflection must be positive (got %s)" % deflection)
    pts, tris, nrm, vals, off = [], [], [], [], 0
    warnings = []
    for count, f in enumerate(faces):
        prog.update(0.5 * count / len(faces), "curvature")
        P, T, uv = face_mesh(f, defl)
        rec = curvatures(face_partials(f, uv[:, 0], uv[:, 1]), size)
        n = rec.normal
        sign = -1.0 if f.Orientation == "Reversed" else 1.0
        n = n * sign
        if mode in CURVATURE_KIND:
            kind = CURVATURE_KIND[mode]
            vals.append(rec.values(kind) * (sign if kind == "mean" else 1.0))
        pts.append(P)
        tris.append(T + off)
        nrm.append(n)
        off += len(P)
    P, T, N = np.concatenate(pts), np.concatenate(tris), np.concatenate(nrm)
    if np.any(~np.isfinite(N[:, 0])):
        warnings.append("%d vertices have no tangent plane (degenerate points): no value"
                        % int(np.sum(~np.isfinite(N[:, 0]))))
    markers = mvals = None
    if mode == "Deviation":
        if reference_points is not None and len(reference_points):
            markers = np.asarray(reference_points, dtype=float)
            mvals = _point_deviation(markers, faces)
            V = np.full(len(P), np.nan)
        elif reference_faces:
            V = _deviation(P, N, reference_faces, prog.span(0.5, 1.0))
        else:
            raise InputError("the deviation map needs a reference: pick a reference face "
                             "or a point set")
    elif mode == "Zebra":
        V = np.full(len(P), np.nan)
    else:
        V = np.concatenate(vals)
    shown = mvals if markers is not None else V
    finite = shown[np.isfinite(shown)] if shown is not None else np.array([])
    mn, mx = (float(finite.min()), float(finite.max())) if finite.size else (np.nan, np.nan)
    sym = (mode in ("Mean curvature", "Deviation")) if symmetric is None else bool(symmetric)
    out = FaceAnalysisRecord(mode, P, T, N, V, 0.0, 1.0, mn, mx, warnings=warnings)
    if mode == "Zebra":
        good = np.isfinite(N[:, 0])
        z = np.zeros(len(P))
        z[good] = zebra_coordinate(N[good], eye=eye, axis=axis, stripes=stripes)
        out.zebra = z
        prog.done()
        return out
    out.lo, out.hi = value_range(shown, vmin=vmin, vmax=vmax, symmetric=sym, clip=clip)
    out.colours = colours(V, out.lo, out.hi, scheme)
    if markers is not None:
        out.markers, out.marker_values = markers, mvals
    prog.done()
    return out


def shape_faces(links):
    """``[Part.Face]`` of ``(obj, subs)`` links: the named faces, or all faces of an object."""
    from nurbs_wb.fc.links import link_entries
    from nurbs_wb.fc.points import face_from_link
    out = []
    for obj, subs in link_entries(links or []):
        if subs:
            for sub in subs:
                if not sub.startswith("Face"):
                    raise InputError("%s.%s is not a face: the analysis colours faces"
                                     % (obj.Label, sub))
                out.append(face_from_link(obj, sub))
        else:
            shape = getattr(obj, "Shape", None)
            if shape is None or not shape.Faces:
                raise InputError("%s has no faces to analyse" % obj.Label)
            out.extend(shape.Faces)
    return out


__all__ = ["MODES", "analyse_faces", "face_mesh", "face_partials", "shape_faces",
           "FaceAnalysisRecord"]
