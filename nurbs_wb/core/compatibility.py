"""Exact B-spline compatibility: knot insertion, degree elevation, common knot vectors.

Curves to be skinned or combined into a network surface must share one degree and one
knot vector (docs/methods.md#surface-compatibility).  Everything here changes the
*representation* of a curve, never its shape (no approximation):

* :func:`refine_knots` -- knot refinement (Boehm's insertion, Piegl & Tiller A5.4),
  vectorised over any trailing pole shape (so surface pole rows go through it at once);
* :func:`elevate_degree` -- degree elevation: the elevated curve lies in the space of
  degree ``p + t`` whose knots keep their values with multiplicities raised by ``t``, so
  its poles are found exactly by collocation at that space's Greville abscissae (a banded
  solve; the result is checked against the curve);
* :func:`clamped`, :func:`segment`, :func:`rescaled`, :func:`reparameterised_piecewise`,
  :func:`seam_rotated`, :func:`joined` -- clamping an unwrapped periodic curve, cutting a
  piece, affine and piecewise-linear reparameterisation, moving the seam of a closed
  curve, joining curves end to end (a wire);
* :func:`one_sided_derivatives`, :func:`tangent_breaks` -- the derivatives either side of
  a knot, the corners;
* :func:`make_compatible` -- curves on ``[0, 1]`` with a common degree and knot vector.

Rational curves are handled in homogeneous coordinates ``(w x, w y, w z, w)``.
"""
import numpy as np

from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import InputError, SingularSystemError

#: knots of different curves closer than this (on [0, 1]) are taken as one value
KNOT_MERGE_TOL = 1e-12
#: largest degree accepted (elevation cost and conditioning grow with the degree)
MAX_DEGREE = 25


# -- homogeneous form ------------------------------------------------------------------
def homogeneous(curve):
    """Poles as ``(n, 4)`` ``(w P, w)`` (weights 1 for a polynomial curve)."""
    w = np.ones(curve.n_poles) if curve.weights is None else curve.weights
    return np.hstack([curve.poles * w[:, None], w[:, None]])


def from_homogeneous(degree, knots, Pw, rational, periodic=False):
    """:class:`BSplineCurve` from homogeneous poles (weights dropped if not ``rational``)."""
    Pw = np.asarray(Pw, dtype=float)
    if not rational:
        return BSplineCurve(degree, knots, Pw[:, :3] / Pw[:, 3:4], periodic=periodic)
    w = Pw[:, 3]
    if np.any(w <= 0):
        raise InputError("a rational curve would get a non-positive weight (%.3g)" % w.min())
    return BSplineCurve(degree, knots, Pw[:, :3] / w[:, None], w, periodic=periodic)


def _rebuilt(curve, knots, Pw, degree=None):
    return from_homogeneous(curve.degree if degree is None else degree, knots, Pw,
                            curve.is_rational)


# -- knot refinement (Piegl & Tiller A5.4) ----------------------------------------------
def refine_knots(degree, knots, poles, new_knots):
    """Insert the sorted values ``new_knots`` -> ``(knots', poles')`` (same curve).

    ``poles`` ``(n, ...)``: any trailing shape (homogeneous poles, or many curves side by
    side).  Values must lie in ``[U[p], U[n]]``; a value equal to an existing knot raises
    its multiplicity (at most to ``p``, which keeps the curve C0 there).
    """
    p = int(degree)
    U = np.asarray(knots, dtype=float)
    P = np.asarray(poles, dtype=float)
    X = np.sort(np.asarray(new_knots, dtype=float).ravel())
    if X.size == 0:
        return U.copy(), P.copy()
    n = P.shape[0] - 1
    if X[0] < U[p] or X[-1] > U[n + 1]:
        raise InputError("knot %g to insert lies outside the domain [%g, %g]"
                         % (X[0] if X[0] < U[p] else X[-1], U[p], U[n + 1]))
    m = n + p + 1
    r = X.size - 1
    a = int(np.searchsorted(U, X[0], side="right")) - 1
    b = int(np.searchsorted(U, X[-1], side="right"))
    a = min(max(a, p), n)
    b = min(max(b, a + 1), n + 1)
    Q = np.empty((P.shape[0] + X.size,) + P.shape[1:])
    Ub = np.empty(U.size + X.size)
    Q[:a - p + 1] = P[:a - p + 1]
    Q[b + r:] = P[b - 1:]
    Ub[:a + 1] = U[:a + 1]
    Ub[b + p + r + 1:] = U[b + p:m + 1]
    i, k = b + p - 1, b + p + r
    for j in range(r, -1, -1):
        while X[j] <= U[i] and i > a:
            Q[k - p - 1] = P[i - p - 1]
            Ub[k] = U[i]
            k -= 1
            i -= 1
        Q[k - p - 1] = Q[k - p]
        for l in range(1, p + 1):
            ind = k - p + l
            alfa = Ub[k + l] - X[j]
            if alfa == 0.0:
                Q[ind - 1] = Q[ind]
            else:
                alfa /= Ub[k + l] - U[i - p + l]
                Q[ind - 1] = alfa * Q[ind - 1] + (1.0 - alfa) * Q[ind]
        Ub[k] = X[j]
        k -= 1
    return Ub, Q


