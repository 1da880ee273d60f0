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
from typing import Callable, NamedTuple

import numpy as np

from nurbs_wb.core import methods as _methods
from nurbs_wb.core.point_numbers import point_number
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.deprecation import renamed_options, warn
from nurbs_wb.errors import InputError

TANGENT_METHODS = _methods.ids("tangent")


class TangentRule(NamedTuple):
    """How one estimator turns chords into tangents; chords ``D`` are coordinate rows
    ``(3, B, M)`` with squared lengths ``c2`` ``(B, M)``."""
    chord_weights: Callable     # (D, c2) -> weighted chords w (3, B, M)
    interior: Callable          # (w_prev, w_next, c2_prev, c2_next) -> (raw, size2)
    end: Callable               # (neighbour tangent (B, 3), unit end chord (B, 3)) -> (B, 3)


def _unit(v):
    n = np.sqrt(np.einsum("ij,ij->i", v, v))
    with np.errstate(divide="ignore", invalid="ignore"):
        return v / n[:, None], n


CIRCLE = TangentRule(
    chord_weights=lambda D, c2: D / c2,                           # d/|d|^2
    interior=lambda wp, wn, cp, cn: (wp + wn, 1.0 / np.minimum(cp, cn)),
    end=lambda t, s: 2.0 * np.einsum("ij,ij->i", t, s)[:, None] * s - t)   # mirror in chord
BESSEL = TangentRule(
    chord_weights=lambda D, c2: D / np.sqrt(c2),                  # unit d
    interior=lambda wp, wn, cp, cn: (np.sqrt(cn) * wp + np.sqrt(cp) * wn, np.maximum(cp, cn)),
    end=lambda t, s: 2.0 * s - t)


@renamed_options(old_positional=("method", "closed", "return_warnings", "label",
                                 "chord_data"),
                 renamed={"method": "tangent_method"})
def estimate_tangents(points, *, tangent_method="circle", closed=False, chord_data=None,
                      **deprecated):
    """Unit tangents ``(N, 3)`` at every point (a stack ``(B, N, 3)`` gives ``(B, N, 3)``).

    :func:`estimate_tangents_with_warnings` without the warnings.  (The old
    ``return_warnings=True`` still returns ``(tangents, warnings)`` for one release.)
    """
    label = deprecated.pop("label", "curve")
    flag = deprecated.pop("return_warnings", None)
    if deprecated:
        raise TypeError("estimate_tangents() got unexpected keywords %s" % sorted(deprecated))
    T, warnings = estimate_tangents_with_warnings(points, tangent_method=tangent_method,
                                                  closed=closed, label=label,
                                                  chord_data=chord_data)
    if flag is not None:
        warn("estimate_tangents(return_warnings=...) is deprecated; use "
             "estimate_tangents_with_warnings()")
        return (T, warnings) if flag else T
    return T


def estimate_tangents_with_warnings(points, *, tangent_method="circle", closed=False,
                                    label="curve", chord_data=None):
    """``(tangents, warnings)``: unit tangents ``(N, 3)`` at every point and the
    :class:`~nurbs_wb.core.records.BuildWarning` of points where the data double back.

    ``points`` may also be a stack ``(B, N, 3)`` of curves with the same point count
    (e.g. the rows of a surface grid): the tangents are then ``(B, N, 3)`` and each
    warning's ``where`` is ``"<label> <index>"``.  Computed on ``(3, B, N)`` coordinate
    rows (long inner loops); the result is a transposed view of such an array.
    ``chord_data``: ``(D, c2)`` of :func:`nurbs_wb.core.parameterisation.chord_rows` if
    already computed.  The estimator is the rule of ``tangent_method``
    (:mod:`nurbs_wb.core.methods`, kind ``tangent``).
    """
    rule = _methods.get("tangent", tangent_method).function
    Q = np.asarray(points, dtype=float)
    if Q.ndim not in (2, 3) or Q.shape[-2] < 2 or Q.shape[-1] != 3:
        raise InputError("tangent estimation needs an (N, 3) array (or a stack (B, N, 3)) "
                         "with N >= 2")
    single = Q.ndim == 2
    D, c2 = _chords(Q, closed, chord_data)
    t, bad = _interior_tangents(rule, D, c2, closed)
    warnings = _fix_doubled_back(t, bad, D, closed, None if single else label)
    if not closed:
        t = _with_end_tangents(rule, t, D, Q.shape[-2])
    t = np.moveaxis(t, 0, -1)                    # (B, N, 3) view
    return (t[0] if single else t), warnings


def _chords(Q, closed, chord_data):
    """Chord ``k`` (``Q_k -> Q_{k+1}``) as coordinate rows ``(3, B, M)`` and ``c2 (B, M)``."""
    if chord_data is None:
        QT = np.ascontiguousarray(np.moveaxis(Q[None] if Q.ndim == 2 else Q, -1, 0))
        D = np.roll(QT, -1, axis=2) - QT if closed else np.diff(QT, axis=2)
        return D, D[0] * D[0] + D[1] * D[1] + D[2] * D[2]
    D, c2 = chord_data
    return (D[:, None], c2[None]) if Q.ndim == 2 else (D, c2)


