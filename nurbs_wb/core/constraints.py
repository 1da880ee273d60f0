"""Derivative constraints of an interpolated curve: end conditions and interior tangents.

docs/methods.md#constraints.  An open curve's end may be *free* (no derivative row),
*tangent* (``C' = tau t``, the thesis's constrained interpolant (2.6)-(2.8)) or
*tangent + curvature* (also ``C'' = tau^2 kappa``); any data point may carry a tangent
(``C'(s_k) = tau_k t_k``) and optionally a curvature vector.  The extra freedom is added
the standard way, one pole and one knot per derivative row, with Hermite rows in the
collocation system (docs/methods.md#decision-constraint-knots); the parameters and the
magnitudes ``tau`` stay those of the thesis's methods.

The model is a set of pure functions, usable on their own (e.g. by direct editing: change
a tangent or a magnitude, call :func:`hermite_interpolant` again):

* :class:`EndCondition`, :class:`PointConstraint` -- what is imposed (directions,
  optional magnitudes, optional curvature vectors); :func:`end_condition` reads the
  short forms (``"free"``, ``"tangent"``, ``"curvature"``, an order 0/1/2);
* :func:`site_orders` -- the number of derivative rows at each data point;
* :func:`constrained_knots` / :func:`periodic_constrained_knots` -- the knot vector of a
  knot rule for those rows;
* :func:`derivative_rows` -- ``{(point index, order): vector}`` from tangents, magnitudes
  and curvature vectors (``C' = tau t``, ``C'' = tau^2 kappa``: the tangential part of
  ``C''`` is zero, FO's own end condition (3.31));
* :func:`interior_magnitudes` -- the magnitude at a constrained data point chosen by the
  parameterisation (the W family's own value (3.4)-(3.5), else the chord speed);
* :func:`hermite_interpolant` / :func:`periodic_hermite_interpolant` -- the curve
  through the points with those derivative values at the parameters;
* :func:`circle_curvature` -- the curvature vector of the circle through three points
  (the estimate of an end's curvature when none is given).
"""
from dataclasses import dataclass, field, replace
from typing import Optional, Tuple

import numpy as np

from nurbs_wb.core import knots as _knots
from nurbs_wb.core.banded import BandedSystem, data_size
from nurbs_wb.core.basis import basis_functions, collocation_rows
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.point_numbers import point_number
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.core.scale import power_scale
from nurbs_wb.errors import InputError

#: end-condition orders by name
ORDERS = {"free": 0, "tangent": 1, "curvature": 2}
#: the highest derivative order a constraint may impose
MAX_ORDER = 2


def as_vector(v, what):
    """``v`` as a finite 3-vector (2-vectors get z = 0), None for None; else InputError."""
    if v is None:
        return None
    a = np.asarray(v, dtype=float).ravel()
    if a.shape == (2,):
        a = np.append(a, 0.0)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise InputError("%s must be a finite 3-vector, got %r" % (what, v))
    return a


@dataclass(frozen=True)
class EndCondition:
    """One end of an open curve.

    ``order``: 0 free, 1 tangent, 2 tangent + curvature.  ``tangent``: the direction
    (None: estimated with the tangent method, or taken from ``end_tangents``);
    ``magnitude``: ``tau`` (None: the magnitude method); ``curvature``: the curvature
    vector ``kappa n`` (order 2; None: the circle through the three end points).
    """
    order: int = 1
    tangent: Optional[np.ndarray] = None
    magnitude: Optional[float] = None
    curvature: Optional[np.ndarray] = None

    @property
    def name(self):
        return {0: "free", 1: "tangent", 2: "curvature"}[self.order]


@dataclass(frozen=True)
class PointConstraint:
    """A tangent (and optionally a curvature vector) imposed at data point ``index``
    (0-based; negative counts from the end).  ``magnitude`` None: chosen by the
    parameterisation (:func:`interior_magnitudes`)."""
    index: int
    tangent: np.ndarray
    magnitude: Optional[float] = None
    curvature: Optional[np.ndarray] = None

    @property
    def order(self):
        return 1 if self.curvature is None else 2


