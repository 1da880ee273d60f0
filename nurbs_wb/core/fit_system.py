"""Spline spaces and banded constrained least-squares systems for fitting and fairing.

A :class:`SplineSpace` is a degree and a set of distinct knots ("breaks") on the parameter
range [0, 1]: open and clamped (every interior knot simple, so the curve is C^(p-1)), or
periodic with period 1 (C^(p-1) everywhere, the seam included).  Its unknowns are the
distinct poles: ``m + p`` for ``m`` spans of an open curve, ``m`` for a periodic one (the
unwrapped curve repeats the first ``p``; see :mod:`nurbs_wb.core.bspline`).

:class:`QuadraticSystem` minimises ``1/2 x^T H x - g^T x`` subject to linear equalities
``G x = h`` where ``x`` holds the pole coordinates interleaved (``x[3 i + d]``) and ``H`` is
symmetric positive definite and banded: least-squares normal matrices ``N^T W N``
(P&T (9.63)-(9.67)) plus energy Gram matrices ``int N_i^(r) N_j^(r) du``.  Periodic spaces
are reordered zig-zag (:func:`nurbs_wb.core.interpolate.zigzag_positions`) so that their
cyclic band becomes an ordinary band.  ``H`` is factorised once by banded Cholesky (LAPACK
``pbtrf``) and the few equality constraints (end conditions) are eliminated through their
Schur complement, so the cost stays linear in the number of points and poles
(docs/methods.md#fit-system); a constraint's right-hand side may hold a free end speed,
found with the poles (docs/methods.md#fit-end-conditions).
"""
import numpy as np
from scipy.linalg import LinAlgError, cho_solve_banded, cholesky_banded

from nurbs_wb.core.basis import basis_derivatives, basis_functions
from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.interpolate import zigzag_positions
from nurbs_wb.errors import InputError, NurbsError, SingularSystemError

DIM = 3
#: smallest pivot ratio (min/max of the Cholesky diagonal, squared) accepted as regular
PIVOT_RATIO = 1e-13
#: most sweeps over two coupled free speeds
SPEED_SWEEPS = 60


class SplineSpace:
    """Degree ``p`` and distinct ``breaks`` on [0, 1] (open: from 0 to 1; periodic: in
    [0, 1), one period)."""

    def __init__(self, degree, breaks, periodic=False):
        self.degree = p = int(degree)
        b = np.asarray(breaks, dtype=float)
        self.periodic = bool(periodic)
        if b.ndim != 1 or np.any(np.diff(b) <= 0):
            raise InputError("the knots must be distinct and increasing")
        if self.periodic:
            if b.size < p + 1 or b[0] < 0.0 or b[-1] >= 1.0:
                raise InputError("a periodic degree-%d space needs at least %d knots in "
                                 "[0, 1)" % (p, p + 1))
            self.n_spans = b.size
            self.n_poles = b.size
            period = np.concatenate([b, [b[0] + 1.0]])
            m = b.size
            self.knots = np.concatenate([period[m - p:m] - 1.0, period,
                                         period[1:p + 1] + 1.0])
        else:
            if b.size < 2 or b[0] != 0.0 or b[-1] != 1.0:
                raise InputError("an open space's knots run from 0 to 1")
            self.n_spans = b.size - 1
            self.n_poles = self.n_spans + p
            self.knots = clamped_knots(p, b[1:-1])
        self.breaks = b

    @property
    def start(self):
        """Start of the domain: 0 for open spaces, the first knot for periodic ones."""
        return float(self.breaks[0])

    def wrap(self, u):
        """Parameters mapped into the domain (periodic: ``[start, start + 1)``)."""
        u = np.asarray(u, dtype=float)
        if not self.periodic:
            return np.clip(u, 0.0, 1.0)
        return self.start + np.mod(u - self.start, 1.0)

    def span_of(self, u):
        """Index of the span (0 .. n_spans - 1) holding each parameter."""
        s = np.searchsorted(self.breaks, self.wrap(u), side="right") - 1
        return np.clip(s, 0, self.n_spans - 1)

    def rows(self, u, order=0):
        """Collocation rows at ``u``: ``(pole indices (M, p+1), coefficients (M, p+1))`` of
        the ``order``-th derivative (unknown-pole indices, periodic ones wrapped)."""
        p = self.degree
        w = self.wrap(np.atleast_1d(u))
        if order == 0:
            first, ders = basis_functions(p, self.knots, w)
        else:
            first, ders = basis_derivatives(p, self.knots, w, order)
            ders = ders[:, order, :]
        idx = first[:, None] + np.arange(p + 1)[None, :]
        if self.periodic:
            idx = idx % self.n_poles
        return idx, ders

    def curve(self, poles):
        """The :class:`BSplineCurve` of the unknown ``poles`` ``(n_poles, 3)``."""
        P = np.asarray(poles, dtype=float).reshape(self.n_poles, DIM)
        if self.periodic:
            P = np.vstack([P, P[:self.degree]])
        return BSplineCurve(self.degree, self.knots, P, periodic=self.periodic)

    def with_breaks(self, breaks):
        """The same kind of space on other knots."""
        return SplineSpace(self.degree, breaks, self.periodic)

    def span_edges(self):
        """``(lo, hi)`` of every span (periodic: the last ends at ``start + 1``)."""
        b = np.append(self.breaks, self.breaks[0] + 1.0) if self.periodic else self.breaks
        return b[:-1], b[1:]

    def gauss_sites(self, order, spans=None, nodes=None):
        """Gauss-Legendre sites and weights exact for ``int N_i^(r) N_j^(r) du`` (over
        the given span indices, all by default; ``nodes`` per span to integrate a weighted
        product)."""
        x, w = _gauss(max(1, self.degree - order + 1) if nodes is None else int(nodes))
        lo, hi = self.span_edges()
        if spans is not None:
            lo, hi = lo[spans], hi[spans]
        half = 0.5 * (hi - lo)
        u = (0.5 * (hi + lo))[:, None] + half[:, None] * x[None, :]
        return u.ravel(), (half[:, None] * w[None, :]).ravel()


