"""Least-squares B-spline approximation of points (Piegl & Tiller §9.4.1), polyfit.

:func:`approximate_curve` fits a clamped B-spline with a chosen number of poles and degree to
``M`` points: minimise ``sum_k w_k |C(u_k) - Q_k|^2`` (the course report's weighted least
squares, docs/methods.md#lsq-approximate; Piegl & Tiller (9.63)-(9.67)) with the parameters
``u_k`` from any parameterisation of the curve core (:mod:`nurbs_wb.core.parameterisation`) or
given explicitly, optionally with the end points interpolated (``P_0 = Q_0``, ``P_{n} = Q_M``,
P&T (9.63)).  Knots by the averaging technique of P&T (9.68)-(9.69) unless given (with a
well-conditioned fallback as the number of poles approaches the number of points).

The normal matrix ``N^T W N`` is banded (half-bandwidth ``p``) and symmetric positive
definite when every basis function sees data (Schoenberg-Whitney for least squares): it is
factorised by banded Cholesky (LAPACK ``pbtrf`` via ``scipy.linalg.solveh_banded``) and the
solution is refined by one step of corrected semi-normal equations, so accuracy is close
to that of a QR solve without forming a dense matrix.  When the Cholesky factorisation
breaks down (condition near ``1/eps``) the system is solved by ``numpy.linalg.lstsq``
instead and reported as ill-conditioned.

:func:`polyfit` is MATLAB's ``polyfit``/``polyval`` (1-D polynomial least squares of the
course report, docs/methods.md#lsq-polyfit), solved by QR on the scaled Vandermonde matrix.
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np
from scipy.linalg import LinAlgError, cho_solve_banded, cholesky_banded

from nurbs_wb.core import methods as _methods
from nurbs_wb.core.banded import ILL_CONDITIONED as MATRIX_ILL_CONDITIONED
from nurbs_wb.core.banded import MISS_TOLERANCE, data_size
from nurbs_wb.core.basis import collocation_rows
from nurbs_wb.core.limits import check_coordinates
from nurbs_wb.core.bspline import BSplineCurve, validate_knots
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.deprecation import renamed_field, renamed_module_names, renamed_options
from nurbs_wb.errors import InputError, SingularSystemError


@dataclass
class ApproximationRecord:
    """What a least-squares fit produced, besides the curve."""
    parameters: np.ndarray             # (M,) data parameters used
    knots: np.ndarray                  # flat knot vector
    residuals: np.ndarray              # (M,) distances |C(u_k) - Q_k|
    max_residual: float
    rms_residual: float
    n_poles: int
    degree: int
    parameterisation: str              # the method, or "given" for explicit parameters
    interpolate_ends: bool
    weighted: bool
    warnings: List[BuildWarning] = field(default_factory=list)
    knot_method: str = "given"         # the knot rule used, or "given"
    #: 0-based segments that took the fallback magnitudes (``strict=False``,
    #: docs/methods.md#decision-w-fallback)
    fallback_segments: List[int] = field(default_factory=list)
    params = renamed_field("parameters")
    method = renamed_field("parameterisation")

    def summary(self):
        return ("%d poles, degree %d, %s parameters%s: max residual %.3g, RMS %.3g"
                % (self.n_poles, self.degree, self.parameterisation,
                   ", ends interpolated" if self.interpolate_ends else "",
                   self.max_residual, self.rms_residual))


def _points(points):
    try:
        Q = np.asarray(points, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError("points must be a numeric (M, 3) array: %s" % exc)
    if Q.ndim != 2 or Q.shape[1] not in (2, 3):
        raise InputError("points must be an (M, 2) or (M, 3) array")
    if not np.all(np.isfinite(Q)):
        raise InputError("points contain NaN or inf")
    check_coordinates(Q)
    if Q.shape[1] == 2:
        Q = np.hstack([Q, np.zeros((Q.shape[0], 1))])
    return Q


def averaged_knots(params, n_poles, degree):
    """Clamped knots for least squares by averaging, Piegl & Tiller (9.68)-(9.69).

    ``d = M / (n - p)`` for ``M`` parameters and ``n`` poles; interior knot ``j``
    (``j = 1 .. n-p-1``) is ``(1 - a) u_{i-1} + a u_i`` with ``i = int(j d)``,
    ``a = j d - i``.  Every knot span then holds at least one parameter.
    """
    u = np.asarray(params, dtype=float)
    M, n, p = len(u), int(n_poles), int(degree)
    j = np.arange(1, n - p)
    d = M / float(n - p)
    i = np.floor(j * d).astype(int)
    a = j * d - i
    inner = (1.0 - a) * u[i - 1] + a * u[np.minimum(i, M - 1)]
    return np.concatenate([np.full(p + 1, u[0]), inner, np.full(p + 1, u[-1])])


def resampled_averaged_knots(params, n_poles, degree):
    """Clamped knots by averaging ``p`` consecutive *resampled* parameters (P&T (9.8)).

    The ``M`` parameters are linearly resampled to ``n`` values (by index) and the
    interpolation averaging rule (9.8) is applied to those.  For ``n = M`` these are
    exactly the interpolation knots; unlike (9.68) they stay well conditioned when ``n``
    approaches ``M`` (measured: collocation condition 5-15 for 60 points and 5..60 poles,
    where (9.68) reaches 1e8 at 55 poles).
    """
    u = np.asarray(params, dtype=float)
    M, n, p = len(u), int(n_poles), int(degree)
    r = np.interp(np.linspace(0.0, M - 1.0, n), np.arange(M), u)
    c = np.concatenate([[0.0], np.cumsum(r)])
    means = (c[p:] - c[:-p]) / p                  # n - p + 1 windows
    return np.concatenate([np.full(p + 1, u[0]), means[1:-1], np.full(p + 1, u[-1])])


def auto_knots(params, n_poles, degree):
    """The first choice of ``auto``: (9.68) (:func:`averaged_knots`), or the resampled
    rule for as many poles as points; :func:`approximate_curve` moves to the resampled
    rule when (9.68) turns out ill-conditioned."""
    if int(n_poles) == len(params):
        return resampled_averaged_knots(params, n_poles, degree)
    return averaged_knots(params, n_poles, degree)


KNOT_METHODS = _methods.ids("knots", scope="approx")
#: ``auto`` leaves (9.68) when the normal matrix's condition estimate exceeds this
#: (i.e. the collocation matrix's exceeds about 1e5)
ILL_CONDITIONED = 1e10


@renamed_options(old_positional=("method", "tangents", "params", "normalise"),
                 renamed={"method": "parameterisation", "params": "parameters"})
def data_parameters(points, *, parameterisation="CL", tangents=None, parameters=None,
                    normalise=True, tangent_method="circle"):
    """Parameters of the data: explicit ``parameters`` (normalised to [0, 1] unless
    ``normalise`` is False) or those of ``parameterisation`` (tangents estimated with
    ``tangent_method`` where it needs them and none are given)."""
    return _parameter_record(_points(points), parameterisation, tangents, parameters,
                             normalise, tangent_method, strict=True).parameters


def _parameter_record(Q, parameterisation, tangents, parameters, normalise, tangent_method,
                      strict):
    """The :class:`~nurbs_wb.core.parameterisation.ParameterRecord` of
    :func:`data_parameters` (``strict=False``: a W method's undefined segments take the
    fallback magnitudes, with its warning and ``fallback`` mask,
    docs/methods.md#decision-w-fallback)."""
    from nurbs_wb.core.parameterisation import ParameterRecord
    if parameters is not None:
        u = np.asarray(parameters, dtype=float).ravel()
        if u.shape != (Q.shape[0],) or not np.all(np.isfinite(u)):
            raise InputError("need one finite parameter per point (%d), got %d"
                             % (Q.shape[0], u.size))
        if np.any(np.diff(u) < 0) or u[-1] <= u[0]:
            raise InputError("parameters must be non-decreasing and not all equal")
        return ParameterRecord(parameters=(u - u[0]) / (u[-1] - u[0]) if normalise else u)
    from nurbs_wb.core.interpolate import unit_tangents
    from nurbs_wb.core.parameterisation import parameterise
    rec = _methods.get("param", parameterisation)
    if Q.shape[0] > 1 and np.any(np.linalg.norm(np.diff(Q, axis=0), axis=1) == 0):
        raise InputError("consecutive points coincide; remove duplicates before fitting")
    if tangents is not None or rec.needs_tangents:
        # validated, normalised or estimated
        tangents = unit_tangents(Q, tangents=tangents, tangent_method=tangent_method)[0]
    res = parameterise(Q, parameterisation=rec.id, tangents=tangents, strict=strict)
    res.parameters = np.asarray(res.parameters, dtype=float)
    return res


def _whole_number(what, v):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) and not (
            isinstance(v, (float, np.floating)) and float(v).is_integer()):
        raise InputError("%s must be a whole number, got %s" % (what, v))


