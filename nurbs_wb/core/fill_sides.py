"""Sides of a multi-span N-sided fill and the tangent planes of the faces next to them
(docs/methods.md#fill-multispan, docs/methods.md#fill-neighbours).

* :class:`ExactSide` — a non-rational B-spline side; the fill keeps it exactly.
* :class:`SampledSide` — any side known by its derivatives ("jets") on [0, 1] (a circle, a
  rational curve, an OCC edge); :func:`approximate_side` replaces it by a clamped B-spline
  of the fill's degree within a tolerance, refining spans where needed.
* :class:`TangentPlanes` — unit normals of the neighbour face along a side.
* :func:`polynomial_stand_in` — a rational curve replaced by a polynomial B-spline within a
  tolerance (the curve-network surface's rational curves).
* :func:`fit_tangent_field` — a B-spline cross-derivative field along one half-side that lies
  in the neighbour's tangent planes (to ``angle_tolerance``) with given end values and end
  twists (tangential parts).
"""
import numpy as np

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.basis import basis_matrix
from nurbs_wb.core.compatibility import elevated_knots, rescaled
from nurbs_wb.core.spline_spaces import MAX_POLES, bisected, in_space, span_samples
from nurbs_wb.errors import InputError, MethodDomainError

#: uniform check points per span for the refinement tests
CHECK_PER_SPAN = 9
#: the most spans a side or a field may be refined to
MAX_SPANS = 512


def _unit(x):
    n = np.linalg.norm(x, axis=-1, keepdims=True)
    return x / np.where(n > 0, n, 1.0)


def _check_jets(arr, m, order, what):
    a = np.asarray(arr, dtype=float)
    if a.shape != (m, order + 1, 3) or not np.all(np.isfinite(a)):
        raise InputError("%s must return finite jets of shape (%d, %d, 3), got %r"
                         % (what, m, order + 1, a.shape))
    return a


class ExactSide:
    """A non-rational B-spline side (reparametrised onto [0, 1]); kept exactly."""

    def __init__(self, curve, label=""):
        if curve.is_rational:
            raise InputError("%s is rational: give it as a SampledSide (it is approximated "
                             "within a tolerance)" % (label or "the side"))
        self.curve = rescaled(curve)
        self.label = label

    @property
    def exact(self):
        return self.curve

    def jets(self, s, order=1):
        return self.curve.derivatives(np.atleast_1d(np.asarray(s, dtype=float)), order)

    def reversed(self):
        return ExactSide(self.curve.reversed(), self.label)


class SampledSide:
    """A side given by ``jets(s, order) -> (M, order+1, 3)`` (point and derivatives with
    respect to ``s``) on [0, 1]; approximated by :func:`approximate_side`."""

    exact = None

    def __init__(self, jets, label=""):
        self._jets = jets
        self.label = label

    @classmethod
    def of_curve(cls, curve, label=""):
        """The side along ``curve`` (any :class:`BSplineCurve`, e.g. a rational one) with
        its domain mapped to [0, 1]."""
        a, b = curve.domain
        return cls(lambda s, k: curve.derivatives(a + (b - a) * s, k)
                   * ((b - a) ** np.arange(k + 1))[None, :, None], label)

    def jets(self, s, order=1):
        s = np.atleast_1d(np.asarray(s, dtype=float))
        return _check_jets(self._jets(s, order), len(s), order, self.label or "a side")

    def reversed(self):
        f = self._jets

        def jets(s, order=1):
            J = np.array(f(1.0 - s, order), dtype=float)
            J[:, 1::2] *= -1.0
            return J
        return SampledSide(jets, self.label)


