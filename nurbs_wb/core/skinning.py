"""Section surfaces (skinning): a surface through an ordered set of section curves.

docs/methods.md#surface-sections.  The sections are made compatible (one degree and knot
vector, :mod:`nurbs_wb.core.compatibility`, no approximation); the surface's poles are
then the interpolants *across* the sections of each column of section poles (Piegl &
Tiller §10.3 with the thesis's curve interpolation): parameters by any of the core's
parameterisations averaged over the pole columns (as (2.47)), any knot rule, and either
constrained interpolation (thesis (2.6)-(2.8)) with end derivatives from the chosen
magnitude method or from given start/end tangent directions, unconstrained interpolation
(2.1)-(2.5), periodic interpolation (closed across the sections) or degree 1 (ruled).

Row ``k`` of the result is section ``k`` exactly: the surface at ``u = s_k`` is the
section's own B-spline (``S(s_k, v) = C_k(v)``), so each section lies on it to round-off.
Directions: ``u`` runs across the sections, ``v`` along them.

>>> from nurbs_wb.core.conics import circle_curve
>>> rings = [circle_curve((0, 0, z), r) for z, r in ((0, 2), (1, 1.5), (2, 2.2))]
>>> surface, record = skin_sections(rings)
>>> record.degree, record.n_poles
(3, (5, 9))
"""
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from nurbs_wb.core import compatibility as cp
from nurbs_wb.core.banded import data_size
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.core.intersections import closest_parameter, is_closed
from nurbs_wb.core.pole_spread import Across, across_spread_warnings, item_gaps
from nurbs_wb.core.progress import as_progress
from nurbs_wb.core.records import BuildWarning, FallbackWarning, as_warnings
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import InputError, NurbsError

#: how closed sections are lined up (docs/methods.md#decision-section-seams)
SEAM_MODES = ("nearest", "none")
#: largest number of sections and of poles per section accepted
MAX_SECTIONS, MAX_SECTION_POLES = 2000, 20000
#: largest number of poles of a surface built through curves (memory bound)
MAX_SURFACE_POLES = 4_000_000


@dataclass
class SectionSurfaceRecord:
    """How a section surface was built."""
    parameterisation: str
    magnitudes: Optional[str]           # None: unconstrained, periodic or ruled
    knot_method: str                    # natural | averaged | uniform | given | periodic | ruled
    degree: int                         # across the sections
    section_degree: int
    closed: bool                        # periodic across the sections
    ruled: bool
    rational: bool
    parameters: np.ndarray              # across the sections (N, or N + 1 when closed)
    knots_u: np.ndarray
    knots_v: np.ndarray
    n_poles: tuple                      # (across, along)
    closed_sections: bool = False       # every section is a closed curve
    seam_parameters: list = field(default_factory=list)   # where each closed section was cut
    reversed_sections: list = field(default_factory=list)
    cross_derivatives: Optional[str] = None   # "estimated" | "start" | "end" | "start+end"
    sections: list = field(default_factory=list)   # the compatible sections on [0, 1]
    warnings: List[BuildWarning] = field(default_factory=list)
    #: 0-based segments across (k: between sections k and k + 1) where some pole column took
    #: the fallback magnitudes (strict=False, docs/methods.md#decision-w-fallback)
    fallback_segments: list = field(default_factory=list)


# -- input checks ----------------------------------------------------------------------
def _check_sections(sections, closed):
    if not isinstance(sections, (list, tuple)) or not all(
            isinstance(c, BSplineCurve) for c in sections):
        raise InputError("sections must be a list of B-spline curves")
    need = 3 if closed else 2
    if len(sections) < need:
        raise InputError("a %ssection surface needs at least %d sections, got %d"
                         % ("closed " if closed else "", need, len(sections)))
    if len(sections) > MAX_SECTIONS:
        raise InputError("%d sections is more than the limit %d" % (len(sections), MAX_SECTIONS))
    for k, c in enumerate(sections):
        if c.n_poles > MAX_SECTION_POLES:
            raise InputError("section %d has %d poles, more than the limit %d"
                             % (k, c.n_poles, MAX_SECTION_POLES))
    return list(sections)


