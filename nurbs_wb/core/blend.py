"""Blend curves: one Bézier curve between two curve ends with G1, G2 or G3 at each end
(docs/methods.md#blend).

Each end is given by its point and its arc-length jet (:class:`BlendEnd`: unit tangent
``T``, curvature vector ``K`` and ``dK/ds``, oriented along the blend: at the start
continuing the first curve, at the end entering the second).  With the speeds
``tau_0, tau_1`` at the two ends the blend's derivatives are those of the neighbour under
the linear reparameterisation ``s = tau u``:

``C'(0) = tau_0 T_0``, ``C''(0) = tau_0^2 K_0``, ``C'''(0) = tau_0^3 K'_0`` (and likewise at
``u = 1``),

so G``k`` at an end fixes ``k + 1`` poles (the free tangential terms of the higher
derivatives are zero, which for ``C''`` is FO's condition ``C''.T = 0`` (3.31)).  The
degree is ``k_0 + k_1 + 1`` (cubic for G1-G1, quintic for G2-G2, degree 7 for G3-G3) or
higher; the poles a higher degree leaves free minimise ``int |C'''|^2 du`` (the curvature
variation of a unit-speed curve, linearised).  The speeds come from a method of kind
``blend`` of :mod:`nurbs_wb.core.methods`: FO (the thesis's force-orthogonality on the
cubic blend: ``C''.T = 0`` at both ends, which for one segment is Ball's W=0 (3.13)-(3.14)
without its clamp), Own (the W=1 segment magnitudes (3.22)-(3.24) of the chord), MinVariation
(numerical minimum of ``int (dkappa/ds)^2 ds``), or Custom.
"""
import math
from dataclasses import dataclass, field
from typing import List

import numpy as np

from nurbs_wb.core import methods as _methods
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.limits import MAX_COORDINATE, check_coordinates
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.core.scale import curvature_variation_integrand, power_scale
from nurbs_wb.errors import InputError, MethodDomainError

#: highest continuity order of a blend end
MAX_CONTINUITY = 3
#: the magnitude methods of blends (registry kind ``blend``)
BLEND_MAGNITUDES = _methods.ids("blend")


@dataclass
class BlendEnd:
    """A curve end for a blend: ``point`` and the arc-length jet ``(T, K, K')`` oriented along
    the blend (``K`` and ``K'`` may be None when the continuity does not need them)."""
    point: np.ndarray
    tangent: np.ndarray
    curvature: np.ndarray = None
    curvature_derivative: np.ndarray = None

    def derivative(self, order):
        """The arc-length derivative of ``order`` (1: T, 2: K, 3: K')."""
        value = (self.tangent, self.curvature, self.curvature_derivative)[order - 1]
        if value is None:
            raise InputError("G%d needs the %s at the blend's end" % (
                order, ("tangent", "curvature", "curvature derivative")[order - 1]))
        return np.asarray(value, dtype=float)


@dataclass
class BlendRecord:
    """How a blend was built."""
    degree: int
    continuity: tuple                   # (k0, k1)
    magnitudes: str
    tau0: float
    tau1: float
    free_poles: int = 0                 # poles fixed by the energy, not by the ends
    warnings: List[BuildWarning] = field(default_factory=list)


def minimum_degree(continuity):
    """``k_0 + k_1 + 1``: the lowest degree whose Bézier holds both ends' conditions."""
    k0, k1 = continuity
    return int(k0) + int(k1) + 1


def _check_continuity(continuity):
    try:
        k0, k1 = (int(k) for k in continuity)
    except (TypeError, ValueError):
        raise InputError("continuity must be two orders (1, 2 or 3), got %r" % (continuity,))
    for k, which in ((k0, "start"), (k1, "end")):
        if not 1 <= k <= MAX_CONTINUITY:
            raise InputError("the %s continuity must be G1, G2 or G3, got G%r" % (which, k))
    return k0, k1


def _check_degree(degree, continuity):
    need = minimum_degree(continuity)
    if degree is None:
        return need
    if isinstance(degree, bool) or int(degree) != degree:
        raise InputError("degree must be an integer, got %r" % (degree,))
    if degree < need:
        k0, k1 = continuity
        raise InputError("G%d at the start and G%d at the end fix %d poles: a degree-%d "
                         "Bézier has only %d; raise the degree to %d or more, or lower the "
                         "continuity" % (k0, k1, need + 1, degree, int(degree) + 1, need))
    if degree > 25:
        raise InputError("blend degree %d is above the limit of 25" % degree)
    return int(degree)


