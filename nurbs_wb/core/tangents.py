"""Unit tangent estimates for point-only data (spec §3.2 "Tangent directions", [D]).

The thesis samples tangents from the true geometry; for point-only input the W and
Farin methods need one at every point, so two classic estimators are offered:

* ``circle``: the tangent at ``Q_k`` of the circle through ``Q_{k-1}, Q_k, Q_{k+1}``,
  ``t ~ a/|a|^2 + b/|b|^2`` with ``a = Q_k - Q_{k-1}``, ``b = Q_{k+1} - Q_k``
  (exact on circle data).  At an open end, the circle through the first (last)
  three points: the tangent is the mirror image of its neighbour's tangent in the
  end chord, ``t_0 = 2 (t_1 . s_0) s_0 - t_1``.
* ``bessel``: the derivative of the chord-length parabola through three
  consecutive points, ``(c_k d_{k-1} + c_{k-1} d_k) / (c_{k-1} + c_k)`` with unit
  chord directions ``d`` (Farin's Bessel tangents); ends ``2 d_0 - t_1``.

Collinear triples give the line direction.  A triple that doubles back on itself
(``Q_{k+1} - Q_k`` opposite to ``Q_k - Q_{k-1}``) has no tangent: the chord
``Q_{k+1} - Q_{k-1}`` (or ``Q_{k+1} - Q_k``) is used and a warning is recorded.
``closed=True`` applies the interior rule cyclically.
"""
import numpy as np

from nurbs_wb.errors import InputError

TANGENT_METHODS = ("circle", "bessel")


def _unit(v):
    n = np.sqrt(np.einsum("ij,ij->i", v, v))
    with np.errstate(divide="ignore", invalid="ignore"):
        return v / n[:, None], n


def estimate_tangents(points, method="circle", closed=False, return_warnings=False):
    """Unit tangents ``(N, 3)`` at every point (``(tangents, warnings)`` if asked).

    Computed on ``(3, N)`` coordinate rows (long inner loops); the result is the
    transpose of such an array.
    """
    if method not in TANGENT_METHODS:
        raise InputError("unknown tangent method %r; valid: %s"
                         % (method, ", ".join(TANGENT_METHODS)))
    Q = np.asarray(points, dtype=float)
    if Q.ndim != 2 or Q.shape[0] < 2 or Q.shape[1] != 3:
        raise InputError("tangent estimation needs an (N, 3) array with N >= 2")
    N = Q.shape[0]
    warnings = []
    QT = np.ascontiguousarray(Q.T)
    D = np.roll(QT, -1, axis=1) - QT if closed else np.diff(QT, axis=1)  # chord k: Q_k -> Q_k+1
    c2 = D[0] * D[0] + D[1] * D[1] + D[2] * D[2]
    w = D / (c2 if method == "circle" else np.sqrt(c2))   # circle: d/|d|^2, bessel: unit d
    if closed:
        w_prev, w_next, c2_prev, c2_next = np.roll(w, 1, axis=1), w, np.roll(c2, 1), c2
    else:
        w_prev, w_next, c2_prev, c2_next = w[:, :-1], w[:, 1:], c2[:-1], c2[1:]
    if method == "circle":
        raw = w_prev + w_next                    # a/|a|^2 + b/|b|^2
        size2 = 1.0 / np.minimum(c2_prev, c2_next)
    else:                                        # (c_k d_{k-1} + c_{k-1} d_k) / (c_{k-1} + c_k)
        raw = np.sqrt(c2_next) * w_prev + np.sqrt(c2_prev) * w_next
        size2 = np.maximum(c2_prev, c2_next)
    n2 = raw[0] * raw[0] + raw[1] * raw[1] + raw[2] * raw[2]
    bad = ~(n2 > 1e-18 * size2)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = raw / np.sqrt(n2)
    if np.any(bad):
        k = np.flatnonzero(bad)
        DD = D.T
        prev = DD[k - 1] if closed else DD[k]     # open: interior point k+1 lies between D[k], D[k+1]
        nxt = DD[k] if closed else DD[k + 1]
        fb, fn = _unit(prev + nxt)
        t[:, k] = np.where((fn > 0)[:, None], fb, _unit(nxt)[0]).T
        warnings.append("tangent undefined at %d point(s) where the data double back "
                        "(first: point %d); the chord direction was used"
                        % (k.size, int(k[0]) + (0 if closed else 1)))
    if not closed:
        s0, sm = _unit(np.array([D[:, 0], D[:, -1]]))[0]
        if N == 2:
            t = np.array([s0, s0]).T
        else:
            t1, tm = t[:, 0], t[:, -1]
            if method == "circle":                # mirror the neighbour in the end chord
                t0 = 2.0 * np.dot(t1, s0) * s0 - t1
                te = 2.0 * np.dot(tm, sm) * sm - tm
            else:
                t0 = 2.0 * s0 - t1
                te = 2.0 * sm - tm
            ends = _unit(np.array([t0, te]))[0]
            for i, ch in enumerate((s0, sm)):
                if not np.all(np.isfinite(ends[i])):
                    ends[i] = ch
            full = np.empty((3, N))
            full[:, 0], full[:, 1:-1], full[:, -1] = ends[0], t, ends[1]
            t = full
    return (t.T, warnings) if return_warnings else t.T
