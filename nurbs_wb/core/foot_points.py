"""Foot points: true point-to-curve distances, vectorised over the points.

The foot point of ``Q`` on ``C`` is a parameter ``u`` with ``C'(u) . (C(u) - Q) = 0``
(Hoschek's parameter correction, docs/methods.md#fit-tolerance).  :func:`foot_points` runs
safeguarded Newton steps from given start parameters for every point at once (at most one
knot span per step; a step that does not shorten the distance is halved), so each point
follows its distance downhill from where it starts; the distance found is that of an
actual curve point, so it bounds the true distance from above.  :func:`nearest_points`
adds start values from a k-d tree over dense curve samples and keeps, point by point, the
nearer of the two results, so a point is not trapped on a far branch of the curve
(spirals, outliers).
"""
import numpy as np
from scipy.spatial import cKDTree

#: samples per knot span of the global seeds
SAMPLES_PER_SPAN = 16
#: least number of samples over the whole curve
SAMPLES_TOTAL = 4096
#: Newton stops below this step (relative to the domain)
STEP_TOLERANCE = 1e-11


class SpanPolynomials:
    """A non-rational B-spline as one Taylor polynomial per knot span: fast jets
    ``C, C', C''`` at many parameters (Horner, no basis functions)."""

    def __init__(self, curve):
        if curve.is_rational:
            raise ValueError("rational curves are not supported here")
        a, b = curve.domain
        self.a, self.b, self.periodic = a, b, curve.periodic
        k = np.unique(curve.knots)
        self.edges = k[(k >= a) & (k <= b)]
        p = self.p = curve.degree
        lo = self.edges[:-1]
        D = curve.derivatives(lo, p)                        # right-sided at span starts
        fact = np.cumprod(np.r_[1.0, np.arange(1, p + 1)])
        self.coef = D / fact[None, :, None]                 # (spans, p+1, 3)

    def wrap(self, u):
        if self.periodic:
            return self.a + np.mod(u - self.a, self.b - self.a)
        return np.minimum(np.maximum(u, self.a), self.b)

    def span_width(self, u):
        """Width of the knot span holding each ``u``."""
        s = np.minimum(np.maximum(np.searchsorted(self.edges, u, side="right") - 1, 0),
                       len(self.edges) - 2)
        return self.edges[s + 1] - self.edges[s]

    def jets(self, u):
        """``(C, C', C'')`` at ``u`` (already in the domain), each ``(M, 3)``."""
        s = np.minimum(np.maximum(np.searchsorted(self.edges, u, side="right") - 1, 0),
                       len(self.edges) - 2)
        t = (u - self.edges[s])[:, None]
        c = self.coef[s]
        p = self.p
        f0 = c[:, p].copy()
        f1 = np.zeros_like(f0)
        f2 = np.zeros_like(f0)
        for j in range(p - 1, -1, -1):                      # Horner with derivatives
            f2 = f2 * t + 2.0 * f1
            f1 = f1 * t + f0
            f0 = f0 * t + c[:, j]
        return f0, f1, f2


def foot_points(points, curve, start, steps=8):
    """Newton foot points from ``start`` -> ``(u, distances)`` (both ``(M,)``)."""
    Q = np.asarray(points, dtype=float)
    poly = SpanPolynomials(curve)
    u = poly.wrap(np.asarray(start, dtype=float).copy())
    c0, c1, c2 = poly.jets(u)
    r = c0 - Q
    dist2 = np.einsum("ij,ij->i", r, r)
    active = np.arange(len(u))
    scale = max(1e-300, (poly.b - poly.a) * STEP_TOLERANCE)
    for _ in range(steps):
        ra, d1, d2 = r[active], c1[active], c2[active]
        f = np.einsum("ij,ij->i", d1, ra)
        speed2 = np.maximum(np.einsum("ij,ij->i", d1, d1), 1e-300)
        fp = np.einsum("ij,ij->i", d2, ra) + speed2
        # Newton where the squared distance is convex, a gradient step elsewhere
        step = np.where(fp > 1e-14 * speed2, f / np.where(fp > 0, fp, 1.0), f / speed2)
        step = np.where(np.isfinite(step), step, 0.0)
        # trust region: at most one knot span per step, so that a point follows the
        # distance downhill and never jumps to another branch of the curve
        h = poly.span_width(u[active])
        step = np.clip(step, -h, h)
        moving = np.abs(step) > scale
        pending, step = active[moving], step[moving]
        accepted = []
        t = 1.0
        for _half in range(4):                   # halve the steps that do not shorten
            if pending.size == 0:
                break
            trial = poly.wrap(u[pending] - t * step)
            e0, e1, e2 = poly.jets(trial)
            rt = e0 - Q[pending]
            d2t = np.einsum("ij,ij->i", rt, rt)
            ok = d2t <= dist2[pending]
            ids = pending[ok]
            u[ids], dist2[ids], r[ids] = trial[ok], d2t[ok], rt[ok]
            c1[ids], c2[ids] = e1[ok], e2[ok]
            accepted.append(ids)
            pending, step = pending[~ok], step[~ok]
            t *= 0.5
        active = np.concatenate(accepted) if accepted else pending[:0]
        if active.size == 0:
            break
    return u, np.sqrt(dist2)


def curve_samples(curve, per_span=SAMPLES_PER_SPAN, total=SAMPLES_TOTAL):
    """Parameters of at least ``per_span`` samples in every knot span of ``curve`` and
    about ``total`` in all (more where a span is long)."""
    a, b = curve.domain
    k = np.unique(curve.knots)
    k = k[(k >= a) & (k <= b)]
    per_span = max(per_span, int(np.ceil(total / max(1, k.size - 1))))
    local = np.linspace(0.0, 1.0, per_span, endpoint=False)
    u = (k[:-1, None] + local[None, :] * np.diff(k)[:, None]).ravel()
    return u if curve.periodic else np.append(u, b)


def nearest_points(points, curve, start=None, steps=8):
    """Foot points from global seeds (and from ``start`` if given), the nearer kept."""
    Q = np.asarray(points, dtype=float)
    us = curve_samples(curve)
    seed = us[cKDTree(curve.evaluate(us)).query(Q)[1]]
    u, d = foot_points(Q, curve, seed, steps)
    if start is not None:
        u2, d2 = foot_points(Q, curve, start, steps)
        better = d2 < d
        u[better], d[better] = u2[better], d2[better]
    return u, d
