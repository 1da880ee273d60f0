"""Brute-force checks the fitting and fairing tests share."""
import numpy as np

from nurbs_wb.core.foot_points import nearest_points


def dense_distances(points, curve, samples=20001):
    """Distance of each point to ``curve`` by brute force: against ``samples`` curve
    points, then refined to the foot point from the nearest one."""
    a, b = curve.domain
    u = np.linspace(a, b, samples)
    S = curve.evaluate(u)
    d2 = ((points[:, None, :] - S[None, :, :]) ** 2).sum(axis=2)
    return nearest_points(points, curve, u[np.argmin(d2, axis=1)])[1]