def section_size(sections):
    """The size of a set of sections (largest extent of all their poles)."""
    P = np.vstack([c.poles for c in sections])
    return float(column_ranges(P).max())


# -- closed sections: orientation and seams ---------------------------------------------
def _area_vector(curve):
    P = curve.sample(200)
    return 0.5 * np.cross(P[:-1] - P[0], P[1:] - P[0]).sum(axis=0)


def corner_parameters(curve, angle=1e-6):
    """Parameters where a clamped closed curve turns sharply (tangent jump above
    ``angle`` radians): its corners and the seam
    (:func:`~nurbs_wb.core.compatibility.tangent_breaks`)."""
    return cp.tangent_breaks(curve, angle, seam=True)


def _shape(curve):
    """Points of a closed section relative to its centroid, in units of its size."""
    P = curve.sample(64)[:-1]
    c = P.mean(axis=0)
    return c, max(column_ranges(P).max(), 1e-300)


def seam_parameter(curve, target):
    """Where to cut closed ``curve`` to start near ``target`` (a point of the previous
    section): at the corner nearest to it if the curve has corners, else at its nearest
    point, both measured relative to the sections' centroids and sizes."""
    c, size = _shape(curve)
    corners = corner_parameters(curve)
    if corners:
        pts = (curve.evaluate(np.array(corners)) - c) / size
        return corners[int(np.argmin(np.linalg.norm(pts - target, axis=1)))]
    # nearest point to the target placed on this section's scale
    u, _ = closest_parameter(curve, c + target * size, closed=True)
    return u


def aligned_sections(sections, seam="nearest"):
    """Closed sections turned the same way round and cut near the previous one's start.

    ``seam="nearest"``: section ``k`` is reversed if its area vector points against
    section ``k-1``'s, then cut at its corner (or, without corners, its point) nearest to
    section ``k-1``'s start, positions taken relative to each section's centroid and size
    (docs/methods.md#decision-section-seams); ``"none"``: kept as given.  Returns
    ``(sections, seam parameters (None where uncut), reversed flags)``.  Open sections are
    returned unchanged.
    """
    if seam not in SEAM_MODES:
        raise InputError("unknown seam mode %r; valid: %s" % (seam, ", ".join(SEAM_MODES)))
    tol = 1e-9 * max(section_size(sections), 1e-300)
    closed = [is_closed(c, tol) for c in sections]
    if seam == "none" or not all(closed):
        return list(sections), [None] * len(sections), [False] * len(sections)
    out, seams, flips = [cp.clamped(sections[0])], [None], [False]
    for c in sections[1:]:
        c = cp.clamped(c)
        prev = out[-1]
        flip = bool(_area_vector(c) @ _area_vector(prev) < 0)
        if flip:
            c = c.reversed()
        pc, psize = _shape(prev)
        target = (prev.evaluate(prev.domain[0]) - pc) / psize
        u0 = seam_parameter(c, target)
        a, b = c.domain
        cut = min(u0 - a, b - u0) > 1e-12 * (b - a)
        out.append(cp.seam_rotated(c, u0) if cut else c)
        seams.append(u0 if cut else None)
        flips.append(flip)
    return out, seams, flips


# -- parameters across the sections -------------------------------------------------------
def _good_columns(P, closed):
    """Pole columns whose consecutive points are all distinct (usable for parameters)."""
    D = np.diff(np.concatenate([P, P[:, :1]], axis=1) if closed else P, axis=1)
    c = np.linalg.norm(D, axis=2)
    scale = np.abs(P).max()
    return np.all(c > 1e-12 * scale, axis=1)


