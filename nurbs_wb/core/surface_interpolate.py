"""Tensor-product surface interpolation of a point grid (thesis §2.1.3-2.1.4, §2.7, Ch.6).

Grid ``Q[k, l]``: ``k`` = row index (u direction, parameters ``s_k``), ``l`` =
column index (v direction, ``t_l``).

* Unconstrained (2.9)-(2.12): ``[S] = [M][P][N]``; solved as ``[M] X = [S]`` for
  all columns at once, then ``[N]^T P^T = X^T`` for all rows, each direction with a
  single banded LU factorisation (:class:`~nurbs_wb.core.banded.BandedSystem`).
  Any degree per direction.
* Constrained (2.13)-(2.14): the ``(R+2) × (C+2)`` matrix ``[S]`` holds the
  points, the cross-boundary derivatives ``D^u`` on the first/last rows, ``D^v`` on
  the first/last columns and the four corner twists, with rows/columns ordered
  ``[data 0, derivative at 0, data 1 .. last-1, derivative at last, data last]``;
  ``[M]``, ``[N]`` carry ``N'`` rows at the ends (2.14).
* Parameters (2.47)-(2.48): each row and each column is parameterised with a
  curve method of :mod:`nurbs_wb.core.parameterisation` (W methods get
  tangents estimated by :mod:`nurbs_wb.core.tangents`), then arithmetic means.
* Cross-boundary derivatives, when not supplied: the curve interpolation of each
  boundary-crossing row/column at the reconciled parameters gives its end
  derivative - directions estimated from the grid, magnitudes by the chosen curve
  magnitude method (thesis §2.7).  All columns share ``s`` and all rows share
  ``t``, so each direction is ONE factorisation (the one of ``[M]``/``[N]``) and
  one multi-RHS solve; FO is then a vectorised 2x2 solve per row/column.
* Rows and columns are processed as stacks ``(curves, points, 3)`` by the batched
  curve kernels (tangents, parameterisations): no Python loop per row.
* Twists: :mod:`nurbs_wb.core.twist`.
"""
from dataclasses import dataclass, field

import numpy as np

from nurbs_wb.core import methods as _methods
from nurbs_wb.core.banded import (GROWTH_TO_ESTIMATE, ILL_CONDITIONED, BandedSystem, data_size,
                                  residual_tolerance)
from nurbs_wb.core.knots import ill_conditioning_hint
from nurbs_wb.core.limits import check_coordinates
from nurbs_wb.core.pole_spread import surface_spread_warnings
from nurbs_wb.core.basis import basis_matrix, collocation_rows
from nurbs_wb.core.progress import as_progress
from nurbs_wb.core.records import BuildWarning, FallbackWarning, counted_ranges
from nurbs_wb.deprecation import renamed_field, renamed_module_names, renamed_options
from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.core import twist as tw
from nurbs_wb.errors import InputError, NurbsError, SingularSystemError


# -- the build record -----------------------------------------------------------------
@dataclass
class SurfaceRecord:
    """How a surface was built: parameters, knots, twists and derivatives used."""
    parameters_u: np.ndarray
    parameters_v: np.ndarray
    knots_u: np.ndarray
    knots_v: np.ndarray
    degree: tuple
    constrained: bool
    parameterisation: str
    magnitudes: str = None
    twist_method: str = None
    twists: np.ndarray = None           # (4, 3) in tw.CORNERS order, or None
    twist_labels: tuple = tw.CORNER_LABELS
    lam: float = None                   # λ of the improved method
    cross_derivatives: tuple = None     # (Du (2, C, 3), Dv (R, 2, 3)) or None
    adini_twists: np.ndarray = None
    warnings: list = field(default_factory=list)
    #: ``(label, curve, segment)`` (0-based) of the row/column segments that took the
    #: fallback magnitudes (strict=False, docs/methods.md#decision-w-fallback)
    fallback_segments: list = field(default_factory=list)
    params_u = renamed_field("parameters_u")
    params_v = renamed_field("parameters_v")

    @property
    def knots(self):
        return self.knots_u, self.knots_v

    def twists_by_corner(self):
        """``{label: (x, y, z)}`` of the twists used (empty if unconstrained)."""
        if self.twists is None:
            return {}
        return {lab: tuple(float(x) for x in t) for lab, t in zip(self.twist_labels, self.twists)}


