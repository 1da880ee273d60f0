"""Fairness energies of a curve (docs/methods.md#fair-energy).

* parametric, the objectives of the solvers: ``E2 = int |C''(u)|^2 du`` ("curvature",
  the linearised bending energy) and ``E3 = int |C'''(u)|^2 du`` ("jerk"), exact by
  Gauss-Legendre quadrature per knot span;
* geometric, independent of the parameterisation and used to compare curves:
  ``K2 = int kappa^2 ds`` (bending energy) and ``K3 = int (d kappa / ds)^2 ds``
  (curvature variation), by Gauss-Legendre quadrature per span (``GEOMETRIC_NODES``
  nodes).  ``kappa = |C' x C''| / |C'|^3`` (thesis (4.8)); for a planar curve its signed
  value is used, so ``d kappa / ds`` stays smooth through inflections.  A curve with a
  corner (a tangent jump at a knot of multiplicity ``p``: a polyline, its exact degree
  elevation) has its curvature concentrated there, a Dirac delta of the turning angle:
  both integrals are unbounded (rounding a corner of angle ``theta`` by radius ``r`` gives
  ``K2 >= theta / r``), and so are ``E2`` and ``E3`` (``C'`` jumps there): all four are
  ``inf`` and :attr:`EnergyRecord.corners` counts the corners
  (docs/methods.md#fair-energy).

``energy_order`` maps the energy identifiers of the method registry (``curvature``,
``jerk``; docs/methods.md#energy-curvature, docs/methods.md#energy-jerk) to the derivative
order ``r`` of ``int |C^(r)|^2 du``.
"""
from dataclasses import dataclass

import numpy as np

from nurbs_wb.errors import InputError

#: derivative order of each energy of the registry
ENERGIES = {"curvature": 2, "jerk": 3}
GEOMETRIC_NODES = 24
#: a knot where the tangent turns by more than this (radians) is a corner
CORNER_ANGLE = 1e-6


def energy_order(energy, degree):
    """Derivative order of the named energy (kind ``energy`` of
    :mod:`nurbs_wb.core.methods`), checked against ``degree``."""
    from nurbs_wb.core import methods
    r = ENERGIES[methods.get("energy", energy, "approx").id]
    if degree < r:
        raise InputError("the %s energy (order %d) needs degree >= %d, got %d"
                         % (energy, r, r, degree))
    return r


def _span_nodes(curve, nodes):
    a, b = curve.domain
    k = np.unique(curve.knots)
    k = k[(k >= a) & (k <= b)]
    x, w = np.polynomial.legendre.leggauss(nodes)
    lo, hi = k[:-1], k[1:]
    half = 0.5 * (hi - lo)
    u = (0.5 * (hi + lo))[:, None] + half[:, None] * x[None, :]
    return u.ravel(), (half[:, None] * w[None, :]).ravel()


def parametric_energy(curve, order):
    """``int |C^(order)(u)|^2 du`` over the domain (exact for non-rational curves)."""
    u, w = _span_nodes(curve, max(1, curve.degree - order + 1))
    d = curve.derivatives(u, order)[:, order]
    return float(np.sum(w * np.einsum("ij,ij->i", d, d)))


def _planar_normal(curve):
    P = curve.poles - curve.poles.mean(axis=0)
    if P.shape[0] < 3:
        return np.array([0.0, 0.0, 1.0])
    _, s, vt = np.linalg.svd(P, full_matrices=False)
    scale = max(float(s[0]), 1e-300)
    return vt[2] if s[2] <= 1e-12 * scale else None


def curvature_and_rate(curve, u):
    """``(kappa, d kappa / du, |C'|)`` at ``u`` (signed kappa for planar curves)."""
    d = curve.derivatives(u, 3)
    c1, c2, c3 = d[:, 1], d[:, 2], d[:, 3]
    speed = np.linalg.norm(c1, axis=1)
    a = np.cross(c1, c2)
    da = np.cross(c1, c3)
    sdot = np.einsum("ij,ij->i", c1, c2) / np.maximum(speed, 1e-300)
    nrm = _planar_normal(curve)
    if nrm is not None:
        an, dan = a @ nrm, da @ nrm
    else:
        an = np.linalg.norm(a, axis=1)
        dan = np.einsum("ij,ij->i", a, da) / np.maximum(an, 1e-300)
    s3 = np.maximum(speed, 1e-300) ** 3
    kappa = an / s3
    dkappa = dan / s3 - 3.0 * an * sdot / (s3 * np.maximum(speed, 1e-300))
    return kappa, dkappa, speed


def corner_count(curve):
    """How many corners (tangent jumps above :data:`CORNER_ANGLE` at knots of multiplicity
    ``p`` or more) ``curve`` has."""
    from nurbs_wb.core.compatibility import clamped, tangent_breaks
    p = curve.degree
    _, counts = np.unique(curve.knots[p + 1:-p - 1], return_counts=True)
    if not np.any(counts >= p):
        return 0
    return len(tangent_breaks(clamped(curve) if curve.periodic else curve, CORNER_ANGLE))


def energy_text(value, corners=0):
    """An energy as text: the number, or for a curve with corners (``inf``) why there is
    none (``corners``: how many, when known)."""
    if not np.isinf(value):
        return "%.6g" % value
    what = "%d corner%s" % (corners, "s" if corners > 1 else "") if corners else "corners"
    return "not defined (%s: the curvature is concentrated there)" % what


@dataclass
class EnergyRecord:
    """Energies of one curve (see the module docstring)."""
    curvature: float        # E2 = int |C''|^2 du (inf with a corner)
    jerk: float             # E3 = int |C'''|^2 du (0 for degree < 3; inf with a corner)
    bending: float          # K2 = int kappa^2 ds (inf with a corner)
    variation: float        # K3 = int (d kappa/ds)^2 ds (inf with a corner)
    length: float
    corners: int = 0        # tangent jumps (their curvature is a Dirac delta)

    def summary(self):
        if self.corners:
            return "bending energy and curvature variation " + energy_text(np.inf,
                                                                          self.corners)
        return ("bending energy %.6g, curvature variation %.6g (parametric second "
                "derivative energy %.6g, third derivative energy %.6g)"
                % (self.bending, self.variation, self.curvature, self.jerk))


def curve_energies(curve, nodes=GEOMETRIC_NODES):
    """All four energies and the length of ``curve`` -> :class:`EnergyRecord` (the
    energies ``inf`` when the curve has corners, see the module docstring)."""
    corners = corner_count(curve)
    u, w = _span_nodes(curve, nodes)
    kappa, dk, speed = curvature_and_rate(curve, u)
    ds = w * speed
    with np.errstate(divide="ignore", invalid="ignore"):
        rate = np.where(speed > 0, dk / speed, 0.0)
    if corners:
        return EnergyRecord(curvature=np.inf, jerk=np.inf, bending=np.inf,
                            variation=np.inf, length=float(np.sum(ds)), corners=corners)
    return EnergyRecord(curvature=parametric_energy(curve, 2),
                        jerk=parametric_energy(curve, 3) if curve.degree >= 3 else 0.0,
                        bending=float(np.sum(ds * kappa ** 2)),
                        variation=float(np.sum(ds * rate ** 2)), length=float(np.sum(ds)))