def end_condition(value, what="end condition"):
    """:class:`EndCondition` from an instance, a name (``free``/``tangent``/``curvature``),
    an order (0, 1, 2) or a dict of its fields; None stays None."""
    if value is None or isinstance(value, EndCondition):
        return value
    if isinstance(value, dict):
        fields = dict(value)
        order = fields.pop("order", 1)
        return replace(end_condition(order, what), **fields)
    if isinstance(value, str):
        if value not in ORDERS:
            raise InputError("unknown %s %r; valid: %s" % (what, value, ", ".join(ORDERS)))
        return EndCondition(ORDERS[value])
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool) \
            and 0 <= value <= MAX_ORDER:
        return EndCondition(int(value))
    raise InputError("%s must be one of %s (or an EndCondition), got %r"
                     % (what, ", ".join(ORDERS), value))


def point_constraint(value, n_points):
    """:class:`PointConstraint` with a checked index (0 .. N-1) and unit-free vectors;
    accepts an instance, a dict or a tuple ``(index, tangent[, magnitude[, curvature]])``."""
    if isinstance(value, dict):
        value = PointConstraint(**value)
    elif not isinstance(value, PointConstraint):
        try:
            value = PointConstraint(*value)
        except TypeError:
            raise InputError("a point constraint is (index, tangent[, magnitude[, "
                             "curvature]]), got %r" % (value,))
    try:
        k = int(value.index)
    except (TypeError, ValueError):
        raise InputError("point constraint index must be an integer, got %r" % (value.index,))
    if k != value.index or not -n_points <= k < n_points:
        raise InputError("point constraint index %r is not a data point (there are %d)"
                         % (value.index, n_points))
    shown = point_number(k % n_points)                     # counting from 1
    t = as_vector(value.tangent, "the tangent at point %d" % shown)
    if t is None or np.linalg.norm(t) <= 1e-300:
        raise InputError("the tangent at point %d is zero: give a direction (a curvature "
                         "needs a tangent too)" % shown)
    mag = value.magnitude
    if mag is not None and not (np.isfinite(mag) and mag > 0):
        raise InputError("the magnitude at point %d must be positive, got %r"
                         % (shown, mag))
    return PointConstraint(k % n_points, t, None if mag is None else float(mag),
                           as_vector(value.curvature, "the curvature at point %d" % shown))


def point_constraints(values, n_points, closed):
    """Checked :class:`PointConstraint` list sorted by index; at most one per point, none
    at the ends of an open curve (they are end conditions)."""
    out = sorted((point_constraint(v, n_points) for v in values or ()), key=lambda c: c.index)
    seen = [c.index for c in out]
    if len(set(seen)) != len(seen):
        k = next(i for i in seen if seen.count(i) > 1)
        raise InputError("point %d has two constraints; give one" % point_number(k))
    if not closed and any(k in (0, n_points - 1) for k in seen):
        raise InputError("the first and last points take end conditions "
                         "(start_condition/end_condition), not point constraints")
    return out


# -- rows and knots ---------------------------------------------------------------------

def site_orders(n_points, start=1, end=1, constraints=()):
    """Number of derivative rows at each data point: ``(N,)`` ints (open: the end orders
    at the ends; closed: ``start = end = 0``)."""
    m = np.zeros(n_points, dtype=int)
    for c in constraints:
        m[c.index] = c.order
    m[0] += start
    m[-1] += end
    return m


def _site_multiset(params, orders, closed):
    """The knot rules' site list: ``s_k`` repeated ``1 + m_k`` times inside, ``m`` times at
    an open end (the point row of an end is the clamped knot itself)."""
    s = np.asarray(params, dtype=float)
    reps = 1 + np.asarray(orders, dtype=int)
    if not closed:
        reps[0] -= 1
        reps[-1] -= 1
    return np.repeat(s[:len(reps)], reps)