def across_parameters(P, parameterisation, closed=False, tangent_method="circle",
                      strict=True):
    """Parameters across the sections from the pole columns ``P`` (B, N, 3): each column
    parameterised by ``parameterisation``, then the mean (as (2.47)) -> ``(s, warnings)``.
    ``strict=False``: a W method's undefined segments take the fallback
    (docs/methods.md#decision-w-fallback).

    Columns with coincident consecutive poles (e.g. sections sharing an apex) are left
    out; if every column has one, the sections themselves coincide somewhere.
    """
    from nurbs_wb.core import methods
    from nurbs_wb.core.parameterisation import parameterise
    from nurbs_wb.core.surface_interpolate import stack_params
    from nurbs_wb.core.tangents import estimate_tangents
    good = _good_columns(P, closed)
    if not good.any():
        D = np.linalg.norm(np.diff(P, axis=1), axis=2).max(axis=0)
        k = int(np.argmin(D))
        raise InputError("sections %d and %d coincide; remove one of them" % (k, k + 1))
    Q = P[good]
    if not closed:
        params, _, _, warnings = stack_params(Q, parameterisation, tangent_method, "column",
                                              strict=strict)
    else:
        T = (estimate_tangents(Q, tangent_method=tangent_method, closed=True)
             if methods.get("param", parameterisation).needs_tangents else None)
        res = parameterise(Q, parameterisation=parameterisation, tangents=T, closed=True,
                           strict=strict, label="column")
        params, warnings = res.parameters, list(res.warnings)
    s = np.mean(params, axis=0)
    return (s - s[0]) / (s[-1] - s[0]), warnings


# -- interpolation across -------------------------------------------------------------------
def interpolate_across(P, s, degree, knots="natural", closed=False, ruled=False,
                       end_derivatives=None):
    """Poles across: the interpolants of the columns of ``P`` ``(N, ...)`` (row ``k`` at
    parameter ``s_k``) -> ``(degree, flat knots, poles (n, ...))``, clamped.

    Linear in ``P``: ruled (degree 1), periodic (``closed``; ``s`` has ``N + 1`` values),
    unconstrained (2.1)-(2.5), or constrained (2.6)-(2.8) with ``end_derivatives``
    ``(2, ...)`` (the derivative rows).
    """
    from nurbs_wb.core.interpolate import assemble_rhs, curve_system, periodic_system
    P = np.asarray(P, dtype=float)
    N, tail = P.shape[0], P.shape[1:]
    flat = P.reshape(N, -1)
    if ruled:
        rows = np.vstack([flat, flat[:1]]) if closed else flat
        U = np.concatenate([[s[0]], s, [s[-1]]])
        return 1, U, rows.reshape((-1,) + tail)
    if closed:
        system, U = periodic_system(s, degree=degree)
        X = system.solve(flat)
        X = np.vstack([X, X[:degree]])
        U, X = cp.periodic_segment_rows(degree, U, X, s[0], s[-1])
        return degree, U, X.reshape((-1,) + tail)
    if end_derivatives is None:
        system, U = curve_system(s, degree=degree, knots=knots, constrained=False,
                                 what="interpolation system across the sections")
        return degree, U, system.solve(flat).reshape((-1,) + tail)
    system, U = curve_system(s, degree=degree, knots=knots, constrained=True,
                             what="interpolation system across the sections")
    D = np.asarray(end_derivatives, dtype=float).reshape(2, -1)
    # checked against the sections' size (large end derivatives must not hide a miss)
    return degree, U, system.solve(assemble_rhs(flat, D), size=data_size(flat)).reshape(
        (-1,) + tail)


def _degree_across(degree, N, closed, ruled, constrained, warnings):
    if ruled:
        return 1
    p = int(degree)
    if p < 1:
        raise InputError("the degree across the sections must be at least 1 (got %s)" % degree)
    most = N - 1 if (closed or not constrained) else p
    if constrained and not closed and p < 2:
        raise InputError("constrained interpolation across the sections needs degree >= 2")
    if p > most:
        warnings.append(BuildWarning("%d sections: the degree across them is %d instead of %d"
                                     % (N, most, p), "across the sections"))
        p = most
    return p


def _sites(curve):
    """Greville abscissae of a section's space and the points and unit tangents there."""
    g = cp.greville(curve.degree, curve.knots)
    d = curve.derivatives(g, 1)
    t = d[:, 1]
    n = np.linalg.norm(t, axis=1)
    t = np.where(n[:, None] > 0, t / np.where(n > 0, n, 1.0)[:, None], 0.0)
    return g, d[:, 0], t


