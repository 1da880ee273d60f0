"""Tolerance fitting: few poles, every data point within a tolerance (true distance).

:func:`fit_curve` finds a B-spline of a given degree (simple interior knots: C^(p-1);
closed data: periodic, C^(p-1) at the seam too) such that every point lies within
``tolerance`` of the curve, measured as the distance to its foot point
(:mod:`nurbs_wb.core.foot_points`), with a locally minimal number of poles
(docs/methods.md#fit-tolerance):

1. *parameters*: any parameterisation of the core gives the start values;
2. *insertion* (coarse to fine, as in Dierckx's FITPACK): from one span (open) or
   ``p + 1`` spans (periodic), fit by least squares (P&T (9.63)-(9.67)), correct the
   parameters to the foot points (Hoschek's intrinsic parameterisation) and refit,
   ``CORRECTIONS`` times; split every span that holds a point beyond the tolerance at the
   median parameter of its points; repeat;
3. *removal* (Lyche & Mørken's data reduction by knot removal): knots ranked by the
   removal-error estimate ``|jump of C^(p)| h^p`` are removed one at a time when a local
   least-squares refit (the poles near the knot free, parameter correction included)
   keeps every point within the tolerance; sweeps repeat until none is removed;
4. *certification*: each remaining knot is removed in turn with a *global* refit; if one
   passes it is removed and the pass repeats.  At the end removing any single knot and
   refitting breaks the tolerance: the pole count is locally minimal.

End conditions per end (open curves): ``free``, ``G0`` (the end point interpolated),
``G1`` (and the end tangent direction), ``G2`` (and the curvature vector); equalities
linear in the poles for a given end speed, the speed chosen by the solve
(docs/methods.md#fit-end-conditions).  A tiny second-derivative energy
(``REGULARISATION``) keeps the systems regular where a span holds little data; the
tolerance test always uses the true distances.
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np

from nurbs_wb.core.fit_system import (EqualityConstraints, QuadraticSystem, SplineSpace,
                                      normal_directions)
from nurbs_wb.core.foot_points import SpanPolynomials, foot_points, nearest_points
from nurbs_wb.core.point_numbers import point_number
from nurbs_wb.core.progress import as_progress
from nurbs_wb.errors import InputError, MethodDomainError, NurbsError, SingularSystemError

END_CONDITIONS = ("free", "G0", "G1", "G2")
DEGREES = (2, 3, 4, 5, 6, 7)
#: least-squares fits with parameter correction per refit
CORRECTIONS = 3
#: free poles on each side of a removed knot in the local refit
WINDOW = 3
#: free poles on each side in the certification trials, and the margin above the
#: tolerance within which a trial is repeated with every pole free
CERTIFY_WINDOW = 8
CERTIFY_MARGIN = 1.05
#: weight of the regularising energy relative to the data term
REGULARISATION = 1e-9
#: exponents of the knot-density blends tried by the redistribution (0: uniform)
DENSITY_BLENDS = (1.0, 0.5, 0.0)
#: points nearer than this many tolerances get free parameter corrections
CLOSE = 100.0
#: weight of the tangential error in the tangent-distance fits
TANGENTIAL = 0.1
#: points of the polyline whose turning sets the initial number of spans
TURNING_SAMPLES = 100
#: most pieces a span is cut into by one insertion pass
MAX_SPLIT = 2
#: most merges of spans left without data in one refinement
MAX_MERGES = 30
#: least free end speed of a G1/G2 end, in data polyline lengths (the mean speed)
LEAST_SPEED = 0.05
#: most data points accepted (memory: about 1 kB per point)
MAX_POINTS = 2_000_000


@dataclass
class FitRecord:
    """What :func:`fit_curve` did, besides the curve."""
    parameters: np.ndarray          # (M,) foot-point parameters of the data
    distances: np.ndarray           # (M,) point-to-curve distances
    max_deviation: float
    tolerance: float
    n_poles: int
    degree: int
    closed: bool
    parameterisation: str
    ends: tuple
    insertion_passes: int = 0
    removed: int = 0
    certified: bool = False
    warnings: List[str] = field(default_factory=list)

    def summary(self):
        return ("%d poles, degree %d%s: max deviation %.3g (tolerance %.3g)"
                % (self.n_poles, self.degree, ", closed" if self.closed else "",
                   self.max_deviation, self.tolerance))


# -------------------------------------------------------------------- inputs
def check_tolerance(tolerance):
    """``tolerance`` as a positive float, else :class:`InputError`."""
    try:
        t = float(tolerance)
    except (TypeError, ValueError):
        raise InputError("the tolerance must be a number, got %r" % (tolerance,)) from None
    if not np.isfinite(t) or t <= 0.0:
        raise InputError("the tolerance must be a positive distance, got %r" % (tolerance,))
    return t


def check_degree(degree):
    if isinstance(degree, bool) or int(degree) != degree or int(degree) not in DEGREES:
        raise InputError("the degree must be a whole number from %d to %d, got %r"
                         % (DEGREES[0], DEGREES[-1], degree))
    return int(degree)


def data_points(points, closed, degree):
    """Validated ``(M, 3)`` points (core rules) with enough of them for ``degree``."""
    from nurbs_wb.core.interpolate import validate_points
    try:
        count = len(points)
    except TypeError:
        raise InputError("points must be an (M, 2) or (M, 3) array") from None
    if count > MAX_POINTS:
        raise InputError("%d points are more than the %d this fit accepts; thin the data"
                         % (count, MAX_POINTS))
    Q, warnings = validate_points(points, closed)
    need, least = degree + 1, DEGREES[0] + 1
    if Q.shape[0] < least:
        raise InputError("a fit needs at least %d points, got %d; give more points"
                         % (least, Q.shape[0]))
    if Q.shape[0] < need:
        raise InputError("a degree-%d fit needs at least %d points, got %d; give more "
                         "points or lower the degree" % (degree, need, Q.shape[0]))
    return Q, list(warnings)


def initial_parameters(Q, parameterisation, closed, parameters=None):
    """Start parameters on [0, 1] (periodic: [0, 1), the closing chord included)."""
    from nurbs_wb.core import methods
    from nurbs_wb.core.interpolate import unit_tangents
    from nurbs_wb.core.parameterisation import parameterise
    M = Q.shape[0]
    if parameters is not None:
        u = np.asarray(parameters, dtype=float).ravel()
        if u.shape != (M,) or not np.all(np.isfinite(u)):
            raise InputError("need one finite parameter per point (%d), got %d"
                             % (M, u.size))
        if np.any(np.diff(u) <= 0):
            raise InputError("the parameters must increase strictly")
        span = (u[-1] - u[0]) * (M / (M - 1.0) if closed else 1.0)
        return (u - u[0]) / span
    method = methods.get("param", parameterisation, scope="approx")
    if method.family == "custom":
        raise InputError("the Custom parameterisation needs the parameters")
    T = unit_tangents(Q, closed=closed)[0] if method.needs_tangents else None
    s = np.asarray(parameterise(Q, parameterisation=method.id, tangents=T,
                                closed=closed).parameters, dtype=float)
    return s[:M] if closed else s


class EndCondition:
    """One end of an open fit: kind, unit tangent, curvature vector (normal part)."""

    def __init__(self, kind, tangent=None, curvature=None, where="start"):
        if kind not in END_CONDITIONS:
            raise InputError("unknown end condition %r for the %s; use one of %s"
                             % (kind, where, ", ".join(END_CONDITIONS)))
        self.kind = kind
        self.tangent = self.curvature = None
        if kind in ("G1", "G2"):
            if tangent is None:
                raise InputError("%s at the %s needs an end tangent" % (kind, where))
            t = np.asarray(tangent, dtype=float).ravel()
            t = np.concatenate([t, np.zeros(3 - t.size)]) if t.size < 3 else t
            norm = np.linalg.norm(t)
            if t.shape != (3,) or not np.isfinite(norm) or norm == 0.0:
                raise InputError("the %s tangent must be a finite non-zero vector" % where)
            self.tangent = t / norm
        if kind == "G2":
            if curvature is None:
                raise InputError("G2 at the %s needs an end curvature vector" % where)
            k = np.asarray(curvature, dtype=float).ravel()
            k = np.concatenate([k, np.zeros(3 - k.size)]) if k.size < 3 else k
            if k.shape != (3,) or not np.all(np.isfinite(k)):
                raise InputError("the %s curvature must be a finite vector" % where)
            self.curvature = k - (k @ self.tangent) * self.tangent


def end_conditions(ends, end_tangents, end_curvatures, closed):
    """Two :class:`EndCondition` (None for closed curves)."""
    if closed:
        if end_tangents is not None or end_curvatures is not None or \
                ends not in (None, "free", ("free", "free")):
            raise InputError("a closed fit has no ends: leave the end conditions unset")
        return None
    if ends is None:
        ends = ["G0", "G0"]
        for k in range(2):
            if end_tangents is not None and end_tangents[k] is not None:
                ends[k] = "G1"
            if end_curvatures is not None and end_curvatures[k] is not None:
                ends[k] = "G2"
    elif isinstance(ends, str):
        ends = (ends, ends)
    if len(ends) != 2:
        raise InputError("give one end condition or a pair (start, end)")
    tan = (None, None) if end_tangents is None else end_tangents
    cur = (None, None) if end_curvatures is None else end_curvatures
    return tuple(EndCondition(ends[k], tan[k], cur[k], ("start", "end")[k])
                 for k in range(2))


# -------------------------------------------------------------------- one fit
class Fitter:
    """Least-squares fits with parameter correction on spline spaces, for one data set."""

    def __init__(self, Q, ends, degree, closed, tol, weights=None):
        self.Q = Q
        self.tol = tol
        self.ends = ends
        self.degree = degree
        self.closed = closed
        self.weights = weights

    def derivative_conditions(self):
        """Number of end derivatives the end conditions fix (G1: one, G2: two)."""
        return sum(("G0", "G1", "G2").index(e.kind) for e in self.ends or ()
                   if e.kind != "free")

    def positions_only(self):
        """This fitter with its G1/G2 ends relaxed to G0 (itself if it has none)."""
        if not self.derivative_conditions():
            return self
        ends = tuple(EndCondition("G0") if e.kind in ("G1", "G2") else e
                     for e in self.ends)
        return Fitter(self.Q, ends, self.degree, self.closed, self.tol, self.weights)

    def least_poles(self):
        """Fewest poles that carry the end conditions independently (G0: one per end,
        G1: two, G2: three)."""
        if self.ends is None:
            return self.degree + 1
        need = sum(("free", "G0", "G1", "G2").index(e.kind) for e in self.ends)
        return max(self.degree + 1, need)

    def least_speed(self):
        """Lower bound of a free end speed: ``LEAST_SPEED`` times the length of the data
        polyline (the mean speed of a curve on [0, 1] through the data)."""
        length = float(np.linalg.norm(np.diff(self.Q, axis=0), axis=1).sum())
        return LEAST_SPEED * max(length, 1e-300)

    def constraints(self, space, prev=None, bounded=()):
        """End conditions as equalities.  Without ``prev`` a G1/G2 end has a free speed
        ``sigma >= least_speed()``: ``C' = sigma t`` (and ``n . C'' = sigma^2 n . k`` for
        the normals ``n`` of G2), the speed the one that fits the data best
        (:meth:`QuadraticSystem.solve`).  With the poles ``prev`` of an earlier solve the
        speeds are those of ``prev``: G2 fixes ``sigma = C'.t`` found there, a G1 end keeps
        only the direction (``C' = |C'| t`` where ``prev`` ran against it).  A G1 end
        without ``prev`` keeps only the direction too (two rows ``n . C' = 0``: the best
        speed of a convex problem, found exactly) unless its index is in ``bounded``
        (its free speed then held at its bound)."""
        if self.ends is None:
            return None
        C = EqualityConstraints()
        for k, (end, u) in enumerate(zip(self.ends, (0.0, 1.0))):
            if end.kind == "free":
                continue
            idx, co = space.rows([u])
            C.add_vector(idx[0], co[0], self.Q[0 if k == 0 else -1])
            if end.kind == "G0":
                continue
            i1, c1 = space.rows([u], 1)
            if prev is None and end.kind == "G1" and k not in bounded:
                for n in normal_directions(end.tangent):
                    C.add(i1[0], c1[0], n, 0.0)
                continue
            if prev is None:
                C.free_speed(k, self.least_speed())
                C.add_vector(i1[0], c1[0], end.tangent, speed=(k, 1))
                if end.kind == "G2":
                    i2, c2 = space.rows([u], 2)
                    for n in normal_directions(end.tangent):
                        C.add(i2[0], c2[0], n, 0.0, (k, 2, float(n @ end.curvature)))
                continue
            d1 = c1[0] @ prev[i1[0]]
            speed = float(d1 @ end.tangent)
            if speed <= 0.0:
                speed = float(np.linalg.norm(d1))
            elif end.kind == "G1":
                speed = None
            if speed is None or speed <= 0.0:
                for n in normal_directions(end.tangent):
                    C.add(i1[0], c1[0], n, 0.0)
                continue
            C.add_vector(i1[0], c1[0], speed * end.tangent)
            if end.kind == "G2":
                i2, c2 = space.rows([u], 2)
                for n in normal_directions(end.tangent):
                    C.add(i2[0], c2[0], n, speed ** 2 * float(n @ end.curvature))
        return C

    def solve(self, space, u, free=None, fixed=None, idx=None, spans=None, tangents=None):
        """Least-squares poles on ``space`` at ``u`` (only the points ``idx`` if given).

        With unit ``tangents`` at the points (rows of NaN: none) each squared residual
        ``|r|^2`` becomes ``|r|^2 - (1 - lambda)(r.t)^2``: the squared distance to the
        tangent line at the foot point plus ``lambda = TANGENTIAL`` times the tangential
        part (the tangent-distance minimisation of Wang, Pottmann & Liu 2006, blended with
        the point distance for stability); it converges in far fewer parameter
        corrections than the point distance alone."""
        Q = self.Q if idx is None else self.Q[idx]
        w = None if self.weights is None else (self.weights if idx is None
                                               else self.weights[idx])
        system = QuadraticSystem(space, free, fixed)
        idx_rows, co = system.add_least_squares(u, Q, w)
        if tangents is not None:                      # minus the tangential part
            ok = ~np.isnan(tangents[:, 0])
            t = np.where(ok[:, None], tangents, 0.0)
            ww = -(1.0 - TANGENTIAL) * (np.ones(len(Q)) if w is None else w) * ok
            system.add_rank_one(idx_rows, co, t, ww, np.einsum("kd,kd->k", t, Q))
        system.add_energy(2, self._reg_scale(space, len(Q)), spans)
        P = system.solve(self.constraints(space))
        slow = self.slow_g1_ends(space, P)
        if slow:
            P = system.solve(self.constraints(space, bounded=slow))
        return P

    def slow_g1_ends(self, space, P):
        """Indices of the G1 ends of the poles ``P`` slower than ``least_speed()`` along
        their tangent (or running against it)."""
        out = []
        for k, (end, u) in enumerate(zip(self.ends or (), (0.0, 1.0))):
            if end.kind == "G1":
                i1, c1 = space.rows([u], 1)
                if float((c1[0] @ P[i1[0]]) @ end.tangent) < self.least_speed():
                    out.append(k)
        return tuple(out)

    def _reg_scale(self, space, m):
        return REGULARISATION * m / space.n_poles / space.n_spans ** 3

    def refit(self, space, u, rounds=CORRECTIONS, free=None, fixed=None, idx=None,
              spans=None, start=None):
        """``rounds`` of least squares + parameter correction -> ``(poles, u, d)``.

        ``u``: the parameters of every point, in data order (periodic: unwrapped,
        increasing over one period); with ``idx`` only those points are fitted and
        corrected (``d`` is theirs, ``u`` is returned whole)."""
        u = np.array(u, dtype=float)
        sel = slice(None) if idx is None else idx
        tangents = None if start is None else self.tangents(start, u[sel])
        for _ in range(rounds):
            P = self.solve(space, u[sel], free, fixed, idx, spans, tangents)
            curve = space.curve(P)
            u, d = self.correct(curve, u, sel)
            tangents = self.tangents(curve, u[sel], d)
        return P, u, d

    def tangents(self, curve, u, d=None):
        """Unit tangents of ``curve`` at ``u`` (NaN rows for points farther than
        ``CLOSE`` tolerances: they keep the point-distance form)."""
        poly = SpanPolynomials(curve)
        t = poly.jets(poly.wrap(u))[1]
        n = np.linalg.norm(t, axis=1)
        t = t / np.where(n > 0, n, 1.0)[:, None]
        bad = n == 0
        if d is not None:
            bad |= d > CLOSE * self.tol
        t[bad] = np.nan
        return t

    def correct(self, curve, u, sel):
        """Foot points of the points ``sel`` -> ``(u, d)``.  A point farther than
        ``CLOSE * tolerance`` from the curve is kept between its neighbours' current
        parameters, so that a coarse fit never scrambles the data order (a far branch of a
        spiral cannot capture a point); on open curves the end points keep the ends and a
        point beyond the tolerance whose foot falls on an end keeps its parameter (points
        cannot pile up on an end); the other points move freely."""
        if self.closed:
            lo = np.concatenate([[u[-1] - 1.0], u[:-1]])[sel]
            hi = np.concatenate([u[1:], [u[0] + 1.0]])[sel]
        else:
            lo = np.concatenate([[0.0], u[:-1]])[sel]
            hi = np.concatenate([u[1:], [1.0]])[sel]
        old = u[sel]
        a, b = curve.domain
        new, d = foot_points(self.Q[sel], curve, a + np.mod(old - a, b - a)
                             if self.closed else old)
        if self.closed:
            new = old + (np.mod(new - old + 0.5, 1.0) - 0.5)
        far = d > CLOSE * self.tol
        clamped = np.where(far, np.minimum(np.maximum(new, lo), hi), new)
        if not self.closed:
            # the end points stay on the curve's ends; a foot point on an end of an open
            # curve beyond the tolerance is no orthogonal projection (the curve stops
            # short of the point): the point keeps its parameter
            k = np.arange(len(u))[sel]
            keep = (k == 0) | (k == len(u) - 1) | (
                ((new <= a) | (new >= b)) & (d > self.tol))
            clamped = np.where(keep, old, clamped)
        moved = clamped != new
        if np.any(moved):
            pts = curve.evaluate(a + np.mod(clamped[moved] - a, b - a)
                                 if self.closed else clamped[moved])
            d[moved] = np.linalg.norm(pts - self.Q[sel][moved], axis=1)
        u = u.copy()
        u[sel] = clamped
        return u, d

    def end_errors(self, curve):
        """How far ``curve`` misses each end condition -> ``[(what, error, bound)]`` of the
        misses (empty: every condition holds): the end point to ``1e-9`` of the data size,
        the unit tangent to ``1e-8``, the curvature vector to ``1e-6`` of its length (at
        least of ``1 / size``)."""
        out = []
        if self.ends is None:
            return out
        size = max(float(np.ptp(self.Q, axis=0).max()), 1e-300)
        a, b = curve.domain
        D = curve.derivatives(np.array([a, b]), 2)
        for k, end in enumerate(self.ends):
            where = ("start", "end")[k]
            if end.kind == "free":
                continue
            err = float(np.linalg.norm(D[k, 0] - self.Q[-k]))
            if err > 1e-9 * size:
                out.append(("%s point" % where, err, 1e-9 * size))
            if end.kind == "G0":
                continue
            speed = float(np.linalg.norm(D[k, 1]))
            t = D[k, 1] / max(speed, 1e-300)
            err = float(np.linalg.norm(t - end.tangent))
            if err > 1e-8:
                out.append(("%s tangent" % where, err, 1e-8))
            if end.kind == "G2":
                kv = (D[k, 2] - (D[k, 2] @ t) * t) / max(speed, 1e-300) ** 2
                bound = 1e-6 * max(float(np.linalg.norm(end.curvature)), 1.0 / size)
                err = float(np.linalg.norm(kv - end.curvature))
                if err > bound:
                    out.append(("%s curvature" % where, err, bound))
        return out

    def end_warnings(self, curve):
        out = []
        if self.ends is None:
            return out
        for k, (end, u) in enumerate(zip(self.ends, curve.domain)):
            if end.kind in ("G1", "G2"):
                t = curve.derivative(u)
                if float(t @ end.tangent) <= 0.0:
                    out.append("the %s tangent points against the data; the fitted curve "
                               "turns back there: check its direction"
                               % ("start", "end")[k])
        return out


# -------------------------------------------------------------------- knot removal
def _pole_signatures(space):
    """The ``p + 2`` knots of each unknown pole's basis function, reduced to one period."""
    p, U = space.degree, space.knots
    i = np.arange(space.n_poles)
    K = U[i[:, None] + np.arange(p + 2)[None, :]]
    if space.periodic:
        K = K - np.floor(K[:, :1] + 1e-12)
    return np.round(K, 13)