def _spread(knots, lo=0.0, hi=1.0, periodic=False, keep_ends=False):
    """Coincident interior knots (and knots on a clamped end) moved apart so that the curve
    keeps its full continuity: a group of ``r`` equal knots at ``v`` spreads over
    ``[v - (v - a)/3, v + (b - v)/3]`` (``a``, ``b`` the neighbouring distinct values); a
    group on the clamped start goes to ``j (b - lo) / (2r)``, ``j = 1..r`` (mirrored at
    the end; ``keep_ends``: left where they are).  Values without coincidences are returned
    unchanged."""
    k = np.asarray(knots, dtype=float)
    if not k.size:
        return k
    values, counts = np.unique(k, return_counts=True)
    clamp = (not periodic and not keep_ends) & ((values <= lo) | (values >= hi))
    special = (counts > 1) | clamp
    if not np.any(special):
        return k
    period = hi - lo
    out = list(values[~special])                  # single knots stay where they are
    for i in np.flatnonzero(special):             # (a few groups: one per constrained point)
        v, r = values[i], counts[i]
        if periodic:
            a = values[i - 1] - (period if i == 0 else 0.0)
            b = values[(i + 1) % len(values)] + (period if i == len(values) - 1 else 0.0)
        else:
            a = values[i - 1] if i > 0 else lo
            b = values[i + 1] if i + 1 < len(values) else hi
        if keep_ends and (v <= lo or v >= hi):
            out.extend([v] * r)
        elif not periodic and v <= lo:
            out.extend(lo + (b - lo) * np.arange(1, r + 1) / (2.0 * r))
        elif not periodic and v >= hi:
            out.extend(hi - (hi - a) * np.arange(r, 0, -1) / (2.0 * r))
        elif r == 1:
            out.append(v)
        else:
            o = np.linspace(-1.0, 1.0, int(r))
            out.extend(v + np.where(o < 0, o * (v - a), o * (b - v)) / 3.0)
    return np.sort(np.array(out))


def _natural_from_sites(sites, degree, closed):
    """Natural knots (2.45)-(2.46) of a site list: the sites themselves (odd degree) or
    the midpoints of consecutive sites (even degree), trimmed so that the count fits
    (docs/methods.md#decision-constraint-knots)."""
    p = int(degree)
    if closed:
        if p % 2:
            return sites
        nxt = np.append(sites[1:], sites[0] + 1.0)
        return 0.5 * (sites + nxt)
    if p % 2:
        h = (p - 1) // 2
        return sites[h:len(sites) - h]
    h = (p - 2) // 2
    mid = 0.5 * (sites[1:] + sites[:-1])
    return mid[h:len(mid) - h]


def _averaged_from_sites(sites, degree):
    """Averaged knots (2.44), Piegl & Tiller (9.8)/(9.22): means of ``p`` consecutive sites
    (an end derivative repeats its end parameter, as in Piegl & Tiller's end-derivative
    rule; a repeated interior site is first spread to its thirds, as the natural rule's
    knots are, so that the averages keep every basis function's own site)."""
    p = int(degree)
    sites = _spread(sites, float(sites[0]), float(sites[-1]), keep_ends=True)
    c = np.concatenate([[0.0], np.cumsum(sites)])
    return (c[p:] - c[:-p]) / p


def constrained_knots(params, degree, orders, method="natural"):
    """Flat clamped knot vector of an open interpolant with ``orders[k]`` derivative rows
    at data point ``k`` (:func:`site_orders`).

    ``orders = (1, 0, ..., 0, 1)`` and ``(0, ..., 0)`` give exactly the knots of
    :func:`nurbs_wb.core.knots.make_knots` (constrained and unconstrained); each further
    row adds one knot (docs/methods.md#decision-constraint-knots).  Raises
    :class:`~nurbs_wb.errors.SingularSystemError` on a Schoenberg-Whitney violation.
    """
    s, p = np.asarray(params, dtype=float), int(degree)
    orders = np.asarray(orders, dtype=int)
    n = len(s) + int(orders.sum())
    check_counts(len(s), p, orders)
    method = _knots.check_method(method)
    count = n - p - 1
    if method == "uniform":
        inner = np.arange(1, count + 1) / (count + 1.0)
    else:
        sites = _site_multiset(s, orders, closed=False)
        inner = (_natural_from_sites(sites, p, False) if method == "natural"
                 else _averaged_from_sites(sites, p))
        inner = _spread(inner)
    assert len(inner) == count, (len(inner), count)
    U = np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
    _knots.check_sites(row_sites(s, orders), p, U, method)
    return U


