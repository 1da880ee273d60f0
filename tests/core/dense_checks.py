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
