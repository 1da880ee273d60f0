"""Spacing of data points on a curve source (thesis Chapter 5; docs/methods.md#spacing,
anchors ``spacing-<id>``).

``space_points(source, n, spacing=...)`` places ``n`` points on any source implementing
the ``CurveSource`` protocol (:mod:`nurbs_wb.core.curve_source`) with fixed end points;
the methods are the records of kind ``spacing`` in :mod:`nurbs_wb.core.methods`:

* ``distance`` (5.3): equal arc-length steps ξ_k = k ξ_total/(N−1);
* ``angle`` (5.4): equal steps of the cumulative *absolute* turning ω (monotone
  through inflections, docs/methods.md#decision-absolute-winding);
* ``weighted`` (5.5): ξ_k = ⅓ ξ_k^distance + ⅔ ξ_k^angle;
* ``mia`` (5.6): maximum inscribed area — at every interior point the tangent is
  parallel to the chord of its neighbours; strictly convex planar curves only
  (:class:`MethodDomainError` otherwise); Newton on all interior points at once
  (tridiagonal Jacobian, :class:`~nurbs_wb.core.banded.BandedSystem`) from the
  weighted spacing; fallback: red–black Gauss–Seidel with a bracketed root per
  point, polished by a Newton-type solve of the whole system;
* ``cpd`` (5.7)–(5.9): constant projected distance — d_k + e_k equal on all N−1
  spans, with d_k = |c_k × t_{k+1}|, e_k = |c_k × t_k|, c_k = Q_{k+1} − Q_k
  (docs/thesis_errata.md#erratum-cpd-range); Newton on the N−2 equations
  g_k − g_{k+1} = 0 for all interior points at once (tridiagonal Jacobian from analytic derivatives, dt/du = κ n |C'|;
  damped, gaps kept positive) from equal steps of ∫√|κ| (then from the weighted
  spacing); fallback: shooting from ξ_0 = 0 for a trial D (first crossing of
  g(ξ_k, ξ) = D), bisection on D over many trial values at once until the last
  span also equals D.  A Newton solution is used only if it is the shooting one
  (first crossings), unless shooting fails;
* ``icpd``: CPD where a span containing an inflection uses the end point and
  tangent reflected in the tangent line at the inflection (docs/methods.md#spacing-icpd); equal to
  CPD on non-inflecting curves.

For a :class:`~nurbs_wb.core.curve_source.PointString` the continuous solution
is snapped to the nearest given samples (distinct; thesis §5.4.3,
docs/methods.md#decision-point-string), and the
points and tangents are those of the samples.

The solvers run on the source's native parameter (``domain``,
``frame_at_parameter``, ``jet_at_parameter``; no arc length inversion inside the
iterations).
"""
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from nurbs_wb.core import methods as _methods
from nurbs_wb.core.limits import MAX_CURVE_POINTS, check_count
from nurbs_wb.core.progress import as_progress
from nurbs_wb.core.records import BuildWarning, Built, as_warnings
from nurbs_wb.deprecation import renamed_field, renamed_module_names, renamed_options
from nurbs_wb.errors import InputError, MethodDomainError

SPACING_METHODS = _methods.ids("spacing")


@dataclass
class SpacingRecord:
    """Points placed on a source.

    ``lengths`` ξ_k, ``points``/``tangents`` (N, 3), ``condition`` measures how well
    the defining condition holds (see :func:`condition_of`), ``condition_name``
    says what it is; ``indices`` are the chosen sample indices for point strings.
    """
    lengths: np.ndarray
    points: np.ndarray
    tangents: np.ndarray
    spacing: str
    condition: float
    condition_name: str = ""
    warnings: List[BuildWarning] = field(default_factory=list)
    indices: Optional[np.ndarray] = None
    iterations: int = 0
    method = renamed_field("spacing")


def _illinois(f, a, b, fa, fb, xtol, maxit=200):
    """Vectorised bracketed root of ``f(x, idx)`` with ``fa <= 0 < fb`` (Illinois, with
    a bisection step every eighth iteration)."""
    a, b, fa, fb = (np.array(v, dtype=float) for v in (a, b, fa, fb))
    x = 0.5 * (a + b)
    active = np.nonzero(b - a > xtol)[0]
    side = np.zeros(a.shape, int)
    for it in range(maxit):
        if active.size == 0:
            break
        A, B, FA, FB = a[active], b[active], fa[active], fb[active]
        with np.errstate(divide="ignore", invalid="ignore"):
            c = (A * FB - B * FA) / (FB - FA)
        bad = ~np.isfinite(c) | (c <= A) | (c >= B)
        if it % 8 == 7:
            bad[:] = True
        c = np.where(bad, 0.5 * (A + B), c)
        fc = f(c, active)
        left = fc <= 0
        sd = side[active]
        # Illinois: halve the retained end's value when the same side is kept twice
        FB = np.where(left & (sd == -1), 0.5 * FB, FB)
        FA = np.where(~left & (sd == 1), 0.5 * FA, FA)
        A = np.where(left, c, A)
        FA = np.where(left, fc, FA)
        B = np.where(left, B, c)
        FB = np.where(left, FB, fc)
        a[active], b[active], fa[active], fb[active] = A, B, FA, FB
        side[active] = np.where(left, -1, 1)
        x[active] = c
        done = (B - A <= xtol) | (fc == 0)
        active = active[~done]
    return np.where(fa == 0, a, x)


