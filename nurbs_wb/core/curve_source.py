"""Curve sources: the ``CurveSource`` protocol and its implementations.

The spacing methods of thesis Chapter 5 (docs/methods.md#spacing) place data points on a
known curve by arc length ξ ∈ [0, length] and cumulative winding ω(ξ); the solvers
iterate on the curve's native parameter where it has one.  A source provides (all
vectorised):

**Arc-length queries** - scalar ``xi`` gives a ``(3,)`` point / a float, an array of
shape ``(N,)`` gives ``(N, 3)`` / ``(N,)``; ``xi`` is clipped to ``[0, length]``:

* ``length``, ``normal`` (unit plane normal, ``None`` if the curve is not planar);
* ``point_at_length(xi)``, ``tangent_at_length(xi)`` (unit),
  ``curvature_at_length(xi)`` (signed about ``normal`` for planar curves, ``+z`` for the
  xy-plane; unsigned otherwise);
* ``winding_at_length(xi)``: cumulative *absolute* turning ∫|κ|dξ (monotone through
  inflections, docs/methods.md#decision-absolute-winding), ``total_winding``;
  ``angle_at_length(xi)``: signed tangent angle from the
  start tangent (planar curves);
* ``inflection_lengths()``, ``convex_sections()``, ``section_windings()``;
* ``winding_table()``: the :class:`WindingTable` these come from (nodes that include the
  inflections; between nodes the tangent angle is monotone).

**Native parameter** ``t`` (increasing with ξ; the arc length itself for sources without
one) - 1-D arrays in, ``(N, 3)`` arrays out, ``t`` inside ``domain``:

* ``domain``: ``(t0, t1)``; ``parameter_at_length(xi)``, ``length_at_parameter(t)``;
* ``point_at_parameter(t)``, ``tangent_at_parameter(t)`` (unit),
  ``frame_at_parameter(t)`` -> ``(points, unit tangents)`` in one evaluation;
* ``jet_at_parameter(t)`` -> ``(P, T, dP/dt, dT/dt)``: native parameter ``dP/dt = C'``,
  ``dT/dt = (C'' - (C''·T) T)/|C'|``; arc length ``dP/dξ = T``, ``dT/dξ = κ n`` with
  ``n = normal × T`` (planar), else a central difference of the tangent.

A point string (:class:`PointString`) also has ``samples``, ``sample_lengths``,
``sample_tangents`` and ``nearest_samples(xi)``: spacing results on it are snapped to the
given samples.

Implementations: :class:`CurveSource` itself is the arc-length base (subclasses set
``length`` and ``normal`` and implement ``_points``, ``_tangents``, ``_curvatures`` on 1-D
arrays of arc lengths); :class:`AnalyticCurve` (any parametric curve with derivatives;
arc length by composite Gauss–Legendre quadrature, inverted by safeguarded Newton);
:class:`SplineSource` (a core :class:`~nurbs_wb.core.bspline.BSplineCurve`);
:class:`CircleArc` (exact) and :class:`PointString` (a dense point string for data
reduction, see its docstring and docs/methods.md#decision-point-string).  The
generalised Cornu spiral is :class:`nurbs_wb.core.gcs.GCS`; any FreeCAD edge is
:func:`nurbs_wb.fc.edge_source.edge_source`.
"""
from typing import NamedTuple

import numpy as np

from nurbs_wb.core.scale import curvatures_from_derivatives
from nurbs_wb.deprecation import renamed_field, renamed_options
from nurbs_wb.errors import InputError

_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)


class WindingTable(NamedTuple):
    """The winding table of a source: arc lengths of the nodes (the inflections among
    them), signed tangent angles, the inflections, absolute windings and unit tangents at
    the nodes."""
    nodes: np.ndarray
    angles: np.ndarray
    inflections: np.ndarray
    windings: np.ndarray
    tangents: np.ndarray


def as_points3(a):
    """Pad an ``(N, 2)`` array (or one point) to ``(N, 3)``."""
    a = np.asarray(a, dtype=float)
    if a.ndim == 1:
        a = a[None, :]
    if a.shape[1] == 2:
        a = np.hstack([a, np.zeros((a.shape[0], 1))])
    return a