def periodic_constrained_knots(params, degree, orders):
    """Unwrapped knot vector (period 1) of a closed interpolant with ``orders[k]``
    derivative rows at data point ``k``: the periodic natural rule
    (:func:`nurbs_wb.core.knots.periodic_knots`) of the cyclic site list, coincident
    knots spread; no orders give exactly ``periodic_knots``."""
    s, p = np.asarray(params, dtype=float), int(degree)
    orders = np.asarray(orders, dtype=int)
    if not orders.any():
        return _knots.periodic_knots(s, p)
    sites = _site_multiset(s[:-1], orders, closed=True)
    k = _natural_from_sites(sites, p, True)
    k0 = k[0]
    k = _spread(k - k0, 0.0, 1.0, periodic=True) + k0
    m = len(k)
    if m < p + 1:
        raise InputError("a closed degree-%d curve needs at least %d poles, got %d"
                         % (p, p + 1, m))
    k = np.append(k, k[0] + 1.0)
    return np.concatenate([k[m - p:m] - 1.0, k, k[1:p + 1] + 1.0])


def check_counts(n_points, degree, orders):
    """Raise :class:`InputError` unless the points and rows fit a degree-``p`` curve
    (at least ``p + 1`` rows, derivative orders not above ``p``, 2 points)."""
    p = int(degree)
    orders = np.asarray(orders, dtype=int)
    if n_points < 2:
        raise InputError("at least 2 points are needed, got %d" % n_points)
    top = int(orders.max()) if orders.size else 0
    if top and p < 2:
        raise InputError("derivative conditions (tangents, curvature) need degree >= 2; a "
                         "degree-1 curve is the polyline through the points")
    if top > p:
        raise InputError("a degree-%d curve cannot hold a condition of order %d (%s): raise "
                         "the degree to %d or more, or lower the condition"
                         % (p, top, "curvature" if top == 2 else "tangent", top))
    n = n_points + int(orders.sum())
    if n < p + 1:
        raise InputError("a degree-%d curve needs at least %d conditions (points plus "
                         "derivative rows), got %d: add points or lower the degree"
                         % (p, p + 1, n))


def row_sites(params, orders):
    """Parameter of every collocation row, sorted: ``s_k`` repeated ``1 + m_k`` times."""
    s = np.asarray(params, dtype=float)
    return np.repeat(s[:len(orders)], 1 + np.asarray(orders, dtype=int))


def row_layout(orders, reverse_last=True):
    """``(point index, derivative order)`` of every row in system order: at each point its
    value row then its derivative rows; at the last point of an open curve the derivative
    rows come first (the thesis's order ``[.., C_u(1), Q_{N-1}]``, (2.6)-(2.8))."""
    orders = np.asarray(orders, dtype=int)
    idx = np.repeat(np.arange(len(orders)), 1 + orders)
    first = np.concatenate([[0], np.cumsum(1 + orders)[:-1]])
    order = np.arange(len(idx)) - np.repeat(first, 1 + orders)
    if reverse_last and len(orders) > 1:
        last = idx == len(orders) - 1
        order[last] = order[last][::-1]
    return idx, order


