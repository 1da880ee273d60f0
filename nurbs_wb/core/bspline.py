"""B-spline machinery: knot spans, basis functions and their derivatives, curves.

Conventions (used everywhere in ``nurbs_wb.core``):

* degree ``p`` plus a *flat* knot vector ``U`` of ``n + p + 1`` values for ``n``
  poles (thesis (1.2), Piegl & Tiller's convention);
* poles are an ``(n, 3)`` float array; weights (optional) an ``(n,)`` array;
* open curves use clamped knots (thesis (1.21)); a closed periodic curve is stored
  "unwrapped": ``n = n_unique + p`` poles whose last ``p`` repeat the first ``p``,
  uniformly extended knots, and ``periodic=True`` (the FreeCAD bridge turns that into
  an OCC periodic curve).

Every function is vectorised over the parameter values; the loops run over the
degree only (Cox-de Boor, thesis (1.2) and (1.5)-(1.6)).
"""
import math

import numpy as np

from nurbs_wb.core.basis import (basis_derivatives, basis_derivatives_by_order,  # noqa: F401
                                 find_span)
from nurbs_wb.core.scale import curvatures_from_derivatives
from nurbs_wb.deprecation import warn
from nurbs_wb.errors import InputError


def ders_basis_funs(span, u, degree, knots, nders):
    """Deprecated (old argument order): :func:`nurbs_wb.core.basis.basis_derivatives`."""
    warn("bspline.ders_basis_funs(span, u, degree, knots, nders) is deprecated; use "
         "basis.basis_derivatives(degree, knots, u, order, span=span)")
    return basis_derivatives(degree, knots, u, nders, span=span)[1]


def clamped_knots(degree, interior, start=0.0, end=1.0):
    """Flat clamped knot vector: ``p+1`` copies of each end around ``interior``."""
    interior = np.asarray(interior, dtype=float)
    return np.concatenate([np.full(degree + 1, start), interior, np.full(degree + 1, end)])


def validate_knots(degree, knots, n_poles):
    """Raise :class:`InputError` unless ``knots`` is a valid flat knot vector."""
    knots = np.asarray(knots, dtype=float)
    if degree < 1:
        raise InputError("degree must be at least 1 (got %s)" % degree)
    if knots.ndim != 1 or len(knots) != n_poles + degree + 1:
        raise InputError("a degree-%d curve with %d poles needs %d knots, got %d"
                         % (degree, n_poles, n_poles + degree + 1, len(knots)))
    if not np.all(np.isfinite(knots)):
        raise InputError("knot vector contains NaN or inf")
    if np.any(np.diff(knots) < 0):
        raise InputError("knot vector must be non-decreasing")
    if knots[n_poles] <= knots[degree]:
        raise InputError("knot vector has an empty domain")
    return knots


#: parameters evaluated at once (larger arrays are evaluated block by block)
EVALUATION_BLOCK = 8192


def _combine(ders, first, coefficients, orders=None):
    """``sum_j ders[k, j] * coefficients[first + j]``: ``(N, K, D)`` from basis derivatives
    ``(K, p+1, N)`` (:func:`~nurbs_wb.core.basis.basis_derivatives_by_order`) and ``(n, D)``
    coefficients, accumulated over ``j`` in order on contiguous parameter arrays (the
    values of ``einsum("nkj,njd->nkd")``); only the rows ``orders`` (default all) are
    combined, the others are zero."""
    cT = np.ascontiguousarray(np.asarray(coefficients, dtype=float).T)   # (D, n)
    out = np.zeros((ders.shape[0], cT.shape[0], ders.shape[2]))
    for k in (range(ders.shape[0]) if orders is None else orders):
        acc = ders[k, 0] * cT[:, first]
        for j in range(1, ders.shape[1]):
            acc += ders[k, j] * cT[:, first + j]
        out[k] = acc
    return np.ascontiguousarray(out.transpose(2, 0, 1))