def _plane_normal(points, rel_tol=1e-9):
    """Unit normal of the plane through ``points`` or ``None`` if not planar.

    Oriented with a non-negative z component (``+z`` for xy-plane curves).
    Collinear point sets get ``+z`` (or ``+x`` for lines along z).
    """
    p = as_points3(points)
    c = p - p.mean(axis=0)
    scale = max(np.abs(c).max(), 1e-300)
    _, s, vt = np.linalg.svd(c / scale, full_matrices=False)
    if s.size < 3 or s[1] < 1e-12 * max(s[0], 1e-300):
        d = vt[0]
        z = np.array([0.0, 0.0, 1.0])
        if abs(d @ z) > 0.9:
            z = np.array([1.0, 0.0, 0.0])
        n = z - (z @ d) * d
        return n / np.linalg.norm(n)
    if s[2] > rel_tol * max(s[0], 1e-300) * np.sqrt(p.shape[0]):
        return None
    n = vt[2] / np.linalg.norm(vt[2])
    if n[2] < 0 or (n[2] == 0 and (n[1] < 0 or (n[1] == 0 and n[0] < 0))):
        n = -n
    return n


class CurveSource:
    """Abstract arc-length parameterised curve (see the module docstring).

    Subclasses set ``length`` and ``normal`` (plane normal or ``None``) and
    implement ``_points``, ``_tangents`` and ``_curvatures`` on 1-D arrays of
    arc lengths.  Winding, signed angle and inflections come from a table
    built here unless a subclass has them in closed form.
    """

    length = 0.0
    normal = np.array([0.0, 0.0, 1.0])
    winding_nodes = 2048

    # -- to implement --------------------------------------------------
    def _points(self, xi):
        raise NotImplementedError

    def _tangents(self, xi):
        raise NotImplementedError

    def _curvatures(self, xi):
        raise NotImplementedError

    # -- public vectorised API -----------------------------------------
    def _call(self, fn, xi):
        arr = np.asarray(xi, dtype=float)
        flat = np.atleast_1d(arr).ravel()
        out = fn(np.clip(flat, 0.0, self.length))
        if arr.ndim == 0:
            return out[0] if out.ndim > 1 else float(out[0])
        return out.reshape(arr.shape + out.shape[1:])

    def point_at_length(self, xi):
        """Points at arc lengths ``xi``."""
        return self._call(self._points, xi)

    def tangent_at_length(self, xi):
        """Unit tangents at arc lengths ``xi``."""
        return self._call(self._tangents, xi)

    def curvature_at_length(self, xi):
        """Curvature at ``xi``: signed about ``normal`` for planar curves."""
        return self._call(self._curvatures, xi)

    def winding_at_length(self, xi):
        """Cumulative absolute turning ω(ξ) = ∫₀^ξ |κ| (the sum of |Δθ|,
        docs/methods.md#decision-absolute-winding)."""
        return self._call(self._windings, xi)

    def angle_at_length(self, xi):
        """Signed tangent angle θ(ξ) − θ(0) about ``normal`` (planar curves only)."""
        if self.normal is None:
            raise InputError("the signed tangent angle needs a planar curve")
        return self._call(self._angles, xi)

    @property
    def total_winding(self):
        """Total absolute turning ω over the whole curve (radians)."""
        return float(self.winding_at_length(self.length))

    def inflection_lengths(self):
        """Arc lengths of the interior inflections (sign changes of κ), ascending."""
        return self._table()[2]

    def convex_sections(self):
        """``[(xi_start, xi_end), ...]``: the curve split at its inflections."""
        b = np.concatenate([[0.0], self.inflection_lengths(), [self.length]])
        return [(float(a), float(c)) for a, c in zip(b[:-1], b[1:])]

    def section_windings(self):
        """Absolute turning of each convex section (radians)."""
        sec = self.convex_sections()
        ends = self.winding_at_length(np.array([s[1] for s in sec]))
        return np.diff(np.concatenate([[0.0], ends]))

    def winding_table(self):
        """The :class:`WindingTable` (built once)."""
        return WindingTable(*self._table())

    # -- native parameter (here: the arc length) -----------------------------------------
    @property
    def domain(self):
        """``(t0, t1)`` of the native parameter."""
        return 0.0, float(self.length)

    def parameter_at_length(self, xi):
        """Native parameter at arc lengths ``xi`` (here the arc length, clipped)."""
        return np.clip(np.asarray(xi, float), 0.0, self.length)

    def length_at_parameter(self, t):
        """Arc length at native parameters ``t`` (here the arc length, clipped)."""
        return np.clip(np.asarray(t, float), 0.0, self.length)

    def point_at_parameter(self, t):
        """Points ``(N, 3)`` at native parameters ``t`` (1-D)."""
        return self._points(np.asarray(t, float))

    def tangent_at_parameter(self, t):
        """Unit tangents ``(N, 3)`` at native parameters ``t`` (1-D)."""
        return self._tangents(np.asarray(t, float))

    def frame_at_parameter(self, t):
        """``(points, unit tangents)`` at native parameters ``t`` (1-D)."""
        return self.point_at_parameter(t), self.tangent_at_parameter(t)

    def jet_at_parameter(self, t):
        """``(P, T, dP/dt, dT/dt)`` at native parameters ``t`` (see the module docstring)."""
        u = np.asarray(t, float)
        P, T = self._points(u), self._tangents(u)
        if self.normal is not None:
            dT = self._curvatures(u)[:, None] * np.cross(self.normal, T)
        else:
            h = 1e-6 * self.length
            a, b = np.maximum(u - h, 0.0), np.minimum(u + h, self.length)
            dT = (self._tangents(b) - self._tangents(a)) / (b - a)[:, None]
        return P, T, T, dT

    # -- winding / angle table -----------------------------------------
    def _turn(self, t_from, t_to):
        """Turning angle from unit tangents ``t_from`` to ``t_to`` (signed if planar)."""
        cr = np.cross(t_from, t_to)
        dot = np.einsum("ij,ij->i", t_from, t_to)
        if self.normal is None:
            return np.arctan2(np.linalg.norm(cr, axis=1), dot)
        return np.arctan2(cr @ self.normal, dot)

    def _table(self):
        """Nodes (including inflections), signed angles, inflections, windings.

        Between consecutive nodes the tangent angle is monotone, so the winding
        at any ξ is the node winding plus ``|θ(ξ) − θ(node)|`` — exact up to the
        accuracy of the tangents.
        """
        cache = getattr(self, "_table_cache", None)
        if cache is not None:
            return cache
        n = max(int(self.winding_nodes), 16)
        xi = np.linspace(0.0, self.length, n + 1)
        infl = np.zeros(0)
        if self.normal is not None:
            infl = self._find_inflections(xi)
        nodes = np.union1d(xi, infl)
        tang = self._tangents(nodes)
        turn = self._turn(tang[:-1], tang[1:])
        ang = np.concatenate([[0.0], np.cumsum(turn)])
        wind = np.concatenate([[0.0], np.cumsum(np.abs(turn))])
        self._table_cache = (nodes, ang, infl, wind, tang)
        return self._table_cache

    def _find_inflections(self, xi):
        from scipy.optimize import brentq
        k = self._curvatures(xi)
        kmax = np.max(np.abs(k)) if k.size else 0.0
        tol = 1e-9 * (kmax + 1.0 / max(self.length, 1e-300))
        idx = np.nonzero(np.abs(k) > tol)[0]
        # sign changes between consecutive clearly non-zero samples bracket the roots
        flips = np.flatnonzero(np.sign(k[idx[:-1]]) != np.sign(k[idx[1:]]))

        def f(s):
            return float(self._curvatures(np.array([s]))[0])

        def root(a, b):
            if np.sign(f(a)) == np.sign(f(b)):
                return None              # a flip of round-off (a straight piece), no root
            return brentq(f, a, b, xtol=1e-15 * self.length + 1e-300, rtol=1e-15,
                          maxiter=200)
        roots = [r for r in (root(xi[idx[j]], xi[idx[j + 1]]) for j in flips) if r is not None]
        # a zero of curvature at an end point is not an inflection of the curve: roots
        # closer to an end than half the first/last table step are not resolved from it
        lo_tol = max(1e-9 * self.length, 0.5 * (xi[1] - xi[0])) if xi.size > 1 else 0.0
        hi_tol = max(1e-9 * self.length, 0.5 * (xi[-1] - xi[-2])) if xi.size > 1 else 0.0
        roots = [r for r in roots if lo_tol < r < self.length - hi_tol]
        return np.array(roots)

    def _locate(self, xi):
        nodes = self._table()[0]
        j = np.clip(np.searchsorted(nodes, xi, side="right") - 1, 0, len(nodes) - 2)
        return j

    def _windings(self, xi):
        nodes, ang, infl, wind, tang = self._table()
        j = self._locate(xi)
        d = self._turn(tang[j], self._tangents(xi))
        return wind[j] + np.abs(d)

    def _angles(self, xi):
        nodes, ang, infl, wind, tang = self._table()
        j = self._locate(xi)
        return ang[j] + self._turn(tang[j], self._tangents(xi))


