"""B-spline basis functions: the one module that evaluates them (thesis (1.2), (1.5)-(1.6)).

One argument order everywhere: ``(degree, knots, u, ...)``; ``knots`` flat (``n + p + 1``
values for ``n`` basis functions), ``u`` any array of parameters.  Every routine returns
the index of the first non-zero basis function of each ``u`` and the ``p + 1`` values:

* :func:`find_span` - the knot span of each ``u`` (Piegl & Tiller A2.1);
* :func:`basis_functions` - ``N_{i,p}(u)`` by a lean Cox-de Boor on ``(p+1, n)`` arrays
  (the fast path of the interpolation systems), with :func:`basis_functions_reference`
  (the textbook triangle, one parameter at a time) beside it;
* :func:`basis_values_and_slopes` - values and first derivatives by the lean recursion;
* :func:`basis_derivatives` - values and derivatives up to an order (Piegl & Tiller A2.3);
  :func:`basis_derivatives_by_order` gives them with the parameters last (evaluation);
* :func:`collocation_rows` - the rows of a collocation matrix, one derivative order per
  row, ready for :class:`~nurbs_wb.core.banded.BandedSystem`;
* :func:`basis_matrix` - the dense matrix (tests, small systems, twist influence).

The loops run over the degree only; parameters are processed in cache-sized blocks.
"""
import numpy as np

#: elements per block of the vectorised kernels (cache-sized)
BLOCK = 16384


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


def basis_functions(degree, knots, u, span=None):
    """``(first, values (len(u), p+1))``: ``N_{first+j, p}(u)``, the non-zero basis functions.

    Lean Cox-de Boor (Piegl & Tiller A2.2) on ``(p+1, n)`` arrays, in cache-sized blocks:
    the same values as :func:`basis_derivatives` of order 0 (and as
    :func:`basis_functions_reference`), several times faster for large ``n`` (no
    zero-denominator guards are needed inside a non-empty span).  ``span``: the knot
    spans of ``u`` if known (else found by binary search).
    """
    p = int(degree)
    U = np.asarray(knots, dtype=float)
    u = np.asarray(u, dtype=float).ravel()
    if span is None:
        span = find_span(p, U, u)
    values = np.empty((u.size, p + 1))
    for i in range(0, u.size, BLOCK):
        sl = slice(i, i + BLOCK)
        values[sl] = _basis_block(p, U, u[sl], span[sl]).T
    return span - p, values


