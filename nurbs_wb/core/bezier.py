"""Bézier curves and tensor-product Bézier surfaces (pure numpy).

Curves (the course report, docs/methods.md#bezier; Piegl & Tiller ch. 1):

* Bernstein form ``C(t) = sum_i P_i B_{n,i}(t)``, ``B_{n,i} = C(n,i) t^i (1-t)^(n-i)``
  (:func:`bernstein`, :func:`bezier_eval`);
* de Casteljau's repeated linear interpolation with the intermediate polygons
  (:func:`de_casteljau`), subdivision at ``t`` (:func:`bezier_split`), degree
  elevation (:func:`bezier_elevate`), hodographs and derivatives;
* rational Bézier curves ``sum w_i P_i B_i / sum w_i B_i`` (:func:`rational_bezier_eval`);
  weights may be zero (the degenerate "line" conic), not all zero.

Surfaces (the course report's Bézier surfaces): ``Q(u,v) = sum_i sum_j B_i(u) B_j(v) P_ij`` for
a net of shape ``(m+1, n+1, 3)``; first index along ``u``.  Evaluation, partial derivatives,
normals (including collapsed edges such as the teapot's lid and bottom), boundary curves,
subdivision, degree elevation, the bicubic matrix form ``Q = U M P M^T V^T``, and rational
surfaces.

Everything is vectorised over the parameter values; loops run over the degree only.
Points may be 2-D or 3-D (any trailing dimension).
"""
import math

import numpy as np

from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import InputError

# -- helpers -------------------------------------------------------------------------


def _poles(poles, what="control points", min_count=1):
    p = np.asarray(poles, dtype=float)
    if p.ndim == 1:
        p = p[:, None]
    if p.ndim != 2 or p.shape[0] < min_count:
        raise InputError("%s must be an (n, dim) array with at least %d rows"
                         % (what, min_count))
    if not np.all(np.isfinite(p)):
        raise InputError("%s contain NaN or inf" % what)
    return p


def _net(net):
    a = np.asarray(net, dtype=float)
    if a.ndim != 3 or a.shape[0] < 2 or a.shape[1] < 2:
        raise InputError("a Bézier control net must have shape (m+1, n+1, dim) with "
                         "m, n >= 1, got %r" % (a.shape,))
    if not np.all(np.isfinite(a)):
        raise InputError("the control net contains NaN or inf")
    return a


# -- Bernstein polynomials --------------------------------------------------------------


def bernstein(n, i, t):
    """``B_{n,i}(t) = C(n,i) t^i (1-t)^(n-i)`` (Bernstein form), vectorised over ``t``."""
    t = np.asarray(t, dtype=float)
    if i < 0 or i > n:
        return np.zeros_like(t)
    return math.comb(n, i) * t ** i * (1.0 - t) ** (n - i)


def bernstein_all(n, t):
    """All ``n+1`` Bernstein polynomials of degree ``n``: shape ``t.shape + (n+1,)``.

    Uses explicit powers (``0**0 = 1``); accurate to a few ulps for the degrees used in
    modelling (the report goes up to 17).
    """
    t = np.asarray(t, dtype=float)
    i = np.arange(n + 1)
    c = np.array([math.comb(n, k) for k in i], dtype=float)
    tt = t[..., None]
    return c * tt ** i * (1.0 - tt) ** (n - i)


def bernstein_derivatives(n, t, order):
    """Derivatives of all Bernstein polynomials: shape ``t.shape + (order+1, n+1)``.

    ``d/dt B_{n,i} = n (B_{n-1,i-1} - B_{n-1,i})`` applied recursively.
    """
    t = np.asarray(t, dtype=float)
    out = np.zeros(t.shape + (order + 1, n + 1))
    for k in range(min(order, n) + 1):
        b = bernstein_all(n - k, t)  # (..., n-k+1)
        # k-th derivative coefficients: n!/(n-k)! * sum_j (-1)^(k-j) C(k,j) B_{n-k, i-j}
        fac = math.perm(n, k)
        acc = np.zeros(t.shape + (n + 1,))
        for j in range(k + 1):
            acc[..., j:j + n - k + 1] += (-1) ** (k - j) * math.comb(k, j) * b
        out[..., k, :] = fac * acc
    return out


