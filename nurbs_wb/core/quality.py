"""Quality measures: positional and curvature error against a true curve (thesis §4.1.2,
(4.1)-(4.9)), plus deviation helpers (points/curves/surfaces) for cross-checks and reports.

Pure numpy.  The true curve is a *curve source* (duck type): ``length``,
``point_at_length(xi) -> (N, 3)`` and ``curvature_at_length(xi) -> (N,)`` (signed for
planar curves).  The interpolant is a core :class:`~nurbs_wb.core.bspline.BSplineCurve`
(anything with ``evaluate``, ``derivatives(u, order)``, ``domain`` works).

Positional error (thesis (4.1)-(4.7), docs/methods.md#quality-positional)
    Every span ``[s_k, s_{k+1}]`` of the interpolant gets a table of ``T`` local parameters
    ``t_i`` whose normalised cumulative chord length equals ``mu_i = i/(T-1)`` (a geometric,
    i.e. arc-length, parameterisation of the span).  The default ``method="iteration"`` is
    the thesis iteration (4.4)-(4.6): ``t^0 = mu``, ``t^{h+1} = t^h + (mu - L^h)`` (clamped
    to [0, 1]) until ``max |t^{h+1} - t^h| < tol`` (ς = 1e-4), run for all spans at once.
    If it fails to converge (it can diverge when the speed varies by more than a factor 2
    inside a span) the dense inversion is used instead and ``method`` says so.
    ``method="dense"`` inverts the cumulative chord length of a 16x denser sampling by
    linear interpolation (the same maxima as the iteration; tested).  The error of span ``k`` is
    ``max_i || G(xi_k + mu_i (xi_{k+1} - xi_k)) - C(s_k + t_i Delta_k) ||`` (4.7); it is
    zero at the data points by construction.

Curvature error (thesis (4.9), docs/methods.md#decision-curvature-guard)
    ``r = 100 |kappa_act - kappa_true| / |kappa_true|`` (%) at the same samples, with the
    inflection guard of O'Neill/Ma: where ``|kappa_true| < rho`` the denominator is
    replaced by ``(rho + |kappa_true|)/2``, ``rho = rho_fraction * max |kappa_true|`` (true
    curve, over all samples).  The thesis leaves the details open; ``variant`` chooses:

    * ``"unsigned-denominator"`` (default): unsigned curvatures (4.8), guard on the
      denominator only;
    * ``"signed-denominator"``: signed curvatures (planar, about ``normal``) in the
      numerator, guard on the denominator only;
    * ``"unsigned-both"``: the guard transform applied to both unsigned curvatures;
    * ``"none"``: no guard (infinite at an inflection).
"""
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.scale import (curvature_variation_integrand, curvatures_from_derivatives,
                                 power_scale)
from nurbs_wb.deprecation import renamed_field, renamed_module_names, renamed_options
from nurbs_wb.errors import InputError

#: dimensionless curvature ``max |kappa| * length`` below which a curve counts as straight
STRAIGHT = 1e-9

CURVATURE_VARIANTS = ("unsigned-denominator", "signed-denominator", "unsigned-both", "none")

_VARIANT_TEXT = {
    "unsigned-denominator": "unsigned curvature; where |k_true| < rho the denominator "
                            "is (rho + |k_true|)/2, rho = %g * max|k_true| of the true curve",
    "signed-denominator": "signed curvature in the numerator; where |k_true| < rho the "
                          "denominator is (rho + |k_true|)/2, rho = %g * max|k_true| of the "
                          "true curve",
    "unsigned-both": "unsigned curvature; the transform |k| -> (rho + |k|)/2 for |k| < rho "
                     "applied to both curvatures, rho = %g * max|k_true| of the true curve",
    "none": "unsigned curvature, no inflection guard (rho_fraction %g ignored)",
}