def _checked_sizes(Q, n_poles, degree):
    for what, v in (("degree", degree), ("n_poles", n_poles)):
        _whole_number(what, v)
    M, p, n = Q.shape[0], int(degree), int(n_poles)
    if p < 1:
        raise InputError("degree must be at least 1 (got %d)" % p)
    if M < p + 1:
        raise InputError("a degree-%d curve needs at least %d data points, got %d; lower "
                         "the degree or give more points" % (p, p + 1, M))
    if n < p + 1:
        raise InputError("a degree-%d curve needs at least %d poles (got %d)" % (p, p + 1, n))
    if n > M:
        raise InputError("least squares needs at least as many points as poles: %d points, "
                         "%d poles; reduce the number of poles" % (M, n))
    return M, p, n


def _checked_weights(weights, M):
    if weights is None:
        return np.ones(M)
    w = np.asarray(weights, dtype=float).ravel()
    if w.shape != (M,) or not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise InputError("need one finite positive weight per point (%d)" % M)
    return w


@renamed_options(old_positional=("degree", "method", "params", "tangents", "weights",
                                 "interpolate_ends", "knots", "knot_method"),
                 renamed={"method": "parameterisation", "params": "parameters",
                          "knot_method": "knots"})
def approximate_curve(points, n_poles, *, degree=3, parameterisation="CL", parameters=None,
                      tangents=None, weights=None, interpolate_ends=True, knots="auto",
                      tangent_method="circle", strict=True):
    """Least-squares B-spline with ``n_poles`` poles of ``degree`` through ``points``
    -> ``(BSplineCurve, ApproximationRecord)``.

    ``parameterisation`` names a parameterisation (ES, CL, Cent, ... of the curve core)
    unless ``parameters`` gives the parameters; ``weights`` (M,) > 0 weight the squared
    distances; ``interpolate_ends`` pins the first/last pole on the first/last point;
    ``knots``: a flat clamped knot vector on the parameter range (explicit ``parameters``
    are then used as given, not normalised), or a least-squares knot rule (kind
    ``knots``, scope ``approx`` of :mod:`nurbs_wb.core.methods`): ``"averaged-ls"`` =
    P&T (9.68); ``"resampled"`` = :func:`resampled_averaged_knots`; ``"auto"``
    (default) = (9.68), switching to the resampled rule (with a warning in the record)
    when (9.68) makes the system ill-conditioned, which happens as ``n_poles`` approaches
    the number of points, and for ``n_poles = M`` (then the fit is the interpolant with
    the knots (9.8)).  ``strict``: True (default) -- a W method undefined on some segment
    raises ``MethodDomainError``; False -- those segments take the fallback magnitudes,
    listed in ``record.fallback_segments`` with a warning
    (docs/methods.md#decision-w-fallback), as the interpolated curve does.
    """
    Q = _points(points)
    M, p, n = _checked_sizes(Q, n_poles, degree)
    given = knots is not None and not isinstance(knots, str)
    par = _parameter_record(Q, parameterisation, tangents, parameters, not given,
                            tangent_method, bool(strict))
    u = par.parameters
    rule = None if given else _methods.get("knots", knots or "auto", scope="approx")
    warnings = list(par.warnings)
    if given:
        U = validate_knots(p, knots, n)
        if U[p] > u[0] + 1e-12 or U[n] < u[-1] - 1e-12:
            raise InputError("the knot vector's domain [%g, %g] must contain the parameters"
                             % (U[p], U[n]))
        if interpolate_ends and (abs(U[p] - u[0]) > 1e-12 * max(1.0, abs(u[0])) or
                                 abs(U[n] - u[-1]) > 1e-12 * max(1.0, abs(u[-1]))):
            raise InputError("interpolate_ends pins the end poles on the end points, which "
                             "needs the knot vector's domain [%g, %g] to start and end at the "
                             "first and last parameters (%g, %g); give such knots or "
                             "interpolate_ends=False" % (U[p], U[n], u[0], u[-1]))
    else:
        U = rule.function(u, n, p)
    w = _checked_weights(weights, M)
    first, coeffs = collocation_rows(p, U, u)
    poles, cond = _solve_lsq(first, coeffs, Q, w, n, interpolate_ends)
    knot_method = "given" if given else rule.id
    if cond > ILL_CONDITIONED and knot_method == "auto" and n != M:
        warnings.append(BuildWarning(
            "the averaging knots are ill-conditioned with %d poles for %d points "
            "(condition %.2g); used resampled averaging knots" % (n, M, cond)))
        U = resampled_averaged_knots(u, n, p)
        first, coeffs = collocation_rows(p, U, u)
        poles, cond = _solve_lsq(first, coeffs, Q, w, n, interpolate_ends)
    if cond > ILL_CONDITIONED:
        warnings.append(BuildWarning("the least-squares system is ill-conditioned "
                                     "(condition %.2g): the poles may be inaccurate; use "
                                     "fewer poles" % cond))
    curve = BSplineCurve(p, U, poles)
    res = np.linalg.norm(curve.evaluate(u) - Q, axis=1)
    size = data_size(Q)
    if interpolate_ends and max(res[0], res[-1]) > MISS_TOLERANCE * size:
        raise SingularSystemError("the fit misses its pinned end points by %.3g of the data "
                                  "size; use other knots or interpolate_ends=False"
                                  % (max(res[0], res[-1]) / size))
    rec = ApproximationRecord(
        parameters=u, knots=U, residuals=res, max_residual=float(res.max()),
        rms_residual=float(np.sqrt(np.mean(res ** 2))), n_poles=n, degree=p,
        parameterisation="given" if parameters is not None else
        _methods.get("param", parameterisation).id,
        interpolate_ends=bool(interpolate_ends), weighted=weights is not None,
        warnings=warnings, knot_method=knot_method,
        fallback_segments=par.fallback_segments())
    return curve, rec