# -- curves ---------------------------------------------------------------------------


def bezier_eval(poles, t):
    """Bézier curve points by the Bernstein form: ``(len(t), dim)`` or ``(dim,)`` for scalar t."""
    P = _poles(poles)
    B = bernstein_all(P.shape[0] - 1, t)
    return B @ P


def de_casteljau(poles, t):
    """De Casteljau evaluation with the intermediate polygons.

    Returns ``(point, levels)``: ``levels[k]`` is the polygon after ``k`` rounds of linear
    interpolation (``levels[0]`` the control polygon, ``levels[n]`` the single point).
    For a scalar ``t`` the point is ``(dim,)`` and ``levels[k]`` is ``(n+1-k, dim)``; for an
    array of ``N`` parameters they gain a leading axis ``N``.
    """
    P = _poles(poles)
    t_arr = np.asarray(t, dtype=float)
    scalar = t_arr.ndim == 0
    tt = np.atleast_1d(t_arr)[:, None, None]
    cur = np.broadcast_to(P, (tt.shape[0],) + P.shape).copy()
    levels = [cur]
    for _ in range(P.shape[0] - 1):
        cur = (1.0 - tt) * cur[:, :-1, :] + tt * cur[:, 1:, :]
        levels.append(cur)
    if scalar:
        levels = [lv[0] for lv in levels]
        return levels[-1][0], levels
    return levels[-1][:, 0, :], levels


def bezier_split(poles, t=0.5):
    """Subdivide at ``t``: ``(left, right)`` control polygons (de Casteljau triangle edges).

    ``left`` reproduces the curve on ``[0, t]`` and ``right`` on ``[t, 1]``, each
    reparameterised to ``[0, 1]``.
    """
    t = float(t)
    if not 0.0 <= t <= 1.0:
        raise InputError("subdivision parameter t must lie in [0, 1] (got %g)" % t)
    _, levels = de_casteljau(poles, t)
    left = np.array([lv[0] for lv in levels])
    right = np.array([lv[-1] for lv in reversed(levels)])
    return left, right


def bezier_elevate(poles, times=1):
    """Degree elevation by ``times``: ``Q_i = i/(n+1) P_{i-1} + (1 - i/(n+1)) P_i``.

    The curve is unchanged; the polygon gains one point per elevation.
    """
    P = _poles(poles)
    for _ in range(int(times)):
        n = P.shape[0] - 1
        a = (np.arange(1, n + 1) / (n + 1.0))[:, None]
        inner = a * P[:-1] + (1.0 - a) * P[1:]
        P = np.vstack([P[:1], inner, P[-1:]])
    return P


def bezier_hodograph(poles, k=1):
    """Control points of the k-th derivative curve: ``n (P_{i+1} - P_i)`` applied k times."""
    P = _poles(poles)
    for _ in range(int(k)):
        n = P.shape[0] - 1
        if n == 0:
            return np.zeros((1, P.shape[1]))
        P = n * np.diff(P, axis=0)
    return P


def bezier_derivatives(poles, t, order=1):
    """Point and derivatives up to ``order``: ``(len(t), order+1, dim)`` (``(order+1, dim)`` scalar)."""
    P = _poles(poles)
    D = bernstein_derivatives(P.shape[0] - 1, t, order)
    return D @ P


def rational_bezier_eval(poles, weights, t):
    """Rational Bézier curve ``sum w_i P_i B_i(t) / sum w_i B_i(t)``.

    Weights must be finite and non-negative, with the end weights positive (a zero
    inner weight gives the degenerate conic, the straight line).
    """
    return rational_bezier_derivatives(poles, weights, t, 0)[..., 0, :]


def rational_bezier_derivatives(poles, weights, t, order=1):
    """Rational Bézier point and derivatives (quotient rule, Piegl & Tiller (4.8))."""
    P = _poles(poles)
    w = _check_weights(weights, P.shape[0])
    D = bernstein_derivatives(P.shape[0] - 1, t, order)  # (..., k, n+1)
    A = D @ (P * w[:, None])
    W = D @ w
    out = np.zeros_like(A)
    for k in range(order + 1):
        v = A[..., k, :].copy()
        for i in range(1, k + 1):
            v -= math.comb(k, i) * W[..., i, None] * out[..., k - i, :]
        out[..., k, :] = v / W[..., 0, None]
    return out