class AnalyticCurve(CurveSource):
    """A parametric curve ``C(t)``, ``t ∈ [t0, t1]``, given with its derivatives.

    ``point_fn``, ``deriv_fn`` and ``second_deriv_fn`` take a 1-D array of
    parameters and return ``(N, 2)`` or ``(N, 3)`` arrays.  The arc length
    ``ξ(t)`` is computed by composite 16-point Gauss–Legendre quadrature of
    ``|C'(t)|`` on ``panels`` equal panels (or on the given ``breaks``) plus a
    partial panel, accurate to rounding for smooth curves; ``t(ξ)`` by a
    bracketed Newton iteration.  ``point_and_derivative_fn`` (optional): ``t ->
    (points, first derivatives)`` in one evaluation, used for frames and jets.
    """

    def __init__(self, point_fn, deriv_fn, second_deriv_fn, t0, t1, panels=256,
                 breaks=None, normal="auto", point_and_derivative_fn=None):
        t0, t1 = float(t0), float(t1)
        if not (np.isfinite(t0) and np.isfinite(t1) and t1 > t0):
            raise InputError("need a finite parameter range t0 < t1, got [%s, %s]" % (t0, t1))
        self._f, self._d1, self._d2 = point_fn, deriv_fn, second_deriv_fn
        self._fd = point_and_derivative_fn
        self.t0, self.t1 = t0, t1
        if breaks is None:
            breaks = np.linspace(t0, t1, int(panels) + 1)
        else:
            breaks = np.unique(np.concatenate([[t0], np.asarray(breaks, float), [t1]]))
            breaks = breaks[(breaks >= t0) & (breaks <= t1)]
        self._breaks = breaks
        lo, hi = breaks[:-1], breaks[1:]
        half = 0.5 * (hi - lo)
        tt = (0.5 * (hi + lo))[:, None] + half[:, None] * _GL_X[None, :]
        sp = self._speed(tt.ravel()).reshape(tt.shape)
        seg = np.sum(half[:, None] * _GL_W[None, :] * sp, axis=1)
        self._cum = np.concatenate([[0.0], np.cumsum(seg)])
        self.length = float(self._cum[-1])
        if not self.length > 0:
            raise InputError("the curve has zero length")
        if isinstance(normal, str) and normal == "auto":
            ts = np.linspace(t0, t1, 257)
            normal = _plane_normal(self.point_at_parameter(ts))
        self.normal = None if normal is None else np.asarray(normal, float)

    # native-parameter evaluation (the protocol)
    @property
    def domain(self):
        return self.t0, self.t1

    def point_at_parameter(self, t):
        return as_points3(self._f(t))

    def tangent_at_parameter(self, t):
        d = as_points3(self._d1(t))
        return d / np.linalg.norm(d, axis=1)[:, None]

    def frame_at_parameter(self, t):
        if self._fd is None:
            return self.point_at_parameter(t), self.tangent_at_parameter(t)
        P, d = self._fd(t)
        return P, d / np.linalg.norm(d, axis=1)[:, None]

    def jet_at_parameter(self, t):
        u = np.asarray(t, float)
        if self._fd is not None:
            P, d = self._fd(u)
            P, d = as_points3(P), as_points3(d)
        else:
            P, d = self.point_at_parameter(u), as_points3(self._d1(u))
        d2 = as_points3(self._d2(u))
        sp = np.linalg.norm(d, axis=1)[:, None]
        T = d / sp
        return P, T, d, (d2 - np.sum(d2 * T, axis=1)[:, None] * T) / sp

    def _speed(self, t):
        return np.linalg.norm(as_points3(self._d1(t)), axis=1)

    def length_at_parameter(self, t):
        """Arc length ξ(t) from ``t0`` (vectorised)."""
        arr = np.asarray(t, dtype=float)
        t = np.clip(np.atleast_1d(arr).ravel(), self.t0, self.t1)
        out = self._length_t(t)
        return float(out[0]) if arr.ndim == 0 else out.reshape(arr.shape)

    def _length_t(self, t):
        b = self._breaks
        j = np.clip(np.searchsorted(b, t, side="right") - 1, 0, len(b) - 2)
        a = b[j]
        half = 0.5 * (t - a)
        tt = (a + half)[:, None] + half[:, None] * _GL_X[None, :]
        sp = self._speed(tt.ravel()).reshape(tt.shape)
        return self._cum[j] + half * (sp @ _GL_W)

    def parameter_at_length(self, xi):
        """Native parameter ``t(ξ)`` (vectorised, bracketed Newton)."""
        arr = np.asarray(xi, dtype=float)
        s = np.clip(np.atleast_1d(arr).ravel(), 0.0, self.length)
        out = self._param(s)
        return float(out[0]) if arr.ndim == 0 else out.reshape(arr.shape)

    #: arc-length inversions remembered per source (the error measures and the CPD start
    #: invert the same arc lengths again; docs/design.md#recompute)
    PARAM_MEMO = 4

    def _param(self, s):
        """Native parameters at arc lengths ``s`` (1-D): remembered for the last
        :data:`PARAM_MEMO` distinct arrays (the same values as solving again)."""
        memo = self.__dict__.setdefault("_param_memo", {})
        key = (s.size, s.tobytes())
        t = memo.pop(key, None)
        if t is None:
            t = self._param_solve(s)
        memo[key] = t                      # most recent last
        while len(memo) > self.PARAM_MEMO:
            memo.pop(next(iter(memo)))
        return t.copy()

    def _param_solve(self, s):
        b, cum = self._breaks, self._cum
        j = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(b) - 2)
        lo, hi = b[j].copy(), b[j + 1].copy()
        seg = cum[j + 1] - cum[j]
        with np.errstate(divide="ignore", invalid="ignore"):
            frac = np.where(seg > 0, (s - cum[j]) / seg, 0.0)
        t = lo + frac * (hi - lo)
        active = np.ones(s.shape, bool)
        for _ in range(60):
            if not active.any():
                break
            ta = t[active]
            f = self._length_t(ta) - s[active]
            d = self._speed(ta)
            l_, h_ = lo[active], hi[active]
            l_ = np.where(f < 0, ta, l_)
            h_ = np.where(f > 0, ta, h_)
            with np.errstate(divide="ignore", invalid="ignore"):
                tn = ta - f / d
            bad = ~np.isfinite(tn) | (tn <= l_) | (tn >= h_)
            tn = np.where(bad, 0.5 * (l_ + h_), tn)
            done = (np.abs(tn - ta) <= 4e-16 * max(abs(self.t0), abs(self.t1), 1.0)) | (f == 0)
            lo[active], hi[active] = l_, h_
            t[active] = np.where(f == 0, ta, tn)
            idx = np.nonzero(active)[0]
            active[idx[done]] = False
        return t

    # arc-length evaluation
    def _points(self, xi):
        return self.point_at_parameter(self._param(xi))

    def _tangents(self, xi):
        d = as_points3(self._d1(self._param(xi)))
        return d / np.linalg.norm(d, axis=1)[:, None]

    def _curvatures(self, xi):
        t = self._param(xi)
        return curvatures_from_derivatives(as_points3(self._d1(t)), as_points3(self._d2(t)),
                                           self.normal)