def pole_map(old, new):
    """For each pole of ``new`` the old pole with the same basis function, or -1."""
    so, sn = _pole_signatures(old), _pole_signatures(new)
    table = {tuple(r): k for k, r in enumerate(so)}
    return np.array([table.get(tuple(r), -1) for r in sn])


def removal_estimates(space, poles):
    """``|jump of C^(p) at the knot| h^p`` for each removable break (open: interior)."""
    p = space.degree
    lo, hi = space.span_edges()
    mids = 0.5 * (lo + hi)
    idx, co = space.rows(mids, p)
    D = np.einsum("kj,kjd->kd", co, poles[idx])           # C^(p) per span (constant)
    if space.periodic:
        jump = np.linalg.norm(D - np.roll(D, 1, axis=0), axis=1)
        h = 0.5 * (hi - lo + np.roll(hi - lo, 1))
        return jump * h ** p
    jump = np.linalg.norm(D[1:] - D[:-1], axis=1)
    h = 0.5 * ((hi - lo)[1:] + (hi - lo)[:-1])
    return np.concatenate([[np.inf], jump * h ** p, [np.inf]])


def removable(space):
    """Indices of breaks that may be removed."""
    if space.periodic:
        return np.arange(space.breaks.size) if space.breaks.size > space.degree + 1 \
            else np.arange(0)
    return np.arange(1, space.breaks.size - 1)