def _check_weights(weights, n):
    w = np.asarray(weights, dtype=float).ravel()
    if w.shape != (n,):
        raise InputError("need one weight per control point (%d), got %d" % (n, w.size))
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise InputError("weights must be finite and non-negative")
    if w[0] <= 0 or w[-1] <= 0:
        raise InputError("the end weights must be positive")
    return w


def de_boor(degree, knots, poles, u, weights=None):
    """De Boor's construction, the B-spline analogue of :func:`de_casteljau`.

    For ``u`` in the span ``[U_k, U_{k+1})`` the ``p + 1`` poles ``d_{k-p} .. d_k`` are
    blended ``p`` times, ``d_i^r = (1 - a) d_{i-1}^{r-1} + a d_i^{r-1}`` with
    ``a = (u - U_i) / (U_{i+p+1-r} - U_i)`` (de Boor 1972; Piegl & Tiller §5.2, ch. 3 exercise).
    Rational curves are blended in homogeneous coordinates and every level is projected.
    Returns ``(point, levels)`` like :func:`de_casteljau` (``levels[0]`` = the active poles).
    """
    from nurbs_wb.core.bspline import find_span
    P = _poles(poles)
    U = np.asarray(knots, dtype=float)
    p = int(degree)
    if len(U) != P.shape[0] + p + 1:
        raise InputError("need %d knots for %d poles of degree %d"
                         % (P.shape[0] + p + 1, P.shape[0], p))
    u = float(u)
    if not U[p] <= u <= U[P.shape[0]]:
        raise InputError("u = %g lies outside the domain [%g, %g]" % (u, U[p], U[P.shape[0]]))
    w = np.ones(P.shape[0]) if weights is None else np.asarray(weights, dtype=float)
    k = find_span(p, U, u)
    H = np.hstack([P[k - p:k + 1] * w[k - p:k + 1, None], w[k - p:k + 1, None]])
    levels = [H[:, :-1] / H[:, -1:]]
    for r in range(1, p + 1):
        i = np.arange(k - p + r, k + 1)
        den = U[i + p + 1 - r] - U[i]
        a = np.where(den > 0, (u - U[i]) / np.where(den > 0, den, 1.0), 0.0)[:, None]
        H = (1.0 - a) * H[:-1] + a * H[1:]
        levels.append(H[:, :-1] / H[:, -1:])
    return levels[-1][0], levels


def bezier_to_bspline(poles, weights=None):
    """The Bézier curve as a core ``BSplineCurve`` (knots ``0^(n+1) 1^(n+1)``)."""
    from nurbs_wb.core.bspline import BSplineCurve
    P = _poles(poles, min_count=2)
    n = P.shape[0] - 1
    knots = np.concatenate([np.zeros(n + 1), np.ones(n + 1)])
    return BSplineCurve(n, knots, P, weights)


def bezier_matrix(n):
    """Power-basis matrix ``M`` with ``C(t) = [t^n ... t 1] M P``.

    For ``n = 3`` this is the cubic Bézier matrix
    ``[[-1,3,-3,1],[3,-6,3,0],[-3,3,0,0],[1,0,0,0]]``.
    """
    M = np.zeros((n + 1, n + 1))
    for i in range(n + 1):          # Bernstein index
        for k in range(i, n + 1):   # power t^k
            M[n - k, i] = math.comb(n, i) * math.comb(n - i, k - i) * (-1) ** (k - i)
    return M


CUBIC_BEZIER_MATRIX = bezier_matrix(3)


# -- surfaces -------------------------------------------------------------------------


def _uv(u, v):
    u = np.asarray(u, dtype=float)
    v = np.asarray(v, dtype=float)
    return np.broadcast_arrays(u, v)


def bezier_surface_eval(net, u, v):
    """Points ``Q(u, v)`` of a tensor-product Bézier surface; shape ``broadcast(u,v).shape + (dim,)``."""
    P = _net(net)
    u, v = _uv(u, v)
    Bu = bernstein_all(P.shape[0] - 1, u)
    Bv = bernstein_all(P.shape[1] - 1, v)
    return np.einsum("...i,ijd,...j->...d", Bu, P, Bv)