def end_poles(start, end, tau0, tau1, continuity, degree):
    """The poles fixed by the two ends: ``{index: pole}`` (forward differences at the start,
    backward at the end, ``C^(j) = p!/(p-j)! Delta^j P``)."""
    p = degree
    k0, k1 = continuity
    fixed = {0: np.asarray(start.point, dtype=float), p: np.asarray(end.point, dtype=float)}
    for j in range(1, k0 + 1):
        diff = tau0 ** j * start.derivative(j) / math.perm(p, j)
        fixed[j] = diff - sum((-1) ** (j - i) * math.comb(j, i) * fixed[i] for i in range(j))
    for j in range(1, k1 + 1):
        diff = tau1 ** j * end.derivative(j) / math.perm(p, j)
        rest = sum((-1) ** i * math.comb(j, i) * fixed[p - i] for i in range(j))
        fixed[p - j] = (-1) ** j * (diff - rest)
    return fixed


def _jerk_energy_matrix(p):
    """``H`` with ``int_0^1 |C'''|^2 du = trace(P^T H P)`` for a degree-``p`` Bézier."""
    q = p - 3
    D = np.zeros((q + 1, p + 1))
    for i in range(q + 1):
        D[i, i:i + 4] = (-1.0, 3.0, -3.0, 1.0)
    G = np.array([[math.comb(q, i) * math.comb(q, j) / ((2 * q + 1) * math.comb(2 * q, i + j))
                   for j in range(q + 1)] for i in range(q + 1)])
    c = float(p * (p - 1) * (p - 2))
    return c * c * D.T @ G @ D


def bezier_blend(start, end, tau0, tau1, continuity=(2, 2), degree=None):
    """The blend for given speeds -> ``(BSplineCurve, free pole count)`` (a Bézier as a
    clamped B-spline without interior knots)."""
    k = _check_continuity(continuity)
    p = _check_degree(degree, k)
    fixed = end_poles(start, end, tau0, tau1, k, p)
    free = [i for i in range(p + 1) if i not in fixed]
    P = np.zeros((p + 1, 3))
    for i, v in fixed.items():
        P[i] = v
    if free:
        H = _jerk_energy_matrix(p)
        fix = sorted(fixed)
        A = H[np.ix_(free, free)]
        b = -H[np.ix_(free, fix)] @ P[fix]
        if np.linalg.cond(A) > 1e12:
            raise InputError("the blend's free poles are not determined (degree %d); lower "
                             "the degree" % p)
        P[free] = np.linalg.solve(A, b)
    knots = np.r_[np.zeros(p + 1), np.ones(p + 1)]
    return BSplineCurve(p, knots, P), len(free)


def _chord_cosines(start, end):
    """``(c, x, y, z)`` of the blend's chord, as in (3.12)."""
    d = np.asarray(end.point, dtype=float) - np.asarray(start.point, dtype=float)
    c = float(np.linalg.norm(d))
    if c <= 1e-300:
        raise InputError("the two ends coincide: there is nothing to blend (pick the other "
                         "end of one edge)")
    t0, t1 = start.derivative(1), end.derivative(1)
    return c, float(d @ t0) / c, float(d @ t1) / c, float(t0 @ t1)


@dataclass
class BlendInputs:
    """What a blend magnitude method reads."""
    start: BlendEnd
    end: BlendEnd
    continuity: tuple
    degree: int
    end_magnitudes: object = None


def fo_blend_magnitudes(inputs):
    """FO on the cubic blend: ``C''(0).T_0 = 0`` and ``C''(1).T_1 = 0`` (3.31), a 2x2 linear
    system whose solution is W=0 (3.13)-(3.14) unclamped:
    ``tau_0 = 3c (2x - yz)/(4 - z^2)``, ``tau_1 = 3c (2y - xz)/(4 - z^2)``."""
    c, x, y, z = _chord_cosines(inputs.start, inputs.end)
    den = 4.0 - z * z
    return 3.0 * c * (2.0 * x - y * z) / den, 3.0 * c * (2.0 * y - x * z) / den


def own_blend_magnitudes(inputs):
    """Own: the W=1 segment magnitudes (3.22)-(3.24) of the chord (the blend is one
    segment on [0, 1], so ``tau = a, b``); needs ``phi < 90 deg``."""
    from nurbs_wb.core.parameterisation import segment_magnitudes
    c, x, y, z = _chord_cosines(inputs.start, inputs.end)
    try:
        a, b = segment_magnitudes("W1", np.array([c]), np.array([x]), np.array([y]),
                                  np.array([z]))
    except MethodDomainError:
        raise MethodDomainError(
            "Own (W=1) blend speeds need each end's tangent within 90 deg of the chord between "
            "the ends (here %.1f and %.1f deg); use FO or MinVariation"
            % tuple(np.degrees(np.arccos(np.clip([x, y], -1, 1)))))
    return float(a[0]), float(b[0])