# -- input checks ----------------------------------------------------------------------
def validate_grid(grid, min_rows=2, min_cols=2):
    """The grid as a float ``(R, C, 3)`` array, or :class:`InputError` naming the problem."""
    if isinstance(grid, np.ndarray):
        arr = grid.astype(float)
    else:
        try:
            rows = [np.asarray(r, dtype=float) for r in grid]
        except (TypeError, ValueError) as exc:
            raise InputError("the grid must be a list of rows of (x, y, z) points: %s" % exc)
        if not rows:
            raise InputError("the grid is empty; give at least %d rows" % min_rows)
        if any(r.ndim != 2 for r in rows):
            raise InputError("the grid must be a list of rows of (x, y, z) points; a row is "
                             "not a list of points")
        lens = [len(r) for r in rows]
        if len(set(lens)) != 1:
            bad = next(i for i, n in enumerate(lens) if n != lens[0])
            raise InputError("ragged grid: row 1 has %d points but row %d has %d; every row "
                             "needs the same number of points" % (lens[0], bad + 1, lens[bad]))
        try:
            arr = np.array(rows, dtype=float)
        except ValueError as exc:
            raise InputError("the grid rows must hold (x, y, z) points: %s" % exc)
    if arr.ndim != 3 or arr.shape[2] not in (2, 3):
        raise InputError("the grid must have shape (rows, columns, 3), got %r" % (arr.shape,))
    if arr.shape[2] == 2:
        arr = np.concatenate([arr, np.zeros(arr.shape[:2] + (1,))], axis=2)
    R, C = arr.shape[:2]
    if R < min_rows or C < min_cols:
        raise InputError("the grid is %d x %d; this interpolation needs at least %d x %d "
                         "points" % (R, C, min_rows, min_cols))
    if not np.isfinite(arr.sum()) and not np.all(np.isfinite(arr)):
        k, l = np.argwhere(~np.isfinite(arr).all(axis=2))[0]
        raise InputError("the grid contains NaN or inf (first at row %d, column %d)"
                         % (k + 1, l + 1))
    coords = np.ascontiguousarray(arr.reshape(-1, 3).T)   # fast contiguous reductions
    check_coordinates(coords.T, "the grid")
    scale = max(float((coords.max(axis=1) - coords.min(axis=1)).max()), 1e-300)
    tol2 = (1e-12 * scale) ** 2
    for axis, what in ((0, "rows %d and %d of column %d"), (1, "columns %d and %d of row %d")):
        v = np.diff(arr, axis=axis)
        d2 = np.einsum("ijk,ijk->ij", v, v)          # squared neighbour distances
        bad = np.argwhere(d2 <= tol2)
        if bad.size:
            i, j = bad[0]
            where = (what % (i + 1, i + 2, j + 1)) if axis == 0 else \
                (what % (j + 1, j + 2, i + 1))
            raise InputError("coincident neighbouring grid points (%s); remove duplicates or "
                             "degenerate rows/columns" % where)
    return arr


def _check_params(params, n, what):
    p = np.asarray(params, dtype=float)
    if p.shape != (n,):
        raise InputError("%s parameters: need %d values, got shape %r" % (what, n, p.shape))
    if not np.all(np.isfinite(p)) or np.any(np.diff(p) <= 0):
        raise InputError("%s parameters must be finite and strictly increasing" % what)
    return (p - p[0]) / (p[-1] - p[0])


# -- parameters (2.47)-(2.48) -----------------------------------------------------------
def _curve_params(points, method, tangent_method, strict=True):
    """``ParameterRecord`` of one row/column (W family: tangents estimated from the grid)."""
    from nurbs_wb.core.parameterisation import parameterise
    rec = _methods.get("param", method)
    if rec.family == "custom":
        raise InputError("the Custom parameterisation needs explicit parameters=(s, t)")
    tangents = None
    if rec.needs_tangents:
        from nurbs_wb.core.tangents import estimate_tangents
        tangents = estimate_tangents(points, tangent_method=tangent_method)
    return parameterise(points, parameterisation=method, tangents=tangents, strict=strict)


def _along(what, index, func, *args, **kwargs):
    """Run ``func(*args, **kwargs)``; re-raise a project error with the row/column named
    (``index`` counts from 0, the message from 1)."""
    try:
        return func(*args, **kwargs)
    except NurbsError as exc:
        raise type(exc)("%s %d: %s" % (what, index + 1, exc)) from exc


class GridCurves:
    """The columns and rows of a grid as curve stacks, with their chords and unit
    tangents computed once (lazily) and shared by the parameterisation and the
    cross-boundary derivative estimation.

    ``chords(what)`` -> ``(D (3, B, M), c2 (B, M))`` (coordinate rows,
    :func:`~nurbs_wb.core.parameterisation.chord_rows`); ``tangents(what)`` ->
    ``(T (B, N, 3), warnings)`` (warnings name their column/row); ``what`` is
    ``"column"`` (stack ``(C, R, 3)``) or ``"row"`` (stack ``(R, C, 3)``).
    """

    def __init__(self, Q, method="circle"):
        self.Q, self.method = Q, method
        self._cache = {}

    def stack(self, what):
        return np.swapaxes(self.Q, 0, 1) if what == "column" else self.Q

    def chords(self, what):
        key = ("chords", what)
        if key not in self._cache:
            from nurbs_wb.core.parameterisation import chord_rows
            self._cache[key] = chord_rows(self.stack(what))
        return self._cache[key]

    def tangents(self, what):
        key = ("tangents", what)
        if key not in self._cache:
            from nurbs_wb.core.tangents import estimate_tangents_with_warnings
            self._cache[key] = estimate_tangents_with_warnings(
                self.stack(what), tangent_method=self.method, label=what,
                chord_data=self.chords(what))
        return self._cache[key]


