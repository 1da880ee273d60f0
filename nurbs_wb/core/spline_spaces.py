"""Spline spaces for exact re-representation of non-rational B-spline curves
(docs/methods.md#fill-multispan).

A degree-``p`` spline with knots ``U`` lies in every space of degree ``q >= p`` whose knot
vector contains each knot of ``U`` with multiplicity raised by ``q - p`` (degree elevation,
thesis §1.3) plus any extra knots (knot insertion).  :func:`represent` finds its poles in
such a space by collocation at the target's Greville abscissae (Schoenberg–Whitney holds
there; a banded solve), and checks the result against the original at dense samples, so it is exact to
round-off or it raises.

* :func:`greville` — Greville abscissae (the coefficients of the identity function).
* :func:`merge_knots` — the smallest clamped knot vector containing several.
* :func:`elevated_knots` — the knot vector of a degree-elevated curve.
* :func:`represent` — poles of a curve (or any vector function known to lie in the space)
  in a given space.
* :func:`split_curve`, :func:`reparametrised` — split at a parameter, map the domain.
* :func:`span_samples`, :func:`bisected` — sample points per span, span refinement.
"""
import numpy as np

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.banded import BandedSystem
from nurbs_wb.core.basis import collocation_rows
from nurbs_wb.errors import InputError, SingularSystemError

#: knots closer than this (relative to the domain) are the same knot
KNOT_SNAP = 1e-10
#: the largest number of poles a space built here may have
MAX_POLES = 4096


def greville(degree, knots):
    """Greville abscissae ``(U[i+1] + ... + U[i+p]) / p`` of the ``len(U) - p - 1`` poles."""
    U = np.asarray(knots, dtype=float)
    c = np.concatenate([[0.0], np.cumsum(U)])
    n = len(U) - degree - 1
    i = np.arange(n)
    return (c[i + degree + 1] - c[i + 1]) / degree


def _distinct(knots, tol):
    """Distinct values and multiplicities (values within ``tol`` merge)."""
    vals, mults = [], []
    for x in np.asarray(knots, dtype=float):
        if vals and x - vals[-1] <= tol:
            mults[-1] += 1
        else:
            vals.append(float(x))
            mults.append(1)
    return vals, mults


def merge_knots(degree, vectors, tol=KNOT_SNAP):
    """Clamped knot vector on the common domain containing every knot of ``vectors`` with
    its largest multiplicity (capped at ``degree``); knots within ``tol`` are one knot."""
    inner = {}
    ends = None
    for U in vectors:
        U = np.asarray(U, dtype=float)
        a, b = U[0], U[-1]
        if ends is None:
            ends = (a, b)
        elif abs(a - ends[0]) > tol or abs(b - ends[1]) > tol:
            raise InputError("knot vectors on different domains cannot be merged")
        vals, mults = _distinct(U, tol * (b - a))
        for x, m in zip(vals[1:-1], mults[1:-1]):
            key = next((k for k in inner if abs(k - x) <= tol * (b - a)), x)
            inner[key] = min(degree, max(inner.get(key, 0), m))
    xs = sorted(inner)
    interior = [x for x in xs for _ in range(inner[x])]
    return clamped_knots(degree, interior, ends[0], ends[1])


def elevated_knots(degree, knots, target):
    """Knots of the curve of degree ``degree`` elevated to ``target``: every distinct knot
    gains ``target - degree`` in multiplicity (ends clamped)."""
    if target < degree:
        raise InputError("cannot lower a degree from %d to %d" % (degree, target))
    U = np.asarray(knots, dtype=float)
    vals, mults = _distinct(U, KNOT_SNAP * (U[-1] - U[0]))
    interior = [x for x, m in zip(vals[1:-1], mults[1:-1])
                for _ in range(min(target, m + target - degree))]
    return clamped_knots(target, interior, vals[0], vals[-1])


def _check_size(n):
    if n > MAX_POLES:
        raise InputError("a spline space with %d poles is too large (at most %d): use fewer "
                         "spans or a lower tolerance" % (n, MAX_POLES))