def _solve_lsq(first, coeffs, Q, w, n, fix_ends):
    """Poles minimising ``sum w_k |sum_j N_j(u_k) P_j - Q_k|^2`` (banded normal equations).

    Returns ``(poles, condition)`` with an estimate of the normal matrix's 2-norm
    condition number (:func:`_condition_estimate`).
    """
    p1 = coeffs.shape[1]
    cols = first[:, None] + np.arange(p1)[None, :]
    P, coeffs, rhs, lo, hi = _pinned_ends(cols, coeffs, Q, n, fix_ends)
    nu = hi - lo
    if nu == 0:
        return P, 1.0
    loc = cols - lo                                   # column in the unknown vector
    keep = (loc >= 0) & (loc < nu)
    coeffs = np.where(keep, coeffs, 0.0)
    loc = np.clip(loc, 0, nu - 1)
    sw = np.sqrt(w)[:, None]
    A = coeffs * sw                                   # rows of sqrt(W) N
    b = rhs * sw
    ab = _normal_band(A, loc, nu, lo)
    try:
        x, cond = _cholesky_refined(ab, A, loc, b, nu)
        ok = np.all(np.isfinite(x)) and _normal_equations_hold(A, loc, b, x, nu)
    except LinAlgError:
        ok = False
    if not ok:
        # the normal matrix is numerically indefinite or too ill-conditioned for the
        # normal equations (its condition squares that of sqrt(W) N): solve
        # sqrt(W) N x = sqrt(W) Q by QR/SVD instead
        x, cond = _lstsq_fallback(A, loc, b, nu)
        if not (np.all(np.isfinite(x)) and _normal_equations_hold(A, loc, b, x, nu)):
            raise SingularSystemError(
                "the least-squares system is too ill-conditioned to solve (condition about "
                "%.2g): its normal equations do not hold; use fewer poles or other knots"
                % cond)
    P[lo:hi] = x
    return P, cond