def stack_params(P, method, tangent_method="circle", what="curve", tangents=None,
                 chord_data=None, strict=True):
    """Parameterisation of every curve of a stack ``P`` (B, N, 3) -> ``(params (B, N),
    tau0 (B,), tau1 (B,), warnings)`` (own end magnitudes NaN where a method has none).

    One vectorised :func:`~nurbs_wb.core.parameterisation.parameterise` call for the
    point-only and segment methods; CA and CO run curve by curve.  Errors name the
    first failing curve (``"<what> <index>: ..."``).  ``tangents`` (B, N, 3): the
    unit tangents to use (else estimated with ``tangent_method``); ``chord_data``:
    the stack's :func:`~nurbs_wb.core.parameterisation.chord_rows` if known.
    ``strict=False``: undefined segments of a W method take the fallback
    (docs/methods.md#decision-w-fallback; a ``FallbackWarning`` per curve).
    """
    from nurbs_wb.core.parameterisation import parameterise
    B = P.shape[0]
    rec = _methods.get("param", method)
    if not rec.vectorised:
        res = [_along(what, i, _curve_params, P[i], method, tangent_method, strict)
               for i in range(B)]
        tau = np.array([[np.nan if r.tau0 is None else r.tau0,
                         np.nan if r.tau1 is None else r.tau1] for r in res]).reshape(B, 2)
        return (np.array([r.parameters for r in res]), tau[:, 0], tau[:, 1],
                [x.located("%s %d" % (what, i)) for i, r in enumerate(res, 1)
                 for x in r.warnings])
    T = None
    if rec.needs_tangents:
        if tangents is None:
            from nurbs_wb.core.tangents import estimate_tangents
            tangents = estimate_tangents(P, tangent_method=tangent_method)
        T = tangents
    try:
        res = parameterise(P, parameterisation=method, tangents=T, chord_data=chord_data,
                           strict=strict, label=what)
    except NurbsError:
        for i in range(B):          # rare: redo one by one to name the failing curve
            _along(what, i, _curve_params, P[i], method, tangent_method, strict)
        raise
    nan = np.full(B, np.nan)
    return (res.parameters, nan if res.tau0 is None else res.tau0,
            nan if res.tau1 is None else res.tau1, list(res.warnings))


@renamed_options(old_positional=("method", "tangent_method", "curves"),
                 renamed={"method": "parameterisation"})
def reconcile_parameters(Q, *, parameterisation="W1", tangent_method="circle", curves=None,
                         strict=True):
    """Row and column parameters by arithmetic averaging (2.47)-(2.48).

    ``s_k`` = mean over columns ``l`` of the parameterisation of column ``l``
    (the points ``Q[:, l]``); ``t_l`` = mean over rows of the row parameterisations.
    All columns (rows) are parameterised in one vectorised call (:func:`stack_params`).
    ``curves``: a :class:`GridCurves` of ``Q`` to reuse.  Returns ``(s, t, warnings)``.
    ``strict=False``: see :func:`stack_params`.
    """
    Q = np.asarray(Q, dtype=float)
    curves = curves or GridCurves(Q, tangent_method)
    need = _methods.get("param", parameterisation).needs_tangents
    cols, rows = (stack_params(curves.stack(what), parameterisation, tangent_method, what,
                               curves.tangents(what)[0] if need else None,
                               curves.chords(what) if need else None, strict)
                  for what in ("column", "row"))
    s = np.mean(cols[0], axis=0)
    t = np.mean(rows[0], axis=0)
    return s, t, cols[3] + rows[3]


# -- knots -------------------------------------------------------------------------------
def _knots_for(knots, s, t, degree, constrained):
    from nurbs_wb.core.knots import make_knots
    p, q = degree
    if isinstance(knots, str):
        return (make_knots(s, p, knots, constrained), make_knots(t, q, knots, constrained))
    ku, kv = (np.asarray(k, dtype=float) for k in knots)
    extra = 2 if constrained else 0
    for k, deg, n, what in ((ku, p, len(s), "u"), (kv, q, len(t), "v")):
        if len(k) != n + extra + deg + 1:
            raise InputError("%s knot vector: %d values given, %d needed for %d points"
                             % (what, len(k), n + extra + deg + 1, n))
    return ku, kv


# -- unconstrained (2.9)-(2.12) ---------------------------------------------------------
def _solve_rows_then_columns(Mu, Mv, S):
    """``P = [M]^-1 [S] [N]^-1`` by two banded multi-RHS solves (unchecked: the builders
    check the final poles with :func:`checked_poles`)."""
    a, b = S.shape[:2]
    X = Mu.solve(S.reshape(a, -1), check=False).reshape(a, b, 3)
    P = Mv.solve(X.transpose(1, 0, 2).reshape(b, -1), check=False).reshape(b, a, 3)
    return P.transpose(1, 0, 2)


def _tensor_product(Mu, Mv, P):
    """``[M] P [N]^T`` (the left-hand side of (2.9)/(2.13)) by banded products."""
    a, b = P.shape[:2]
    X = Mu.matvec(P.reshape(a, -1)).reshape(a, b, 3)
    return Mv.matvec(X.transpose(1, 0, 2).reshape(b, -1)).reshape(b, a, 3).transpose(1, 0, 2)