class TangentPlanes:
    """Unit normals ``normals(s) -> (M, 3)`` of the face next to a side, at the side
    parameter ``s`` in [0, 1] (their sign does not matter, only the plane)."""

    def __init__(self, normals, label=""):
        self._f = normals
        self.label = label

    def normals(self, s):
        s = np.atleast_1d(np.asarray(s, dtype=float))
        n = np.asarray(self._f(s), dtype=float)
        if n.shape != (len(s), 3) or not np.all(np.isfinite(n)):
            raise InputError("the neighbour normals of %s must be finite (M, 3) arrays"
                             % (self.label or "a side"))
        length = np.linalg.norm(n, axis=-1)
        if np.any(length <= 1e-12):
            raise MethodDomainError("the face next to %s has no tangent plane at some points "
                                    "(zero normal): choose a regular face"
                                    % (self.label or "a side"))
        return n / length[:, None]

    def mapped(self, a, b):
        """The same planes as a function of ``w`` with ``s = a + (b - a) w``."""
        f = self._f
        return TangentPlanes(lambda w: f(a + (b - a) * np.asarray(w, dtype=float)), self.label)

    def reversed(self):
        return self.mapped(1.0, 0.0)


def fit_fixed_ends(targets, degree, knots, samples, head, tail):
    """Least-squares poles on ``(degree, knots)`` fitting ``targets`` at ``samples`` with the
    first ``len(head)`` and last ``len(tail)`` poles fixed."""
    U = np.asarray(knots, dtype=float)
    n = len(U) - degree - 1
    head, tail = np.atleast_2d(head), np.atleast_2d(tail)
    h, t = len(head), len(tail)
    if n < h + t:
        raise InputError("a space with %d poles cannot fix %d end poles" % (n, h + t))
    A = basis_matrix(degree, U, samples)[0]
    rhs = targets - A[:, :h] @ head - A[:, n - t:] @ tail
    if n == h + t:
        return np.vstack([head, tail])
    inner, *_ = np.linalg.lstsq(A[:, h:n - t], rhs, rcond=None)
    return np.vstack([head, inner, tail])


def span_check_points(knots):
    """``(t (spans, CHECK_PER_SPAN), number of spans)``: uniform interior points of every
    non-empty span, where the refinement tests look."""
    spans = np.unique(np.asarray(knots, dtype=float))
    w = np.linspace(0, 1, CHECK_PER_SPAN + 2)[1:-1]
    t = spans[:-1, None] + w[None, :] * np.diff(spans)[:, None]
    return t, len(spans) - 1


def approximate_side(side, degree, *, tolerance, planes=None, angle_tolerance=1e-10,
                     max_spans=MAX_SPANS, interior=()):
    """Clamped degree-``degree`` B-spline for a :class:`SampledSide` on [0, 1].

    End points and end first derivatives are interpolated exactly (so corners and corner
    tangents are the side's own); the inner poles fit the side in least squares at
    Gauss points; spans whose distance to the side exceeds ``tolerance`` — or, with the
    neighbour's ``planes``, whose tangent leaves the tangent plane by more than
    ``angle_tolerance`` radians — are bisected, until ``max_spans``.

    ``interior``: the first space's interior knots on (0, 1) (e.g. where the side itself is
    only C1), none by default.

    Returns ``(curve, info)`` with ``info`` = dict(deviation, tangent_angle, spans, converged).
    """
    p = int(degree)
    ends = side.jets(np.array([0.0, 1.0]), 1)
    knots = clamped_knots(p, sorted(interior))
    while True:
        U = knots
        n = len(U) - p - 1
        head = [ends[0, 0], ends[0, 0] + ends[0, 1] * (U[p + 1] - U[0]) / p]
        tail = [ends[1, 0] - ends[1, 1] * (U[-1] - U[n - 1]) / p, ends[1, 0]]
        s = span_samples(U, p + 2)
        P = fit_fixed_ends(side.jets(s, 0)[:, 0], p, U, s, head, tail)
        curve = BSplineCurve(p, U, P)
        t, nspans = span_check_points(U)
        J = side.jets(t.ravel(), 1)
        D = curve.derivatives(t.ravel(), 1)
        dev = np.linalg.norm(D[:, 0] - J[:, 0], axis=-1).reshape(t.shape)
        bad = dev.max(axis=1) > tolerance
        ang = np.zeros_like(dev)
        if planes is not None:
            nrm = planes.normals(t.ravel())
            d1 = D[:, 1]
            ang = np.arctan2(np.abs(np.einsum("ij,ij->i", d1, nrm)),
                             np.linalg.norm(np.cross(d1, nrm), axis=-1)).reshape(t.shape)
            bad |= ang.max(axis=1) > angle_tolerance
        converged = not np.any(bad)
        if converged or 2 * nspans > max_spans or len(U) + int(bad.sum()) - p - 1 > MAX_POLES:
            return curve, dict(deviation=float(dev.max()), tangent_angle=float(ang.max()),
                               spans=nspans, converged=bool(converged))
        knots = bisected(U, np.nonzero(bad)[0])