class BSplineCurve:
    """A (possibly rational) B-spline curve: degree, flat knots, (n, 3) poles, weights.

    Evaluation is vectorised over parameter arrays.  ``periodic=True`` marks an
    unwrapped periodic curve (see the module docstring); evaluation is identical.
    """

    def __init__(self, degree, knots, poles, weights=None, periodic=False):
        poles = np.asarray(poles, dtype=float)
        if poles.ndim != 2:
            raise InputError("poles must be an (n, dim) array")
        if not np.all(np.isfinite(poles)):
            raise InputError("poles contain NaN or inf")
        if poles.shape[1] < 3:
            poles = np.hstack([poles, np.zeros((poles.shape[0], 3 - poles.shape[1]))])
        self.degree = int(degree)
        self.knots = validate_knots(self.degree, knots, poles.shape[0])
        self.poles = poles
        if weights is not None:
            weights = np.asarray(weights, dtype=float)
            if weights.shape != (poles.shape[0],):
                raise InputError("need one weight per pole")
            if np.any(weights <= 0) or not np.all(np.isfinite(weights)):
                raise InputError("weights must be finite and positive")
            if np.allclose(weights, 1.0):
                weights = None
        self.weights = weights
        self.periodic = bool(periodic)

    # -- basic properties -------------------------------------------------
    @property
    def n_poles(self):
        return self.poles.shape[0]

    @property
    def domain(self):
        """Parameter interval ``(U[p], U[n])``."""
        return float(self.knots[self.degree]), float(self.knots[self.n_poles])

    @property
    def is_rational(self):
        return self.weights is not None

    def span_parameters(self):
        """Distinct knots inside the domain (span boundaries), ascending."""
        a, b = self.domain
        k = np.unique(self.knots)
        return k[(k >= a) & (k <= b)]

    # -- evaluation -------------------------------------------------------
    def point_and_derivative(self, u):
        """``(points (N, 3), first derivatives (N, 3))`` at ``u`` in one basis evaluation."""
        d = self.derivatives(np.atleast_1d(u), 1)
        return d[:, 0, :], d[:, 1, :]

    def derivatives(self, u, order=1, orders=None):
        """Points and derivatives up to ``order``: array ``(len(u), order+1, 3)``
        (``orders``: compute only these rows of a non-rational curve, the others are 0).

        Rational curves use the quotient rule (Piegl & Tiller A4.2).
        """
        u = self._in_domain(np.atleast_1d(np.asarray(u, dtype=float)))
        if u.size > EVALUATION_BLOCK:       # in cache-sized blocks: the same values, faster
            return np.concatenate([self.derivatives(u[i:i + EVALUATION_BLOCK], order, orders)
                                   for i in range(0, u.size, EVALUATION_BLOCK)])
        p = self.degree
        span = find_span(p, self.knots, u)
        first, ders = basis_derivatives_by_order(p, self.knots, u, order, span=span)
        if self.weights is None:
            return _combine(ders, first, self.poles, orders)
        w = self.weights
        A = _combine(ders, first, self.poles * w[:, None])
        W = _combine(ders, first, w[:, None])[:, :, 0]
        out = np.zeros_like(A)
        for k in range(order + 1):
            v = A[:, k, :].copy()
            for i in range(1, k + 1):
                v -= math.comb(k, i) * W[:, i, None] * out[:, k - i, :]
            out[:, k, :] = v / W[:, 0, None]
        return out

    def _in_domain(self, u):
        """``u`` clamped to the domain within round-off; a value further out (or NaN) is an
        :class:`InputError` (a B-spline is not extrapolated)."""
        a, b = self.domain
        tol = 1e-9 * (b - a)
        if u.size and not (u.min() >= a - tol and u.max() <= b + tol):
            bad = u[~((u >= a - tol) & (u <= b + tol))][0]
            raise InputError("parameter %s is outside the curve's domain [%s, %s]"
                             % (float(bad), a, b))
        return np.minimum(np.maximum(u, a), b)

    def evaluate(self, u):
        """Points at ``u``: ``(len(u), 3)`` for an array, ``(3,)`` for a scalar."""
        scalar = np.ndim(u) == 0
        pts = self.derivatives(u, 0)[:, 0, :]
        return pts[0] if scalar else pts

    __call__ = evaluate

    def derivative(self, u, k=1):
        """k-th derivative vectors at ``u``."""
        scalar = np.ndim(u) == 0
        d = self.derivatives(u, k, orders=(k,))[:, k, :]
        return d[0] if scalar else d

    def curvature(self, u):
        """Unsigned curvature ``|C' x C''| / |C'|^3`` (thesis (4.8))."""
        scalar = np.ndim(u) == 0
        d = self.derivatives(u, 2)
        k = curvatures_from_derivatives(d[:, 1, :], d[:, 2, :])
        return float(k[0]) if scalar else k

    def signed_curvature(self, u, normal=(0.0, 0.0, 1.0)):
        """Curvature signed by the turning direction about ``normal`` (planar curves)."""
        d = self.derivatives(np.atleast_1d(u), 2)
        k = curvatures_from_derivatives(d[:, 1, :], d[:, 2, :], normal)
        return float(k[0]) if np.ndim(u) == 0 else k

    def arc_length(self, u0=None, u1=None, per_span_points=16):
        """Arc length between ``u0`` and ``u1`` by Gauss-Legendre quadrature per span."""
        a, b = self.domain
        u0 = a if u0 is None else float(u0)
        u1 = b if u1 is None else float(u1)
        if u1 < u0:
            return -self.arc_length(u1, u0, per_span_points)
        brk = self.span_parameters()
        brk = np.concatenate([[u0], brk[(brk > u0) & (brk < u1)], [u1]])
        x, w = np.polynomial.legendre.leggauss(per_span_points)
        lo, hi = brk[:-1], brk[1:]
        half = 0.5 * (hi - lo)
        uu = (0.5 * (hi + lo))[:, None] + half[:, None] * x[None, :]
        speed = np.linalg.norm(self.derivative(uu.ravel(), 1), axis=1).reshape(uu.shape)
        return float(np.sum(half[:, None] * w[None, :] * speed))

    def sample(self, n=200):
        """``n`` points at equally spaced parameters over the domain."""
        a, b = self.domain
        return self.evaluate(np.linspace(a, b, n))

    def reversed(self):
        """The same curve traversed backwards on the same domain."""
        a, b = self.domain
        knots = (a + b) - self.knots[::-1]
        w = None if self.weights is None else self.weights[::-1]
        return BSplineCurve(self.degree, knots, self.poles[::-1], w, self.periodic)

    def __repr__(self):
        return ("BSplineCurve(degree=%d, n_poles=%d, domain=%r%s)"
                % (self.degree, self.n_poles, self.domain,
                   ", rational" if self.is_rational else ""))
