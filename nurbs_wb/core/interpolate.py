"""Global curve interpolation (thesis Ch.2-3, (2.1)-(2.8)): the public entry point.

The methods are described in docs/methods.md#interpolation.

>>> import numpy as np
>>> from nurbs_wb.core.interpolate import interpolate_curve
>>> pts = [[np.cos(a), np.sin(a), 0.0] for a in np.linspace(0, np.pi, 6)]
>>> curve, record = interpolate_curve(pts)            # W1 + FO, natural knots, cubic
>>> record.parameterisation, record.magnitudes, record.tangent_source
('W1', 'FO', 'estimated:circle')
>>> curve, record = interpolate_curve(pts, parameterisation="CL", magnitudes="TCL")
>>> curve, record = interpolate_curve(pts, closed=True)   # periodic, C2 at the seam

Building blocks, reusable by the surface code:

* :func:`curve_system` -> ``(BandedSystem, knots)`` factorised once; its
  right-hand side layout is :func:`assemble_rhs`: constrained rows are
  ``[Q_0, C_u(0), Q_1 .. Q_{N-2}, C_u(1), Q_{N-1}]`` (thesis (2.6)-(2.8), the derivative
  rows second and penultimate), unconstrained rows are the points.  Any trailing
  shape is allowed, e.g. ``(N, 3 * rows)`` to solve many curves at once.
* :func:`periodic_system` -> ``(PeriodicSystem, knots)`` for closed curves
  (cyclic banded; a zig-zag reordering makes it an ordinary :class:`BandedSystem`,
  no dense inverse); RHS = the ``N`` distinct points.
* :func:`interpolate_with_parameters` -> :class:`BSplineCurve` for given parameters.
"""
from dataclasses import dataclass, field, replace as _replace
from typing import List, Optional

import numpy as np

from nurbs_wb.core import knots as _knots
from nurbs_wb.core import magnitudes as _mag
from nurbs_wb.core import constraints as _cons
from nurbs_wb.core import methods as _methods
from nurbs_wb.core import parameterisation as _par
from nurbs_wb.core.banded import BandedSystem, data_size
from nurbs_wb.core.basis import basis_functions, collocation_rows
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.constraints import ConstraintRecord
from nurbs_wb.core.limits import check_coordinates
from nurbs_wb.core.point_numbers import current_numbering, numbered_as_given, \
    point_number, seam_numbering, segment_points
from nurbs_wb.core.pole_spread import spread_warnings
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.core.tangents import estimate_tangents_with_warnings
from nurbs_wb.deprecation import renamed_field, renamed_module_names, renamed_options
from nurbs_wb.errors import InputError


@dataclass
class CurveRecord:
    """How an interpolated curve was built (everything needed to explain or rebuild it)."""
    parameterisation: str
    magnitudes: Optional[str]           # None when no end derivatives are imposed
    knot_method: str                    # "natural" | "averaged" | "uniform" | "given" | "periodic"
    degree: int
    constrained: bool
    closed: bool
    parameters: np.ndarray              # (N,) open, (N+1,) closed (last = 1)
    knots: np.ndarray                   # flat
    tau0: Optional[float] = None
    tau1: Optional[float] = None
    end_derivatives: Optional[np.ndarray] = None      # (2, 3)
    tangents: Optional[np.ndarray] = None             # unit tangents used, (N, 3)
    tangent_source: Optional[str] = None              # "given" | "estimated:circle" | ...
    warnings: List[BuildWarning] = field(default_factory=list)
    #: 0-based segments that took the fallback magnitudes (strict=False,
    #: docs/methods.md#decision-w-fallback)
    fallback_segments: List[int] = field(default_factory=list)
    #: end conditions and point constraints as imposed (None: the thesis's plain
    #: constrained/unconstrained curve, docs/methods.md#constraints)
    constraints: Optional[ConstraintRecord] = None
    seam: int = 0                                     # closed: data point at parameter 0
    params = renamed_field("parameters")