# ----------------------------------------------------------------- helpers
def _check(source, n):
    if not isinstance(n, (int, np.integer, float, np.floating)) or not np.isfinite(n) \
            or int(n) != n or n < 2:
        raise InputError("the number of points must be an integer >= 2, got %s" % (n,))
    if not getattr(source, "length", 0) > 0:
        raise InputError("the source curve has zero length")
    return check_count(n, MAX_CURVE_POINTS, "the number of points", "space fewer points")


def length_at_winding(source, omega):
    """Arc lengths ξ with ω(ξ) = ``omega`` (absolute turning; vectorised).

    Uses the source's winding table: inside a table interval the tangent angle is
    monotone, so the root is bracketed and found by Illinois iteration.
    """
    nodes = source.winding_table().nodes
    omega = np.atleast_1d(np.asarray(omega, float))
    total = source.total_winding
    om = np.clip(omega, 0.0, total)
    w_nodes = np.maximum.accumulate(source.winding_at_length(nodes))
    j = np.clip(np.searchsorted(w_nodes, om, side="left") - 1, 0, len(nodes) - 2)
    a, b = nodes[j], nodes[j + 1]
    fa, fb = w_nodes[j] - om, w_nodes[j + 1] - om

    def f(x, idx):
        return source.winding_at_length(x) - om[idx]
    exact_a = fa >= 0
    x = _illinois(f, a, b, np.minimum(fa, 0.0), np.maximum(fb, 1e-300), 1e-15 * source.length)
    return np.where(exact_a, a, np.where(om >= total, source.length, x))


def cpd_sums(source, lengths, inflecting=False):
    """The span sums d_k + e_k of (5.7) at the arc lengths ``lengths``.

    ``inflecting=True`` uses the ICPD reflection for spans containing inflections.
    """
    u = source.parameter_at_length(np.asarray(lengths, float))
    P, T = source.point_at_parameter(u), source.tangent_at_parameter(u)
    refl = _reflections(source) if inflecting else []
    return _g(P[:-1], T[:-1], u[:-1], P[1:], T[1:], u[1:], refl)


def mia_residuals(points, tangents):
    """|(Q_{k+1} − Q_{k−1}) × t_k| / |Q_{k+1} − Q_{k−1}| at the interior points (5.6)."""
    chord = points[2:] - points[:-2]
    cr = np.linalg.norm(np.cross(chord, tangents[1:-1]), axis=1)
    return cr / np.linalg.norm(chord, axis=1)


def _reflections(source):
    """(u_f, F, b) per inflection: tangent-line reflection data (ICPD)."""
    if source.normal is None:
        return []
    out = []
    for xi_f in source.inflection_lengths():
        uf = float(source.parameter_at_length(np.array([xi_f]))[0])
        F = source.point_at_parameter(np.array([uf]))[0]
        t = source.tangent_at_parameter(np.array([uf]))[0]
        b = np.cross(source.normal, t)
        out.append((uf, F, b / np.linalg.norm(b)))
    return _Reflections(sorted(out, key=lambda r: r[0]))


class _Reflections(list):
    """The ``(u_f, F, b)`` of the inflections in parameter order, with ``uf`` as an array
    and the prefix compositions ``M_j = R_0 o ... o R_{j-1}`` of the reflections
    (``R_j x = A_j x + t_j``, ``A_j = I - 2 b b^T``, ``t_j = 2 (F.b) b``) as ``A`` (J+1, 3, 3)
    and ``t`` (J+1, 3): the reflections of a span, ``R_i o ... o R_{k-1}``, are then
    ``M_i^-1 o M_k`` (``M^-1 x = A^T (x - t)``: the linear parts are orthogonal), one
    product per span whatever the number of inflections inside it."""

    def __init__(self, items):
        super().__init__(items)
        self.uf = np.array([r[0] for r in self])
        self.A = np.empty((len(self) + 1, 3, 3))
        self.t = np.empty((len(self) + 1, 3))
        self.A[0], self.t[0] = np.eye(3), 0.0
        for j, (_, F, b) in enumerate(self):
            b = np.asarray(b, dtype=float)
            Aj = np.eye(3) - 2.0 * np.outer(b, b)
            self.A[j + 1] = self.A[j] @ Aj
            self.t[j + 1] = self.A[j] @ (2.0 * (np.asarray(F, dtype=float) @ b) * b) + self.t[j]


def _g(Ps, Ts, us, Pe, Te, ue, refl):
    """d + e of the chord from (Ps, Ts) to (Pe, Te); ICPD reflections when given."""
    Pe, (Te,) = _reflect_ends(us, ue, [Te], Pe, refl)
    c = Pe - Ps
    return np.linalg.norm(np.cross(c, Te), axis=1) + np.linalg.norm(np.cross(c, Ts), axis=1)


