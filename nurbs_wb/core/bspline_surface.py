"""Tensor-product B-spline surfaces (thesis (1.13)-(1.19)).

``S(u, v) = sum_i sum_j N_{i,p}(u) N_{j,q}(v) P_{ij}`` with flat clamped knot
vectors ``knots_u`` (``nu + p + 1`` values) and ``knots_v`` (``nv + q + 1``),
poles ``(nu, nv, 3)`` and optional weights ``(nu, nv)`` (rational case uses the
quotient rule, Piegl & Tiller A4.4).  Every method is vectorised over the
parameter values; loops run over the derivative orders only.
"""
import math

import numpy as np

from nurbs_wb.core.basis import basis_derivatives, find_span
from nurbs_wb.core.basis import basis_matrix as dense_basis
from nurbs_wb.core.bspline import validate_knots
from nurbs_wb.deprecation import warn
from nurbs_wb.errors import InputError


def basis_matrix(degree, knots, n_poles, u, order=0):
    """Deprecated (old argument order): :func:`nurbs_wb.core.basis.basis_matrix`."""
    warn("bspline_surface.basis_matrix(degree, knots, n_poles, u, order) is deprecated; use "
         "basis.basis_matrix(degree, knots, u, order)")
    return dense_basis(degree, knots, u, order)