def _rows(params, orders, degree, knots, sites=None, reverse_last=True):
    """``(point index, order, first columns, coefficients, row scale)`` of every row; each
    row is divided by its largest coefficient (``row scale``; a derivative row of order
    ``j`` grows like ``1/Delta^j``), so that the pivots are compared on one scale."""
    idx, order = row_layout(orders, reverse_last)
    u = np.asarray(params, dtype=float)[idx] if sites is None else np.asarray(sites)[idx]
    first, coeffs = basis_functions(degree, knots, u)          # value rows (all, fast)
    d = np.flatnonzero(order > 0)                              # derivative rows (few)
    if d.size:
        first[d], coeffs[d] = collocation_rows(degree, knots, u[d], order[d])
    scale = 1.0 / np.maximum(np.abs(coeffs).max(axis=1), 1e-300)
    return idx, order, first, coeffs * scale[:, None], scale


def _rhs(points, derivatives, idx, order):
    Q = np.asarray(points, dtype=float)
    rhs = Q[idx].copy()
    for i in np.flatnonzero(order > 0):
        key = (int(idx[i]), int(order[i]))
        if key not in derivatives:
            raise InputError("no value for the order-%d derivative at point %d"
                             % (key[1], point_number(key[0])))
        rhs[i] = derivatives[key]
    return rhs


def orders_of(derivatives, n_points):
    """Derivative rows per point of a ``{(index, order): vector}`` mapping (the orders of
    each point must be 1 .. m without gaps)."""
    m = np.zeros(n_points, dtype=int)
    for (k, order) in derivatives:
        if not 0 <= k < n_points or not 1 <= order <= MAX_ORDER:
            raise InputError("derivative (%r, %r) is not (point index, order 1..%d)"
                             % (k, order, MAX_ORDER))
        m[k] = max(m[k], order)
    for k in np.flatnonzero(m):
        for order in range(1, m[k] + 1):
            if (int(k), order) not in derivatives:
                raise InputError("point %d has a derivative of order %d but none of order %d"
                                 % (point_number(k), m[k], order))
    return m


def hermite_interpolant(points, params, derivatives, *, degree=3, knots="natural",
                        warnings=None):
    """The open B-spline through ``points`` at ``params`` with ``C^(j)(s_k) = vector`` for
    every ``(k, j): vector`` of ``derivatives`` -> ``(BSplineCurve, flat knots)``.

    ``knots``: a rule of :func:`constrained_knots` or a flat knot vector.  One banded
    solve (Hermite rows beside the point rows, :func:`row_layout`); a singular system
    raises :class:`~nurbs_wb.errors.SingularSystemError`.  ``warnings`` (a list), when
    given, receives the solve's ill-conditioning warnings (the poles' spread is checked
    by :func:`~nurbs_wb.core.interpolate.interpolate_curve`,
    docs/methods.md#decision-pole-spread).
    """
    Q = np.asarray(points, dtype=float)
    s = np.asarray(params, dtype=float)
    orders = orders_of(derivatives, len(Q))
    check_counts(len(Q), degree, orders)
    if isinstance(knots, str):
        U = constrained_knots(s, degree, orders, knots)
    else:
        U = np.asarray(knots, dtype=float)
        _knots.check_sites(row_sites(s, orders), degree, U, "given")
    idx, order, first, coeffs, scale = _rows(s, orders, degree, U)
    system = BandedSystem(first, coeffs, "degree-%d interpolation system with derivative "
                          "constraints" % degree, _knots.ill_conditioning_hint(knots))
    rhs = _rhs(Q, derivatives, idx, order) * scale[:, None]
    # measured against the points' size: large derivative values must not hide a miss
    curve = BSplineCurve(degree, U, system.solve(rhs, size=data_size(Q)))
    if warnings is not None:
        warnings.extend(system.warnings)
    return curve, U