def bezier_surface_grid(net, u, v):
    """Points on the grid ``u x v``: shape ``(len(u), len(v), dim)``."""
    P = _net(net)
    Bu = bernstein_all(P.shape[0] - 1, np.atleast_1d(u))
    Bv = bernstein_all(P.shape[1] - 1, np.atleast_1d(v))
    return np.einsum("ai,ijd,bj->abd", Bu, P, Bv)


def bezier_surface_derivative_array(net, u, v, order=1):
    """All mixed partials: ``D[..., k, l, :] = d^(k+l) Q / du^k dv^l`` for ``k + l <= order``.

    Shape ``broadcast(u,v).shape + (order+1, order+1, dim)``; entries with ``k + l > order``
    are computed too (they are cheap) but not needed.
    """
    P = _net(net)
    u, v = _uv(u, v)
    Du = bernstein_derivatives(P.shape[0] - 1, u, order)  # (..., K, m+1)
    Dv = bernstein_derivatives(P.shape[1] - 1, v, order)  # (..., L, n+1)
    return np.einsum("...ki,ijd,...lj->...kld", Du, P, Dv)


def bezier_surface_derivatives(net, u, v, order=1):
    """Point and partial derivatives as a tuple ordered by total order.

    ``order=1`` -> ``(S, S_u, S_v)``; ``order=2`` -> ``(S, S_u, S_v, S_uu, S_uv, S_vv)``;
    in general all ``d^(k+l)/du^k dv^l`` with ``k + l <= order``, total order ascending,
    ``k`` descending.  Each has shape ``broadcast(u,v).shape + (dim,)``.
    """
    D = bezier_surface_derivative_array(net, u, v, order)
    out = []
    for total in range(order + 1):
        for k in range(total, -1, -1):
            out.append(D[..., k, total - k, :])
    return tuple(out)


def bezier_surface_normal(net, u, v, unit=True, tol=1e-12):
    """Surface normal ``S_u x S_v``, with the limit normal on collapsed edges.

    Where ``S_u x S_v`` vanishes (a degenerate edge like the teapot's lid apex) the
    normal is the limit ``S_u x S_uv`` (if ``S_v = 0``) or ``S_uv x S_v`` (if ``S_u = 0``),
    and failing that the normal at a point nudged towards the patch centre.
    """
    P = _net(net)
    u, v = _uv(u, v)
    S, Su, Sv, Suu, Suv, Svv = bezier_surface_derivatives(P, u, v, 2)
    n = np.cross(Su, Sv)
    scale = float(np.max(column_ranges(P.reshape(-1, P.shape[2])))) or 1.0
    small = np.linalg.norm(n, axis=-1) <= tol * scale ** 2
    if np.any(small):
        su_small = np.linalg.norm(Su, axis=-1) <= tol * scale
        alt = np.where(su_small[..., None], np.cross(Suv, Sv), np.cross(Su, Suv))
        n = np.where(small[..., None], alt, n)
        still = np.linalg.norm(n, axis=-1) <= tol * scale ** 2
        if np.any(still):
            h = 1e-7
            un = np.where(still, u + h * np.sign(0.5 - u + 1e-300), u)
            vn = np.where(still, v + h * np.sign(0.5 - v + 1e-300), v)
            _, su2, sv2 = bezier_surface_derivatives(P, un, vn, 1)
            n = np.where(still[..., None], np.cross(su2, sv2), n)
    if unit:
        length = np.linalg.norm(n, axis=-1, keepdims=True)
        with np.errstate(divide="ignore", invalid="ignore"):
            n = np.where(length > 0, n / length, 0.0)
    return n


EDGES = ("u0", "u1", "v0", "v1")


def bezier_surface_boundary(net, edge):
    """Control points of a boundary curve.

    ``"u0"``: ``Q(0, v)`` = ``net[0, :]``; ``"u1"``: ``Q(1, v)`` = ``net[-1, :]``;
    ``"v0"``: ``Q(u, 0)`` = ``net[:, 0]``; ``"v1"``: ``Q(u, 1)`` = ``net[:, -1]``.
    Each runs in increasing ``v`` (u-edges) or ``u`` (v-edges).
    """
    P = _net(net)
    if edge == "u0":
        return P[0, :, :].copy()
    if edge == "u1":
        return P[-1, :, :].copy()
    if edge == "v0":
        return P[:, 0, :].copy()
    if edge == "v1":
        return P[:, -1, :].copy()
    raise InputError("edge must be one of %s (got %r)" % (", ".join(EDGES), edge))


