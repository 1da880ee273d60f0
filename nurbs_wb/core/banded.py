"""Banded collocation systems: build once, factorise once (LAPACK), solve many.

Interpolation matrices (thesis (2.1)-(2.8), (2.14)) have at most ``p + 1``
non-zeros per row, in consecutive columns.  :class:`BandedSystem` stores such a
square matrix in LAPACK band form, factorises it with partial pivoting and solves
for any number of right-hand sides: the cost is linear in the number of rows, and
the factorisation is reused, e.g. for x, y, z at once, for the three auxiliary
splines of FO, or for every row of a surface.

Tridiagonal matrices (``kl = ku = 1``, e.g. the constrained cubic with natural
knots, whose point rows are basis values at knots: 3 non-zeros) use
``dgttrf``/``dgttrs``; any other band uses ``dgbtrf``/``dgbtrs``.  Both pivot
partially, so the results agree to round-off.
"""
import numpy as np
from scipy.linalg import lapack

from nurbs_wb.errors import SingularSystemError


def _band_widths(offsets, coeffs):
    """``(kl, ku, first_nz_col, last_nz_col)`` of rows given as offsets + coefficients."""
    nz = coeffs != 0.0
    w = coeffs.shape[1]
    if not nz.any(axis=1).all():
        return None
    j_first = np.argmax(nz, axis=1)
    j_last = (w - 1) - np.argmax(nz[:, ::-1], axis=1)
    lo, hi = offsets + j_first, offsets + j_last     # diagonal offsets col - row
    return int(max(0, -lo.min())), int(max(0, hi.max())), lo, hi


def band_from_rows(first_cols, coeffs):
    """LAPACK band storage ``(kl, ku, ab)`` of a matrix given row by row.

    ``ab[ku + i - j, j] = A[i, j]`` (shape ``(kl + ku + 1, n)``), filled one
    diagonal at a time (no scatter).  Raises ``ValueError`` for non-zeros outside
    the matrix, :class:`SingularSystemError` for an all-zero row.
    """
    first_cols = np.asarray(first_cols, dtype=np.intp)
    coeffs = np.asarray(coeffs, dtype=float)
    n, w = coeffs.shape
    if first_cols.shape != (n,):
        raise ValueError("one first column per row is needed")
    rows = np.arange(n)
    offsets = first_cols - rows
    widths = _band_widths(offsets, coeffs)
    if widths is None:
        raise SingularSystemError("the system has an all-zero row (a parameter outside every "
                                  "basis function support); check the knots and parameters")
    kl, ku, lo, hi = widths
    if (rows + lo).min() < 0 or (rows + hi).max() >= n:
        raise ValueError("a non-zero coefficient lies outside the matrix")
    ab = np.zeros((kl + ku + 1, n))
    flat = coeffs.ravel()
    base = rows * w
    for o in range(-kl, ku + 1):                     # diagonal col - row = o
        j = o - offsets
        valid = (j >= 0) & (j < w)
        vals = np.where(valid, flat[base + np.minimum(np.maximum(j, 0), w - 1)], 0.0)
        if o >= 0:
            ab[ku - o, o:] = vals[:n - o]
        else:
            ab[ku - o, :n + o] = vals[-o:]
    return kl, ku, ab