def polynomial_stand_in(curve, tolerance, label="the curve", degree=5):
    """A non-rational clamped B-spline within ``tolerance`` of ``curve`` (rational) on its
    own domain and parameter: :func:`approximate_side` of degree ``max(degree, curve's)``
    (the error of a polynomial following a rational parameterisation falls as ``h^(p+1)``
    with the span length ``h``: degree 5 needs 8 spans where 3 needs 32 for a quarter
    circle to 1e-7 of its radius), starting from the curve's own knots, so the end points
    and end first derivatives are the curve's own -> ``(curve, deviation)`` (measured at
    the refinement's check points).  :class:`MethodDomainError` when the tolerance is not
    reached within :data:`MAX_SPANS` spans."""
    a, b = curve.domain
    p = max(int(degree), curve.degree)
    side = SampledSide.of_curve(curve, label)
    knots, mults = np.unique(curve.knots, return_counts=True)
    inner = (knots > a) & (knots < b)
    # the curve's own knots, as smooth as it is there (C^(q-m)) and at least C1
    smooth = np.clip(curve.degree - mults[inner], 1, p - 1)
    interior = np.repeat((knots[inner] - a) / (b - a), p - smooth)
    approx, info = approximate_side(side, p, tolerance=float(tolerance), interior=interior)
    if not info["converged"]:
        raise MethodDomainError(
            "%s is rational and no polynomial B-spline of %d spans comes within %.3g of it "
            "(%.3g): give it as a B-spline through its points" % (
                label, info["spans"], tolerance, info["deviation"]))
    return rescaled(approx, a, b), info["deviation"]


def _hermite(w, a0, a1, d0, d1):
    w = np.asarray(w, dtype=float)
    w2, w3 = w * w, w * w * w
    return ((2 * w3 - 3 * w2 + 1) * a0 + (w3 - 2 * w2 + w) * d0 + (-2 * w3 + 3 * w2) * a1
            + (w3 - w2) * d1)


def tangent_frame(curve, planes, w):
    """Unit tangent ``t`` (projected into the plane: a side approximated or lying within a
    tolerance of the face may leave it slightly), in-plane binormal ``b = n × t``, normal
    ``n`` and ``κ = t'·b`` (the in-plane turning of the tangent) at ``w``."""
    D = curve.derivatives(w, 2)
    speed = np.linalg.norm(D[:, 1], axis=-1)
    n = planes.normals(w)
    t = _unit(D[:, 1] - np.einsum("ij,ij->i", D[:, 1], n)[:, None] * n)   # in the plane
    b = np.cross(n, t)
    kappa = np.einsum("ij,ij->i", D[:, 2], b) / speed
    return t, b, n, kappa


def tangent_field_target(curve, planes, start, end, twist_start, twist_end):
    """The target field ``G(w) = μ(w) b(w) + λ(w) t(w)`` in the tangent planes along
    ``curve``: cubic Hermite ``μ``, ``λ`` matching the end values and the tangential parts
    of the end derivatives (``λ' = Z·t + μκ``, ``μ' = Z·b − λκ``)."""
    t, b, _, kap = tangent_frame(curve, planes, np.array([0.0, 1.0]))
    A, B = np.asarray(start, float), np.asarray(end, float)
    Z0, Z1 = np.asarray(twist_start, float), np.asarray(twist_end, float)
    mu0, lam0, mu1, lam1 = A @ b[0], A @ t[0], B @ b[1], B @ t[1]
    dmu0, dlam0 = Z0 @ b[0] - lam0 * kap[0], Z0 @ t[0] + mu0 * kap[0]
    dmu1, dlam1 = Z1 @ b[1] - lam1 * kap[1], Z1 @ t[1] + mu1 * kap[1]

    def G(w):
        w = np.atleast_1d(np.asarray(w, dtype=float))
        tt, bb, _, _ = tangent_frame(curve, planes, w)
        mu = _hermite(w, mu0, mu1, dmu0, dmu1)
        lam = _hermite(w, lam0, lam1, dlam0, dlam1)
        return mu[:, None] * bb + lam[:, None] * tt
    return G