def checked_poles(Mu, Mv, P, S, size, warnings):
    """Poles ``P`` of ``[M] P [N]^T = [S]`` after the residual check of every constraint
    (docs/methods.md#decision-checked-solves): one refinement step when an entry misses
    by more than its tolerance, :class:`SingularSystemError` when it still does, and
    the ill-conditioning warnings of both directions appended to ``warnings``."""
    tol = residual_tolerance(S, size)
    with np.errstate(all="ignore"):
        r = S - _tensor_product(Mu, Mv, P)
        refined = not np.all(np.abs(r) <= tol)
        if refined:
            P = P + _solve_rows_then_columns(Mu, Mv, np.where(np.isfinite(r), r, 0.0))
            r = S - _tensor_product(Mu, Mv, P)
    if not np.all(np.abs(r) <= tol) or not np.all(np.isfinite(P)):
        miss = float(np.nanmax(np.abs(r))) / size if np.any(np.isfinite(r)) else float("inf")
        worse = Mu if Mu.condition() >= Mv.condition() else Mv
        raise SingularSystemError(
            "the surface's %s is too ill-conditioned to solve: the result would miss its "
            "constraints by %.3g of the grid size (condition about %.2g); %s"
            % (worse.what, miss, worse.condition(), worse.hint))
    growth = float(np.abs(P).max()) / max(size, float(np.abs(S).max()))
    if refined or growth > GROWTH_TO_ESTIMATE:
        for M in (Mu, Mv):
            if M.condition() > ILL_CONDITIONED:
                warnings.append(BuildWarning(
                    "the surface's %s is ill-conditioned (condition about %.2g): the surface "
                    "passes through its points but is sensitive to small changes of them; %s"
                    % (M.what, M.condition(), M.hint)))
    return P


def unconstrained_surface(Q, s, t, degree, knots_u, knots_v, warnings=None, knot_method=None):
    """Surface through every grid point at parameters ``(s_k, t_l)`` (2.9)-(2.12);
    ill-conditioning warnings go to ``warnings`` (a list) when given; ``knot_method``
    names the knot rule in their hint."""
    p, q = degree
    hint = ill_conditioning_hint(knot_method)
    Mu = BandedSystem(*collocation_rows(p, knots_u, s), what="u interpolation system",
                      hint=hint)
    Mv = BandedSystem(*collocation_rows(q, knots_v, t), what="v interpolation system",
                      hint=hint)
    P = checked_poles(Mu, Mv, _solve_rows_then_columns(Mu, Mv, Q), Q, data_size(
        Q.reshape(-1, 3)), [] if warnings is None else warnings)
    return BSplineSurface(p, q, knots_u, knots_v, P)


# -- constrained (2.13)-(2.14) -----------------------------------------------------------
def layout_index(n):
    """Row (column) of ``[S]`` holding data row ``k``, for ``k = 0..n-1``, and the two
    derivative rows: ``(data_rows (n,), (first_derivative_row, last_derivative_row))``."""
    idx = np.arange(n) + 1
    idx[0] = 0
    idx[-1] = n + 1
    return idx, (1, n)


class ConstrainedLayout:
    """The constrained bicubic system for given parameters and knots (2.13)-(2.14).

    Factorises ``[M]`` and ``[N]`` once; :meth:`surface` solves for any data, and
    :meth:`twist_influence` gives the scalar responses of the corner mid-points.
    """

    def __init__(self, s, t, degree, knots_u, knots_v):
        self.s, self.t = np.asarray(s, float), np.asarray(t, float)
        self.degree = tuple(degree)
        self.knots_u, self.knots_v = np.asarray(knots_u, float), np.asarray(knots_v, float)
        p, q = self.degree
        # the rows of (2.14) are those of the constrained curve system (same order)
        from nurbs_wb.core.interpolate import curve_system
        self.Mu = curve_system(self.s, degree=p, knots=self.knots_u, constrained=True,
                               what="constrained u interpolation system")[0]
        self.Mv = curve_system(self.t, degree=q, knots=self.knots_v, constrained=True,
                               what="constrained v interpolation system")[0]

    @property
    def shape(self):
        return len(self.s), len(self.t)

    def assemble(self, Q, Du, Dv, twists):
        """The ``(R+2, C+2, 3)`` right-hand side ``[S]`` of (2.13)."""
        R, C = self.shape
        ri, (r0, r1) = layout_index(R)
        ci, (c0, c1) = layout_index(C)
        S = np.zeros((R + 2, C + 2, 3))
        S[np.ix_(ri, ci)] = Q
        S[np.ix_([r0, r1], ci)] = Du
        S[np.ix_(ri, [c0, c1])] = Dv
        T = np.asarray(twists, float)
        for (a, b), tv in zip(tw.CORNERS, T):
            S[(r0, r1)[a], (c0, c1)[b]] = tv
        return S

    def poles(self, Q, Du, Dv, twists):
        return _solve_rows_then_columns(self.Mu, self.Mv, self.assemble(Q, Du, Dv, twists))

    def surface(self, Q, Du, Dv, twists):
        p, q = self.degree
        return BSplineSurface(p, q, self.knots_u, self.knots_v, self.poles(Q, Du, Dv, twists))

    def surface_from_poles(self, poles):
        p, q = self.degree
        return BSplineSurface(p, q, self.knots_u, self.knots_v, poles)

    def zero_twist_poles(self, Q, Du, Dv, column_basis=None):
        """Poles of the surface with zero corner twists.

        ``column_basis``: the FO basis ``(PQ (C, 3, R+2), G0, G1)`` of the data columns
        for THIS ``[M]`` (from the cross-derivative estimate): the u-direction solve of
        the data columns is then ``PQ + G0 D^u_0 + G1 D^u_1`` (linear, no solve); only
        the two derivative columns are solved, then the v direction as usual.
        """
        if column_basis is None:
            return self.poles(Q, Du, Dv, np.zeros((4, 3)))
        PQ, G0, G1 = column_basis
        R, C = self.shape
        ri, _ = layout_index(R)
        ci, (c0, c1) = layout_index(C)
        X = np.empty((R + 2, C + 2, 3))
        X[:, ci] = (np.moveaxis(PQ, 2, 0) + G0[:, None, None] * Du[0]
                    + G1[:, None, None] * Du[1])
        rhs = np.zeros((R + 2, 2, 3))
        rhs[ri] = Dv                                  # zero twists in rows r0, r1
        X[:, [c0, c1]] = self.Mu.solve(rhs.reshape(R + 2, 6),
                                       check=False).reshape(R + 2, 2, 3)
        P = self.Mv.solve(X.transpose(1, 0, 2).reshape(C + 2, -1),
                          check=False).reshape(C + 2, R + 2, 3)
        return P.transpose(1, 0, 2)

    def twist_responses(self):
        """``(au (R+2, 2), av (C+2, 2))``: ``M^-1 e_r``, ``N^-1 e_c`` for the derivative
        rows/columns ``r0, r1`` / ``c0, c1`` (two small solves, computed once)."""
        if getattr(self, "_responses", None) is None:
            R, C = self.shape
            _, (r0, r1) = layout_index(R)
            _, (c0, c1) = layout_index(C)
            eu = np.zeros((R + 2, 2))
            eu[[r0, r1], [0, 1]] = 1.0
            ev = np.zeros((C + 2, 2))
            ev[[c0, c1], [0, 1]] = 1.0
            self._responses = self.Mu.solve(eu, check=False), self.Mv.solve(ev, check=False)
        return self._responses

    def add_twists(self, poles, twists):
        """Poles of the same data with ``twists`` added to ``poles`` (the system is
        linear: each unit twist adds the rank-one array ``(M^-1 e_r)(N^-1 e_c)^T``)."""
        au, av = self.twist_responses()
        T = np.zeros((2, 2, 3))
        for (a, b), tv in zip(tw.CORNERS, np.asarray(twists, float)):
            T[a, b] = tv
        return poles + np.einsum("jb,ibk->ijk", av, np.einsum("ia,abk->ibk", au, T))

    def twist_influence(self):
        """``G`` (4, 4): mid-point of corner patch ``c`` for a unit scalar twist at ``c'``.

        A unit twist at ``[S]`` entry ``(r, c)`` gives the rank-one pole array
        ``(M^-1 e_r)(N^-1 e_c)^T`` (:meth:`twist_responses`).
        """
        R, C = self.shape
        au, av = self.twist_responses()                 # (R+2, 2), (C+2, 2)
        mid = tw.corner_midparams(self.s, self.t)
        p, q = self.degree
        bu = basis_matrix(p, self.knots_u, mid[:, 0])[0] @ au   # (4, 2)
        bv = basis_matrix(q, self.knots_v, mid[:, 1])[0] @ av   # (4, 2)
        G = np.zeros((4, 4))
        for c in range(4):
            for c2, (a, b) in enumerate(tw.CORNERS):
                G[c, c2] = bu[c, a] * bv[c, b]
        return G