#: each variant in words (the formulas are in the module docstring); ``{pct}``: the guard's
#: fraction of the largest true curvature, in percent
_VARIANT_WORDS = {
    "unsigned-denominator": "unsigned curvatures; the error is relative to the true "
                            "curvature, or, where that is below {pct} % of the largest true "
                            "curvature, to the average of the two (a guard at inflections)",
    "signed-denominator": "signed curvatures; the error is relative to the true curvature, "
                          "or, where that is below {pct} % of the largest true curvature, to "
                          "the average of the two (a guard at inflections)",
    "unsigned-both": "unsigned curvatures; both are raised towards {pct} % of the largest "
                     "true curvature where they are below it (to the average of the two, a "
                     "guard at inflections) before the relative error is taken",
    "none": "unsigned curvatures; the error is relative to the true curvature, without a "
            "guard at inflections (infinite where the true curvature is zero)",
}


@dataclass
class PositionalErrorRecord:
    """Positional error (thesis (4.7)).  Arrays are ``(n_spans, T)``."""
    max: float
    per_span: np.ndarray
    samples: np.ndarray          # local parameters t_i of each span (geometric param.)
    xi: np.ndarray               # true arc length at the samples
    errors: np.ndarray           # || G(xi) - C(s_k + t_i Delta_k) ||
    u: np.ndarray                # global parameters of the interpolant samples
    method: str = "iteration"
    iterations: int = 0
    mu: np.ndarray = field(default=None, repr=False)


@dataclass
class CurvatureErrorRecord:
    """Relative curvature error (thesis (4.9)) in percent.  Arrays are ``(n_spans, T)``."""
    max_percent: float
    per_span: np.ndarray
    variant: str
    description: str
    rho: float
    xi: np.ndarray
    kappa_true: np.ndarray
    kappa_curve: np.ndarray
    errors_percent: np.ndarray
    #: the true curve is straight (max |kappa_true| * length <= STRAIGHT): the relative
    #: error divides round-off by round-off and means nothing
    straight: bool = False


@dataclass
class DeviationRecord:
    """Distances from samples of one geometry to another."""
    max: float
    mean: float
    distances: np.ndarray
    points: np.ndarray
    per_span: np.ndarray = None
    parameters: np.ndarray = None
    params = renamed_field("parameters")


# ---------------------------------------------------------------------------------------
# geometric (arc-length) parameterisation of each span, thesis (4.1)-(4.6)

def _check_spans(params, data_lengths):
    s = np.asarray(params, dtype=float).ravel()
    xi = np.asarray(data_lengths, dtype=float).ravel()
    if s.size < 2 or s.size != xi.size:
        raise InputError("need matching parameter and arc-length arrays of at least 2 "
                         "values (got %d and %d)" % (s.size, xi.size))
    if not (np.all(np.isfinite(s)) and np.all(np.isfinite(xi))):
        raise InputError("data parameters and arc lengths must be finite numbers (NaN or inf "
                         "given)")
    if np.any(np.diff(s) <= 0) or np.any(np.diff(xi) < 0):
        raise InputError("data parameters must increase strictly and arc lengths must not "
                         "decrease: pass the interpolant's data parameters in order along "
                         "the curve")
    return s, xi


def _normalised_cumulative_chord(curve, s, t):
    """Cumulative chord of C(s_k + t Delta_k) normalised per span, shape of ``t``."""
    delta = np.diff(s)
    u = s[:-1, None] + t * delta[:, None]
    pts = curve.evaluate(u.ravel()).reshape(t.shape + (-1,))
    seg = np.linalg.norm(np.diff(pts, axis=1), axis=2)
    cum = np.concatenate([np.zeros((t.shape[0], 1)), np.cumsum(seg, axis=1)], axis=1)
    total = cum[:, -1:]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(total > 0, cum / total, t)