def multiplicity(knots, value, tol=0.0):
    """How many knots equal ``value`` (within ``tol``)."""
    return int(np.count_nonzero(np.abs(np.asarray(knots) - value) <= tol))


def with_knots(curve, new_knots):
    """``curve`` with the values ``new_knots`` inserted (shape unchanged)."""
    U, Q = refine_knots(curve.degree, curve.knots, homogeneous(curve), new_knots)
    return from_homogeneous(curve.degree, U, Q, curve.is_rational, curve.periodic)


# -- pieces, clamping, reparameterisation ------------------------------------------------
def segment_rows(degree, knots, poles, a, b):
    """The piece on ``[a, b]`` of the spline with these knots and poles (any trailing
    shape) -> clamped ``(knots, poles)`` on ``[a, b]``."""
    p, U = int(degree), np.asarray(knots, dtype=float)
    n = len(U) - p - 1
    lo, hi = float(U[p]), float(U[n])
    tol = 1e-13 * max(1.0, abs(lo), abs(hi))
    if not (lo - tol <= a < b <= hi + tol):
        raise InputError("segment [%g, %g] is not inside the domain [%g, %g]" % (a, b, lo, hi))
    a, b = (_snap_to(U, x, 1e-12 * (hi - lo)) for x in (max(a, lo), min(b, hi)))
    extra = [a] * max(0, p - multiplicity(U, a)) + [b] * max(0, p - multiplicity(U, b))
    U, P = refine_knots(p, U, poles, extra)
    ka = int(np.flatnonzero(U == a)[-1])
    kb = int(np.flatnonzero(U == b)[0])
    return np.concatenate([np.full(p + 1, a), U[ka + 1:kb], np.full(p + 1, b)]), P[ka - p:kb]


def segment(curve, a, b):
    """The piece of ``curve`` on ``[a, b]`` as a clamped curve on ``[a, b]``."""
    knots, Pw = segment_rows(curve.degree, curve.knots, homogeneous(curve), a, b)
    return from_homogeneous(curve.degree, knots, Pw, curve.is_rational)


def one_sided_derivatives(curve, x, side, order=1):
    """Derivatives ``0..order`` (rows) of ``curve`` at ``x`` from the span on ``side``
    (-1 left, +1 right): at a knot of reduced continuity they differ."""
    a, b = curve.domain
    seg = segment(curve, a, x) if side < 0 else segment(curve, x, b)
    return seg.derivatives(np.array([float(x)]), order)[0]


def tangent_breaks(curve, angle=1e-6, seam=False):
    """Parameters where the clamped ``curve`` turns sharply (tangent jump above ``angle``
    radians): interior knots of multiplicity ``p`` or more and, with ``seam``, the seam of
    a closed curve.  There the curve passes through a pole ``P_j`` and its one-sided
    tangents point along ``P_j - P_{j-1}`` and ``P_{j+1} - P_j`` (also for rational
    curves); where such a pole coincides with its neighbour the spans' own derivatives
    are used."""
    p, U, P = curve.degree, curve.knots, curve.poles
    a = curve.domain[0]
    n = curve.n_poles
    vals, counts = np.unique(U[p + 1:n], return_counts=True)
    cand = [(a, P[-1] - P[-2], P[1] - P[0])] if seam else []
    for x, c in zip(vals, counts):
        if c >= p:
            j = int(np.flatnonzero(U == x)[0]) - 1          # C(x) = P_j
            cand.append((float(x), P[j] - P[j - 1], P[j + 1] - P[j]))
    size = max(column_ranges(P).max(), 1e-300)
    out = []
    for x, left, right in cand:
        if min(np.linalg.norm(left), np.linalg.norm(right)) <= 1e-12 * size:
            left = one_sided_derivatives(curve, curve.domain[1] if x == a else x, -1)[1]
            right = one_sided_derivatives(curve, x, +1)[1]
        c = np.cross(left, right)
        if np.arctan2(np.linalg.norm(c), left @ right) > angle:
            out.append(x)
    return out