class SplineSource(AnalyticCurve):
    """A core :class:`~nurbs_wb.core.bspline.BSplineCurve` as a source.

    Quadrature panels are the knot spans, each split into ``per_span`` panels.
    """

    def __init__(self, curve, per_span=4):
        self.curve = curve
        a, b = curve.domain
        spans = curve.span_parameters()
        fine = np.concatenate([np.linspace(x, y, per_span + 1)[:-1]
                               for x, y in zip(spans[:-1], spans[1:])] + [[b]])
        normal = _plane_normal(curve.poles) if curve.weights is None else "auto"
        super().__init__(curve.evaluate, lambda t: curve.derivative(t, 1),
                         lambda t: curve.derivative(t, 2), a, b, breaks=fine,
                         normal=normal, point_and_derivative_fn=curve.point_and_derivative)


class CircleArc(CurveSource):
    """Exact circular arc in the xy-plane (parallel to it at ``centre[2]``).

    ``sweep`` is signed: positive turns anticlockwise (curvature ``+1/radius``).
    The native parameter is the arc length (the polar angle is
    ``start_angle + sign(sweep) * xi / radius``).
    """

    center = renamed_field("centre")

    @renamed_options(renamed={"center": "centre"})
    def __init__(self, centre, radius, start_angle, sweep):
        c = np.zeros(3)
        cc = np.asarray(centre, float).ravel()
        c[:cc.size] = cc
        radius, sweep = float(radius), float(sweep)
        if not radius > 0 or not np.isfinite(radius):
            raise InputError("circle radius must be positive, got %s" % radius)
        if sweep == 0 or not np.isfinite(sweep):
            raise InputError("circle sweep must be non-zero and finite")
        self.centre, self.radius = c, radius
        self.start_angle, self.sweep = float(start_angle), sweep
        self._sgn = 1.0 if sweep > 0 else -1.0
        self.length = radius * abs(sweep)
        self.normal = np.array([0.0, 0.0, 1.0])

    def _points(self, xi):
        a = self.start_angle + self._sgn * xi / self.radius
        return self.centre + self.radius * np.stack([np.cos(a), np.sin(a), 0 * a], axis=1)

    def _tangents(self, xi):
        a = self.start_angle + self._sgn * xi / self.radius
        return self._sgn * np.stack([-np.sin(a), np.cos(a), 0 * a], axis=1)

    def _curvatures(self, xi):
        return np.full(xi.shape, self._sgn / self.radius)

    def _windings(self, xi):
        return xi / self.radius

    def _angles(self, xi):
        return self._sgn * xi / self.radius

    def inflection_lengths(self):
        return np.zeros(0)