class BandedSystem:
    """A square banded matrix given row by row as ``(first_column, coefficients)``.

    ``first_cols`` is an int array ``(n,)``; ``coeffs`` an array ``(n, w)``: row
    ``i`` has ``coeffs[i, j]`` in column ``first_cols[i] + j``.  Entries that fall
    outside ``[0, n)`` must be zero.  :meth:`from_band` takes LAPACK band storage.
    """

    def __init__(self, first_cols, coeffs, what="interpolation system"):
        kl, ku, ab = band_from_rows(first_cols, coeffs)
        self._factorise(kl, ku, ab, what)

    @classmethod
    def from_band(cls, kl, ku, ab, what="interpolation system"):
        """System from band storage ``ab[ku + i - j, j] = A[i, j]`` ((kl+ku+1, n))."""
        self = cls.__new__(cls)
        self._factorise(int(kl), int(ku), np.asarray(ab, dtype=float), what)
        return self

    def _factorise(self, kl, ku, ab, what):
        n = ab.shape[1]
        self.n, self.kl, self.ku, self.what = n, kl, ku, what
        self._ab = ab                                  # the matrix (matvec, to_dense)
        scale = np.abs(ab).max() if ab.size else 1.0
        self._tri = kl <= 1 and ku <= 1 and n >= 3
        if self._tri:
            dl = ab[ku + 1, :n - 1] if kl else np.zeros(n - 1)
            du = ab[ku - 1, 1:] if ku else np.zeros(n - 1)
            dl, d, du, du2, piv, info = lapack.dgttrf(dl, ab[ku], du)
            diag = d
            self._lu = (dl, d, du, du2, piv)
        else:
            # kl extra rows on top for the pivoting fill-in
            full = np.zeros((2 * kl + ku + 1, n))
            full[kl:] = ab
            lu, piv, info = lapack.dgbtrf(full, kl, ku)
            diag = lu[kl + ku, :]
            self._lu, self._piv = lu, piv
        if info != 0:
            raise SingularSystemError(
                "the %s is singular (zero pivot at row %d): with these parameters and "
                "knots a span holds too many constraints; use natural or averaged knots "
                "or different parameters" % (what, info))
        # Reject numerically singular systems too (tiny pivot relative to the matrix).
        dmin = np.abs(diag).min()
        if dmin <= 1e-14 * scale:
            raise SingularSystemError(
                "the %s is numerically singular (pivot %.3g): choose other knots or "
                "parameters" % (what, dmin))

    def solve(self, rhs, overwrite=False):
        """Solve ``A x = rhs`` for ``rhs`` of shape ``(n,)`` or ``(n, k)``.

        ``overwrite=True`` lets LAPACK reuse a Fortran-ordered ``rhs`` for the result."""
        rhs = np.asarray(rhs, dtype=float)
        vec = rhs.ndim == 1
        b = rhs.reshape(self.n, -1)
        ow = int(bool(overwrite))
        if self._tri:
            x, info = lapack.dgttrs(*self._lu, b, overwrite_b=ow)
        else:
            x, info = lapack.dgbtrs(self._lu, self.kl, self.ku, b, self._piv, overwrite_b=ow)
        if info != 0:
            raise SingularSystemError("banded solve failed for the %s" % self.what)
        return x[:, 0] if vec else x

    def unit_responses(self, rows):
        """``A^-1 e_r`` for each ``r`` in ``rows`` -> ``(n, len(rows))``.

        For a long tridiagonal matrix and ``r`` near one end, the response decays
        geometrically away from ``r`` (B-spline collocation matrices are totally
        positive), so it is computed on a leading/trailing block that is grown until
        its far end is below ``1e-18`` of its maximum (beyond which the true values
        are negligible at round-off level); the full solve otherwise.
        """
        rows = [int(r) for r in rows]
        n = self.n
        out = np.zeros((n, len(rows)), order="F")
        full = []
        for i, r in enumerate(rows):
            y = self._local_response(r) if self._tri else None
            if y is None:
                full.append(i)
            else:
                lo, vals = y
                out[lo:lo + vals.size, i] = vals
        if full:
            E = np.zeros((n, len(full)), order="F")
            E[[rows[i] for i in full], np.arange(len(full))] = 1.0
            out[:, full] = self.solve(E, overwrite=True)
        return out

    def _local_response(self, r, first=64):
        n, ab = self.n, self._ab
        m = first
        while 4 * m <= n:
            lo = 0 if 2 * r < n else n - m
            if not lo <= r < lo + m:
                return None                      # not near an end
            e = np.zeros(m)
            e[r - lo] = 1.0
            dl, d, du = ab[2, lo:lo + m - 1], ab[1, lo:lo + m], ab[0, lo + 1:lo + m]
            _, _, _, y, info = lapack.dgtsv(dl, d, du, e)
            if info != 0 or not np.all(np.isfinite(y)):
                return None
            far = y[-1] if lo == 0 else y[0]
            if abs(far) <= 1e-18 * np.abs(y).max():
                return lo, y
            m *= 4
        return None

    def _diagonals(self):
        """``(offset o, rows i, values A[i, i+o])`` for every stored diagonal."""
        n, ku = self.n, self.ku
        for o in range(-self.kl, ku + 1):
            i = np.arange(max(0, -o), min(n, n - o))
            yield o, i, self._ab[ku - o, i + o]

    def matvec(self, x):
        """``A @ x`` (for residual checks)."""
        x = np.asarray(x, dtype=float)
        out = np.zeros((self.n,) + x.shape[1:])
        for o, i, v in self._diagonals():
            out[i] += v.reshape((-1,) + (1,) * (x.ndim - 1)) * x[i + o]
        return out

    def to_dense(self):
        """The matrix as a dense array (tests and diagnostics only)."""
        a = np.zeros((self.n, self.n))
        for o, i, v in self._diagonals():
            a[i, i + o] = v
        return a


def __getattr__(name):
    """``banded.collocation_rows`` moved to :mod:`nurbs_wb.core.basis` (deprecated here)."""
    if name == "collocation_rows":
        from nurbs_wb.core.basis import collocation_rows
        from nurbs_wb.deprecation import warn
        warn("nurbs_wb.core.banded.collocation_rows is deprecated; use "
             "nurbs_wb.core.basis.collocation_rows")
        return collocation_rows
    raise AttributeError("module 'nurbs_wb.core.banded' has no attribute %r" % name)