def _snap_to(knots, x, tol):
    """``x``, or the knot within ``tol`` of it (no needlessly tiny spans)."""
    k = knots[np.argmin(np.abs(knots - x))]
    return float(k) if abs(k - x) <= tol else float(x)


def clamped(curve):
    """An unwrapped periodic curve as an ordinary clamped curve (same shape); others as is."""
    p, U = curve.degree, curve.knots
    a, b = curve.domain
    if multiplicity(U[:p + 1], a) == p + 1 and multiplicity(U[-p - 1:], b) == p + 1:
        return curve if not curve.periodic else BSplineCurve(
            p, U, curve.poles, curve.weights)
    return segment(curve, a, b)


def rescaled(curve, a=0.0, b=1.0):
    """``curve`` on the domain ``[a, b]`` (affine change of parameter, shape unchanged)."""
    lo, hi = curve.domain
    knots = a + (curve.knots - lo) * ((b - a) / (hi - lo))
    knots[curve.knots == lo] = a
    knots[curve.knots == hi] = b
    return BSplineCurve(curve.degree, knots, curve.poles, curve.weights, curve.periodic)


def reparameterised_piecewise(curve, own, common):
    """``curve`` reparameterised so that its parameters ``own`` move to ``common``.

    The map is linear between consecutive values (``own`` and ``common`` strictly
    increasing, the ends being the domain's), so the shape is kept exactly; each interior
    value becomes a knot of multiplicity ``p``: the curve is then only C0 *in its
    parameter* there, while its tangent direction and curvature (its geometric
    continuity) are unchanged (docs/methods.md#decision-network-compatibility).
    """
    own, common = np.array(own, float), np.asarray(common, float)
    c = clamped(curve)
    p = c.degree
    lo, hi = c.domain
    own[1:-1] = [_snap_to(c.knots, x, 1e-12 * (hi - lo)) for x in own[1:-1]]
    inner = own[1:-1]
    extra = [x for x in inner for _ in range(max(0, p - multiplicity(c.knots, x)))]
    U, Pw = refine_knots(p, c.knots, homogeneous(c), extra)
    U = np.interp(U, own, common)
    return from_homogeneous(p, U, Pw, c.is_rational)


def seam_rotated(curve, u0):
    """A closed clamped curve starting (and ending) at its parameter ``u0`` (same shape).

    The result keeps the domain length: ``[u0, u0 + (b - a)]`` is mapped back onto
    ``[a, b]`` by an affine shift, and the old seam becomes an interior knot of
    multiplicity ``p`` (the shape, also its smoothness at the old seam, is unchanged).
    """
    c = clamped(curve)
    a, b = c.domain
    if u0 - a <= 1e-14 * (b - a) or b - u0 <= 1e-14 * (b - a):
        return c
    first, second = segment(c, u0, b), segment(c, a, u0)
    return joined([first, second], lengths=[b - u0, u0 - a], domain=(a, b))


def joined(curves, lengths=None, domain=(0.0, 1.0)):
    """Curves joined end to end (each end meets the next start) as one clamped curve.

    Each piece keeps its shape; piece ``k`` gets a parameter interval proportional to
    ``lengths[k]`` (default: its arc length) inside ``domain``, and each joint is a knot
    of multiplicity ``p`` (C0 in the parameter).  A rational piece's weights are scaled so
    that they agree at each joint (a common factor does not change a rational curve).
    The joint pole is the mean of the two end poles.
    """
    pieces = [clamped(c) for c in curves]
    if not pieces:
        raise InputError("nothing to join")
    p = max(c.degree for c in pieces)
    pieces = [elevate_degree(c, p - c.degree) for c in pieces]
    if lengths is None:
        lengths = [c.arc_length() for c in pieces]
    lengths = np.asarray(lengths, dtype=float)
    if np.any(lengths <= 0):
        raise InputError("a piece to join has zero length")
    cuts = domain[0] + (domain[1] - domain[0]) * np.concatenate(
        [[0.0], np.cumsum(lengths) / lengths.sum()])
    rational = any(c.is_rational for c in pieces)
    knots, poles = [np.full(p + 1, cuts[0])], []
    for k, c in enumerate(pieces):
        c = rescaled(c, cuts[k], cuts[k + 1])
        Pw = homogeneous(c)
        if poles:
            Pw = Pw * (poles[-1][-1, 3] / Pw[0, 3])
            last = poles[-1]
            joint = 0.5 * (last[-1, :3] / last[-1, 3] + Pw[0, :3] / Pw[0, 3])
            last[-1, :3] = joint * last[-1, 3]
            Pw = Pw[1:]
            knots.append(np.full(p, cuts[k]))
        poles.append(Pw.copy())
        knots.append(c.knots[p + 1:c.n_poles])
    knots.append(np.full(p + 1, cuts[-1]))
    return from_homogeneous(p, np.concatenate(knots), np.vstack(poles), rational)