_GAUSS = {}


def _gauss(k):
    """Gauss-Legendre nodes and weights on [-1, 1] (cached)."""
    if k not in _GAUSS:
        _GAUSS[k] = np.polynomial.legendre.leggauss(k)
    return _GAUSS[k]


class QuadraticSystem:
    """``1/2 x^T H x - g^T x`` over the interleaved coordinates of the free poles.

    ``free`` (optional): the unknown-pole indices that may move, a contiguous run (cyclic
    for periodic spaces) shorter than the whole; the other poles keep the values of
    ``fixed`` (``(n_poles, 3)``) and their terms go to the right-hand side.  Add terms with
    :meth:`add_rows` (least squares, energies), :meth:`add_rank_one`; :meth:`solve` returns
    the minimiser under equality constraints, all poles included.
    """

    def __init__(self, space, free=None, fixed=None, dim=DIM):
        self.space = space
        self.dim = dim
        n = space.n_poles
        self.local = np.full(n, -1)
        if free is None:
            self.free = np.arange(n)
            self.pos = zigzag_positions(n) if space.periodic else np.arange(n)
        else:
            self.free = np.asarray(free, dtype=int)
            self.pos = np.arange(self.free.size)
        self.local[self.free] = np.arange(self.free.size)
        self.fixed = np.zeros((n, dim)) if fixed is None else np.asarray(fixed, float)
        nf = self.free.size
        p = space.degree
        k = np.arange(n)
        partner = k[:, None] + np.arange(p + 1)[None, :]
        partner = partner % n if space.periodic else np.minimum(partner, n - 1)
        la, lb = self.local[k][:, None], self.local[partner]
        both = (la >= 0) & (lb >= 0)
        diff = np.abs(self.pos[np.maximum(lb, 0)] - self.pos[np.maximum(la, 0)])
        self.bw = int(diff[both].max()) if both.any() else 0
        self.nf = nf
        self.n = nf * dim
        self.B = dim * (self.bw + 1) - 1
        self._pole_band = np.zeros((self.bw + 1) * nf)   # separable part, pole space
        self._band = np.zeros((self.B + 1) * self.n)     # coupled part, interleaved
        self.g = np.zeros((nf, dim))

    # -- assembly ---------------------------------------------------------------------
    # A row touches the consecutive poles f, f + 1, .., f + p (cyclic for periodic
    # spaces).  Its products are summed per first pole f (one bincount per product:
    # linear in the number of rows) and the sums are scattered into the band in one
    # vectorised step over the first poles that occur (linear in the number of poles).
    def _grouped(self, idx, columns):
        """``(F, S)``: the first poles that occur and the sums of ``columns`` (list of
        (M,) arrays) over the rows starting at each (``S`` is ``(len(F), ncols)``)."""
        first = idx[:, 0]
        n = self.space.n_poles
        F = np.flatnonzero(np.bincount(first, minlength=n))
        S = np.stack([np.bincount(first, col, minlength=n)[F] for col in columns], axis=1)
        return F, S

    def _poles_of(self, F, offsets):
        """Unknown-pole indices ``F + offset`` (cyclic, or clipped with a validity mask)."""
        n = self.space.n_poles
        i = F[:, None] + np.asarray(offsets)[None, :]
        if self.space.periodic:
            return i % n, np.ones(i.shape, dtype=bool)
        return np.minimum(i, n - 1), i < n

    def _scatter(self, band, width, size, rows, cols, vals):
        """Add ``vals`` at the upper entries ``(rows <= cols)`` of a band array."""
        up = (rows <= cols) & (vals != 0.0)
        band += np.bincount((width + rows[up] - cols[up]) * size + cols[up], vals[up],
                            minlength=band.size)

    def _free_part(self, idx, coeffs, target):
        """Coefficients on free poles only, and the target minus the fixed poles' part."""
        L = self.local[idx]
        isfree = L >= 0
        co = np.where(isfree, coeffs, 0.0)
        if np.all(isfree):
            return co, None if target is None else np.asarray(target, float)
        fixed_part = np.einsum("kj,kjd->kd", coeffs - co, self.fixed[idx])
        return co, -fixed_part if target is None else np.asarray(target, float) - fixed_part

    def add_rows(self, idx, coeffs, weights, target=None):
        """``1/2 sum_k w_k |sum_j coeffs_kj P_{idx_kj} - target_k|^2`` (target 0 if None):
        least squares on collocation rows, energies on derivative rows at Gauss sites."""
        co, T = self._free_part(idx, coeffs, target)
        q = co.shape[1]
        wc = co * np.asarray(weights, dtype=float)[:, None]
        x, y = np.triu_indices(q)
        F, S = self._grouped(idx, [wc[:, i] * co[:, j] for i, j in zip(x, y)])
        col = np.zeros((q, q), dtype=int)
        col[x, y] = col[y, x] = np.arange(x.size)
        X, Y = np.indices((q, q)).reshape(2, -1)          # ordered pairs
        pi, oi = self._poles_of(F, X)
        pj, oj = self._poles_of(F, Y)
        li, lj = self.local[pi], self.local[pj]
        ok = oi & oj & (li >= 0) & (lj >= 0)
        r, c = self.pos[np.maximum(li, 0)], self.pos[np.maximum(lj, 0)]
        v = np.where(ok, S[:, col[X, Y]], 0.0)
        self._scatter(self._pole_band, self.bw, self.nf, r.ravel(), c.ravel(), v.ravel())
        if T is not None:
            self._add_gradient_rows(idx, wc, T)

    def _add_gradient_rows(self, idx, wc, T):
        """``g[f + a] += sum_k wc_ka T_k`` over the rows ``k`` with first pole ``f``."""
        dims = [d for d in range(self.dim) if np.any(T[:, d])]
        if not dims:
            return
        q = wc.shape[1]
        F, S = self._grouped(idx, [wc[:, a] * T[:, d] for a in range(q) for d in dims])
        P, ok = self._poles_of(F, np.arange(q))
        L = self.local[P]
        ok &= L >= 0
        S = S.reshape(len(F), q, len(dims))
        for k, d in enumerate(dims):
            self.g[:, d] += np.bincount(L[ok], S[:, :, k][ok], minlength=self.nf)

    def add_least_squares(self, u, points, weights=None):
        """``1/2 sum_k w_k |C(u_k) - Q_k|^2``; returns the rows ``(idx, coeffs)``."""
        idx, co = self.space.rows(u)
        w = np.ones(len(idx)) if weights is None else weights
        self.add_rows(idx, co, w, points)
        return idx, co

    def add_energy(self, order, scale, spans=None):
        """``scale/2 int |C^(order)(u)|^2 du`` over the domain (or the given spans)."""
        u, w = self.space.gauss_sites(order, spans)
        idx, co = self.space.rows(u, order)
        self.add_rows(idx, co, scale * w)

    def add_rank_one(self, idx, coeffs, vectors, weights, target=None):
        """``1/2 sum_k w_k (v_k . (sum_j coeffs_kj P_{idx_kj}) - target_k)^2``: the squared
        component of a residual along ``v_k`` (tangent-distance fits, the barrier Hessian
        of :mod:`nurbs_wb.core.fair_smoothing`); ``w_k`` may be negative as long as the
        whole system stays positive definite."""
        dim = self.dim
        V = np.asarray(vectors, dtype=float)
        dims = [d for d in range(dim) if np.any(V[:, d])]
        if not dims:
            return
        co, T = self._free_part(idx, coeffs, None)
        t = np.zeros(len(co)) if target is None else np.asarray(target, float).copy()
        if T is not None:
            t += np.einsum("kd,kd->k", V, T)
        q, nd = co.shape[1], len(dims)
        wc = co * np.asarray(weights, dtype=float)[:, None]
        x, y = np.triu_indices(q)
        dx, dy = np.triu_indices(nd)
        Dv = np.array(dims)
        F, S = self._grouped(idx, [wc[:, i] * co[:, j] * V[:, Dv[a]] * V[:, Dv[b]]
                                   for i, j in zip(x, y) for a, b in zip(dx, dy)])
        cp = np.zeros((q, q), dtype=int)
        cp[x, y] = cp[y, x] = np.arange(x.size)
        cd = np.zeros((nd, nd), dtype=int)
        cd[dx, dy] = cd[dy, dx] = np.arange(dx.size)
        # S is symmetric in the poles and in the coordinates separately: all ordered
        # combinations, upper entries of the interleaved matrix kept
        X, Y, A, B = [g.ravel() for g in np.indices((q, q, nd, nd))]
        pi, oi = self._poles_of(F, X)
        pj, oj = self._poles_of(F, Y)
        li, lj = self.local[pi], self.local[pj]
        ok = oi & oj & (li >= 0) & (lj >= 0)
        r = dim * self.pos[np.maximum(li, 0)] + Dv[A]
        c = dim * self.pos[np.maximum(lj, 0)] + Dv[B]
        v = np.where(ok, S[:, cp[X, Y] * dx.size + cd[A, B]], 0.0)
        self._scatter(self._band, self.B, self.n, r.ravel(), c.ravel(), v.ravel())
        self._add_gradient_rows(idx, wc, V * t[:, None])

    def add_gradient(self, g):
        """Add ``g`` ``(n_poles, dim)`` (free poles' rows used) to the linear term."""
        self.g += np.asarray(g, float)[self.free]

    def band(self):
        """Upper band storage ``ab[B + i - j, j] = H[i, j]`` of the interleaved matrix."""
        nf, dim, bw, B = self.nf, self.dim, self.bw, self.B
        ab = self._band.reshape(B + 1, self.n).copy()
        pb = self._pole_band.reshape(bw + 1, nf)
        for o in range(bw + 1):                        # pole offset i - j = -o
            for d in range(dim):
                ab[B - dim * o, d::dim] += pb[bw - o]
        return ab

    # -- solve --------------------------------------------------------------------------
    def factorise(self, pivot_ratio=PIVOT_RATIO, constraints=None):
        """Banded Cholesky factor of ``H``; :class:`SingularSystemError` if not regular
        (a squared pivot ratio below ``pivot_ratio``).

        With ``constraints`` the factor is of ``H + rho G^T G`` (unit rows of ``G``,
        ``rho`` the largest diagonal entry of ``H``): on the constraint set the added term
        is the constant ``rho |h|^2 / 2``, so the constrained minimiser is the same, but
        poles that the equalities fix and the data does not reach (an end condition on a
        span with few points) no longer make the matrix singular."""
        ab = self.band()
        if constraints is not None and constraints.rows:
            self._add_constraint_rows(ab, constraints)
        try:
            chol = cholesky_banded(ab, lower=False, check_finite=False)
        except LinAlgError:
            if pivot_ratio >= PIVOT_RATIO:
                raise SingularSystemError(
                    "the fitting system is singular: part of the curve holds too little "
                    "data for its control points; use a larger tolerance or a lower "
                    "degree") from None
            # a loose caller (barrier Newton steps) accepts a slightly damped matrix
            ab = ab.copy()
            ab[-1] += 1e-12 * np.abs(ab[-1]).max()
            try:
                chol = cholesky_banded(ab, lower=False, check_finite=False)
            except LinAlgError:
                raise SingularSystemError("the smoothing system is not positive definite; "
                                          "use a larger tolerance") from None
        d = chol[-1]
        if d.min() ** 2 < pivot_ratio * d.max() ** 2:
            raise SingularSystemError(
                "the fitting system is numerically singular: the data does not determine "
                "every control point; use a larger tolerance or a lower degree")
        return chol

    def _add_constraint_rows(self, ab, constraints):
        """``ab += rho g g^T`` for each unit row ``g`` of ``constraints`` (see
        :meth:`factorise`)."""
        B, dim = self.B, self.dim
        rho = float(np.abs(ab[B]).max())
        for poles, coeffs, direction, _ in constraints.rows:
            L = self.local[poles]
            free = (L >= 0) & (coeffs != 0.0)
            cols = (dim * self.pos[L[free]][:, None] + np.arange(dim)).ravel()
            vals = (coeffs[free][:, None] * direction[None, :]).ravel()
            norm = np.linalg.norm(vals)
            if norm == 0.0:
                continue
            vals = vals / norm
            r, c = np.meshgrid(cols, cols, indexing="ij")
            up = r <= c
            if np.any(c[up] - r[up] > B):
                raise NurbsError("internal: an end condition row is wider than the band")
            np.add.at(ab, (B + r[up] - c[up], c[up]), rho * np.outer(vals, vals)[up])

    def _order(self):
        return (self.dim * self.pos[:, None] + np.arange(self.dim)).ravel()

    def matvec(self, X):
        """``H X`` for ``X`` ``(n,)`` or ``(n, k)`` in the interleaved order of the free
        unknowns (``H`` without the constraint rows of :meth:`factorise`)."""
        ab, B, order = self.band(), self.B, self._order()
        Xp = np.empty_like(X)
        Xp[order] = X
        Y = ab[B][:, None] * Xp if Xp.ndim == 2 else ab[B] * Xp
        for k in range(1, B + 1):                    # ab[B - k, j] = H[j - k, j]
            d = ab[B - k, k:]
            if Xp.ndim == 2:
                d = d[:, None]
            Y[:-k] += d * Xp[k:]
            Y[k:] += d * Xp[:-k]
        return Y[order]

    def _best_speeds(self, constraints, x0, G, h, E, Y, S):
        """The monomials ``m`` of the speeds minimising the objective on ``G x = h + E m``
        (each speed at least its bound): ``x(m) = xc + X m`` is affine in ``m``, so the
        objective is ``q(m) = r.X m + 1/2 m.X^T H X m`` (``r = H xc - g``), a quartic in
        the speeds, minimised exactly speed by speed (:func:`least_quartic`)."""
        Z = np.linalg.lstsq(S, np.column_stack([G @ x0 - h, E]), rcond=1e-12)[0]
        xc = x0 - Y @ Z[:, 0]
        X = Y @ Z[:, 1:]
        HX = self.matvec(np.column_stack([xc, X]))
        A = X.T @ HX[:, 1:]
        A = 0.5 * (A + A.T)
        b = X.T @ (HX[:, 0] - self.g.ravel())
        columns = constraints.speed_columns()
        keys = sorted(constraints.least_speed)
        used = [key for key in keys if np.any(E[:, [j for j, c in enumerate(columns)
                                                    if c[0] == key]])]
        s = {key: constraints.least_speed[key] for key in keys}

        def monomials():
            return np.array([s[key] ** k for key, k in columns])

        for _ in range(SPEED_SWEEPS if len(used) > 1 else 1):
            before = dict(s)
            for key in used:
                j1, j2 = columns.index((key, 1)), columns.index((key, 2))
                a = monomials()
                a[[j1, j2]] = 0.0
                e1, e2 = np.eye(len(columns))[j1], np.eye(len(columns))[j2]
                c = [0.5 * a @ A @ a + b @ a, e1 @ A @ a + b @ e1,
                     0.5 * e1 @ A @ e1 + e2 @ A @ a + b @ e2, e1 @ A @ e2, 0.5 * e2 @ A @ e2]
                s[key] = least_quartic(c, constraints.least_speed[key])
            if all(abs(s[k] - before[k]) <= 1e-12 * max(s[k], 1.0) for k in used):
                break
        return monomials()

    def solve(self, constraints=None, chol=None, pivot_ratio=PIVOT_RATIO):
        """All poles ``(n_poles, dim)``: the free ones minimise, under ``constraints``
        (an :class:`EqualityConstraints`), the others keep their fixed values."""
        if chol is None:
            chol = self.factorise(pivot_ratio, constraints)
        order = self._order()

        def hsolve(b):
            pb = np.empty_like(b)
            pb[order] = b
            return cho_solve_banded((chol, False), pb, check_finite=False)[order]

        x = hsolve(self.g.ravel())
        if constraints is not None and constraints.rows:
            G, h, E = constraints.matrix(self, speeds=True)
            if G.shape[0]:
                # unit rows; dependent but consistent rows (both ends of a single span
                # fixed to second order) are solved in the least-squares sense
                norm = np.linalg.norm(G, axis=1)
                norm[norm == 0.0] = 1.0
                G, h, E = G / norm[:, None], h / norm, E / norm[:, None]
                Y = hsolve(G.T)
                S = G @ Y
                if np.any(E):
                    h = h + E @ self._best_speeds(constraints, x, G, h, E, Y, S)
                mu = np.linalg.lstsq(S, G @ x - h, rcond=1e-12)[0]
                x = x - Y @ mu
                scale = max(1.0, float(np.abs(x).max()), float(np.abs(h).max()))
                if not np.all(np.isfinite(x)) or \
                        float(np.abs(G @ x - h).max()) > 1e-8 * scale:
                    raise InputError("the end conditions contradict each other; give "
                                     "fewer or consistent end conditions")
        if not np.all(np.isfinite(x)):
            raise SingularSystemError("the fitting system is numerically singular; use a "
                                      "larger tolerance or a lower degree")
        out = self.fixed.copy()
        out[self.free] = x.reshape(self.nf, self.dim)
        return out


