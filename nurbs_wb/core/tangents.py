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
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        return v / n, n[..., 0]


def estimate_tangents(points, method="circle", closed=False, return_warnings=False):
    """Unit tangents ``(N, 3)`` at every point (``(tangents, warnings)`` if asked)."""
    if method not in TANGENT_METHODS:
        raise InputError("unknown tangent method %r; valid: %s"
                         % (method, ", ".join(TANGENT_METHODS)))
    Q = np.asarray(points, dtype=float)
    if Q.ndim != 2 or Q.shape[0] < 2:
        raise InputError("tangent estimation needs an (N, 3) array with N >= 2")
    N = Q.shape[0]
    warnings = []
    if closed:
        chords = np.roll(Q, -1, axis=0) - Q            # chord k: Q_k -> Q_{k+1}, N of them
        prev, nxt = np.roll(chords, 1, axis=0), chords  # a_k, b_k for every point
    else:
        chords = np.diff(Q, axis=0)
        prev, nxt = chords[:-1], chords[1:]           # interior points 1..N-2
    d_prev, c_prev = _unit(prev)
    d_next, c_next = _unit(nxt)
    if method == "circle":
        with np.errstate(divide="ignore", invalid="ignore"):
            raw = d_prev / c_prev[:, None] + d_next / c_next[:, None]
    else:
        raw = (c_next[:, None] * d_prev + c_prev[:, None] * d_next)
    t, norm = _unit(raw)
    scale = 1.0 / np.minimum(c_prev, c_next) if method == "circle" else np.maximum(c_prev, c_next)
    bad = ~(norm > 1e-9 * scale)
    if np.any(bad):
        fallback, fn = _unit(prev[bad] + nxt[bad])
        fb2, _ = _unit(nxt[bad])
        fallback = np.where((fn > 0)[:, None], fallback, fb2)
        t[bad] = fallback
        first = int(np.flatnonzero(bad)[0]) + (0 if closed else 1)
        warnings.append("tangent undefined at %d point(s) where the data double back "
                        "(first: point %d); the chord direction was used"
                        % (int(bad.sum()), first))
    if not closed:
        s = _unit(chords)[0]
        if N == 2:
            t = s.copy()
        else:
            t1, tm = t[0], t[-1]
            s0, sm = s[0], s[-1]
            if method == "circle":
                t0 = 2.0 * np.dot(t1, s0) * s0 - t1
                te = 2.0 * np.dot(tm, sm) * sm - tm
            else:
                t0 = 2.0 * s0 - t1
                te = 2.0 * sm - tm
            ends = _unit(np.array([t0, te]))[0]
            for i, (e, ch) in enumerate(zip(ends, (s0, sm))):
                if not np.all(np.isfinite(e)):
                    ends[i] = ch
            t = np.vstack([ends[:1], t, ends[1:]])
    return (t, warnings) if return_warnings else t