class PointString(AnalyticCurve):
    """A dense point string (data reduction, thesis §5.4.3) as a source.

    How the continuous geometry is obtained (the thesis does not say,
    docs/methods.md#decision-point-string): the samples are parameterised by
    cumulative chord length ``t`` and joined by a smooth interpolant —

    * without ``tangents``: a C² cubic spline (not-a-knot ends) through the
      points; tangents and curvature are its derivatives;
    * with ``tangents`` (unit or not, one per point, e.g. the analytic
      ``(1, y')``): a C¹ cubic Hermite spline with those directions (scaled to
      the chord-length speed), so the sample tangents are exactly the given
      ones; curvature is piecewise and only used for inflection detection.

    Arc lengths are the exact lengths of that interpolant (Gauss–Legendre per
    interval).  ``sample_lengths`` are the ξ of the given points;
    :meth:`nearest_samples` snaps arc lengths to sample indices (spacing
    results on a point string are restricted to the given samples).
    """

    def __init__(self, points, tangents=None):
        from scipy.interpolate import CubicSpline, CubicHermiteSpline
        p = as_points3(points)
        if p.shape[0] < 4 or not np.all(np.isfinite(p)):
            raise InputError("a point string needs at least 4 finite points")
        chord = np.linalg.norm(np.diff(p, axis=0), axis=1)
        if np.any(chord <= 1e-14 * max(chord.max(), 1e-300)):
            raise InputError("the point string has coincident consecutive points; remove them")
        t = np.concatenate([[0.0], np.cumsum(chord)])
        self.samples = p
        if tangents is None:
            sp = CubicSpline(t, p, axis=0, bc_type="not-a-knot")
            self.has_given_tangents = False
        else:
            tg = as_points3(tangents)
            if tg.shape != p.shape:
                raise InputError("need one tangent per point: got %d tangents for %d points"
                                 % (tg.shape[0], p.shape[0]))
            nrm = np.linalg.norm(tg, axis=1)
            if np.any(nrm <= 0) or not np.all(np.isfinite(nrm)):
                raise InputError("tangents must be finite and non-zero")
            tg = tg / nrm[:, None]
            sp = CubicHermiteSpline(t, p, tg, axis=0)
            self.has_given_tangents = True
        self._spline = sp
        d1, d2 = sp.derivative(1), sp.derivative(2)
        super().__init__(sp, d1, d2, 0.0, float(t[-1]), breaks=t,
                         normal=_plane_normal(p))
        self.sample_parameters = t
        self.sample_lengths = self._cum.copy()
        st = as_points3(d1(t))
        self.sample_tangents = st / np.linalg.norm(st, axis=1)[:, None]

    def nearest_samples(self, xi):
        """Indices of the samples nearest (in arc length) to each ``xi``."""
        s = self.sample_lengths
        xi = np.atleast_1d(np.asarray(xi, float))
        j = np.clip(np.searchsorted(s, xi), 1, len(s) - 1)
        left = (xi - s[j - 1]) <= (s[j] - xi)
        return np.where(left, j - 1, j)