def custom_blend_magnitudes(inputs):
    """Custom: two positive speeds."""
    tau = np.asarray(inputs.end_magnitudes if inputs.end_magnitudes is not None else (),
                     dtype=float).ravel()
    if tau.shape != (2,) or not np.all(np.isfinite(tau)) or np.any(tau <= 0):
        raise InputError("Custom blend magnitudes need two positive numbers, got %r"
                         % (inputs.end_magnitudes,))
    return float(tau[0]), float(tau[1])


#: speeds below this fraction of the chord give a cusp (curvature of round-off), above its
#: inverse a loop far larger than the ends: the method's speeds are then replaced as
#: non-positive ones are
MIN_SPEED = 1e-6
#: MinVariation keeps each speed within this factor of the chord length (either way)
SPEED_RANGE = 8.0


def min_variation_magnitudes(inputs):
    """The speeds minimising the blend's scale-free curvature variation
    ``L^3 int (dkappa/ds)^2 ds`` (``L`` its length; ``int (dkappa/ds)^2 ds`` alone falls
    as ``L^-3``, so it would favour ever larger loops), each speed within
    :data:`SPEED_RANGE` of the chord: Nelder-Mead in ``log(tau/c)`` from the FO speeds (the
    chord where FO is not positive)."""
    from scipy.optimize import minimize
    c = _chord_cosines(inputs.start, inputs.end)[0]
    t0 = [t / c if t > 0 else 1.0 for t in fo_blend_magnitudes(inputs)]
    unit = _unit_chord(inputs, c)               # scale-free: minimised on a unit chord
    bound = np.log(SPEED_RANGE)
    measure = _bezier_variation(inputs.degree)

    def speeds(v):
        return np.exp(np.clip(v, -bound, bound))

    def cost(v):
        tau = speeds(v)
        curve = bezier_blend(unit.start, unit.end, tau[0], tau[1], unit.continuity,
                             unit.degree)[0]
        return measure(curve.poles)
    res = minimize(cost, np.clip(np.log(t0), -bound, bound), method="Nelder-Mead",
                   options=dict(xatol=1e-6, fatol=1e-10, maxiter=300))
    tau = c * speeds(res.x)
    return float(tau[0]), float(tau[1])


def _unit_chord(inputs, c):
    """``inputs`` moved to start at the origin and scaled to a unit chord (the jets scale
    as ``K c``, ``K' c^2``), so the measure neither overflows nor underflows."""
    def scaled(e):
        K = None if e.curvature is None else np.asarray(e.curvature, dtype=float) * c
        dK = None if e.curvature_derivative is None else \
            np.asarray(e.curvature_derivative, dtype=float) * c * c
        return BlendEnd((np.asarray(e.point, dtype=float) - origin) / c, e.tangent, K, dK)
    origin = np.asarray(inputs.start.point, dtype=float)
    return BlendInputs(scaled(inputs.start), scaled(inputs.end), inputs.continuity,
                       inputs.degree)


def _bezier_variation(degree, pieces=16, points=8):
    """``f(poles) -> int (dkappa/ds)^2 ds * length^3`` (free of scale) of a degree-``p``
    Bézier by Gauss-Legendre on ``pieces`` parts (the Bernstein derivatives at the nodes
    are formed once; :func:`~nurbs_wb.core.scale.curvature_variation_integrand`),
    worked on the poles divided by :func:`~nurbs_wb.core.scale.power_scale` (the formulas
    hold sixth powers of the derivatives)."""
    from nurbs_wb.core.bezier import bernstein_derivatives
    x, w = np.polynomial.legendre.leggauss(points)
    edges = np.linspace(0.0, 1.0, pieces + 1)
    half = 0.5 * np.diff(edges)
    u = ((0.5 * (edges[1:] + edges[:-1]))[:, None] + half[:, None] * x[None, :]).ravel()
    weights = (half[:, None] * w[None, :]).ravel()
    B = bernstein_derivatives(int(degree), u, 3)[:, 1:, :]       # (nodes, 3, p+1)

    def measure(poles):
        f, sp = curvature_variation_integrand(
            *np.einsum("nkj,jc->knc", B, poles / power_scale(poles)))
        return float(weights @ f) * float(weights @ sp) ** 3
    return measure