def _given_directions(func, curve, neighbour, what):
    """Unit cross directions from ``func(points, tangents)`` at a section's sites, each
    turned to point from ``curve`` towards ``neighbour`` (the next section inwards)."""
    g, pts, tan = _sites(curve)
    try:
        T = np.asarray(func(pts, tan), dtype=float)
    except NurbsError as exc:
        raise type(exc)("%s tangents: %s" % (what, exc)) from exc
    if T.shape != pts.shape or not np.all(np.isfinite(T)):
        raise InputError("%s tangents: need one finite direction per point, shape %r, got %r"
                         % (what, pts.shape, T.shape))
    n = np.linalg.norm(T, axis=1)
    if np.any(n <= 1e-300):
        raise InputError("%s tangents: a direction is zero" % what)
    T = T / n[:, None]
    ahead = neighbour.evaluate(g) - pts
    return g, np.where(np.einsum("ij,ij->i", T, ahead)[:, None] < 0, -T, T)


def _end_derivatives(P, s, degree, knots, magnitudes, parameterisation, tangent_method,
                     sections, start_tangents, end_tangents, warnings, strict=True):
    """Derivative rows ``(2, n, 3)`` of the constrained interpolation across: for each pole
    column, unit end tangents (estimated from the column, or the given directions at the
    section's Greville sites) times the magnitudes of ``magnitudes``."""
    from nurbs_wb.core.banded import BandedSystem
    from nurbs_wb.core.basis import collocation_rows
    from nurbs_wb.core.surface_interpolate import stack_end_derivatives
    from nurbs_wb.core.tangents import estimate_tangents_with_warnings
    cols = np.ascontiguousarray(np.swapaxes(P, 0, 1))               # (n, N, 3)
    good = _good_columns(cols, False)
    D = np.zeros((cols.shape[0], 2, 3))
    T, t_warn = estimate_tangents_with_warnings(cols[good], tangent_method=tangent_method,
                                                label="column")
    T = np.array(T)
    given = {}
    for end, func, sec, nb in ((0, start_tangents, sections[0], sections[1]),
                               (1, end_tangents, sections[-1], sections[-2])):
        if func is not None:
            g, dirs = _given_directions(func, sec, nb, "start" if end == 0 else "end")
            given[end] = g
            T[:, -end] = dirs[good] if end == 0 else -dirs[good]
    if good.any():
        Dg, rec = stack_end_derivatives(cols[good], s, degree, knots, magnitudes=magnitudes,
                                        parameterisation=parameterisation,
                                        tangent_method=tangent_method, what="column",
                                        tangents=(T, t_warn), strict=strict)
        D[good] = Dg
        warnings.extend(rec.warnings)
    if not good.all():
        warnings.append(BuildWarning("%d pole columns have coincident poles on consecutive "
                                     "sections; their end derivatives are the end chords"
                                     % int((~good).sum()), "across the sections"))
        ds = s[[1, -1]] - s[[0, -2]]
        bad = cols[~good]
        D[~good, 0] = (bad[:, 1] - bad[:, 0]) / ds[0]
        D[~good, 1] = (bad[:, -1] - bad[:, -2]) / ds[1]
    for end, g in given.items():
        # the derivative values belong to the sites: their spline through them (v direction)
        sec = sections[-end]
        first, coeffs = collocation_rows(sec.degree, sec.knots, g)
        D[:, end] = BandedSystem(first, coeffs, "cross-derivative system").solve(D[:, end])
    return np.swapaxes(D, 0, 1)