def _reflect_ends(us, ue, vectors, points, refl):
    """ICPD: reflect the span end data in the tangent line of each inflection inside
    the span (farthest first, docs/methods.md#spacing-icpd).  ``points`` are reflected about ``F``,
    ``vectors`` (tangents and derivatives) by the linear part only.  Only the inflections
    inside some span are visited (the inflections of a span are a run of the sorted
    list), so a few spans near each other cost a few operations, not one per
    inflection of the curve."""
    if not refl:
        return points, vectors
    if not isinstance(refl, _Reflections):
        refl = _Reflections(refl)
    us, ue = np.broadcast_to(us, points.shape[:1]), np.broadcast_to(ue, points.shape[:1])
    first = np.searchsorted(refl.uf, us, side="right")   # first inflection with uf > us
    stop = np.searchsorted(refl.uf, ue, side="left")      # past the last with uf < ue
    has = np.nonzero(first < stop)[0]
    if not has.size:
        return points, vectors
    Af, tf = refl.A[first[has]], refl.t[first[has]]
    L = np.einsum("nji,njk->nik", Af, refl.A[stop[has]])     # A_first^T A_stop
    shift = np.einsum("nji,nj->ni", Af, refl.t[stop[has]] - tf)
    points, vectors = points.copy(), [v.copy() for v in vectors]
    points[has] = np.einsum("nik,nk->ni", L, points[has]) + shift
    for v in vectors:
        v[has] = np.einsum("nik,nk->ni", L, v[has])
    return points, vectors


