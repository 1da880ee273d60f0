"""Unit tangent estimates for point-only data (docs/methods.md#decision-tangent-estimation).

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


def estimate_tangents(points, method="circle", closed=False, return_warnings=False,
                      label="curve", chord_data=None):
    """Unit tangents ``(N, 3)`` at every point (``(tangents, warnings)`` if asked).

    ``points`` may also be a stack ``(B, N, 3)`` of curves with the same point
    count (e.g. the rows of a surface grid): the result is then ``(B, N, 3)`` and
    each warning names its curve (``"<label> <index>: "``).  Computed on ``(3, B, N)`` coordinate rows (long
    inner loops); the result is a transposed view of such an array.  ``chord_data``:
    ``(D, c2)`` of :func:`nurbs_wb.core.parameterisation.chord_rows` if already computed.
    """
    if method not in TANGENT_METHODS:
        raise InputError("unknown tangent method %r; valid: %s"
                         % (method, ", ".join(TANGENT_METHODS)))
    Q = np.asarray(points, dtype=float)
    if Q.ndim not in (2, 3) or Q.shape[-2] < 2 or Q.shape[-1] != 3:
        raise InputError("tangent estimation needs an (N, 3) array (or a stack (B, N, 3)) "
                         "with N >= 2")
    single = Q.ndim == 2
    N = Q.shape[-2]
    warnings = []
    if chord_data is None:                       # chord k: Q_k -> Q_k+1, as (3, B, M) rows
        QT = np.ascontiguousarray(np.moveaxis(Q[None] if single else Q, -1, 0))
        D = np.roll(QT, -1, axis=2) - QT if closed else np.diff(QT, axis=2)
        c2 = D[0] * D[0] + D[1] * D[1] + D[2] * D[2]
    else:
        D, c2 = chord_data
        if single:
            D, c2 = D[:, None], c2[None]
    w = D / (c2 if method == "circle" else np.sqrt(c2))   # circle: d/|d|^2, bessel: unit d
    if closed:
        w_prev, w_next = np.roll(w, 1, axis=2), w
        c2_prev, c2_next = np.roll(c2, 1, axis=1), c2
    else:
        w_prev, w_next, c2_prev, c2_next = w[..., :-1], w[..., 1:], c2[:, :-1], c2[:, 1:]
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
        bi, k = np.nonzero(bad)
        DD = np.moveaxis(D, 0, -1)               # (B, M, 3)
        prev = DD[bi, k - 1] if closed else DD[bi, k]   # open: point k+1 lies between D[k], D[k+1]
        nxt = DD[bi, k] if closed else DD[bi, k + 1]
        fb, fn = _unit(prev + nxt)
        t[:, bi, k] = np.where((fn > 0)[:, None], fb, _unit(nxt)[0]).T
        for b in np.unique(bi):
            kb = k[bi == b]
            warnings.append("%stangent undefined at %d point(s) where the data double back "
                            "(first: point %d); the chord direction was used"
                            % ("" if single else "%s %d: " % (label, b), kb.size,
                               int(kb[0]) + (0 if closed else 1)))
    if not closed:
        s0 = _unit(np.ascontiguousarray(D[:, :, 0].T))[0]        # (B, 3) end chords
        sm = _unit(np.ascontiguousarray(D[:, :, -1].T))[0]
        if N == 2:
            t = np.stack([s0.T, s0.T], axis=2)
        else:
            t1, tm = t[:, :, 0].T, t[:, :, -1].T
            if method == "circle":                # mirror the neighbour in the end chord
                t0 = 2.0 * np.einsum("ij,ij->i", t1, s0)[:, None] * s0 - t1
                te = 2.0 * np.einsum("ij,ij->i", tm, sm)[:, None] * sm - tm
            else:
                t0 = 2.0 * s0 - t1
                te = 2.0 * sm - tm
            full = np.empty(t.shape[:2] + (N,))
            for col, e, ch in ((0, t0, s0), (N - 1, te, sm)):
                e = _unit(e)[0]
                bad_end = ~np.all(np.isfinite(e), axis=1)
                e[bad_end] = ch[bad_end]
                full[:, :, col] = e.T
            full[:, :, 1:-1] = t
            t = full
    t = np.moveaxis(t, 0, -1)                    # (B, N, 3) view
    if single:
        t = t[0]
    return (t, warnings) if return_warnings else t
