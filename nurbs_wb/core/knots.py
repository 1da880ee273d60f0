"""Knot vectors for global interpolation (thesis §2.6, (2.43)-(2.46)).

Every open knot vector is clamped on ``[0, 1]``.  ``N`` data parameters
``s_0 = 0 < ... < s_{N-1} = 1`` give ``n = N`` poles (unconstrained) or
``n = N + 2`` poles (constrained: one end-derivative row at each end, thesis (2.6)-(2.8)),
so ``n - p - 1`` interior knots are needed:

* ``uniform`` (2.43): ``i / (n - p)``.  May violate Schoenberg-Whitney (singular).
* ``averaged`` (2.44, Piegl & Tiller 9.8/9.22): means of ``p`` consecutive
  parameters.  There are ``N - p + 1`` such windows; the constrained case uses all
  of them, the unconstrained case drops the first and the last.
* ``natural`` (2.45)/(2.46), the thesis default: interior knots at data parameters.
  Cubic constrained: ``s_1 .. s_{N-2}`` (2.45); cubic unconstrained:
  ``s_2 .. s_{N-3}`` (2.46).  **Generalisation to degree p**
  (docs/methods.md#decision-natural-knots-degree, the classic "not-a-knot" family, identical to
  scipy's for unconstrained data):
  odd ``p`` drops ``h`` more parameters at each end (``h = (p-3)/2`` constrained,
  ``(p-1)/2`` unconstrained); even ``p`` uses the midpoints
  ``(s_j + s_{j+1})/2`` of the intervals ``j = h .. N-2-h`` (``h = (p-2)/2``
  constrained, ``p/2`` unconstrained).  Even degrees with knots *at* the data would
  be ill-conditioned (Park 2001), hence midpoints.

Closed curves use :func:`periodic_knots` (same natural rule, applied cyclically).
:func:`check_schoenberg_whitney` raises :class:`SingularSystemError` when a knot
choice makes the collocation matrix singular.
"""
import numpy as np

from nurbs_wb.core import methods as _methods
from nurbs_wb.errors import InputError, SingularSystemError

KNOT_METHODS = _methods.ids("knots", scope="curve")


def check_method(method):
    """Return the identifier of a knot method of interpolation or raise
    :class:`InputError` listing the valid ones (:func:`nurbs_wb.core.methods.get`)."""
    return _methods.get("knots", method, scope="curve").id


def n_poles(n_points, constrained):
    """Number of poles of an open interpolant of ``n_points`` points."""
    return n_points + 2 if constrained else n_points


def check_point_count(n_points, degree, constrained):
    """Raise :class:`InputError` unless ``n_points`` points can be interpolated with this
    degree (constrained: ``N >= max(2, p - 1)``, degree >= 2; unconstrained: ``N >= p + 1``)."""
    if int(degree) != degree or degree < 1:
        raise InputError("degree must be a positive integer (got %s)" % (degree,))
    if constrained and degree < 2:
        raise InputError("constrained interpolation (end derivatives) needs degree >= 2")
    need = max(2, degree - 1) if constrained else degree + 1
    if n_points < need:
        raise InputError("%s degree-%d interpolation needs at least %d points, got %d"
                         % ("constrained" if constrained else "unconstrained", degree,
                            need, n_points))


def _natural_drop(p, constrained):
    """``h`` of the natural rule: parameters (odd p) or midpoints (even p) dropped at
    each end beyond the cubic case (see the module docstring)."""
    if p % 2:
        return (p - 3) // 2 if constrained else (p - 1) // 2
    return (p - 2) // 2 if constrained else p // 2


def natural_interior_knots(params, degree, constrained):
    """Natural knots (2.45)/(2.46) and their degree-p generalisation (module docstring)."""
    s, p = np.asarray(params, dtype=float), int(degree)
    N, h = len(s), _natural_drop(p, constrained)
    if p % 2:
        return s[1 + h:N - 1 - h]
    mid = 0.5 * (s[1:] + s[:-1])
    return mid[h:N - 1 - h]


def averaged_interior_knots(params, degree, constrained):
    """Averaged knots (2.44), Piegl & Tiller (9.8): means of ``p`` consecutive parameters."""
    s, p = np.asarray(params, dtype=float), int(degree)
    c = np.concatenate([[0.0], np.cumsum(s)])
    means = (c[p:] - c[:-p]) / p          # N - p + 1 windows
    return means if constrained else means[1:-1]


def uniform_interior_knots(params, degree, constrained):
    """Uniform knots (2.43): ``i / (n - p)``."""
    count = n_poles(len(params), constrained) - int(degree) - 1
    return np.arange(1, count + 1) / (count + 1.0)