# -- cross-boundary derivatives ---------------------------------------------------------
def _own_magnitudes(points, params, parameterisation, tangent_method, own=None, strict=True):
    """``(magnitude method, custom values)`` for "Own" at reconciled parameters.

    A W/FSimp/CO method's own end values (3.4)-(3.5) are ``a_0/Δ_0`` and
    ``b_{M-1}/Δ_{M-1}``; the segment magnitudes ``a, b`` are geometric, so the
    reconciled intervals replace the row's own ones.  Point-only methods use their
    thesis pairing (TCL/TAL).  ``own``: ``(own params, tau0, tau1)`` of the curve if
    already known (from :func:`stack_params`).
    """
    if own is None:
        res = _curve_params(points, parameterisation, tangent_method, strict)
        own = (res.parameters, res.tau0, res.tau1)
    own_params, tau0, tau1 = own
    if tau0 is not None and np.isfinite(tau0):
        d_own, d = np.diff(own_params), np.diff(params)
        return "Custom", (tau0 * d_own[0] / d[0], tau1 * d_own[-1] / d[-1])
    pairing = _methods.own_pairing()
    if parameterisation not in pairing:
        raise InputError("the %s parameterisation has no own derivative magnitudes; "
                         "choose TCL, TAL, FSimp or FO" % parameterisation)
    return pairing[parameterisation], None


@dataclass
class EndDerivativeRecord:
    """Warnings of :func:`stack_end_derivatives` (``where`` names the curve) and, for FO,
    the end-derivative basis ``(PQ (B, 3, n), G0, G1)`` of the stack (else None), i.e. the
    solve of every curve along this direction."""
    warnings: list = field(default_factory=list)
    basis: tuple = None


@renamed_options(old_positional=("magnitudes", "parameterisation", "tangent_method", "what",
                                 "tangents", "system", "return_basis", "chord_data"))