def span_arc_length_parameters(curve, params, samples=129, tol=1e-4, method="iteration",
                               max_iter=200):
    """Local parameters ``t`` (n_spans, T) with equal chord steps in every span.

    Returns ``(t, method_used, iterations)``; see the module docstring ((4.4)-(4.6)).
    """
    s = np.asarray(params, dtype=float).ravel()
    T = int(samples)
    if T < 2:
        raise InputError("samples per span must be at least 2 (thesis uses 129)")
    mu = np.linspace(0.0, 1.0, T)
    K = s.size - 1
    if method == "iteration":
        t = np.tile(mu, (K, 1))
        for h in range(1, max_iter + 1):
            L = _normalised_cumulative_chord(curve, s, t)
            t_new = np.clip(t + (mu[None, :] - L), 0.0, 1.0)
            step = np.max(np.abs(t_new - t))
            t = t_new
            if not np.isfinite(step):
                break
            if step < tol:
                return t, "iteration", h
        method = "dense (iteration did not converge)"
    elif method != "dense":
        raise InputError("unknown method %r: use 'iteration' or 'dense'" % method)
    # dense inversion: cumulative chord of a 16x finer sampling, all spans in one interp
    fine = np.linspace(0.0, 1.0, 16 * (T - 1) + 1)
    cum = _normalised_cumulative_chord(curve, s, np.tile(fine, (K, 1)))
    offset = 2.0 * np.arange(K)[:, None]
    t = np.interp((mu[None, :] + offset).ravel(), (cum + offset).ravel(),
                  np.tile(fine, K)).reshape(K, T)
    return t, method, 0


@renamed_options(old_positional=("samples", "tol", "method"),
                 renamed={"params": "parameters", "data_lengths": "lengths"})
def positional_error(curve, source, parameters, lengths, *, samples=129, tol=1e-4,
                     method="iteration"):
    """Absolute positional error of ``curve`` against ``source`` (thesis (4.1)-(4.7)).

    ``parameters``: the data parameters s_k (span boundaries of the interpolant);
    ``lengths``: the true arc lengths xi_k of the data points on ``source``.
    """
    s, xi_k = _check_spans(parameters, lengths)
    t, used, its = span_arc_length_parameters(curve, s, samples, tol, method)
    mu = np.linspace(0.0, 1.0, t.shape[1])
    xi = xi_k[:-1, None] + mu[None, :] * np.diff(xi_k)[:, None]
    u = s[:-1, None] + t * np.diff(s)[:, None]
    c = curve.evaluate(u.ravel())
    g = np.asarray(source.point_at_length(xi.ravel()), dtype=float)
    if g.shape[1] < 3:
        g = np.hstack([g, np.zeros((g.shape[0], 3 - g.shape[1]))])
    err = np.linalg.norm(c - g, axis=1).reshape(t.shape)
    per_span = err.max(axis=1)
    return PositionalErrorRecord(max=float(per_span.max()), per_span=per_span, samples=t, xi=xi,
                       errors=err, u=u, method=used, iterations=its, mu=mu)


# ---------------------------------------------------------------------------------------
# curvature error, thesis (4.8)-(4.9)

def _signed_curvature(curve, u, normal):
    d = curve.derivatives(u, 2)
    return curvatures_from_derivatives(d[:, 1, :], d[:, 2, :], normal)


@renamed_options(old_positional=("samples", "rho_fraction", "variant", "tol", "method",
                                 "normal", "positional"),
                 renamed={"params": "parameters", "data_lengths": "lengths"})