def periodic_hermite_interpolant(points, params, derivatives, *, degree=3, warnings=None):
    """Closed periodic B-spline through the ``N`` distinct ``points`` (``params``: the
    ``N + 1`` closed parameters) with the derivative values of ``derivatives``
    (``{(k, j): vector}``) -> BSplineCurve (C^{p-1} everywhere, also at the seam).
    ``warnings``: as for :func:`hermite_interpolant`."""
    from nurbs_wb.core.interpolate import PeriodicSystem
    Q = np.asarray(points, dtype=float)
    s = np.asarray(params, dtype=float)
    orders = orders_of(derivatives, len(Q))
    p = int(degree)
    if int(orders.max(initial=0)) > p:
        check_counts(len(Q), p, orders)
    U = periodic_constrained_knots(s, p, orders)
    sites = s[:-1].copy()
    sites[sites < U[p]] += 1.0                   # even degree: s_0 lies at u = 1
    idx, order, first, coeffs, scale = _rows(s, orders, p, U, sites, reverse_last=False)
    n = len(idx)
    system = PeriodicSystem(first % n, coeffs, "closed degree-%d interpolation system with "
                            "derivative constraints" % p)
    P = system.solve(_rhs(Q, derivatives, idx, order) * scale[:, None], size=data_size(Q))
    if warnings is not None:
        warnings.extend(system.warnings)
    return BSplineCurve(p, U, np.vstack([P, P[:p]]), periodic=True)


# -- values --------------------------------------------------------------------------------

def unit(v, what):
    """``v / |v|`` or :class:`InputError` naming ``what`` for a zero vector."""
    v = np.asarray(v, dtype=float)
    n = float(np.linalg.norm(v))
    if not np.isfinite(n) or n <= 1e-300:
        raise InputError("%s is a zero vector: give a direction" % what)
    return v / n


def normal_part(kappa, t, what, warnings):
    """The part of a curvature vector normal to the unit tangent ``t`` (a tangential part
    has no meaning for curvature; it is removed with a warning when it is not round-off)."""
    kappa = np.asarray(kappa, dtype=float)
    along = float(kappa @ t)
    out = kappa - along * t
    if abs(along) > 1e-9 * max(float(np.linalg.norm(kappa)), 1e-300):
        warnings.append(BuildWarning("the curvature vector's component along the tangent "
                                     "(%.3g) was removed" % along, what))
    return out


def circle_curvature(a, b, c):
    """Curvature vector at ``a`` of the circle through ``a, b, c`` (zero if collinear):
    ``(O - a) / R^2`` with the circumcentre ``O`` (worked on the two chords divided by
    :func:`~nurbs_wb.core.scale.power_scale`: the formula holds their fourth powers)."""
    a, b, c = (np.asarray(x, dtype=float) for x in (a, b, c))
    u, v = b - a, c - a
    k = power_scale(np.concatenate([u, v]))
    u, v = u / k, v / k
    w = np.cross(u, v)
    w2 = float(w @ w)
    if w2 <= 1e-24 * float(u @ u) * float(v @ v):
        return np.zeros(3)
    to_centre = (float(u @ u) * np.cross(v, w) + float(v @ v) * np.cross(w, u)) / (2.0 * w2)
    return to_centre / (float(to_centre @ to_centre) * k)


def derivative_rows(tangents, magnitudes, curvatures):
    """``{(k, order): vector}`` from ``{k: unit tangent}``, ``{k: tau}`` and
    ``{k: curvature vector}``: ``C'(s_k) = tau t`` and ``C''(s_k) = tau^2 kappa`` (the
    tangential part of ``C''`` is zero: the parameter's speed is stationary there, which at
    an end is FO's condition ``C'' . t = 0`` (3.31); docs/methods.md#constraints)."""
    out = {}
    for k, t in tangents.items():
        tau = float(magnitudes[k])
        out[(k, 1)] = tau * np.asarray(t, dtype=float)
        if curvatures.get(k) is not None:
            out[(k, 2)] = tau * tau * np.asarray(curvatures[k], dtype=float)
    return out