def _cpd_sums_and_slopes(P, T, dP, dT, u, refl):
    """g_k = d_k + e_k (5.7) of every span and its derivatives ∂g_k/∂u_k, ∂g_k/∂u_{k+1}.

    With c = Q_e − Q_s, w = c × t: ∂|w| = ŵ · ∂w (ŵ = 0 where w = 0)."""
    us, ue = u[:-1], u[1:]
    Ps, Ts, dPs, dTs = P[:-1], T[:-1], dP[:-1], dT[:-1]
    Pe, (Te, dPe, dTe) = _reflect_ends(us, ue, [T[1:], dP[1:], dT[1:]], P[1:], refl)
    c = Pe - Ps
    we, ws = np.cross(c, Te), np.cross(c, Ts)
    ne, ns = np.linalg.norm(we, axis=1), np.linalg.norm(ws, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        he = np.where(ne[:, None] > 0, we / ne[:, None], 0.0)
        hs = np.where(ns[:, None] > 0, ws / ns[:, None], 0.0)
    dPsT = np.cross(dPs, Te), np.cross(dPs, Ts)
    a = -np.sum(he * dPsT[0], 1) + np.sum(hs * (np.cross(c, dTs) - dPsT[1]), 1)
    b = np.sum(he * (np.cross(dPe, Te) + np.cross(c, dTe)), 1) + np.sum(hs * np.cross(dPe, Ts), 1)
    return ne + ns, a, b


def _tridiagonal(lower, diag, upper):
    """LAPACK band storage (kl = ku = 1) of rows ``lower·x_{i−1} + diag·x_i + upper·x_{i+1}``."""
    ab = np.zeros((3, diag.size))
    ab[0, 1:], ab[1], ab[2, :-1] = upper[:-1], diag, lower[1:]
    return ab


def _newton_spacing(system, u, span, maxit=60, noise=0.0, progress=None):
    """Damped Newton on the interior parameters ``u[1:-1]`` (ends fixed).

    ``system(u) -> (F, ab, scale)``: the residuals of the N−2 interior equations,
    their tridiagonal Jacobian in band storage (solved by
    :class:`~nurbs_wb.core.banded.BandedSystem`) and the size of a typical residual.
    Steps are cut so that no gap between neighbours shrinks by more than half
    (ξ stays strictly increasing); a full step is taken unless ‖F‖ grows beyond ten
    times its recent maximum, otherwise it is backtracked until ‖F‖ falls below that
    maximum (non-monotone line search: Newton may climb briefly out of a poor start).
    ``noise``: the round-off of one residual (the floor below which ‖F‖ is converged is
    at least that).  Returns ``(u, iterations)`` or ``(None, iterations)`` when it does
    not converge.  ``progress`` is checked every iteration (it may cancel).
    """
    progress = as_progress(progress)
    u = np.array(u, float)
    F, ab, scale = system(u)
    fn = np.linalg.norm(F)
    recent = [fn]
    floor = max(1e-12 * scale, noise) * np.sqrt(F.size)
    best, last_step = (fn, u), np.inf
    for it in range(1, maxit + 1):
        progress.check()
        step = _newton_step(F, ab)
        if step is None:
            return None, it
        alpha = _gap_keeping_fraction(u, step)
        size = np.max(np.abs(step))
        tiny = size <= 1e-13 * span
        if fn <= floor and size >= 0.5 * last_step:
            return best[1], it - 1          # round-off level: steps no longer shrink
        last_step = size
        taken = _line_search(system, u, step, alpha, max(recent[-5:]), tiny)
        if taken is None:
            return (u, it) if fn <= floor else (None, it)
        u, F, ab, fn = taken
        recent.append(fn)
        if fn < best[0]:
            best = (fn, u)
        if tiny:
            return u, it
    return None, maxit


def _newton_step(F, ab):
    """The Newton step ``-J^-1 F`` (tridiagonal ``J`` in band storage), or None when the
    system is not finite or singular."""
    from nurbs_wb.core.banded import BandedSystem
    from nurbs_wb.errors import SingularSystemError
    if not (np.all(np.isfinite(F)) and np.all(np.isfinite(ab))):
        return None
    try:
        step = -BandedSystem.from_band(1, 1, ab, "spacing Newton system").solve(F)
    except SingularSystemError:
        return None
    return step if np.all(np.isfinite(step)) else None


def _gap_keeping_fraction(u, step):
    """The largest fraction (<= 1) of the interior ``step`` that shrinks no gap between
    neighbours by more than half."""
    full = np.concatenate([[0.0], step, [0.0]])
    gaps, dg = np.diff(u), np.diff(full)
    closing = dg < -0.5 * gaps
    return min(1.0, float(np.min(0.5 * gaps[closing] / -dg[closing])))\
        if closing.any() else 1.0


def _line_search(system, u, step, alpha, ref, tiny):
    """Take ``alpha * step`` unless ‖F‖ grows beyond ten times ``ref`` (its recent maximum);
    then halve it until ‖F‖ falls below ``ref`` -> ``(u, F, ab, ‖F‖)``, or None when the
    step vanishes first."""
    bound = 10.0 * ref
    while True:
        un = u.copy()
        un[1:-1] += alpha * step
        Fn, abn, _ = system(un)
        fnn = np.linalg.norm(Fn)
        if tiny or fnn <= bound:
            return un, Fn, abn, fnn
        alpha *= 0.5
        bound = (1.0 - 1e-4 * alpha) * ref
        if alpha < 1e-5:
            return None


def _cpd_newton(source, n, refl, u_start, progress=None):
    """CPD (5.7)–(5.9) by Newton on (d_k+e_k) − (d_{k+1}+e_{k+1}) = 0, k = 0..N−3.

    Row k involves u_k, u_{k+1}, u_{k+2}: a tridiagonal Jacobian from
    :func:`_cpd_sums_and_slopes`.  Returns ``(u, iterations, first)`` — ``u`` is
    ``None`` when Newton fails; ``first`` says whether the solution is the shooting
    one (each Q_{k+1} the first point after Q_k where g reaches D, checked at a few
    points inside every span)."""
    u0, u1 = source.domain
    span = u1 - u0

    def system(u):
        g, a, b = _cpd_sums_and_slopes(*source.jet_at_parameter(u), u, refl)
        F = g[:-1] - g[1:]
        lower, diag, upper = a[:-1], b[:-1] - a[1:], -b[1:]
        return F, _tridiagonal(lower, diag, upper), float(np.mean(g))
    u, it = _newton_spacing(system, u_start, span,
                            noise=2.0 * _sum_noise(source.frame_at_parameter(u_start)[0]),
                            progress=progress)
    if u is None or not np.all(np.diff(u) > 0):
        return None, it, False
    frames = _frames_pair(source, u)
    g = _g(*frames, refl)
    D = float(np.mean(g))
    noise = _sum_noise(frames[0])
    if not (D > 0 and (g.max() - g.min()) <= max(1e-10 * D, 4.0 * noise)):
        return None, it, False
    q = np.linspace(0.0, 1.0, 9)[1:-1]
    us = np.repeat(u[:-1], q.size)
    x = us + np.repeat(np.diff(u), q.size) * np.tile(q, n - 1)
    Ps, Ts = source.frame_at_parameter(us)
    gi = _g(Ps, Ts, us, *source.frame_at_parameter(x), x, refl)
    return u, it, not np.any(gi >= D * (1 + 1e-12) + 4.0 * noise)


def _sum_noise(points):
    """Round-off of a span sum ``d + e`` (5.7): chords are differences of positions, so
    their cross products carry an absolute error of a few ``eps |P|`` whatever the span
    length - relative to ``D ~ 1/N^2`` it grows with the point count, and tests of
    equality or of first crossings must allow it (else Newton's converged solution is
    rejected and the slow shooting fallback runs)."""
    return 16.0 * np.finfo(float).eps * float(np.abs(points).max())


def _frames_pair(source, u):
    """``(Ps, Ts, us, Pe, Te, ue)`` of consecutive points, for :func:`_g`."""
    P, T = source.frame_at_parameter(u)
    return P[:-1], T[:-1], u[:-1], P[1:], T[1:], u[1:]


def _mia_newton(source, nrm, u_start, progress=None):
    """MIA (5.6) by Newton on ((Q_{k+1} − Q_{k−1}) × t_k)·n = 0 (tridiagonal Jacobian).

    Returns ``(u, iterations)`` or ``(None, it)``; a solution is accepted only where
    the Gauss–Seidel bracket holds (the chord crosses the tangent direction between
    the neighbours), so the fallback reports a span turning too far."""
    u0, u1 = source.domain
    span = u1 - u0

    def system(u):
        P, T, dP, dT = source.jet_at_parameter(u)
        chord = P[2:] - P[:-2]
        Tk = T[1:-1]
        F = np.cross(chord, Tk) @ nrm
        lower = -(np.cross(dP[:-2], Tk) @ nrm)
        diag = np.cross(chord, dT[1:-1]) @ nrm
        upper = np.cross(dP[2:], Tk) @ nrm
        return F, _tridiagonal(lower, diag, upper), float(np.mean(np.linalg.norm(chord, axis=1)))
    u, it = _newton_spacing(system, u_start, span, progress=progress)
    if u is None or not np.all(np.diff(u) > 0):
        return None, it
    P, T = source.frame_at_parameter(u)
    chord = P[2:] - P[:-2]
    fa, fb = np.cross(chord, T[:-2]) @ nrm, np.cross(chord, T[2:]) @ nrm
    if not np.all(fa * fb < 0):
        return None, it
    return u, it


# ----------------------------------------------------------------- methods
def distance_spacing(source, n, progress=None):
    """Distance (5.3): equal arc-length steps."""
    return np.linspace(0.0, source.length, n), 0, []


def angle_spacing(source, n, progress=None):
    """Angle (5.4): equal steps of the cumulative absolute turning."""
    total = source.total_winding
    if not total > 1e-12:
        return (np.linspace(0.0, source.length, n), 0,
                [BuildWarning("the curve does not turn (total winding 0): angle spacing "
                              "degenerates to distance spacing")])
    xi = length_at_winding(source, np.linspace(0.0, total, n))
    xi[0], xi[-1] = 0.0, source.length
    return xi, 0, []


def weighted_spacing(source, n, progress=None):
    """Weighted (5.5): ⅓ distance + ⅔ angle."""
    xa, _, w = angle_spacing(source, n)
    return np.linspace(0.0, source.length, n) / 3.0 + 2.0 * xa / 3.0, 0, w


def _sqrt_curvature_lengths(source, n, samples=4097):
    """Start for CPD: equal steps of ∫ √|κ| dξ (short spans: d + e ≈ |κ| Δξ², so
    equal d + e means Δξ ∝ |κ|^(−1/2)); a small floor keeps straight parts finite."""
    xi = np.linspace(0.0, source.length, max(samples, 8 * n + 1))
    w = np.sqrt(np.abs(source.curvature_at_length(xi)))
    w = w + 1e-2 * np.mean(w) + 1e-300
    c = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(xi))])
    out = np.interp(np.linspace(0.0, c[-1], n), c, xi)
    out[0], out[-1] = 0.0, source.length
    return out, 0, []