def _normal_equations_hold(A, loc, b, x, nu):
    """Whether the least-squares solution ``x`` satisfies its normal equations
    ``A^T (b - A x) = 0`` to :data:`~nurbs_wb.core.banded.MISS_TOLERANCE` of
    ``|A|^T (|b| + |A| |x|)`` (docs/methods.md#decision-checked-solves)."""
    with np.errstate(all="ignore"):
        r = b - np.einsum("kj,kjd->kd", A, x[loc])
        g = _transpose_apply(A, loc, r, nu)
        scale = _transpose_apply(np.abs(A), loc, np.abs(b) + np.einsum(
            "kj,kjd->kd", np.abs(A), np.abs(x)[loc]), nu)
    return bool(np.all(np.abs(g) <= MISS_TOLERANCE * scale + np.finfo(float).tiny))


def _transpose_apply(A, loc, r, nu):
    """``A^T r`` for the sparse rows ``A`` at columns ``loc``; ``r`` (M, d)."""
    out = np.zeros((nu, r.shape[1]))
    np.add.at(out, loc.ravel(), (A[:, :, None] * r[:, None, :]).reshape(-1, r.shape[1]))
    return out


def _pinned_ends(cols, coeffs, Q, n, fix_ends):
    """``(poles, coeffs, rhs, lo, hi)``: with ``fix_ends`` the first and last pole are the
    end points and move to the right-hand side; the unknowns are poles ``lo .. hi-1``."""
    coeffs = coeffs.copy()
    rhs = Q.copy()
    P = np.zeros((n, Q.shape[1]))
    if not fix_ends:
        return P, coeffs, rhs, 0, n
    P[0], P[-1] = Q[0], Q[-1]
    for end in (0, n - 1):
        mask = cols == end
        rhs -= (coeffs * mask).sum(axis=1)[:, None] * P[end]
        coeffs[mask] = 0.0
    return P, coeffs, rhs, 1, n - 1