class FitState:
    """Current space, poles, parameters and distances of a fit."""

    def __init__(self, space, poles, u, d):
        self.space, self.poles, self.u, self.d = space, poles, u, d
        #: break values whose removal with every pole free failed on this state
        self.failed_whole = set()

    @property
    def curve(self):
        return self.space.curve(self.poles)


@dataclass
class RemovalTrial:
    """Outcome of removing one knot: the new state (None if the tolerance broke), the
    largest distance of the refitted points, and whether every pole was free."""
    state: object
    worst: float
    whole: bool


def try_remove(fitter, state, j, tol, window=WINDOW):
    """Remove break ``j`` and refit the poles within ``window`` of it (all if the window
    covers them) -> :class:`RemovalTrial`."""
    return RemovalTrial(*_removal_trial(fitter, state, j, tol, window))


def _removal_trial(fitter, state, j, tol, window):
    old = state.space
    new = old.with_breaks(np.delete(old.breaks, j))
    if new.n_poles < fitter.least_poles():
        return None, np.inf, False
    pm = pole_map(old, new)
    changed = np.flatnonzero(pm < 0)
    n = new.n_poles
    if changed.size == 0:
        return None, np.inf, False
    if new.periodic:
        # changed poles form one cyclic run; extend it by the window on both sides
        start = changed[0]
        if changed.size > 1 and np.any(np.diff(changed) > 1):
            start = changed[np.flatnonzero(np.diff(changed) > 1)[0] + 1]
        length = changed.size + 2 * window
        if length >= n:
            free = None
        else:
            free = np.mod(start - window + np.arange(length), n)
    else:
        lo, hi = max(0, changed.min() - window), min(n - 1, changed.max() + window)
        free = None if (lo == 0 and hi == n - 1) else np.arange(lo, hi + 1)
    fixed = np.zeros((n, 3))
    keep = pm >= 0
    fixed[keep] = state.poles[pm[keep]]
    p = new.degree
    if free is None:
        idx = None
        spans = None
    else:
        span_ids = np.unique(np.mod(free[:, None] - p + np.arange(p + 1)[None, :],
                                    new.n_spans)) if new.periodic else \
            np.unique(np.clip(free[:, None] - p + np.arange(p + 1)[None, :], 0,
                              new.n_spans - 1))
        spans = span_ids
        inside = np.isin(new.span_of(state.u), span_ids)
        idx = np.flatnonzero(inside)
        if idx.size == 0:
            return None, np.inf, False
    try:
        if idx is None:
            P, u, d = fitter.refit(new, state.u, start=state.curve)
        else:
            P, u, d_loc = fitter.refit(new, state.u, free=free, fixed=fixed,
                                       idx=idx, spans=spans, start=state.curve)
    except SingularSystemError:
        return None, np.inf, False
    if idx is None:
        worst = float(d.max())
        return (FitState(new, P, u, d) if worst <= tol else None), worst, True
    worst = float(d_loc.max())
    if worst > tol:
        return None, worst, False
    d = state.d.copy()
    d[idx] = d_loc
    return FitState(new, P, u, d), worst, False


