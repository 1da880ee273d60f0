"""Curve-network (Gordon) surfaces: a surface through a network of u- and v-curves.

docs/methods.md#surface-network.  ``u_curves`` run in the surface's u direction and lie at
``v = v_i``; ``v_curves`` run in v and lie at ``u = u_j``.  The steps:

1. every u-curve must meet every v-curve once: :func:`network_meetings` finds the closest
   points of each pair (:mod:`nurbs_wb.core.intersections`) and refuses a pair farther
   apart than ``tolerance`` or meeting twice, naming the two curves and the gap;
2. the curves are sorted and turned the same way (by the order of the crossings), closed
   curves get their seam at the first crossing, open curves are cut at the first and last
   crossing;
3. the common parameters ``u_j`` and ``v_i``: the mean over the curves of their own
   (normalised) crossing parameters (``"curves"``), or any of the core's parameterisations
   applied to the crossing points along each curve (with the curves' exact tangents) and
   averaged (as (2.47)), or explicit values;
4. each curve whose crossings are not at the common parameters is reparameterised
   piecewise linearly so that they are (exact, but C0 in the parameter there:
   docs/methods.md#decision-network-compatibility); the curves of each direction are made
   compatible (:mod:`nurbs_wb.core.compatibility`);
5. the Boolean sum ``S = P_v + P_u - T`` (Gordon 1969): ``P_v`` interpolates the u-curves
   across v, ``P_u`` the v-curves across u, ``T`` the crossing points (tensor product), all
   with the same linear interpolation operators (unconstrained (2.1)-(2.5), or periodic for
   a closed direction) and the same knots, so that every network curve lies on ``S``.
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np

from nurbs_wb.core import compatibility as cp
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.core.fill_sides import polynomial_stand_in
from nurbs_wb.core.intersections import closest_points, is_closed
from nurbs_wb.core.pole_spread import Across, across_spread_warnings, item_gaps, joined_words
from nurbs_wb.core.progress import as_progress
from nurbs_wb.core.records import BuildWarning, FallbackWarning
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.core.skinning import MAX_SURFACE_POLES, interpolate_across
from nurbs_wb.errors import InputError, NurbsError

#: the parameterisation that keeps the curves' own crossing parameters (averaged)
CURVES = "curves"
#: default gap allowed between crossing curves, relative to the network's size
TOLERANCE = 1e-7
#: a rational curve's polynomial stand-in stays within this share of the tolerance (the gap
#: allowed between crossing curves)
STAND_IN_FRACTION = 0.5
#: largest number of curves per direction
MAX_CURVES = 500
#: how curves are moved to the common parameters (docs/methods.md#decision-network-compatibility)
REPARAMETERISATIONS = ("smooth", "linear")
#: crossings closer than this (relative) to the common parameters need no reparameterisation
SAME_PARAMETER = 1e-12


@dataclass
class NetworkSurfaceRecord:
    """How a network surface was built."""
    parameterisation: str
    knot_method: str
    degree: tuple                       # across the v-curves (in u), across the u-curves (in v)
    curve_degrees: tuple                # common degree of the u-curves, of the v-curves
    parameters_u: np.ndarray            # u_j of the v-curves (n, or n + 1 when closed in u)
    parameters_v: np.ndarray            # v_i of the u-curves
    n_poles: tuple
    closed: tuple                       # (closed in u, closed in v)
    u_order: list                       # input index of each sorted u-curve
    v_order: list
    u_reversed: list                    # per sorted curve
    v_reversed: list
    u_reparameterised: list             # per sorted curve: moved to the common parameters
    v_reparameterised: list
    speed_jump: float                   # largest ratio of parameter speeds across a crossing
    gaps: np.ndarray                    # (m, n) distances between the crossing curves
    tolerance: float
    # per boundary with a face (first/last u-curve, first/last v-curve; -1: no face), deg:
    face_angles: np.ndarray = None      # the curves' own angle to its planes (the floor)
    field_angles: np.ndarray = None     # the surface's largest normal angle to them (fitted)
    twist_mismatch: float = 0.0         # largest difference of two faces' corner twists
    u_curves: list = field(default_factory=list)   # the sorted curves on the common
    v_curves: list = field(default_factory=list)   # parameters (before compatibility)
    warnings: List[BuildWarning] = field(default_factory=list)
    #: ``[(direction, k)]``: the crossings along the ``direction``-curves took the W0RP
    #: fallback between sorted curves k and k + 1 of the other direction (strict=False)
    fallback_segments: list = field(default_factory=list)

    @property
    def max_gap(self):
        return float(self.gaps.max())


def _names(names, m, n):
    """The curves' names in messages: ``names`` (u, v), else "u-curve 1", ... counted from
    1 as a user counts (the keys of the options stay Python indices from 0)."""
    if names is None:
        return (["u-curve %d" % (i + 1) for i in range(m)],
                ["v-curve %d" % (j + 1) for j in range(n)])
    u, v = names
    return list(u), list(v)


def _check_curves(curves, what):
    if not isinstance(curves, (list, tuple)) or not all(isinstance(c, BSplineCurve)
                                                        for c in curves):
        raise InputError("the %s must be a list of B-spline curves" % what)
    if len(curves) < 2:
        raise InputError("a network needs at least 2 %s, got %d" % (what, len(curves)))
    if len(curves) > MAX_CURVES:
        raise InputError("%d %s is more than the limit %d" % (len(curves), what, MAX_CURVES))
    return list(curves)


def _polynomial_curves(curves, names, tolerance):
    """``(curves, replaced)``: the rational curves (arcs, circles, conics) replaced by
    polynomial B-splines within ``tolerance`` (the Boolean sum needs polynomial curves:
    docs/methods.md#decision-network-rational); ``replaced``: ``(name, deviation, spans)``
    of each (:func:`_replaced_warning` says it in one line)."""
    out, replaced = [], []
    for c, name in zip(curves, names):
        if not c.is_rational:
            out.append(c)
            continue
        poly, deviation = polynomial_stand_in(c, tolerance, name)
        out.append(poly)
        replaced.append((name, deviation, len(np.unique(poly.knots)) - 1))
    return out, replaced


def _replaced_warning(replaced):
    """One warning for every curve :func:`_polynomial_curves` replaced (none: empty)."""
    if not replaced:
        return []
    names = [r[0] for r in replaced]
    worst = max(r[1] for r in replaced)
    lo, hi = min(r[2] for r in replaced), max(r[2] for r in replaced)
    spans = "%d spans" % lo if lo == hi else "%d-%d spans" % (lo, hi)
    if len(names) == 1:
        return [BuildWarning("%s is an arc or conic, which a network surface cannot hold "
                             "exactly: it was converted to a B-spline within %.2g (%s)"
                             % (names[0], worst, spans))]
    return [BuildWarning("%s are arcs or conics, which a network surface cannot hold "
                         "exactly: they were converted to B-splines within %.2g (%s each)"
                         % (joined_words(names, "and"), worst, spans))]


# -- 1. crossings -----------------------------------------------------------------------
def network_meetings(u_curves, v_curves, tolerance, closed=(False, False), names=None,
                     progress=None):
    """Where each u-curve meets each v-curve -> ``(s (m, n), t (m, n), points (m, n, 3),
    gaps (m, n))``: ``s`` on the u-curves, ``t`` on the v-curves.

    Raises :class:`InputError` naming the first pair farther apart than ``tolerance``
    (with the gap and where it is) or meeting more than once.
    """
    prog = as_progress(progress)
    un, vn = _names(names, len(u_curves), len(v_curves))
    m, n = len(u_curves), len(v_curves)
    s, t, gaps = np.empty((m, n)), np.empty((m, n)), np.empty((m, n))
    Q = np.empty((m, n, 3))
    for i, c in enumerate(u_curves):
        for j, d in enumerate(v_curves):
            found = closest_points(c, d, closed)
            near = [f for f in found if f.gap <= tolerance]
            if not near:
                f = found[0]
                # a gap of a few tolerances may be the drawing's round-off: then raising the
                # tolerance is a fix; a real gap is not
                hint = ", or raise the tolerance" if f.gap <= 1e3 * tolerance else ""
                raise InputError(
                    "%s and %s do not meet: they are %.3g apart at best (near (%.6g, %.6g, "
                    "%.6g)), more than the tolerance %.3g; move them so that they cross%s"
                    % (un[i], vn[j], f.gap, *f.point, tolerance, hint))
            if len(near) > 1:
                raise InputError(
                    "%s and %s meet %d times (near (%.6g, %.6g, %.6g) and (%.6g, %.6g, "
                    "%.6g)); each curve must cross each curve of the other direction once"
                    % (un[i], vn[j], len(near), *near[0].point, *near[1].point))
            s[i, j], t[i, j], gaps[i, j], Q[i, j] = near[0].s, near[0].t, near[0].gap, \
                near[0].point
        prog.update((i + 1) / m, "finding the crossings")
    return s, t, Q, gaps


# -- 2. order and orientation ---------------------------------------------------------------
def _order(t, domains, closed, names_other, names_self):
    """Order of the other family along this one and which of this family to reverse.

    ``t[a, b]``: parameter on curve ``b`` (this family) where curve ``a`` (other family)
    crosses it.  Returns ``(order, reversed flags)``.
    """
    A, B = t.shape
    if closed:
        L = np.array([d[1] - d[0] for d in domains])
        rel = np.mod(t - t[:1], L[None, :])
        key = rel
    else:
        key = t
    order = np.argsort(key[:, 0], kind="stable")
    flips = []
    for b in range(B):
        seq = key[order, b]
        d = np.diff(seq[1:] if closed else seq)
        if closed and A >= 3:
            inc = np.all(d > 0) and seq[1] > 0
            dec = np.all(d < 0)
        else:
            inc, dec = np.all(np.diff(seq) > 0), np.all(np.diff(seq) < 0)
        if not (inc or dec):
            expected = ", ".join(names_other[a] for a in order)
            got = ", ".join(names_other[order[a]] for a in np.argsort(seq, kind="stable"))
            raise InputError("the curves cross %s in the order %s, not %s as along %s; a "
                             "network's curves must keep their order"
                             % (names_self[b], got, expected, names_self[0]))
        flips.append(bool(dec and not inc))
    return order, flips


def _flip_params(t, domain):
    a, b = domain
    return a + b - t


# -- 3. common parameters ----------------------------------------------------------------------
def _common(own, points, tangents, method, closed, names, strict=True):
    """Common crossing parameters from the normalised own ones ``own`` (curves, k) or from a
    parameterisation of the crossing points ``points`` (curves, k, 3) -> ``((k [+1],),
    0-based segments where some curve took the W0RP fallback)`` (``strict=False``,
    docs/methods.md#decision-w-fallback)."""
    from nurbs_wb.core import methods
    from nurbs_wb.core.parameterisation import parameterise
    if method == CURVES:
        u = own.mean(axis=0)
        return (np.concatenate([u, [1.0]]) if closed else u), []
    T = tangents if methods.get("param", method).needs_tangents else None
    try:
        if method in ("CA", "CO"):
            raise NurbsError("one at a time")
        res = [parameterise(points, parameterisation=method, tangents=T, closed=closed,
                            strict=strict)]
    except NurbsError:
        res = []
        for i, q in enumerate(points):          # one by one, naming the failing curve
            try:
                res.append(parameterise(q, parameterisation=method,
                                        tangents=None if T is None else T[i],
                                        closed=closed, strict=strict))
            except NurbsError as exc:
                raise type(exc)("the crossings along %s: %s" % (names[i], exc)) from exc
    u = np.mean(np.vstack([r.parameters for r in res]), axis=0)
    fell = sorted({k for r in res for w in r.warnings if isinstance(w, FallbackWarning)
                   for k in w.segments})
    return (u - u[0]) / (u[-1] - u[0]), fell


def _fallback_warnings(method, fell_u, fell_v, u_names, v_names):
    """One warning per direction naming the curves between which the fallback was used ->
    ``(warnings, [(direction, segment)])``; ``fell_u``: segments of the crossings along
    the u-curves (between sorted v-curves k and k + 1), ``fell_v`` along the v-curves."""
    from nurbs_wb.core.parameterisation import FALLBACK_METHOD
    warnings, segments = [], []
    for direction, fell, between in (("u", fell_u, v_names), ("v", fell_v, u_names)):
        if not fell:
            continue
        b = len(between)
        pairs = "; ".join("%s and %s" % (between[k % b], between[(k + 1) % b]) for k in fell)
        warnings.append(FallbackWarning(
            "%s is undefined between the curves %s (a tangent turns too far from its chord "
            "there); the %s magnitudes were used there instead "
            "(docs/methods.md#decision-w-fallback)" % (method, pairs, FALLBACK_METHOD),
            "crossings along the %s-curves" % direction, fell, None, direction))
        segments += [(direction, k) for k in fell]
    return warnings, segments


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(n > 0, n, 1.0)


def _prepared(curves, t, flips, closed, tol):
    """Curves turned, cut (open) or re-seamed (closed) so that their crossings run from the
    start to the end -> ``(curves on [0, 1], own normalised crossing params (curves, k))``."""
    out, own = [], []
    for b, c in enumerate(curves):
        tb = t[:, b]
        if flips[b]:
            tb = _flip_params(tb, c.domain)
            c = c.reversed()
        c = cp.clamped(c)
        a, e = c.domain
        if closed:
            c = cp.seam_rotated(c, tb[0])
            tb = a + np.mod(tb - tb[0], e - a)
            lo, hi = a, e
        else:
            lo, hi = tb[0], tb[-1]
            if lo - a > 1e-12 * (e - a) or e - hi > 1e-12 * (e - a):
                c = cp.segment(c, max(lo, a), min(hi, e))
            else:
                lo, hi = a, e
        o = (tb - lo) / (hi - lo)
        o[0] = 0.0
        if not closed:
            o[-1] = 1.0
        out.append(cp.rescaled(c))
        own.append(o)
    return out, np.array(own)


def _speed_jump(own, common):
    """Largest ratio of the one-sided parameter speeds at a crossing after the piecewise
    linear reparameterisation (1 when none is needed)."""
    ds, du = np.diff(own), np.diff(common)
    slope = du / ds
    r = slope[1:] / slope[:-1]
    return float(np.max(np.maximum(r, 1.0 / r), initial=1.0))


def _reparameterised(curves, own, common, closed, method):
    from nurbs_wb.core.reparameterise import reparameterised_smooth
    out, flags, jump = [], [], 1.0
    full = np.concatenate([own, np.ones((own.shape[0], 1))], axis=1) if closed else own
    for c, o in zip(curves, full):
        if np.abs(o - common).max() <= SAME_PARAMETER:
            out.append(c)
            flags.append(False)
            continue
        if np.any(np.diff(o) <= 0):
            raise InputError("internal: crossings out of order after sorting")
        if method == "linear":
            out.append(cp.reparameterised_piecewise(c, o, common))
            jump = max(jump, _speed_jump(o, common))
        else:
            out.append(reparameterised_smooth(c, o, common, periodic=closed))
        flags.append(True)
    return out, flags, jump


# -- boundary faces ------------------------------------------------------------------------
def _boundary_keys(faces, u_order, v_order, un, vn):
    """``[[f along the first, last u-curve], [f along the first, last v-curve]]`` from the
    ``boundary_tangents`` keys (``k`` or ``("u", k)``: u-curve ``k``, ``("v", k)``:
    v-curve ``k``, input order)."""
    out = [[None, None], [None, None]]
    for key, func in faces.items():
        kind, k = ("u", key) if not isinstance(key, tuple) else key
        if kind not in ("u", "v"):
            raise InputError("a boundary face key must be a u-curve index or ('u' | 'v', "
                             "index), got %r" % (key,))
        order, names = (u_order, un) if kind == "u" else (v_order, vn)
        ends = {int(order[0]): 0, int(order[-1]): 1}
        if k not in ends:
            raise InputError("a neighbouring face is given along %s, which is not a boundary "
                             "of the network (the first or last %s-curve across: %s, %s)"
                             % (names[k], kind, names[order[0]], names[order[-1]]))
        out[0 if kind == "u" else 1][ends[k]] = func
    return out


# -- 5. the Boolean sum --------------------------------------------------------------------
def _surface_rows_elevated(degree, knots, P, axis, target):
    """Elevate a pole grid along ``axis`` to degree ``target``."""
    if target == degree:
        return knots, P
    Pm = np.moveaxis(P, axis, 0)
    V, Q = cp.elevate_rows(degree, knots, Pm, target - degree)
    return V, np.moveaxis(Q, 0, axis)


def _refined(knots, P, axis, target, degree):
    """Refine a pole grid along ``axis`` to the knot vector ``target`` (a superset)."""
    Q = cp.refined_onto(degree, knots, np.moveaxis(P, axis, 0), target)
    return np.moveaxis(Q, 0, axis)


def boolean_sum(parts):
    """``sum(sign * surface)`` of ``(sign, degree_u, degree_v, knots_u, knots_v, poles)``
    parts brought to common degrees and knots -> :class:`BSplineSurface`."""
    pu = max(x[1] for x in parts)
    pv = max(x[2] for x in parts)
    lifted = []
    for sign, du, dv, ku, kv, P in parts:
        ku, P = _surface_rows_elevated(du, ku, P, 0, pu)
        kv, P = _surface_rows_elevated(dv, kv, P, 1, pv)
        lifted.append((sign, ku, kv, P))
    KU = cp.merged_knots([x[1] for x in lifted])
    KV = cp.merged_knots([x[2] for x in lifted])
    nu, nv = len(KU) - pu - 1, len(KV) - pv - 1
    if nu * nv > MAX_SURFACE_POLES:
        raise InputError("the exact network surface would have %d x %d poles, more than the "
                         "limit %d: use the linear reparameterisation, fewer curves or curves "
                         "with fewer knots" % (nu, nv, MAX_SURFACE_POLES))
    total = 0.0
    for sign, ku, kv, P in lifted:
        P = _refined(ku, P, 0, KU, pu)
        P = _refined(kv, P, 1, KV, pv)
        total = total + sign * P
    return BSplineSurface(pu, pv, KU, KV, total)


def network_surface(u_curves, v_curves, *, parameterisation=CURVES, knots="natural",
                    degree=3, reparameterisation="smooth", tolerance=None, parameters=None,
                    boundary_tangents=None, names=None, strict=True, progress=None):
    """Gordon surface through a curve network -> ``(BSplineSurface, NetworkSurfaceRecord)``.

    ``u_curves``, ``v_curves``: lists of :class:`BSplineCurve` (any order and orientation;
    each u-curve must cross each v-curve once; rational ones are replaced by polynomial
    B-splines within ``STAND_IN_FRACTION * tolerance``, with a warning).  ``parameterisation``:
    ``"curves"`` (the curves' own crossing parameters, averaged: no reparameterisation when
    they already agree) or any of the core's parameterisations of the crossing points;
    ``parameters``: explicit ``(u, v)`` crossing parameters (in the sorted order).
    ``knots``, ``degree``: of the interpolation across the curves (unconstrained; the
    degree is lowered to the number of curves less one).  ``tolerance``: largest gap
    between crossing curves (default :data:`TOLERANCE` of the network's size).
    ``boundary_tangents``: ``{key: f(points, tangents) -> directions}`` in the tangent
    plane of a neighbouring face along a boundary curve: ``key`` is a u-curve index (input
    order) or ``("u", k)`` / ``("v", k)``, the first or last curve of its direction; the
    surface then takes along it a cross derivative fitted in the face's tangent planes
    through the other direction's derivatives at the crossings
    (:mod:`nurbs_wb.core.network_fields`, docs/methods.md#decision-network-faces).
    ``names``: ``(u names, v names)`` for the messages.  ``strict=False``: a W
    parameterisation undefined between some crossings uses the W0RP fallback there
    (docs/methods.md#decision-w-fallback), named in a warning and
    ``record.fallback_segments``.
    """
    from nurbs_wb.core import knots as _knots
    from nurbs_wb.core import parameterisation as _par
    prog = as_progress(progress)
    if parameterisation != CURVES:
        _par.check_method(parameterisation)
        if parameterisation == "Custom" and parameters is None:
            raise InputError("the Custom parameterisation needs parameters=(u, v)")
    if isinstance(knots, str):
        _knots.check_method(knots)
    if reparameterisation not in REPARAMETERISATIONS:
        raise InputError("unknown reparameterisation %r; valid: %s"
                         % (reparameterisation, ", ".join(REPARAMETERISATIONS)))
    if int(degree) != degree or degree < 1:
        raise InputError("the degree across the curves must be a positive integer (got %r)"
                         % (degree,))
    U_in = _check_curves(u_curves, "u-curves")
    V_in = _check_curves(v_curves, "v-curves")
    m, n = len(U_in), len(V_in)
    un, vn = _names(names, m, n)
    size = float(column_ranges(np.vstack([c.poles for c in U_in + V_in])).max())
    tol = TOLERANCE * size if tolerance is None else float(tolerance)
    if not tol > 0:
        raise InputError("the tolerance must be positive (got %r)" % (tolerance,))
    U_in, rational_u = _polynomial_curves(U_in, un, STAND_IN_FRACTION * tol)
    V_in, rational_v = _polynomial_curves(V_in, vn, STAND_IN_FRACTION * tol)
    close_tol = max(tol, 1e-12 * size)
    cu = [is_closed(c, close_tol) for c in U_in]
    cv = [is_closed(c, close_tol) for c in V_in]
    for flags, what in ((cu, "u-curves"), (cv, "v-curves")):
        if any(flags) and not all(flags):
            raise InputError("some %s are closed and some open (%s); make them all closed or "
                             "all open" % (what, ", ".join(
                                 (un if what[0] == "u" else vn)[k] for k, f in enumerate(flags)
                                 if f)))
    closed_u, closed_v = all(cu), all(cv)
    if closed_u and n < 3 or closed_v and m < 3:
        raise InputError("closed curves need at least 3 curves of the other direction to "
                         "cross them")
    s, t, Q, gaps = network_meetings(U_in, V_in, tol, (closed_u, closed_v), (un, vn),
                                     prog.span(0.0, 0.5))
    # order: u-curves along the v-curves (t), v-curves along the u-curves (s)
    u_order, v_flips = _order(t, [c.domain for c in V_in], closed_v, un, vn)
    v_order, u_flips = _order(s.T, [c.domain for c in U_in], closed_u, vn, un)
    U_s = [U_in[i] for i in u_order]
    V_s = [V_in[j] for j in v_order]
    s = s[np.ix_(u_order, v_order)]
    t = t[np.ix_(u_order, v_order)]
    Q = Q[np.ix_(u_order, v_order)]
    gaps = gaps[np.ix_(u_order, v_order)]
    u_flips = [u_flips[i] for i in u_order]
    v_flips = [v_flips[j] for j in v_order]
    U_c, own_u = _prepared(U_s, s.T, u_flips, closed_u, tol)          # own_u (m, n)
    V_c, own_v = _prepared(V_s, t, v_flips, closed_v, tol)            # own_v (n, m)
    prog.update(0.6, "choosing the crossing parameters")
    if parameters is not None:
        try:
            pu_, pv_ = parameters
        except (TypeError, ValueError):
            raise InputError("parameters must be a pair (u, v) of crossing parameters")
        uj = _par.custom_params(pu_, n + (1 if closed_u else 0))
        vi = _par.custom_params(pv_, m + (1 if closed_v else 0))
        used, fell_u, fell_v = "Custom", [], []
    else:
        tu = _unit(np.array([c.derivative(o) for c, o in zip(U_c, own_u)]))
        tv = _unit(np.array([c.derivative(o) for c, o in zip(V_c, own_v)]))
        uj, fell_u = _common(own_u, Q, tu, parameterisation, closed_u,
                             [un[i] for i in u_order], strict)
        vi, fell_v = _common(own_v, np.swapaxes(Q, 0, 1), tv, parameterisation, closed_v,
                             [vn[j] for j in v_order], strict)
        used = parameterisation
    U_r, u_rep, jump_u = _reparameterised(U_c, own_u, uj, closed_u, reparameterisation)
    V_r, v_rep, jump_v = _reparameterised(V_c, own_v, vi, closed_v, reparameterisation)
    prog.update(0.7, "making the curves compatible")
    U_k = cp.make_compatible(U_r, max_poles=MAX_SURFACE_POLES)
    V_k = cp.make_compatible(V_r, max_poles=MAX_SURFACE_POLES)
    pu_c, pv_c = U_k[0].degree, V_k[0].degree
    warnings, fallback = _fallback_warnings(used, fell_u, fell_v, [un[i] for i in u_order],
                                            [vn[j] for j in v_order])
    warnings = _replaced_warning(rational_u + rational_v) + warnings
    du = min(int(degree), n - 1)
    dv = min(int(degree), m - 1)
    faces_u, faces_v = _boundary_keys(dict(boundary_tangents or {}), u_order, v_order, un, vn)
    cons_v = any(f is not None for f in faces_u)      # derivative data across v
    cons_u = any(f is not None for f in faces_v)      # and across u
    for cons, closed_, k, what, other in ((cons_v, closed_v, m, "u", "v"),
                                          (cons_u, closed_u, n, "v", "u")):
        if cons and closed_:
            raise InputError("boundary faces along the %s-curves need open %s-curves (the "
                             "first and last %s-curves are the boundaries they meet)"
                             % (what, other, what))
    if cons_v:
        dv = min(int(degree), m + 1)
    if cons_u:
        du = min(int(degree), n + 1)
    if min(du if cons_u else 2, dv if cons_v else 2) < 2:
        raise InputError("boundary faces need a degree of at least 2 across the curves")
    for d, k, what in ((du, n, "v-curves"), (dv, m, "u-curves")):
        if d < int(degree):
            warnings.append(BuildWarning("the degree across them is %d instead of %d"
                                         % (d, int(degree)), "%d %s" % (k, what)))
    prog.update(0.8, "building the Boolean sum")
    nf = None
    if cons_u or cons_v:
        from nurbs_wb.core.network_fields import network_fields
        nf = network_fields(U_k, V_k, uj, vi, (closed_u, closed_v), faces_u, faces_v,
                            (du, dv), knots, [un[u_order[0]], un[u_order[-1]],
                                              vn[v_order[0]], vn[v_order[-1]]])
        warnings.extend(BuildWarning(text, where) for text, where in nf.warnings)
        bnames = [un[u_order[0]], un[u_order[-1]], vn[v_order[0]], vn[v_order[-1]]]
        for k in range(4):
            if nf.floors[k] > np.radians(1e-6):
                warnings.append(BuildWarning(
                    "the curve or those crossing it leave the face at up to %.3g deg from its "
                    "tangent plane: the surface follows the curves there"
                    % np.degrees(nf.floors[k]), bnames[k]))
    # P_v: the u-curves interpolated across v (poles [v, u] -> [u, v]), with the fields
    # along the first/last u-curve as derivative rows
    rows_u = U_k if not cons_v else cp.make_compatible(U_k + nf.along_u,
                                                        max_poles=MAX_SURFACE_POLES)
    Pu_rows = np.array([c.poles for c in rows_u[:m]])                   # (m, nu, 3)
    fields = np.array([c.poles for c in rows_u[m:]]) if cons_v else None
    dv_, Vs, X = interpolate_across(Pu_rows, vi, dv, knots, closed_v, end_derivatives=fields)
    Pv_part = (1.0, rows_u[0].degree, dv_, rows_u[0].knots, Vs, np.swapaxes(X, 0, 1))
    # P_u: the v-curves interpolated across u (poles [u, v]), likewise
    rows_v = V_k if not cons_u else cp.make_compatible(V_k + nf.along_v,
                                                        max_poles=MAX_SURFACE_POLES)
    Pv_rows = np.array([c.poles for c in rows_v[:n]])                   # (n, nv, 3)
    fields = np.array([c.poles for c in rows_v[n:]]) if cons_u else None
    du_, Us, Y = interpolate_across(Pv_rows, uj, du, knots, closed_u, end_derivatives=fields)
    Pu_part = (1.0, du_, rows_v[0].degree, Us, rows_v[0].knots, Y)
    # T: the crossing points (with the curves' end derivatives and the corner twists where
    # derivative data are taken), tensor product of the same two operators
    Cd = Dd = tw = None
    if cons_u:
        Cd = np.array([[c.derivative(float(a)) for c in U_k] for a in (0, 1)])   # (2, m, 3)
    if cons_v:
        Dd = np.array([[c.derivative(float(b)) for b in (0, 1)] for c in V_k])   # (n, 2, 3)
    if cons_u and cons_v:
        tw = np.array(nf.twists, dtype=float)                           # [a][b] (2, 2, 3)
    _, _, Z1 = interpolate_across(np.swapaxes(Q, 0, 1), uj, du, knots, closed_u,
                                  end_derivatives=Cd)                   # (nup, m, 3)
    Zd = None
    if cons_v:
        Zd = interpolate_across(Dd, uj, du, knots, closed_u, end_derivatives=tw)[2]
        Zd = np.swapaxes(Zd, 0, 1)                                       # (2, nup, 3)
    _, _, Z2 = interpolate_across(np.swapaxes(Z1, 0, 1), vi, dv, knots, closed_v,
                                  end_derivatives=Zd)                    # (nvp, nup, 3)
    T_part = (-1.0, du_, dv_, Us, Vs, np.swapaxes(Z2, 0, 1))
    surface = boolean_sum([Pv_part, Pu_part, T_part])
    warnings += network_spread_warnings(U_k, V_k, Q, surface, (uj, vi), (closed_u, closed_v),
                                        ([un[i] for i in u_order], [vn[j] for j in v_order]),
                                        knots, cons_u or cons_v)
    prog.done("network surface built")
    knot_method = knots if isinstance(knots, str) else "given"
    if closed_u or closed_v:
        knot_method += " (periodic across the closed direction)"
    if u_rep.count(True) or v_rep.count(True):
        if reparameterisation == "linear":
            how = ("C0 in the parameter at their crossings; largest speed ratio %.4g"
                   % max(jump_u, jump_v))
        else:
            how = "C1 quadratic maps: the degree doubles"
        warnings.append(BuildWarning("%d u-curves and %d v-curves were reparameterised to "
                                     "meet at the common parameters (%s)"
                                     % (u_rep.count(True), v_rep.count(True), how),
                                     "crossings"))
    return surface, NetworkSurfaceRecord(
        parameterisation=used, knot_method=knot_method, degree=(du_, dv_),
        curve_degrees=(pu_c, pv_c), parameters_u=uj, parameters_v=vi,
        n_poles=surface.n_poles, closed=(closed_u, closed_v), u_order=list(map(int, u_order)),
        v_order=list(map(int, v_order)), u_reversed=u_flips, v_reversed=v_flips,
        u_reparameterised=u_rep, v_reparameterised=v_rep, speed_jump=max(jump_u, jump_v),
        gaps=gaps, tolerance=tol,
        face_angles=np.full(4, -1.0) if nf is None else np.where(
            nf.floors < 0, -1.0, np.degrees(nf.floors)),
        field_angles=np.full(4, -1.0) if nf is None else np.where(
            nf.angles < 0, -1.0, np.degrees(nf.angles)),
        twist_mismatch=0.0 if nf is None else nf.twist_mismatch, u_curves=U_r, v_curves=V_r,
        warnings=warnings, fallback_segments=fallback)


def network_spread_warnings(u_curves, v_curves, crossings, surface, params, closed, labels,
                            knots, faces):
    """The pole-spread check (docs/methods.md#decision-pole-spread) of a network surface:
    ``[BuildWarning]``, empty unless its poles spread more than ``POLE_SPREAD_LIMIT`` times
    the (sorted, compatible) curves' poles.  ``crossings`` ``(m, n, 3)``: u-curve ``i``
    meets v-curve ``j`` at ``[i, j]``; ``params``: ``(u, v)`` crossing parameters (along the
    u-curves, along the v-curves); ``closed``, ``labels``: ``(u, v)``; ``faces``: boundary
    faces were given."""
    data = np.concatenate([c.poles for c in list(u_curves) + list(v_curves)])
    uj, vi = params
    drop = "build without the boundary faces"
    return across_spread_warnings(
        data, surface.poles,
        [Across(vi, item_gaps(crossings, 0, closed[1]), "u-curves", labels[0], closed[1]),
         Across(uj, item_gaps(crossings, 1, closed[0]), "v-curves", labels[1], closed[0])],
        ("curves' poles", "surface"), knots=knots if isinstance(knots, str) else None,
        edge_fix=drop if faces else None,
        derivative_cause="the cross derivatives fitted to the boundary faces pull the poles "
        "out: %s, or use faces whose tangent planes follow the curves" % drop
        if faces else None)


def network_deviation(surface, record, samples=64):
    """Largest distance of each network curve (``record.u_curves``/``v_curves``: sorted,
    on the common parameters) from the surface's iso-curve at its parameter, evaluated by
    the core -> ``(du (m,), dv (n,))``.  Point by point on the common parameter, so this
    also checks the reparameterisation; the FreeCAD check projects with OCC instead."""
    u_curves, v_curves = record.u_curves, record.v_curves
    w = np.linspace(0.0, 1.0, samples)
    du = [np.abs(surface.evaluate(w, np.full(samples, v)) - c.evaluate(w)).max()
          for c, v in zip(u_curves, record.parameters_v)]
    dv = [np.abs(surface.evaluate(np.full(samples, u), w) - c.evaluate(w)).max()
          for c, u in zip(v_curves, record.parameters_u)]
    return np.array(du), np.array(dv)


def split_families(curves, tolerance=None, names=None, progress=None):
    """Split network curves given in one list into u- and v-curves -> ``(u indices, v
    indices)``: two curves that meet (within ``tolerance``, default :data:`TOLERANCE` of
    the size) belong to different directions, so the curves are 2-coloured along their
    meetings (the first curve is a u-curve).  Refuses curves that meet nothing, and two
    curves of one direction that meet, naming them."""
    from collections import deque
    prog = as_progress(progress)
    n = len(curves)
    names = names or ["curve %d" % (k + 1) for k in range(n)]   # counted from 1
    if n < 4:
        raise InputError("a network needs at least 4 curves (2 in each direction), got %d" % n)
    size = float(column_ranges(np.vstack([c.poles for c in curves])).max())
    tol = TOLERANCE * size if tolerance is None else float(tolerance)
    closed = [is_closed(c, max(tol, 1e-12 * size)) for c in curves]
    meets = [[] for _ in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            found = closest_points(curves[i], curves[j], (closed[i], closed[j]))
            if found and found[0].gap <= tol:
                meets[i].append(j)
                meets[j].append(i)
        prog.update((i + 1) / n, "sorting the curves into two directions")
    for k in range(n):
        if not meets[k]:
            raise InputError("%s meets no other curve (tolerance %.3g): every curve must cross "
                             "the curves of the other direction" % (names[k], tol))
    side = [None] * n
    for start in range(n):
        if side[start] is not None:
            continue
        side[start] = 0
        queue = deque([start])
        while queue:
            a = queue.popleft()
            for b in meets[a]:
                if side[b] is None:
                    side[b] = 1 - side[a]
                    queue.append(b)
                elif side[b] == side[a]:
                    raise InputError("%s and %s meet, but they would both run in one direction "
                                     "(three curves meeting each other); select the u- and "
                                     "v-curves separately" % (names[a], names[b]))
    return [k for k in range(n) if side[k] == 0], [k for k in range(n) if side[k] == 1]