def stack_end_derivatives(P, params, degree, knots, *, magnitudes="FO", parameterisation="W1",
                          tangent_method="circle", what="curve", tangents=None, system=None,
                          chord_data=None, return_basis=None, strict=True):
    """End derivatives ``(B, 2, 3)`` of the constrained interpolants of a stack of
    curves ``P`` (B, N, 3) sharing ``params`` and ``knots`` -> ``(D, EndDerivativeRecord)``.

    The same result as :func:`nurbs_wb.core.interpolate.interpolate_curve` with
    ``parameters=params`` on each curve (directions: estimated unit end tangents;
    magnitudes: ``magnitudes``), but FO makes ONE factorisation and one multi-RHS
    solve for the whole stack (:func:`~nurbs_wb.core.magnitudes.end_derivative_basis`)
    and a vectorised 2x2 solve per curve.  ``tangents``: ``(T (B, N, 3), warnings)``
    if known; ``system``: ``(BandedSystem, flat knots)`` of ``params`` if built.
    ``chord_data``: the stack's ``chord_rows`` if known; ``strict``: as
    :func:`stack_params` (Own magnitudes).  (``return_basis`` is the old
    form of reading ``record.basis``: it returns ``(D, warnings[, basis])``.)
    """
    from nurbs_wb.core import knots as _knots
    from nurbs_wb.core import magnitudes as _mag
    from nurbs_wb.core.interpolate import curve_system, validate_points
    from nurbs_wb.core.parameterisation import chord_rows, custom_params
    B, N = P.shape[:2]
    magnitudes = _methods.get("mag", magnitudes).id
    s = _along(what, 0, custom_params, params, N)
    _along(what, 0, _knots.check_point_count, N, degree, True)
    if chord_data is None:
        chord_data = chord_rows(P)
    c = np.sqrt(chord_data[1])                                     # (B, N-1)
    tol = 1e-12 * np.maximum(np.abs(P).max(axis=(1, 2)), np.finfo(float).tiny)
    for i in np.flatnonzero((c <= tol[:, None]).any(axis=1))[:1]:
        _along(what, i, validate_points, P[i])                     # names the coincidence
    if tangents is None:
        from nurbs_wb.core.tangents import estimate_tangents_with_warnings
        tangents = estimate_tangents_with_warnings(P, tangent_method=tangent_method,
                                                   label=what)
    T, t_warn = tangents
    if system is None:                           # (also checks the knots, as the curve core)
        system = _along(what, 0, curve_system, s, degree=degree, knots=knots,
                        constrained=True)
    labels = ["%s %d" % (what, i + 1) for i in range(B)]
    if magnitudes == "FO":
        tau0, tau1, mag_warn, basis = _stack_fo(P, c, T, system, degree, what, labels)
    else:
        tau0, tau1, mag_warn = _stack_magnitudes(P, s, T, degree, magnitudes,
                                                 parameterisation, tangent_method, what, strict)
        basis = None
    D = np.stack([tau0[:, None] * T[:, 0], tau1[:, None] * T[:, -1]], axis=1)
    warnings = [w for label, ws in zip(labels, mag_warn)
                for w in [x for x in t_warn if x.where == label] + ws]
    if return_basis is not None:
        from nurbs_wb.deprecation import warn
        warn("stack_end_derivatives(return_basis=...) is deprecated; read record.basis")
        return (D, warnings, basis) if return_basis else (D, warnings)
    return D, EndDerivativeRecord(warnings, basis)


def _stack_fo(P, c, T, system, degree, what, labels):
    """FO end magnitudes of every curve of a stack from one solve (see above); a curve
    where FO gives a non-positive value takes TCL (with a warning)."""
    from nurbs_wb.core import magnitudes as _mag
    M, U = system
    totals = c.sum(axis=1)
    basis = _mag.end_derivative_basis(M, P)
    tau0, tau1 = _mag.fo_magnitudes_many(basis, U, degree, totals, T[:, 0], T[:, -1])
    for i in np.flatnonzero(np.isnan(tau0))[:1]:
        raise SingularSystemError("%s %d: %s" % (what, i + 1, _mag.FO_SINGULAR))
    warnings = [[] for _ in labels]
    bad = np.flatnonzero((tau0 <= 0) | (tau1 <= 0))
    if bad.size:                 # one warning for the stack, not one per curve
        i = int(bad[0])
        values = "(%.4g, %.4g)" % (tau0[i], tau1[i])
        if bad.size == 1:
            warnings[i].append(BuildWarning("FO gave non-positive end magnitudes %s; TCL "
                                            "magnitudes used instead" % values, labels[i]))
        else:
            warnings[i].append(BuildWarning(
                "FO gave non-positive end magnitudes on %d of %d %ss (%s on %s); TCL "
                "magnitudes used there instead" % (bad.size, len(labels), what, values,
                                                   labels[i]),
                "%ss %s" % (what, counted_ranges(bad + 1))))
        tau0[bad] = tau1[bad] = totals[bad]
    return tau0, tau1, warnings, basis


def _stack_magnitudes(P, s, T, degree, magnitudes, parameterisation, tangent_method, what,
                      strict=True):
    """Non-FO end magnitudes, curve by curve (Own: each curve's own values rescaled to the
    shared parameters, :func:`_own_magnitudes`)."""
    from nurbs_wb.core import magnitudes as _mag
    from nurbs_wb.core.parameterisation import ParameterRecord
    B = P.shape[0]
    own = None
    if magnitudes == "Own":
        own = stack_params(P, parameterisation, tangent_method, what, T, strict=strict)
    tau0, tau1 = np.empty(B), np.empty(B)
    custom_res = ParameterRecord(parameters=s)
    warnings = []
    for i in range(B):
        mag, custom = magnitudes, None
        if own is not None:
            mag, custom = _along(what, i, _own_magnitudes, P[i], s, parameterisation,
                                 tangent_method, (own[0][i], own[1][i], own[2][i]))
        tau0[i], tau1[i], w = _along(what, i, _mag.end_magnitudes, mag, P[i], parameters=s,
                                     t0=T[i, 0], t1=T[i, -1], parameter_record=custom_res,
                                     degree=degree, end_magnitudes=custom)
        warnings.append([x.located("%s %d" % (what, i + 1)) for x in w])
    return tau0, tau1, warnings