def fit_tangent_field(curve, planes, start, end, twist_start, twist_end, knots, *,
                      angle_tolerance=1e-10, max_spans=MAX_SPANS, clamp_twists=False):
    """Cross-derivative field along ``curve`` (a half-side on [0, 1]) in the tangent
    planes of the neighbour: a B-spline of ``curve``'s degree whose end values are exactly
    ``start`` and ``end`` and whose inner poles fit :func:`tangent_field_target` in least
    squares; spans where the field leaves the planes by more than ``angle_tolerance``
    radians are bisected (the space starts from ``knots``).  With ``clamp_twists`` the end
    derivatives are fixed too, to ``twist_start`` and ``twist_end`` as given (normal parts
    included: use derivatives of a first, free fit so that they agree with the planes).

    Returns ``(knots, poles, info)``, info = dict(angle, spans, converged, end_angles).
    """
    p = curve.degree
    G = tangent_field_target(curve, planes, start, end, twist_start, twist_end)
    U = np.asarray(knots, dtype=float)
    while True:
        s = span_samples(U, p + 2)
        head, tail = [start], [end]
        if clamp_twists:
            n = len(U) - p - 1
            head = [start, np.asarray(start) + np.asarray(twist_start) * U[p + 1] / p]
            tail = [np.asarray(end) - np.asarray(twist_end) * (1.0 - U[n - 1]) / p, end]
        P = fit_fixed_ends(G(s), p, U, s, head, tail)
        field = BSplineCurve(p, U, P)
        t, nspans = span_check_points(U)
        X = field.evaluate(t.ravel())
        nrm = planes.normals(t.ravel())
        ang = np.arctan2(np.abs(np.einsum("ij,ij->i", X, nrm)),
                         np.linalg.norm(np.cross(X, nrm), axis=-1)).reshape(t.shape)
        bad = ang.max(axis=1) > angle_tolerance
        converged = not np.any(bad)
        if converged or 2 * nspans > max_spans or len(U) + int(bad.sum()) - p - 1 > MAX_POLES:
            ne = planes.normals(np.array([0.0, 1.0]))
            ends = np.array([start, end], dtype=float)
            end_ang = np.arctan2(np.abs(np.einsum("ij,ij->i", ends, ne)),
                                 np.linalg.norm(np.cross(ends, ne), axis=-1))
            return U, P, dict(angle=float(ang.max()), spans=nspans, converged=bool(converged),
                              end_angles=end_ang)
        U = bisected(U, np.nonzero(bad)[0])


def raised_multiplicity(degree, knots, at, tol=1e-10):
    """``knots`` with each interior knot listed in ``at`` once more (capped at degree - 1,
    so the space stays C1)."""
    U = list(np.asarray(knots, dtype=float))
    for x in at:
        m = sum(1 for k in U if abs(k - x) <= tol)
        if 0 < m < degree - 1:
            U.append(float(x))
    return np.sort(np.array(U))


def side_in_degree(side, degree):
    """The exact curve of an :class:`ExactSide` represented at ``degree`` (elevated)."""
    c = side.exact
    return in_space(c, degree, elevated_knots(c.degree, c.knots, degree - c.degree))


__all__ = ["ExactSide", "SampledSide", "TangentPlanes", "approximate_side",
           "span_check_points", "tangent_frame", "fit_tangent_field", "tangent_field_target", "fit_fixed_ends",
           "raised_multiplicity", "side_in_degree", "MAX_POLES"]
