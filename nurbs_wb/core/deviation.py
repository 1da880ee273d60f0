"""How far apart two interpolants of the same data are: the measurement of the OCC
cross-check (docs/methods.md#decision-crosscheck-measure).

Both curves (surfaces) pass through the same data points ``Q_k`` at known parameters,
``s_k`` on the first and ``t_k`` on the second.  That correspondence gives every sample a
starting foot point on the other geometry (the data parameters mapped piecewise
linearly), from which a few vectorised Newton (Gauss-Newton) steps find the foot point:
no nearest-neighbour search and no point-by-point calls.

* :func:`curve_deviation` samples each knot span of both curves at ``samples_per_span``
  interior parameters (at most ``max_samples`` in all, at least 3 per span: a count
  linear in the data), projects them onto the other curve (a symmetric, discrete
  Hausdorff distance) and refines the maximum of every span by a parabola through the
  three samples around it.  With ``equal_parameters=True`` (two curves on the same knots
  and parameters, the "same-system" construction) it measures ``|C1(u) - C2(u)|`` at equal
  parameters instead: the distance of the difference curve, an upper bound of the distance
  between the curves, refined the same way.
* :func:`surface_deviation` samples the sub-patches of the first surface on at most
  ``max_per_direction`` parameters per direction, projects them onto the second, and
  refines the largest ``refine`` of them by shrinking local grids (the samples are
  projected from their corresponding parameters, the refined ones also from the eight
  neighbouring data intervals: the nearest foot point counts).

Evaluation of large sample sets: :func:`curve_evaluator` (de Boor's algorithm in compiled
code, ``scipy.interpolate.BSpline``; the same values as
:meth:`~nurbs_wb.core.bspline.BSplineCurve.derivatives` to round-off, which stays the
evaluation of the builds).
"""
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import BSpline

from nurbs_wb.core.basis import basis_values_and_slopes

#: Newton steps of a foot-point projection (the starting points are within a span)
NEWTON_STEPS = 8


@dataclass
class DeviationMeasureRecord:
    """Distance between two interpolants of the same data.

    ``max`` over both directions, ``mean`` over the samples of the first geometry,
    ``per_span`` (curves: max on each knot span of the first curve), ``samples`` (sample
    points used, refinements included) and ``method`` (``"projection"`` or
    ``"equal parameters"``)."""
    max: float
    mean: float
    samples: int
    method: str
    per_span: np.ndarray = field(default_factory=lambda: np.zeros(0))


# -- curves ---------------------------------------------------------------------------------

def curve_evaluator(curve):
    """``f(u, k)``: the k-th derivative (``k = 0``: the points) of ``curve`` at ``u`` (1-D),
    ``(len(u), 3)``; compiled de Boor for non-rational curves, else the curve's own
    :meth:`derivatives`."""
    a, b = curve.domain
    if getattr(curve, "weights", None) is None:
        spline = BSpline(np.asarray(curve.knots, float), np.asarray(curve.poles, float),
                         int(curve.degree), extrapolate=False)

        def f(u, k=0):
            u = np.clip(np.asarray(u, float), a, b)
            if k > curve.degree:
                return np.zeros((u.size, 3))
            return spline(u, k)
        return f

    def g(u, k=0):
        u = np.clip(np.asarray(u, float), a, b)
        return curve.derivatives(u, k)[:, k, :]
    return g


def project_to_curve(evaluator, domain, points, t):
    """Foot parameters and distances of ``points`` on a curve, by Newton steps from ``t``
    (a step that does not bring a point closer is not taken)."""
    a, b = domain
    t = np.clip(np.asarray(t, float), a, b)
    r = evaluator(t) - points
    dist = np.einsum("ij,ij->i", r, r)
    for _ in range(NEWTON_STEPS):
        d1, d2 = evaluator(t, 1), evaluator(t, 2)
        f = np.einsum("ij,ij->i", d1, r)
        fp = np.einsum("ij,ij->i", d2, r) + np.einsum("ij,ij->i", d1, d1)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(fp > 0, f / fp, 0.0)
        tn = np.clip(t - step, a, b)
        rn = evaluator(tn) - points
        dn = np.einsum("ij,ij->i", rn, rn)
        better = dn < dist
        if not better.any():
            break
        t = np.where(better, tn, t)
        r = np.where(better[:, None], rn, r)
        dist = np.where(better, dn, dist)
        if np.max(np.abs(step[better])) <= 1e-15 * max(b - a, 1.0):
            break
    return t, np.sqrt(dist)


def _span_samples(brk, m):
    """``(n_spans, m)`` interior parameters of each span (the span ends are data points)."""
    local = (np.arange(m) + 0.5) / m
    return brk[:-1, None] + local[None, :] * np.diff(brk)[:, None]