def _fallback_across(warnings, method, n_sections):
    """The pole columns' fallback warnings (one per column) as one warning naming the
    segments across the sections -> ``(warnings, 0-based segments)``."""
    from nurbs_wb.core.parameterisation import FALLBACK_METHOD
    fell = [w for w in warnings if isinstance(w, FallbackWarning)]
    if not fell:
        return warnings, []
    segments = sorted({k for w in fell for k in w.segments})
    columns = len({(w.where, w.curve) for w in fell})
    names = ", ".join("%d-%d" % (k + 1, k + 2) for k in segments)
    keep = [w for w in warnings if not isinstance(w, FallbackWarning)]
    return keep + [FallbackWarning(
        "%s is undefined between sections %s (%d pole column%s: a tangent turns too far from "
        "its chord there); the %s magnitudes were used there instead "
        "(docs/methods.md#decision-w-fallback)" % (method, names, columns,
                                                   "" if columns == 1 else "s",
                                                   FALLBACK_METHOD),
        "across the sections", segments, None, "across")], segments


def _common_weights(sections):
    """The sections' weights scaled to a common row if they agree (else None)."""
    W = np.array([c.weights if c.weights is not None else np.ones(c.n_poles) for c in sections])
    W = W / W.max(axis=1, keepdims=True)
    return W[0] if np.allclose(W, W[0], rtol=1e-12, atol=0) else None, W