def _basis_block(p, U, u, span):
    N = np.empty((p + 1, u.size))
    N[0] = 1.0
    left = np.empty((p + 1, u.size))
    right = np.empty((p + 1, u.size))
    for j in range(1, p + 1):
        left[j] = u - U[span + 1 - j]
        right[j] = U[span + j] - u
        saved = 0.0
        for r in range(j):
            temp = N[r] / (right[r + 1] + left[j - r])
            N[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        N[j] = saved
    return N


def basis_values_and_slopes(degree, knots, u, span=None):
    """``(first, values (p+1, n), slopes (p+1, n))``: ``N_{first+j,p}(u)`` and their first
    derivatives, parameters last, by the lean recursion of :func:`basis_functions` at
    degrees ``p - 1`` and ``p`` and ``N' = p (N_{i,p-1} / (U_{i+p} - U_i) - N_{i+1,p-1} /
    (U_{i+p+1} - U_{i+1}))`` (thesis (1.5)); for evaluating many points (measurements),
    equal to :func:`basis_derivatives` to round-off."""
    p = int(degree)
    U = np.asarray(knots, dtype=float)
    u = np.asarray(u, dtype=float).ravel()
    if span is None:
        span = find_span(p, U, u)
    values = _basis_block(p, U, u, span)
    slopes = np.zeros_like(values)
    if p == 0:
        return span - p, values, slopes
    lower = _basis_block(p - 1, U, u, span)          # N_{span-p+1+m, p-1}, m = 0..p-1
    with np.errstate(divide="ignore", invalid="ignore"):
        for m in range(p):
            i = span - p + 1 + m
            term = np.where(U[i + p] > U[i], p * lower[m] / (U[i + p] - U[i]), 0.0)
            slopes[m + 1] += term
            slopes[m] -= term
    return span - p, values, slopes


def basis_functions_reference(degree, knots, u):
    """:func:`basis_functions` the plain way: for each parameter the triangle of the
    Cox-de Boor recursion (thesis (1.2)) over all basis functions, ``0/0 = 0``; kept beside
    the fast path to test it against."""
    p = int(degree)
    U = np.asarray(knots, dtype=float)
    u = np.atleast_1d(np.asarray(u, dtype=float))
    n = len(U) - p - 1
    span = find_span(p, U, u)
    out = np.empty((u.size, p + 1))
    for k, (x, s) in enumerate(zip(u, span)):
        N = np.array([1.0 if i == s else 0.0 for i in range(len(U) - 1)])
        for d in range(1, p + 1):
            nxt = np.zeros(len(U) - 1 - d)
            for i in range(len(nxt)):
                a = U[i + d] - U[i]
                b = U[i + d + 1] - U[i + 1]
                left = (x - U[i]) / a * N[i] if a > 0 else 0.0
                right = (U[i + d + 1] - x) / b * N[i + 1] if b > 0 else 0.0
                nxt[i] = left + right
            N = nxt
        out[k] = N[s - p:s + 1]
        assert len(N) == n
    return span - p, out


def basis_derivatives(degree, knots, u, order, span=None):
    """``(first, ders (len(u), order+1, p+1))``: ``ders[:, k, j]`` is the k-th derivative
    of ``N_{first+j, p}`` at ``u`` (thesis (1.5)-(1.6), vectorised Piegl & Tiller A2.3)."""
    first, ders = basis_derivatives_by_order(degree, knots, u, order, span)
    return first, np.ascontiguousarray(ders.transpose(2, 0, 1))


def basis_derivatives_by_order(degree, knots, u, order, span=None):
    """:func:`basis_derivatives` with the parameters last: ``(first, ders (order+1, p+1,
    len(u)))``, the layout the work is done in (parameters contiguous, cache-sized blocks,
    the arithmetic of A2.3 value for value)."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    if span is None:
        span = find_span(degree, knots, u)
    span = np.atleast_1d(np.asarray(span, dtype=int))
    knots = np.asarray(knots, dtype=float)
    p, nders = int(degree), int(order)
    ders = np.empty((nders + 1, p + 1, u.size))
    with np.errstate(divide="ignore", invalid="ignore"):   # once: zero spans are guarded
        for i in range(0, u.size, BLOCK):
            sl = slice(i, i + BLOCK)
            ders[:, :, sl] = _ders_block(span[sl], u[sl], p, knots, nders)
    return span - p, ders


def _guarded_quotient(num, den):
    """``num / den`` where ``den != 0``, else 0 (repeated knots)."""
    return np.where(den != 0.0, num / den, 0.0)


def _ders_block(span, u, p, knots, nders):
    """A2.3 on one block: ``(nders+1, p+1, n)`` with the parameters last."""
    npts = u.shape[0]
    ndu = np.zeros((p + 1, p + 1, npts))
    ndu[0, 0] = 1.0
    left = np.zeros((p + 1, npts))
    right = np.zeros((p + 1, npts))
    for j in range(1, p + 1):
        left[j] = u - knots[span + 1 - j]
        right[j] = knots[span + j] - u
        saved = np.zeros(npts)
        for r in range(j):
            ndu[j, r] = right[r + 1] + left[j - r]
            temp = _guarded_quotient(ndu[r, j - 1], ndu[j, r])
            ndu[r, j] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        ndu[j, j] = saved
    nd = min(nders, p)
    ders = np.zeros((nders + 1, p + 1, npts))
    ders[0] = ndu[:, p]
    if nd == 0:
        return ders
    a = np.zeros((2, p + 1, npts))
    for r in range(p + 1):
        s1, s2 = 0, 1
        a[:] = 0.0
        a[0, 0] = 1.0
        for k in range(1, nd + 1):
            d = np.zeros(npts)
            rk, pk = r - k, p - k
            if r >= k:
                a[s2, 0] = _guarded_quotient(a[s1, 0], ndu[pk + 1, rk])
                d = a[s2, 0] * ndu[rk, pk]
            j1 = 1 if rk >= -1 else -rk
            j2 = k - 1 if r - 1 <= pk else p - r
            for j in range(j1, j2 + 1):
                a[s2, j] = _guarded_quotient(a[s1, j] - a[s1, j - 1], ndu[pk + 1, rk + j])
                d = d + a[s2, j] * ndu[rk + j, pk]
            if r <= pk:
                a[s2, k] = _guarded_quotient(-a[s1, k - 1], ndu[pk + 1, r])
                d = d + a[s2, k] * ndu[r, pk]
            ders[k, r] = d
            s1, s2 = s2, s1
    fac = p
    for k in range(1, nd + 1):
        ders[k] *= fac
        fac *= (p - k)
    return ders


def collocation_rows(degree, knots, u, orders=None):
    """Rows of a collocation matrix: ``N^{(order)}_{i,p}(u_k)`` for each parameter.

    Returns ``(first_cols, coeffs)`` ready for :class:`~nurbs_wb.core.banded.BandedSystem`;
    ``orders`` (default all 0) gives the derivative order of each row, so derivative
    constraints (thesis (2.6)-(2.8), (2.14)) are rows like any other.
    """
    u = np.atleast_1d(np.asarray(u, dtype=float))
    orders = np.zeros(len(u), dtype=int) if orders is None else np.asarray(orders, int)
    first, ders = basis_derivatives(degree, knots, u, int(orders.max()) if orders.size else 0)
    return first, ders[np.arange(len(u)), orders, :]


def basis_matrix(degree, knots, u, order=0):
    """Dense ``(order+1, len(u), n)`` array of ``N^{(k)}_{i,p}(u)`` (``n`` basis functions of
    the knot vector)."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    n = len(knots) - int(degree) - 1
    first, ders = basis_derivatives(degree, knots, u, order)   # (N, order+1, p+1)
    out = np.zeros((order + 1, len(u), n))
    cols = first[:, None] + np.arange(degree + 1)[None, :]
    rows = np.broadcast_to(np.arange(len(u))[:, None], cols.shape)
    for k in range(order + 1):
        out[k, rows, cols] = ders[:, k, :]
    return out
