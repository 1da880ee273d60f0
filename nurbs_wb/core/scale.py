"""Exact rescaling for scale-invariant computations (docs/methods.md#decision-scale-safe).

Coordinates may reach :data:`nurbs_wb.core.limits.MAX_COORDINATE`, where squared lengths
still fit a double but the fourth powers, cross products of chords and circle radii of
some methods do not.  Those methods (parameterisations, circle estimates, magnitude
ratios) do not depend on the size of the data, so they work on data divided by
:func:`power_scale`: a power of four, which divides exactly (no rounding, and square
roots commute with it); data whose largest magnitude lies inside :data:`SAFE_RANGE` are
not rescaled at all, so results at ordinary sizes are unchanged to the last bit.  Pure
numpy.
"""
import numpy as np

#: largest magnitudes left as they are: sixth powers of them and of their reciprocals
#: still fit a double
SAFE_RANGE = (2.0 ** -128, 2.0 ** 128)


def power_scale(values):
    """1.0 when the largest magnitude in ``values`` lies in :data:`SAFE_RANGE` (or there
    is none, it is zero or not finite), else a power of four within a factor 4 of it."""
    v = np.asarray(values, dtype=float)
    big = float(np.abs(v).max()) if v.size else 0.0
    if not (np.isfinite(big) and big > 0.0) or SAFE_RANGE[0] <= big <= SAFE_RANGE[1]:
        return 1.0
    exponent = np.frexp(big)[1]                  # big = m 2**exponent, 0.5 <= m < 1
    return float(np.ldexp(1.0, 2 * (exponent // 2)))


def column_ranges(values):
    """``max - min`` of each column of ``values`` (rows = points; ``np.ptp(values,
    axis=0)``), reduced along contiguous rows of a transposed copy: numpy reduces an
    ``(n, 3)`` array over its first axis about ten times slower."""
    v = np.asarray(values, dtype=float)
    v = v.reshape(v.shape[0], int(np.prod(v.shape[1:]))) if v.ndim > 1 else v.reshape(-1, 1)
    if v.shape[0] == 0:
        return np.zeros(v.shape[1])
    return np.ptp(np.ascontiguousarray(v.T), axis=1)


def box_diagonal(points):
    """Length of the diagonal of the bounding box of ``points`` (rows), 0 for none."""
    return float(np.linalg.norm(column_ranges(points)))


def row_power_scales(rows):
    """Per row of ``rows`` (..., n): :func:`power_scale` of that row, as an array (...,)."""
    big = np.abs(np.asarray(rows, dtype=float)).max(axis=-1)
    mantissa, exponent = np.frexp(big)
    keep = ~(np.isfinite(big) & (big > 0.0)) | ((big >= SAFE_RANGE[0]) & (big <= SAFE_RANGE[1]))
    return np.where(keep, 1.0, np.ldexp(1.0, 2 * (exponent // 2)))


def curvatures_from_derivatives(d1, d2, normal=None):
    """Curvature ``|C' x C''| / |C'|^3`` (thesis (4.8)) per row of the derivative rows
    ``d1``, ``d2`` (n, 3), signed about ``normal`` if given (0 where ``C' = 0``).  Each
    row is worked on ``C' / k1`` and ``C'' / k2`` (:func:`row_power_scales`), the result
    multiplied back by ``k2 / k1^2``: no overflow at any size, the same bits inside
    :data:`SAFE_RANGE`."""
    d1, d2 = np.asarray(d1, dtype=float), np.asarray(d2, dtype=float)
    k1, k2 = row_power_scales(d1), row_power_scales(d2)
    a, b = d1 / k1[:, None], d2 / k2[:, None]
    cr = np.cross(a, b)
    num = np.linalg.norm(cr, axis=1) if normal is None else cr @ np.asarray(normal, float)
    den = np.linalg.norm(a, axis=1) ** 3
    with np.errstate(divide="ignore", invalid="ignore"):    # C' = 0: no curvature, 0
        kappa = np.where(den > 0, num / den, 0.0)
    return kappa * (k2 / k1) / k1


def curvature_vectors_from_derivatives(d1, d2):
    """Curvature vectors ``(C' x C'') x C' / |C'|^4`` (thesis (4.8) with its direction,
    towards the centre of curvature) per row of ``d1``, ``d2`` (n, 3); 0 where ``C' = 0``.
    Worked on the rows divided by :func:`row_power_scales` and multiplied back by
    ``k2 / k1^2``, as :func:`curvatures_from_derivatives`."""
    d1, d2 = np.asarray(d1, dtype=float), np.asarray(d2, dtype=float)
    k1, k2 = row_power_scales(d1), row_power_scales(d2)
    a, b = d1 / k1[:, None], d2 / k2[:, None]
    s2 = np.einsum("ij,ij->i", a, a)
    with np.errstate(divide="ignore", invalid="ignore"):
        K = np.cross(np.cross(a, b), a) / np.where(s2 > 0, s2 * s2, np.inf)[:, None]
    return K * ((k2 / k1) / k1)[:, None]


def curvature_variation_integrand(d1, d2, d3):
    """``(f, speed)`` per row of the first three derivatives ``r1, r2, r3`` (n, 3) of a
    curve: ``f = (dkappa/du)^2 / |r1|``, so that ``int f du = int (dkappa/ds)^2 ds``, with
    ``kappa = |w| / |r1|^3``, ``w = r1 x r2`` and
    ``dkappa/du = w.(r1 x r3) / (|w| |r1|^3) - 3 |w| (r1.r2) / |r1|^5``
    (docs/methods.md#blend); 0 where ``r1 = 0``.  The formulas hold sixth powers of the
    derivatives: the caller scales the curve into :data:`SAFE_RANGE` (:func:`power_scale`)."""
    r1, r2, r3 = (np.asarray(d, dtype=float) for d in (d1, d2, d3))
    cr = np.cross(r1, r2)
    wn = np.linalg.norm(cr, axis=1)
    sp = np.linalg.norm(r1, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        dk = (np.where(wn > 0, np.einsum("ij,ij->i", cr, np.cross(r1, r3)) / wn, 0.0) / sp ** 3
              - 3.0 * wn * np.einsum("ij,ij->i", r1, r2) / sp ** 5)
        f = np.where(sp > 0, dk * dk / sp, 0.0)
    return f, sp
