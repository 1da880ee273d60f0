"""Curvature-comb data of edges and face iso-curves (no GUI: testable headless).

A comb tooth at a sample ``C(u)`` runs from the curve point to
``C(u) - scale * k(u)``, with the curvature vector ``k = (C' x C'') x C' / |C'|^4``
(|k| = thesis (4.8)); the teeth stand on the convex side, and a negative scale flips them.
B-spline edges are converted to a core :class:`~nurbs_wb.core.bspline.BSplineCurve`
(vectorised sampling); other curve types are sampled exactly through ``getD2``
(``toBSpline`` would approximate a circle's curvature only to ~1e-5).
"""
from dataclasses import dataclass, field

import numpy as np

from nurbs_wb.core.scale import curvature_vectors_from_derivatives
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_from_part


@dataclass
class CombData:
    """Comb polylines: ``points``/``tips`` ``(N, 3)`` stacked over all curves; ``counts``
    holds the number of samples of each curve (in order); ``curvature`` is ``|k|``,
    ``vectors`` the curvature vectors ``k`` (``tips = points - scale * vectors``)."""
    points: np.ndarray
    tips: np.ndarray
    curvature: np.ndarray
    counts: list = field(default_factory=list)
    vectors: np.ndarray = None

    @property
    def max_curvature(self):
        return float(self.curvature.max()) if self.curvature.size else 0.0

    def rescale(self, scale):
        """The tips for another ``scale`` (the samples stay)."""
        self.tips = self.points - float(scale) * self.vectors


def comb_from_derivatives(p, c1, c2, scale):
    """:class:`CombData` from points and first/second derivatives ``(N, 3)``."""
    k = curvature_vectors_from_derivatives(c1, c2)
    return CombData(points=p, tips=p - float(scale) * k,
                    curvature=np.linalg.norm(k, axis=1), counts=[len(p)], vectors=k)


def curve_comb(curve, u, scale=1.0):
    """:class:`CombData` of a core curve sampled at ``u`` (vectorised)."""
    d = curve.derivatives(np.asarray(u, dtype=float), 2)
    return comb_from_derivatives(d[:, 0, :], d[:, 1, :], d[:, 2, :], scale)


def geom_comb(geom, first, last, density=100, scale=1.0):
    """:class:`CombData` of a Part curve on ``[first, last]``.

    B-spline curves are converted to the core and sampled vectorised; any other curve
    (lines, circles, conics, offsets...) is sampled exactly through ``getD2``.
    """
    import Part
    if int(density) < 2:
        raise InputError("comb density must be at least 2 samples per edge")
    u = np.linspace(float(first), float(last), int(density))
    if isinstance(geom, Part.BSplineCurve):
        curve = curve_from_part(geom)
        a, b = curve.domain
        return curve_comb(curve, np.clip(u, a, b), scale)
    d = np.array([[[v.x, v.y, v.z] for v in geom.getD2(float(x))] for x in u])
    return comb_from_derivatives(d[:, 0, :], d[:, 1, :], d[:, 2, :], scale)


def edge_comb(edge, density=100, scale=1.0):
    """:class:`CombData` of one ``Part.Edge`` (global coordinates) with ``density``
    samples over its parameter range."""
    first, last = edge.ParameterRange
    return geom_comb(edge.Curve, first, last, density, scale)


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
            out.append(geom_comb(iso, lo, hi, density, scale))
    return out


def combine(combs):
    """Stack several :class:`CombData` into one."""
    if not combs:
        z = np.zeros((0, 3))
        return CombData(z, z.copy(), np.zeros(0), [], z.copy())
    return CombData(points=np.vstack([c.points for c in combs]),
                    tips=np.vstack([c.tips for c in combs]),
                    curvature=np.concatenate([c.curvature for c in combs]),
                    counts=[n for c in combs for n in c.counts],
                    vectors=np.vstack([c.vectors for c in combs]))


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
    return scale_for_size(diag, comb, fraction)


def scale_for_size(size, comb, fraction=0.2):
    """Scale that makes the longest tooth of ``comb`` ``fraction`` of ``size``."""
    kmax = comb.max_curvature
    return float(fraction * size / kmax) if kmax > 0 else 1.0


#: during an edit, the comb is rescaled once its longest tooth passes this many times the
#: share of the data size it was scaled to
COMB_GROWTH = 3.0


def edit_comb_scale(scale, size, comb, fraction, growth=COMB_GROWTH):
    """The comb scale for the next frame of an edit: ``scale`` kept while the longest tooth
    of ``comb`` stays within ``growth * fraction`` of ``size`` (teeth compare from frame to
    frame: a straightening curve shows shorter teeth), else :func:`scale_for_size` (a bend
    dragged tight would grow the teeth out of the view).  None while the comb has no
    curvature and ``scale`` is None (a straight start sets no scale)."""
    kmax = comb.max_curvature
    if not kmax > 0:
        return scale
    if scale is None or scale * kmax > growth * fraction * size:
        return scale_for_size(size, comb, fraction)
    return scale