def curvature_error(curve, source, parameters, lengths, *, samples=129, rho_fraction=0.05,
                    variant="unsigned-denominator", tol=1e-4, method="iteration",
                    normal=(0.0, 0.0, 1.0), positional=None):
    """Relative curvature error in percent (thesis (4.9)) at the samples of (4.7).

    ``positional`` may pass an :class:`PositionalErrorRecord` already computed for the same curve,
    to reuse its samples.  ``variant`` is one of :data:`CURVATURE_VARIANTS`.
    """
    if variant not in CURVATURE_VARIANTS:
        raise InputError("unknown curvature-error variant %r: choose one of %s"
                         % (variant, ", ".join(CURVATURE_VARIANTS)))
    pos = positional or positional_error(curve, source, parameters, lengths, samples=samples,
                                         tol=tol, method=method)
    shape = pos.xi.shape
    k_true = np.asarray(source.curvature_at_length(pos.xi.ravel()), dtype=float)
    signed = variant == "signed-denominator"
    k_act = _signed_curvature(curve, pos.u.ravel(), normal if signed else None)
    a_true = np.abs(k_true)
    rho = rho_fraction * float(a_true.max())

    def guard(x):
        return np.where(x < rho, 0.5 * (rho + x), x)

    if variant == "signed-denominator":
        num, den = np.abs(k_act - k_true), guard(a_true)
    elif variant == "unsigned-denominator":
        num, den = np.abs(np.abs(k_act) - a_true), guard(a_true)
    elif variant == "unsigned-both":
        gt = guard(a_true)
        num, den = np.abs(guard(np.abs(k_act)) - gt), gt
    else:
        num, den = np.abs(np.abs(k_act) - a_true), a_true
    with np.errstate(divide="ignore", invalid="ignore"):
        r = 100.0 * np.where(den > 0, num / den, np.where(num > 0, np.inf, 0.0))
    r = r.reshape(shape)
    per_span = r.max(axis=1)
    return CurvatureErrorRecord(
        max_percent=float(per_span.max()), per_span=per_span, variant=variant,
        description=_VARIANT_TEXT[variant] % rho_fraction, rho=rho,
        xi=pos.xi, kappa_true=k_true.reshape(shape), kappa_curve=k_act.reshape(shape),
        errors_percent=r, straight=bool(a_true.max() * float(source.length) <= STRAIGHT))


def curvature_error_in_words(record):
    """The curvature-error variant of ``record`` (a :class:`CurvatureErrorRecord`) in plain
    words, for panels (``record.description`` keeps the formulas)."""
    top = float(np.max(np.abs(record.kappa_true)))
    pct = 100.0 * record.rho / top if top > 0 else 5.0
    return _VARIANT_WORDS[record.variant].format(pct="%.3g" % pct)


def curvature_variation(curve, pieces=32, points=8):
    """``int (dkappa/ds)^2 ds`` over the curve's domain (docs/methods.md#blend): Gauss-Legendre
    with ``points`` nodes on ``pieces`` equal parts of every span, ``dkappa/du`` from the
    first three derivatives ``r1, r2, r3`` (``kappa = |w| / |r1|^3`` with ``w = r1 x r2``):
    ``dkappa/du = w.(r1 x r3) / (|w| |r1|^3) - 3 |w| (r1.r2) / |r1|^5`` and
    ``(dkappa/ds)^2 ds = (dkappa/du)^2 / |r1| du``."""
    brk = curve.span_parameters()
    edges = np.concatenate([np.linspace(a, b, pieces + 1)[:-1] for a, b in
                            zip(brk[:-1], brk[1:])] + [brk[-1:]])
    x, w = np.polynomial.legendre.leggauss(points)
    lo, hi = edges[:-1], edges[1:]
    half = 0.5 * (hi - lo)
    u = ((0.5 * (hi + lo))[:, None] + half[:, None] * x[None, :]).ravel()
    k = power_scale(curve.poles)      # the integrand holds sixth powers: work in range
    if k != 1.0:
        curve = BSplineCurve(curve.degree, curve.knots, curve.poles / k, curve.weights,
                             curve.periodic)
    d = curve.derivatives(u, 3)
    f, _ = curvature_variation_integrand(d[:, 1], d[:, 2], d[:, 3])
    return float(np.sum((half[:, None] * w[None, :]).ravel() * f)) / k ** 3


# ---------------------------------------------------------------------------------------
# deviation helpers (projection by Newton steps from the nearest of dense samples,
# found with a k-d tree)

def _as_points(points):
    p = np.atleast_2d(np.asarray(points, dtype=float))
    if p.shape[1] < 3:
        p = np.hstack([p, np.zeros((p.shape[0], 3 - p.shape[1]))])
    return p


def _nearest(points, samples):
    """Index of the nearest sample for each point: a k-d tree, O((N + M) log M)."""
    return cKDTree(samples).query(points)[1]


