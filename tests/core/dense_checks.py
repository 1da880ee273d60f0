"""Brute-force checks the fitting and fairing tests share."""
import numpy as np

from nurbs_wb.core.foot_points import nearest_points

#: points compared with the samples at once (bounds the memory: 256 x 40001 x 3 doubles)
BLOCK = 256


def dense_distances(points, curve, samples=20001):
    """Distance of each point to ``curve`` by brute force: against ``samples`` curve
    points, then refined to the foot point from the nearest one."""
    points = np.asarray(points, dtype=float)
    a, b = curve.domain
    u = np.linspace(a, b, samples)
    S = curve.evaluate(u)
    start = np.empty(len(points))
    for k in range(0, len(points), BLOCK):
        P = points[k:k + BLOCK]
        d2 = ((P[:, None, :] - S[None, :, :]) ** 2).sum(axis=2)
        start[k:k + BLOCK] = u[np.argmin(d2, axis=1)]
    return nearest_points(points, curve, start)[1]


def crosses_itself(P, block=256):
    """Two non-adjacent segments of the planar polyline ``P`` (x, y) cross properly."""
    P = np.asarray(P, dtype=float)[:, :2]
    A, B = P[:-1], P[1:]
    n = len(A)

    def orient(p, q, r):
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - \
            (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])
    for s in range(0, n, block):
        a, b = A[s:s + block, None, :], B[s:s + block, None, :]
        c, d = A[None, :, :], B[None, :, :]
        hit = (orient(a, b, c) * orient(a, b, d) < 0) & (orient(c, d, a) * orient(c, d, b) < 0)
        i = np.arange(s, min(n, s + block))[:, None]
        if np.any(hit & (np.arange(n)[None, :] > i + 1)):
            return True
    return False


def loops(points, curve, samples=4001):
    """A planar ``curve`` crosses itself, or the nearest of ``samples`` curve points to
    the data run back along it (a fold): a loop the data does not have."""
    a, b = curve.domain
    u = np.linspace(a, b, samples)
    S = curve.evaluate(u)
    points = np.asarray(points, dtype=float)
    k = np.concatenate([np.argmin(((points[i:i + BLOCK, None, :] - S[None]) ** 2).sum(2), 1)
                        for i in range(0, len(points), BLOCK)])
    if np.any(np.diff(u[k]) < -2.0 * (b - a) / (samples - 1)):
        return True
    return crosses_itself(curve.evaluate(np.linspace(a, b, (samples + 1) // 2)))


def curve_length(curve, samples=20001):
    """Length of the polyline through ``samples`` curve points."""
    S = curve.evaluate(np.linspace(*curve.domain, samples))
    return float(np.linalg.norm(np.diff(S, axis=0), axis=1).sum())
