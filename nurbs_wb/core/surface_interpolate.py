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
  boundary-crossing row/column (:func:`nurbs_wb.core.interpolate.interpolate_curve`
  at the reconciled parameters) gives its end derivative - directions estimated
  from the grid, magnitudes by the chosen curve magnitude method (thesis §2.7).
* Twists: :mod:`nurbs_wb.core.twist`.
"""
from dataclasses import dataclass, field

import numpy as np

from nurbs_wb.core.banded import BandedSystem, collocation_rows
from nurbs_wb.core.bspline_surface import BSplineSurface, basis_matrix
from nurbs_wb.core import twist as tw
from nurbs_wb.errors import InputError, NurbsError


# -- the build record -----------------------------------------------------------------
@dataclass
class SurfaceBuild:
    """How a surface was built: parameters, knots, twists and derivatives used."""
    params_u: np.ndarray
    params_v: np.ndarray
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
        lens = [len(r) for r in rows]
        if len(set(lens)) != 1:
            bad = next(i for i, n in enumerate(lens) if n != lens[0])
            raise InputError("ragged grid: row 0 has %d points but row %d has %d; every row "
                             "needs the same number of points" % (lens[0], bad, lens[bad]))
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
    if not np.all(np.isfinite(arr)):
        k, l = np.argwhere(~np.isfinite(arr).all(axis=2))[0]
        raise InputError("the grid contains NaN or inf (first at row %d, column %d)" % (k, l))
    scale = max(float(np.ptp(arr.reshape(-1, 3), axis=0).max()), 1e-300)
    for axis, what in ((0, "rows %d and %d of column %d"), (1, "columns %d and %d of row %d")):
        d = np.linalg.norm(np.diff(arr, axis=axis), axis=2)
        bad = np.argwhere(d <= 1e-12 * scale)
        if bad.size:
            i, j = bad[0]
            where = (what % (i, i + 1, j)) if axis == 0 else (what % (j, j + 1, i))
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
def _curve_params(points, method, tangent_method):
    """``ParamResult`` of one row/column (W family: tangents estimated from the grid)."""
    from nurbs_wb.core.parameterisation import TANGENT_METHODS_NEEDED, parameterise
    if method == "Custom":
        raise InputError("the Custom parameterisation needs explicit params=(s, t)")
    tangents = None
    if method in TANGENT_METHODS_NEEDED:
        from nurbs_wb.core.tangents import estimate_tangents
        tangents = estimate_tangents(points, tangent_method)
    return parameterise(points, method, tangents=tangents)


def _along(what, index, func, *args):
    """Run ``func(*args)``; re-raise a project error with the row/column named."""
    try:
        return func(*args)
    except NurbsError as exc:
        raise type(exc)("%s %d: %s" % (what, index, exc)) from exc


def reconcile_parameters(Q, method="W1", tangent_method="circle"):
    """Row and column parameters by arithmetic averaging (2.47)-(2.48).

    ``s_k`` = mean over columns ``l`` of the parameterisation of column ``l``
    (the points ``Q[:, l]``); ``t_l`` = mean over rows of the row parameterisations.
    Returns ``(s, t, warnings)``.
    """
    Q = np.asarray(Q, dtype=float)
    warnings = []
    cols = []
    for l in range(Q.shape[1]):
        res = _along("column", l, _curve_params, Q[:, l], method, tangent_method)
        cols.append(res.params)
        warnings += ["column %d: %s" % (l, x) for x in res.warnings]
    rows = []
    for k in range(Q.shape[0]):
        res = _along("row", k, _curve_params, Q[k], method, tangent_method)
        rows.append(res.params)
        warnings += ["row %d: %s" % (k, x) for x in res.warnings]
    s = np.mean(cols, axis=0)
    t = np.mean(rows, axis=0)
    return s, t, warnings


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
    """``P = [M]^-1 [S] [N]^-1`` by two banded multi-RHS solves."""
    a, b = S.shape[:2]
    X = Mu.solve(S.reshape(a, -1)).reshape(a, b, 3)
    P = Mv.solve(X.transpose(1, 0, 2).reshape(b, -1)).reshape(b, a, 3)
    return P.transpose(1, 0, 2)


def unconstrained_surface(Q, s, t, degree, knots_u, knots_v):
    """Surface through every grid point at parameters ``(s_k, t_l)`` (2.9)-(2.12)."""
    p, q = degree
    Mu = BandedSystem(*collocation_rows(p, knots_u, s), what="u interpolation system")
    Mv = BandedSystem(*collocation_rows(q, knots_v, t), what="v interpolation system")
    return BSplineSurface(p, q, knots_u, knots_v, _solve_rows_then_columns(Mu, Mv, Q))


# -- constrained (2.13)-(2.14) -----------------------------------------------------------
def _constrained_rows(degree, knots, params):
    n = len(params)
    sites = np.concatenate([params[:1], params, params[-1:]])
    orders = np.zeros(n + 2, dtype=int)
    orders[1] = orders[-2] = 1
    # row order (2.14): N(s0), N'(s0), N(s1).., N'(s_last), N(s_last)
    return collocation_rows(degree, knots, sites, orders)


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
        self.Mu = BandedSystem(*_constrained_rows(p, self.knots_u, self.s),
                               what="constrained u interpolation system")
        self.Mv = BandedSystem(*_constrained_rows(q, self.knots_v, self.t),
                               what="constrained v interpolation system")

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

    def twist_influence(self):
        """``G`` (4, 4): mid-point of corner patch ``c`` for a unit scalar twist at ``c'``.

        A unit twist at ``[S]`` entry ``(r, c)`` gives the rank-one pole array
        ``(M^-1 e_r)(N^-1 e_c)^T`` (two extra solves with the stored factors).
        """
        R, C = self.shape
        _, (r0, r1) = layout_index(R)
        _, (c0, c1) = layout_index(C)
        eu = np.zeros((R + 2, 2))
        eu[[r0, r1], [0, 1]] = 1.0
        ev = np.zeros((C + 2, 2))
        ev[[c0, c1], [0, 1]] = 1.0
        au, av = self.Mu.solve(eu), self.Mv.solve(ev)   # (R+2, 2), (C+2, 2)
        mid = tw.corner_midparams(self.s, self.t)
        p, q = self.degree
        bu = basis_matrix(p, self.knots_u, R + 2, mid[:, 0])[0] @ au   # (4, 2)
        bv = basis_matrix(q, self.knots_v, C + 2, mid[:, 1])[0] @ av   # (4, 2)
        G = np.zeros((4, 4))
        for c in range(4):
            for c2, (a, b) in enumerate(tw.CORNERS):
                G[c, c2] = bu[c, a] * bv[c, b]
        return G


# -- cross-boundary derivatives ---------------------------------------------------------
def _own_magnitudes(points, params, parameterisation, tangent_method):
    """``(magnitude method, custom values)`` for "Own" at reconciled parameters.

    A W/FSimp/CO method's own end values (3.4)-(3.5) are ``a_0/Δ_0`` and
    ``b_{M-1}/Δ_{M-1}``; the segment magnitudes ``a, b`` are geometric, so the
    reconciled intervals replace the row's own ones.  Point-only methods use their
    thesis pairing (TCL/TAL).
    """
    from nurbs_wb.core.magnitudes import OWN_PAIRING
    res = _curve_params(points, parameterisation, tangent_method)
    if res.tau0 is not None:
        d_own, d = np.diff(res.params), np.diff(params)
        return "Custom", (res.tau0 * d_own[0] / d[0], res.tau1 * d_own[-1] / d[-1])
    if parameterisation not in OWN_PAIRING:
        raise InputError("the %s parameterisation has no own derivative magnitudes; "
                         "choose TCL, TAL, FSimp or FO" % parameterisation)
    return OWN_PAIRING[parameterisation], None


def estimate_cross_derivatives(Q, s, t, degree=(3, 3), parameterisation="W1",
                               magnitudes="FO", knots="natural", tangent_method="circle"):
    """``(Du (2, C, 3), Dv (R, 2, 3), warnings)`` from the curve core (thesis §2.7).

    ``knots``: a knot method, or the pair ``(knots_u, knots_v)`` of flat vectors.

    Column ``l`` (points ``Q[:, l]`` at parameters ``s``) is interpolated by
    :func:`nurbs_wb.core.interpolate.interpolate_curve` with tangents estimated from
    the grid and magnitudes by ``magnitudes``; its end derivatives are ``S_u`` on the
    first and last rows.  Rows likewise give ``S_v``.
    """
    from nurbs_wb.core.interpolate import interpolate_curve
    if magnitudes == "Custom":
        raise InputError("Custom magnitudes: supply cross_derivatives=(Du, Dv) instead")
    R, C = Q.shape[:2]
    Du = np.zeros((2, C, 3))
    Dv = np.zeros((R, 2, 3))
    warnings = []

    ku, kv = (knots, knots) if isinstance(knots, str) else knots

    def ends(points, params, deg, what, kn):
        mag, custom = magnitudes, None
        if magnitudes == "Own":
            mag, custom = _own_magnitudes(points, params, parameterisation, tangent_method)
        _, build = interpolate_curve(points, degree=deg, parameterisation=parameterisation,
                                     magnitudes=mag, knots=kn, constrained=True,
                                     parameters=params, end_magnitudes=custom,
                                     tangent_method=tangent_method)
        warnings.extend("%s: %s" % (what, w) for w in (build.warnings or []))
        return np.asarray(build.end_derivatives, dtype=float)

    for l in range(C):
        Du[:, l] = _along("column", l, ends, Q[:, l], s, degree[0], "column %d" % l, ku)
    for k in range(R):
        Dv[k] = _along("row", k, ends, Q[k], t, degree[1], "row %d" % k, kv)
    return Du, Dv, warnings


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
def corner_twists(layout, Q, Du, Dv, method, lambda_limit=False):
    """``(twists (4, 3), adini (4, 3), λ or None, warnings)`` for a twist method."""
    tw.check_twist_method(method)
    s, t = layout.s, layout.t
    adini = tw.adini_twists(Q, Du, Dv, s, t)
    warnings = []
    if method == "zero":
        return np.zeros((4, 3)), adini, None, warnings
    if method == "adini":
        return adini, adini, None, warnings
    if method == "bessel":
        return tw.bessel_twists(Q, s, t), adini, None, warnings
    su, sv = len(s) - 1, len(t) - 1
    if su == 1 and sv == 1:
        return adini, adini, None, ["single patch: the improved twist equals the Adini twist"]
    if layout.degree != (3, 3):
        warnings.append("the improved twist's λ is derived for bicubic surfaces; degree %r "
                        "uses it as an approximation" % (layout.degree,))
    lam = tw.lambda_spans(su, sv, limit=lambda_limit)
    zero = layout.surface(Q, Du, Dv, np.zeros((4, 3)))
    mid = tw.corner_midparams(s, t)
    B0 = zero.evaluate(mid[:, 0], mid[:, 1])
    coons = tw.coons_midpoints(Q, s, t, zero.evaluate)
    G = layout.twist_influence()
    try:
        imp = tw.improved_twists(adini, coons, B0, G, lam)
    except NurbsError as exc:
        warnings.append("%s; the Adini twists were used" % exc)
        return adini, adini, lam, warnings
    return imp, adini, lam, warnings


# -- public entry point ---------------------------------------------------------------
def _degree_pair(degree):
    if np.ndim(degree) == 0:
        degree = (degree, degree)
    try:
        p, q = (int(d) for d in degree)
    except (TypeError, ValueError):
        raise InputError("degree must be an integer or a pair (p, q), got %r" % (degree,))
    if p < 1 or q < 1 or (p, q) != tuple(degree):
        raise InputError("degrees must be positive integers, got %r" % (degree,))
    return p, q


def interpolate_surface(grid, parameterisation="W1", magnitudes="FO", twist="improved",
                        constrained=True, degree=(3, 3), knots="natural",
                        cross_derivatives=None, twists=None, params=None,
                        tangent_method="circle", lambda_limit=False):
    """Interpolate a point grid; returns ``(BSplineSurface, SurfaceBuild)``.

    ``grid``: ``(R, C, 3)`` array or list of equal-length rows.  ``params``:
    optional ``(s, t)`` (else :func:`reconcile_parameters` with
    ``parameterisation``).  ``knots``: a method of :mod:`nurbs_wb.core.knots` or an
    explicit pair of flat knot vectors.  ``constrained=True``: (2.13)-(2.14), with
    ``cross_derivatives=(Du, Dv)`` supplied or estimated (``magnitudes``), and
    ``twists`` (4, 3) supplied or made by the ``twist`` method
    (:data:`nurbs_wb.core.twist.TWIST_METHODS`); ``lambda_limit`` uses λ (6.21)
    instead of λ_s (6.18).  ``constrained=False``: (2.9)-(2.12), any degree.
    """
    p, q = _degree_pair(degree)
    if constrained:
        if p < 2 or q < 2:
            raise InputError("constrained surface interpolation needs degree >= 2 in both "
                             "directions (got %r)" % ((p, q),))
        Q = validate_grid(grid, max(2, p - 1), max(2, q - 1))
        if twists is None:
            tw.check_twist_method(twist)
    else:
        Q = validate_grid(grid, p + 1, q + 1)
    R, C = Q.shape[:2]
    warnings = []
    if params is not None:
        try:
            ps, pt = params
        except (TypeError, ValueError):
            raise InputError("params must be a pair (s, t) of parameter arrays")
        s, t = _check_params(ps, R, "u (row)"), _check_params(pt, C, "v (column)")
    else:
        s, t, w = reconcile_parameters(Q, parameterisation, tangent_method)
        warnings += w
    ku, kv = _knots_for(knots, s, t, (p, q), constrained)
    build = SurfaceBuild(s, t, ku, kv, (p, q), constrained,
                         parameterisation if params is None else "given", warnings=warnings)
    if not constrained:
        return unconstrained_surface(Q, s, t, (p, q), ku, kv), build
    layout = ConstrainedLayout(s, t, (p, q), ku, kv)
    if cross_derivatives is not None:
        Du, Dv = _check_cross(cross_derivatives, R, C)
        build.magnitudes = "given"
    else:
        Du, Dv, w = estimate_cross_derivatives(Q, s, t, (p, q), parameterisation, magnitudes,
                                               knots if isinstance(knots, str) else (ku, kv),
                                               tangent_method)
        warnings += w
        build.magnitudes = magnitudes
    build.cross_derivatives = (Du, Dv)
    if twists is not None:
        T = np.asarray(twists, dtype=float)
        if T.shape != (4, 3) or not np.all(np.isfinite(T)):
            raise InputError("twists must be a finite (4, 3) array in corner order %s"
                             % ", ".join(tw.CORNER_LABELS))
        build.twist_method = "given"
        build.adini_twists = tw.adini_twists(Q, Du, Dv, s, t)
    else:
        T, adini, lam, w = corner_twists(layout, Q, Du, Dv, twist, lambda_limit)
        warnings += w
        build.twist_method, build.adini_twists, build.lam = twist, adini, lam
    build.twists = T
    return layout.surface(Q, Du, Dv, T), build
