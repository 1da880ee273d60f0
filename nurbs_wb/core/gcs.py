"""The Generalised Cornu Spiral (Ali 1994; thesis §4.2, docs/methods.md#gcs) as a curve source.

Planar curve with arc length ξ ∈ [0, S], shape factor r > −1 and end
curvatures κ0, κ1 (thesis §4.2; its equation numbers (4.11)/(4.12) are used twice,
docs/thesis_errata.md#erratum-gcs-numbering):

    κ(ξ) = ((κ1 − κ0 + r κ1) ξ + κ0 S) / (r ξ + S)
    θ(ξ) = S/r² [(1+r)(κ0−κ1) ln(1 + rξ/S) + r((1+r)κ1 − κ0) ξ/S]     (r ≠ 0)
    θ(ξ) = ((κ1−κ0) ξ²/2 + κ0 S ξ) / S                                (r = 0)

evaluated here in the cancellation-free form
``θ = κ0 ξ + (1+r)(κ0−κ1) ξ²/S · f(rξ/S)`` with ``f(x) = (ln(1+x) − x)/x²``
(``f(0) = −1/2`` gives the r = 0 case).  The start point is the origin, the
start tangent +x; ``x(ξ) = ∫cos θ``, ``y(ξ) = ∫sin θ`` by composite 20-point
Gauss–Legendre quadrature on a fine panel grid (|θ| change per panel ≤ 0.02
rad), accurate to ~1e-15.  κ0 == κ1 is a circle (closed-form positions).
"""
from dataclasses import dataclass

import numpy as np

from nurbs_wb.core.curve_source import CurveSource
from nurbs_wb.deprecation import renamed_options, warn
from nurbs_wb.errors import InputError

_GL_X, _GL_W = np.polynomial.legendre.leggauss(20)


def _f_log(x):
    """``(log1p(x) − x)/x²`` without cancellation (series for |x| < 0.1)."""
    x = np.asarray(x, float)
    out = np.empty_like(x)
    small = np.abs(x) < 0.1
    xs = x[small]
    acc = np.zeros_like(xs)
    for n in range(30, 1, -1):  # Horner: sum_{n>=2} (-1)^(n+1) x^(n-2)/n
        acc = acc * xs + (-1.0) ** (n + 1) / n
    out[small] = acc
    xl = x[~small]
    out[~small] = (np.log1p(xl) - xl) / (xl * xl)
    return out


class GCS(CurveSource):
    """Generalised Cornu Spiral ``GCS(S, r, k0, k1)`` (thesis §4.2).

    ``S`` total arc length (> 0), ``r`` shape factor (> −1), ``k0``/``k1`` the
    signed curvatures at ξ = 0 and ξ = S.  The native parameter is ξ itself.
    """

    def __init__(self, S, r, k0, k1, max_panel_turn=0.02, min_panels=256):
        S, r, k0, k1 = float(S), float(r), float(k0), float(k1)
        if not (np.isfinite(S) and S > 0):
            raise InputError("GCS arc length S must be positive, got %r" % S)
        if not (np.isfinite(r) and r > -1):
            raise InputError("GCS shape factor r must be > -1, got %r" % r)
        if not (np.isfinite(k0) and np.isfinite(k1)):
            raise InputError("GCS end curvatures must be finite")
        self.S, self.r, self.k0, self.k1 = S, r, k0, k1
        self.length = S
        self.normal = np.array([0.0, 0.0, 1.0])
        self.is_circle = (k0 == k1)
        if not self.is_circle:
            self._build_table(max_panel_turn, min_panels)

    def __repr__(self):
        return "GCS(S=%r, r=%r, k0=%r, k1=%r)" % (self.S, self.r, self.k0, self.k1)

    # -- closed forms ---------------------------------------------------
    def theta(self, xi):
        """Tangent angle θ(ξ) (closed form, radians; θ(0) = 0)."""
        xi = np.asarray(xi, float)
        S, r, k0, k1 = self.S, self.r, self.k0, self.k1
        if self.is_circle:
            return k0 * xi
        x = r * xi / S
        return k0 * xi + (1 + r) * (k0 - k1) * xi * xi / S * _f_log(np.atleast_1d(x)).reshape(x.shape)

    def kappa(self, xi):
        """Signed curvature κ(ξ) (thesis (4.11))."""
        xi = np.asarray(xi, float)
        S, r, k0, k1 = self.S, self.r, self.k0, self.k1
        return ((k1 - k0 + r * k1) * xi + k0 * S) / (r * xi + S)

    def inflection_length(self):
        """ξ of the inflection (κ = 0) inside (0, S), or ``None``."""
        S, r, k0, k1 = self.S, self.r, self.k0, self.k1
        den = (1 + r) * k1 - k0
        if den == 0 or k0 == 0 or k1 == 0:
            return None
        xi = -k0 * S / den
        return float(xi) if 0 < xi < S else None

    def inflection_lengths(self):
        xi = self.inflection_length()
        return np.zeros(0) if xi is None else np.array([xi])

    def winding(self):
        """Signed total winding θ(S) (radians)."""
        return float(self.theta(self.S))

    def section_windings_signed(self):
        """Signed winding of each convex section (split at the inflection)."""
        xi = self.inflection_length()
        if xi is None:
            return np.array([self.winding()])
        ti = float(self.theta(xi))
        return np.array([ti, self.winding() - ti])

    # -- positions --------------------------------------------------------
    def _build_table(self, max_panel_turn, min_panels):
        # choose the panel count from the total absolute turning
        xs = np.linspace(0.0, self.S, 4097)
        turn = np.sum(np.abs(np.diff(self.theta(xs))))
        n = int(max(min_panels, np.ceil(turn / max_panel_turn)))
        n = min(n, 1 << 16)
        self._h = self.S / n
        b = np.linspace(0.0, self.S, n + 1)
        self._breaks = b
        lo, hi = b[:-1], b[1:]
        half = 0.5 * (hi - lo)
        xx = (0.5 * (hi + lo))[:, None] + half[:, None] * _GL_X[None, :]
        th = self.theta(xx)
        cx = np.sum(half[:, None] * _GL_W * np.cos(th), axis=1)
        cy = np.sum(half[:, None] * _GL_W * np.sin(th), axis=1)
        self._cx = np.concatenate([[0.0], np.cumsum(cx)])
        self._cy = np.concatenate([[0.0], np.cumsum(cy)])

    def _points(self, xi):
        if self.is_circle:
            a = 0.5 * self.k0 * xi
            x = xi * np.sinc(2 * a / np.pi)
            y = xi * np.sin(a) * np.sinc(a / np.pi)
            return np.stack([x, y, 0 * xi], axis=1)
        b = self._breaks
        j = np.clip(np.searchsorted(b, xi, side="right") - 1, 0, len(b) - 2)
        a = b[j]
        half = 0.5 * (xi - a)
        xx = (a + half)[:, None] + half[:, None] * _GL_X[None, :]
        th = self.theta(xx)
        x = self._cx[j] + half * (np.cos(th) @ _GL_W)
        y = self._cy[j] + half * (np.sin(th) @ _GL_W)
        return np.stack([x, y, 0 * xi], axis=1)

    def _tangents(self, xi):
        th = self.theta(xi)
        return np.stack([np.cos(th), np.sin(th), 0 * th], axis=1)

    def _curvatures(self, xi):
        return self.kappa(xi)

    def _angles(self, xi):
        return self.theta(xi)

    def _windings(self, xi):
        th = self.theta(xi)
        xi_i = self.inflection_length()
        if xi_i is None:
            return np.abs(th)
        ti = float(self.theta(xi_i))
        return np.where(xi <= xi_i, np.abs(th), abs(ti) + np.abs(th - ti))

    def parameter_at_length(self, xi):
        return np.clip(np.asarray(xi, float), 0.0, self.S)

    def length_at_parameter(self, t):
        return np.clip(np.asarray(t, float), 0.0, self.S)


