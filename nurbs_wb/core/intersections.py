"""Closest points between B-spline curves, and between a curve and a point.

Used to find where the curves of a network meet and to align the seams of closed sections
(docs/methods.md#surface-network).  Each search samples both curves (``per_span`` points
per knot span, at least ``minimum``), takes every local minimum of the sampled distance as
a candidate and polishes it by a damped Gauss-Newton iteration on ``|C(s) - D(t)|``
(quadratic convergence where the curves cross).  Closed curves wrap around their seam.
"""
from dataclasses import dataclass

import numpy as np

#: samples per knot span and the least number of samples of a curve
PER_SPAN, MINIMUM = 8, 64
#: largest sample matrix evaluated at once (memory bound of the coarse search)
CHUNK = 2_000_000


@dataclass
class Meeting:
    """Closest points of two curves: parameters ``s`` (first curve), ``t`` (second), the
    distance ``gap`` between the two points and their midpoint ``point``."""
    s: float
    t: float
    gap: float
    point: np.ndarray


def is_closed(curve, tol):
    """True if the curve's ends coincide within ``tol``."""
    a, b = curve.domain
    return float(np.linalg.norm(curve.evaluate(a) - curve.evaluate(b))) <= tol


def sample_parameters(curve, per_span=PER_SPAN, minimum=MINIMUM):
    """Parameters spread over every knot span (ends included)."""
    k = curve.span_parameters()
    per = max(per_span, int(np.ceil(minimum / max(len(k) - 1, 1))))
    t = np.linspace(0.0, 1.0, per + 1)[:-1]
    u = (k[:-1, None] + np.diff(k)[:, None] * t[None, :]).ravel()
    return np.concatenate([u, k[-1:]])


def _wrap(u, domain, closed):
    a, b = domain
    if closed:
        return a + np.mod(u - a, b - a)
    return min(max(u, a), b)


def _local_minima(d, closed):
    """Indices of the local minima of the sequence ``d`` (plateaus give their first)."""
    n = len(d)
    if n == 1:
        return np.array([0])
    prev = np.roll(d, 1) if closed else np.concatenate([[np.inf], d[:-1]])
    nxt = np.roll(d, -1) if closed else np.concatenate([d[1:], [np.inf]])
    return np.flatnonzero((d <= prev) & (d < nxt) | (d < prev) & (d <= nxt))


def _nearest(S1, S2):
    """For each row of ``S1``: the distance to, and index of, the nearest row of ``S2``."""
    step = max(1, CHUNK // max(len(S2), 1))
    dist, idx = np.empty(len(S1)), np.empty(len(S1), dtype=int)
    sq2 = np.einsum("ij,ij->i", S2, S2)
    for i in range(0, len(S1), step):
        A = S1[i:i + step]
        d2 = np.einsum("ij,ij->i", A, A)[:, None] + sq2[None, :] - 2.0 * A @ S2.T
        j = np.argmin(d2, axis=1)
        idx[i:i + step] = j
        dist[i:i + step] = np.sqrt(np.maximum(d2[np.arange(len(A)), j], 0.0))
    return dist, idx


def polish_pair(c1, c2, s, t, closed=(False, False), iterations=60):
    """Damped Gauss-Newton on ``r = C1(s) - C2(t)`` from ``(s, t)`` -> :class:`Meeting`."""
    d1, d2 = c1.domain, c2.domain
    scale = max(d1[1] - d1[0], d2[1] - d2[0])
    mu = 0.0
    for _ in range(iterations):
        a = c1.derivatives(s, 1)[0]
        b = c2.derivatives(t, 1)[0]
        r = a[0] - b[0]
        J = np.stack([a[1], -b[1]], axis=1)                  # (3, 2)
        JTJ, g = J.T @ J, J.T @ r
        f0 = r @ r
        if f0 == 0.0:
            break
        mu = max(mu, 1e-15 * np.trace(JTJ))
        for _ in range(40):
            try:
                step = -np.linalg.solve(JTJ + mu * np.eye(2), g)
            except np.linalg.LinAlgError:
                mu = mu * 10 + 1e-12
                continue
            s_new, t_new = _wrap(s + step[0], d1, closed[0]), _wrap(t + step[1], d2, closed[1])
            r_new = c1.evaluate(s_new) - c2.evaluate(t_new)
            if r_new @ r_new <= f0:
                mu *= 0.1
                break
            mu = mu * 10 + 1e-12 * np.trace(JTJ)
        else:
            break
        moved = abs(step[0]) + abs(step[1])
        s, t = s_new, t_new
        if moved <= 1e-15 * scale:
            break
    p1, p2 = c1.evaluate(s), c2.evaluate(t)
    return Meeting(float(s), float(t), float(np.linalg.norm(p1 - p2)), 0.5 * (p1 + p2))


def closest_points(c1, c2, closed=(False, False)):
    """Every local closest-point pair of two curves, nearest first -> list of
    :class:`Meeting` (pairs closer than 1e-9 of the parameter domains are merged)."""
    u1, u2 = sample_parameters(c1), sample_parameters(c2)
    if closed[0]:
        u1 = u1[:-1]
    if closed[1]:
        u2 = u2[:-1]
    S1, S2 = c1.evaluate(u1), c2.evaluate(u2)
    dist, idx = _nearest(S1, S2)
    spacing = max(np.linalg.norm(np.diff(S1, axis=0), axis=1).max(initial=0.0),
                  np.linalg.norm(np.diff(S2, axis=0), axis=1).max(initial=0.0))
    cand = _local_minima(dist, closed[0])
    cand = cand[dist[cand] <= dist.min() + 3.0 * spacing]
    found = []
    for i in cand[np.argsort(dist[cand])]:
        m = polish_pair(c1, c2, u1[i], u2[idx[i]], closed)
        if not any(_same_pair(m, f, c1.domain, c2.domain, closed) for f in found):
            found.append(m)
    return sorted(found, key=lambda m: m.gap)


def _same_pair(m, f, d1, d2, closed):
    def near(x, y, d, c):
        L = d[1] - d[0]
        e = abs(x - y)
        if c:
            e = min(e, L - e)
        return e <= 1e-9 * L
    return near(m.s, f.s, d1, closed[0]) and near(m.t, f.t, d2, closed[1])


def closest_parameter(curve, point, closed=False):
    """Parameter of the point of ``curve`` nearest to ``point`` and the distance."""
    point = np.asarray(point, dtype=float)
    u = sample_parameters(curve)
    d = np.linalg.norm(curve.evaluate(u) - point, axis=1)
    s = u[int(np.argmin(d))]
    dom = curve.domain
    for _ in range(60):
        c = curve.derivatives(s, 2)[0]
        r = c[0] - point
        g = c[1] @ r
        h = c[1] @ c[1] + c[2] @ r
        if h <= 0:
            h = c[1] @ c[1]
        if h == 0:
            break
        step = -g / h
        s_new = _wrap(s + step, dom, closed)
        if np.linalg.norm(curve.evaluate(s_new) - point) > np.linalg.norm(r):
            step *= 0.5
            s_new = _wrap(s + step, dom, closed)
        s = s_new
        if abs(step) <= 1e-15 * (dom[1] - dom[0]):
            break
    return float(s), float(np.linalg.norm(curve.evaluate(s) - point))