@renamed_options(old_positional=("degree", "parameterisation", "magnitudes", "knots",
                                 "tangent_method", "curves", "systems"))
def estimate_cross_derivatives(Q, s, t, *, degree=(3, 3), parameterisation="W1",
                               magnitudes="FO", knots="natural", tangent_method="circle",
                               curves=None, systems=None):
    """``(Du (2, C, 3), Dv (R, 2, 3), warnings)`` from the curve core (thesis §2.7).

    ``knots``: a knot method, or the pair ``(knots_u, knots_v)`` of flat vectors.

    Column ``l`` (points ``Q[:, l]`` at parameters ``s``) is interpolated as by
    :func:`nurbs_wb.core.interpolate.interpolate_curve` with tangents estimated from
    the grid and magnitudes by ``magnitudes``; its end derivatives are ``S_u`` on the
    first and last rows.  Rows likewise give ``S_v``.  All columns (rows) at once
    (:func:`stack_end_derivatives`).  ``curves``: a :class:`GridCurves` of ``Q`` to reuse;
    ``systems``: ``((Mu, knots_u), (Mv, knots_v))`` already factorised for ``s, t``.
    """
    return _cross_derivatives(Q, s, t, degree, parameterisation, magnitudes, knots,
                              tangent_method, curves, systems)[:3]


def _cross_derivatives(Q, s, t, degree, parameterisation, magnitudes, knots, tangent_method,
                       curves, systems, strict=True):
    """:func:`estimate_cross_derivatives` plus the columns' FO basis (or None)."""
    if magnitudes == "Custom":
        raise InputError("Custom magnitudes: supply cross_derivatives=(Du, Dv) instead")
    Q = np.asarray(Q, dtype=float)
    ku, kv = (knots, knots) if isinstance(knots, str) else knots
    curves = curves or GridCurves(Q, tangent_method)
    su, sv = systems if systems is not None else (None, None)
    common = dict(magnitudes=magnitudes, parameterisation=parameterisation,
                  tangent_method=tangent_method, strict=strict)
    Dc, col = stack_end_derivatives(curves.stack("column"), s, degree[0], ku, what="column",
                                    tangents=curves.tangents("column"), system=su,
                                    chord_data=curves.chords("column"), **common)
    Dr, row = stack_end_derivatives(curves.stack("row"), t, degree[1], kv, what="row",
                                    tangents=curves.tangents("row"), system=sv,
                                    chord_data=curves.chords("row"), **common)
    return (np.ascontiguousarray(Dc.transpose(1, 0, 2)), Dr, col.warnings + row.warnings,
            col.basis)


def _check_cross(cross, R, C):
    try:
        Du, Dv = (np.asarray(x, dtype=float) for x in cross)
    except (TypeError, ValueError):
        raise InputError("cross_derivatives must be a pair (Du (2, C, 3), Dv (R, 2, 3))")
    if Du.shape != (2, C, 3) or Dv.shape != (R, 2, 3):
        raise InputError("cross_derivatives: Du must be (2, %d, 3) and Dv (%d, 2, 3); got %r "
                         "and %r" % (C, R, Du.shape, Dv.shape))
    if not (np.all(np.isfinite(Du)) and np.all(np.isfinite(Dv))):
        raise InputError("cross_derivatives contain NaN or inf")
    return Du, Dv


# -- twists --------------------------------------------------------------------------------
def corner_twists(layout, Q, Du, Dv, method, lambda_limit=False, zero_poles=None):
    """``(twists (4, 3), adini (4, 3), λ or None, warnings)`` of the twist ``method`` (its
    function in :mod:`nurbs_wb.core.methods`, fed :class:`~nurbs_wb.core.twist.TwistInputs`).

    ``zero_poles``: the poles of the zero-twist surface of this data, if known."""
    rec = _methods.get("twist", method)
    adini = tw.adini_twists(Q, Du, Dv, layout.s, layout.t)
    twists, lam, warnings = rec.function(tw.TwistInputs(layout, Q, Du, Dv, adini,
                                                        lambda_limit, zero_poles))
    return twists, adini, lam, warnings


# -- public entry point ---------------------------------------------------------------
def _degree_pair(degree):
    if np.ndim(degree) == 0:
        degree = (degree, degree)
    try:
        p, q = (int(d) for d in degree)
    except (TypeError, ValueError):
        raise InputError("degree must be an integer or a pair (p, q), got %s" % (degree,))
    if p < 1 or q < 1 or (p, q) != tuple(degree):
        raise InputError("degrees must be positive integers, got %s" % (degree,))
    return p, q


@renamed_options(old_positional=("parameterisation", "magnitudes", "twist", "constrained",
                                 "degree", "knots", "cross_derivatives", "twists", "params",
                                 "tangent_method", "lambda_limit"),
                 renamed={"params": "parameters"})