def represent(values, degree, knots, scale=1.0, tol=1e-11):
    """Poles ``(n, d)`` of the function ``values(u) -> (M, d)`` in the space ``(degree,
    knots)``, by collocation at the Greville abscissae.

    ``values`` must lie in the space (a curve whose knots the space contains, with enough
    multiplicity); the result is checked at 8 points per span against ``values`` and a
    :class:`SingularSystemError` is raised if they differ by more than ``tol * scale``.
    """
    U = np.asarray(knots, dtype=float)
    n = len(U) - degree - 1
    _check_size(n)
    g = greville(degree, U)
    system = BandedSystem(*collocation_rows(degree, U, g),
                          what="collocation at the Greville abscissae")
    P = system.solve(np.asarray(values(g), dtype=float))
    spans = np.unique(U)
    t = (spans[:-1, None] + np.linspace(0, 1, 8)[None, :] * np.diff(spans)[:, None]).ravel()
    first, rows = collocation_rows(degree, U, t)
    idx = first[:, None] + np.arange(degree + 1)[None, :]
    err = float(np.max(np.abs(np.einsum("ij,ijk->ik", rows, P[idx]) - values(t))))
    if not err <= tol * max(1.0, scale):
        raise SingularSystemError("the curve does not lie in the degree-%d space with these "
                                  "knots (deviation %.3g): a knot of the curve is missing or "
                                  "its multiplicity is too low" % (degree, err))
    return P


def in_space(curve, degree, knots):
    """``BSplineCurve`` equal to the non-rational ``curve`` in the space ``(degree, knots)``."""
    if curve.is_rational:
        raise InputError("a rational curve has no exact non-rational representation")
    scale = float(np.max(np.abs(curve.poles))) if curve.poles.size else 1.0
    P = represent(curve.evaluate, degree, knots, scale)
    return BSplineCurve(degree, knots, P)


def reparametrised(curve, start=0.0, end=1.0):
    """The same curve with its domain mapped linearly onto ``[start, end]``."""
    a, b = curve.domain
    U = start + (curve.knots - a) * (end - start) / (b - a)
    return BSplineCurve(curve.degree, U, curve.poles, curve.weights)


def split_curve(curve, s):
    """``(left, right)`` pieces of a non-rational curve at parameter ``s``, each on [0, 1]."""
    a, b = curve.domain
    if not a < s < b:
        raise InputError("split parameter %s is not inside the domain (%s, %s)" % (s, a, b))
    p = curve.degree
    U = np.asarray(curve.knots, dtype=float)
    have = int(np.sum(np.abs(U - s) <= KNOT_SNAP * (b - a)))
    U = np.where(np.abs(U - s) <= KNOT_SNAP * (b - a), s, U)
    refined = np.sort(np.concatenate([U, np.full(max(0, p - have), s)]))
    full = in_space(BSplineCurve(p, U, curve.poles), p, refined)
    k = int(np.searchsorted(refined, s, side="left"))      # first index of s in refined
    left = BSplineCurve(p, np.concatenate([refined[:k + p], [s]]), full.poles[:k])
    right = BSplineCurve(p, np.concatenate([[s], refined[k:]]), full.poles[k - 1:])
    return reparametrised(left), reparametrised(right)


def span_samples(knots, per_span):
    """``per_span`` points inside every non-empty span (Gauss–Legendre nodes), ascending."""
    x, _ = np.polynomial.legendre.leggauss(per_span)
    spans = np.unique(np.asarray(knots, dtype=float))
    h = np.diff(spans)
    return (spans[:-1, None] + 0.5 * (x[None, :] + 1.0) * h[:, None]).ravel()


def bisected(knots, degree, spans_to_split):
    """``knots`` with the midpoint of every span index in ``spans_to_split`` inserted."""
    spans = np.unique(np.asarray(knots, dtype=float))
    mids = [0.5 * (spans[i] + spans[i + 1]) for i in sorted(set(spans_to_split))]
    return np.sort(np.concatenate([np.asarray(knots, dtype=float), mids]))