def remove_knots(fitter, state, tol, progress):
    """Greedy sweeps of local removals, cheapest estimate first (step 3).  A knot whose
    trial failed is tried again only after a removal near it changed the curve there."""
    removed = 0
    failed = set()                      # break values whose trial failed
    reach = fitter.degree + 1 + WINDOW
    while True:
        cand = removable(state.space)
        if cand.size == 0:
            break
        est = removal_estimates(state.space, state.poles)[cand]
        order = cand[np.argsort(est, kind="stable")]
        values = [v for v in state.space.breaks[order] if v not in failed]
        if not values:
            break
        gone = 0
        for k, value in enumerate(values):
            progress.update(k / max(1, len(values)))
            hit = np.flatnonzero(state.space.breaks == value)
            if hit.size == 0 or value in failed:
                continue
            j = int(hit[0])
            if j not in removable(state.space):
                continue
            trial = try_remove(fitter, state, j, tol)
            if trial.state is None:
                failed.add(value)
                if trial.whole:
                    state.failed_whole.add(value)
                continue
            trial = trial.state
            b = state.space.breaks
            near = np.take(b, np.arange(j - reach, j + reach + 1), mode="wrap") \
                if state.space.periodic else b[max(0, j - reach):j + reach + 1]
            failed.difference_update(near.tolist())
            state = trial
            gone += 1
        removed += gone
        if gone == 0:
            break
    return state, removed