def _normal_band(A, loc, nu, lo):
    """Upper band storage of ``A^T A`` (half-bandwidth p); a pole without data in its
    support (zero diagonal) is named in a :class:`SingularSystemError`."""
    p1 = A.shape[1]
    bw = p1 - 1
    ab = np.zeros((bw + 1, nu))
    for a in range(p1):
        for c in range(a, p1):
            np.add.at(ab, (bw + a - c, loc[:, c]), A[:, a] * A[:, c])
    diag = ab[bw]
    if np.any(diag <= 0.0):
        j = int(np.flatnonzero(diag <= 0.0)[0]) + lo
        raise SingularSystemError(
            "pole %d has no data point in its support: use fewer poles or other knots "
            "(each knot span needs data)" % (j + 1))
    return ab


def _cholesky_refined(ab, A, loc, b, nu):
    """Banded Cholesky solve of the normal equations plus one step of corrected
    semi-normal equations -> ``(x, condition estimate)`` (``LinAlgError`` on breakdown)."""
    def apply(x):                                     # A @ x for x (nu, d)
        return np.einsum("kj,kjd->kd", A, x[loc])

    def apply_t(r):                                   # A^T @ r
        return _transpose_apply(A, loc, r, nu)

    chol = cholesky_banded(ab, lower=False, check_finite=False)
    x = cho_solve_banded((chol, False), apply_t(b), check_finite=False)
    x = x + cho_solve_banded((chol, False), apply_t(b - apply(x)), check_finite=False)
    return x, _condition_estimate(ab, chol)


def _lstsq_fallback(A, loc, b, nu):
    """Least-squares solution of the (M, nu) system with rows ``A`` at columns ``loc``
    (``numpy.linalg.lstsq``, SVD) and the condition of its normal matrix, used when the
    banded Cholesky of the normal equations breaks down.  Raises
    :class:`SingularSystemError` when the system is rank deficient."""
    dense = np.zeros((A.shape[0], nu))
    np.add.at(dense, (np.repeat(np.arange(A.shape[0]), A.shape[1]), loc.ravel()), A.ravel())
    x, _, rank, sv = np.linalg.lstsq(dense, b, rcond=None)
    if rank < nu:
        raise SingularSystemError(
            "the least-squares system is singular: some knot span holds no data; use "
            "fewer poles or the averaging knots")
    return x, float((sv[0] / sv[-1]) ** 2)


def _condition_estimate(ab, chol, iterations=8):
    """Condition of the SPD banded matrix ``ab``: Gershgorin bound of the largest
    eigenvalue over the smallest one from inverse iteration with the Cholesky factor."""
    bw, n = ab.shape[0] - 1, ab.shape[1]
    rows = np.zeros(n)
    for k in range(min(bw, n - 1) + 1):           # diagonal offset k: entries N[j-k, j]
        v = np.abs(ab[bw - k, k:])
        rows[:n - k] += v
        if k:
            rows[k:] += v
    x = np.cos(np.arange(n) * 2.3) + 1.5          # deterministic, not an eigenvector
    lam_inv = 0.0
    for _ in range(iterations):
        x = x / np.linalg.norm(x)
        y = cho_solve_banded((chol, False), x, check_finite=False)
        lam_inv = float(np.linalg.norm(y))
        x = y
    return float(rows.max() * lam_inv) if np.isfinite(lam_inv) else np.inf