def _curve_sample_params(curve, samples_per_span):
    brk = curve.span_parameters() if hasattr(curve, "span_parameters") \
        else np.array(curve.domain, dtype=float)
    n = max(2, int(samples_per_span))
    local = np.linspace(0.0, 1.0, n, endpoint=False)
    u = (brk[:-1, None] + local[None, :] * np.diff(brk)[:, None]).ravel()
    return np.append(u, brk[-1]), brk


def project_points_to_curve(points, curve, samples_per_span=32, newton_steps=6):
    """Foot-point parameters and distances of ``points`` on ``curve``: ``(u, d)``."""
    p = _as_points(points)
    a, b = curve.domain
    u_s, _ = _curve_sample_params(curve, samples_per_span)
    u = u_s[_nearest(p, curve.evaluate(u_s))]
    for _ in range(newton_steps):
        d = curve.derivatives(u, 2)
        r = d[:, 0, :] - p
        f = np.einsum("ij,ij->i", d[:, 1, :], r)
        fp = np.einsum("ij,ij->i", d[:, 2, :], r) + np.einsum("ij,ij->i", d[:, 1, :], d[:, 1, :])
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(np.abs(fp) > 1e-300, f / fp, 0.0)
        u = np.clip(u - step, a, b)
    dist = np.linalg.norm(curve.evaluate(u) - p, axis=1)
    return u, dist


def points_to_curve_distance(points, curve, samples_per_span=32, newton_steps=6):
    """Distances of ``points`` (N, 3) to ``curve`` as a :class:`DeviationRecord`."""
    p = _as_points(points)
    u, d = project_points_to_curve(p, curve, samples_per_span, newton_steps)
    return DeviationRecord(max=float(d.max()), mean=float(d.mean()), distances=d,
                           points=p, parameters=u)


def curve_to_curve_deviation(c1, c2, samples_per_span=64, symmetric=True):
    """Max distance between two curves by dense sampling and projection.

    Samples ``c1`` per span (``per_span`` is the max over each span of ``c1``) and projects
    onto ``c2``; with ``symmetric=True`` the max also covers ``c2`` projected onto ``c1``
    (a discrete Hausdorff distance).
    """
    u, brk = _curve_sample_params(c1, samples_per_span)
    pts = c1.evaluate(u)
    _, d = project_points_to_curve(pts, c2, samples_per_span)
    span = np.clip(np.searchsorted(brk, u, side="right") - 1, 0, len(brk) - 2)
    per_span = np.zeros(len(brk) - 1)
    np.maximum.at(per_span, span, d)
    mx = float(d.max())
    if symmetric:
        u2, _ = _curve_sample_params(c2, samples_per_span)
        _, d2 = project_points_to_curve(c2.evaluate(u2), c1, samples_per_span)
        mx = max(mx, float(d2.max()))
    return DeviationRecord(max=mx, mean=float(d.mean()), distances=d, points=pts,
                           per_span=per_span, parameters=u)


def _surface_domain(s, domain=None):
    if domain is not None:
        return tuple(map(float, domain[0])), tuple(map(float, domain[1]))
    for name in ("domain", "bounds"):
        dom = getattr(s, name, None)
        if callable(dom):
            dom = dom()
        if dom is not None:
            dom = np.asarray(dom, dtype=float).ravel()
            if dom.size == 4:
                return (dom[0], dom[1]), (dom[2], dom[3])
    return (0.0, 1.0), (0.0, 1.0)


def _surface_eval(s, u, v):
    """Evaluate a duck-typed surface pairwise at equal-length ``u``, ``v``: (N, 3)."""
    u = np.asarray(u, dtype=float).ravel()
    v = np.asarray(v, dtype=float).ravel()
    out = np.asarray(s.evaluate(u, v), dtype=float)
    if out.ndim == 3 and out.shape[:2] == (u.size, v.size) and u.size > 1:
        out = out[np.arange(u.size), np.arange(v.size)]   # grid evaluator
    return out.reshape(u.size, -1)