class BSplineSurface:
    """A (possibly rational) tensor-product B-spline surface.

    Attributes: ``degree_u``, ``degree_v``, ``knots_u``, ``knots_v``, ``poles``
    ``(nu, nv, 3)``, ``weights`` (``None`` when non-rational).
    """

    def __init__(self, degree_u, degree_v, knots_u, knots_v, poles, weights=None):
        poles = np.asarray(poles, dtype=float)
        if poles.ndim != 3 or poles.shape[2] not in (2, 3):
            raise InputError("surface poles must be an (nu, nv, 3) array, got shape %r"
                             % (poles.shape,))
        if poles.shape[2] == 2:
            poles = np.concatenate([poles, np.zeros(poles.shape[:2] + (1,))], axis=2)
        self.degree_u = int(degree_u)
        self.degree_v = int(degree_v)
        self.knots_u = validate_knots(self.degree_u, knots_u, poles.shape[0])
        self.knots_v = validate_knots(self.degree_v, knots_v, poles.shape[1])
        self.poles = poles
        if weights is not None:
            weights = np.asarray(weights, dtype=float)
            if weights.shape != poles.shape[:2]:
                raise InputError("need one weight per pole: weights shape %r, poles %r"
                                 % (weights.shape, poles.shape[:2]))
            if np.any(weights <= 0) or not np.all(np.isfinite(weights)):
                raise InputError("weights must be finite and positive")
            if np.allclose(weights, 1.0):
                weights = None
        self.weights = weights

    # -- properties -------------------------------------------------------
    @property
    def n_poles(self):
        """``(nu, nv)``."""
        return self.poles.shape[:2]

    @property
    def domain(self):
        """``((u0, u1), (v0, v1))``."""
        nu, nv = self.n_poles
        return ((float(self.knots_u[self.degree_u]), float(self.knots_u[nu])),
                (float(self.knots_v[self.degree_v]), float(self.knots_v[nv])))

    @property
    def is_rational(self):
        return self.weights is not None

    def span_parameters(self):
        """Distinct knots (sub-patch boundaries) in u and in v."""
        (a, b), (c, d) = self.domain
        ku, kv = np.unique(self.knots_u), np.unique(self.knots_v)
        return ku[(ku >= a) & (ku <= b)], kv[(kv >= c) & (kv <= d)]

    # -- evaluation -------------------------------------------------------
    def derivatives(self, u, v, order=2):
        """All partials up to total order ``order`` at the points ``(u, v)``.

        ``u`` and ``v`` broadcast together; returns ``(N, order+1, order+1, 3)``
        with ``[:, k, l]`` = d^(k+l) S / du^k dv^l (thesis (1.14)-(1.19)), so
        S = ``[:,0,0]``, S_u = ``[:,1,0]``, S_v = ``[:,0,1]``, S_uu = ``[:,2,0]``,
        S_uv = ``[:,1,1]`` (the twist), S_vv = ``[:,0,2]``.  Entries with
        ``k + l > order`` are computed too (they are exact partials).
        """
        u, v = np.broadcast_arrays(np.asarray(u, dtype=float), np.asarray(v, dtype=float))
        u, v = u.ravel(), v.ravel()
        p, q = self.degree_u, self.degree_v
        su = find_span(p, self.knots_u, u)
        sv = find_span(q, self.knots_v, v)
        du = basis_derivatives(p, self.knots_u, u, order, span=su)[1]  # (N, K, p+1)
        dv = basis_derivatives(q, self.knots_v, v, order, span=sv)[1]  # (N, L, q+1)
        iu = su[:, None] - p + np.arange(p + 1)[None, :]
        iv = sv[:, None] - q + np.arange(q + 1)[None, :]
        P = self.poles[iu[:, :, None], iv[:, None, :]]  # (N, p+1, q+1, 3)
        if self.weights is None:
            return np.einsum("nki,nlj,nijd->nkld", du, dv, P)
        w = self.weights[iu[:, :, None], iv[:, None, :]]
        A = np.einsum("nki,nlj,nijd->nkld", du, dv, P * w[..., None])
        W = np.einsum("nki,nlj,nij->nkl", du, dv, w)
        out = np.zeros_like(A)
        for k in range(order + 1):
            for l in range(order + 1):
                val = A[:, k, l, :].copy()
                for j in range(1, l + 1):
                    val -= math.comb(l, j) * W[:, 0, j, None] * out[:, k, l - j, :]
                for i in range(1, k + 1):
                    val -= math.comb(k, i) * W[:, i, 0, None] * out[:, k - i, l, :]
                    v2 = np.zeros_like(val)
                    for j in range(1, l + 1):
                        v2 += math.comb(l, j) * W[:, i, j, None] * out[:, k - i, l - j, :]
                    val -= math.comb(k, i) * v2
                out[:, k, l, :] = val / W[:, 0, 0, None]
        return out

    def _shaped(self, arr, u, v):
        shape = np.broadcast(np.asarray(u), np.asarray(v)).shape
        return arr.reshape(shape + arr.shape[1:])

    def evaluate(self, u, v):
        """Points ``S(u, v)``; shape ``broadcast(u, v).shape + (3,)``."""
        return self._shaped(self.derivatives(u, v, 0)[:, 0, 0, :], u, v)

    __call__ = evaluate

    def partial(self, u, v, k, l):
        """The partial derivative d^(k+l) S / du^k dv^l at ``(u, v)``."""
        return self._shaped(self.derivatives(u, v, max(k, l))[:, k, l, :], u, v)

    def twist(self, u, v):
        """Twist vector ``S_uv`` (thesis (1.19))."""
        return self.partial(u, v, 1, 1)

    def evaluate_grid(self, us, vs):
        """Points on the tensor grid ``us x vs``: ``(len(us), len(vs), 3)``.

        Uses the dense basis matrices ``[M] P [N]`` (thesis (2.9)), which is
        much faster than point-wise evaluation for large grids.
        """
        if self.weights is not None:
            uu, vv = np.meshgrid(us, vs, indexing="ij")
            return self.evaluate(uu, vv)
        nu, nv = self.n_poles
        bu = dense_basis(self.degree_u, self.knots_u, us)[0]
        bv = dense_basis(self.degree_v, self.knots_v, vs)[0]
        tmp = bu @ self.poles.reshape(nu, -1)  # (Nu, nv*3)
        tmp = tmp.reshape(len(bu), nv, 3)
        return np.einsum("bj,ajd->abd", bv, tmp)

    def normal(self, u, v):
        """Unit normal ``S_u x S_v / |S_u x S_v|`` (zero where degenerate)."""
        d = self.derivatives(u, v, 1)
        n = np.cross(d[:, 1, 0], d[:, 0, 1])
        ln = np.linalg.norm(n, axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            n = np.where(ln[:, None] > 0, n / ln[:, None], 0.0)
        return self._shaped(n, u, v)

    def fundamental_forms(self, u, v):
        """``(E, F, G, L, M, N)`` arrays of the first and second fundamental forms."""
        d = self.derivatives(u, v, 2)
        su, sv = d[:, 1, 0], d[:, 0, 1]
        n = np.cross(su, sv)
        ln = np.linalg.norm(n, axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            n = np.where(ln[:, None] > 0, n / ln[:, None], 0.0)
        E = np.einsum("nd,nd->n", su, su)
        F = np.einsum("nd,nd->n", su, sv)
        G = np.einsum("nd,nd->n", sv, sv)
        L = np.einsum("nd,nd->n", d[:, 2, 0], n)
        M = np.einsum("nd,nd->n", d[:, 1, 1], n)
        N = np.einsum("nd,nd->n", d[:, 0, 2], n)
        return E, F, G, L, M, N

    def normal_curvature(self, u, v, direction):
        """Normal curvature in the parametric direction ``direction = (du, dv)``.

        ``k_n = (L du^2 + 2 M du dv + N dv^2) / (E du^2 + 2 F du dv + G dv^2)``;
        ``direction`` is a pair (broadcast against the points) or ``(N, 2)``.
        """
        E, F, G, L, M, N = self.fundamental_forms(u, v)
        direction = np.asarray(direction, dtype=float)
        a = direction[..., 0].ravel() if direction.ndim > 1 else direction[0]
        b = direction[..., 1].ravel() if direction.ndim > 1 else direction[1]
        num = L * a * a + 2 * M * a * b + N * b * b
        den = E * a * a + 2 * F * a * b + G * b * b
        with np.errstate(divide="ignore", invalid="ignore"):
            k = np.where(den > 0, num / den, 0.0)
        return self._shaped(k, u, v)

    def gaussian_curvature(self, u, v):
        """Gaussian curvature ``(LN - M^2) / (EG - F^2)``."""
        E, F, G, L, M, N = self.fundamental_forms(u, v)
        den = E * G - F * F
        with np.errstate(divide="ignore", invalid="ignore"):
            k = np.where(den > 0, (L * N - M * M) / den, 0.0)
        return self._shaped(k, u, v)

    def iso_curve(self, direction, value):
        """The iso-parametric ``BSplineCurve`` at ``u = value`` ("u") or ``v = value`` ("v")."""
        from nurbs_wb.core.bspline import BSplineCurve
        nu, nv = self.n_poles
        if self.weights is not None:
            raise InputError("iso_curve supports non-rational surfaces only")
        if direction == "u":
            b = dense_basis(self.degree_u, self.knots_u, [value])[0, 0]
            return BSplineCurve(self.degree_v, self.knots_v, np.einsum("i,ijd->jd", b, self.poles))
        b = dense_basis(self.degree_v, self.knots_v, [value])[0, 0]
        return BSplineCurve(self.degree_u, self.knots_u, np.einsum("j,ijd->id", b, self.poles))

    def __repr__(self):
        return ("BSplineSurface(degree=(%d, %d), n_poles=%r, domain=%r%s)"
                % (self.degree_u, self.degree_v, self.n_poles, self.domain,
                   ", rational" if self.is_rational else ""))