def interior_magnitudes(points, params, indices, parameter_record=None, closed=False):
    """Magnitude ``tau_k`` at each constrained data point ``k`` in ``indices``, chosen by the
    parameterisation: the W family's own value ``a_k / Delta_k`` (= ``b_{k-1} /
    Delta_{k-1}`` by (3.3); on a closed loop, where (3.3) holds in the least-squares
    sense, their geometric mean), else the chord speed ``(c_{k-1} + c_k) / (Delta_{k-1} +
    Delta_k)`` (= the total chord, TCL, for CL parameters) -> ``{k: tau}``
    (docs/methods.md#constraints)."""
    Q = np.asarray(points, dtype=float)
    s = np.asarray(params, dtype=float)
    d = np.diff(s)
    D = (np.roll(Q, -1, axis=0) - Q) if closed else np.diff(Q, axis=0)
    c = np.sqrt(np.einsum("ij,ij->i", D, D))
    rec = parameter_record
    out = {}
    for k in indices:
        prev = (k - 1) % len(d)
        if rec is not None and rec.a is not None:
            fwd, back = rec.a[k] / d[k], rec.b[prev] / d[prev]
            out[k] = float(np.sqrt(fwd * back))
        else:
            out[k] = float((c[prev] + c[k]) / (d[prev] + d[k]))
    return out


@dataclass
class ConstraintRecord:
    """The constraints as imposed: the resolved end conditions (actual tangents,
    magnitudes and curvatures), the point constraints, and the derivative rows."""
    start: Optional[EndCondition] = None
    end: Optional[EndCondition] = None
    points: Tuple[PointConstraint, ...] = ()
    derivatives: dict = field(default_factory=dict)


def end_derivative_responses(points, params, orders, degree, knots, derivatives):
    """The open interpolant with ``orders`` rows as an affine function of its two end
    first derivatives (thesis (3.33) for any set of rows): ``(PQ (3, n), G0, G1, U)`` with
    the poles ``PQ.T + G0 d0 + G1 d1`` for ``C'(0) = d0``, ``C'(1) = d1`` (``G0``/``G1``
    None for a free end); ``derivatives`` holds the other rows' values.  One factorisation,
    one multi-column solve (the FO magnitudes need nothing else)."""
    Q = np.asarray(points, dtype=float)
    s = np.asarray(params, dtype=float)
    orders = np.asarray(orders, dtype=int)
    check_counts(len(Q), degree, orders)
    U = constrained_knots(s, degree, orders, knots) if isinstance(knots, str) else \
        np.asarray(knots, dtype=float)
    idx, order, first, coeffs, scale = _rows(s, orders, degree, U)
    system = BandedSystem(first, coeffs, "degree-%d interpolation system" % degree)
    ends = [(k, i) for k, i in ((0, 0), (len(Q) - 1, 1)) if orders[k] >= 1]
    values = dict(derivatives)
    for k, _ in ends:
        values[(k, 1)] = np.zeros(3)
    rhs = np.zeros((len(idx), 3 + len(ends)))
    rhs[:, :3] = _rhs(Q, values, idx, order)
    for col, (k, _) in enumerate(ends):
        rhs[np.flatnonzero((idx == k) & (order == 1))[0], 3 + col] = 1.0
    X = system.solve(rhs * scale[:, None])
    G = [None, None]
    for col, (_, i) in enumerate(ends):
        G[i] = X[:, 3 + col]
    return np.ascontiguousarray(X[:, :3].T), G[0], G[1], U


def fo_one_end(basis, knots, degree, end, t):
    """FO (3.31)-(3.37) at one end when the other end is free: the ``tau`` with
    ``C''.t = 0`` there, ``C''`` affine in ``tau`` -> ``tau`` (NaN if the end's response
    has no component along ``t``)."""
    from nurbs_wb.core.magnitudes import end_second_derivative_rows
    PQ, G0, G1 = basis
    G = G0 if end == 0 else G1
    first, rows = end_second_derivative_rows(degree, knots)
    sl = slice(first[end], first[end] + degree + 1)
    q = float(rows[end] @ PQ[:, sl].T @ t)
    g = float(rows[end] @ G[sl]) * float(t @ t)
    return -q / g if abs(g) > 1e-300 else float("nan")