def bezier_surface_boundaries(net):
    """All four boundary control polygons as a dict keyed by :data:`EDGES`."""
    return {e: bezier_surface_boundary(net, e) for e in EDGES}


def bezier_surface_split(net, t=0.5, direction="u"):
    """Split the surface at ``u = t`` (``direction="u"``) or ``v = t``: two nets."""
    P = _net(net)
    t = float(t)
    if not 0.0 <= t <= 1.0:
        raise InputError("subdivision parameter t must lie in [0, 1] (got %g)" % t)
    if direction not in ("u", "v"):
        raise InputError("direction must be 'u' or 'v'")
    A = P if direction == "u" else P.transpose(1, 0, 2)
    m, n, d = A.shape
    # Split every column curve at once: treat (n*d) as the point dimension.
    flat = A.reshape(m, n * d)
    left, right = bezier_split(flat, t)
    left, right = left.reshape(m, n, d), right.reshape(m, n, d)
    if direction == "v":
        left, right = left.transpose(1, 0, 2), right.transpose(1, 0, 2)
    return left, right


def bezier_surface_split4(net, u=0.5, v=0.5):
    """Split at ``(u, v)`` into four nets ``[[Q00, Q01], [Q10, Q11]]`` (first index u)."""
    a, b = bezier_surface_split(net, u, "u")
    a0, a1 = bezier_surface_split(a, v, "v")
    b0, b1 = bezier_surface_split(b, v, "v")
    return [[a0, a1], [b0, b1]]


def bezier_surface_elevate(net, du=1, dv=1):
    """Raise the degree by ``du`` in ``u`` and ``dv`` in ``v``; the surface is unchanged."""
    P = _net(net)
    m, n, d = P.shape
    if du:
        P = bezier_elevate(P.reshape(m, n * d), du).reshape(-1, n, d)
    m = P.shape[0]
    if dv:
        T = P.transpose(1, 0, 2).reshape(n, m * d)
        P = bezier_elevate(T, dv).reshape(-1, m, d).transpose(1, 0, 2)
    return np.ascontiguousarray(P)


def bicubic_matrix_eval(net, u, v):
    """Bicubic patch in matrix form ``Q(u,v) = U M P M^T V^T`` (the course report's matrix form).

    ``U = [u^3 u^2 u 1]``, ``V = [v^3 v^2 v 1]``, ``M`` = :data:`CUBIC_BEZIER_MATRIX`, one
    product per coordinate; vectorised over broadcast ``u, v``.
    """
    P = _net(net)
    if P.shape[:2] != (4, 4):
        raise InputError("the matrix form needs a 4x4 (bicubic) net, got %r" % (P.shape[:2],))
    u, v = _uv(u, v)
    U = np.stack([u ** 3, u ** 2, u, np.ones_like(u)], axis=-1)
    V = np.stack([v ** 3, v ** 2, v, np.ones_like(v)], axis=-1)
    M = CUBIC_BEZIER_MATRIX
    G = np.einsum("ai,ijd,bj->abd", M, P, M)  # M P M^T per coordinate
    return np.einsum("...a,abd,...b->...d", U, G, V)


def rational_bezier_surface_eval(net, weights, u, v):
    """Rational tensor-product Bézier surface ``sum w_ij P_ij B_i B_j / sum w_ij B_i B_j``."""
    P = _net(net)
    w = np.asarray(weights, dtype=float)
    if w.shape != P.shape[:2]:
        raise InputError("weights must have shape %r, got %r" % (P.shape[:2], w.shape))
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise InputError("weights must be finite and non-negative")
    u, v = _uv(u, v)
    Bu = bernstein_all(P.shape[0] - 1, u)
    Bv = bernstein_all(P.shape[1] - 1, v)
    num = np.einsum("...i,ijd,...j->...d", Bu, P * w[..., None], Bv)
    den = np.einsum("...i,ij,...j->...", Bu, w, Bv)
    return num / den[..., None]