def interior_knots(params, degree, method="natural", constrained=True):
    """The ``n - p - 1`` interior knots of the knot rule ``method`` (its function in
    :mod:`nurbs_wb.core.methods`; see the module docstring for each rule)."""
    rec = _methods.get("knots", method, scope="curve")
    s = np.asarray(params, dtype=float)
    N, p = len(s), int(degree)
    check_point_count(N, p, constrained)
    out = rec.function(s, p, constrained)
    count = n_poles(N, constrained) - p - 1
    assert len(out) == count, (len(out), count)
    return out


def natural_spans(n_points, degree, constrained):
    """Knot-span index of every data parameter under natural knots (no search needed).

    Site ``s_k`` lies in span ``p + k - h`` (clipped to the first/last span), with
    the ``h`` of :func:`interior_knots` for both parities.
    """
    p = int(degree)
    h = _natural_drop(p, constrained)
    last = n_poles(n_points, constrained) - 1
    return np.minimum(np.maximum(p + np.arange(n_points) - h, p), last)


def make_knots(params, degree, method="natural", constrained=True):
    """Flat clamped knot vector on [0, 1] for interpolating at ``params``.

    ``params`` are the normalised data parameters (N values, 0 .. 1).  Raises
    :class:`SingularSystemError` if the knots violate Schoenberg-Whitney.
    """
    inner = interior_knots(params, degree, method, constrained)
    p = int(degree)
    knots = np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
    check_schoenberg_whitney(params, p, knots, constrained, method)
    return knots


def data_sites(params, constrained):
    """Sites of the collocation rows: ``s`` with ``s_0`` and ``s_{N-1}`` doubled if constrained."""
    s = np.asarray(params, dtype=float)
    if not constrained:
        return s
    return np.concatenate([s[:1], s, s[-1:]])


def check_schoenberg_whitney(params, degree, knots, constrained, method="given"):
    """Raise :class:`SingularSystemError` unless every basis function has its own site.

    The condition (de Boor): ``U[i] < t_i < U[i+p+1]`` for the sorted sites ``t``
    (end derivatives count as a repeated end site), with equality allowed at the
    clamped domain ends.
    """
    check_sites(data_sites(params, constrained), degree, knots, method)


def check_sites(sites, degree, knots, method="given"):
    """:func:`check_schoenberg_whitney` for any sorted list of row sites (a parameter
    repeated once per row at that point: its value row and its derivative rows)."""
    t = np.asarray(sites, dtype=float)
    U = np.asarray(knots, dtype=float)
    p = int(degree)
    n = len(U) - p - 1
    if len(t) != n:
        raise InputError("knot vector has %d knots; %d sites need %d"
                         % (len(U), len(t), len(t) + p + 1))
    a, b = U[p], U[n]
    lo, hi = U[:n], U[p + 1:p + 1 + n]
    ok = ((t > lo) | ((t == a) & (lo == a))) & ((t < hi) | ((t == b) & (hi == b)))
    if not np.all(ok):
        i = int(np.flatnonzero(~ok)[0])
        raise SingularSystemError(
            "%s knots make the interpolation matrix singular: basis function %d "
            "(support [%.6g, %.6g]) has no data parameter inside it "
            "(Schoenberg-Whitney); use natural or averaged knots"
            % (method, i, lo[i], hi[i]))


def periodic_knots(params, degree):
    """Flat unwrapped knot vector of a periodic interpolant (period 1).

    ``params``: the ``N + 1`` closed-curve parameters (``s_N = 1`` is the return
    to the first point).  Period knots ``k_0..k_N`` are the parameters themselves
    (odd degree) or the interval midpoints (even degree, then ``k_N = k_0 + 1``);
    they are extended by periodicity to ``N + 2p + 1`` values, so the curve has
    ``N + p`` poles whose last ``p`` repeat the first ``p`` (see
    :mod:`nurbs_wb.core.bspline`).  The domain is ``[k_0, k_0 + 1]``: ``[0, 1]`` for
    odd degree; for even degree it starts at ``s_1 / 2``, so the first point is
    reached at ``u = 1`` (equivalently ``u = 0`` by periodicity).
    """
    s = np.asarray(params, dtype=float)
    N, p = len(s) - 1, int(degree)
    if N < p + 1:
        raise InputError("a closed degree-%d curve needs at least %d distinct points, got %d"
                         % (p, p + 1, N))
    if p % 2:
        k = s
    else:
        k = 0.5 * (s[1:] + s[:-1])
        k = np.concatenate([k, [k[0] + 1.0]])
    return np.concatenate([k[N - p:N] - 1.0, k, k[1:p + 1] + 1.0])
