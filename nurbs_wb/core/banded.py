"""Banded collocation systems: build once, factorise once (LAPACK gbtrf), solve many.

Interpolation matrices (thesis (2.1)-(2.8), (2.14)) have at most ``p + 1``
non-zeros per row, in consecutive columns.  :class:`BandedSystem` stores such a
square matrix in LAPACK band form, factorises it with partial pivoting
(``dgbtrf``) and solves for any number of right-hand sides (``dgbtrs``): the cost
is linear in the number of rows, and the factorisation is reused, e.g. for x, y,
z at once, for the three auxiliary splines of FO, or for every row of a surface.
"""
import numpy as np
from scipy.linalg import lapack

from nurbs_wb.errors import SingularSystemError


class BandedSystem:
    """A square banded matrix given row by row as ``(first_column, coefficients)``.

    ``first_cols`` is an int array ``(n,)``; ``coeffs`` an array ``(n, w)``: row
    ``i`` has ``coeffs[i, j]`` in column ``first_cols[i] + j``.  Entries that fall
    outside ``[0, n)`` must be zero.
    """

    def __init__(self, first_cols, coeffs, what="interpolation system"):
        first_cols = np.asarray(first_cols, dtype=int)
        coeffs = np.asarray(coeffs, dtype=float)
        n, w = coeffs.shape
        if first_cols.shape != (n,):
            raise ValueError("one first column per row is needed")
        rows = np.repeat(np.arange(n), w)
        cols = (first_cols[:, None] + np.arange(w)[None, :]).ravel()
        vals = coeffs.ravel()
        keep = vals != 0.0
        rows, cols, vals = rows[keep], cols[keep], vals[keep]
        if np.any(cols < 0) or np.any(cols >= n):
            raise ValueError("a non-zero coefficient lies outside the matrix")
        diff = cols - rows
        kl = int(max(0, -diff.min())) if diff.size else 0
        ku = int(max(0, diff.max())) if diff.size else 0
        self.n, self.kl, self.ku = n, kl, ku
        self.what = what
        # LAPACK band storage with kl extra rows for the pivoting fill-in.
        ab = np.zeros((2 * kl + ku + 1, n))
        ab[kl + ku + rows - cols, cols] = vals
        self._dense_rows = (rows, cols, vals)
        lu, piv, info = lapack.dgbtrf(ab, kl, ku)
        if info != 0:
            raise SingularSystemError(
                "the %s is singular (zero pivot at row %d): with these parameters and "
                "knots a span holds too many constraints; use natural or averaged knots "
                "or different parameters" % (what, info))
        # Reject numerically singular systems too (tiny pivot relative to the matrix).
        diag = np.abs(lu[kl + ku, :])
        scale = np.max(np.abs(vals)) if vals.size else 1.0
        if diag.min() <= 1e-14 * scale:
            raise SingularSystemError(
                "the %s is numerically singular (pivot %.3g): choose other knots or "
                "parameters" % (what, diag.min()))
        self._lu, self._piv = lu, piv

    def solve(self, rhs):
        """Solve ``A x = rhs`` for ``rhs`` of shape ``(n,)`` or ``(n, k)``."""
        rhs = np.asarray(rhs, dtype=float)
        vec = rhs.ndim == 1
        b = rhs.reshape(self.n, -1)
        x, info = lapack.dgbtrs(self._lu, self.kl, self.ku, b, self._piv)
        if info != 0:
            raise SingularSystemError("banded solve failed for the %s" % self.what)
        return x[:, 0] if vec else x

    def matvec(self, x):
        """``A @ x`` (for residual checks)."""
        rows, cols, vals = self._dense_rows
        x = np.asarray(x, dtype=float)
        out = np.zeros((self.n,) + x.shape[1:])
        np.add.at(out, rows, vals.reshape((-1,) + (1,) * (x.ndim - 1)) * x[cols])
        return out

    def to_dense(self):
        """The matrix as a dense array (tests and diagnostics only)."""
        rows, cols, vals = self._dense_rows
        a = np.zeros((self.n, self.n))
        a[rows, cols] = vals
        return a


def collocation_rows(degree, knots, params, orders=None):
    """Rows of a collocation matrix: ``N^{(order)}_{i,p}(u_k)`` for each parameter.

    Returns ``(first_cols, coeffs)`` ready for :class:`BandedSystem`; ``orders``
    (default all 0) gives the derivative order of each row, so derivative
    constraints (thesis (2.6)-(2.8), (2.14)) are rows like any other.
    """
    from nurbs_wb.core.bspline import ders_basis_funs, find_span
    params = np.atleast_1d(np.asarray(params, dtype=float))
    orders = np.zeros(len(params), dtype=int) if orders is None else np.asarray(orders, int)
    span = find_span(degree, knots, params)
    ders = ders_basis_funs(span, params, degree, knots, int(orders.max()) if orders.size else 0)
    coeffs = ders[np.arange(len(params)), orders, :]
    return span - degree, coeffs
