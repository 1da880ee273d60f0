"""Curvature-comb data of edges and face iso-curves (no GUI: testable headless).

A comb tooth at a sample ``C(u)`` runs from the curve point to
``C(u) - scale * k(u)``, with the curvature vector ``k = (C' x C'') x C' / |C'|^4``
(|k| = thesis (4.8)); the teeth stand on the convex side, and a negative scale flips them.
Every edge is converted to a core :class:`~nurbs_wb.core.bspline.BSplineCurve` over its
parameter range (B-spline edges directly, any other curve by ``toBSpline``), so the
sampling and curvature are vectorised numpy.
"""
from dataclasses import dataclass, field

import numpy as np

from nurbs_wb.core.bspline import BSplineCurve  # noqa: F401  (documented return type)
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_from_part


@dataclass
class CombData:
    """Comb polylines: ``points``/``tips`` ``(N, 3)`` stacked over all curves; ``counts``
    holds the number of samples of each curve (in order); ``curvature`` is ``|k|``."""
    points: np.ndarray
    tips: np.ndarray
    curvature: np.ndarray
    counts: list = field(default_factory=list)

    @property
    def max_curvature(self):
        return float(self.curvature.max()) if self.curvature.size else 0.0


def curvature_vectors(curve, u):
    """Points and curvature vectors ``(P, k)`` of a core curve at parameters ``u``."""
    d = curve.derivatives(np.asarray(u, dtype=float), 2)
    c1, c2 = d[:, 1, :], d[:, 2, :]
    s2 = np.einsum("ij,ij->i", c1, c1)
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.cross(np.cross(c1, c2), c1) / np.where(s2 > 0, s2 * s2, np.inf)[:, None]
    return d[:, 0, :], k


def curve_comb(curve, u, scale=1.0):
    """:class:`CombData` of one core curve sampled at ``u``."""
    p, k = curvature_vectors(curve, u)
    return CombData(points=p, tips=p - float(scale) * k,
                    curvature=np.linalg.norm(k, axis=1), counts=[len(p)])


def geom_to_core(geom, first, last):
    """Core B-spline of a Part curve on ``[first, last]`` (parameters preserved for
    B-spline curves; other curves go through ``toBSpline(first, last)``)."""
    import Part
    if not isinstance(geom, Part.BSplineCurve):
        geom = geom.toBSpline(first, last)
    return curve_from_part(geom)


def edge_core_curve(edge):
    """``(core_curve, (first, last))`` of a ``Part.Edge`` in global coordinates."""
    first, last = edge.ParameterRange
    return geom_to_core(edge.Curve, first, last), (first, last)


def edge_comb(edge, density=100, scale=1.0):
    """:class:`CombData` of one edge with ``density`` samples over its parameter range."""
    if int(density) < 2:
        raise InputError("comb density must be at least 2 samples per edge")
    curve, (a, b) = edge_core_curve(edge)
    a, b = max(a, curve.domain[0]), min(b, curve.domain[1])
    return curve_comb(curve, np.linspace(a, b, int(density)), scale)


def face_combs(face, iso_curves=5, density=100, scale=1.0):
    """Combs of ``iso_curves`` u-iso and ``iso_curves`` v-iso curves of a face (over the
    face's parameter rectangle; trimming is ignored)."""
    if int(iso_curves) < 1:
        raise InputError("IsoCurves must be at least 1 per direction")
    u0, u1, v0, v1 = face.ParameterRange
    surf = face.Surface
    out = []
    n = int(iso_curves)
    frac = (np.arange(n) + 0.5) / n if n > 1 else np.array([0.5])
    for f in frac:
        for iso, lo, hi in ((surf.uIso(u0 + f * (u1 - u0)), v0, v1),
                            (surf.vIso(v0 + f * (v1 - v0)), u0, u1)):
            curve = geom_to_core(iso, lo, hi)
            a, b = max(lo, curve.domain[0]), min(hi, curve.domain[1])
            out.append(curve_comb(curve, np.linspace(a, b, int(density)), scale))
    return out


def combine(combs):
    """Stack several :class:`CombData` into one."""
    if not combs:
        z = np.zeros((0, 3))
        return CombData(z, z.copy(), np.zeros(0), [])
    return CombData(points=np.vstack([c.points for c in combs]),
                    tips=np.vstack([c.tips for c in combs]),
                    curvature=np.concatenate([c.curvature for c in combs]),
                    counts=[n for c in combs for n in c.counts])


def shape_comb(shapes, density=100, scale=1.0, iso_curves=5):
    """Comb of a list of Part shapes: every Face gets iso-curve combs, every Edge (of a
    shape without faces, or an Edge given directly) an edge comb."""
    combs = []
    for sh in shapes:
        if sh.ShapeType == "Face":
            combs.extend(face_combs(sh, iso_curves, density, scale))
        elif sh.ShapeType == "Edge":
            combs.append(edge_comb(sh, density, scale))
        elif sh.Faces:
            for f in sh.Faces:
                combs.extend(face_combs(f, iso_curves, density, scale))
        else:
            combs.extend(edge_comb(e, density, scale) for e in sh.Edges)
    if not combs:
        raise InputError("nothing to comb: select edges or faces (the source has none)")
    return combine(combs)


def auto_scale(shapes, comb, fraction=0.2):
    """Scale that makes the longest tooth ``fraction`` of the shapes' bounding-box diagonal."""
    diag = max(sh.BoundBox.DiagonalLength for sh in shapes) if shapes else 1.0
    kmax = comb.max_curvature
    return float(fraction * diag / kmax) if kmax > 0 else 1.0
