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

from nurbs_wb.errors import InputError


def find_span(degree, knots, u):
    """Knot span index ``i`` with ``U[i] <= u < U[i+1]`` for each ``u`` (array or scalar).

    The right end of the domain belongs to the last non-empty span, as in
    Piegl & Tiller A2.1.
    """
    knots = np.asarray(knots, dtype=float)
    n = len(knots) - degree - 2  # index of the last basis function
    u_arr = np.asarray(u, dtype=float)
    span = np.searchsorted(knots, u_arr, side="right") - 1
    span = np.minimum(np.maximum(span, degree), n)      # (np.clip is slow on small arrays)
    # At (or beyond) the right end of the domain use the last *non-empty* span: with a
    # repeated end knot inside the vector (unwrapped periodic curves) U[n] may equal U[n+1].
    end = knots[n + 1]
    last = int(np.searchsorted(knots, end, side="left")) - 1
    span = np.where(u_arr >= end, max(last, degree), span)
    return span if u_arr.ndim else int(span)


def basis_funs(span, u, degree, knots):
    """Non-zero basis functions ``N_{span-p..span, p}(u)``, shape ``(len(u), p+1)``."""
    return ders_basis_funs(span, u, degree, knots, 0)[:, 0, :]


def ders_basis_funs(span, u, degree, knots, nders):
    """Basis functions and derivatives up to ``nders`` (thesis (1.5)-(1.6)).

    Vectorised Piegl & Tiller A2.3. Returns an array of shape
    ``(len(u), nders + 1, p + 1)``; ``out[:, k, j]`` is the k-th derivative of
    ``N_{span-p+j, p}`` at ``u``.
    """
    with np.errstate(divide="ignore", invalid="ignore"):   # once: zero spans are guarded
        return _ders_basis_funs(span, u, degree, knots, nders)


def _ders_basis_funs(span, u, degree, knots, nders):
    knots = np.asarray(knots, dtype=float)
    u = np.atleast_1d(np.asarray(u, dtype=float))
    span = np.atleast_1d(np.asarray(span, dtype=int))
    npts = u.shape[0]
    p = degree
    ndu = np.zeros((npts, p + 1, p + 1))
    ndu[:, 0, 0] = 1.0
    left = np.zeros((npts, p + 1))
    right = np.zeros((npts, p + 1))
    for j in range(1, p + 1):
        left[:, j] = u - knots[span + 1 - j]
        right[:, j] = knots[span + j] - u
        saved = np.zeros(npts)
        for r in range(j):
            ndu[:, j, r] = right[:, r + 1] + left[:, j - r]
            denom = ndu[:, j, r]
            temp = np.where(denom != 0.0, ndu[:, r, j - 1] / denom, 0.0)
            ndu[:, r, j] = saved + right[:, r + 1] * temp
            saved = left[:, j - r] * temp
        ndu[:, j, j] = saved
    nd = min(nders, p)
    ders = np.zeros((npts, nders + 1, p + 1))
    ders[:, 0, :] = ndu[:, :, p]
    if nd == 0:
        return ders
    a = np.zeros((npts, 2, p + 1))
    for r in range(p + 1):
        s1, s2 = 0, 1
        a[:, 0, :] = 0.0
        a[:, 1, :] = 0.0
        a[:, 0, 0] = 1.0
        for k in range(1, nd + 1):
            d = np.zeros(npts)
            rk, pk = r - k, p - k
            if r >= k:
                a[:, s2, 0] = np.where(ndu[:, pk + 1, rk] != 0.0,
                                       a[:, s1, 0] / ndu[:, pk + 1, rk], 0.0)
                d = a[:, s2, 0] * ndu[:, rk, pk]
            j1 = 1 if rk >= -1 else -rk
            j2 = k - 1 if r - 1 <= pk else p - r
            for j in range(j1, j2 + 1):
                a[:, s2, j] = np.where(ndu[:, pk + 1, rk + j] != 0.0,
                                       (a[:, s1, j] - a[:, s1, j - 1])
                                       / ndu[:, pk + 1, rk + j], 0.0)
                d = d + a[:, s2, j] * ndu[:, rk + j, pk]
            if r <= pk:
                a[:, s2, k] = np.where(ndu[:, pk + 1, r] != 0.0,
                                       -a[:, s1, k - 1] / ndu[:, pk + 1, r], 0.0)
                d = d + a[:, s2, k] * ndu[:, r, pk]
            ders[:, k, r] = d
            s1, s2 = s2, s1
    fac = p
    for k in range(1, nd + 1):
        ders[:, k, :] *= fac
        fac *= (p - k)
    return ders


def basis_matrix_rows(degree, knots, u, nders=0):
    """Dense-free description of collocation rows: ``(span, ders)`` for each ``u``.

    ``ders[:, k, j]`` multiplies pole ``span - p + j``; used by the banded solvers.
    """
    span = find_span(degree, knots, np.atleast_1d(u))
    return span, ders_basis_funs(span, u, degree, knots, nders)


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

    def unique_knots(self):
        """Distinct knots in the domain with their multiplicities (OCC's form)."""
        a, b = self.domain
        k = self.knots
        vals, mults = [], []
        for x in k:
            if vals and abs(x - vals[-1]) <= 1e-14 * max(1.0, abs(x)):
                mults[-1] += 1
            else:
                vals.append(float(x))
                mults.append(1)
        return np.array(vals), np.array(mults)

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

    def derivatives(self, u, order=1):
        """Points and derivatives up to ``order``: array ``(len(u), order+1, 3)``.

        Rational curves use the quotient rule (Piegl & Tiller A4.2).
        """
        u = self._in_domain(np.atleast_1d(np.asarray(u, dtype=float)))
        p = self.degree
        span = find_span(p, self.knots, u)
        ders = ders_basis_funs(span, u, p, self.knots, order)
        idx = span[:, None] - p + np.arange(p + 1)[None, :]
        if self.weights is None:
            P = self.poles[idx]  # (N, p+1, 3)
            return np.einsum("nkj,njd->nkd", ders, P)
        w = self.weights[idx]
        Pw = self.poles[idx] * w[:, :, None]
        A = np.einsum("nkj,njd->nkd", ders, Pw)
        W = np.einsum("nkj,nj->nk", ders, w)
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
        d = self.derivatives(u, k)[:, k, :]
        return d[0] if scalar else d

    def curvature(self, u):
        """Unsigned curvature ``|C' x C''| / |C'|^3`` (thesis (4.8))."""
        scalar = np.ndim(u) == 0
        d = self.derivatives(u, 2)
        c1, c2 = d[:, 1, :], d[:, 2, :]
        num = np.linalg.norm(np.cross(c1, c2), axis=1)
        den = np.linalg.norm(c1, axis=1) ** 3
        with np.errstate(divide="ignore", invalid="ignore"):
            k = np.where(den > 0, num / den, 0.0)
        return float(k[0]) if scalar else k

    def signed_curvature(self, u, normal=(0.0, 0.0, 1.0)):
        """Curvature signed by the turning direction about ``normal`` (planar curves)."""
        d = self.derivatives(np.atleast_1d(u), 2)
        c1, c2 = d[:, 1, :], d[:, 2, :]
        num = np.cross(c1, c2) @ np.asarray(normal, dtype=float)
        den = np.linalg.norm(c1, axis=1) ** 3
        with np.errstate(divide="ignore", invalid="ignore"):
            k = np.where(den > 0, num / den, 0.0)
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