def check_convex(source):
    """The domain of MIA: a planar, strictly convex source, else
    :class:`MethodDomainError` naming what fails and the method to use instead."""
    if source.normal is None:
        raise MethodDomainError("MIA spacing needs a planar, strictly convex curve; this "
                                "curve is not planar: use 'cpd' or 'weighted'")
    infl = source.inflection_lengths()
    if infl.size:
        raise MethodDomainError(
            "MIA spacing needs a strictly convex curve, but this curve inflects at "
            "xi = %s (of length %.6g): use 'cpd' or 'icpd'"
            % (", ".join("%.6g" % x for x in infl), source.length))
    k = source.curvature_at_length(np.linspace(0.0, source.length, 2049))
    kmax = np.max(np.abs(k))
    if not kmax > 0 or np.min(np.abs(k)) <= 1e-12 * kmax:
        raise MethodDomainError("MIA spacing needs a strictly convex curve, but the "
                                "curvature vanishes (a straight part): use 'cpd'")


def mia_spacing(source, n, progress=None):
    """MIA (5.6) on a source inside :func:`check_convex` (see :func:`_mia`)."""
    return _mia(source, n, progress=progress)


def _mia(source, n, newton=True, progress=None):
    """MIA arc lengths: Newton (:func:`_mia_newton`) from the weighted spacing, else
    red–black Gauss–Seidel (``newton=False`` forces it); at most 200 sweeps, each
    reported to ``progress`` (which may cancel)."""
    progress = as_progress(progress)
    if n < 3:
        return np.array([0.0, source.length]), 0, []
    nrm = source.normal
    xi0, _, warn = weighted_spacing(source, n)
    u0, u1 = source.domain
    u = source.parameter_at_length(xi0)
    u[0], u[-1] = u0, u1
    P = source.point_at_parameter(u)
    span = u1 - u0
    xtol = 1e-15 * span

    def residual_at(uk, k, P):
        chord = P[k + 1] - P[k - 1]
        return np.cross(chord, source.tangent_at_parameter(uk)) @ nrm

    # convex curve turning left (kappa > 0): chord x t < 0 at Q_{k-1}, > 0 at Q_{k+1}
    u_new, it = _mia_newton(source, nrm, u, progress) if newton else (None, 0)
    if u_new is not None:
        return source.length_at_parameter(u_new), it, warn
    # fallback: red-black Gauss-Seidel with a bracketed root per point
    kmid = source.curvature_at_length(0.5 * source.length)
    sign = -1.0 if kmid > 0 else 1.0
    it = 0
    for it in range(1, 201):
        progress.update(0.2 + 0.8 * it / 200.0, "MIA spacing: sweep %d" % it)
        umax = 0.0
        for parity in (1, 2):
            k = np.arange(parity, n - 1, 2)
            if k.size == 0:
                continue
            a, b = u[k - 1], u[k + 1]
            fa = -sign * residual_at(a, k, P)
            fb = -sign * residual_at(b, k, P)
            ok = (fa <= 0) & (fb >= 0)
            if not ok.all():
                raise MethodDomainError("MIA spacing did not bracket a solution (a span turns "
                                        "by more than 180 degrees?): use 'cpd' or more points")
            f = lambda x, idx: -sign * residual_at(x, k[idx], P)
            new = _illinois(f, a, b, fa, np.maximum(fb, 1e-300), xtol)
            umax = max(umax, np.max(np.abs(new - u[k])))
            u[k] = new
            P[k] = source.point_at_parameter(new)
        if umax < 1e-13 * span:
            break
        if it % 10 == 0:
            u, P = _mia_polish(source, u, P, nrm)
    else:
        warn = list(warn) + [BuildWarning("MIA iteration stopped after %d sweeps (last "
                                          "change %.2g)" % (it, umax))]
    return source.length_at_parameter(u), it, warn