def blend_curve(start, end, *, continuity=(2, 2), degree=None, magnitudes="FO",
                end_magnitudes=None):
    """A blend between two curve ends -> ``(BSplineCurve, BlendRecord)``.

    ``start``/``end``: :class:`BlendEnd` (oriented along the blend); ``continuity``:
    ``(k0, k1)`` in 1..3; ``degree``: None for ``k0 + k1 + 1``, else at least that;
    ``magnitudes``: an identifier of kind ``blend`` (FO, Own, MinVariation, Custom with
    ``end_magnitudes``).  A method giving a non-positive speed (or one outside
    :data:`MIN_SPEED` .. 1/:data:`MIN_SPEED` of the chord) falls back to Own, then to the chord length, with
    a warning (docs/methods.md#blend).
    """
    k = _check_continuity(continuity)
    p = _check_degree(degree, k)
    rec = _methods.get("blend", "Custom" if end_magnitudes is not None and magnitudes is None
                       else magnitudes)
    check_coordinates(np.array([start.point, end.point], dtype=float), "the blend's ends")
    inputs = BlendInputs(start, end, k, p, end_magnitudes)
    for which, e in (("start", start), ("end", end)):
        for order in range(1, k[which == "end"] + 1):
            v = e.derivative(order)
            if v.shape != (3,) or not np.all(np.isfinite(v)):
                raise InputError("the %s's order-%d derivative is not a finite 3-vector"
                                 % (which, order))
    tau0, tau1 = rec.function(inputs)
    warnings = []
    c = _chord_cosines(start, end)[0]
    def usable(t0, t1):
        return all(MIN_SPEED * c < t < c / MIN_SPEED for t in (t0, t1))
    if not usable(tau0, tau1):
        try:
            alt, name = own_blend_magnitudes(inputs), "Own"
        except MethodDomainError:
            alt = None
        if alt is None or not usable(*alt):
            alt, name = (c, c), "chord-length"
        why = ("not positive" if min(tau0, tau1) <= 0 else "nearly zero"
               if min(tau0, tau1) <= MIN_SPEED * c else "huge against the chord")
        warnings.append(BuildWarning("%s speeds (%.4g, %.4g) are %s and would make a poor "
                                     "blend (a cusp or a loop), so the blend uses %s speeds "
                                     "instead" % (rec.id, tau0, tau1, why, name)))
        tau0, tau1 = alt
    curve, free = bezier_blend(start, end, tau0, tau1, k, p)
    _check_reach(curve, inputs, c)
    warnings.extend(_curvature_misses(curve, start, end, k, c))
    return curve, BlendRecord(p, k, rec.id, float(tau0), float(tau1), free, warnings)


def _check_reach(curve, inputs, c):
    """:class:`InputError` when the blend's poles pass :data:`MAX_COORDINATE` (end jets out
    of all proportion to the chord ``c``: the poles grow as ``|K| c`` and ``|K'| c^2``)."""
    reach = float(np.abs(curve.poles).max())
    if reach <= MAX_COORDINATE:
        return
    jets = [float(np.linalg.norm(e.derivative(order))) * c ** (order - 1)
            for e, k in ((inputs.start, inputs.continuity[0]),
                         (inputs.end, inputs.continuity[1])) for order in range(2, k + 1)]
    raise InputError("the blend's poles would reach %.3g, beyond the coordinate limit %.0e: "
                     "its end curvatures are out of proportion to its chord %.3g (the "
                     "largest curvature or curvature derivative times a power of the chord "
                     "is %.3g); give smaller end curvatures or ends farther apart"
                     % (reach, MAX_COORDINATE, c, max(jets, default=0.0)))


def _curvature_misses(curve, start, end, k, c):
    """Warnings for G2 ends whose realised curvature vector misses the requested one by
    more than 1e-8 of ``|K| + 1/c`` (small speeds amplify the poles' round-off by
    ``1/tau^2``)."""
    out = []
    for which, e, u, order in (("start", start, 0.0, k[0]), ("end", end, 1.0, k[1])):
        if order < 2:
            continue
        d = curve.derivatives(np.array([u]), 2)[0]
        s = float(d[1] @ d[1])
        K = (d[2] - (d[1] @ d[2]) / s * d[1]) / s
        want = np.asarray(e.curvature, dtype=float)
        miss = float(np.abs(K - want).max()) / (float(np.abs(want).max()) + 1.0 / c)
        if miss > 1e-8:
            out.append(BuildWarning(
                "the blend's curvature at its %s holds only to %.1e (relative): its speed "
                "there is so small against the chord that round-off dominates; use other "
                "magnitudes or ends whose tangents are less normal to the chord"
                % (which, miss)))
    return out
