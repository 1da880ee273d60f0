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

Every solve is checked (docs/methods.md#decision-checked-solves): the residual
``b - A x`` is measured against the size of the data (:func:`residual_tolerance`); a
residual above the tolerance gets one step of iterative refinement, and a result that
still misses raises :class:`SingularSystemError` naming the likely cause and the fix.
A result that needed the refinement, or whose solution is much larger than its data,
gets a Hager/Higham estimate of the condition number (:meth:`BandedSystem.condition`,
a few solves on the factorisation - portable to every scipy, which does not expose
``*gbcon``/``*gtcon`` everywhere) and, above :data:`ILL_CONDITIONED`, a
:class:`~nurbs_wb.core.records.BuildWarning` in :attr:`BandedSystem.warnings`.
"""
import numpy as np
from scipy.linalg import lapack

from nurbs_wb.core.records import BuildWarning
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import SingularSystemError

#: A result may miss its own constraints by this fraction of the data size.
MISS_TOLERANCE = 1e-8
#: Condition numbers above this get a warning (the poles are then sensitive to
#: changes of the data of this relative size: 1e-8 of the data moves them by ~1).
ILL_CONDITIONED = 1e8
#: Solution-to-data size ratio above which the condition is estimated.
GROWTH_TO_ESTIMATE = 1e3
#: The default cause and fix named when a collocation system is ill-conditioned.
DEFAULT_HINT = ("uniform or averaged knots on irregularly spaced points, nearly coincident "
                "points or extreme end magnitudes cause this; use natural knots, a "
                "chord-length parameterisation or magnitudes comparable to the data size")


def data_size(values):
    """A size for residual checks: the largest spread of a column of ``values`` (rows
    = equations), else the largest magnitude, else 1."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return 1.0
    v = v.reshape(v.shape[0], -1)
    spread = float(np.max(column_ranges(v))) if v.shape[0] > 1 else 0.0
    if not np.isfinite(spread):
        return float("inf")
    return spread if spread > 0.0 else (float(np.abs(v).max()) or 1.0)


def residual_tolerance(rhs, size):
    """Per-entry tolerance of ``|b - A x|``: ``MISS_TOLERANCE * size`` plus the
    round-off of the right-hand side's own magnitude (``1e3 eps |b|``)."""
    b = np.abs(np.asarray(rhs, dtype=float))
    return MISS_TOLERANCE * float(size) + 1e3 * np.finfo(float).eps * b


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

    def __init__(self, first_cols, coeffs, what="interpolation system", hint=DEFAULT_HINT):
        kl, ku, ab = band_from_rows(first_cols, coeffs)
        self._factorise(kl, ku, ab, what, hint)

    @classmethod
    def from_band(cls, kl, ku, ab, what="interpolation system", hint=DEFAULT_HINT):
        """System from band storage ``ab[ku + i - j, j] = A[i, j]`` ((kl+ku+1, n))."""
        self = cls.__new__(cls)
        self._factorise(int(kl), int(ku), np.asarray(ab, dtype=float), what, hint)
        return self

    def _factorise(self, kl, ku, ab, what, hint):
        n = ab.shape[1]
        self.n, self.kl, self.ku, self.what, self.hint = n, kl, ku, what, hint
        #: BuildWarnings of the checked solves (ill-conditioning), without repeats
        self.warnings = []
        self._condition = None
        if not np.all(np.isfinite(ab)):
            raise SingularSystemError("the %s has non-finite coefficients: %s"
                                      % (what, hint))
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

    def solve(self, rhs, overwrite=False, *, size=None, check=True):
        """Solve ``A x = rhs`` for ``rhs`` of shape ``(n,)`` or ``(n, k)``, checked.

        ``size``: the data size the residual is measured against (default
        :func:`data_size` of ``rhs``); ``check=False`` skips the check, for
        intermediate solves (unit responses) whose combination the caller checks
        with :meth:`checked`.  ``overwrite=True`` lets LAPACK reuse a Fortran-ordered
        ``rhs`` for the result (the check then needs ``check=False``)."""
        rhs = np.asarray(rhs, dtype=float)
        vec = rhs.ndim == 1
        b = rhs.reshape(self.n, -1)
        x = self._raw_solve(b, overwrite=overwrite and not check)
        if check:
            x = self.checked(x, b, size)
        return x[:, 0] if vec else x

    def _raw_solve(self, b, overwrite=False, transpose=False):
        ow = int(bool(overwrite))
        if self._tri:
            x, info = lapack.dgttrs(*self._lu, b, trans="T" if transpose else "N",
                                    overwrite_b=ow)
        else:
            x, info = lapack.dgbtrs(self._lu, self.kl, self.ku, b, self._piv,
                                    trans=int(transpose), overwrite_b=ow)
        if info != 0:
            raise SingularSystemError("banded solve failed for the %s" % self.what)
        return x

    def checked(self, x, rhs, size=None):
        """``x`` after the residual check of ``A x = rhs`` (one refinement step when the
        residual exceeds :func:`residual_tolerance`); raises
        :class:`SingularSystemError` when the refined result still misses, and records
        a warning when the system is ill-conditioned (:meth:`condition`)."""
        x = np.asarray(x, dtype=float)
        b = np.asarray(rhs, dtype=float)
        shape = x.shape
        x2, b2 = x.reshape(self.n, -1), b.reshape(self.n, -1)
        size = data_size(b2) if size is None else float(size)
        if not np.isfinite(size):
            raise SingularSystemError("the %s has a non-finite right-hand side; check the "
                                      "data for NaN or inf" % self.what)
        tol = residual_tolerance(b2, size)
        with np.errstate(all="ignore"):
            r = b2 - self.matvec(x2)
            refined = not np.all(np.abs(r) <= tol)
            if refined:
                x2 = x2 + self._raw_solve(np.where(np.isfinite(r), r, 0.0))
                r = b2 - self.matvec(x2)
        miss = np.abs(r)
        if not np.all(miss <= tol) or not np.all(np.isfinite(x2)):
            worst = float(np.nanmax(miss / max(size, np.finfo(float).tiny))) \
                if np.any(np.isfinite(miss)) else float("inf")
            raise SingularSystemError(
                "the %s is too ill-conditioned to solve: the result would miss its "
                "constraints by %.3g of the data size (condition about %.2g); %s"
                % (self.what, worst, self.condition(), self.hint))
        growth = float(np.abs(x2).max()) / max(size, float(np.abs(b2).max()),
                                                np.finfo(float).tiny) if x2.size else 0.0
        if refined or growth > GROWTH_TO_ESTIMATE:
            cond = self.condition()
            if cond > ILL_CONDITIONED:
                w = BuildWarning("the %s is ill-conditioned (condition about %.2g, poles "
                                 "up to %.3g x the data size): the result passes through "
                                 "its points but is sensitive to small changes of them; %s"
                                 % (self.what, cond, growth, self.hint))
                if all(old.message.split(" (")[0] != w.message.split(" (")[0]
                       for old in self.warnings):
                    self.warnings.append(w)
        return x2.reshape(shape)

    def condition(self, iterations=5):
        """Estimate of the 1-norm condition number ``||A||_1 ||A^-1||_1`` (Hager 1984,
        Higham 1988: a few solves with ``A`` and ``A^T`` on the factorisation)."""
        if self._condition is None:
            n = self.n
            norm_a = float(np.max(sum(np.abs(v) for v in self._column_sums())))
            x = np.full((n, 1), 1.0 / n)
            est = 0.0
            with np.errstate(all="ignore"):
                for _ in range(iterations):
                    y = self._raw_solve(x)
                    new = float(np.abs(y).sum())
                    if not np.isfinite(new):
                        est = float("inf")
                        break
                    if new <= est:
                        break
                    est = new
                    z = self._raw_solve(np.where(y >= 0, 1.0, -1.0), transpose=True)
                    j = int(np.argmax(np.abs(z)))
                    if np.abs(z[j, 0]) <= float(z[:, 0] @ x[:, 0]):
                        break
                    x = np.zeros((n, 1))
                    x[j] = 1.0
            self._condition = norm_a * est
        return self._condition

    def _column_sums(self):
        """``|A|`` summed down each column, diagonal by diagonal (for ``||A||_1``)."""
        out = np.zeros(self.n)
        for o, i, v in self._diagonals():
            out[i.start + o:i.stop + o] += np.abs(v)
        return [out]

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
            out[:, full] = self.solve(E, overwrite=True, check=False)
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
        """``(offset o, rows i, values A[i, i+o])`` for every stored diagonal (``i`` a
        slice: the rows of a diagonal are consecutive)."""
        n, ku = self.n, self.ku
        for o in range(-self.kl, ku + 1):
            lo, hi = max(0, -o), min(n, n - o)
            if hi > lo:
                yield o, slice(lo, hi), self._ab[ku - o, lo + o:hi + o]

    def matvec(self, x):
        """``A @ x`` (for residual checks)."""
        x = np.asarray(x, dtype=float)
        out = np.zeros((self.n,) + x.shape[1:])
        shape = (-1,) + (1,) * (x.ndim - 1)
        for o, i, v in self._diagonals():
            out[i] += v.reshape(shape) * x[i.start + o:i.stop + o]
        return out

    def to_dense(self):
        """The matrix as a dense array (tests and diagnostics only)."""
        a = np.zeros((self.n, self.n))
        for o, i, v in self._diagonals():
            rows = np.arange(i.start, i.stop)
            a[rows, rows + o] = v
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