# ---------------------------------------------------------------- validation
def _as_points(arr, what, n_rows=None, allow_nan_rows=False):
    try:
        a = np.array(arr, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError("%s must be a numeric (N, 3) array: %s" % (what, exc))
    if a.ndim != 2 or a.shape[1] not in (2, 3):
        raise InputError("%s must have shape (N, 2) or (N, 3), got %r" % (what, a.shape))
    if n_rows is not None and a.shape[0] != n_rows:
        raise InputError("%s must have %d rows, got %d" % (what, n_rows, a.shape[0]))
    if a.shape[1] == 2:
        a = np.hstack([a, np.zeros((a.shape[0], 1))])
    if not np.isfinite(a.sum()) and not np.isfinite(a).all():
        finite = np.isfinite(a)
        ok = np.all(finite, axis=1) | (allow_nan_rows & np.all(np.isnan(a), axis=1))
        if not np.all(ok):
            raise InputError("%s row %d contains NaN or inf%s" % (
                what, int(np.flatnonzero(~ok)[0]) + 1,
                " (a whole row of NaN means 'estimate')" if allow_nan_rows else ""))
    return a


def repeated_points(points, tol=None):
    """Boolean mask of the data points that repeat the point before them (closer than
    ``tol``; default: the coincidence tolerance of :func:`validate_points`)."""
    Q = _as_points(points, "points")
    repeat = np.zeros(len(Q), dtype=bool)
    if len(Q) < 2:
        return repeat
    if tol is None:
        tol = 1e-12 * max(float(Q.max()), -float(Q.min()), np.finfo(float).tiny)
    repeat[1:] = _par.row_norms(np.diff(Q, axis=0)) <= tol
    return repeat


def drop_repeated_points(points, tol=None, repeat=None):
    """``(points, warnings)``: the data points without those that repeat the point before
    them (:func:`repeated_points`, or the mask ``repeat`` already found), and one
    :class:`BuildWarning` naming the dropped points, counting from 1 in the order given.
    All points the same: :class:`InputError`."""
    Q = _as_points(points, "points")
    if len(Q) < 2:
        return Q, []
    repeat = repeated_points(Q, tol) if repeat is None else np.asarray(repeat, dtype=bool)
    if not repeat.any():
        return Q, []
    if repeat[1:].all():
        raise InputError("all %d points coincide: give at least 2 distinct points"
                         % len(Q))
    dropped = np.flatnonzero(repeat) + 1
    shown = ", ".join(str(int(k)) for k in dropped[:10])
    more = " and %d more" % (len(dropped) - 10) if len(dropped) > 10 else ""
    text = ("point %s repeats the point before it and was dropped" % shown
            if len(dropped) == 1 else
            "points %s%s repeat the point before them and were dropped" % (shown, more))
    return Q[~repeat], [BuildWarning(text)]


def validate_points(points, closed=False):
    """(N, 3) float array of data points, or :class:`InputError`; returns ``(Q, warnings)``.

    Closed curves: a last point equal to the first is dropped (with a warning).
    """
    return _validated_points(points, closed)[:2]


def _validated_points(points, closed):
    """:func:`validate_points` plus ``(chords (3, M), squared lengths)`` and the lengths:
    ``(Q, warnings, chord_data, lengths)``."""
    Q = check_coordinates(_as_points(points, "points"), "the points")
    warnings = []
    if Q.shape[0] < 2:
        raise InputError("at least 2 points are needed, got %d" % Q.shape[0])
    tol = 1e-12 * max(float(Q.max()), -float(Q.min()), np.finfo(float).tiny)  # ~1e-12
    if closed and Q.shape[0] > 2 and np.linalg.norm(Q[-1] - Q[0]) <= tol:
        Q = Q[:-1]
        warnings.append(BuildWarning("closed curve: the last point repeats the first and "
                                     "was dropped"))
    chord_data = _par.chord_rows(Q, closed)
    c = np.sqrt(chord_data[1])
    bad = c <= tol
    if np.any(bad):
        k = int(np.flatnonzero(bad)[0])
        raise InputError("points %d and %d coincide (%d coincident consecutive pair(s), "
                         "counting from 1); remove duplicate points"
                         % (segment_points(k, len(Q)) + (int(bad.sum()),)))
    return Q, warnings, chord_data, c


def _unit_rows(T, what):
    n = _par.row_norms(T)
    given = ~np.isnan(n)
    zero = given & ~(n > 1e-300)
    if np.any(zero):
        raise InputError("%s row %d is a zero vector; give a direction or NaN to estimate it"
                         % (what, int(np.flatnonzero(zero)[0]) + 1))
    out = T.copy()
    out[given] /= n[given, None]
    return out, n


def _check_params(params):
    """Normalised parameters: finite, strictly increasing, from 0 to 1."""
    s = np.asarray(params, dtype=float).ravel()
    if s.size < 2 or not np.all(np.isfinite(s)) or np.any(np.diff(s) <= 0):
        raise InputError("parameters must be finite and strictly increasing")
    if s[0] != 0.0 or s[-1] != 1.0:
        raise InputError("parameters must run from 0 to 1 (got %s .. %s); normalise them "
                         "or use interpolate_curve(parameters=...)" % (s[0], s[-1]))
    return s


def _check_degree(degree):
    if isinstance(degree, bool) or int(degree) != degree or degree < 1:
        raise InputError("degree must be a positive integer, got %s" % (degree,))
    return int(degree)


# ------------------------------------------------------------ open systems
def assemble_rhs(points, end_derivatives=None):
    """Right-hand side in :func:`curve_system` row order (any trailing shape).

    ``end_derivatives`` (2, ...) = ``C_u(0), C_u(1)``; None for unconstrained.
    """
    Q = np.asarray(points, dtype=float)
    if end_derivatives is None:
        return Q
    d = np.asarray(end_derivatives, dtype=float)
    return np.concatenate([Q[:1], d[:1], Q[1:-1], d[1:], Q[-1:]], axis=0)


def _natural_cubic_band(s, U):
    """Band storage ``(kl=1, ku=1, ab)`` of the constrained cubic system, or None.

    With natural knots (2.45) every interior data parameter ``s_k`` is the knot
    ``U[3+k]``, so its row has 3 non-zeros (columns ``k .. k+2``) and the matrix is
    tridiagonal.  The point rows are Cox-de Boor (Piegl & Tiller A2.2) at ``u = U[i]``
    with the terms that vanish there (``u - U[i] = 0``) dropped - the same values as
    :func:`~nurbs_wb.core.basis.basis_functions`, without a search or a (p+1)-wide array.
    The 4 end rows come from the general routines.  None if ``U`` is not natural for
    ``s``.  Its plain reference: ``band_from_rows(*system_rows(s, 3, U, True))``.
    """
    N = len(s)
    n = N + 2
    if len(U) != n + 4 or not np.array_equal(U[4:n], s[1:-1]):
        return None
    ab = np.zeros((3, n))
    if N > 2:
        u = U[4:n]                               # spans i = 4 .. n-1: s_1 .. s_{N-2}
        h = U[5:n + 1] - u                       # right[1]; left[1] = 0
        left2, right2, left3 = u - U[3:n - 1], U[6:n + 2] - u, u - U[2:n - 2]
        a0 = h * (1.0 / h)                       # degree 1: N_{i-1,1}
        a0 /= h + left2                          # degree 2: N_{i-2,2} = h a0 ...
        b1 = left2 * a0                          # ... N_{i-1,2}
        b1 /= right2 + left2                     # degree 3
        a0 *= h
        a0 /= h + left3
        np.multiply(h, a0, out=ab[2, 1:N - 1])   # N_{i-3}: sub-diagonal, rows 2 .. N-1
        diag = ab[1, 2:N]                        # N_{i-2}: diagonal
        np.multiply(left3, a0, out=diag)
        right2 *= b1
        diag += right2
        np.multiply(left2, b1, out=ab[0, 3:N + 1])   # N_{i-1}: super-diagonal
    ends = s[[0, -1]]
    f_p, c_p = basis_functions(3, U, ends, np.array([3, n - 1]))
    f_d, c_d = collocation_rows(3, U, ends, np.array([1, 1]))
    for row, first, coeffs in ((0, f_p[0], c_p[0]), (1, f_d[0], c_d[0]),
                               (n - 2, f_d[1], c_d[1]), (n - 1, f_p[1], c_p[1])):
        for j, v in enumerate(coeffs):
            off = first + j - row
            if v != 0.0:
                if abs(off) > 1:
                    return None
                ab[1 - off, row + off] = v
    return ab


@renamed_options(old_positional=("degree", "knots", "constrained", "what"))
def curve_system(parameters, *, degree=3, knots="natural", constrained=True, what=None):
    """Factorised open interpolation matrix -> ``(BandedSystem, knots)``.

    ``knots``: a method name of :data:`nurbs_wb.core.knots.KNOT_METHODS` (None =
    natural) or a flat knot vector.  Rows follow :func:`assemble_rhs`; derivative
    rows are ``N'_{i,p}(s_0)`` and ``N'_{i,p}(s_{N-1})`` (thesis (2.14)).  The
    constrained cubic with natural knots is built directly as a tridiagonal band
    (:func:`_natural_cubic_band`).  ``what`` names the system in error messages.
    """
    p = _check_degree(degree)
    s = _check_params(parameters)
    span = None
    if knots is None or isinstance(knots, str):
        U = _knots.make_knots(s, p, knots or "natural", constrained)
        if (knots or "natural") == "natural":
            span = _knots.natural_spans(len(s), p, constrained)
    else:
        U = np.asarray(knots, dtype=float)
        _knots.check_schoenberg_whitney(s, p, U, constrained)
    what = what or "%s degree-%d interpolation system" % (
        "constrained" if constrained else "unconstrained", p)
    hint = _knots.ill_conditioning_hint(knots)
    if constrained and p == 3:
        ab = _natural_cubic_band(s, U)
        if ab is not None:
            return BandedSystem.from_band(1, 1, ab, what, hint), U
    return BandedSystem(*system_rows(s, p, U, constrained, span), what, hint), U


def system_rows(params, degree, knots, constrained, span=None):
    """The rows ``(first_cols, coeffs)`` of the open interpolation matrix in
    :func:`assemble_rhs` order: basis values at the data parameters and, if constrained,
    the derivative rows second and penultimate.  (Also the plain reference of
    :func:`_natural_cubic_band`: ``band_from_rows(*system_rows(...))``.)"""
    s, p, U = np.asarray(params, dtype=float), int(degree), np.asarray(knots, dtype=float)
    first, coeffs = basis_functions(p, U, s, span)
    if constrained:
        f_d, c_d = collocation_rows(p, U, s[[0, -1]], np.array([1, 1]))
        first = np.concatenate([first[:1], f_d[:1], first[1:-1], f_d[1:], first[-1:]])
        coeffs = np.concatenate([coeffs[:1], c_d[:1], coeffs[1:-1], c_d[1:], coeffs[-1:]])
    return first, coeffs


@renamed_options(old_positional=("degree", "knots", "end_derivatives"))
def interpolate_with_parameters(points, parameters, *, degree=3, knots=None,
                                end_derivatives=None):
    """Open interpolant of ``points`` at ``parameters`` -> :class:`BSplineCurve`.

    Constrained (thesis (2.6)-(2.8)) when ``end_derivatives`` (2, 3) is given,
    otherwise unconstrained (2.1)-(2.5).  ``knots`` as in :func:`curve_system`.
    """
    Q = np.asarray(points, dtype=float)
    constrained = end_derivatives is not None
    system, U = curve_system(parameters, degree=degree, knots=knots, constrained=constrained)
    poles = system.solve(assemble_rhs(Q, end_derivatives), size=data_size(Q))
    return BSplineCurve(degree, U, poles)


# --------------------------------------------------------------- periodic
def zigzag_positions(n):
    """Position of index ``i`` in the order ``0, n-1, 1, n-2, 2, ...``.

    Applied to the rows and columns of a cyclic banded matrix (half-bandwidth b)
    it gives an ordinary banded matrix (half-bandwidth <= 2b + 1).
    """
    i = np.arange(n)
    return np.where(i < (n + 1) // 2, 2 * i, 2 * (n - 1 - i) + 1)


class PeriodicSystem:
    """Cyclic banded matrix, factorised once as a :class:`BandedSystem` after a
    zig-zag reordering of rows and columns (:func:`zigzag_positions`); no dense
    inverse, linear cost.  ``solve(rhs)`` takes and returns the original order.
    """

    def __init__(self, first_cols, coeffs, what="periodic interpolation system"):
        coeffs = np.asarray(coeffs, dtype=float)
        n, w = coeffs.shape
        self.n = n
        self._pos = zigzag_positions(n)
        cols = self._pos[(np.asarray(first_cols)[:, None] + np.arange(w)[None, :]) % n]
        lo = cols.min(axis=1)
        width = int((cols.max(axis=1) - lo).max()) + 1
        band = np.zeros((n, width))
        band[self._pos[:, None], cols - lo[:, None]] = coeffs
        first = np.empty(n, dtype=int)
        first[self._pos] = lo
        self._system = BandedSystem(first, band, what,
                                    "nearly coincident or very unevenly spaced points "
                                    "cause this; use a chord-length parameterisation or "
                                    "spread the points more evenly")

    @property
    def warnings(self):
        """The ill-conditioning warnings of the checked solves (:class:`BandedSystem`)."""
        return self._system.warnings

    def solve(self, rhs, *, size=None, check=True):
        """Solve for ``rhs`` (n,) or (n, k) in the original row order (checked as
        :meth:`BandedSystem.solve`)."""
        rhs = np.asarray(rhs, dtype=float)
        permuted = np.empty_like(rhs)
        permuted[self._pos] = rhs
        return self._system.solve(permuted, size=size, check=check)[self._pos]


@renamed_options(old_positional=("degree",))
def periodic_system(parameters, *, degree=3):
    """Periodic interpolation matrix -> ``(PeriodicSystem, unwrapped knots)``.

    ``parameters``: ``N + 1`` closed-curve parameters; unknowns: the ``N`` distinct poles
    (the curve repeats the first ``p``).  See :func:`nurbs_wb.core.knots.periodic_knots`.
    """
    p = _check_degree(degree)
    s = _check_params(parameters)
    U = _knots.periodic_knots(s, p)
    sites = s[:-1].copy()
    sites[sites < U[p]] += 1.0                   # even degree: s_0 lies at u = 1
    first, coeffs = basis_functions(p, U, sites)
    return PeriodicSystem(first, coeffs), U


@renamed_options(old_positional=("degree",))
def interpolate_periodic(points, parameters, *, degree=3):
    """Closed periodic interpolant (C^{p-1} everywhere, also at the seam) -> BSplineCurve."""
    return _periodic_curve(points, parameters, degree)[0]


def _periodic_curve(points, parameters, degree):
    """:func:`interpolate_periodic` and the warnings of its checked solve."""
    Q = np.asarray(points, dtype=float)
    system, U = periodic_system(parameters, degree=degree)
    P = system.solve(Q, size=data_size(Q))
    return BSplineCurve(degree, U, np.vstack([P, P[:degree]]), periodic=True), system.warnings


# ------------------------------------------------------------ entry point
def _tangent_field(Q, tangents, end_tangents, closed, method, warnings, chord_data=None):
    """Unit tangents at every point: given rows override estimates -> ``(T, source)``."""
    N = Q.shape[0]
    if tangents is None and (end_tangents is None or closed):
        est, w = estimate_tangents_with_warnings(Q, tangent_method=method, closed=closed,
                                                 chord_data=chord_data)
        warnings.extend(w)
        return est, "estimated:%s" % method
    T = np.full((N, 3), np.nan)
    if tangents is not None:
        T = _unit_rows(_as_points(tangents, "tangents", N, allow_nan_rows=True), "tangents")[0]
    if end_tangents is not None and not closed:
        E = _unit_rows(_as_points(end_tangents, "end_tangents", 2, allow_nan_rows=True),
                       "end_tangents")[0]
        for row, e in zip((0, N - 1), E):
            if not np.isnan(e[0]):
                T[row] = e
    missing = np.isnan(T[:, 0])
    if not np.any(missing):
        return T, "given"
    est, w = estimate_tangents_with_warnings(Q, tangent_method=method, closed=closed)
    warnings.extend(w)
    T[missing] = est[missing]
    return T, ("estimated:%s" % method if np.all(missing) else "given+estimated:%s" % method)


@dataclass
class TangentRecord:
    """Where the unit tangents came from (``"given"``, ``"estimated:circle"``, ...) and
    the warnings of the estimate."""
    source: str
    warnings: List[BuildWarning] = field(default_factory=list)


@renamed_options(old_positional=("tangents", "method", "closed"),
                 renamed={"method": "tangent_method"})
def unit_tangents(points, *, tangents=None, tangent_method="circle", closed=False):
    """Unit tangents at every point for the W and Farin methods: the given rows
    (normalised; rows of NaN are estimated) or estimates by ``tangent_method``
    -> ``(T (N, 3), TangentRecord)``.

    Bad shapes, NaN/inf and zero rows raise :class:`InputError` (the same rules as
    :func:`interpolate_curve`).
    """
    _methods.get("tangent", tangent_method)
    Q = _validated_points(points, closed)[0]
    warnings = []
    T, source = _tangent_field(Q, tangents, None, closed, tangent_method, warnings)
    return T, TangentRecord(source, warnings)


@renamed_options(old_positional=("degree", "parameterisation", "magnitudes", "knots",
                                 "tangents", "end_tangents", "constrained", "closed",
                                 "parameters", "end_magnitudes", "tangent_method"))
def interpolate_curve(points, *, degree=3, parameterisation="W1", magnitudes="FO",
                      knots="natural", tangents=None, end_tangents=None, constrained=True,
                      closed=False, parameters=None, end_magnitudes=None,
                      tangent_method="circle", start_condition=None, end_condition=None,
                      point_constraints=None, seam=0, strict=True):
    """Interpolate ``points`` -> ``(BSplineCurve, CurveRecord)``.

    Parameters
    ----------
    points : (N, 2|3) array.
    degree : any degree the data allow (constrained: N >= max(2, p-1); unconstrained:
        N >= p+1; closed: N >= max(3, p+1) distinct points).
    parameterisation : an identifier of kind ``param`` of :mod:`nurbs_wb.core.methods`
        (default W1, the thesis recommendation).  ``parameters`` given implies Custom.
    magnitudes : an identifier of kind ``mag`` (default FO); only used for open
        constrained curves.  ``end_magnitudes`` given implies Custom; Custom without
        ``end_magnitudes`` takes the lengths of ``end_tangents``.
    knots : natural | averaged | uniform (kind ``knots``), or a flat knot vector (open).
    tangents : (N, 3) directions; rows of NaN are estimated with ``tangent_method``.
    end_tangents : (2, 3) end directions (override ``tangents`` rows 0 and N-1).
    constrained : impose end derivatives ``tau t`` (thesis (2.6)-(2.8)); else the
        parameters alone are used (the derivative information is discarded, thesis
        Ch. 3; docs/methods.md#interp-unconstrained).
    closed : periodic interpolation through all points, C^{p-1} at the seam
        (point-only methods cyclic, W family with cyclic tangents); ``constrained``
        and the magnitudes are then not used.
    tangent_method : circle | bessel (kind ``tangent``, :mod:`nurbs_wb.core.tangents`).
    start_condition, end_condition : how each end of an open curve is constrained
        (:class:`~nurbs_wb.core.constraints.EndCondition`, or ``"free"``, ``"tangent"``,
        ``"curvature"``); None: ``"tangent"`` if ``constrained`` else ``"free"``.  A
        curvature end also imposes ``C'' = tau^2 kappa`` (docs/methods.md#constraints).
    point_constraints : tangents (and optionally magnitudes and curvature vectors) imposed
        at data points: :class:`~nurbs_wb.core.constraints.PointConstraint` or
        ``(index, tangent[, magnitude[, curvature]])`` (0-based indices of ``points``).
    seam : closed curves: the index of the data point at parameter 0 (the shape does not
        depend on it, docs/methods.md#decision-closed-invariant; the record's parameters
        and the points then run from ``points[seam]``).
    strict : True (default): a W method undefined on some segment raises
        :class:`~nurbs_wb.errors.MethodDomainError`; False: those segments take the
        fallback magnitudes, listed in ``record.fallback_segments`` and a warning
        (docs/methods.md#decision-w-fallback).
    """
    p, par, magnitudes, knots = _checked_options(degree, parameterisation, magnitudes, knots,
                                                 tangent_method, parameters, end_magnitudes)
    parameterisation = par.id
    Q, warnings, chord_data, chord_lengths = _validated_points(points, closed)
    if closed and tangents is not None and len(tangents) == Q.shape[0] + 1:
        tangents = np.asarray(tangents, dtype=float)[:-1]   # matches the dropped point
    seam = _checked_seam(seam, Q.shape[0], closed)
    if seam and parameterisation == "Custom":
        raise InputError("a seam with Custom parameters is ambiguous: give the points and "
                         "their parameters from the seam point on, and seam=0")
    conditions = _cons.end_condition(start_condition, "start condition"), \
        _cons.end_condition(end_condition, "end condition")
    if closed and any(c is not None for c in conditions):
        raise InputError("a closed curve has no ends: remove start_condition/end_condition")
    pcs = _cons.point_constraints(point_constraints, Q.shape[0], closed)
    if seam:
        Q = np.roll(Q, -seam, axis=0)
        chord_data = _par.chord_rows(Q, closed)
        tangents = None if tangents is None else np.roll(np.asarray(tangents, dtype=float),
                                                         -seam, axis=0)
        pcs = sorted((_replace(c, index=(c.index - seam) % Q.shape[0]) for c in pcs),
                     key=lambda c: c.index)
    # messages about the rolled points name them as given (docs/design.md#point-numbers)
    with numbered_as_given(seam_numbering(current_numbering(), seam, Q.shape[0])):
        legacy = _legacy_ends(conditions, constrained, pcs)
        if legacy is None:
            return _spread_checked(Q, *_conditioned_curve(
                Q, p, parameterisation, magnitudes, knots, tangents, end_tangents, constrained,
                closed, parameters, end_magnitudes, tangent_method, conditions, pcs, seam,
                chord_data, float(chord_lengths.sum()), warnings, strict))
        constrained, end_tangents, end_magnitudes, magnitudes = legacy(end_tangents,
                                                                        end_magnitudes, magnitudes)
        if closed:
            constrained = False
            if end_tangents is not None:
                warnings.append(BuildWarning("end_tangents are ignored for a closed curve"))
            if Q.shape[0] < max(3, p + 1):
                raise InputError("a closed degree-%d curve needs at least %d distinct points, "
                                 "got %d" % (p, max(3, p + 1), Q.shape[0]))
        else:
            _knots.check_point_count(Q.shape[0], p, constrained)

        need_all = par.needs_tangents
        T, source = None, None
        if need_all or constrained or tangents is not None:
            T, source = _tangent_field(Q, tangents, end_tangents, closed, tangent_method, warnings,
                                       chord_data)
        res = _par.parameterise(Q, parameterisation=parameterisation, tangents=T, closed=closed,
                                parameters=parameters, chord_data=chord_data, strict=strict)
        warnings.extend(res.warnings)
        s = res.parameters
        if closed:
            curve, w = _periodic_curve(Q, s, p)
            warnings.extend(w)
            return _spread_checked(Q, curve, _with_fallback(CurveRecord(
                parameterisation, None, "periodic", p, False, True, s, curve.knots, tangents=T,
                tangent_source=source, warnings=warnings, seam=seam), res))
        system, U = curve_system(s, degree=p, knots=knots, constrained=constrained)
        knot_method = knots if isinstance(knots, str) else "given"
        if not constrained:
            keep = need_all or tangents is not None
            poles = system.solve(Q, size=data_size(Q))
            warnings.extend(system.warnings)
            return _spread_checked(Q, BSplineCurve(p, U, poles), _with_fallback(CurveRecord(
                parameterisation, None, knot_method, p, False, False, s, U,
                tangents=T if keep else None, tangent_source=source if keep else None,
                warnings=warnings), res))
        curve, record = _constrained_curve(Q, s, T, source, system, U, p, parameterisation,
                                           magnitudes, knot_method, res, end_tangents,
                                           end_magnitudes, float(chord_lengths.sum()), warnings)
        return _spread_checked(Q, curve, _with_fallback(record, res))


def _spread_checked(Q, curve, record):
    """``(curve, record)`` with a warning in the record when the poles spread far wider
    than the points ``Q`` (docs/methods.md#decision-pole-spread); the points with
    derivative rows are named in it (called inside :func:`interpolate_curve`'s numbering,
    which has the seam in it: :func:`nurbs_wb.core.point_numbers.seam_numbering`)."""
    if record.constraints is not None:
        conditioned = [k for k, _ in record.constraints.derivatives]
    else:
        conditioned = [0, len(Q) - 1] if record.constrained else []
    record.warnings.extend(spread_warnings(Q, curve.poles, record.parameters, conditioned,
                                           closed=record.closed, knots=record.knot_method))
    return curve, record


def _with_fallback(record, parameter_record):
    """``record`` with the fallback segments of ``parameter_record``."""
    record.fallback_segments = parameter_record.fallback_segments()
    return record


def _checked_seam(seam, n_points, closed):
    """The seam index (0 .. N-1) of a closed curve; 0 for open curves."""
    try:
        k = int(seam)
    except (TypeError, ValueError):
        raise InputError("seam must be a point index, got %r" % (seam,))
    if k != seam or not 0 <= k < n_points:
        raise InputError("seam must be the index of a data point (0 .. %d), got %r"
                         % (n_points - 1, seam))
    if k and not closed:
        raise InputError("seam applies to closed curves only (an open curve starts at its "
                         "first point)")
    return k


def _legacy_ends(conditions, constrained, pcs):
    """The plain (thesis) keywords ``(constrained, end_tangents rows, end_magnitudes)`` that
    build the curve the conditions describe, or None when only the general constrained
    interpolant can (a curvature end, a free and a tangent end, point constraints, one
    typed magnitude): those curves then stay exactly as before."""
    c0, c1 = conditions
    if pcs:
        return None
    if c0 is None and c1 is None:
        return lambda et, em, mag: (constrained, et, em, mag)
    default = _cons.EndCondition(1 if constrained else 0)
    c0, c1 = c0 or default, c1 or default
    if c0.order != c1.order or c0.order > 1:
        return None
    if c0.order == 0:
        return lambda et, em, mag: (False, et, em, mag)
    given = [c.magnitude is not None for c in (c0, c1)]
    if any(given) and not all(given):
        return None

    def keywords(end_tangents, end_magnitudes, magnitudes):
        rows = np.full((2, 3), np.nan)
        if end_tangents is not None:
            rows = _as_points(end_tangents, "end_tangents", 2, allow_nan_rows=True)
        for i, c in enumerate((c0, c1)):
            if c.tangent is not None:
                rows[i] = _condition_tangent(c, i)
        if all(given):
            end_magnitudes, magnitudes = [c0.magnitude, c1.magnitude], "Custom"
        if magnitudes == "Custom" and end_magnitudes is None and end_tangents is not None:
            end_magnitudes = _par.row_norms(_as_points(end_tangents, "end_tangents", 2))
        return True, (None if np.isnan(rows).all() else rows), end_magnitudes, magnitudes
    return keywords


_END_NAMES = ("start", "end")


def _condition_tangent(condition, end):
    """The direction of an end condition's tangent, or InputError for a zero one."""
    t = _cons.as_vector(condition.tangent, "the %s tangent" % _END_NAMES[end])
    if np.linalg.norm(t) <= 1e-300:
        raise InputError("the %s tangent is zero: give a direction%s" % (
            _END_NAMES[end], " (a curvature needs a tangent)" if condition.order == 2 else ""))
    return t


def _conditioned_curve(Q, p, parameterisation, magnitudes, knots, tangents, end_tangents,
                       constrained, closed, parameters, end_magnitudes, tangent_method,
                       conditions, pcs, seam, chord_data, total, warnings, strict=True):
    """The general constrained interpolant (docs/methods.md#constraints): end conditions
    free / tangent / tangent + curvature, point constraints; the parameterisation and
    the magnitude method choose the parameters and the free magnitudes as for the plain
    curve; :func:`nurbs_wb.core.constraints.hermite_interpolant` builds it."""
    N = Q.shape[0]
    if closed:
        ends = ()
    else:
        default = _cons.EndCondition(1 if constrained else 0)
        ends = tuple(c or default for c in conditions)
        for i, c in enumerate(ends):
            if c.order == 2 and p < 2:
                raise InputError("a curvature condition needs degree >= 2")
    T_in = np.full((N, 3), np.nan)
    if tangents is not None:
        T_in[:] = _as_points(tangents, "tangents", N, allow_nan_rows=True)
    if end_tangents is not None and not closed:
        et = _as_points(end_tangents, "end_tangents", 2, allow_nan_rows=True)
        for row, e in zip((0, N - 1), et):
            if not np.isnan(e[0]):
                T_in[row] = e
    for c in pcs:
        T_in[c.index] = c.tangent
    for (row, c), i in zip(zip((0, N - 1), ends), (0, 1)):
        if c.tangent is not None:
            T_in[row] = _condition_tangent(c, i)
    par = _methods.get("param", parameterisation)
    need_t = par.needs_tangents or any(c.order for c in ends)
    T, source = None, None
    if need_t or tangents is not None:
        T, source = _tangent_field(Q, T_in, None, closed, tangent_method, warnings)
    elif pcs:
        T = _unit_rows(T_in, "tangents")[0]
        source = "given"
    res = _par.parameterise(Q, parameterisation=parameterisation, tangents=T, closed=closed,
                            parameters=parameters, chord_data=chord_data, strict=strict)
    warnings.extend(res.warnings)
    s = res.parameters
    seg = res if res.a is not None else None
    given_tau = _cons.interior_magnitudes(Q, s, [c.index for c in pcs if c.magnitude is None],
                                          seg, closed)
    taus = {c.index: (c.magnitude if c.magnitude is not None else given_tau[c.index])
            for c in pcs}
    curv = {c.index: (None if c.curvature is None else
                      _cons.normal_part(c.curvature, T[c.index],
                                        "point %d" % point_number(c.index), warnings))
            for c in pcs}
    tangent_rows = {c.index: T[c.index] for c in pcs}
    orders = _cons.site_orders(N, *(c.order for c in ends), pcs) if ends else         _cons.site_orders(N, 0, 0, pcs)
    resolved = [None, None]
    if ends:
        tau_end = _end_condition_magnitudes(Q, s, T, res, ends, orders, p, knots, magnitudes,
                                            end_tangents, end_magnitudes, parameterisation,
                                            derivative_rows=_cons.derivative_rows(
                                                tangent_rows, taus, curv),
                                            total=total, warnings=warnings)
        for i, (row, c) in enumerate(zip((0, N - 1), ends)):
            if not c.order:
                continue
            taus[row], tangent_rows[row] = tau_end[i], T[row]
            kappa = None
            if c.order == 2:
                kappa = c.curvature
                if kappa is None:
                    kappa = _estimated_end_curvature(Q, i, warnings)
                kappa = _cons.normal_part(kappa, T[row], _END_NAMES[i], warnings)
            curv[row] = kappa
            resolved[i] = _cons.EndCondition(c.order, T[row], float(tau_end[i]), kappa)
    derivs = _cons.derivative_rows(tangent_rows, taus, curv)
    if closed:
        curve = _cons.periodic_hermite_interpolant(Q, s, derivs, degree=p, warnings=warnings)
        U, knot_method = curve.knots, "periodic"
    else:
        curve, U = _cons.hermite_interpolant(Q, s, derivs, degree=p, knots=knots,
                                             warnings=warnings)
        knot_method = knots if isinstance(knots, str) else "given"
    points = tuple(_replace(c, tangent=T[c.index], magnitude=float(taus[c.index]),
                            curvature=curv[c.index]) for c in pcs)
    record = ConstraintRecord(resolved[0], resolved[1], points, derivs)
    tau0, tau1 = (r.magnitude if r is not None else None for r in resolved)
    D = None
    if any(r is not None for r in resolved):
        D = np.array([r.magnitude * r.tangent if r is not None else np.full(3, np.nan)
                      for r in resolved])
    mag_used = None
    if any(c.order for c in ends):
        mag_used = "Custom" if all(c.magnitude is not None for c in ends if c.order) \
            else magnitudes
    return curve, _with_fallback(CurveRecord(
        parameterisation, mag_used, knot_method, p, any(c.order for c in ends), closed, s, U,
        tau0, tau1, D, T, source, warnings, constraints=record, seam=seam), res)


def _estimated_end_curvature(Q, end, warnings):
    """Curvature vector at an open end from the circle through its three end points."""
    if len(Q) < 3:
        warnings.append(BuildWarning("two points give no curvature estimate: zero used",
                                     _END_NAMES[end]))
        return np.zeros(3)
    a, b, c = (Q[:3] if end == 0 else Q[::-1][:3])
    return _cons.circle_curvature(a, b, c)


def _end_condition_magnitudes(Q, s, T, res, ends, orders, p, knots, magnitudes, end_tangents,
                              end_magnitudes, parameterisation, derivative_rows, total,
                              warnings):
    """``[tau0, tau1]`` of the constrained ends (None for a free end): the typed ones, else
    the magnitude method's, computed as for the tangent-only curve (a curvature end counts
    as a tangent end; FO forces ``C''.t = 0`` at the constrained ends, (3.31)-(3.37))."""
    out = [c.magnitude if c.order else None for c in ends]
    need = [i for i, c in enumerate(ends) if c.order and c.magnitude is None]
    if not need:
        return out
    if magnitudes == "Custom":
        custom = end_magnitudes
        if custom is None and end_tangents is not None:
            custom = _par.row_norms(_as_points(end_tangents, "end_tangents", 2))
        if custom is None:
            raise InputError("Custom magnitudes need a typed magnitude at the %s"
                             % " and ".join(_END_NAMES[i] for i in need))
        tau = _mag.custom_magnitudes(_mag.MagnitudeInputs(Q, s, end_magnitudes=custom))
    elif magnitudes == "FO":
        tau = _fo_condition_magnitudes(Q, s, T, res, ends, orders, p, knots,
                                       parameterisation, derivative_rows, total, warnings)
    else:
        tau = _mag.end_magnitudes(magnitudes, Q, parameters=s, t0=T[0], t1=T[-1],
                                  parameterisation=parameterisation, parameter_record=res,
                                  degree=p, total=total)
        warnings.extend(tau[2])
    for i in need:
        out[i] = float(tau[i])
    return out


def _fo_condition_magnitudes(Q, s, T, res, ends, orders, p, knots, parameterisation,
                             derivative_rows, total, warnings):
    """FO magnitudes of the tangent-only system (curvature ends as tangent ends, point
    constraints kept): the 2x2 system (3.36)-(3.37), or its one-end form next to a free
    end; a non-positive or undefined value falls back like FO does (Own, else TCL)."""
    N = len(Q)
    m = orders.copy()
    m[0], m[-1] = min(ends[0].order, 1), min(ends[1].order, 1)
    rows = {k: v for k, v in derivative_rows.items() if k[0] not in (0, N - 1)}
    basis_knots = knots
    if not rows and m[0] == 1 and m[-1] == 1 and isinstance(knots, str):
        system, U = curve_system(s, degree=p, knots=knots, constrained=True)
        basis = _mag.end_derivative_basis(system, Q)
    else:
        PQ, G0, G1, U = _cons.end_derivative_responses(Q, s, m, p, basis_knots, rows)
        basis = (PQ, G0, G1)
    if m[0] and m[-1]:
        tau0, tau1, w = _mag.end_magnitudes("FO", Q, parameters=s, t0=T[0], t1=T[-1],
                                            parameterisation=parameterisation,
                                            parameter_record=res, basis=basis, knots=U,
                                            degree=p, total=total)
        warnings.extend(w)
        return tau0, tau1
    end = 0 if m[0] else 1
    tau = _cons.fo_one_end(basis, U, p, end, T[0] if end == 0 else T[-1])
    if not tau > 0:
        try:
            alt, name = _mag.own_magnitudes(_mag.MagnitudeInputs(
                Q, s, parameterisation, res, T[0], T[-1], degree=p)), "Own"
        except InputError:
            alt, name = (total, total), "TCL"
        warnings.append(BuildWarning("FO gave a non-positive magnitude (%.4g); %s used "
                                     "instead" % (tau, name), _END_NAMES[end]))
        tau = alt[end]
    out = [None, None]
    out[end] = tau
    return out


def _checked_options(degree, parameterisation, magnitudes, knots, tangent_method, parameters,
                     end_magnitudes):
    """``(degree, parameterisation record, magnitudes id, knots)``, or :class:`InputError`
    naming the bad option; given ``parameters`` imply Custom, given ``end_magnitudes``
    Custom magnitudes."""
    p = _check_degree(degree)
    par = _methods.get("param", parameterisation)
    magnitudes = _methods.get("mag", magnitudes).id
    _methods.get("tangent", tangent_method)
    knots = "natural" if knots is None else knots
    if isinstance(knots, str):
        knots = _knots.check_method(knots)
    if parameters is not None:
        par = _methods.get("param", "Custom")
    if end_magnitudes is not None:
        magnitudes = "Custom"
    return p, par, magnitudes, knots


def _constrained_curve(Q, s, T, source, system, U, p, parameterisation, magnitudes,
                       knot_method, res, end_tangents, end_magnitudes, total, warnings):
    """The open constrained interpolant (2.6)-(2.8): end magnitudes by ``magnitudes``,
    poles from the factorised ``system`` (FO: from its end-derivative basis)."""
    custom = end_magnitudes
    if magnitudes == "Custom" and custom is None and end_tangents is not None:
        custom = _par.row_norms(_as_points(end_tangents, "end_tangents", 2))
    t0, t1 = T[0], T[-1]
    basis = _mag.end_derivative_basis(system, Q) if magnitudes == "FO" else None
    tau0, tau1, w = _mag.end_magnitudes(magnitudes, Q, parameters=s, t0=t0, t1=t1,
                                        parameterisation=parameterisation,
                                        parameter_record=res, basis=basis, knots=U, degree=p,
                                        end_magnitudes=custom, total=total)
    warnings.extend(w)
    D = np.array([tau0 * t0, tau1 * t1])
    rhs = assemble_rhs(Q, D)
    if basis is not None:
        poles = system.checked(_mag.poles_from_basis(basis, D[0], D[1]), rhs, data_size(Q))
    else:
        poles = system.solve(rhs, size=data_size(Q))
    warnings.extend(system.warnings)
    return BSplineCurve(p, U, poles), CurveRecord(
        parameterisation, magnitudes, knot_method, p, True, False, s, U, tau0, tau1, D,
        T, source, warnings)


__getattr__ = renamed_module_names(globals(), {"CurveBuild": "CurveRecord",
                                               "basis_rows": "basis_functions"})