def certify(fitter, state, tol, progress):
    """Removal trials until none passes (step 4) -> ``(state, removed)``.

    Each knot is tried with a local refit of ``CERTIFY_WINDOW`` free poles on each side
    (the least-squares influence of a pole decays geometrically, by about 0.27 per pole
    for cubics); a trial that ends within ``CERTIFY_MARGIN`` of the tolerance is repeated
    with every pole free, so a knot stays only if the global refit breaks the tolerance.
    """
    removed = 0
    again = True
    while again:
        again = False
        cand = removable(state.space)
        est = removal_estimates(state.space, state.poles)[cand]
        for k, j in enumerate(cand[np.argsort(est, kind="stable")]):
            progress.update(k / max(1, len(cand)))
            if state.space.breaks[j] in state.failed_whole:
                continue                      # the same global trial failed already
            trial = try_remove(fitter, state, int(j), tol, window=CERTIFY_WINDOW)
            if trial.state is None and not trial.whole and \
                    trial.worst <= CERTIFY_MARGIN * tol:
                trial = try_remove(fitter, state, int(j), tol, window=state.space.n_poles)
            if trial.state is not None:
                state = trial.state
                removed += 1
                again = True
                break
    return state, removed


def knot_density(space, poles):
    """de Boor's NEWNOT monitor per span: ``|C^(p+1)|^(1/(p+1))`` estimated from the
    jumps of ``C^(p)`` at the span's ends (*A Practical Guide to Splines*, XII)."""
    p = space.degree
    lo, hi = space.span_edges()
    h = hi - lo
    idx, co = space.rows(0.5 * (lo + hi), p)
    D = np.einsum("kj,kjd->kd", co, poles[idx])           # C^(p) per span
    if space.periodic:
        left = np.linalg.norm(D - np.roll(D, 1, axis=0), axis=1) / (
            0.5 * (h + np.roll(h, 1)))
        right = np.roll(left, -1)
    else:
        j = np.linalg.norm(np.diff(D, axis=0), axis=1) / (0.5 * (h[1:] + h[:-1]))
        left = np.concatenate([j[:1], j]) if j.size else np.zeros(1)
        right = np.concatenate([j, j[-1:]]) if j.size else np.zeros(1)
    rho = np.maximum(0.5 * (left + right), 0.0) ** (1.0 / (p + 1))
    floor = 1e-3 * max(float(rho.max()), 1e-300)
    return np.maximum(rho, floor)