@dataclass
class SourceFitRecord:
    """How :func:`source_bspline` approximated a source: the deviation reached (an upper
    bound of the geometric one) and the number of interpolated points."""
    deviation: float
    n_points: int


@renamed_options(old_positional=("tolerance", "max_points", "check_per_span"))
def source_bspline(source, *, tolerance=1e-7, max_points=1 << 15, check_per_span=8):
    """Cubic B-spline approximation of a GCS (or any curve source) to ``tolerance``
    -> ``(BSplineCurve, SourceFitRecord)``.

    Interpolates points at equal arc-length steps with the exact end tangents
    (constrained cubic, thesis (2.6)-(2.8), parameters ξ/S, natural knots); the
    knots are then scaled by the length so the parameter approximates ξ.  The
    point count is doubled until the deviation — the largest distance between
    ``C(ξ)`` and the source point at ξ over ``check_per_span`` samples per span,
    an upper bound of the geometric deviation — is within ``tolerance``.
    """
    from nurbs_wb.core.bspline import BSplineCurve
    from nurbs_wb.core.interpolate import interpolate_with_parameters
    tolerance = float(tolerance)
    if not (np.isfinite(tolerance) and tolerance > 0):
        raise InputError("the approximation tolerance must be positive, got %s" % tolerance)
    L = float(source.length)
    n = int(max(9, np.ceil(source.total_winding / 0.1) + 1))
    check = (np.arange(1, check_per_span) / check_per_span)
    while True:
        xi = np.linspace(0.0, L, n)
        Q = source.point_at_length(xi)
        T = source.tangent_at_length(np.array([0.0, L])) * L
        c = interpolate_with_parameters(Q, xi / L, degree=3, knots="natural",
                                        end_derivatives=T)
        c = BSplineCurve(3, c.knots * L, c.poles)
        s = (xi[:-1, None] + np.diff(xi)[:, None] * check[None, :]).ravel()
        dev = float(np.max(np.linalg.norm(c.evaluate(s) - source.point_at_length(s), axis=1)))
        if dev <= tolerance or n >= max_points:
            if dev > tolerance:
                raise InputError("could not approximate the curve to %.3g with %d points "
                                 "(reached %.3g): use a larger tolerance" % (tolerance, n, dev))
            return c, SourceFitRecord(dev, n)
        # error ~ h^4: estimate the count needed, at least double
        need = (n - 1) * (dev / tolerance) ** 0.25 * 1.1
        n = int(min(max_points, max(2 * n - 1, np.ceil(need) + 1)))


def gcs_bspline(gcs, tolerance=1e-7, max_points=1 << 15, check_per_span=8):
    """Deprecated form of :func:`source_bspline` returning ``(curve, deviation, n_points)``."""
    warn("gcs_bspline() is deprecated; use source_bspline(), which returns "
         "(curve, SourceFitRecord)")
    curve, rec = source_bspline(gcs, tolerance=tolerance, max_points=max_points,
                                check_per_span=check_per_span)
    return curve, rec.deviation, rec.n_points