class EqualityConstraints:
    """Linear equalities on pole coordinates: rows ``sum c * x[3 i + d] = h``.

    A right-hand side may also hold a term ``a s_e^k`` (``k`` = 1 or 2) of a free *speed*
    ``s_e >= least_e`` (:meth:`free_speed`): :meth:`QuadraticSystem.solve` then minimises
    over the speeds too (the end speed of a G1/G2 end, ``C' = s t``,
    ``n . C'' = s^2 n . k``)."""

    def __init__(self):
        self.rows = []
        #: row index -> (speed key, power, coefficient)
        self.speed_terms = {}
        #: speed key -> least speed
        self.least_speed = {}

    def add(self, poles, coeffs, direction, value, speed=None):
        """``direction . sum_j coeffs_j P_{poles_j} = value`` (``+ a s_e^k`` with
        ``speed = (e, k, a)``)."""
        if speed is not None:
            if speed[0] not in self.least_speed:
                raise NurbsError("internal: declare a speed with free_speed first")
            self.speed_terms[len(self.rows)] = (speed[0], int(speed[1]), float(speed[2]))
        self.rows.append((np.asarray(poles, int), np.asarray(coeffs, float),
                          np.asarray(direction, float), float(value)))

    def add_vector(self, poles, coeffs, vector, speed=None):
        """``sum_j coeffs_j P_{poles_j} = vector`` (three rows; with ``speed = (e, k)``:
        ``= vector * s_e^k``, ``vector`` then the coefficients)."""
        for d, e in enumerate(np.eye(DIM)):
            if speed is None:
                self.add(poles, coeffs, e, vector[d])
            else:
                self.add(poles, coeffs, e, 0.0, (speed[0], speed[1], vector[d]))

    def free_speed(self, key, least):
        """Declare the free speed ``key`` with its lower bound ``least > 0``."""
        self.least_speed[key] = float(least)

    def homogeneous(self):
        """The same rows with zero right-hand sides (constraints on a step)."""
        if self.speed_terms:
            raise NurbsError("internal: constraints with free speeds have no step form")
        out = EqualityConstraints()
        out.rows = [(p, c, d, 0.0) for p, c, d, _ in self.rows]
        return out

    def speed_columns(self):
        """``[(key, power)]``: the columns of the speed matrix of :meth:`matrix`."""
        return [(key, k) for key in sorted(self.least_speed) for k in (1, 2)]

    def matrix(self, system, speeds=False):
        """``(G, h)`` over the free unknowns of ``system``; fixed poles move to ``h`` and
        rows on fixed poles only are dropped (they hold already).  ``speeds``: also
        ``E`` with ``h + E m`` the right-hand side for the monomials
        ``m = (s_e, s_e^2, ..)`` of :meth:`speed_columns`."""
        G, h, E, terms = [], [], [], []
        cols = {c: j for j, c in enumerate(self.speed_columns())}
        fixed_speed = {}                  # key -> rows (a, value) of C' on fixed poles
        for r, (poles, coeffs, direction, value) in enumerate(self.rows):
            L = system.local[poles]
            free = (L >= 0) & (coeffs != 0.0)
            term = self.speed_terms.get(r)
            if not free.any():
                if term is not None and term[1] == 1:
                    fixed = float(direction @ (coeffs[:, None] * system.fixed[poles]).sum(0))
                    fixed_speed.setdefault(term[0], []).append((term[2], fixed - value))
                continue
            row = np.zeros(system.n)
            fixed_sum = (coeffs[~free, None] * system.fixed[poles[~free]]).sum(axis=0)
            for d in range(DIM):
                np.add.at(row, DIM * L[free] + d, coeffs[free] * direction[d])
            G.append(row)
            h.append(value - float(direction @ fixed_sum))
            terms.append(term)
        # a speed whose first-derivative rows lie on fixed poles only is theirs
        known = {}
        for key, pairs in fixed_speed.items():
            a, v = np.array(pairs).T
            known[key] = float(a @ v / max(float(a @ a), 1e-300))
        for r, term in enumerate(terms):
            e = np.zeros(len(cols))
            if term is not None:
                key, k, a = term
                if key in known:
                    h[r] += a * known[key] ** k
                else:
                    e[cols[(key, k)]] = a
            E.append(e)
        G, h = np.array(G).reshape(len(G), system.n), np.array(h)
        E = np.array(E).reshape(len(E), len(cols))
        if speeds:
            return G, h, E
        if np.any(E):
            raise NurbsError("internal: constraints with free speeds need matrix(speeds=True)")
        return G, h


def normal_directions(t):
    """Two unit vectors orthogonal to the unit vector ``t`` and to each other."""
    t = np.asarray(t, dtype=float)
    a = np.eye(3)[int(np.argmin(np.abs(t)))]
    n1 = np.cross(t, a)
    n1 /= np.linalg.norm(n1)
    return n1, np.cross(t, n1)




def least_quartic(c, least):
    """The ``s >= least`` minimising ``c[0] + c[1] s + .. + c[4] s^4``: the bound or a real
    root of the derivative beyond it."""
    c = np.asarray(c, dtype=float)
    q = np.polynomial.Polynomial(c)
    cand = [float(least)]
    d = q.deriv()
    if np.any(d.coef):
        r = d.roots()
        cand += [float(v.real) for v in r if abs(v.imag) <= 1e-9 * max(1.0, abs(v))
                 and v.real > least]
    vals = [q(v) for v in cand]
    return cand[int(np.argmin(vals))]