def equidistributed_breaks(space, density, n_spans):
    """``n_spans`` spans over the domain with equal integrals of the piecewise constant
    ``density`` (periodic: the first knot kept)."""
    lo, hi = space.span_edges()
    cum = np.concatenate([[0.0], np.cumsum(density * (hi - lo))])
    edges = np.concatenate([lo, hi[-1:]])
    targets = np.linspace(0.0, cum[-1], n_spans + 1)
    b = np.interp(targets, cum, edges)
    if space.periodic:
        return b[:-1]
    b[0], b[-1] = 0.0, 1.0
    return b


def redistribute(fitter, state, tol, progress):
    """Fewest spans meeting ``tol`` with knots equidistributing a blend of the NEWNOT
    monitor of the current fit and the uniform density (``rho^beta``, ``beta`` in
    :data:`DENSITY_BLENDS`; bisection on the span count) -> the better
    :class:`FitState`."""
    space = state.space
    rho = knot_density(space, state.poles)
    least = space.degree + 1 if space.periodic else \
        max(1, fitter.least_poles() - space.degree)
    lo, hi = least, space.n_spans            # hi passes (the current fit)
    best = state
    step = 0
    while hi - lo > 0:
        mid = (lo + hi) // 2
        step += 1
        progress.update(min(0.9, step / 12.0))
        found = None
        for beta in DENSITY_BLENDS:
            trial = space.with_breaks(equidistributed_breaks(space, rho ** beta, mid))
            try:
                P, u, d = fitter.refit(trial, state.u, start=state.curve)
            except SingularSystemError:
                continue
            if d.max() <= tol:
                found = FitState(trial, P, u, d)
                break
        if found is not None:
            hi, best = mid, found
        else:
            lo = mid + 1
    return best