# -- degree elevation --------------------------------------------------------------------
def greville(degree, knots):
    """Greville abscissae ``(U[i+1] + ... + U[i+p]) / p`` of a knot vector."""
    U = np.asarray(knots, dtype=float)
    p = int(degree)
    c = np.concatenate([[0.0], np.cumsum(U)])
    n = len(U) - p - 1
    return (c[p + 1:p + 1 + n] - c[1:1 + n]) / p


def elevated_knots(degree, knots, t):
    """The knot vector of the degree ``p + t`` space holding every degree-``p`` spline on
    ``knots``: each distinct value's multiplicity raised by ``t``."""
    vals, counts = np.unique(np.asarray(knots, dtype=float), return_counts=True)
    return np.repeat(vals, counts + int(t))


def elevate_rows(degree, knots, poles, t):
    """Degree elevation of the spline with these (clamped) knots and poles (any trailing
    shape) by ``t`` -> ``(knots', poles')``: collocation at the elevated space's Greville
    abscissae (one banded factorisation for every trailing column)."""
    from nurbs_wb.core.banded import BandedSystem
    from nurbs_wb.core.basis import collocation_rows
    p, t = int(degree), int(t)
    U, P = np.asarray(knots, dtype=float), np.asarray(poles, dtype=float)
    if t == 0:
        return U.copy(), P.copy()
    if t < 0:
        raise InputError("degree elevation needs t >= 0 (got %d)" % t)
    if p + t > MAX_DEGREE:
        raise InputError("degree %d is above the limit %d" % (p + t, MAX_DEGREE))
    V = elevated_knots(p, U, t)
    g = greville(p + t, V)
    flat = P.reshape(P.shape[0], -1)
    first, coeffs = collocation_rows(p, U, g)
    idx = first[:, None] + np.arange(p + 1)[None, :]
    values = np.einsum("kj,kjd->kd", coeffs, flat[idx])
    first, coeffs = collocation_rows(p + t, V, g)
    Q = BandedSystem(first, coeffs, "degree-elevation system").solve(values)
    return V, Q.reshape((Q.shape[0],) + P.shape[1:])


def elevate_degree(curve, t=1):
    """``curve`` (clamped) raised by ``t`` degrees -> :class:`BSplineCurve` (same shape).

    The poles are the interpolant of the curve at the Greville abscissae of the elevated
    space (they satisfy Schoenberg-Whitney there); since the curve belongs to that space
    the interpolant is the curve itself (:func:`elevate_rows`).  The result is compared
    with the curve at every span's ends and three interior points; a difference above
    ``1e-11`` of the curve's size raises :class:`SingularSystemError`.
    """
    if int(t) == 0:
        return curve
    c = clamped(curve)
    V, Q = elevate_rows(c.degree, c.knots, homogeneous(c), t)
    out = from_homogeneous(c.degree + int(t), V, Q, c.is_rational)
    _check_same(c, out, "degree elevation")
    return out


def periodic_segment_rows(degree, knots, poles, a, b):
    """The piece on ``[a, b]`` (``b - a`` at most one period) of an unwrapped periodic
    spline (``n + p`` poles, the last ``p`` repeating the first) -> clamped
    ``(knots, poles)``.  The knot vector is first extended by one period each way."""
    p, U, P = int(degree), np.asarray(knots, dtype=float), np.asarray(poles, dtype=float)
    n = P.shape[0] - p
    L = U[n + p] - U[p]
    k = np.arange(-n, len(U) + n)
    base = U[p:p + n] - U[p]                      # one period of knots, from U[p]
    U_ext = U[p] + base[np.mod(k - p, n)] + L * np.floor_divide(k - p, n)
    m = len(U_ext) - p - 1
    P_ext = P[np.mod(np.arange(m) - n, n)]
    return segment_rows(p, U_ext, P_ext, a, b)


def check_points(curve):
    """Parameters at which two representations of ``curve`` are compared: each span's
    ends and three interior points."""
    k = curve.span_parameters()
    mids = k[:-1, None] + np.diff(k)[:, None] * np.array([0.25, 0.5, 0.75])[None, :]
    return np.sort(np.concatenate([k, mids.ravel()]))


