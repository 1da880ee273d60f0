"""Continuity where two curves meet, from their derivatives at the join
(docs/methods.md#continuity-report).

* :func:`arc_length_jet` -- unit tangent ``T``, curvature vector ``kappa n`` and its
  arc-length derivative from the parametric derivatives ``r', r'', r'''`` of any curve;
* :func:`join_measures` -- the G0 gap, the tangent angle ``atan2(|t_a x t_b|, t_a . t_b)``,
  the relative curvature difference and the relative G3 difference of two jets ->
  :class:`JoinRecord`, with the continuity order reached.

Pure numpy: the FreeCAD bridge (:mod:`nurbs_wb.fc.join_report`) evaluates the Part edges
with OCC and passes their derivatives here.
"""
from dataclasses import dataclass

import numpy as np

from nurbs_wb.errors import InputError

#: a measure below this counts as continuous (gap relative to the length, angle in rad,
#: curvature and G3 differences relative)
TOLERANCE = 1e-9


def arc_length_jet(d1, d2=None, d3=None):
    """``(T, K, K')``: unit tangent, curvature vector ``kappa n`` and ``dK/ds`` from the
    parametric derivatives (``r' = sigma T``, ``r'' = sigma' T + sigma^2 K``, ``r''' =
    sigma'' T + 3 sigma sigma' K + sigma^3 K'``); None where a derivative is not given.
    A zero first derivative raises :class:`InputError` (no tangent there)."""
    r1 = np.asarray(d1, dtype=float)
    sigma = float(np.linalg.norm(r1))
    if not np.isfinite(sigma) or sigma <= 1e-300:
        raise InputError("the curve has a zero tangent at the join; its direction is "
                         "undefined there")
    T = r1 / sigma
    if d2 is None:
        return T, None, None
    r2 = np.asarray(d2, dtype=float)
    sigma1 = float(r1 @ r2) / sigma
    K = (r2 - sigma1 * T) / sigma ** 2
    if d3 is None:
        return T, K, None
    r3 = np.asarray(d3, dtype=float)
    sigma2 = (float(r2 @ r2) + float(r1 @ r3) - sigma1 ** 2) / sigma
    dK = (r3 - sigma2 * T - 3.0 * sigma * sigma1 * K) / sigma ** 3
    return T, K, dK


def reversed_jet(jet):
    """The jet of the same curve traversed the other way: ``T`` and ``K'`` change sign."""
    T, K, dK = jet
    return -T, K, (None if dK is None else -dK)


def tangent_angle(a, b):
    """Angle between two directions, ``atan2(|a x b|, a . b)`` (accurate near 0 and pi)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.arctan2(np.linalg.norm(np.cross(a, b)), float(a @ b)))


@dataclass
class JoinRecord:
    """The measures at one join (None where a measure was not taken)."""
    gap: float                    # distance of the two end points
    angle: float                  # rad, between the tangents (oriented to continue)
    curvature: float = None       # |K_a - K_b| / max(|K_a|, |K_b|, 1/L)
    g3: float = None              # |K'_a - K'_b| / max(|K'_a|, |K'_b|, 1/L^2)
    length: float = 1.0           # the length scale L
    continuity: str = "none"      # "G0" .. "G3", or "none" (gap too large)

    def text(self):
        """``G2 (gap 1.2e-16 mm, angle 3.1e-13 deg, curvature 4e-12)``."""
        parts = ["gap %.3g mm" % self.gap, "angle %.3g deg" % np.degrees(self.angle)]
        if self.curvature is not None:
            parts.append("curvature %.3g" % self.curvature)
        if self.g3 is not None:
            parts.append("G3 %.3g" % self.g3)
        return "%s (%s)" % (self.continuity, ", ".join(parts))


def join_measures(point_a, jet_a, point_b, jet_b, length, tol=TOLERANCE):
    """Measures of the join of curve ``a`` (arriving) and curve ``b`` (leaving) ->
    :class:`JoinRecord`.  Both jets (:func:`arc_length_jet`) must be oriented along the
    same direction of travel through the join; ``length`` scales the gap and the
    curvatures (the length of the curve being measured)."""
    L = max(float(length), 1e-300)
    jet_a, jet_b = (tuple(j) + (None,) * (3 - len(j)) for j in (jet_a, jet_b))
    gap = float(np.linalg.norm(np.asarray(point_a, dtype=float) - np.asarray(point_b, float)))
    angle = tangent_angle(jet_a[0], jet_b[0])
    rec = JoinRecord(gap, angle, length=L)
    if jet_a[1] is not None and jet_b[1] is not None:
        ka, kb = jet_a[1], jet_b[1]
        rec.curvature = float(np.linalg.norm(ka - kb)
                              / max(np.linalg.norm(ka), np.linalg.norm(kb), 1.0 / L))
    if jet_a[2] is not None and jet_b[2] is not None:
        da, db = jet_a[2], jet_b[2]
        rec.g3 = float(np.linalg.norm(da - db)
                       / max(np.linalg.norm(da), np.linalg.norm(db), 1.0 / L ** 2))
    order = "none"
    if gap <= tol * L:
        order = "G0"
        if angle <= tol:
            order = "G1"
            if rec.curvature is not None and rec.curvature <= tol:
                order = "G2"
                if rec.g3 is not None and rec.g3 <= tol:
                    order = "G3"
    rec.continuity = order
    return rec