# -- polynomial least squares (MATLAB polyfit / polyval) --------------------------------


@dataclass
class PolyFit:
    """``polyfit`` result: coefficients highest power first (MATLAB order)."""
    coefficients: np.ndarray
    residuals: np.ndarray
    max_residual: float
    rms_residual: float
    degree: int
    #: an ill-conditioned fit (Vandermonde condition above 1e8) says so here
    warnings: List[BuildWarning] = field(default_factory=list)

    def __call__(self, x):
        return polyval(self.coefficients, x)


def polyfit(x, y, degree, weights=None):
    """Weighted polynomial least squares: minimise ``sum w_i (f(x_i) - y_i)^2``.

    QR (``numpy.linalg.lstsq``) on the Vandermonde matrix of the centred and scaled
    abscissae, coefficients converted back to powers of ``x`` (highest first).  The
    problem must not be under-determined: ``len(x) >= degree + 1``.
    """
    x = np.asarray(x, dtype=float).ravel()
    y = np.asarray(y, dtype=float).ravel()
    deg = int(degree)
    if x.shape != y.shape or x.size == 0:
        raise InputError("x and y must be non-empty and of equal length")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise InputError("x and y must be finite")
    check_coordinates(np.stack([x, y], axis=1), "x and y")
    if deg < 0:
        raise InputError("the degree must be >= 0")
    if len(np.unique(x)) < deg + 1:
        raise InputError("degree %d needs at least %d distinct x values (got %d): the problem "
                         "is under-determined" % (deg, deg + 1, len(np.unique(x))))
    w = np.ones_like(x) if weights is None else np.asarray(weights, dtype=float).ravel()
    if w.shape != x.shape or np.any(w <= 0) or not np.all(np.isfinite(w)):
        raise InputError("need one finite positive weight per point")
    mu, sigma = x.mean(), (x.std() or 1.0)
    z = (x - mu) / sigma
    V = np.vander(z, deg + 1)
    sw = np.sqrt(w)
    Vw, yw = V * sw[:, None], y * sw
    cz, _, rank, sv = np.linalg.lstsq(Vw, yw, rcond=None)
    with np.errstate(all="ignore"):
        g = Vw.T @ (yw - Vw @ cz)
        scale = np.abs(Vw).T @ (np.abs(yw) + np.abs(Vw) @ np.abs(cz))
    if rank < deg + 1 or not np.all(np.abs(g) <= MISS_TOLERANCE * scale):
        raise SingularSystemError(
            "polynomial least squares of degree %d is numerically singular on these x "
            "values (rank %d of %d: some x values are too close together relative to their "
            "spread); use a lower degree or rescale x" % (deg, rank, deg + 1))
    # expand sum_k cz_k ((x - mu)/sigma)^(deg-k) into powers of x
    poly = np.poly1d([0.0])
    base = np.poly1d([1.0 / sigma, -mu / sigma])
    for k, c in enumerate(cz):
        poly = poly + c * base ** (deg - k)
    coef = np.concatenate([np.zeros(deg + 1 - len(poly.coeffs)), poly.coeffs])
    res = np.abs(np.polyval(cz, z) - y)
    warnings = []
    cond = float(sv[0] / sv[-1]) if sv[-1] > 0 else float("inf")
    if cond > MATRIX_ILL_CONDITIONED:
        warnings.append(BuildWarning(
            "polynomial least squares of degree %d is ill-conditioned (condition %.1e): the "
            "x values cluster relative to their spread, so the residuals carry round-off "
            "of about %.1e of the y values; use a lower degree or fit the clusters "
            "separately" % (deg, cond, cond * np.finfo(float).eps)))
    return PolyFit(coefficients=coef, residuals=res, max_residual=float(res.max()),
                   rms_residual=float(np.sqrt(np.mean(res ** 2))), degree=deg,
                   warnings=warnings)


def polyval(coefficients, x):
    """MATLAB ``polyval``: evaluate coefficients (highest power first) at ``x``."""
    return np.polyval(np.asarray(coefficients, dtype=float), np.asarray(x, dtype=float))


#: The report's polyfit example (degree 4 on 5 points: it interpolates).
REPORT_POLYFIT_X = np.array([-55.0, -25.0, 5.0, 35.0, 65.0])
REPORT_POLYFIT_Y = np.array([-3.25, -3.2, -3.02, -3.32, -3.1])


__getattr__ = renamed_module_names(globals(), {"ApproxRecord": "ApproximationRecord"})