def _mia_polish(source, u, P, nrm):
    """Solve the whole MIA system (5.6) from a Gauss–Seidel start (scipy hybr)."""
    from scipy.optimize import root

    def F(x):
        uu = np.concatenate([[u[0]], x, [u[-1]]])
        PP = source.point_at_parameter(uu)
        return np.cross(PP[2:] - PP[:-2], source.tangent_at_parameter(x)) @ nrm
    sol = root(F, u[1:-1], method="hybr", options={"xtol": 1e-15})
    x = sol.x
    uu = np.concatenate([[u[0]], x, [u[-1]]])
    if np.all(np.isfinite(x)) and np.all(np.diff(uu) > 0) and \
            np.max(np.abs(F(x))) <= np.max(np.abs(F(u[1:-1]))):
        return uu, source.point_at_parameter(uu)
    return u, P


def cpd_spacing(source, n, progress=None):
    """CPD (5.7)–(5.9) (see :func:`_cpd`)."""
    return _cpd(source, n, False, progress=progress)


def icpd_spacing(source, n, progress=None):
    """ICPD: CPD with the end data of spans containing an inflection reflected in the
    tangent line there (see :func:`_cpd`)."""
    return _cpd(source, n, True, progress=progress)


class _CpdEnds:
    """The fixed ends of a CPD problem: native range, end points and tangents, and the
    ICPD reflections."""

    def __init__(self, source, inflecting):
        self.source = source
        self.refl = _reflections(source) if inflecting else []
        self.u0, self.u1 = source.domain
        self.P0, self.T0 = self._frame(self.u0)
        self.P1, self.T1 = self._frame(self.u1)

    def _frame(self, u):
        u = np.array([u])
        return self.source.point_at_parameter(u), self.source.tangent_at_parameter(u)

    def upper_bound(self):
        """The largest single-span value ``g`` from the start: an upper bound of D (for a
        closed curve the chord to the end point vanishes, so g(u0, u1) alone is none)."""
        uu = np.linspace(self.u0, self.u1, 65)[1:]
        Pu, Tu = self.source.frame_at_parameter(uu)
        return float(np.max(_g(np.repeat(self.P0, uu.size, 0), np.repeat(self.T0, uu.size, 0),
                               np.full(uu.size, self.u0), Pu, Tu, uu, self.refl)))


def _cpd(source, n, inflecting=False, trials=12, grid=24, newton=True, progress=None):
    """CPD/ICPD arc lengths: Newton (:func:`_cpd_by_newton`), else shooting on D
    (:func:`_cpd_by_shooting`; ``newton=False`` forces it).  A Newton solution that is
    not the shooting one (first crossings) is used only when shooting fails."""
    ends = _CpdEnds(source, inflecting)
    G = ends.upper_bound()
    if not G > 1e-14 * source.length:
        return (np.linspace(0.0, source.length, n), 0,
                [BuildWarning("the curve is straight (d+e = 0): CPD degenerates to distance "
                              "spacing")])
    if n == 2:
        return np.array([0.0, source.length]), 0, []
    progress = as_progress(progress)
    u, it_newton, other = (_cpd_by_newton(ends, n, progress.span(0.0, 0.3)) if newton
                           else (None, 0, None))
    if u is not None:
        return source.length_at_parameter(u), it_newton, []
    best, rounds = _cpd_by_shooting(ends, n, G, trials, grid, progress.span(0.3, 1.0))
    if (best is None or not np.isfinite(best[1])) and other is not None:
        return source.length_at_parameter(other), rounds + it_newton, []
    if best is None or not np.isfinite(best[1]):
        raise MethodDomainError("CPD shooting found no solution for %d points on this curve" % n)
    u = best[0]
    g = _g(*_frames_pair(source, u), ends.refl)
    frames = _frames_pair(source, u)
    if (g.max() - g.min()) <= max(1e-9 * np.mean(g), 4.0 * _sum_noise(frames[0])):
        return source.length_at_parameter(u), rounds, []
    if other is not None:       # shooting failed; Newton's solution does satisfy (5.9)
        return source.length_at_parameter(other), rounds + it_newton, []
    return source.length_at_parameter(u), rounds, [BuildWarning(
        "CPD did not converge for %d points: the span sums d+e differ by %.2g (relative); "
        "try another number of points or 'weighted'" % (n, (g.max() - g.min()) / np.mean(g)))]