def _interior_tangents(rule, D, c2, closed):
    """Unit tangents at the interior points (every point if closed) and where they are
    undefined (the data double back)."""
    w = rule.chord_weights(D, c2)
    if closed:
        w_prev, w_next = np.roll(w, 1, axis=2), w
        c2_prev, c2_next = np.roll(c2, 1, axis=1), c2
    else:
        w_prev, w_next, c2_prev, c2_next = w[..., :-1], w[..., 1:], c2[:, :-1], c2[:, 1:]
    raw, size2 = rule.interior(w_prev, w_next, c2_prev, c2_next)
    n2 = raw[0] * raw[0] + raw[1] * raw[1] + raw[2] * raw[2]
    bad = ~(n2 > 1e-18 * size2)
    with np.errstate(divide="ignore", invalid="ignore"):
        return raw / np.sqrt(n2), bad


def _fix_doubled_back(t, bad, D, closed, label):
    """Where the data double back, use the chord ``Q_{k+1} - Q_{k-1}`` (or ``Q_{k+1} -
    Q_k``) in place; one warning per curve (``label``: name of the curves of a stack)."""
    if not np.any(bad):
        return []
    bi, k = np.nonzero(bad)
    DD = np.moveaxis(D, 0, -1)               # (B, M, 3)
    prev = DD[bi, k - 1] if closed else DD[bi, k]   # open: point k+1 lies between D[k], D[k+1]
    nxt = DD[bi, k] if closed else DD[bi, k + 1]
    fb, fn = _unit(prev + nxt)
    t[:, bi, k] = np.where((fn > 0)[:, None], fb, _unit(nxt)[0]).T
    warnings = []
    for b in np.unique(bi):
        kb = k[bi == b]
        warnings.append(BuildWarning(
            "tangent undefined at %d point(s) where the data double back (first: point %d); "
            "the chord direction was used" % (kb.size, point_number(kb[0] + (0 if closed else 1))),
            "" if label is None else "%s %d" % (label, b + 1)))
    return warnings


def _with_end_tangents(rule, t, D, N):
    """The open-curve tangents ``(3, B, N)``: the end rule at both ends around the
    interior ones (two points: the chord direction)."""
    s0 = _unit(np.ascontiguousarray(D[:, :, 0].T))[0]        # (B, 3) end chords
    sm = _unit(np.ascontiguousarray(D[:, :, -1].T))[0]
    if N == 2:
        return np.stack([s0.T, s0.T], axis=2)
    full = np.empty(t.shape[:2] + (N,))
    for col, e, ch in ((0, rule.end(t[:, :, 0].T, s0), s0),
                       (N - 1, rule.end(t[:, :, -1].T, sm), sm)):
        e = _unit(e)[0]
        bad_end = ~np.all(np.isfinite(e), axis=1)
        e[bad_end] = ch[bad_end]
        full[:, :, col] = e.T
    full[:, :, 1:-1] = t
    return full


def estimate_tangents_reference(points, tangent_method="circle", closed=False):
    """The plain per-point form of :func:`estimate_tangents` (one point at a time, no
    stacks, no coordinate rows), kept beside the fused one to test it against."""
    Q = np.asarray(points, dtype=float)
    N = len(Q)
    idx = range(N) if closed else range(1, N - 1)
    T = np.zeros((N, 3))

    def unit(v):
        return v / np.linalg.norm(v)
    for k in idx:
        a, b = Q[k] - Q[k - 1], Q[(k + 1) % N] - Q[k]
        if tangent_method == "circle":
            raw = a / (a @ a) + b / (b @ b)
        else:
            la, lb = np.linalg.norm(a), np.linalg.norm(b)
            raw = lb * a / la + la * b / lb       # (c_k d_(k-1) + c_(k-1) d_k), unscaled
        if raw @ raw > 1e-18 * (1.0 / min(a @ a, b @ b) if tangent_method == "circle"
                                else max(a @ a, b @ b)):
            T[k] = unit(raw)
        else:
            T[k] = unit(a + b) if np.linalg.norm(a + b) > 0 else unit(b)
    if not closed:
        s0, sm = unit(Q[1] - Q[0]), unit(Q[-1] - Q[-2])
        if N == 2:
            T[0] = T[1] = s0
        elif tangent_method == "circle":
            T[0] = unit(2.0 * (T[1] @ s0) * s0 - T[1])
            T[-1] = unit(2.0 * (T[-2] @ sm) * sm - T[-2])
        else:
            T[0], T[-1] = unit(2.0 * s0 - T[1]), unit(2.0 * sm - T[-2])
    return T