def interpolate_surface(grid, *, parameterisation="W1", magnitudes="FO", twist="improved",
                        constrained=True, degree=(3, 3), knots="natural",
                        cross_derivatives=None, twists=None, parameters=None,
                        tangent_method="circle", lambda_limit=False, strict=True,
                        progress=None):
    """Interpolate a point grid; returns ``(BSplineSurface, SurfaceRecord)``.

    ``grid``: ``(R, C, 3)`` array or list of equal-length rows.  ``parameters``:
    optional ``(s, t)`` (else :func:`reconcile_parameters` with
    ``parameterisation``).  ``knots``: a method of :mod:`nurbs_wb.core.knots` or an
    explicit pair of flat knot vectors.  ``constrained=True``: (2.13)-(2.14), with
    ``cross_derivatives=(Du, Dv)`` supplied or estimated (``magnitudes``), and
    ``twists`` (4, 3) supplied or made by the ``twist`` method (kind ``twist`` of
    :mod:`nurbs_wb.core.methods`); ``lambda_limit`` uses λ (6.21) instead of λ_s (6.18).
    ``constrained=False``: (2.9)-(2.12), any degree.  ``strict=False``: a W method's
    undefined segments take the fallback magnitudes, listed in
    ``record.fallback_segments`` (docs/methods.md#decision-w-fallback).  ``progress``: a
    :class:`~nurbs_wb.core.progress.Progress` told after each stage (and that may cancel).
    """
    progress = as_progress(progress)
    p, q = _degree_pair(degree)
    Q = _validated_surface_grid(grid, p, q, constrained, twists, twist)
    R, C = Q.shape[:2]
    warnings = []
    curves = GridCurves(Q, tangent_method)
    if parameters is not None:
        try:
            ps, pt = parameters
        except (TypeError, ValueError):
            raise InputError("parameters must be a pair (s, t) of parameter arrays")
        s, t = _check_params(ps, R, "u (row)"), _check_params(pt, C, "v (column)")
    else:
        s, t, w = reconcile_parameters(Q, parameterisation=parameterisation,
                                       tangent_method=tangent_method, curves=curves,
                                       strict=strict)
        warnings += w
    ku, kv = _knots_for(knots, s, t, (p, q), constrained)
    progress.update(0.2, "parameters")
    record = SurfaceRecord(s, t, ku, kv, (p, q), constrained,
                           parameterisation if parameters is None else "given",
                           warnings=warnings, fallback_segments=[
                               (w.label, w.curve, k) for w in warnings
                               if isinstance(w, FallbackWarning) for k in w.segments])
    if not constrained:
        surface = unconstrained_surface(Q, s, t, (p, q), ku, kv, warnings,
                                        knots if isinstance(knots, str) else None)
        warnings += surface_spread_warnings(Q, surface.poles, s, t, constrained=False,
                                            knots=knots if isinstance(knots, str) else None)
        progress.done()
        return surface, record
    layout = ConstrainedLayout(s, t, (p, q), ku, kv)
    column_basis = None
    if cross_derivatives is not None:
        Du, Dv = _check_cross(cross_derivatives, R, C)
        record.magnitudes = "given"
    else:
        Du, Dv, w, column_basis = _cross_derivatives(
            Q, s, t, (p, q), parameterisation, magnitudes,
            knots if isinstance(knots, str) else (ku, kv), tangent_method, curves,
            ((layout.Mu, ku), (layout.Mv, kv)), strict)
        warnings += w
        record.magnitudes = magnitudes
    record.cross_derivatives = (Du, Dv)
    progress.update(0.6, "cross-boundary derivatives")
    if twists is not None:
        T = _check_twists(twists)
        record.twist_method = "given"
        record.adini_twists = tw.adini_twists(Q, Du, Dv, s, t)
    zero_poles = layout.zero_twist_poles(Q, Du, Dv, column_basis)   # twists added linearly
    progress.update(0.85, "poles")
    if twists is None:
        T, adini, lam, w = corner_twists(layout, Q, Du, Dv, twist, lambda_limit, zero_poles)
        warnings += w
        record.twist_method, record.adini_twists, record.lam = twist, adini, lam
    record.twists = T
    poles = checked_poles(layout.Mu, layout.Mv, layout.add_twists(zero_poles, T),
                          layout.assemble(Q, Du, Dv, T), data_size(Q.reshape(-1, 3)), warnings)
    surface = layout.surface_from_poles(poles)
    warnings += surface_spread_warnings(Q, poles, s, t, constrained=True,
                                        knots=knots if isinstance(knots, str) else None)
    progress.done()
    return surface, record


def _validated_surface_grid(grid, p, q, constrained, twists, twist):
    """The grid, checked for the point counts this interpolation needs (and the twist
    method, when the twists are not given)."""
    if not constrained:
        return validate_grid(grid, p + 1, q + 1)
    if p < 2 or q < 2:
        raise InputError("constrained surface interpolation needs degree >= 2 in both "
                         "directions (got %r)" % ((p, q),))
    Q = validate_grid(grid, max(2, p - 1), max(2, q - 1))
    if twists is None:
        tw.check_twist_method(twist)
    return Q


def _check_twists(twists):
    T = np.asarray(twists, dtype=float)
    if T.shape != (4, 3) or not np.all(np.isfinite(T)):
        raise InputError("twists must be a finite (4, 3) array in corner order %s"
                         % ", ".join(tw.CORNER_LABELS))
    return T


__getattr__ = renamed_module_names(globals(), {"SurfaceBuild": "SurfaceRecord"})