def _cpd_by_newton(ends, n, progress=None):
    """Newton on the whole system from the curvature start, then from the weighted spacing
    (5.5) -> ``(u or None, iterations, other)``: ``u`` is a first-crossing solution;
    ``other`` an equal-sums solution that is not (or None)."""
    source = ends.source
    it_newton, other = 0, None
    starts = [lambda: source.parameter_at_length(_sqrt_curvature_lengths(source, n)[0]),
              lambda: source.parameter_at_length(weighted_spacing(source, n)[0])]
    if n > CONTINUATION_POINTS:
        starts.insert(0, lambda: _coarse_start(ends, n, progress))
    for start in starts:
        u_start = start()
        if u_start is None:
            continue
        u_start[0], u_start[-1] = ends.u0, ends.u1
        u, it, first = _cpd_newton(source, n, ends.refl, u_start, progress)
        it_newton += it
        if u is not None and first:
            return u, it_newton, other
        if u is not None and other is None:
            other = u           # equal sums, but not the first crossings of shooting
    return None, it_newton, other


#: Above this point count CPD/ICPD's Newton starts from the solution for a third of the
#: points (continuation): the iterations stay few, so the cost grows about linearly.
CONTINUATION_POINTS = 1200


def _coarse_start(ends, n, progress=None):
    """A Newton start for ``n`` points: the first-crossing solution for about ``n/3``
    points, interpolated in the point index (the spacing tends to a smooth density as
    the count grows), or None when that solve fails."""
    m = max(CONTINUATION_POINTS // 3, n // 3)
    u, _, _ = _cpd_by_newton(ends, m, progress)
    if u is None:
        return None
    return np.interp(np.linspace(0.0, 1.0, n), np.linspace(0.0, 1.0, m), u)


def _cpd_march(ends, n, D, q, progress=None):
    """Shoot n−2 interior points for each trial D (first crossing of g = D on the grid
    ``q`` of each remaining span, then Illinois); returns u (m, n) and h = g_last − D."""
    source, refl, u0, u1 = ends.source, ends.refl, ends.u0, ends.u1
    grid = q.size
    xtol = 1e-15 * (u1 - u0)
    m = D.size
    U = np.empty((m, n))
    U[:, 0], U[:, -1] = u0, u1
    alive = np.ones(m, bool)
    us = np.full(m, u0)
    Ps, Ts = np.repeat(ends.P0, m, 0), np.repeat(ends.T0, m, 0)
    progress = as_progress(progress)
    for k in range(1, n - 1):
        if k % 16 == 0:
            progress.check()
        span_ends = us[:, None] + (u1 - us)[:, None] * q[None, :]
        E = span_ends.ravel()
        rep = np.repeat(np.arange(m), grid)
        gv = _g(Ps[rep], Ts[rep], us[rep], *source.frame_at_parameter(E), E, refl)
        fv = gv.reshape(m, grid) - D[:, None]
        hit = fv >= 0
        reach = hit.any(axis=1) & alive
        j = np.argmax(hit, axis=1)
        rows = np.arange(m)
        a = np.where(j > 0, span_ends[rows, np.maximum(j - 1, 0)], us)
        fa = np.where(j > 0, fv[rows, np.maximum(j - 1, 0)], -D)
        b, fb = span_ends[rows, j], fv[rows, j]
        alive &= reach
        new = us.copy()
        idx = np.nonzero(alive)[0]
        if idx.size:
            def f(x, ii, idx=idx):
                r = idx[ii]
                return _g(Ps[r], Ts[r], us[r], *source.frame_at_parameter(x), x, refl) - D[r]
            new[idx] = _illinois(f, a[idx], b[idx], np.minimum(fa[idx], 0.0),
                                 np.maximum(fb[idx], 1e-300), xtol)
        new[~alive] = u1
        us = new
        U[:, k] = us
        Ps, Ts = source.frame_at_parameter(us)
    h = _g(Ps, Ts, us, np.repeat(ends.P1, m, 0), np.repeat(ends.T1, m, 0), np.full(m, u1),
           refl) - D
    h[~alive] = -np.inf
    return U, h


_OFFSETS = np.array([1e-1, 1e-2, 1e-3, 1e-5, 1e-7, 1e-10])
_OFFSETS = np.concatenate([-_OFFSETS, _OFFSETS[::-1]])


def _cpd_trials(lo, hi, h_lo, h_hi, rounds, trials):
    """The next trial values of D inside the bracket ``[lo, hi]`` (empty: stop)."""
    if np.isfinite(h_hi) and rounds > 1:
        # trials around the secant estimate, at several scales of the bracket
        est = lo + (hi - lo) * h_lo / (h_lo - h_hi)
        D = np.clip(est + (hi - lo) * _OFFSETS, lo, hi)
        return np.unique(D[(D > lo) & (D < hi)])
    if lo > 0 and np.isfinite(h_hi):
        return lo + (hi - lo) * np.arange(1, trials + 1) / (trials + 1)
    # D ~ G / n^2 spans many scales: geometric trials inside the bracket
    return np.geomspace(max(lo, hi * 1e-9), hi, trials + 2)[1:-1]


def _cpd_by_shooting(ends, n, G, trials, grid, progress=None):
    """Bisection on D over many trial values at once until the last span also equals D
    -> ``(best (u, h, D) or None, rounds)``.  h(D) = g_last − D decreases with D; h(0) > 0,
    h(G) < 0 (or unreachable)."""
    q = (np.arange(1, grid + 1) / grid) ** 2
    lo, hi, h_lo, h_hi = 0.0, G, G, -np.inf
    rounds = 0
    best = None
    progress = as_progress(progress)
    while hi - lo > 4e-16 * hi and rounds < 80:
        rounds += 1
        progress.update(rounds / 80.0, "CPD spacing: shooting round %d" % rounds)
        D = _cpd_trials(lo, hi, h_lo, h_hi, rounds, trials)
        if D.size == 0:
            break
        U, h = _cpd_march(ends, n, D, q, progress)
        pos = np.nonzero(h > 0)[0]
        jl = pos[-1] if pos.size else -1
        if jl >= 0:
            lo, h_lo = D[jl], h[jl]
        if jl + 1 < D.size:
            hi, h_hi = D[jl + 1], h[jl + 1]
        k = int(np.argmin(np.abs(h)))
        if best is None or abs(h[k]) < abs(best[1]):
            best = (U[k].copy(), h[k], D[k])
        if abs(h[k]) <= 1e-14 * D[k]:
            break
    return best, rounds


@renamed_options(old_positional=("method", "points", "tangents"),
                 renamed={"method": "spacing"})
def condition_of(source, lengths, *, spacing, points=None, tangents=None):
    """How well the defining condition of ``spacing`` holds at ``lengths``.

    distance: relative spread of Δξ; angle: relative spread of Δω; weighted:
    max |ξ − (⅓ξ^d + ⅔ξ^a)| / length; mia: max |chord × t_k| / |chord| (sine of the
    chord–tangent angle); cpd/icpd: relative spread (max − min)/mean of d_k + e_k.
    Returns ``(value, description)``.
    """
    xi = np.asarray(lengths, float)
    method = _methods.get("spacing", spacing).id

    def spread(v):
        m = np.mean(v)
        return float((v.max() - v.min()) / m) if m > 0 else 0.0
    if method == "distance":
        return spread(np.diff(xi)), "relative spread of the arc-length steps"
    if method == "angle":
        w = source.winding_at_length(xi)
        return spread(np.diff(w)), "relative spread of the winding steps"
    if method == "weighted":
        ref = weighted_spacing(source, xi.size)[0]
        return float(np.max(np.abs(xi - ref)) / source.length), \
            "max deviation from the weighted spacing, relative to the length"
    if method == "mia":
        if points is None:
            points, tangents = source.point_at_length(xi), source.tangent_at_length(xi)
        r = mia_residuals(points, tangents)
        return (float(r.max()) if r.size else 0.0), "max |chord x tangent| / |chord|"
    s = cpd_sums(source, xi, inflecting=(method == "icpd"))
    return spread(s), "relative spread of d_k + e_k"


@renamed_options(old_positional=("method",), renamed={"method": "spacing"})
def space_points(source, n, *, spacing="cpd", progress=None):
    """Place ``n`` points on ``source`` (a ``CurveSource``) by ``spacing``
    -> ``(points (n, 3), SpacingRecord)``.

    ``spacing``: an identifier of :mod:`nurbs_wb.core.methods` (kind ``spacing``): its
    domain test, then its function.  End points are fixed (ξ_0 = 0, ξ_{N−1} = length).
    Raises :class:`MethodDomainError` for MIA on a curve that is not strictly convex.
    ``progress``: a :class:`~nurbs_wb.core.progress.Progress` the iterative methods
    report to and that may cancel them (:class:`~nurbs_wb.errors.Cancelled`).
    """
    rec = _methods.get("spacing", spacing)
    n = _check(source, n)
    if rec.domain is not None:
        rec.domain(source)
    xi, iters, warnings = rec.function(source, n, progress=progress)
    xi = np.asarray(xi, float)
    xi[0], xi[-1] = 0.0, source.length
    if np.any(np.diff(xi) <= 0):
        raise MethodDomainError("%s spacing produced coincident points (%d points on a curve "
                                "of length %.6g): use fewer points"
                                % (rec.id, n, source.length))
    indices = None
    if hasattr(source, "nearest_samples"):
        indices, warnings = _snap(source, xi, warnings)
        xi = source.sample_lengths[indices]
        pts = source.samples[indices]
        tng = source.sample_tangents[indices]
    else:
        pts, tng = source.point_at_length(xi), source.tangent_at_length(xi)
    cond, name = condition_of(source, xi, spacing=rec.id, points=pts, tangents=tng)
    return Built(pts, SpacingRecord(lengths=xi, points=pts, tangents=tng, spacing=rec.id,
                                    condition=cond, condition_name=name,
                                    warnings=as_warnings(warnings), indices=indices,
                                    iterations=iters))


def _snap(source, xi, warnings):
    """Nearest distinct samples of a point string (ends fixed)."""
    m = len(source.sample_lengths)
    n = xi.size
    if n > m:
        raise InputError("cannot choose %d points from a string of %d samples" % (n, m))
    idx = source.nearest_samples(xi)
    idx[0], idx[-1] = 0, m - 1
    if np.any(np.diff(idx) <= 0):
        # push duplicates apart, forwards then backwards
        for k in range(1, n):
            idx[k] = max(idx[k], idx[k - 1] + 1)
        idx[-1] = m - 1
        for k in range(n - 2, -1, -1):
            idx[k] = min(idx[k], idx[k + 1] - 1)
        warnings = list(warnings) + [BuildWarning("some points were moved to neighbouring "
                                                  "samples to keep them distinct (the "
                                                  "string is too coarse)")]
    return idx, warnings


__getattr__ = renamed_module_names(globals(), {"SpacingResult": "SpacingRecord"})
