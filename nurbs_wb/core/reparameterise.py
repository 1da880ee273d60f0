"""Exact reparameterisation of a B-spline curve by a monotone C1 quadratic spline.

Moving given parameter values ``own`` of a curve to ``common`` ones without changing its
shape (docs/methods.md#decision-network-compatibility):

* :class:`MonotoneQuadratic` -- the map ``phi`` with ``phi(common_j) = own_j``: a C1
  piecewise quadratic with one extra knot in the middle of every interval (Schumaker's
  shape-preserving quadratic spline, SIAM J. Numer. Anal. 20, 1983), slopes at the values
  the harmonic means of the neighbouring secants (the end secants at the ends, the cyclic
  neighbours for a closed curve), which keeps it strictly increasing;
* :func:`composed` -- ``C(phi(u))`` as a B-spline of degree ``2p``: on every piece where
  ``phi`` is one quadratic and ``C`` one polynomial it is a polynomial of degree ``2p``; it
  is C1 at the knots of ``phi`` and as smooth as ``C`` at the images of ``C``'s knots.  Its
  poles come from collocation at that space's Greville abscissae (exact: the composed curve
  belongs to the space), in homogeneous coordinates, checked against ``C(phi(u))``.
"""
import numpy as np

from nurbs_wb.core import compatibility as cp
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import InputError, SingularSystemError


class MonotoneQuadratic:
    """Strictly increasing C1 quadratic spline through ``(x_j, y_j)`` (see the module)."""

    def __init__(self, x, y, periodic=False):
        x, y = np.asarray(x, float), np.asarray(y, float)
        if x.shape != y.shape or len(x) < 2:
            raise InputError("a reparameterisation needs matching value lists of length >= 2")
        d = np.diff(y) / np.diff(x)
        if np.any(np.diff(x) <= 0) or np.any(d <= 0):
            raise InputError("a reparameterisation needs strictly increasing values")
        s = np.empty(len(x))
        s[1:-1] = 2.0 * d[:-1] * d[1:] / (d[:-1] + d[1:])
        if periodic:
            s[0] = s[-1] = 2.0 * d[-1] * d[0] / (d[-1] + d[0])
        else:
            s[0], s[-1] = d[0], d[-1]
        self.x, self.y, self.s = x, y, s
        self.xi = 0.5 * (x[:-1] + x[1:])
        h = np.diff(x)
        self.sbar = 2.0 * d - 0.5 * (s[:-1] + s[1:])      # slope at the midpoints (> 0)
        self.ymid = y[:-1] + 0.25 * h * (s[:-1] + self.sbar)
        self.breaks = np.sort(np.concatenate([x, self.xi]))

    def _piece(self, u):
        i = np.clip(np.searchsorted(self.x, u, side="right") - 1, 0, len(self.x) - 2)
        left = u < self.xi[i]
        return i, left

    def __call__(self, u):
        u = np.asarray(u, float)
        i, left = self._piece(u)
        half = 0.5 * (self.x[i + 1] - self.x[i])
        t0 = u - self.x[i]
        t1 = u - self.xi[i]
        a = self.y[i] + self.s[i] * t0 + (self.sbar[i] - self.s[i]) / (2 * half) * t0 ** 2
        b = (self.ymid[i] + self.sbar[i] * t1
             + (self.s[i + 1] - self.sbar[i]) / (2 * half) * t1 ** 2)
        return np.where(left, a, b)

    def inverse(self, y):
        """``u`` with ``phi(u) = y`` (bisection to round-off; vectorised)."""
        y = np.asarray(y, float)
        lo = np.full(y.shape, self.x[0])
        hi = np.full(y.shape, self.x[-1])
        for _ in range(64):
            mid = 0.5 * (lo + hi)
            below = self(mid) < y
            lo = np.where(below, mid, lo)
            hi = np.where(below, hi, mid)
        return 0.5 * (lo + hi)


def composed(curve, phi, tol=1e-12):
    """``curve(phi(u))`` exactly, as a B-spline of degree ``2p`` on ``phi``'s domain."""
    from nurbs_wb.core.banded import BandedSystem
    from nurbs_wb.core.basis import collocation_rows
    c = cp.clamped(curve)
    p = c.degree
    q = 2 * p
    a, b = phi.x[0], phi.x[-1]
    need = {}                                   # break -> continuity order kept there
    for x in phi.breaks[1:-1]:
        need[float(x)] = 1
    vals, counts = np.unique(c.knots[p + 1:c.n_poles], return_counts=True)
    if len(vals):
        images = phi.inverse(vals)
        for x, m in zip(images, counts):
            near = [k for k in need if abs(k - x) <= tol * (b - a)]
            key = near[0] if near else float(x)
            need[key] = min(need.get(key, p - m), p - m)
    inner = sorted(need)
    V = np.concatenate([np.full(q + 1, a)]
                       + [np.full(q - need[k], k) for k in inner] + [np.full(q + 1, b)])
    g = cp.greville(q, V)
    Pw = cp.homogeneous(c)
    values = _homogeneous_at(c, Pw, phi(g))
    first, coeffs = collocation_rows(q, V, g)
    Q = BandedSystem(first, coeffs, "reparameterisation system").solve(values)
    out = cp.from_homogeneous(q, V, Q, c.is_rational)
    u = cp.check_points(out)
    d = np.abs(out.evaluate(u) - c.evaluate(phi(u))).max()
    size = max(column_ranges(c.poles).max(), 1e-300)
    if d > 1e-10 * size:
        raise SingularSystemError("the smooth reparameterisation changed a curve by %.3g "
                                  "(size %.3g); use the linear reparameterisation" % (d, size))
    return out


def _homogeneous_at(c, Pw, u):
    from nurbs_wb.core.basis import collocation_rows
    first, coeffs = collocation_rows(c.degree, c.knots, u)
    idx = first[:, None] + np.arange(c.degree + 1)[None, :]
    return np.einsum("kj,kjd->kd", coeffs, Pw[idx])


def reparameterised_smooth(curve, own, common, periodic=False):
    """``curve`` on ``[0, 1]`` with its parameters ``own`` moved to ``common`` by a monotone
    C1 quadratic map (the shape is unchanged; degree ``2p``, C1 at the moved values)."""
    c = cp.rescaled(cp.clamped(curve))
    phi = MonotoneQuadratic(common, own, periodic)
    return composed(c, phi)