def turning_spans(Q, closed, samples=TURNING_SAMPLES):
    """Spans needed to follow the data's turning, a quarter turn each: the total turning
    of a polyline through about ``samples`` of the points (few enough for noise not to
    count)."""
    step = max(1, Q.shape[0] // samples)
    R = Q[::step]
    if closed:
        R = np.vstack([R, R[:1]])
    if R.shape[0] < 3:
        return 1
    d = np.diff(R, axis=0)
    d = d / np.maximum(np.linalg.norm(d, axis=1), 1e-300)[:, None]
    pairs = np.vstack([d[:-1], d[:1]]) if closed else d[:-1]
    nxt = d[1:] if not closed else np.vstack([d[1:], d[:1]])[:pairs.shape[0]]
    turn = np.arccos(np.clip(np.einsum("ij,ij->i", pairs, nxt), -1.0, 1.0)).sum()
    return int(np.ceil(turn / (0.5 * np.pi)))


def initial_space(Q, u, degree, closed):
    """The coarse start of the insertion: :func:`turning_spans` spans (at least one, or
    ``p + 1`` periodic ones), with knots at equal numbers of data points."""
    M = Q.shape[0]
    least = degree + 1 if closed else 1
    m = int(min(max(least, turning_spans(Q, closed)), max(least, M // (degree + 1))))
    if closed:
        b = np.quantile(u, np.arange(m) / m)
        b = np.unique(b - b[0])
        if b.size >= degree + 1:
            return SplineSpace(degree, b, True)
        return SplineSpace(degree, np.arange(least) / least, True)
    b = np.unique(np.concatenate([[0.0], np.quantile(u, np.arange(1, m) / m), [1.0]]))
    return SplineSpace(degree, b)


def split_knots(space, u, d, tol):
    """New knots for the spans holding points beyond ``tol``: each such span is cut into
    ``(worst / tol)^(1/(p+1))`` pieces (the error of a span of length ``h`` falls like
    ``h^(p+1)``; at least 2, at most ``MAX_SPLIT``) at quantiles of its points' parameters
    (a span with one point is halved); the spans with the farthest points come first."""
    w = space.wrap(u)
    spans = space.span_of(u)
    order = np.lexsort((w, spans))
    ss, ws, ds = spans[order], w[order], d[order]
    lo, hi = space.span_edges()
    bad = np.unique(ss[ds > tol])
    first = np.searchsorted(ss, bad, side="left")
    last = np.searchsorted(ss, bad, side="right")
    worst = np.maximum.reduceat(ds, first) if bad.size else np.zeros(0)
    pieces = np.clip(np.ceil((worst / tol) ** (1.0 / (space.degree + 1))), 2, MAX_SPLIT)
    new = []
    order = np.argsort(-worst, kind="stable")
    for s_, a_, b_, k in zip(bad[order], first[order], last[order],
                             pieces.astype(int)[order]):
        count = b_ - a_
        if count < 2:
            cuts = [0.5 * (lo[s_] + hi[s_])]
        else:
            k = min(k, count)
            at = a_ + (count * np.arange(1, k)) // k
            cuts = 0.5 * (ws[at - 1] + ws[at])
        eps = 1e-9 * (hi[s_] - lo[s_])
        for knot in np.atleast_1d(cuts):
            if lo[s_] + eps < knot < hi[s_] - eps:
                new.append(knot - 1.0 if knot >= 1.0 else knot)
    return new


def empty_span_knots(space, u):
    """Indices of interior breaks of an open ``space`` to remove so that no span is left
    without a data parameter in ``u`` (the right end of each empty span, the left one for
    the last span)."""
    if space.periodic:
        return np.arange(0)
    count = np.bincount(space.span_of(u), minlength=space.n_spans)
    spans = np.flatnonzero(count == 0)
    j = np.unique(np.where(spans + 1 < space.n_spans, spans + 1, spans))
    return j[(j > 0) & (j < space.breaks.size - 1)]


def with_least_poles(space, u, least):
    """``space`` with spans split until it has ``least`` poles (an end condition of order
    ``r`` takes ``r + 1`` poles at its end): the span holding the most parameters ``u``
    is halved at their median (an empty one at its middle)."""
    while space.n_poles < least:
        lo, hi = space.span_edges()
        spans = space.span_of(u)
        count = np.bincount(spans, minlength=space.n_spans)
        s_ = int(np.argmax(count + (hi - lo) * 1e-9))
        inside = np.sort(space.wrap(u)[spans == s_])
        knot = 0.5 * (lo[s_] + hi[s_])
        if inside.size >= 2:
            k = inside.size // 2
            knot = 0.5 * (inside[k - 1] + inside[k])
        if not lo[s_] < knot < hi[s_]:
            knot = 0.5 * (lo[s_] + hi[s_])
        space = space.with_breaks(np.unique(np.concatenate([space.breaks, [knot]])))
    return space


def refine(fitter, space, u, tol, progress, max_poles, start=None):
    """Step 2: split spans holding points beyond ``tol`` until every point is within
    (``start``: the curve of the parameters ``u``, if known)."""
    passes = merges = 0
    while True:
        passes += 1
        P, u, d = fitter.refit(space, u, start=start)
        start = space.curve(P)
        worst = float(d.max())
        progress.update(min(0.95, np.log1p(space.n_poles) / np.log1p(max_poles)))
        empty = empty_span_knots(space, u)
        if empty.size and merges < MAX_MERGES and \
                space.n_poles - empty.size >= fitter.least_poles():
            merges += 1
            # the parameter correction left spans without data: only the tiny
            # regularisation shapes them (the curve can loop there); merge them
            space = space.with_breaks(np.delete(space.breaks, empty))
            continue
        if worst <= tol:
            return FitState(space, P, u, d), passes
        new = split_knots(space, u, d, tol)[:max(0, max_poles - space.n_poles)]
        if not new:
            k = int(np.argmax(d))
            raise MethodDomainError(
                "the tolerance %.3g cannot be reached with degree %d: point %d stays %.3g "
                "away (a corner, spike or outlier sharper than the data spacing); use a "
                "larger tolerance or a lower degree%s, or split the data there"
                % (tol, space.degree, point_number(k), d[k],
                   " or a looser end condition" if fitter.derivative_conditions() else ""))
        space = space.with_breaks(np.unique(np.concatenate([space.breaks, new])))


def fit_state(fitter, u, progress, certify_removal=True):
    """Steps 2-4 of the module docstring from start parameters ``u`` ->
    ``(FitState, insertion passes, knots removed)``; the tolerance is ``fitter.tol``."""
    Q, p, tol = fitter.Q, fitter.degree, fitter.tol
    M = Q.shape[0]
    space = initial_space(Q, u, p, fitter.closed)
    max_poles = M if fitter.closed else max(p + 1, M) + fitter.derivative_conditions()
    start, u0 = None, u
    plain = fitter.positions_only()
    if plain is not fitter:
        # tangent and curvature ends constrain a coarse fit too hard (it loops and the
        # foot points collapse): reach the tolerance with the end points only, then
        # impose the end derivatives on that space and parameters
        pre, passes = refine(plain, space, u, tol, progress.span(0.0, 0.15), max_poles)
        space, u, start = pre.space, pre.u, pre.curve
        space = with_least_poles(space, u, fitter.least_poles())
        progress = progress.span(0.15, 1.0)
    try:
        state, more = refine(fitter, space, u, tol, progress.span(0.0, 0.3), max_poles,
                             start)
    except (MethodDomainError, SingularSystemError):
        if start is None:
            raise
        # a second start: the finished fit with the end points only (fewer, better
        # placed knots), then the end derivatives imposed on it
        pre = fit_state(plain, u0, progress.span(0.0, 0.15), certify_removal)[0]
        try:
            state, more = refine(fitter, with_least_poles(pre.space, pre.u,
                                                          fitter.least_poles()),
                                 pre.u, tol, progress.span(0.15, 0.3), max_poles, pre.curve)
        except SingularSystemError:
            raise MethodDomainError(
                "the end tangents or curvatures cannot be met within the tolerance %.3g at "
                "degree %d: the data near the ends does not determine the curve; use a "
                "larger tolerance, a lower degree or a looser end condition" % (tol, p)) \
                from None
    passes = more if start is None else passes + more
    state = redistribute(fitter, state, tol, progress.span(0.3, 0.45))
    state, removed = remove_knots(fitter, state, tol, progress.span(0.45, 0.8))
    if certify_removal:
        state, more = certify(fitter, state, tol, progress.span(0.8, 1.0))
        removed += more
    return state, passes, removed


def fit_curve(points, tolerance, *, degree=3, parameterisation="CL", closed=False,
              ends=None, end_tangents=None, end_curvatures=None, parameters=None,
              weights=None, certify_removal=True, progress=None):
    """Fewest-knot B-spline within ``tolerance`` of every point -> ``(curve, FitRecord)``.

    ``points`` (M, 2|3); ``tolerance`` > 0 (the true point-to-curve distance bound);
    ``degree`` 2..7; ``parameterisation``: start parameters (any core method, or
    ``parameters`` given); ``closed``: periodic curve through the closing chord;
    ``ends``: ``free``/``G0``/``G1``/``G2`` or a (start, end) pair, by default G0, or G1/G2
    where ``end_tangents``/``end_curvatures`` rows (pairs, None for no row) are given;
    ``weights`` (M,) > 0 weight the least-squares terms (the tolerance holds for every
    point whatever its weight); ``certify_removal``: run step 4 (see the module
    docstring); ``progress``: a :class:`~nurbs_wb.core.progress.Progress`.
    """
    p = check_degree(degree)
    tol = check_tolerance(tolerance)
    Q, warnings = data_points(points, closed, p)
    M = Q.shape[0]
    ec = end_conditions(ends, end_tangents, end_curvatures, closed)
    if weights is not None:
        weights = np.asarray(weights, dtype=float).ravel()
        if weights.shape != (M,) or not np.all(np.isfinite(weights)) or \
                np.any(weights <= 0):
            raise InputError("need one finite positive weight per point (%d)" % M)
    prog = as_progress(progress)
    u = initial_parameters(Q, parameterisation, closed, parameters)
    fitter = Fitter(Q, ec, p, closed, tol, weights)
    state, passes, removed = fit_state(fitter, u, prog.span(0.0, 0.98), certify_removal)
    certified = bool(certify_removal)
    curve = state.curve
    # final distances from global seeds too (never larger than the certificate)
    u, d = nearest_points(Q, curve, state.u)
    if d.max() > tol * (1 + 1e-9):
        raise NurbsError("internal: the fit left point %d at %.3g > tolerance %.3g"
                         % (point_number(np.argmax(d)), d.max(), tol))
    missed = fitter.end_errors(curve)
    if missed:
        raise NurbsError("internal: the fit misses its %s by %.3g (bound %.3g)" % missed[0])
    warnings.extend(fitter.end_warnings(curve))
    prog.done()
    rec = FitRecord(parameters=u, distances=d, max_deviation=float(d.max()), tolerance=tol,
                    n_poles=state.space.n_poles, degree=p, closed=bool(closed),
                    parameterisation="Custom" if parameters is not None else
                    parameterisation,
                    ends=tuple(e.kind for e in ec) if ec else (),
                    insertion_passes=passes, removed=removed, certified=certified,
                    warnings=warnings)
    return curve, rec