def _check_same(a, b, what):
    u = check_points(a)
    ua = u if b.domain == a.domain else np.interp(u, a.domain, b.domain)
    d = np.abs(a.evaluate(u) - b.evaluate(ua)).max()
    size = max(column_ranges(a.poles).max(), 1e-300)
    # plus the round-off of the coordinates themselves (a constant curve has no extent)
    if d > 1e-11 * size + 64 * np.finfo(float).eps * np.abs(a.poles).max():
        raise SingularSystemError("%s changed the curve by %.3g (size %.3g); the curve is "
                                  "too ill-conditioned for an exact re-representation"
                                  % (what, d, size))


# -- common representation ---------------------------------------------------------------
def _snapped(values, tol):
    """Distinct values merged when closer than ``tol`` (the first of a cluster kept)."""
    out = []
    for x in np.sort(values):
        if not out or x - out[-1] > tol:
            out.append(float(x))
    return np.array(out)


def merged_knots(vectors, tol=KNOT_MERGE_TOL):
    """Flat knot vector holding every flat vector of ``vectors`` (one degree, one domain):
    each distinct value (values closer than ``tol`` are one) with the largest multiplicity
    any vector gives it."""
    values = _snapped(np.concatenate(vectors), tol)
    mult = np.zeros(len(values), dtype=int)
    for V in vectors:
        idx = np.argmin(np.abs(np.asarray(V)[:, None] - values[None, :]), axis=1)
        mult = np.maximum(mult, np.bincount(idx, minlength=len(values)))
    return np.repeat(values, mult)


def common_knots(curves, tol=KNOT_MERGE_TOL):
    """Flat knot vector holding every curve's knots (same degree, same domain)."""
    return merged_knots([c.knots for c in curves], tol)


def refined_onto(degree, knots, poles, target, tol=KNOT_MERGE_TOL):
    """Poles (any trailing shape) of the spline refined to the flat knot vector ``target``,
    which holds its knots (its values within ``tol`` of ``target``'s are taken as those)."""
    own = np.array(knots, dtype=float)
    tv = np.unique(target)
    near = np.argmin(np.abs(own[:, None] - tv[None, :]), axis=1)
    close = np.abs(own - tv[near]) <= tol
    own[close] = tv[near[close]]
    vals, tc = np.unique(target, return_counts=True)
    ov, oc = np.unique(own, return_counts=True)
    have = dict(zip(ov.tolist(), oc.tolist()))
    if any(have.get(v, 0) > c for v, c in zip(vals.tolist(), tc)) or not set(ov) <= set(vals):
        raise InputError("internal: a spline's knots are not contained in the common vector")
    extra = np.repeat(vals, [max(0, c - have.get(v, 0)) for v, c in zip(vals.tolist(), tc)])
    return refine_knots(degree, own, poles, extra)[1]


def onto_knots(curve, target, tol=KNOT_MERGE_TOL):
    """``curve`` refined to the flat knot vector ``target`` (see :func:`refined_onto`)."""
    Pw = refined_onto(curve.degree, curve.knots, homogeneous(curve), target, tol)
    return from_homogeneous(curve.degree, np.asarray(target, float), Pw, curve.is_rational)


def make_compatible(curves, degree=None, progress=None, max_poles=None):
    """Curves on ``[0, 1]`` with one degree and one knot vector -> list of curves.

    Each curve is clamped, mapped affinely onto ``[0, 1]``, raised to the largest degree
    (or ``degree`` if larger) and refined to the union of all knot vectors (each value
    with its largest multiplicity).  Shapes are unchanged (docs/methods.md#surface-compatibility).
    ``max_poles``: refuse (before refining) if the curves would hold more poles in all.
    """
    from nurbs_wb.core.progress import as_progress
    prog = as_progress(progress)
    curves = [rescaled(clamped(c)) for c in curves]
    p = max([c.degree for c in curves] + ([int(degree)] if degree is not None else []))
    out = []
    for k, c in enumerate(curves):
        out.append(elevate_degree(c, p - c.degree))
        prog.update(0.5 * (k + 1) / len(curves), "raising the degree")
    target = common_knots(out)
    n_common = len(target) - p - 1
    if max_poles is not None and n_common * len(out) > max_poles:
        raise InputError("made compatible, the %d curves would have %d poles each (%d in all, "
                         "more than the limit %d): use fewer curves or curves with fewer knots"
                         % (len(out), n_common, n_common * len(out), max_poles))
    result = []
    for k, c in enumerate(out):
        result.append(onto_knots(c, target))
        prog.update(0.5 + 0.5 * (k + 1) / len(out), "inserting knots")
    return result