def _refined_maxima(u, d, distance_at):
    """Per span (rows of ``u``/``d``): the sampled maximum, refined by the vertex of the
    parabola through the three samples around it (``distance_at(u)`` measures more)."""
    n, m = d.shape
    j = np.clip(np.argmax(d, axis=1), 1, m - 2)
    rows = np.arange(n)
    y0, y1, y2 = d[rows, j - 1], d[rows, j], d[rows, j + 1]
    curv = y0 - 2 * y1 + y2
    with np.errstate(divide="ignore", invalid="ignore"):
        x = np.where(curv < 0, 0.5 * (y0 - y2) / curv, 0.0)
    x = np.clip(x, -1.0, 1.0)
    h = u[rows, j + 1] - u[rows, j]
    ustar = u[rows, j] + x * h
    best = d.max(axis=1)
    refine = curv < 0
    if refine.any():
        best[refine] = np.maximum(best[refine], distance_at(ustar[refine]))
    return best


def _samples_per_span(n_spans, samples_per_span, max_samples):
    return int(max(3, min(int(samples_per_span), int(max_samples) // max(1, n_spans))))


def _one_way(c1, e1, s1, c2, e2, s2, samples_per_span, max_samples):
    """Distances of samples of ``c1`` to ``c2``: ``(per-span maxima, mean, count)``."""
    brk = c1.span_parameters()
    m = _samples_per_span(len(brk) - 1, samples_per_span, max_samples)
    u = _span_samples(brk, m)

    def distance_at(uu):
        P = e1(uu.ravel())
        return project_to_curve(e2, c2.domain, P, np.interp(uu.ravel(), s1, s2))[1]
    d = distance_at(u).reshape(u.shape)
    return _refined_maxima(u, d, distance_at), float(d.mean()), u.size + len(brk) - 1


def curve_deviation(c1, s1, c2, s2, *, samples_per_span=8, max_samples=2 ** 18,
                    equal_parameters=False):
    """:class:`DeviationMeasureRecord` of two curves through the same data points (at
    parameters ``s1`` on ``c1``, ``s2`` on ``c2``, increasing); see the module docstring."""
    s1, s2 = np.asarray(s1, float), np.asarray(s2, float)
    e1, e2 = curve_evaluator(c1), curve_evaluator(c2)
    if equal_parameters:
        brk = c1.span_parameters()
        m = _samples_per_span(len(brk) - 1, samples_per_span, max_samples)
        u = _span_samples(brk, m)

        def gap(uu):
            uu = uu.ravel()
            return np.linalg.norm(e1(uu) - e2(uu), axis=1)
        d = gap(u).reshape(u.shape)
        per_span = _refined_maxima(u, d, gap)
        return DeviationMeasureRecord(float(per_span.max()), float(d.mean()),
                                      u.size + len(brk) - 1, "equal parameters", per_span)
    per_span, mean, n1 = _one_way(c1, e1, s1, c2, e2, s2, samples_per_span, max_samples)
    back, _, n2 = _one_way(c2, e2, s2, c1, e1, s1, samples_per_span, max_samples)
    return DeviationMeasureRecord(float(max(per_span.max(), back.max())), mean, n1 + n2,
                                  "projection", per_span)


# -- surfaces -------------------------------------------------------------------------------

def _thinned(values, limit):
    if len(values) > limit:
        values = values[np.unique(np.linspace(0, len(values) - 1, limit).round().astype(int))]
    return values


def _cell_samples(p, per_cell, limit):
    """Interior sample parameters of every data interval of ``p``, thinned to ``limit``."""
    local = (np.arange(per_cell) + 0.5) / per_cell
    u = (p[:-1, None] + local[None, :] * np.diff(p)[:, None]).ravel()
    return _thinned(u, limit)


def surface_evaluator(surface):
    """``f(u, v) -> (S, S_u, S_v)``, each ``(N, 3)``, at the pairs ``(u, v)`` (1-D arrays):
    the lean basis values and slopes of each direction
    (:func:`~nurbs_wb.core.basis.basis_values_and_slopes`) contracted with the poles, for
    non-rational surfaces; else the surface's own :meth:`derivatives`."""
    (u0, u1), (v0, v1) = surface.domain
    if getattr(surface, "weights", None) is not None:
        def g(u, v):
            d = surface.derivatives(np.clip(u, u0, u1), np.clip(v, v0, v1), 1)
            return d[:, 0, 0], d[:, 1, 0], d[:, 0, 1]
        return g
    p, q = surface.degree_u, surface.degree_v
    Ku, Kv = np.asarray(surface.knots_u, float), np.asarray(surface.knots_v, float)
    P = np.asarray(surface.poles, float)

    flat, nv = P.reshape(-1, 3), P.shape[1]

    def f(u, v):
        u, v = np.clip(np.ravel(u), u0, u1), np.clip(np.ravel(v), v0, v1)
        fu, Nu, dNu = basis_values_and_slopes(p, Ku, u)
        fv, Nv, dNv = basis_values_and_slopes(q, Kv, v)
        base = fu * nv + fv
        S, Su, Sv = (np.zeros((u.size, 3)) for _ in range(3))
        for i in range(p + 1):
            for j in range(q + 1):
                Pij = flat[base + (i * nv + j)]
                S += (Nu[i] * Nv[j])[:, None] * Pij
                Su += (dNu[i] * Nv[j])[:, None] * Pij
                Sv += (Nu[i] * dNv[j])[:, None] * Pij
        return S, Su, Sv
    return f


def project_to_surface(jet, domain, points, u, v):
    """Foot parameters ``(u, v)`` and distances of ``points`` on a surface (``jet``: a
    :func:`surface_evaluator`) by Gauss-Newton steps from ``(u, v)`` (steps halved until
    they bring the point closer, along the boundary where they would leave the domain)."""
    (u0, u1), (v0, v1) = domain
    u = np.clip(np.array(u, float), u0, u1)
    v = np.clip(np.array(v, float), v0, v1)
    S, Su, Sv = jet(u, v)
    r = S - points
    dist = np.einsum("ij,ij->i", r, r)
    active = np.ones(u.shape, bool)
    eps_u, eps_v = 1e-13 * max(u1 - u0, 1e-300), 1e-13 * max(v1 - v0, 1e-300)
    for _ in range(NEWTON_STEPS):
        i = np.nonzero(active)[0]
        if not i.size:
            break
        du, dv = _gauss_newton_step(Su[i], Sv[i], r[i], u[i], v[i], (u0, u1), (v0, v1))
        tiny = (np.abs(du) <= eps_u) & (np.abs(dv) <= eps_v)     # converged: stop here
        active[i[tiny]] = False
        i, du, dv = i[~tiny], du[~tiny], dv[~tiny]
        for _half in range(4):          # backtrack: halve the steps that do not help
            if not i.size:
                break
            un, vn = np.clip(u[i] - du, u0, u1), np.clip(v[i] - dv, v0, v1)
            Sn, Sun, Svn = jet(un, vn)
            rn = Sn - points[i]
            dn = np.einsum("ij,ij->i", rn, rn)
            ok = dn < dist[i]
            k = i[ok]
            u[k], v[k], r[k], dist[k] = un[ok], vn[ok], rn[ok], dn[ok]
            Su[k], Sv[k] = Sun[ok], Svn[ok]
            i, du, dv = i[~ok], 0.5 * du[~ok], 0.5 * dv[~ok]
        active[i] = False               # no step brought these closer: converged
    return u, v, np.sqrt(dist)


def _gauss_newton_step(su, sv, r, u, v, ubounds, vbounds):
    """The Gauss-Newton step ``(du, dv)`` (to subtract) of residuals ``r`` with the partials
    ``su``, ``sv``; on a boundary the step that would leave the domain is replaced by the
    step along it (the other parameter alone)."""
    (u0, u1), (v0, v1) = ubounds, vbounds
    a11, a12, a22 = (np.einsum("ij,ij->i", x, y) for x, y in ((su, su), (su, sv), (sv, sv)))
    b1, b2 = np.einsum("ij,ij->i", su, r), np.einsum("ij,ij->i", sv, r)
    det = a11 * a22 - a12 * a12
    with np.errstate(divide="ignore", invalid="ignore"):
        du = np.where(det > 0, (a22 * b1 - a12 * b2) / det, 0.0)
        dv = np.where(det > 0, (a11 * b2 - a12 * b1) / det, 0.0)
        out_u = ((u <= u0) & (du > 0)) | ((u >= u1) & (du < 0))
        out_v = ((v <= v0) & (dv > 0)) | ((v >= v1) & (dv < 0))
        du = np.where(out_v & ~out_u, np.where(a11 > 0, b1 / a11, 0.0), du)
        dv = np.where(out_u & ~out_v, np.where(a22 > 0, b2 / a22, 0.0), dv)
    return np.where(out_u, 0.0, du), np.where(out_v, 0.0, dv)


def _local_step(p, x):
    """Length of the data interval of ``p`` that holds each ``x``."""
    j = np.clip(np.searchsorted(p, x, side="right") - 1, 0, len(p) - 2)
    return p[j + 1] - p[j]


def project_to_surface_multistart(jet, domain, points, u, v, params):
    """:func:`project_to_surface` from ``(u, v)`` and from the eight points one data
    interval (of ``params = (a, b)``) away, in one stacked run; the nearest foot point of
    each."""
    a, b = params
    hu, hv = _local_step(a, u), _local_step(b, v)
    offsets = [(i, j) for i in (0, -1, 1) for j in (0, -1, 1)]
    uu = np.concatenate([u + i * hu for i, j in offsets])
    vv = np.concatenate([v + j * hv for i, j in offsets])
    fu, fv, fd = project_to_surface(jet, domain, np.tile(points, (len(offsets), 1)), uu, vv)
    k = np.argmin(fd.reshape(len(offsets), -1), axis=0) * len(u) + np.arange(len(u))
    return fu[k], fv[k], fd[k]


def surface_deviation(S1, params1, S2, params2, *, per_cell=2, max_per_direction=96,
                      refine=12, zoom_steps=5):
    """:class:`DeviationMeasureRecord` (``per_span`` empty) of surface ``S1`` against
    ``S2``, two interpolants of the same grid (data parameters ``params1 = (s, t)`` on
    ``S1``, ``params2`` on ``S2``); see the module docstring.  The largest ``refine``
    samples are measured again with nine starting points each, their maxima sought on
    ``zoom_steps`` shrinking 3 x 3 grids around them (each point projected from the foot
    point of the grid's centre and from its mapped parameters; the nearer counts) and the
    maxima found measured with nine starting points."""
    (s1, t1), (s2, t2) = [tuple(np.asarray(x, float) for x in p) for p in (params1, params2)]
    jet1, jet2 = surface_evaluator(S1), surface_evaluator(S2)
    dom2 = S2.domain

    def robust(u, v):
        P = jet1(u, v)[0]
        return project_to_surface_multistart(jet2, dom2, P, np.interp(u, s1, s2),
                                             np.interp(v, t1, t2), (s2, t2))
    us = _cell_samples(s1, per_cell, max_per_direction)
    vs = _cell_samples(t1, per_cell, max_per_direction)
    U, Vv = np.meshgrid(us, vs, indexing="ij")
    U, Vv = U.ravel(), Vv.ravel()
    d = project_to_surface(jet2, dom2, jet1(U, Vv)[0], np.interp(U, s1, s2),
                           np.interp(Vv, t1, t2))[2]
    count = d.size
    k = min(int(refine), d.size)
    if k < 1:
        return DeviationMeasureRecord(float(d.max()), float(d.mean()), count, "projection")
    top = np.argsort(d)[-k:]
    fu, fv, d[top] = robust(U[top], Vv[top])
    count += 9 * k
    cu, cv, cd = U[top], Vv[top], d[top]
    hu = _local_step(us, cu) if len(us) > 1 else np.zeros(k)
    hv = _local_step(vs, cv) if len(vs) > 1 else np.zeros(k)
    (a0, a1), (b0, b1) = S1.domain
    offs = np.array([-0.5, 0.0, 0.5])
    for _ in range(int(zoom_steps)):
        gu = np.clip(cu[:, None, None] + hu[:, None, None] * offs[None, :, None], a0, a1)
        gv = np.clip(cv[:, None, None] + hv[:, None, None] * offs[None, None, :], b0, b1)
        gu, gv = (np.broadcast_to(x, (k, 3, 3)).reshape(k, 9) for x in (gu, gv))
        P = jet1(gu.ravel(), gv.ravel())[0]
        zu, zv, dz = project_to_surface(jet2, dom2, np.vstack([P, P]),    # two starts:
                                        np.concatenate([np.repeat(fu, 9),  # the centre's foot
                                                        np.interp(gu.ravel(), s1, s2)]),
                                        np.concatenate([np.repeat(fv, 9),  # the mapped point
                                                        np.interp(gv.ravel(), t1, t2)]))
        nearer = dz[9 * k:] < dz[:9 * k]
        zu = np.where(nearer, zu[9 * k:], zu[:9 * k])
        zv = np.where(nearer, zv[9 * k:], zv[:9 * k])
        dz = np.minimum(dz[:9 * k], dz[9 * k:])
        count += dz.size
        dz, zu, zv = dz.reshape(k, 9), zu.reshape(k, 9), zv.reshape(k, 9)
        j = np.argmax(dz, axis=1)
        rows = np.arange(k)
        better = dz[rows, j] > cd
        cu, cv = np.where(better, gu[rows, j], cu), np.where(better, gv[rows, j], cv)
        fu, fv = np.where(better, zu[rows, j], fu), np.where(better, zv[rows, j], fv)
        cd = np.where(better, dz[rows, j], cd)
        hu, hv = hu * 0.5, hv * 0.5
    best = float(max(d.max(), robust(cu, cv)[2].max()))     # the maxima, checked
    count += 9 * k
    return DeviationMeasureRecord(best, float(d.mean()), count, "projection")