def skin_sections(sections, *, parameterisation="W1", magnitudes="FO", knots="natural",
                  degree=3, constrained=True, closed=False, ruled=False, seam="nearest",
                  start_tangents=None, end_tangents=None, parameters=None,
                  tangent_method="circle", strict=True, progress=None):
    """Surface through ``sections`` (list of :class:`BSplineCurve`, in order) ->
    ``(BSplineSurface, SectionSurfaceRecord)``.

    ``parameterisation``, ``magnitudes``, ``knots``, ``degree``: across the sections, as
    for curves (:func:`nurbs_wb.core.interpolate.interpolate_curve`); ``parameters``:
    explicit values across (``N``, or ``N + 1`` when ``closed``).  ``constrained=False``:
    no end derivatives.  ``closed``: periodic across the sections (the last joins the
    first).  ``ruled``: degree 1 across.  ``seam``: how closed sections are lined up
    (:func:`aligned_sections`).  ``start_tangents`` / ``end_tangents``:
    ``f(points (M, 3), tangents (M, 3)) -> (M, 3)`` cross directions at points of the
    first / last section (e.g. tangent to a neighbouring face; either sign: each is turned
    to point into the surface); their magnitudes come from ``magnitudes``.  Rational sections whose weights differ (arcs of different angles) are
    interpolated in homogeneous coordinates without end derivatives (a warning says so).
    ``strict=False``: where a W method is undefined on some pole column's segment the W0RP
    fallback is used there (docs/methods.md#decision-w-fallback), one warning naming the
    segments across, ``record.fallback_segments``.
    """
    from nurbs_wb.core import knots as _knots
    from nurbs_wb.core import magnitudes as _mag
    from nurbs_wb.core import parameterisation as _par
    prog = as_progress(progress)
    _par.check_method(parameterisation)
    _mag.check_method(magnitudes)
    if isinstance(knots, str):
        _knots.check_method(knots)
    sections = _check_sections(sections, closed)
    warnings = []
    sections, seams, flips = aligned_sections(sections, seam)
    prog.update(0.1, "lining up the sections")
    comp = cp.make_compatible(sections, progress=prog.span(0.1, 0.6),
                              max_poles=MAX_SURFACE_POLES // 3)
    N = len(comp)
    q, V = comp[0].degree, comp[0].knots
    weights, W = _common_weights(comp)
    rational = any(c.is_rational for c in comp)
    homogeneous = rational and weights is None
    if homogeneous:
        P = np.array([cp.homogeneous(c) for c in comp])             # (N, n, 4)
    else:
        P = np.array([c.poles for c in comp])                        # (N, n, 3)
    if ruled or closed:
        constrained = False
    if homogeneous and constrained:
        warnings.append(BuildWarning("the sections' weights differ, so their homogeneous poles "
                                     "are interpolated across without end derivatives "
                                     "(magnitudes not used)", "across the sections"))
        constrained = False
    if not constrained and (start_tangents is not None or end_tangents is not None):
        raise InputError("start/end tangents need constrained interpolation across the "
                         "sections (not closed, not ruled, equal section weights)")
    p = _degree_across(degree, N, closed, ruled, constrained, warnings)
    cols = np.ascontiguousarray(np.swapaxes(P[..., :3] if not homogeneous else
                                            P[..., :3] / P[..., 3:], 0, 1))
    if parameters is not None:
        s = _par.custom_params(parameters, N + (1 if closed else 0))
        used = "Custom"
    else:
        s, w = across_parameters(cols, parameterisation, closed, tangent_method, strict)
        warnings += w
        used = parameterisation
    prog.update(0.7, "interpolating across the sections")
    D = None
    if constrained:
        D = _end_derivatives(P, s, p, knots, magnitudes, used if used != "Custom" else "CL",
                             tangent_method, comp, start_tangents, end_tangents, warnings,
                             strict)
    warnings, fallback = _fallback_across(warnings, used, N)
    p, U, X = interpolate_across(P, s, p, knots, closed, ruled, D)
    if homogeneous:
        Wt = X[..., 3]
        if np.any(Wt <= 0):
            raise InputError("interpolating the weights across the sections gives a "
                             "non-positive weight (%.3g); use fewer or more similar sections, "
                             "or a ruled surface" % Wt.min())
        surface = BSplineSurface(p, q, U, V, X[..., :3] / Wt[..., None], Wt)
    else:
        wt = None if weights is None else np.broadcast_to(weights, X.shape[:2]).copy()
        surface = BSplineSurface(p, q, U, V, X, wt)
    warnings += section_spread_warnings(comp, surface, s, closed, constrained, knots,
                                        start_tangents, end_tangents)
    prog.done("section surface built")
    ends = [name for name, f in (("start", start_tangents), ("end", end_tangents)) if f]
    knot_method = ("ruled" if ruled else "periodic" if closed else
                   knots if isinstance(knots, str) else "given")
    return surface, SectionSurfaceRecord(
        parameterisation=used, magnitudes=magnitudes if constrained else None,
        knot_method=knot_method, degree=p, section_degree=q, closed=closed, ruled=ruled,
        rational=rational, parameters=s, knots_u=U, knots_v=V, n_poles=X.shape[:2],
        closed_sections=all(is_closed(c, 1e-9 * section_size(comp)) for c in comp),
        seam_parameters=seams,
        reversed_sections=flips,
        cross_derivatives=("+".join(ends) if ends else "estimated") if constrained else None,
        fallback_segments=fallback,
        sections=comp, warnings=as_warnings(warnings))


def section_spread_warnings(sections, surface, s, closed, constrained, knots,
                            start_tangents=None, end_tangents=None):
    """The pole-spread check (docs/methods.md#decision-pole-spread) of a surface skinned
    across the compatible ``sections`` at ``s``: ``[BuildWarning]``, empty unless its poles
    spread more than ``POLE_SPREAD_LIMIT`` times the sections' poles."""
    P = np.array([c.poles for c in sections])                          # (N, n, 3)
    faces = start_tangents is not None or end_tangents is not None
    off = "interpolate across the sections without end derivatives (Constrained off)"
    return across_spread_warnings(
        P, surface.poles, [Across(s, item_gaps(P, 0, closed), "sections", closed=closed)],
        ("sections' poles", "surface"), knots=knots if isinstance(knots, str) else None,
        edge_fix=off if constrained else None,
        derivative_cause="the end derivatives across the sections (their %s) pull the "
        "poles out: %s, or %s" % (
            "directions from the start/end faces and magnitudes" if faces else "magnitudes",
            "drop the start/end faces" if faces else "choose other Magnitudes", off)
        if constrained else None)


def section_deviation(surface, record, samples=64):
    """Largest distance between each section (``record.sections``) and the surface row at
    its parameter, point by point (the core's own check; the FreeCAD check projects with
    OCC) -> array (N,)."""
    v = np.linspace(0.0, 1.0, samples)
    return np.array([np.abs(surface.evaluate(np.full(samples, record.parameters[k]), v)
                            - c.evaluate(v)).max() for k, c in enumerate(record.sections)])