def project_points_to_surface(points, surface, n=41, newton_steps=6, domain=None):
    """Foot-point ``(u, v, distance)`` of ``points`` on a duck-typed surface.

    Initial guess: nearest of an ``n x n`` parameter grid; then Gauss-Newton steps with
    central-difference derivatives (works for any ``evaluate(u, v)``), clamped to the domain.
    """
    p = _as_points(points)
    (u0, u1), (v0, v1) = _surface_domain(surface, domain)
    gu, gv = np.meshgrid(np.linspace(u0, u1, n), np.linspace(v0, v1, n), indexing="ij")
    gu, gv = gu.ravel(), gv.ravel()
    i = _nearest(p, _surface_eval(surface, gu, gv))
    u, v = gu[i], gv[i]
    hu, hv = 1e-6 * (u1 - u0), 1e-6 * (v1 - v0)
    for _ in range(newton_steps):
        uc = np.clip(u, u0 + hu, u1 - hu)
        vc = np.clip(v, v0 + hv, v1 - hv)
        su = (_surface_eval(surface, uc + hu, vc) - _surface_eval(surface, uc - hu, vc)) / (2 * hu)
        sv = (_surface_eval(surface, uc, vc + hv) - _surface_eval(surface, uc, vc - hv)) / (2 * hv)
        r = _surface_eval(surface, u, v) - p
        a = np.einsum("ij,ij->i", su, su)
        b = np.einsum("ij,ij->i", su, sv)
        c = np.einsum("ij,ij->i", sv, sv)
        fu = np.einsum("ij,ij->i", su, r)
        fv = np.einsum("ij,ij->i", sv, r)
        det = a * c - b * b
        with np.errstate(divide="ignore", invalid="ignore"):
            du = np.where(det > 0, (c * fu - b * fv) / det, 0.0)
            dv = np.where(det > 0, (a * fv - b * fu) / det, 0.0)
        u = np.clip(u - du, u0, u1)
        v = np.clip(v - dv, v0, v1)
    d = np.linalg.norm(_surface_eval(surface, u, v) - p, axis=1)
    return u, v, d


def points_to_surface_distance(points, surface, n=41, newton_steps=6, domain=None):
    """Distances of ``points`` to a duck-typed surface (``evaluate(u, v)``)."""
    p = _as_points(points)
    u, v, d = project_points_to_surface(p, surface, n, newton_steps, domain)
    return DeviationRecord(max=float(d.max()), mean=float(d.mean()), distances=d, points=p,
                           parameters=np.column_stack([u, v]))


def surface_to_surface_deviation(s1, s2, n=33, symmetric=True, domain1=None, domain2=None):
    """Max distance between two surfaces: an ``n x n`` grid of ``s1`` projected onto ``s2``
    (and the reverse when ``symmetric``)."""
    (u0, u1), (v0, v1) = _surface_domain(s1, domain1)
    gu, gv = np.meshgrid(np.linspace(u0, u1, n), np.linspace(v0, v1, n), indexing="ij")
    pts = _surface_eval(s1, gu.ravel(), gv.ravel())
    _, _, d = project_points_to_surface(pts, s2, max(n, 21), domain=domain2)
    mx = float(d.max())
    if symmetric:
        (a0, a1), (b0, b1) = _surface_domain(s2, domain2)
        hu, hv = np.meshgrid(np.linspace(a0, a1, n), np.linspace(b0, b1, n), indexing="ij")
        p2 = _surface_eval(s2, hu.ravel(), hv.ravel())
        _, _, d2 = project_points_to_surface(p2, s1, max(n, 21), domain=domain1)
        mx = max(mx, float(d2.max()))
    return DeviationRecord(max=mx, mean=float(d.mean()), distances=d.reshape(n, n),
                           points=pts.reshape(n, n, 3),
                           parameters=np.stack([gu, gv], axis=-1))


__getattr__ = renamed_module_names(globals(), {
    "ErrorResult": "PositionalErrorRecord", "CurvatureErrorResult": "CurvatureErrorRecord",
    "DeviationResult": "DeviationRecord"})
